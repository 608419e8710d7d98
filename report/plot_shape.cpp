// The deformed seat in 2-D side projection: initial beams in light grey, deformed beams coloured
// by a value (max plastic strain) with a colour bar; equal scale on both axes.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "report/display_units.h"
#include "report/plot_draw.h"
#include "report/plot_equal_scale.h"

namespace report {
namespace {

const Rgb kInk{0.15, 0.15, 0.15};

// Blue (0) -> green -> yellow -> red (1), a perceptually ordered ramp that prints in grey too.
Rgb ramp(double u) {
  u = std::clamp(u, 0.0, 1.0);
  static const Rgb stops[] = {{0.19, 0.21, 0.58}, {0.13, 0.57, 0.55}, {0.55, 0.78, 0.25}, {0.99, 0.75, 0.17}, {0.80, 0.10, 0.10}};
  const double s = u * 4.0;
  const int i = std::min(3, static_cast<int>(s));
  const double f = s - i;
  const Rgb& a = stops[i];
  const Rgb& b = stops[i + 1];
  return {a.r + f * (b.r - a.r), a.g + f * (b.g - a.g), a.b + f * (b.b - a.b)};
}

}  // namespace

void draw_shape(Canvas& canvas, double x, double y, double width, double height, const ShapeSpec& shape) {
  cairo_t* cr = canvas.cr();
  double xlo = std::numeric_limits<double>::infinity(), xhi = -xlo, ylo = xlo, yhi = -xlo;
  for (const auto* set : {&shape.initial, &shape.final})
    for (const ShapeBeam& b : *set)
      for (const Eigen::Vector2d& p : b.points) {
        xlo = std::min(xlo, p.x()), xhi = std::max(xhi, p.x());
        ylo = std::min(ylo, p.y()), yhi = std::max(yhi, p.y());
      }
  canvas.set_color(kInk);
  canvas.text(x + 2.0, y + 12.0, shape.title, 9.5, Align::Left, true);
  const double bar_w = 60.0;
  const double top = y + 24.0, bottom = y + height - 30.0;
  const EqualScaleAxes axes = draw_equal_scale_axes(canvas, {xlo, xhi, ylo, yhi}, x + 48.0, x + width - bar_w - 10.0, top,
                                                    bottom, shape.x_label, shape.y_label, x + 10.0);
  auto X = [&](double v) { return axes.X(v); };
  auto Y = [&](double v) { return axes.Y(v); };

  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  auto stroke_beam = [&](const ShapeBeam& b) {
    cairo_new_path(cr);
    for (size_t i = 0; i < b.points.size(); ++i) {
      if (i == 0) cairo_move_to(cr, X(b.points[i].x()), Y(b.points[i].y()));
      else cairo_line_to(cr, X(b.points[i].x()), Y(b.points[i].y()));
    }
    cairo_stroke(cr);
  };
  for (const ShapeBeam& b : shape.initial) {
    canvas.set_color({0.72, 0.72, 0.72});
    canvas.set_dash(Dash::Dashed, 1.0);
    stroke_beam(b);
  }
  for (const ShapeBeam& b : shape.final) {
    canvas.set_color(shape.color_max > 0.0 ? ramp(b.value / shape.color_max) : ramp(0.0));
    canvas.set_dash(b.absorber ? Dash::Dotted : Dash::Solid, b.absorber ? 3.0 : 2.2);
    stroke_beam(b);
  }
  cairo_set_dash(cr, nullptr, 0, 0.0);
  if (shape.label_elements && shape.final.size() <= 60) {
    canvas.set_color(kInk);
    for (const ShapeBeam& b : shape.final) {
      if (b.points.empty()) continue;
      const Eigen::Vector2d& m = b.points[b.points.size() / 2];
      canvas.text(X(m.x()) + 2.0, Y(m.y()) - 2.0, std::to_string(b.element), 6.0);
    }
  }

  // Colour bar.
  const double bx = x + width - bar_w + 6.0, bt = top + 14.0, bh = std::max(40.0, bottom - top - 40.0);
  for (int i = 0; i < 50; ++i) {
    canvas.set_color(ramp(1.0 - i / 49.0));
    cairo_rectangle(cr, bx, bt + i * bh / 50.0, 10.0, bh / 50.0 + 0.3);
    cairo_fill(cr);
  }
  canvas.set_color(kInk);
  cairo_set_line_width(cr, 0.6);
  cairo_rectangle(cr, bx, bt, 10.0, bh);
  cairo_stroke(cr);
  canvas.text(bx + 13.0, bt + 3.0, format_number(shape.color_max, 3), 7.0);
  canvas.text(bx + 13.0, bt + bh + 2.0, "0", 7.0);
  canvas.text(bx - 4.0, bt + 0.5 * bh, shape.color_label, 7.0, Align::Center, false, true);
  if (!shape.initial.empty()) canvas.text(bx - 2.0, top + 4.0, "grey: initial", 6.5, Align::Left);
}

}  // namespace report
