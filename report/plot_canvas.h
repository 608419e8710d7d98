#pragma once
// A Cairo context plus a record of every text it drew, so the SVG output can carry the plot's
// words as real (searchable) text beside Cairo's glyph outlines, and tests can read the labels.
#include <cairo.h>

#include <array>
#include <map>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "report/plot_figure.h"

namespace report {

enum class Align { Left, Center, Right };

struct DrawnText {
  double x = 0.0, y = 0.0;  // baseline anchor, user units of the canvas
  double size = 8.0;        // pt
  Align align = Align::Left;
  bool bold = false;
  bool vertical = false;    // rotated 90° counter-clockwise (a y-axis label)
  std::string text;
};

class Canvas {
 public:
  // Turns hinting off on `cr`, so that text measures the same on an image surface (used for
  // layout) as on the PDF and SVG surfaces (unhinted): wrapped lines then never overrun.
  explicit Canvas(cairo_t* cr, std::vector<DrawnText>* record = nullptr);
  cairo_t* cr() const { return cr_; }

  // Draws `text` with its baseline at y, aligned on x. Returns its advance width.
  double text(double x, double y, std::string_view text, double size, Align align = Align::Left, bool bold = false,
              bool vertical = false);
  // Width of `text` at `size`, without drawing.
  double text_width(std::string_view text, double size, bool bold = false) const;
  // Splits `text` at spaces (and inside over-long words, between UTF-8 characters) into lines no
  // wider than `width`. Linear in the text length: a line's width is the sum of its characters'
  // advances (Cairo's toy text API places glyphs by advance, without kerning), each character
  // measured once per font and size and remembered.
  std::vector<std::string> wrap(std::string_view text, double width, double size, bool bold = false) const;
  // `text` when it fits `width`, else its longest prefix (whole characters) that fits with "…"
  // after it. Linear in the text length.
  std::string fit(std::string_view text, double width, double size, bool bold = false) const;

  void set_color(const Rgb& c, double alpha = 1.0) const;
  void set_dash(Dash dash, double width) const;

 private:
  void select_font(double size, bool bold) const;
  // Advance of the one character `ch` (its UTF-8 bytes) in the font and size selected last.
  struct Advances {
    std::array<double, 128> ascii;  // < 0: not measured yet
    std::unordered_map<std::string, double> other;
    Advances() { ascii.fill(-1.0); }
  };
  Advances& advances_for(double size, bool bold) const;  // selects the font too
  double advance(Advances& table, std::string_view ch) const;

  cairo_t* cr_;
  std::vector<DrawnText>* record_;
  mutable std::map<std::pair<double, bool>, Advances> advances_;
};

// The report's one font family (embedded in the PDF): DejaVu Sans.
inline constexpr const char* kFontFamily = "DejaVu Sans";

}  // namespace report
