#pragma once
// Joint resistance as the solver applies it: each occupant joint gets the laws of its
// ResistanceSpec, mapped onto the joint's coordinates (sim/multibody provides the laws).
//
//   hinge, cardan           one scalar law per coordinate (linear, SOM-TA dummy, SOM-TA human,
//                           MADYMO tabulated with friction)
//   ball                    the SOM-TA bending cone (eqs. 23-24) about k_m × k_n
//   flexion_torsion         MADYMO bending and torsion tables
//   arc_beam                SOM-TA's exponential law (eqs. 40-44) on its bending φ and extension δ
// Limit angles of a hinge with a reference_angle (SOM-TA's flexion coordinates α, 90° seated)
// are values of that coordinate when they exceed the reference angle (elbow 142°, knee 125°),
// with the straight limb (α = 0) as the lower stop; otherwise they are excursions from the
// reference posture, equal both ways (docs/solver.md).
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "sim/multibody/joint_resistance_cone.h"
#include "sim/multibody/joint_resistance_exponential.h"
#include "sim/multibody/joint_resistance_flexion_torsion.h"
#include "sim/multibody/joint_resistance_linear.h"
#include "sim/multibody/joint_resistance_somta_dummy.h"
#include "sim/multibody/joint_resistance_somta_human.h"
#include "sim/multibody/joint_resistance_tabulated.h"
#include "sim/multibody/tree_data.h"

namespace sim::solver {

using ScalarLaw =
    std::variant<mb::LinearSpringDamper, mb::SomtaDummyJoint, mb::SomtaHumanJoint, mb::TabulatedDof, mb::ExponentialSpringDamper>;

struct CoordinateResistance {
  int q_index = 0;  // the coordinate in q
  int v_index = 0;  // and its rate in v
  ScalarLaw law;
};

struct JointResistanceModel {
  std::string joint;  // "center.knee_left"
  int body = 0;       // the joint's child body
  int q_adr = 0, v_adr = 0;  // the joint's first coordinate in q and v
  std::vector<CoordinateResistance> coordinates;
  std::optional<mb::BallJointResistance> cone;
  std::optional<mb::FlexionTorsionResistance> flexion_torsion;
  // A linear spring-damper on a 3-DOF rotation: τ_C = −k·φ − c·ω, φ the rotation vector of R_JC.
  std::optional<mb::LinearSpringDamper> ball_linear;
  // A SOM-TA 2-D arc beam (mb::JointArcBeam): coordinates[0] its bending φ, coordinates[1] its
  // extension δ, each an ExponentialSpringDamper; recorded as its bending moment and axial force.
  bool arc_beam = false;
};

// The history some laws keep (muscle tone, hysteresis, where friction is stuck), per joint.
struct JointResistanceState {
  std::vector<mb::SomtaHumanJointState> human;  // (ncoordinate)
  std::vector<mb::TabulatedDofState> tabulated; // (ncoordinate)
  std::vector<double> friction_anchor;          // (ncoordinate) SOM-TA dummy hold torque's anchor
  mb::Quat cone_anchor = mb::Quat::Identity();  // the ball joint's, as R_PC
  mb::FlexionTorsionResistanceState flexion_torsion;
};

// (q, kinematics of q) -> the initial history (tone holds the initial angle; tables start on the
// loading curve; friction is stuck where the joint is).
JointResistanceState initial_resistance_state(const mb::Tree& tree, const mb::TreeData& d, const JointResistanceModel& m,
                                              const mb::VecX& q);

// Adds the joint's generalized forces to qfrc (nv). Needs forward_kinematics in d.
void add_joint_resistance(const mb::Tree& tree, const mb::TreeData& d, const JointResistanceModel& m,
                          const JointResistanceState& s, const mb::VecX& q, const mb::VecX& v, mb::VecX& qfrc);

// The load a coordinate's law carries: the generalized force the joint exerts against its own
// deformation, −τ (an arc beam's axial force, tension positive, and bending moment, flexion
// positive: SOM-TA 4.4.2.3). Needs coordinate i of m.coordinates.
double coordinate_load(const JointResistanceModel& m, const JointResistanceState& s, size_t i, const mb::VecX& q,
                       const mb::VecX& v);

// Accepts a step: advances the history. Needs forward_kinematics of q in d.
void commit_joint_resistance(const mb::Tree& tree, const mb::TreeData& d, const JointResistanceModel& m,
                             JointResistanceState& s, const mb::VecX& q);

}  // namespace sim::solver
