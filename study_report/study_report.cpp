#include "study_report/study_report.h"

#include "report/report.h"
#include "seatsim/version.h"
#include "study_report/design_table.h"
#include "study_report/effects_section.h"
#include "study_report/envelope_section.h"
#include "study_report/scatter_section.h"
#include "study_report/statistics_section.h"
#include "study_report/surface_section.h"

namespace study_report {
namespace {

using sim::study::DesignType;

const char* design_words(DesignType t) {
  switch (t) {
    case DesignType::FullFactorial: return "full-factorial";
    case DesignType::OneAtATime: return "one-at-a-time";
    case DesignType::LatinHypercube: return "Latin-hypercube";
    case DesignType::CentralComposite: return "central-composite";
    case DesignType::MonteCarlo: return "Monte-Carlo";
    case DesignType::CertificationMatrix: return "certification-matrix";
  }
  return "";
}

// What each factor sets and the values it takes.
report::Table factor_table(const StudyResults& res) {
  report::Table t;
  t.caption = "Factors: the deck key each sets (as `seatsim run --set` takes it) and its values";
  t.header = {"Factor", "Deck key", "Values"};
  t.widths = {1.0, 1.6, 3.0};
  t.numeric = {false, false, false};
  for (const sim::study::Factor& f : res.spec.factors) {
    std::string values;
    const std::vector<std::string>& shown = f.labels.empty() ? f.levels : f.labels;
    for (const std::string& v : shown) values += (values.empty() ? "" : ", ") + v;
    if (f.range) values = "range " + std::to_string(f.range->first) + " … " + std::to_string(f.range->second);
    if (f.distribution) values = f.distribution->kind == sim::study::Distribution::Kind::Normal ? "normal" : "uniform";
    t.rows.push_back({{f.name, report::Style::Strong}, {f.key}, {values}});
  }
  return t;
}

report::Section summary_section(const StudyResults& res) {
  size_t failed = 0;
  for (const auto& o : res.outcomes) failed += !o.ok();
  const std::string counts = std::to_string(res.points.size()) + " points, " + std::to_string(res.points.size() - failed) +
                             " finished, " + std::to_string(failed) + " did not";
  report::Section s{"summary", "Study", {}, false};
  s.blocks.push_back(report::Paragraph{std::string("A ") + design_words(res.spec.design.type) + " design on " +
                                       res.spec.base.filename().string() + ": " + counts + ".",
                                       failed ? report::Style::Fail : report::Style::Normal});
  s.blocks.push_back(factor_table(res));
  return s;
}

// A certification matrix's verdict (envelope_section.h); any other study judges nothing of its
// own: REPORTED, or INCOMPLETE when a point did not finish.
void set_verdict(const StudyResults& res, report::Document* d) {
  bool any_failed_run = false;
  for (const auto& o : res.outcomes) any_failed_run = any_failed_run || !o.ok();
  if (res.spec.design.type == DesignType::CertificationMatrix) d->verdict = matrix_verdict(res);
  else d->verdict = any_failed_run ? "INCOMPLETE" : "REPORTED";
  d->pass = d->verdict == "PASS" || d->verdict == "REPORTED";
}

}  // namespace

report::Document study_document(const StudyResults& res) {
  report::Document d;
  d.title = res.spec.title.empty() ? "Design study " + res.spec.file.filename().string() : res.spec.title;
  d.subtitle = std::string(design_words(res.spec.design.type)) + " study " + res.spec.file.filename().string() + " of " +
               res.spec.base.filename().string();
  d.program = std::string("seatsim ") + seatsim::kVersion;
  d.deck_hash = res.spec.base.filename().string();
  set_verdict(res, &d);
  d.sections.push_back(summary_section(res));
  if (res.spec.design.type == DesignType::CertificationMatrix) d.sections.push_back(envelope_section(res));
  d.sections.push_back(design_section(res));
  d.sections.push_back(statistics_section(res));
  d.sections.push_back(scatter_section(res));
  d.sections.push_back(effects_section(res));
  d.sections.push_back(surface_section(res));
  return d;
}

void write_study_report(const StudyResults& res, const std::filesystem::path& dir) {
  report::write_document_files(study_document(res), dir, "study");
}

}  // namespace study_report
