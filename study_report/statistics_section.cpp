#include "study_report/statistics_section.h"

#include "sim/study/statistics.h"
#include "study_report/study_columns.h"

namespace study_report {

report::Section statistics_section(const StudyResults& res) {
  const bool monte_carlo = res.spec.design.type == sim::study::DesignType::MonteCarlo;
  report::Section s{"statistics", monte_carlo ? "Monte-Carlo statistics" : "Statistics", {}, false};
  report::Table t;
  t.caption = "Each numeric response over the points that finished (sd: sample, n − 1; quantiles: Hyndman-Fan 7)";
  t.header = {"Response", "n", "mean", "sd", "min", "5 %", "95 %", "max"};
  t.widths = {1.8, 0.5, 1, 1, 1, 1, 1, 1};
  t.numeric = {false, true, true, true, true, true, true, true};
  for (size_t r = 0; r < res.spec.responses.size(); ++r) {
    std::vector<double> y;
    for (const auto& v : response_values(res, r))
      if (v) y.push_back(*v);
    if (y.empty()) continue;
    const sim::study::Statistics st = sim::study::statistics_of(y);
    t.rows.push_back({{response_axis(res, r), report::Style::Strong}, {std::to_string(st.n)}, {number_text(st.mean)},
                      {number_text(st.sd)}, {number_text(st.min)}, {number_text(st.q05)}, {number_text(st.q95)},
                      {number_text(st.max)}});
  }
  if (t.rows.empty()) s.blocks.push_back(report::Paragraph{"No numeric response.", report::Style::Note});
  else s.blocks.push_back(t);
  return s;
}

}  // namespace study_report
