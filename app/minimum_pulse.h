#pragma once
// A standard pulse's requirement -> the minimum-pulse triangle the report draws behind the sled
// acceleration (docs/report.md, "Minimum pulse"). Header-only so that the sample tests, which do
// not link the executable's sources, check the same code the app runs.
#include <Eigen/Core>
#include <cmath>
#include <optional>
#include <string>

#include "report/report.h"
#include "sim/core/number_text.h"
#include "sim/core/recording.h"
#include "sim/core/units.h"
#include "sim/pulse/standard_pulse.h"

namespace app {

// (requirement, u_S) -> the weakest triangle the requirement admits (14 CFR 25.562(b)(1), (2);
// docs/pulses.md table): from 0 up to the minimum peak at the latest allowed time to peak, then
// down so that the area is the minimum velocity change:
//   rise_time = time_to_peak_max,  peak = −peak_min (a deceleration along u),
//   duration = 2 · delta_v_min / peak_min   (½ · peak_min · duration = delta_v_min).
// u_S is the impact-velocity direction in sled axes (unit), along which the report plots the pulse.
inline report::MinimumPulse minimum_pulse(const sim::pulse::PulseRequirement& req, const Eigen::Vector3d& u_S) {
  report::MinimumPulse m;
  m.label = req.name + " minimum: " + sim::number_text(req.peak_min / sim::kStandardGravity, 3) + " g within " +
            sim::number_text(req.time_to_peak_max * 1000.0, 3) + " ms";
  m.t_start = 0.0;  // standard_pulse starts its triangle at t = 0
  m.rise_time = req.time_to_peak_max;
  m.duration = 2.0 * req.delta_v_min / req.peak_min;
  m.peak = -req.peak_min;
  m.velocity_change = req.delta_v_min;
  const Eigen::Vector3d u = u_S.normalized();
  for (int k = 0; k < 3; ++k) m.direction_S[k] = std::abs(u[k]) < 1e-12 ? 0.0 : u[k];  // no "-1e-17" in the title
  return m;
}

// The standard's requirement whose name RunFacts::pulse["standard"] holds (written by
// sim::solver::build_pulse); nullptr for a tabulated pulse or an unknown name.
inline const sim::pulse::PulseRequirement* recorded_standard(const sim::Recording& rec) {
  const auto it = rec.facts.pulse.find("standard");
  if (it == rec.facts.pulse.end()) return nullptr;
  for (sim::pulse::PulseStandard s : sim::pulse::all_pulse_standards())
    if (sim::pulse::requirement(s).name == it->second) return &sim::pulse::requirement(s);
  return nullptr;
}

// Recording -> its standard's minimum pulse, from the recording alone (so that `seatsim report OUT`
// draws what `seatsim run` drew): the standard from RunFacts::pulse, the impact direction in sled
// axes from the sled attitude of the first snapshot, u_S = R_WSᵀ · impact_dir_W (the yaw side of
// Test 2 included). nullopt when the pulse is not a standard one or there is no snapshot.
inline std::optional<report::MinimumPulse> minimum_pulse(const sim::Recording& rec) {
  const sim::pulse::PulseRequirement* req = recorded_standard(rec);
  if (!req || rec.snapshots.empty()) return std::nullopt;
  return minimum_pulse(*req, rec.snapshots.front().R_WS.transpose() * req->impact_dir_W);
}

}  // namespace app
