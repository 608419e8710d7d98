#pragma once
// A realistic synthetic sim::Recording for the report tests and benchmark: a three-place row
// (left, center, right) on a 16 g triangular sled pulse (14 CFR 25.562 test 2 shape),
// half-sine occupant accelerations, belt, lumbar, femur and cushion loads, seat-leg reactions,
// an absorber stroke, energy terms, criteria with exactly one failure (center lumbar load),
// a reported-only criterion, snapshots of a deforming seat frame, and test overlays with ratings.
#include <cmath>
#include <string>
#include <vector>

#include "sim/core/recording.h"
#include "sim/core/units.h"

namespace report_test {

inline double half_sine(double t, double t0, double duration, double peak) {
  if (t < t0 || t > t0 + duration) return 0.0;
  return peak * std::sin(sim::kPi * (t - t0) / duration);
}

inline double triangle(double t, double t0, double rise, double duration, double peak) {
  if (t < t0 || t > t0 + duration) return 0.0;
  return t < t0 + rise ? peak * (t - t0) / rise : peak * (t0 + duration - t) / (duration - rise);
}

struct SyntheticOptions {
  double rate_hz = 2000.0;  // channel sample rate
  double t_end = 0.3;       // s
  bool test_data = true;
  int snapshots = 31;
  double wall_time = 12.5;  // s
};

// Criteria counts of make_recording(): 17 total, 15 passed, 1 failed, 1 reported only; a
// verdict for each of the 16 with a limit.
inline constexpr int kCriteriaTotal = 17;
inline constexpr int kCriteriaFailed = 1;
inline constexpr int kCriteriaPassed = 15;
inline constexpr int kCriteriaReported = 1;

inline sim::Recording make_recording(const SyntheticOptions& opt = {}) {
  const double g = sim::kStandardGravity;
  sim::Recording rec;
  const int n = static_cast<int>(std::lround(opt.t_end * opt.rate_hz)) + 1;
  rec.time.reserve(n);
  for (int i = 0; i < n; ++i) rec.time.push_back(i / opt.rate_hz);
  auto add = [&](const std::string& name, const std::string& unit, const std::string& group, const std::string& quantity,
                 auto f) {
    const size_t k = rec.add_channel(name, unit, group, quantity);
    for (double t : rec.time) rec.channels[k].values.push_back(f(t));
  };

  rec.scene.title = "Three-place row, 16 g forward (synthetic)";
  rec.scene.subtitle = "Economy triple TS-3 with rear-leg energy absorbers";
  rec.scene.deck_units = sim::UnitSystem::SI;
  rec.scene.occupants = {{"left", "hybrid3-50th", 77.7}, {"center", "hybrid3-50th", 77.7}, {"right", "somta-part572-3d", 77.2}};
  rec.scene.strip_times = {0.0, 0.05, 0.1, 0.15, 0.2, 0.25};
  sim::ViewSpec side;
  side.name = "side";
  rec.scene.views = {side};

  // Sled pulse: 16.2 g peak at 90 ms, 180 ms long; the velocity falls from v0 = a·T/2 to 0.
  add("sled.accel.x", "m/s^2", "sled", "acceleration", [&](double t) { return triangle(t, 0.0, 0.09, 0.18, 16.2 * g); });
  add("sled.velocity.x", "m/s", "sled", "velocity", [&](double t) {
    const double a = 16.2 * g, rise = 0.09, dur = 0.18, v0 = 0.5 * a * dur;
    if (t <= rise) return v0 - 0.5 * a * t * t / rise;
    if (t <= dur) return v0 - 0.5 * a * rise - (a * (t - rise) - 0.5 * a * (t - rise) * (t - rise) / (dur - rise));
    return 0.0;
  });

  const char* occ[] = {"left", "center", "right"};
  for (int o = 0; o < 3; ++o) {
    const std::string p = occ[o];
    const std::string grp = p + "_";
    const double s = 1.0 + 0.06 * o;  // occupants differ a little
    add(p + ".head.accel.x", "m/s^2", grp + "head", "acceleration", [&](double t) { return half_sine(t, 0.07, 0.07, -38.0 * s * g); });
    add(p + ".head.accel.y", "m/s^2", grp + "head", "acceleration", [&](double t) { return half_sine(t, 0.08, 0.05, 4.0 * s * g); });
    add(p + ".head.accel.z", "m/s^2", grp + "head", "acceleration", [&](double t) { return half_sine(t, 0.075, 0.06, 21.0 * s * g); });
    add(p + ".chest.accel.x", "m/s^2", grp + "chest", "acceleration", [&](double t) { return half_sine(t, 0.06, 0.09, -24.0 * s * g); });
    add(p + ".chest.accel.y", "m/s^2", grp + "chest", "acceleration", [&](double t) { return half_sine(t, 0.06, 0.09, 2.5 * g); });
    add(p + ".chest.accel.z", "m/s^2", grp + "chest", "acceleration", [&](double t) { return half_sine(t, 0.065, 0.08, 9.0 * s * g); });
    add(p + ".pelvis.accel.x", "m/s^2", grp + "pelvis", "acceleration", [&](double t) { return half_sine(t, 0.05, 0.1, -20.0 * s * g); });
    add(p + ".pelvis.accel.y", "m/s^2", grp + "pelvis", "acceleration", [&](double t) { return half_sine(t, 0.05, 0.1, 1.5 * g); });
    add(p + ".pelvis.accel.z", "m/s^2", grp + "pelvis", "acceleration", [&](double t) { return half_sine(t, 0.055, 0.08, 14.0 * s * g); });
    add(p + ".lumbar.force.z", "N", grp + "spine", "force",
        [&](double t) { return half_sine(t, 0.05, 0.09, -(o == 1 ? 7100.0 : 5200.0 * s)); });
    add(p + ".femur_left.force", "N", grp + "legs", "force", [&](double t) { return half_sine(t, 0.07, 0.06, -2100.0 * s); });
    add(p + ".femur_right.force", "N", grp + "legs", "force", [&](double t) { return half_sine(t, 0.07, 0.06, -1900.0 * s); });
    add(p + ".seat_cushion.force", "N", "cushions", "force", [&](double t) { return 760.0 + half_sine(t, 0.04, 0.12, 5400.0 * s); });
    add("belt." + p + ".lap_left.force", "N", "belts", "force", [&](double t) { return half_sine(t, 0.045, 0.11, 6400.0 * s); });
    add("belt." + p + ".lap_right.force", "N", "belts", "force", [&](double t) { return half_sine(t, 0.045, 0.11, 6100.0 * s); });
    add("belt." + p + ".shoulder.force", "N", "belts", "force", [&](double t) { return half_sine(t, 0.05, 0.10, 5600.0 * s); });
  }
  const char* legs[] = {"front_left", "rear_left", "front_right", "rear_right"};
  for (int l = 0; l < 4; ++l) {
    const double sign = l % 2 == 0 ? -1.0 : 1.0;
    add(std::string("seat.") + legs[l] + ".fx", "N", "seat_reactions", "force",
        [&](double t) { return half_sine(t, 0.05, 0.12, -9000.0 - 500.0 * l); });
    add(std::string("seat.") + legs[l] + ".fz", "N", "seat_reactions", "force",
        [&](double t) { return 600.0 + half_sine(t, 0.05, 0.12, sign * 14000.0); });
  }
  add("seat.rear_left.my", "N*m", "seat_reactions", "moment", [&](double t) { return half_sine(t, 0.05, 0.12, 850.0); });
  add("seat.rear_right.my", "N*m", "seat_reactions", "moment", [&](double t) { return half_sine(t, 0.05, 0.12, 790.0); });
  add("seat.absorber_left.stroke", "m", "seat", "length", [&](double t) { return 0.038 * (1.0 - std::cos(sim::kPi * std::min(1.0, t / 0.16))) / 2.0; });
  add("seat.absorber_right.stroke", "m", "seat", "length", [&](double t) { return 0.035 * (1.0 - std::cos(sim::kPi * std::min(1.0, t / 0.16))) / 2.0; });
  add("energy.kinetic", "J", "energy", "energy", [&](double t) { return 3.0 * 78.0 * 0.5 * std::pow(13.4 * std::max(0.0, 1.0 - t / 0.18), 2); });
  add("energy.strain", "J", "energy", "energy", [&](double t) { return 900.0 * std::min(1.0, t / 0.16); });
  add("energy.dissipated", "J", "energy", "energy", [&](double t) { return 20100.0 * std::min(1.0, t / 0.18); });
  add("energy.balance_error", "J", "energy", "energy", [&](double t) { return 15.0 * std::sin(40.0 * t); });
  // A channel no topic takes: listed in "Other channels".
  add("center.head.angle.y", "rad", "center_head", "angle", [&](double t) { return half_sine(t, 0.07, 0.1, 0.6); });

  // Criteria: 5 per occupant + one reported-only + one seat criterion = 17; center lumbar fails.
  const char* reg = "14 CFR 25.562(c)";
  for (int o = 0; o < 3; ++o) {
    const std::string p = occ[o];
    const double s = 1.0 + 0.06 * o;
    rec.criteria.push_back({p, "hic15", "HIC (15 ms window)", 412.0 * s, "1", 1000.0, true, std::string(reg) + "(5)",
                            p + ".head.accel.res", 0.095, 0.110});
    rec.criteria.push_back({p, "lumbar_load", "Lumbar compressive load", o == 1 ? 7100.0 : 5200.0 * s, "N", 6672.0, true,
                            std::string(reg) + "(7)", p + ".lumbar.force.z", 0.095, 0.095});
    rec.criteria.push_back({p, "femur_left", "Femur compressive load, left", 2100.0 * s, "N", 10008.0, true,
                            std::string(reg) + "(8)", p + ".femur_left.force", 0.1, 0.1});
    rec.criteria.push_back({p, "femur_right", "Femur compressive load, right", 1900.0 * s, "N", 10008.0, true,
                            std::string(reg) + "(8)", p + ".femur_right.force", 0.1, 0.1});
    rec.criteria.push_back({p, "shoulder_belt", "Shoulder belt tension (single strap)", 5600.0 * s, "N", 7784.0, true,
                            std::string(reg) + "(6)", "belt." + p + ".shoulder.force", 0.1, 0.1});
  }
  rec.criteria.push_back({"center", "head_excursion", "Head excursion, forward", 0.612, "m", std::nullopt, true, "AC 25.562-1B",
                          "center.head.p.x", 0.12, 0.12});
  rec.criteria.push_back({"", "floor_deformation", "Seat retained under floor warpage", 1.0, "1", 1.0, false,
                          "14 CFR 25.562(b)(2)", "", 0.0, 0.0});
  // Each limit belongs to a requirement, whose verdict a run's judge_requirements would give.
  for (const sim::CriterionResult& c : rec.criteria) {
    if (!c.limit) continue;
    sim::Verdict v;
    v.id = (c.occupant.empty() ? std::string("seat") : c.occupant) + "." + c.id;
    v.requirement = c.regulation;
    v.title = c.label;
    v.value = c.value;
    v.limit = c.limit;
    v.unit = c.unit;
    v.higher_is_worse = c.higher_is_worse;
    v.pass = c.pass();
    v.time = c.t_start;
    v.where = c.channel;
    rec.verdicts.push_back(v);
  }

  // Snapshots: a side-view seat frame (front leg, rear leg, pan, back, absorber) whose rear leg
  // bends forward as the pulse loads it.
  const int ns = opt.snapshots;
  for (int k = 0; k < ns; ++k) {
    sim::Snapshot snap;
    snap.time = opt.t_end * k / (ns - 1);
    const double load = std::min(1.0, snap.time / 0.12);
    auto beam = [&](int id, Eigen::Vector3d a, Eigen::Vector3d b, double bow, double stress_mpa, double strain, bool absorber) {
      sim::SnapBeam sb;
      sb.element = id;
      for (int i = 0; i <= 4; ++i) {
        const double u = i / 4.0;
        Eigen::Vector3d p = a + u * (b - a);
        p.x() += bow * load * std::sin(sim::kPi * u);
        sb.centerline_W.push_back(p);
      }
      sb.stress = stress_mpa * 1e6 * std::sin(sim::kPi * std::min(1.0, snap.time / 0.2));
      sb.plastic_strain = strain * load;
      sb.is_absorber = absorber;
      snap.beams.push_back(sb);
    };
    const double lean = 0.03 * load;
    beam(1, {0.30, 0, 0}, {0.32 + lean, 0, 0.42}, 0.004, 180.0, 0.0, false);
    beam(2, {-0.15, 0, 0}, {-0.10 + lean, 0, 0.40}, 0.02, 310.0, 0.012, false);
    beam(3, {-0.10 + lean, 0, 0.40}, {0.32 + lean, 0, 0.42}, 0.0, 140.0, 0.0, false);
    beam(4, {-0.10 + lean, 0, 0.40}, {-0.18 + 2.0 * lean, 0, 1.05}, 0.03, 260.0, 0.004, false);
    beam(5, {-0.15, 0, 0}, {0.32 + lean, 0, 0.42}, 0.0, 90.0, 0.0, true);
    beam(6, {0.30, 0, 0}, {-0.15, 0, 0}, 0.0, 40.0, 0.0, false);
    for (const char* b : {"left.lap", "left.shoulder", "center.lap", "center.shoulder", "right.lap", "right.shoulder"}) {
      sim::SnapBelt belt;
      belt.name = b;
      belt.path_W = {{-0.1, 0, 0.4}, {0.2, 0, 0.5}};
      snap.belts.push_back(belt);
    }
    rec.snapshots.push_back(std::move(snap));
  }

  rec.facts.deck_path = "decks/ts3_16g.yaml";
  rec.facts.deck_hash = "9f2c4e1ab07d55e3c1f0a8b6d2e4f60718293a4b5c6d7e8f9012a3b4c5d6e7f8";
  rec.facts.program_version = "0.1.0";
  rec.facts.steps = 60214;
  rec.facts.rejected_steps = 12;
  rec.facts.dt_min = 2.5e-6;
  rec.facts.dt_max = 1.0e-5;
  rec.facts.t_end = opt.t_end;
  rec.facts.wall_time = opt.wall_time;
  rec.facts.energy_error = 0.0042;
  rec.facts.pulse = {{"shape", "triangle, 14 CFR 25.562(b)(2) test 2"}, {"peak", "16.2 g at 90 ms"},
                     {"velocity change", "14.3 m/s (46.9 ft/s)"}, {"yaw", "10 deg"}};
  rec.facts.initial_loads = {{"center.seat_cushion", 760.0}, {"left.seat_cushion", 760.0}, {"right.seat_cushion", 755.0}};

  if (opt.test_data) {
    auto overlay = [&](const std::string& sim_channel, const std::string& code, double scale, double shift,
                       std::optional<sim::CorrelationRating> rating) {
      const sim::Channel* ch = rec.find(sim_channel);
      sim::TestOverlay o{sim_channel, code, "tests/ts3_run4.mme", ch->unit, {}, {}, rating, {}};
      for (size_t i = 0; i < rec.time.size(); i += 2) {
        const double t = rec.time[i];
        const size_t j = std::min(rec.time.size() - 1, static_cast<size_t>(std::max(0.0, (t - shift) * opt.rate_hz)));
        o.time.push_back(t);
        o.values.push_back(scale * ch->values[j]);
      }
      rec.test_data.push_back(std::move(o));
    };
    overlay("center.head.accel.x", "11HEAD0000H3ACXA", 1.08, 0.004, sim::CorrelationRating{0.91, 0.88, 0.93, 0.85, 0.894, "good"});
    overlay("center.lumbar.force.z", "11LUSP0000H3FOZA", 0.92, 0.002, sim::CorrelationRating{0.97, 0.96, 0.95, 0.93, 0.956, "excellent"});
    overlay("center.pelvis.accel.x", "11PELV0000H3ACXA", 1.3, 0.012, sim::CorrelationRating{0.55, 0.61, 0.49, 0.52, 0.548, "poor"});
    overlay("belt.center.shoulder.force", "11SEBE0000B3FO0D", 1.02, 0.0, std::nullopt);
  }
  return rec;
}

}  // namespace report_test
