#pragma once
// What a figure shows, independent of where it is drawn (SVG for the HTML, a PDF page region).
// Values are already in display units (ms, g, kN ...); the builder converts, the drawing does not.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace report {

struct Rgb {
  double r = 0.0, g = 0.0, b = 0.0;
};

enum class Dash { Solid, Dashed, Dotted };

// What a curve is: the interactive report's toggles show or hide the simulated and the test curves.
enum class SeriesRole { Simulation, Test, Reference };  // Reference: a limit, a minimum pulse

struct Series {
  std::string label;  // legend entry
  std::vector<double> x, y;
  Rgb color;
  Dash dash = Dash::Solid;
  double width = 1.3;   // pt
  bool filled = false;  // a closed area drawn lightly behind the curves (a minimum-pulse triangle)
  bool markers = false; // each point a dot, none joined (a scatter of study points)
  SeriesRole role = SeriesRole::Simulation;
};

// A time-history (x-y) plot with a legend below the axes.
struct PlotSpec {
  std::string title;
  std::string x_label;  // "Time [ms]"
  std::string y_label;  // "Acceleration [g]"
  std::vector<Series> series;
  bool include_zero = true;  // y axis always shows 0
};

// One beam of the seat in 2-D side projection (x forward, z up), mm or in.
struct ShapeBeam {
  int element = 0;
  std::vector<Eigen::Vector2d> points;
  double value = 0.0;  // coloured by this (plastic strain, %)
  bool absorber = false;
};

// The deformed seat: initial shape in light grey behind the final one coloured by `value`.
struct ShapeSpec {
  std::string title;
  std::string x_label;  // "x (forward) [mm]"
  std::string y_label;  // "z (up) [mm]"
  std::string color_label;  // "max plastic strain [%]"
  std::vector<ShapeBeam> initial;
  std::vector<ShapeBeam> final;
  double color_max = 0.0;  // value of the top of the colour bar (0: all one colour)
  bool label_elements = true;
};

// A side view at equal scale on both axes (x forward, z up): polylines such as the outline of the
// seat in front and the head's path and outlines, each with its colour and dash. Series with an
// empty label are drawn but not listed in the legend (the legend is at the right of the view).
struct PathSpec {
  std::string title;
  std::string x_label;  // "x (forward) [in]"
  std::string y_label;  // "z (up) [in]"
  std::vector<Series> lines;
};

// Horizontal bars from zero, one per label, top to bottom (a study's main effects and
// sensitivities): negative bars in one colour, positive in another, the value beside each.
struct BarSpec {
  std::string title;
  std::string value_label;  // the value axis: "lumbar − mean [lbf]"
  std::vector<std::string> labels;
  std::vector<double> values;
};

struct Figure {
  std::string id;       // file stem of report_assets/<id>.svg; unique in a report
  std::string caption;  // under the figure
  std::variant<PlotSpec, ShapeSpec, PathSpec, BarSpec> body;
  double width = 495.0;   // pt (the A4 text width with 18 mm margins)
  double height = 215.0;  // pt (three figures fit one A4 page)
};

// Okabe-Ito colours (distinguishable with colour-vision deficiency), then darker extras.
Rgb palette(int index);

}  // namespace report
