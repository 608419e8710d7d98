#include "study_report/surface_section.h"

#include <algorithm>
#include <cstdio>
#include <numeric>

#include "sim/study/response_surface.h"
#include "study_report/study_columns.h"

namespace study_report {
namespace {

using sim::study::ResponseSurface;

// How far the surface moves along factor j over the points' span, the others at their middle.
double reach(const ResponseSurface& fit, size_t j) {
  double lo = 1e300, hi = -1e300;
  for (int k = 0; k <= 20; ++k) {
    std::vector<double> x = fit.mid;
    x[j] += fit.half[j] * (k / 10.0 - 1.0);
    lo = std::min(lo, fit(x)), hi = std::max(hi, fit(x));
  }
  return hi - lo;
}

// "c0*c1" -> "E·I" (coded): the terms with the factors' names.
std::string term_name(const StudyResults& res, std::string term) {
  if (term == "1") return "1 (intercept)";
  std::string out;
  for (size_t at = 0; at < term.size(); ++at) {
    if (term[at] != 'c') {
      out += term[at] == '*' ? std::string("·") : std::string(1, term[at]);
      continue;
    }
    size_t end = at + 1;
    while (end < term.size() && std::isdigit(static_cast<unsigned char>(term[end]))) ++end;
    out += res.spec.factors[std::stoul(term.substr(at + 1, end - at - 1))].name;
    at = end - 1;
  }
  return out;
}

// The coding of the factors, as a paragraph: a caption does not wrap, and a list of them may be long.
report::Paragraph coding_note(const StudyResults& res, const ResponseSurface& fit) {
  std::string coding;
  for (size_t j = 0; j < fit.mid.size(); ++j)
    coding += (j ? ", " : "") + res.spec.factors[j].name + " = " + number_text(fit.mid[j]) + " ± " + number_text(fit.half[j]);
  return {"Each factor is coded to span −1 … 1 over the points: " + coding + ".", report::Style::Note};
}

report::Table coefficient_table(const StudyResults& res, size_t r, const ResponseSurface& fit) {
  report::Table t;
  t.caption = "Coefficients of " + res.spec.responses[r].name + " in coded factors";
  t.header = {"Term", "Coefficient"};
  t.widths = {2.0, 1.0};
  t.numeric = {false, true};
  for (size_t k = 0; k < fit.terms.size(); ++k)
    t.rows.push_back({{term_name(res, fit.terms[k])}, {number_text(fit.coefficients[k])}});
  return t;
}

report::Figure surface_plot(const StudyResults& res, size_t r, const ResponseSurface& fit) {
  std::vector<size_t> order(fit.mid.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return reach(fit, a) > reach(fit, b); });
  const size_t a = order[0];
  const std::string& name_a = res.spec.factors[a].name;
  report::PlotSpec plot{"Fitted " + res.spec.responses[r].name + " against " + name_a, factor_axis(res, a),
                        response_axis(res, r), {}, false};
  const std::vector<double> sides = order.size() > 1 ? std::vector<double>{-1.0, 0.0, 1.0} : std::vector<double>{0.0};
  for (size_t k = 0; k < sides.size(); ++k) {
    std::vector<double> x = fit.mid;
    std::string label = "surface";
    if (order.size() > 1) {
      x[order[1]] += sides[k] * fit.half[order[1]];
      label += ", " + res.spec.factors[order[1]].name + " = " + number_text(x[order[1]]);
    }
    report::Series curve{label, {}, {}, report::palette(static_cast<int>(k) + 1)};
    for (int i = 0; i <= 40; ++i) {
      x[a] = fit.mid[a] + fit.half[a] * (i / 20.0 - 1.0);
      curve.x.push_back(x[a]), curve.y.push_back(fit(x));
    }
    plot.series.push_back(curve);
  }
  report::Series points{"points", {}, {}, report::palette(0)};
  points.markers = true;
  const std::vector<std::optional<double>> y = response_values(res, r);
  for (size_t i = 0; i < y.size(); ++i)
    if (y[i]) points.x.push_back(*res.points[i].numbers[a]), points.y.push_back(*y[i]);
  plot.series.push_back(points);
  const std::string second = order.size() > 1 ? " at three values of " + res.spec.factors[order[1]].name : "";
  return {"surface_r" + std::to_string(r), "The quadratic surface along " + name_a + second +
          " (the factors it moves most; any others at their middle), and the points.", plot};
}

// Six decimals: a fit of R² 0.99996 is not a perfect one.
std::string r2_text(double r2) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6f", r2);
  return buffer;
}

}  // namespace

report::Section surface_section(const StudyResults& res) {
  report::Section s{"surface", "Quadratic response surfaces", {}, true};
  const bool numeric = [&] {
    for (size_t j = 0; j < res.spec.factors.size(); ++j)
      if (!numeric_factor(res, j)) return false;
    return true;
  }();
  for (size_t r = 0; numeric && r < res.spec.responses.size(); ++r) {
    const Samples samples = numeric_samples(res, r);
    const auto fit = sim::study::fit_quadratic(samples.x, samples.y);
    if (!fit) continue;
    s.blocks.push_back(report::Paragraph{res.spec.responses[r].name + ": R² = " + r2_text(fit->r2) + " over " +
                                         std::to_string(samples.y.size()) + " points.", report::Style::Strong});
    s.blocks.push_back(surface_plot(res, r, *fit));
    s.blocks.push_back(coding_note(res, *fit));
    s.blocks.push_back(coefficient_table(res, r, *fit));
  }
  if (s.blocks.empty())
    s.blocks.push_back(report::Paragraph{numeric ? "Too few points, or a factor that does not vary, for a quadratic surface."
                                                 : "No surface: a factor is not a number (occupant files, test names).",
                                         report::Style::Note});
  return s;
}

}  // namespace study_report
