#include "report/plot_equal_scale.h"

#include <algorithm>

namespace report {
namespace {

const Rgb kInk{0.15, 0.15, 0.15};
const Rgb kGrid{0.88, 0.88, 0.88};

void grid_line(Canvas& canvas, double x0, double y0, double x1, double y1) {
  canvas.set_color(kGrid);
  cairo_move_to(canvas.cr(), x0, y0);
  cairo_line_to(canvas.cr(), x1, y1);
  cairo_stroke(canvas.cr());
  canvas.set_color(kInk);
}

}  // namespace

void EqualScaleAxes::clip(Canvas& canvas) const {
  cairo_rectangle(canvas.cr(), X(xt.lo), Y(yt.hi), (xt.hi - xt.lo) * scale, (yt.hi - yt.lo) * scale);
  cairo_clip(canvas.cr());
}

EqualScaleAxes draw_equal_scale_axes(Canvas& canvas, DataBounds b, double left, double right, double top, double bottom,
                                     const std::string& x_label, const std::string& y_label, double y_label_x) {
  if (!(b.xlo <= b.xhi)) b = {0.0, 1.0, 0.0, 1.0};
  // Equal scale: the tighter range widened so that both span the box in the same proportion.
  const double span = std::max((b.xhi - b.xlo) / (right - left), (b.yhi - b.ylo) / (bottom - top)) * 1.08;
  const double cx = 0.5 * (b.xlo + b.xhi), cy = 0.5 * (b.ylo + b.yhi);
  EqualScaleAxes a;
  a.xt = nice_ticks(cx - 0.5 * span * (right - left), cx + 0.5 * span * (right - left), 7);
  a.yt = nice_ticks(cy - 0.5 * span * (bottom - top), cy + 0.5 * span * (bottom - top), 5);
  // One scale from the wider of the tick ranges keeps the aspect ratio exact.
  a.scale = std::min((right - left) / (a.xt.hi - a.xt.lo), (bottom - top) / (a.yt.hi - a.yt.lo));
  a.x0 = left + 0.5 * ((right - left) - a.scale * (a.xt.hi - a.xt.lo));
  a.y0 = bottom - 0.5 * ((bottom - top) - a.scale * (a.yt.hi - a.yt.lo));

  cairo_t* cr = canvas.cr();
  cairo_set_line_width(cr, 0.5);
  for (size_t i = 0; i < a.xt.values.size(); ++i) {
    grid_line(canvas, a.X(a.xt.values[i]), a.Y(a.yt.lo), a.X(a.xt.values[i]), a.Y(a.yt.hi));
    canvas.text(a.X(a.xt.values[i]), a.Y(a.yt.lo) + 10.0, a.xt.labels[i], 7.5, Align::Center);
  }
  for (size_t i = 0; i < a.yt.values.size(); ++i) {
    grid_line(canvas, a.X(a.xt.lo), a.Y(a.yt.values[i]), a.X(a.xt.hi), a.Y(a.yt.values[i]));
    canvas.text(a.X(a.xt.lo) - 4.0, a.Y(a.yt.values[i]) + 2.7, a.yt.labels[i], 7.5, Align::Right);
  }
  canvas.set_color(kInk);
  cairo_set_line_width(cr, 0.8);
  cairo_rectangle(cr, a.X(a.xt.lo), a.Y(a.yt.hi), (a.xt.hi - a.xt.lo) * a.scale, (a.yt.hi - a.yt.lo) * a.scale);
  cairo_stroke(cr);
  canvas.text(0.5 * (a.X(a.xt.lo) + a.X(a.xt.hi)), a.Y(a.yt.lo) + 21.0, x_label, 8.0, Align::Center);
  canvas.text(y_label_x, 0.5 * (a.Y(a.yt.lo) + a.Y(a.yt.hi)), y_label, 8.0, Align::Center, false, true);
  return a;
}

}  // namespace report
