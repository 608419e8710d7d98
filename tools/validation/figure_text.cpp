#include "tools/validation/figure_text.h"

#include <cmath>
#include <cstdio>

namespace validation {

std::string format_number(double value, int decimals, bool plus) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, std::abs(value));
  const std::string digits = buffer;
  const size_t point = digits.find('.');
  const std::string whole = digits.substr(0, point), fraction = point == std::string::npos ? "" : digits.substr(point);
  std::string grouped;
  for (size_t i = 0; i < whole.size(); ++i) {
    if (i > 0 && (whole.size() - i) % 3 == 0) grouped += ',';
    grouped += whole[i];
  }
  const bool zero = digits.find_first_not_of("0.") == std::string::npos;
  const char* sign = zero ? "" : value < 0 ? "\u2212" : plus ? "+" : "";
  return sign + grouped + fraction;
}

FigureText& FigureText::text(std::string_view literal) {
  if (literal.empty()) return *this;
  if (!segments_.empty() && segments_.back().kind == Segment::Kind::Literal)
    segments_.back().text += literal;
  else
    segments_.push_back({Segment::Kind::Literal, std::string(literal), 0.0, 0, {}});
  return *this;
}

FigureText& FigureText::number(double value, int decimals, Tolerance tolerance) {
  segments_.push_back({Segment::Kind::Number, format_number(value, decimals), value, decimals, tolerance});
  return *this;
}

FigureText& FigureText::signed_number(double value, int decimals, Tolerance tolerance) {
  segments_.push_back({Segment::Kind::Number, format_number(value, decimals, true), value, decimals, tolerance});
  return *this;
}

FigureText& FigureText::append(const FigureText& other) {
  for (const Segment& s : other.segments_) {
    if (s.kind == Segment::Kind::Literal)
      text(s.text);  // joined to a literal before it
    else
      segments_.push_back(s);
  }
  return *this;
}

std::string FigureText::str() const {
  std::string s;
  for (const Segment& segment : segments_) s += segment.text;
  return s;
}

}  // namespace validation
