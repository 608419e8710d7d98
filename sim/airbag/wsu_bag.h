#pragma once
// The Wayne State airbag as one model: the state machine of the HSRI supplement §2.7 over the
// free bag (2.1, wsu_free_bag.h), the contact test (2.2), the contacted bag (2.3,
// wsu_contacted_bag.h), bottoming (2.4) and the collapsing column or panel (2.5, wsu_column.h).
// The force's application to the occupant's ellipsoids (2.6) is the solver's
// (sim/solver/wsu_airbag_run.h); this file gives F_T.
//
//   t < TBEG                     Inactive: no gas flows, no force
//   TBEG ≤ t, not contacted      Free: (2.1) for R and P; contact test (2.2) at every accepted step
//   first contact (t = τ)        Contacted: H = 0, A1 = R_τ, P continuous, x_τ = x_T(τ)
//   contacted, F_T > FMAX        the column collapses (α iteration) until rebound, bottoming or
//                                its travel reaches CDMAX; E → ECON at rebound (or at collapse)
//   A1 ≤ 0                       Bottomed: F_T = F_B + k_B (x_T − x_B)·a   (2.4)
//   P < 0 (gauge) while contacted Off for good: no force
//
// Vehicle coordinates are the sled frame S. The report's x is the direction a from the occupant
// toward the bag (the column's axis, a deck key); X_T is the torso's c.g., here the centre of the
// named torso ellipsoid.
//
//   A1 = R_τ − D11/2 + s/2        before rebound, D11 = |x_T − x_τ|, s the column's travel (A14:
//                                 s accumulates (1 − α) × each step's increase of D11)
//   A1 = A1R − D15/2              after rebound, D15 = sgn((x_T − x_R)·a) |x_T − x_R|
//   G1 = min(|(x_T − x_τ)·a| / C_T, 1)   (A6: the force ramps in over the first C_T of travel)
//
// Rebound (A13) begins at the first accepted step after contact over which the torso moves away
// from the bag ((x_T − x_prev)·a < 0); x_R and A1R are latched at the step's start.
//
// It advances at accepted steps only (commit); between them the solver reads F_T (force_now) at the
// committed (P, H) with the current torso position in G1 and in the bottomed spring.
#include <Eigen/Core>

#include <functional>

#include "sim/airbag/wsu_column.h"
#include "sim/airbag/wsu_contacted_bag.h"
#include "sim/airbag/wsu_free_bag.h"

namespace sim::airbag {

enum class WsuModulusSwitch { AtRebound, AtCollapse };  // when E becomes ECON (digest A7)

struct WsuAirbagParams {
  WsuBagParams bag;                  // Table 1's gas, membrane, inflow, vent (SI)
  double rebound_modulus = 0.0;      // Pa, ECON
  WsuModulusSwitch modulus_switch = WsuModulusSwitch::AtRebound;
  double torso_half_depth = 0.0;     // m, C_T
  double torso_width = 0.0;          // m, λ (passenger)
  double bottomed_stiffness = 0.0;   // N/m, k_B
  double max_collapse = 0.0;         // m, CDMAX
  double collapse_force = 0.0;       // N, FMAX
  double force_tolerance = 0.0;      // N, FOREPS
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  // unit, from the occupant toward the bag (S)
  // Throws std::invalid_argument naming the field.
  void validate() const;
};

enum class WsuPhase { Inactive, Free, Contacted, Bottomed, Off };

struct WsuBagState {
  WsuPhase phase = WsuPhase::Inactive;
  WsuFreeState free;                 // R, P of the free bag (until contact)
  WsuContactedState contacted;       // H, P after contact
  double R_tau = 0.0;                // m, radius at contact
  double A1 = 0.0;                   // m, half the plates' distance at the last commit
  double A1R = 0.0;                  // m, at rebound
  Eigen::Vector3d x_tau = Eigen::Vector3d::Zero(), x_prev = Eigen::Vector3d::Zero();  // torso c.g., S
  Eigen::Vector3d x_R = Eigen::Vector3d::Zero(), x_B = Eigen::Vector3d::Zero();
  bool collapsing = false, collapse_over = false, rebounding = false, econ = false;
  double travel = 0.0;               // m, column travel s
  double alpha = 1.0;                // the bag's share of the last step's movement
  int alpha_iterations = 0;          // of the last step
  bool alpha_converged = true;
  double force = 0.0;                // N, F_T at the last commit
  double force_bottom = 0.0;         // N, F_B
  double inflow = 0.0, outflow = 0.0;  // kg/s, mean over the last step
  double t_contact = -1.0;           // s, τ (< 0: none yet)
};

// The state before TBEG: R0, P0.
WsuBagState wsu_initial(const WsuAirbagParams& p);

// The accepted step (t − dt, t]: the torso's c.g. at its end is x_T (S); touching(R) tells whether
// an occupant ellipsoid overlaps the free bag of radius R (2.2).
void wsu_commit(const WsuAirbagParams& p, WsuBagState& s, double t, double dt, const Eigen::Vector3d& x_T,
                const std::function<bool(double R)>& touching);

// F_T with the torso's c.g. at x_T (S), from the committed state.
double wsu_force_now(const WsuAirbagParams& p, const WsuBagState& s, const Eigen::Vector3d& x_T);

// What the channels read: the free radius (R_τ after contact), A1, H, gauge P, volume, gas mass.
double wsu_radius(const WsuBagState& s);
double wsu_gauge_pressure(const WsuBagState& s);
double wsu_volume(const WsuAirbagParams& p, const WsuBagState& s);
double wsu_mass(const WsuAirbagParams& p, const WsuBagState& s);

}  // namespace sim::airbag
