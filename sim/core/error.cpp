#include "sim/core/error.h"

#include <sstream>

namespace sim {

std::string SourceLocation::str() const {
  std::string out = file.empty() ? std::string("<input>") : file;
  if (line > 0) {
    out += ":" + std::to_string(line);
    if (column > 0) out += ":" + std::to_string(column);
  }
  return out;
}

namespace {
std::string format_input_error(const SourceLocation& where, const std::string& key_path,
                               const std::string& message) {
  std::string out = where.str() + ": ";
  if (!key_path.empty()) out += key_path + ": ";
  return out + message;
}

std::string format_divergence(double time, const std::string& body, const std::string& quantity,
                              double value) {
  std::ostringstream s;
  s << "diverged at t = " << time << " s: " << body << ": " << quantity << " = " << value;
  return s.str();
}
}  // namespace

InputError::InputError(SourceLocation where, std::string key_path, std::string message)
    : std::runtime_error(format_input_error(where, key_path, message)),
      where_(std::move(where)),
      key_path_(std::move(key_path)),
      message_(std::move(message)) {}

DivergenceError::DivergenceError(double time, std::string body, std::string quantity, double value)
    : std::runtime_error(format_divergence(time, body, quantity, value)),
      time_(time),
      body_(std::move(body)),
      quantity_(std::move(quantity)),
      value_(value) {}

}  // namespace sim
