#pragma once
// Axes at equal scale in both directions, for side views (the deformed seat, the head path over
// the seat in front): the data range widened to the box's proportions, nice ticks, grid, frame
// and axis labels. The caller draws its title and what goes inside.
#include <string>

#include "report/plot_canvas.h"
#include "report/plot_ticks.h"

namespace report {

// Data bounds (any order of growth; an empty box, lo > hi, is drawn as [0, 1]²).
struct DataBounds {
  double xlo, xhi, ylo, yhi;
};

// Page coordinates of data points on the axes drawn.
struct EqualScaleAxes {
  Ticks xt, yt;
  double x0 = 0.0, y0 = 0.0, scale = 1.0;  // page point of (xt.lo, yt.lo), pt per data unit
  double X(double v) const { return x0 + (v - xt.lo) * scale; }
  double Y(double v) const { return y0 - (v - yt.lo) * scale; }
  // Clips the canvas to the frame (inside a cairo_save / cairo_restore of the caller's).
  void clip(Canvas& canvas) const;
};

// Draws the grid, tick labels, frame and the axis labels of data `bounds` fitted at one scale into
// the box [left, right] × [top, bottom]; the y label is centred at x = y_label_x.
EqualScaleAxes draw_equal_scale_axes(Canvas& canvas, DataBounds bounds, double left, double right, double top,
                                     double bottom, const std::string& x_label, const std::string& y_label,
                                     double y_label_x);

}  // namespace report
