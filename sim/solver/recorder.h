#pragma once
// Channels and snapshots of a run. The channel names follow report/channel_names.h (the report
// finds its plots through them) and docs/solver.md lists them:
//
//   sled.accel.{x,y,z}, sled.velocity.{x,y,z}, sled.position.{x,y,z}     in S (m/s², m/s, m)
//   <occ>.<accelerometer>.accel.{x,y,z,res}     a − g in segment axes, what a sensor reads (m/s²)
//   <occ>.<accelerometer>.position.{x,y,z}      the point in S (m)
//   <occ>.seat_pan.position.{x,y,z}             the seat-pan accelerometer's point in S (m); its
//                                                accel.{x,y,z} are added after the run (seat_pan.h)
//   <occ>.<load cell>.force.{x,y,z}, .moment.{x,y,z}   SAE J211 signs: Fz positive in tension (N, N·m)
//   <occ>.cushion.<ellipsoid>_<surface>.force  and  <occ>.contact.<...>.force   normal force (N)
//   <contact>.penetration                        δ while touching, else 0 (m)
//   <contact>.gap, .gap_rate    predict_impact pairs only: signed gap −δ (m, > 0 apart) and its
//                               rate (m/s, < 0 approaching); NaN while the pair is out of range
//   belt.<name>.{lap,shoulder_left,shoulder_right}.{force,strain}
//   spring.<name>.{force (N, ≥ 0), deformation (m: stretch, or shortening in compression; < 0 slack)}
//   <occ>.<point>.{position,velocity,accel}.{x,y,z}   output points (output_points.h)
//   airbag.<name>.{pressure (gauge, Pa), volume, mass, temperature, inflow, outflow, force,
//                  energy, enthalpy_in, enthalpy_out, heat_lost}            docs/airbag.md
//   energy.{kinetic,potential,external_work,balance_error}                 (J)
#include <functional>

#include "sim/core/recording.h"
#include "sim/solver/state.h"

namespace sim::solver {

class Recorder {
 public:
  // Declares every channel of the model in `recording` (values empty) and the scene.
  Recorder(const Model& m, Recording& recording);

  // Appends one sample of every channel at s.mb.t (needs evaluate() for that state, with the
  // joint forces of rnea in s.data.f).
  void sample(const Model& m, const State& s);
  // Appends a Snapshot of s to the print snapshots, the film snapshots or both.
  void snapshot(const Model& m, const State& s, bool print = true, bool film = false);

 private:
  Recording& recording_;
  std::vector<std::function<double(const Model&, const State&)>> readers_;
};

}  // namespace sim::solver
