#pragma once
// Main effects and sensitivities of each numeric response (sim/study/main_effects.h): by level
// for designs of levels, standardised regression coefficients for continuous designs.
#include "report/document.h"
#include "study_report/study_report.h"

namespace study_report {

report::Section effects_section(const StudyResults& results);

}  // namespace study_report
