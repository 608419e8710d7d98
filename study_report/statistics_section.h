#pragma once
// Mean, standard deviation, range and 5 %/95 % quantiles of each numeric response over the
// points that finished (a Monte-Carlo study's scatter above all).
#include "report/document.h"
#include "study_report/study_report.h"

namespace study_report {

report::Section statistics_section(const StudyResults& results);

}  // namespace study_report
