// A side view at equal scale (the head path over the seat in front): grid, polylines, and a legend
// at the right of the view, so that no label covers the drawing.
#include <algorithm>
#include <cmath>
#include <limits>

#include "report/plot_draw.h"
#include "report/plot_equal_scale.h"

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
  canvas.set_color(kInk);
  canvas.text(x + 2.0, y + 12.0, path.title, 9.5, Align::Left, true);
  const double top = y + 24.0;
  const EqualScaleAxes axes = draw_equal_scale_axes(canvas, {xlo, xhi, ylo, yhi}, x + 48.0, x + width - kLegendWidth - 12.0,
                                                    top, y + height - 30.0, path.x_label, path.y_label, x + 10.0);
  auto X = [&](double v) { return axes.X(v); };
  auto Y = [&](double v) { return axes.Y(v); };

  cairo_save(cr);
  axes.clip(canvas);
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
