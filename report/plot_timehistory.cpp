// Time-history plot: axes with nice ticks and units, grid, curves clipped to the axes, legend
// below the axes (never over the data).
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <vector>

#include "report/plot_draw.h"
#include "report/plot_ticks.h"

namespace report {
namespace {

constexpr double kTitleSize = 9.5;
constexpr double kTickSize = 7.5;
constexpr double kLabelSize = 8.0;
constexpr double kLegendSize = 7.5;
constexpr double kLegendRow = 11.0;
constexpr double kLegendSample = 20.0;
const Rgb kInk{0.15, 0.15, 0.15};
const Rgb kGrid{0.86, 0.86, 0.86};

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool empty() const { return !(lo <= hi); }
};

// Legend entries on a grid of equal columns, in series order, row by row; an entry wider than a
// column (a criterion limit's long label) spans as many columns as it needs, so that one long
// label does not force every entry into a row of its own.
struct LegendLayout {
  struct Place {
    int column = 0, row = 0, span = 1;
  };
  std::vector<Place> places;  // one per series
  double column_width = 0.0;
  double height = 0.0;
};

LegendLayout layout_legend(const Canvas& canvas, const PlotSpec& plot, double width) {
  LegendLayout l;
  if (plot.series.empty()) return l;
  std::vector<double> entry;
  double widest = 0.0, widest_short = 0.0;
  for (const Series& s : plot.series) {
    entry.push_back(canvas.text_width(s.label, kLegendSize) + kLegendSample + 14.0);
    widest = std::max(widest, entry.back());
    if (entry.back() <= 0.5 * width) widest_short = std::max(widest_short, entry.back());
  }
  l.column_width = std::min(width, widest_short > 0.0 ? widest_short : widest);
  const int columns = std::max(1, static_cast<int>(width / l.column_width));
  int column = 0, row = 0;
  for (double w : entry) {
    const int span = std::min(columns, std::max(1, static_cast<int>(std::ceil(w / l.column_width - 1e-9))));
    if (column + span > columns) column = 0, ++row;
    l.places.push_back({column, row, span});
    column += span;
  }
  l.height = (row + 1) * kLegendRow + 6.0;
  return l;
}

// One study point of a scatter: a dot with a white rim, so that points on top of each other and
// on a curve stay visible.
void draw_marker(cairo_t* cr, double px, double py) {
  cairo_new_sub_path(cr);
  cairo_arc(cr, px, py, 2.6, 0.0, 2.0 * M_PI);
  cairo_fill_preserve(cr);
  cairo_save(cr);
  cairo_set_source_rgb(cr, 1.0, 1.0, 1.0);
  cairo_set_line_width(cr, 0.5);
  cairo_stroke(cr);
  cairo_restore(cr);
}

void draw_markers(Canvas& canvas, const Series& s, const std::function<double(double)>& X,
                  const std::function<double(double)>& Y) {
  canvas.set_color(s.color);
  for (size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i)
    if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) draw_marker(canvas.cr(), X(s.x[i]), Y(s.y[i]));
}

// Labels that do not fit their column are shortened with an ellipsis (Canvas::fit: linear in
// the label, where dropping a character at a time and measuring the rest was quadratic).
std::string fit_label(const Canvas& canvas, const std::string& label, double width) {
  return canvas.fit(label, width, kLegendSize);
}

void draw_legend(Canvas& canvas, const PlotSpec& plot, const LegendLayout& l, double x, double y) {
  cairo_t* cr = canvas.cr();
  for (size_t i = 0; i < plot.series.size(); ++i) {
    const Series& s = plot.series[i];
    const LegendLayout::Place& at = l.places[i];
    const double cx = x + at.column * l.column_width;
    const double cy = y + at.row * kLegendRow + kLegendRow - 3.0;
    if (s.filled) {
      canvas.set_color(s.color, 0.25);
      cairo_rectangle(cr, cx, cy - 6.0, kLegendSample - 4.0, 7.0);
      cairo_fill(cr);
    } else if (s.markers) {
      canvas.set_color(s.color);
      draw_marker(cr, cx + 0.5 * (kLegendSample - 4.0), cy - 3.0);
    } else {
      canvas.set_color(s.color);
      canvas.set_dash(s.dash, std::max(1.2, s.width));
      cairo_move_to(cr, cx, cy - 3.0);
      cairo_line_to(cr, cx + kLegendSample - 4.0, cy - 3.0);
      cairo_stroke(cr);
    }
    canvas.set_color(kInk);
    canvas.text(cx + kLegendSample, cy, fit_label(canvas, s.label, at.span * l.column_width - kLegendSample - 6.0), kLegendSize);
  }
  cairo_set_dash(cr, nullptr, 0, 0.0);
}

}  // namespace

std::vector<std::pair<double, double>> thin_series(const Series& s, double x_lo, double x_hi, int columns) {
  std::vector<std::pair<double, double>> out;
  const size_t n = std::min(s.x.size(), s.y.size());
  if (s.filled || n <= static_cast<size_t>(4 * columns) || !(x_hi > x_lo)) {
    for (size_t i = 0; i < n; ++i) out.emplace_back(s.x[i], s.y[i]);
    return out;
  }
  int current = std::numeric_limits<int>::min();
  size_t i_min = 0, i_max = 0;
  auto emit = [&] {
    if (current == std::numeric_limits<int>::min()) return;
    const size_t a = std::min(i_min, i_max), b = std::max(i_min, i_max);
    out.emplace_back(s.x[a], s.y[a]);
    if (b != a) out.emplace_back(s.x[b], s.y[b]);
  };
  for (size_t i = 0; i < n; ++i) {
    if (!std::isfinite(s.y[i])) continue;
    const int col = static_cast<int>(std::floor((s.x[i] - x_lo) / (x_hi - x_lo) * columns));
    if (col != current) {
      emit();
      current = col;
      i_min = i_max = i;
    } else {
      if (s.y[i] < s.y[i_min]) i_min = i;
      if (s.y[i] > s.y[i_max]) i_max = i;
    }
  }
  emit();
  return out;
}

// The value of a horizontal line (a limit, a reference level): a series constant over at least
// two points.
std::optional<double> level_of(const Series& s) {
  if (s.y.size() < 2 || !std::isfinite(s.y.front())) return std::nullopt;
  for (double v : s.y)
    if (v != s.y.front()) return std::nullopt;
  return s.y.front();
}

void draw_plot(Canvas& canvas, double x, double y, double width, double height, const PlotSpec& plot) {
  cairo_t* cr = canvas.cr();
  Range xr, yr;
  for (const Series& s : plot.series) {
    for (double v : s.x) xr.add(v);
    for (double v : s.y) yr.add(v);
  }
  if (xr.empty()) xr.lo = 0.0, xr.hi = 1.0;
  if (yr.empty()) yr.lo = 0.0, yr.hi = 1.0;
  // Dots on the data range's edge would be cut in half by the frame: a scatter gets a margin.
  if (std::any_of(plot.series.begin(), plot.series.end(), [](const Series& s) { return s.markers; })) {
    const double dx = 0.04 * (xr.hi - xr.lo), dy = 0.04 * (yr.hi - yr.lo);
    xr.lo -= dx, xr.hi += dx, yr.lo -= dy, yr.hi += dy;
  }
  if (plot.include_zero) yr.add(0.0);
  const Ticks xt = nice_ticks(xr.lo, xr.hi, 8);
  std::vector<double> levels;
  for (const Series& s : plot.series)
    if (const std::optional<double> v = level_of(s)) levels.push_back(*v);
  const Ticks yt = nice_ticks_holding(yr.lo, yr.hi, levels, 6);

  double tick_w = 0.0;
  for (const std::string& label : yt.labels) tick_w = std::max(tick_w, canvas.text_width(label, kTickSize));
  const double left = x + 14.0 + tick_w + 6.0;
  // The last x tick's label is centred on the frame's right edge: room for its half.
  const double right = x + width - std::max(8.0, 0.5 * canvas.text_width(xt.labels.back(), kTickSize) + 2.0);
  const LegendLayout legend = layout_legend(canvas, plot, width - 16.0);
  const double top = y + 22.0;
  const double bottom = y + height - legend.height - 28.0;
  const double pw = right - left, ph = bottom - top;
  auto X = [&](double v) { return left + (v - xt.lo) / (xt.hi - xt.lo) * pw; };
  auto Y = [&](double v) { return bottom - (v - yt.lo) / (yt.hi - yt.lo) * ph; };

  canvas.set_color(kInk);
  canvas.text(x + 2.0, y + 12.0, plot.title, kTitleSize, Align::Left, true);

  // Grid and ticks.
  cairo_set_line_width(cr, 0.5);
  cairo_set_dash(cr, nullptr, 0, 0.0);
  for (size_t i = 0; i < xt.values.size(); ++i) {
    const double px = X(xt.values[i]);
    canvas.set_color(kGrid);
    cairo_move_to(cr, px, top);
    cairo_line_to(cr, px, bottom);
    cairo_stroke(cr);
    canvas.set_color(kInk);
    canvas.text(px, bottom + 10.0, xt.labels[i], kTickSize, Align::Center);
  }
  for (size_t i = 0; i < yt.values.size(); ++i) {
    const double py = Y(yt.values[i]);
    canvas.set_color(yt.values[i] == 0.0 ? Rgb{0.55, 0.55, 0.55} : kGrid);
    cairo_move_to(cr, left, py);
    cairo_line_to(cr, right, py);
    cairo_stroke(cr);
    canvas.set_color(kInk);
    canvas.text(left - 4.0, py + 2.7, yt.labels[i], kTickSize, Align::Right);
  }
  canvas.set_color(kInk);
  cairo_set_line_width(cr, 0.8);
  cairo_rectangle(cr, left, top, pw, ph);
  cairo_stroke(cr);
  canvas.text(left + 0.5 * pw, bottom + 21.0, plot.x_label, kLabelSize, Align::Center);
  canvas.text(x + 9.0, top + 0.5 * ph, plot.y_label, kLabelSize, Align::Center, false, true);

  // Curves, clipped to the axes: filled areas first, then lines in legend order.
  cairo_save(cr);
  cairo_rectangle(cr, left, top, pw, ph);
  cairo_clip(cr);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  const int columns = static_cast<int>(pw);
  for (int pass = 0; pass < 2; ++pass) {
    for (const Series& s : plot.series) {
      if (s.filled != (pass == 0)) continue;
      if (s.markers) {
        draw_markers(canvas, s, X, Y);
        continue;
      }
      const auto pts = thin_series(s, xt.lo, xt.hi, columns);
      if (pts.size() < 2) continue;
      cairo_new_path(cr);
      bool pen_down = false;
      for (const auto& [vx, vy] : pts) {
        if (!std::isfinite(vx) || !std::isfinite(vy)) {
          pen_down = false;
          continue;
        }
        if (pen_down) cairo_line_to(cr, X(vx), Y(vy));
        else cairo_move_to(cr, X(vx), Y(vy));
        pen_down = true;
      }
      if (s.filled) {
        cairo_close_path(cr);
        canvas.set_color(s.color, 0.22);
        cairo_fill_preserve(cr);
        canvas.set_color(s.color, 0.7);
        canvas.set_dash(Dash::Solid, 0.8);
        cairo_stroke(cr);
      } else {
        canvas.set_color(s.color);
        canvas.set_dash(s.dash, s.width);
        cairo_stroke(cr);
      }
    }
  }
  cairo_restore(cr);
  cairo_set_dash(cr, nullptr, 0, 0.0);
  draw_legend(canvas, plot, legend, x + 8.0, bottom + 28.0);
}

void draw_figure(Canvas& canvas, double x, double y, const Figure& figure) {
  if (const auto* p = std::get_if<PlotSpec>(&figure.body)) draw_plot(canvas, x, y, figure.width, figure.height, *p);
  else if (const auto* sh = std::get_if<ShapeSpec>(&figure.body)) draw_shape(canvas, x, y, figure.width, figure.height, *sh);
  else if (const auto* b = std::get_if<BarSpec>(&figure.body)) draw_bars(canvas, x, y, figure.width, figure.height, *b);
  else draw_path(canvas, x, y, figure.width, figure.height, std::get<PathSpec>(figure.body));
}

}  // namespace report
