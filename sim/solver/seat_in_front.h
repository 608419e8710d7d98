#pragma once
// The seat row ahead as SOM-TA's seat-in-front surfaces (4.1.7, figure 25; docs/seat-in-front.md):
// the faces of each seat back in front, as finite planes in the sled frame S, placed by the row
// pitch from this row's seat-back pivot. Figure 25's geometry is not in the OCR: the parts and
// their layout here are ASSUMED (the doc says which and why).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "sim/spec/deck_spec.h"

namespace sim::solver {

// One face: three consecutive corners of a rectangle in S whose normal (P2 − P1) × (P3 − P2)
// points aft (or up, for the top), toward the occupants behind.
struct SeatInFrontFace {
  std::string surface;          // "front1_upper_back": the surface and contact name
  std::string part;             // "upper_back"
  int back = 0;                 // index into SeatInFrontSpec::backs_y
  Eigen::Vector3d p1, p2, p3;   // m, in S
  bool on_back = false;         // turns with the back when it breaks over (the pan frame and armrests do not)
};

// The pivot (hinge line, along y of S) of back k in front: this row's pivot moved `pitch` forward.
Eigen::Vector3d seat_in_front_pivot(const SeatInFrontSpec& s, int back);

// Every face of every back, back by back, in the order top, upper_back, tray_table, lower_back,
// pan_frame, armrest_left, armrest_right.
std::vector<SeatInFrontFace> seat_in_front_faces(const SeatInFrontSpec& s);

}  // namespace sim::solver
