#pragma once
// The study report (docs/studies.md, "The study report"): DIR/study.html and DIR/study.pdf, built
// with report/'s document model and writers so that it looks like a run's report. It reads only
// the study's spec, points and outcomes (what study.json holds); it runs nothing.
#include <filesystem>
#include <vector>

#include "report/document.h"
#include "sim/study/design.h"
#include "sim/study/study_spec.h"
#include "sim/study/study_table.h"

namespace study_report {

struct StudyResults {
  const sim::study::StudySpec& spec;
  const std::vector<sim::study::Point>& points;
  const std::vector<sim::study::PointOutcome>& outcomes;
};

report::Document study_document(const StudyResults& results);

// study.html, study_assets/, study.pdf in `dir`.
void write_study_report(const StudyResults& results, const std::filesystem::path& dir);

}  // namespace study_report
