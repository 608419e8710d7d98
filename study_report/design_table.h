#pragma once
// The design table: every point with its factors, how its run ended, every response and its
// verdict; points that did not finish are marked and their runs' last messages listed.
#include "report/document.h"
#include "study_report/study_report.h"

namespace study_report {

report::Section design_section(const StudyResults& results);

// The verdict cell of point i: pass, FAIL, or how the run ended when it did not finish.
report::Cell verdict_cell(const StudyResults& results, size_t i);

}  // namespace study_report
