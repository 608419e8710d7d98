#pragma once
// Error types shared by every module.
//
//   InputError      bad input: a deck, a data file, a table. Carries where it was found so the
//                   message can point (file:line:col: key.path: what was expected, what was found).
//                   The command line maps it to exit code 2.
//   DivergenceError the solution blew up. Carries time, body (or DoF) and quantity. Exit code 3.
#include <stdexcept>
#include <string>

namespace sim {

// Where a value came from. line and column are 1-based; 0 means unknown.
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;

  // "file:line:col" (or as much of it as is known).
  std::string str() const;
};

class InputError : public std::runtime_error {
 public:
  // what() is "file:line:col: key_path: message".
  InputError(SourceLocation where, std::string key_path, std::string message);

  const SourceLocation& where() const { return where_; }
  const std::string& key_path() const { return key_path_; }
  const std::string& message() const { return message_; }

 private:
  SourceLocation where_;
  std::string key_path_;
  std::string message_;
};

class DivergenceError : public std::runtime_error {
 public:
  // what() is "diverged at t = <time> s: <body>: <quantity> = <value>".
  DivergenceError(double time, std::string body, std::string quantity, double value);

  double time() const { return time_; }
  const std::string& body() const { return body_; }
  const std::string& quantity() const { return quantity_; }
  double value() const { return value_; }

 private:
  double time_;
  std::string body_;
  std::string quantity_;
  double value_;
};

}  // namespace sim
