// A side view at equal scale (the head path over the seat in front): grid, polylines, and a legend
// at the right of the view, so that no label covers the drawing.
#include <algorithm>
#include <cmath>
#include <limits>

#include "report/plot_draw.h"
#include "report/plot_ticks.h"

namespace report {
namespace {

const Rgb kInk{0.15, 0.15, 0.15};
constexpr double kLegendWidth = 150.0;  // pt
constexpr double kLegendSize = 7.5;

void stroke_line(Canvas& canvas, const Series& s, auto X, auto Y) {
  cairo_t* cr = canvas.cr();
  canvas.set_color(s.color);
  canvas.set_dash(s.dash, s.width);
  cairo_new_path(cr);
  bool pen_down = false;
  for (size_t i = 0; i < s.x.size(); ++i) {
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
      pen_down = false;
      continue;
    }
    if (pen_down) cairo_line_to(cr, X(s.x[i]), Y(s.y[i]));
    else cairo_move_to(cr, X(s.x[i]), Y(s.y[i]));
    pen_down = true;
  }
  cairo_stroke(cr);
}

}  // namespace

void draw_path(Canvas& canvas, double x, double y, double width, double height, const PathSpec& path) {
  cairo_t* cr = canvas.cr();
  double xlo = std::numeric_limits<double>::infinity(), xhi = -xlo, ylo = xlo, yhi = -xlo;
  for (const Series& s : path.lines)
    for (size_t i = 0; i < s.x.size(); ++i)
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) {
        xlo = std::min(xlo, s.x[i]), xhi = std::max(xhi, s.x[i]);
        ylo = std::min(ylo, s.y[i]), yhi = std::max(yhi, s.y[i]);
      }
  if (!(xlo <= xhi)) xlo = 0.0, xhi = 1.0, ylo = 0.0, yhi = 1.0;

  canvas.set_color(kInk);
  canvas.text(x + 2.0, y + 12.0, path.title, 9.5, Align::Left, true);
  const double left = x + 48.0, right = x + width - kLegendWidth - 12.0, top = y + 24.0, bottom = y + height - 30.0;
  // Equal scale: the tighter range widened so that both span the box in the same proportion.
  const double span = std::max((xhi - xlo) / (right - left), (yhi - ylo) / (bottom - top)) * 1.08;
  const double cx = 0.5 * (xlo + xhi), cy = 0.5 * (ylo + yhi);
  const Ticks xt = nice_ticks(cx - 0.5 * span * (right - left), cx + 0.5 * span * (right - left), 7);
  const Ticks yt = nice_ticks(cy - 0.5 * span * (bottom - top), cy + 0.5 * span * (bottom - top), 5);
  const double scale = std::min((right - left) / (xt.hi - xt.lo), (bottom - top) / (yt.hi - yt.lo));
  const double x0 = left + 0.5 * ((right - left) - scale * (xt.hi - xt.lo));
  const double y0 = bottom - 0.5 * ((bottom - top) - scale * (yt.hi - yt.lo));
  auto X = [&](double v) { return x0 + (v - xt.lo) * scale; };
  auto Y = [&](double v) { return y0 - (v - yt.lo) * scale; };

  cairo_set_line_width(cr, 0.5);
  for (size_t i = 0; i < xt.values.size(); ++i) {
    canvas.set_color({0.88, 0.88, 0.88});
    cairo_move_to(cr, X(xt.values[i]), Y(yt.lo));
    cairo_line_to(cr, X(xt.values[i]), Y(yt.hi));
    cairo_stroke(cr);
    canvas.set_color(kInk);
    canvas.text(X(xt.values[i]), Y(yt.lo) + 10.0, xt.labels[i], 7.5, Align::Center);
  }
  for (size_t i = 0; i < yt.values.size(); ++i) {
    canvas.set_color({0.88, 0.88, 0.88});
    cairo_move_to(cr, X(xt.lo), Y(yt.values[i]));
    cairo_line_to(cr, X(xt.hi), Y(yt.values[i]));
    cairo_stroke(cr);
    canvas.set_color(kInk);
    canvas.text(X(xt.lo) - 4.0, Y(yt.values[i]) + 2.7, yt.labels[i], 7.5, Align::Right);
  }
  canvas.set_color(kInk);
  cairo_set_line_width(cr, 0.8);
  cairo_rectangle(cr, X(xt.lo), Y(yt.hi), (xt.hi - xt.lo) * scale, (yt.hi - yt.lo) * scale);
  cairo_stroke(cr);
  canvas.text(0.5 * (X(xt.lo) + X(xt.hi)), Y(yt.lo) + 21.0, path.x_label, 8.0, Align::Center);
  canvas.text(x + 10.0, 0.5 * (Y(yt.lo) + Y(yt.hi)), path.y_label, 8.0, Align::Center, false, true);

  cairo_save(cr);
  cairo_rectangle(cr, X(xt.lo), Y(yt.hi), (xt.hi - xt.lo) * scale, (yt.hi - yt.lo) * scale);
  cairo_clip(cr);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (const Series& s : path.lines) stroke_line(canvas, s, X, Y);
  cairo_restore(cr);
  cairo_set_dash(cr, nullptr, 0, 0.0);

  // Legend at the right, one entry a row, wrapped to its column.
  double ly = top + 8.0;
  const double lx = x + width - kLegendWidth;
  for (const Series& s : path.lines) {
    if (s.label.empty()) continue;
    canvas.set_color(s.color);
    canvas.set_dash(s.dash, std::max(1.0, s.width));
    cairo_move_to(cr, lx, ly - 2.5);
    cairo_line_to(cr, lx + 18.0, ly - 2.5);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0.0);
    canvas.set_color(kInk);
    for (const std::string& line : canvas.wrap(s.label, kLegendWidth - 24.0, kLegendSize)) {
      canvas.text(lx + 22.0, ly, line, kLegendSize);
      ly += 9.5;
    }
    ly += 3.0;
  }
}

}  // namespace report
