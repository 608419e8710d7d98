#include "study_report/scatter_section.h"

#include "study_report/study_columns.h"

namespace study_report {

report::Section scatter_section(const StudyResults& res) {
  report::Section s{"scatter", "Responses against factors", {}, true};
  const auto& spec = res.spec;
  for (size_t r = 0; r < spec.responses.size(); ++r) {
    const std::vector<std::optional<double>> y = response_values(res, r);
    for (size_t j = 0; j < spec.factors.size(); ++j) {
      const std::vector<double> x = factor_coordinates(res, j);
      report::Series points{"points that finished", {}, {}, report::palette(0)};
      points.markers = true;
      for (size_t i = 0; i < y.size(); ++i)
        if (y[i]) points.x.push_back(x[i]), points.y.push_back(*y[i]);
      if (points.x.empty()) continue;
      report::PlotSpec plot{spec.responses[r].name + " against " + spec.factors[j].name, factor_axis(res, j),
                            response_axis(res, r), {points}, false};
      report::Figure f{"scatter_r" + std::to_string(r) + "_f" + std::to_string(j),
                       spec.responses[r].name + " of each point that finished against " + spec.factors[j].name + " (" +
                           std::to_string(points.x.size()) + " of " + std::to_string(y.size()) + " points).",
                       plot};
      f.height = 175.0;
      s.blocks.push_back(f);
    }
  }
  if (s.blocks.empty()) s.blocks.push_back(report::Paragraph{"No point has a numeric response to plot.", report::Style::Note});
  return s;
}

}  // namespace study_report
