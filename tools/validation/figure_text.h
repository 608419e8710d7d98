#pragma once
// Text with measured figures in it, for the generated tables of docs/validation.md: a sequence of
// literal text and numbers. Each number is printed to a fixed number of decimals
// and carries the tolerance within which a committed copy of it is still current
// (stale_figures.h). Numbers are printed as the docs print them: thousands separated by commas
// ("3,342", "2,800.5"), negatives with the minus sign U+2212 ("−0.24"), so that a hyphen in the
// text ("A83-085", "2-D") is never a sign.
#include <string>
#include <string_view>
#include <vector>

namespace validation {

// How far a committed figure may lie from the regenerated one: max(relative·|value|, absolute),
// the absolute part in the printed unit. Both zero: the printed text must be the same.
struct Tolerance {
  double relative = 0.0;
  double absolute = 0.0;
};

class FigureText {
 public:
  struct Segment {
    enum class Kind { Literal, Number } kind = Kind::Literal;
    std::string text;  // as printed
    // Number only:
    double value = 0.0;  // unrounded, in the printed unit
    int decimals = 0;
    Tolerance tolerance;
  };

  FigureText() = default;
  // Literal text reads as text, so that table cells can be written as strings.
  FigureText(const char* literal) { text(literal); }         // NOLINT(google-explicit-constructor)
  FigureText(const std::string& literal) { text(literal); }  // NOLINT(google-explicit-constructor)

  FigureText& text(std::string_view literal);
  FigureText& number(double value, int decimals, Tolerance tolerance);
  // The same with "+" before a positive value ("+0.56", "−0.45", "0.00"): a difference or a margin.
  FigureText& signed_number(double value, int decimals, Tolerance tolerance);
  FigureText& append(const FigureText& other);

  std::string str() const;
  const std::vector<Segment>& segments() const { return segments_; }

 private:
  std::vector<Segment> segments_;
};

// value rounded to `decimals`, with thousands separators and U+2212 for a negative ("−1,379.0"),
// and "+" for a positive one when `plus`. A value that rounds to zero prints without a sign.
std::string format_number(double value, int decimals, bool plus = false);

}  // namespace validation
