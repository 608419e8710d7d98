#pragma once
// Each response against each factor, one scatter of the points per pair.
#include "report/document.h"
#include "study_report/study_report.h"

namespace study_report {

report::Section scatter_section(const StudyResults& results);

}  // namespace study_report
