#pragma once
// The report's "Head path" section: for each occupant near a seat in front (SOM-TA 4.1.7), the
// head's mass-centre path and the head ellipsoid's outline at every snapshot, in the sled frame,
// side view, drawn over the outline of the seat in front, as film analyses of sled tests show a
// head strike (docs/seat-in-front.md).
#include "report/document.h"
#include "sim/core/recording.h"

namespace report {

// Empty title when the run has no seat-in-front surface or no occupant with head position channels.
Section head_path_section(const sim::Recording& rec, sim::UnitSystem units);

}  // namespace report
