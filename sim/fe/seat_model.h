#pragma once
// The seat finite-element model (const, built once by build_seat_model) and its state.
//
// Degrees of freedom: 6 per node, (p_x, p_y, p_z, w_x, w_y, w_z) in W. Translations are
// displacements from the initial position; rotations are increments of spin, the node triad being
// updated multiplicatively R ← exp(S(Δw))·R (large rotations).
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <Eigen/SparseLU>

#include "sim/core/table.h"
#include "sim/fe/absorber.h"
#include "sim/fe/beam_element.h"
#include "sim/fe/material.h"
#include "sim/fe/rupture.h"
#include "sim/fe/section.h"

namespace sim::fe {

enum class DofCode { Free, Fixed, Prescribed };

struct SeatModel {
  // Nodes.
  int nnode = 0;
  std::vector<int> node_id;                 // (nnode) user id
  std::vector<Eigen::Vector3d> node_p0_W;   // (nnode) initial position, m
  std::vector<double> node_mass;            // (nnode) lumped translational mass, kg
  std::vector<double> node_rotary_inertia;  // (nnode) lumped isotropic rotary inertia, kg·m²

  std::vector<Section> section;
  std::vector<std::string> section_name;
  std::vector<Material> material;
  std::vector<std::string> material_name;

  // Beams.
  int nbeam = 0;
  std::vector<int> beam_id;                      // (nbeam) user id
  std::vector<std::array<int, 2>> beam_node;     // (nbeam) node indices (i, j)
  std::vector<int> beam_section;                 // (nbeam) index into section
  std::vector<int> beam_material;                // (nbeam) index into material
  std::vector<Eigen::Matrix3d> beam_R_WE0;       // (nbeam) initial element frame (fig. 19)
  std::vector<double> beam_length0;              // (nbeam) initial length between the element ends, m
  std::vector<std::array<Eigen::Vector3d, 2>> beam_offset0_W;  // (nbeam) node → end arms at t0, m
  std::vector<Eigen::MatrixXd> beam_release;     // (nbeam) release basis (7 × nreleased)
  std::vector<double> beam_frame_weight;         // (nbeam) w_i of the co-rotated frame (beam_element.h)
  // (nbeam, or empty) precomputed linear basic response of the elements it applies to
  // (basic_response_is_linear); the others integrate their sections at every evaluation.
  std::vector<std::optional<ElasticBasic>> beam_elastic;
  std::vector<RuptureLaw> beam_rupture;         // (nbeam, or empty: no element can break) rupture.h
  bool local_buckling = true;                    // eq. 77 on thin tubes
  double buckling_exponent = 0.5;                // K of eq. 77

  // Energy absorbers.
  int nabsorber = 0;
  std::vector<int> absorber_id;
  std::vector<std::array<int, 2>> absorber_node;
  std::vector<double> absorber_length0;  // m
  std::vector<AbsorberLaw> absorber_law;

  // Supports: per DoF (6·nnode).
  std::vector<DofCode> dof_code;
  std::vector<Table1D> dof_prescribed;  // value against time (m or rad) where Prescribed
  std::vector<int> free_dof;            // indices of Free DoFs

  // Nodal loads from the model (e.g. gravity of point masses or test loads), added to the loads
  // given to a solve: value (N or N·m, in W) against time.
  struct NodalLoad {
    int node;
    int dof;  // 0..5
    Table1D value;
  };
  std::vector<NodalLoad> nodal_load;

  int ndof() const { return 6 * nnode; }
  // Index of a node id; -1 if none.
  int node_index(int id) const;
  int beam_index(int id) const;
  int absorber_index(int id) const;
};

// Outputs of one beam at the last converged state (filled by commit).
struct BeamResult {
  Eigen::Matrix<double, 6, 1> end_i_E = Eigen::Matrix<double, 6, 1>::Zero();  // (F, M) node i → element, element axes, N / N·m
  Eigen::Matrix<double, 6, 1> end_j_E = Eigen::Matrix<double, 6, 1>::Zero();
  double peak_stress = 0.0;          // max |σ| over all section points of both ends, Pa
  double peak_plastic_strain = 0.0;  // max |εp|
  bool buckled = false;              // a point of the element has moved inward (eq. 77)
};

// Sparse LU of the free–free tangent. Eigen's SparseLU cannot be copied: a copy starts empty and
// re-analyses the pattern on its first use, so copied states stay independent.
struct TangentFactorisation {
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
  bool analysed = false;  // pattern analysed
  bool valid = false;     // holds the factors of the last K_T
  TangentFactorisation() = default;
  TangentFactorisation(const TangentFactorisation&) {}
  TangentFactorisation& operator=(const TangentFactorisation&) {
    analysed = valid = false;
    return *this;
  }
};

// Scratch of the solvers: trial element states and the factorised tangent (reused between
// solves when the options allow, as SOM-TA re-forms K_T only at selected steps).
struct SeatWorkspace {
  std::vector<BeamTrial> beam_trial;       // (nbeam)
  std::vector<double> absorber_trial;      // (nabsorber) trial stroke, m
  std::vector<double> absorber_trial_force;
  Eigen::VectorXd f_int;                   // (ndof) internal force, N / N·m
  Eigen::MatrixXd K;                       // (ndof × ndof) tangent
  Eigen::SparseMatrix<double> K_free;     // free–free block, pattern of the element connectivity
  TangentFactorisation factor;             // its LU (pattern analysed once)
  std::vector<int> coupled_nodes;          // nodes a configuration load couples (in the pattern)
  Eigen::MatrixXd load_stiffness;          // −∂L/∂u of the last configuration load (reused like K_T)
  Eigen::VectorXd rate;                    // (ndof) free-DoF rate of the last solve (m/s, rad/s); empty: none
};

struct SeatState {
  double time = 0.0;  // s, time of the last converged solve
  // Configuration.
  std::vector<Eigen::Vector3d> node_u_W;  // (nnode) displacement, m
  std::vector<Eigen::Matrix3d> node_R_W;  // (nnode) rotation of the node triad since t0
  std::vector<double> prescribed_rotation;  // (6·nnode) rotation already imposed on Prescribed rotational DoFs, rad
  // Velocities (dynamic solver only).
  std::vector<Eigen::Vector3d> node_v_W;  // (nnode) m/s
  std::vector<Eigen::Vector3d> node_w_W;  // (nnode) angular velocity, rad/s
  std::vector<Eigen::Vector3d> node_a_W, node_alpha_W;  // (nnode) accelerations of the last step
  // History (committed).
  std::vector<BeamHistory> beam_history;  // (nbeam)
  std::vector<double> absorber_stroke;    // (nabsorber) m
  // Ruptures (rupture.h): the beams opened so far, in the order they broke, and the DoFs a
  // quasi-static solve holds because they lost every element that stiffened them.
  std::vector<char> beam_open;            // (nbeam) 1: ruptured, carries nothing
  std::vector<Rupture> ruptures;
  std::vector<char> dof_held;             // (6·nnode) 1: held by the quasi-static solvers
  // Results (filled by commit).
  std::vector<BeamResult> beam_result;    // (nbeam)
  std::vector<double> absorber_force;     // (nabsorber) N, tension positive
  Eigen::VectorXd reaction;               // (6·nnode) support reactions on the structure (N, N·m); 0 on Free DoFs
  Eigen::VectorXd external_load;          // (6·nnode) last applied external load, tables included (N, N·m)
  Eigen::VectorXd user_load;              // (6·nnode) the part given by the caller of the last solve
  int newton_iterations = 0;              // of the last solve
  int tangent_factorisations = 0;         // total
  SeatWorkspace ws;
};

SeatState initial_state(const SeatModel& model);

// A converged state without its scratch (a copy of a SeatState also copies the dense tangent and
// the solver workspace): what a caller keeps to undo a solve.
struct SeatCheckpoint {
  double time = 0.0;
  std::vector<Eigen::Vector3d> node_u_W;
  std::vector<Eigen::Matrix3d> node_R_W;
  std::vector<double> prescribed_rotation;
  std::vector<BeamHistory> beam_history;
  std::vector<double> absorber_stroke;
  std::vector<char> beam_open;
  std::vector<Rupture> ruptures;
  std::vector<char> dof_held;
  std::vector<BeamResult> beam_result;
  std::vector<double> absorber_force;
  Eigen::VectorXd reaction, external_load, user_load;
};
SeatCheckpoint checkpoint(const SeatState& state);
// Back to the checkpoint; the factorised tangent is dropped (it belonged to the undone solve).
void restore(const SeatCheckpoint& checkpoint, SeatState& state);

}  // namespace sim::fe
