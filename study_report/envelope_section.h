#pragma once
// A certification matrix's pass/fail envelope: the rule's tests across, the study's own factor
// combinations down, each cell the point's verdict and the requirements it failed; then which
// points pass every requirement and which do not, and on what.
#include <string>

#include "report/document.h"
#include "study_report/study_report.h"

namespace study_report {

report::Section envelope_section(const StudyResults& results);

// PASS when every point passes every requirement; FAIL when one fails a requirement or did not
// finish its run; else INCOMPLETE (nothing failed, something was not judged).
std::string matrix_verdict(const StudyResults& results);

}  // namespace study_report
