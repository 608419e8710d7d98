#include "sim/solver/seat_in_front.h"

#include <cmath>

namespace sim::solver {
namespace {

using Eigen::Vector3d;

// A rectangle of half-width hw across y, from the middle of its lower edge `base` along `up` (in
// the x-z plane). Corners P1 = base + hw y, P2 = base − hw y, P3 = P2 + up: its normal
// (P2 − P1) × (P3 − P2) = −2hw y × up faces aft when up points up, up when `up` points forward.
SeatInFrontFace rectangle(const Vector3d& base, const Vector3d& up, double hw) {
  const Vector3d y(0, hw, 0);
  return {"", "", 0, base + y, base - y, base - y + up, false};
}

}  // namespace

Vector3d seat_in_front_pivot(const SeatInFrontSpec& s, int back) {
  return Vector3d(s.pivot.x() + s.pitch, s.backs_y[back], s.pivot.z());
}

std::vector<SeatInFrontFace> seat_in_front_faces(const SeatInFrontSpec& s) {
  // Along the back (u, up and aft by back_angle) and its rear normal n (aft and down).
  const Vector3d u(-std::sin(s.back_angle), 0, std::cos(s.back_angle));
  const Vector3d n(-std::cos(s.back_angle), 0, -std::sin(s.back_angle));
  const double hw = 0.5 * s.width, arm = 0.5 * s.armrest_width;
  std::vector<SeatInFrontFace> out;
  for (int k = 0; k < static_cast<int>(s.backs_y.size()); ++k) {
    const Vector3d o = seat_in_front_pivot(s, k);
    const Vector3d rear = o + s.rear_offset * n;  // the rear face at the pivot's height
    auto add = [&](const char* part, SeatInFrontFace f, bool on_back) {
      f.part = part;
      f.surface = "front" + std::to_string(k + 1) + "_" + part;
      f.back = k;
      f.on_back = on_back;
      out.push_back(std::move(f));
    };
    // The top face: from the rear face's top edge forward across the back's depth (normal along u).
    add("top", rectangle(rear + s.back_height * u, -s.back_depth * n, hw), true);
    add("upper_back", rectangle(rear + s.tray_top * u, (s.back_height - s.tray_top) * u, hw), true);
    add("tray_table", rectangle(rear + s.tray_bottom * u, (s.tray_top - s.tray_bottom) * u, hw), true);
    add("lower_back", rectangle(rear, s.tray_bottom * u, hw), true);
    // The pan frame's rear face: vertical, below the pivot, in the rear face's x at the pivot.
    add("pan_frame", rectangle(rear - Vector3d(0, 0, s.frame_depth), Vector3d(0, 0, s.frame_depth), hw), false);
    // The armrests' rear end faces, vertical, each side of the back (left = +y).
    const Vector3d arm_base = rear + Vector3d(0, 0, s.armrest_bottom), arm_up(0, 0, s.armrest_top - s.armrest_bottom);
    add("armrest_left", rectangle(arm_base + Vector3d(0, hw + arm, 0), arm_up, arm), false);
    add("armrest_right", rectangle(arm_base - Vector3d(0, hw + arm, 0), arm_up, arm), false);
  }
  return out;
}

}  // namespace sim::solver
