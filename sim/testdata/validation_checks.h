#pragma once
// A test overlay's metrics judged against its thresholds: one ValidationCheck a set threshold,
// and the channel's verdict. A threshold whose metric could not be formed (no ISO/TS 18571
// rating, a zero curve for Sprague–Geers) is "not assessed", never passed.
#include "sim/core/correlation.h"

namespace sim {

// Fills o.checks and o.verdict from o's metrics and o.thresholds.
void judge_overlay(TestOverlay& o);

}  // namespace sim
