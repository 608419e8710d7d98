#include "sim/pulse/standard_pulse.h"

#include <cmath>
#include <map>
#include <stdexcept>

#include "sim/core/number_text.h"
#include "sim/core/units.h"

namespace sim::pulse {

namespace {

constexpr double kG = kStandardGravity;  // m/s², the g of the standards
constexpr double kFtPerS = kFoot;        // m/s per ft/s

const Eigen::Vector3d kDown(0.0, 0.0, -1.0);
const Eigen::Vector3d kForward(1.0, 0.0, 0.0);

// Test 1 geometry: longitudinal axis at 60° to the (downward) impact velocity, i.e. 30° nose-down.
Attitude test1_attitude(double roll_deg = 0.0) { return {0.0, 30.0 * kDegree, roll_deg * kDegree}; }
Attitude test2_attitude(double yaw_deg) { return {yaw_deg * kDegree, 0.0, 0.0}; }

PulseRequirement make(PulseStandard s, std::string name, std::string source, double dv_ft_s, double peak_g,
                      double rise_s, Eigen::Vector3d dir, Attitude att, std::string notes,
                      double peak_max_g = std::numeric_limits<double>::infinity()) {
  PulseRequirement r;
  r.standard = s;
  r.name = std::move(name);
  r.source = std::move(source);
  r.delta_v_min = dv_ft_s * kFtPerS;
  r.peak_min = peak_g * kG;
  r.peak_max = peak_max_g * kG;
  r.time_to_peak_max = rise_s;
  r.impact_dir_W = dir;
  r.attitude = att;
  r.notes = std::move(notes);
  return r;
}

std::map<PulseStandard, PulseRequirement> build_requirements() {
  using S = PulseStandard;
  const std::string cfr = "14 CFR ";
  const std::string table12 = "helicopter-seat.md §1.2 (Table 1.2, ref [10])";
  const std::string floor = "floor deformation: 10° pitch and 10° roll of the seat tracks before the pulse "
                            "(not part of the pulse; apply to the seat model)";
  std::map<S, PulseRequirement> m;
  const auto add = [&](PulseRequirement r) { m.emplace(r.standard, std::move(r)); };
  add(make(S::Part25Test1, "14 CFR 25.562(b)(1) Test 1", cfr + "25.562(b)(1)", 35.0, 14.0, 0.08, kDown,
           test1_attitude(), "170 lb 49 CFR 572 Subpart B dummy (or equivalent)"));
  add(make(S::Part25Test2, "14 CFR 25.562(b)(2) Test 2", cfr + "25.562(b)(2)", 44.0, 16.0, 0.09, kForward,
           test2_attitude(10.0), "yaw 10° left or right, whichever is worse for the shoulder belt; " + floor));
  add(make(S::Part23Test1FirstRow, "14 CFR 23.562(b)(1) Test 1, first row", cfr + "23.562(b)(1)", 31.0, 19.0,
           0.05, kDown, test1_attitude(), "first row of seats"));
  add(make(S::Part23Test1OtherRows, "14 CFR 23.562(b)(1) Test 1, other rows", cfr + "23.562(b)(1)", 31.0, 15.0,
           0.06, kDown, test1_attitude(), "seats other than the first row"));
  add(make(S::Part23Test2FirstRow, "14 CFR 23.562(b)(2) Test 2, first row", cfr + "23.562(b)(2)", 42.0, 26.0,
           0.05, kForward, test2_attitude(10.0), "first row; " + floor));
  add(make(S::Part23Test2OtherRows, "14 CFR 23.562(b)(2) Test 2, other rows", cfr + "23.562(b)(2)", 42.0, 21.0,
           0.06, kForward, test2_attitude(10.0), "other rows; " + floor));
  add(make(S::Part27Test1, "14 CFR 27.562(b)(1) Test 1", cfr + "27.562(b)(1); " + table12, 30.0, 30.0, 0.031,
           kDown, test1_attitude(), "rotorcraft, normal category"));
  add(make(S::Part27Test2, "14 CFR 27.562(b)(2) Test 2", cfr + "27.562(b)(2); " + table12, 42.0, 18.4, 0.071,
           kForward, test2_attitude(10.0), "rotorcraft, normal category; " + floor));
  add(make(S::Part29Test1, "14 CFR 29.562(b)(1) Test 1", cfr + "29.562(b)(1); " + table12, 30.0, 30.0, 0.031,
           kDown, test1_attitude(), "rotorcraft, transport category"));
  add(make(S::Part29Test2, "14 CFR 29.562(b)(2) Test 2", cfr + "29.562(b)(2); " + table12, 42.0, 18.4, 0.071,
           kForward, test2_attitude(10.0), "rotorcraft, transport category; " + floor));
  const std::string mil_time = "Table 1.2 also lists a 'time to max. peak' (interpretation in docs/pulses.md; "
                               "not checked)";
  add(make(S::MilS58095ATest1, "MIL-S-58095A(AV) Test 1 (vertical)", table12, 50.0, 46.0, 0.061, kDown,
           test1_attitude(10.0), "crew seats, 95th-percentile 230 lb ATD; roll 10°; " + mil_time, 51.0));
  add(make(S::MilS58095ATest2, "MIL-S-58095A(AV) Test 2 (longitudinal)", table12, 50.0, 28.0, 0.100, kForward,
           test2_attitude(30.0), "crew seats; yaw 30°; " + mil_time, 33.0));
  add(make(S::MilS85510Test1, "MIL-S-85510(AS) Test 1 (vertical)", table12, 50.0, 32.0, 0.087, kDown,
           test1_attitude(10.0), "troop seats, 50th-percentile 170.85 lb ATD; roll 10°; " + mil_time, 37.0));
  add(make(S::MilS85510Test2, "MIL-S-85510(AS) Test 2 (longitudinal)", table12, 50.0, 22.0, 0.127, kForward,
           test2_attitude(30.0), "troop seats, 242.2 lb ATD; yaw 30°; " + mil_time, 27.0));
  return m;
}

const std::map<PulseStandard, PulseRequirement>& requirements() {
  static const std::map<PulseStandard, PulseRequirement> m = build_requirements();
  return m;
}

bool below(double value, double limit) { return value < limit * (1.0 - 1e-9) - 1e-12; }
bool above(double value, double limit) { return value > limit * (1.0 + 1e-9) + 1e-12; }

}  // namespace

const std::vector<PulseStandard>& all_pulse_standards() {
  static const std::vector<PulseStandard> v = [] {
    std::vector<PulseStandard> out;
    for (const auto& [s, r] : requirements()) out.push_back(s);
    return out;
  }();
  return v;
}

const PulseRequirement& requirement(PulseStandard standard) { return requirements().at(standard); }

CrashPulse standard_pulse(PulseStandard standard, const StandardPulseOptions& options) {
  const PulseRequirement& req = requirement(standard);
  const double dv = options.delta_v > 0.0 ? options.delta_v : req.delta_v_min;
  const double peak = options.peak > 0.0 ? options.peak
                      : std::isfinite(req.peak_max) ? 0.5 * (req.peak_min + req.peak_max)
                                                    : req.peak_min;
  // Triangle with area dv: rise ≤ the limit, fall ≥ rise.
  const double half_base = dv / peak;
  const double rise = std::min(req.time_to_peak_max, half_base);
  const double fall = 2.0 * half_base - rise;
  if (!(rise > 0.0) || !(fall > 0.0))
    throw std::invalid_argument("standard_pulse: " + req.name + ": options give no triangle (delta_v = " +
                                number_text(dv) + " m/s, peak = " + number_text(peak) + " m/s^2)");

  CrashPulseSpec spec;
  spec.name = req.name;
  spec.attitude0 = req.attitude;
  if (options.yaw_right) spec.attitude0.yaw = -spec.attitude0.yaw;
  const Eigen::Matrix3d R_WS0 = rotation_from_attitude(spec.attitude0);
  const Eigen::Vector3d u_S0 = R_WS0.transpose() * req.impact_dir_W.normalized();
  spec.v0_S0 = dv * u_S0;
  // The floor acceleration is −f(t)·u: it removes the impact velocity.
  const std::vector<double> t{0.0, rise, rise + fall};
  for (int i = 0; i < 3; ++i) {
    const double c = -u_S0[i] * peak;
    if (std::abs(c) > 1e-12 * peak) spec.linear_accel[i] = Table1D(t, {0.0, c, 0.0}, Table1D::Outside::Zero);
  }
  return CrashPulse(std::move(spec));
}

Eigen::Vector3d deceleration_dir_S0(const PulseRequirement& req, const CrashPulse& pulse) {
  return pulse.R_WS0().transpose() * (-req.impact_dir_W.normalized());
}

std::string PulseCheck::message() const {
  if (ok) return "meets its standard";
  std::string m;
  for (const std::string& f : failures) m += (m.empty() ? "" : "; ") + f;
  return m;
}

PulseCheck check_pulse(const CrashPulse& pulse, const PulseRequirement& req) {
  PulseCheck c;
  c.figures = figures_along(pulse, deceleration_dir_S0(req, pulse));
  const PulseFigures& f = c.figures;
  const auto fail = [&](std::string why) {
    c.ok = false;
    c.failures.push_back(req.name + ": " + std::move(why));
  };
  if (below(f.delta_v, req.delta_v_min))
    fail("delta_v " + number_text(f.delta_v / kFtPerS) + " ft/s is below the minimum " + number_text(req.delta_v_min / kFtPerS) +
         " ft/s");
  if (below(f.peak, req.peak_min))
    fail("peak " + number_text(f.peak / kG) + " g is below the minimum " + number_text(req.peak_min / kG) + " g");
  if (above(f.peak, req.peak_max))
    fail("peak " + number_text(f.peak / kG) + " g is above the maximum " + number_text(req.peak_max / kG) + " g");
  if (above(f.time_to_peak, req.time_to_peak_max))
    fail("time_to_peak " + number_text(f.time_to_peak) + " s exceeds the maximum " + number_text(req.time_to_peak_max) + " s");
  if (c.ok) c.failures.clear();
  return c;
}

}  // namespace sim::pulse
