#pragma once
// The mutable side of a run (MuJoCo's mjData): positions, velocities, history variables, and a
// workspace the stages fill. Fields are grouped by the stage that computes them.
#include <array>
#include <limits>
#include <variant>
#include <vector>

#include "sim/contact/impact_tracker.h"
#include "sim/fe/seat_model.h"
#include "sim/multibody/integrator.h"
#include "sim/multibody/rnea.h"
#include "sim/multibody/tree_data.h"
#include "sim/pulse/crash_pulse.h"
#include "sim/solver/discrete_spring.h"
#include "sim/solver/model.h"
#include "sim/solver/structure_envelope.h"

namespace sim::solver {

using ContactStateVariant =
    std::variant<contact::ContactPair<contact::ExponentialCushion>::State, contact::ContactPair<contact::TabulatedContact>::State,
                 contact::ContactPair<contact::FoamSphereContact>::State, contact::ContactPair<contact::SpringDamperContact>::State>;

// What one evaluation found for a gas bag: its contacts, free volume, gas and force.
struct AirbagResult {
  Eigen::Vector3d p_WO = Eigen::Vector3d::Zero();  // centre of the unfolded bag, m
  Eigen::Vector3d p_WM = Eigen::Vector3d::Zero();  // its mount (the frame's origin), m: it unfolds from there
  Eigen::Matrix3d R_WB = Eigen::Matrix3d::Identity();  // its axes
  std::vector<airbag::BagContact> contact;         // (its ellipsoids)
  std::vector<Eigen::Vector3d> f_W;                // (its ellipsoids) N, on each ellipsoid
  double free_volume = 0.0;                        // m³, full volume less the occupants' caps
  airbag::GasState gas;                            // on the committed state's adiabat
  double pressure = 0.0;                           // Pa, absolute
  double force = 0.0;                              // N, Σ |f| on the occupants
};

// What one evaluation of the forces found, per contact and belt (for channels and snapshots).
struct ContactResult {
  contact::ContactPoint point;
  contact::ContactForce force;  // on the occupant side A
  contact::BodyMotion a, b;
};

// Where a SOM-TA belt's path crossed its zones when the belt was fitted (m along each zone's
// landmark line; NaN: the occupant has no such zone): the reference its later slide is taken from.
struct BeltFit {
  double lap = std::numeric_limits<double>::quiet_NaN();
  std::array<double, 2> straps{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
};

struct State {
  explicit State(const Model& m);

  // ---- integrated ----
  mb::MbState mb;                                   // t [s], q (nq), v (nv)

  // ---- history, advanced after each accepted step only ----
  std::vector<JointResistanceState> resistance;     // (nresistance)
  std::vector<ContactStateVariant> contact;         // (ncontact)
  std::vector<restraint::SomtaRestraint::State> belt;  // (nbelt); also the belt paths' warm start
  std::vector<BeltFit> belt_fit;                    // (nbelt) where each belt lay when fitted (belt_position.h)
  std::vector<contact::TabulatedContact::State> spring;  // (nspring) largest deformation, set
  std::vector<double> spring_free_length;           // (nspring) m, L0, set with the belts (fit_springs)
  contact::ImpactTracker impacts;                   // (ncontact × 1)
  std::vector<airbag::GasBagState> airbag;          // (nairbag) gas and deployment
  std::vector<double> break_over_angle;             // (nbreak_over) rad, forward, never decreasing
  std::vector<airbag::WsuBagState> wsu_airbag;      // (nwsu_airbag) the Wayne State bags
  std::optional<fe::SeatState> seat;                // the FE seat's displacements and history
  double seat_stable_dt = 0.0;                      // s, a dynamic seat's stable step (0: not yet formed)
  double seat_stable_dt_time = 0.0;                 // s, run time it was formed at
  long seat_lagged_solves = 0;                      // steps where the coupled seat solve fell back
  double work_external = 0.0;                       // J, ∫ power of contacts, belts, joints
  double power_prev = 0.0;                          // W, at the last accepted step
  double energy0 = 0.0;                             // J, kinetic + potential at t = 0
  double static_load_factor = 0.0;                  // λ of a static analysis (seat.static_collapse)
  StructureEnvelope structure;                      // worst member stresses and attachment loads so far

  // ---- computed by evaluate() (dynamics.h) for the last (t, q, v) ----
  mb::TreeData data;                                // kinematics, ABA scratch
  pulse::SledKinematics sled;                       // sled pose and motion
  double sled_time = std::numeric_limits<double>::quiet_NaN();  // s: the time and mode sled was formed
  bool sled_frozen = false;                         // for (RK4's k2 and k3 share a time, k4 the accepted one's)
  std::vector<contact::FinitePlane> plane_W;        // (nsurface) planes in W (unused for meshes)
  std::vector<contact::Ellipsoid> ellipsoid_W;      // (nellipsoid)
  std::vector<ContactResult> contact_result;        // (ncontact)
  std::vector<AirbagResult> airbag_result;          // (nairbag)
  std::vector<SpringResult> spring_result;          // (nspring)
  std::vector<WsuAirbagResult> wsu_airbag_result;   // (nwsu_airbag)
  std::vector<restraint::SomtaRestraintOutput> belt_result;  // (nbelt)
  std::vector<restraint::SegmentBelt::State> multi_belt;           // (nmulti_belt)
  std::vector<restraint::SegmentBelt::Output> multi_belt_result;   // (nmulti_belt)
  std::vector<std::vector<Eigen::Vector3d>> multi_belt_p_B;        // (nmulti_belt)(npoint) body points, set by fit_belts
  mb::BodyForces f_ext_W;                           // (nbody) contact and belt forces
  mb::VecX qfrc_joint;                              // (nv) joint resistance
  mb::VecX qdd;                                     // (nv)
  double power = 0.0;                               // W, of contacts, belts and joints on the occupants
  std::vector<double> break_over_moment;            // (nbreak_over) N·m, the contacts' moment about each pivot

  // ---- diagnostics: never an output ----
  long evaluations = 0;                             // ABAs so far, one per dynamics evaluation (RunDiagnostics)

  // ---- set by the initial seating only ----
  mb::VecX seating_damping;                         // (nv) N·s/m or N·m·s/rad per DOF; empty: none
  bool belts_active = true;                         // belts are fitted after seating
  std::vector<int> mesh_scratch;
};

}  // namespace sim::solver
