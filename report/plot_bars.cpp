// Horizontal bar chart: labels at the left, one bar per label from the zero line, the value axis
// with nice ticks and its label below, each bar's value printed at its end.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "report/plot_draw.h"
#include "report/plot_ticks.h"

namespace report {
namespace {

constexpr double kTitleSize = 9.5;
constexpr double kTextSize = 7.5;
constexpr double kLabelSize = 8.0;
const Rgb kInk{0.15, 0.15, 0.15};
const Rgb kGrid{0.86, 0.86, 0.86};

std::string value_text(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", v);
  return buffer;
}

}  // namespace

void draw_bars(Canvas& canvas, double x, double y, double width, double height, const BarSpec& bars) {
  cairo_t* cr = canvas.cr();
  double lo = 0.0, hi = 0.0;
  for (double v : bars.values)
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  // A quarter of the span beyond the longest bar on each side it reaches: room for its value.
  const double span = hi - lo > 0.0 ? hi - lo : 1.0;
  const Ticks t = nice_ticks(lo < 0.0 ? lo - 0.25 * span : 0.0, hi > 0.0 || lo == hi ? hi + 0.25 * span : 0.0, 6);
  double label_w = 0.0;
  for (const std::string& l : bars.labels) label_w = std::max(label_w, canvas.text_width(l, kTextSize));
  const double left = x + std::min(label_w, 0.35 * width) + 10.0;
  const double right = x + width - 8.0;
  const double top = y + 22.0, bottom = y + height - 30.0;
  auto X = [&](double v) { return left + (v - t.lo) / (t.hi - t.lo) * (right - left); };

  canvas.set_color(kInk);
  canvas.text(x + 2.0, y + 12.0, bars.title, kTitleSize, Align::Left, true);
  cairo_set_line_width(cr, 0.5);
  for (size_t i = 0; i < t.values.size(); ++i) {
    canvas.set_color(t.values[i] == 0.0 ? Rgb{0.55, 0.55, 0.55} : kGrid);
    cairo_move_to(cr, X(t.values[i]), top);
    cairo_line_to(cr, X(t.values[i]), bottom);
    cairo_stroke(cr);
    canvas.set_color(kInk);
    canvas.text(X(t.values[i]), bottom + 10.0, t.labels[i], kTextSize, Align::Center);
  }
  canvas.text(0.5 * (left + right), bottom + 21.0, bars.value_label, kLabelSize, Align::Center);

  const size_t n = bars.labels.size();
  const double row = n ? (bottom - top) / static_cast<double>(n) : 0.0;
  for (size_t i = 0; i < n; ++i) {
    const double cy = top + (static_cast<double>(i) + 0.5) * row;
    const double v = i < bars.values.size() && std::isfinite(bars.values[i]) ? bars.values[i] : 0.0;
    canvas.set_color(v < 0.0 ? palette(1) : palette(0), 0.85);
    const double h = std::min(12.0, 0.7 * row);
    cairo_rectangle(cr, std::min(X(0.0), X(v)), cy - 0.5 * h, std::abs(X(v) - X(0.0)), h);
    cairo_fill(cr);
    canvas.set_color(kInk);
    canvas.text(left - 4.0, cy + 2.7, canvas.fit(bars.labels[i], left - x - 8.0, kTextSize), kTextSize, Align::Right);
    const bool past_right = v >= 0.0;
    canvas.text(X(v) + (past_right ? 3.0 : -3.0), cy + 2.7, value_text(v), kTextSize - 0.5,
                past_right ? Align::Left : Align::Right);
  }
  canvas.set_color(kInk);
  cairo_set_line_width(cr, 0.8);
  cairo_rectangle(cr, left, top, right - left, bottom - top);
  cairo_stroke(cr);
}

}  // namespace report
