#pragma once
// Draws a Figure into the rectangle (x, y, width, height) of a Canvas: the one drawing code behind
// the SVG files and the PDF pages.
#include <utility>
#include <vector>

#include "report/plot_canvas.h"
#include "report/plot_figure.h"

namespace report {

void draw_plot(Canvas& canvas, double x, double y, double width, double height, const PlotSpec& plot);
void draw_shape(Canvas& canvas, double x, double y, double width, double height, const ShapeSpec& shape);
void draw_path(Canvas& canvas, double x, double y, double width, double height, const PathSpec& path);
void draw_bars(Canvas& canvas, double x, double y, double width, double height, const BarSpec& bars);
void draw_figure(Canvas& canvas, double x, double y, const Figure& figure);

// The polyline of a series as drawn: at most two points (the min and the max, in time order) per
// output column when the series has more than 4 points per column, so peaks survive and files
// stay small. Filled series and short series come back unchanged.
std::vector<std::pair<double, double>> thin_series(const Series& s, double x_lo, double x_hi, int columns);

}  // namespace report
