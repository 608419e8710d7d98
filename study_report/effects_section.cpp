#include "study_report/effects_section.h"

#include "sim/study/main_effects.h"
#include "study_report/study_columns.h"

namespace study_report {
namespace {

report::Figure bars(const std::string& id, const std::string& caption, report::BarSpec spec) {
  report::Figure f{id, caption, {}};
  f.height = 62.0 + 15.0 * static_cast<double>(spec.labels.size());
  f.body = std::move(spec);
  return f;
}

void level_figures(const StudyResults& res, size_t r, std::vector<report::Block>* out) {
  std::vector<std::vector<std::string>> labels;
  for (const auto& p : res.points) labels.push_back(p.labels);
  const std::vector<sim::study::LevelEffect> effects = sim::study::level_effects(labels, response_values(res, r));
  const std::string name = res.spec.responses[r].name, axis = response_axis(res, r);
  report::BarSpec main{"Main effects on " + name, "mean at the level − grand mean: " + axis, {}, {}};
  report::BarSpec sensitivity{"Sensitivity of " + name, "range of the level means: " + axis, {}, {}};
  for (size_t j = 0; j < effects.size(); ++j) {
    const std::string& factor = res.spec.factors[j].name;
    for (size_t k = 0; k < effects[j].levels.size(); ++k) {
      main.labels.push_back(factor + " = " + (effects[j].levels[k].empty() ? "deck" : effects[j].levels[k]));
      main.values.push_back(effects[j].effects[k]);
    }
    sensitivity.labels.push_back(factor);
    sensitivity.values.push_back(effects[j].sensitivity);
  }
  out->push_back(bars("effects_r" + std::to_string(r), "Mean of " + name + " over the points at each level of each "
                      "factor, minus the mean over all points that finished.", main));
  out->push_back(bars("sensitivity_r" + std::to_string(r), "How far " + name + " moves between the levels of each "
                      "factor: the largest level mean minus the smallest.", sensitivity));
}

void continuous_figures(const StudyResults& res, size_t r, std::vector<report::Block>* out) {
  const Samples samples = numeric_samples(res, r);
  const std::string name = res.spec.responses[r].name;
  const auto src = sim::study::standardised_coefficients(samples.x, samples.y);
  if (!src) {
    out->push_back(report::Paragraph{name + ": too few points, or a constant response, for regression coefficients.",
                                     report::Style::Note});
    return;
  }
  report::BarSpec main{"Standardised regression coefficients of " + name, "b·sd(factor)/sd(" + name + ") [-]", {}, *src};
  report::BarSpec share{"Sensitivity of " + name, "SRC² (share of the variance, linear model) [-]", {}, {}};
  for (size_t j = 0; j < src->size(); ++j) {
    main.labels.push_back(res.spec.factors[j].name);
    share.labels.push_back(res.spec.factors[j].name);
    share.values.push_back((*src)[j] * (*src)[j]);
  }
  out->push_back(bars("effects_r" + std::to_string(r), "Change of " + name + ", in its standard deviations, per "
                      "standard deviation of each factor (linear least squares).", main));
  out->push_back(bars("sensitivity_r" + std::to_string(r), "Share of the variance of " + name + " each factor "
                      "explains in the linear model.", share));
}

}  // namespace

report::Section effects_section(const StudyResults& res) {
  report::Section s{"effects", "Main effects and sensitivities", {}, true};
  for (size_t r = 0; r < res.spec.responses.size(); ++r) {
    const auto y = response_values(res, r);
    if (std::none_of(y.begin(), y.end(), [](const auto& v) { return v.has_value(); })) continue;
    if (level_design(res.spec)) level_figures(res, r, &s.blocks);
    else continuous_figures(res, r, &s.blocks);
  }
  if (s.blocks.empty()) s.blocks.push_back(report::Paragraph{"No numeric response.", report::Style::Note});
  return s;
}

}  // namespace study_report
