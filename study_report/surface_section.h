#pragma once
// The quadratic response surface of each numeric response (sim/study/response_surface.h): its
// R², its coefficients, and the fitted surface against the two factors it depends on most (a
// curve along the first at the low, middle and high end of the second, the others at their
// middle), with the points over it.
#include "report/document.h"
#include "study_report/study_report.h"

namespace study_report {

report::Section surface_section(const StudyResults& results);

}  // namespace study_report
