#pragma once
// Two-node 3-D beam: basic (co-rotated) response from end-section integration, end releases by
// static condensation, and the co-rotational transformation to global forces and tangent.
//
// Basic deformations (7) in the co-rotated element frame R (SOM-TA 3.2: rigid motion of a frame
// that follows the element plus small distortions; Battini & Pacoste 2002 for the 3-D frame):
//   d = (u, θ̄x_i, θ̄y_i, θ̄z_i, θ̄x_j, θ̄y_j, θ̄z_j),  u = l − l₀,  θ̄ = log(Rᵀ·R_node·R_E0).
// Interpolation: axial and twist linear, bending cubic Hermite (transverse end displacements are
// zero in R). Hermite curvature is linear along the element; at the end sections a, b:
//   κ_a = (−4·θ̄_i − 2·θ̄_j)/l₀,   κ_b = (2·θ̄_i + 4·θ̄_j)/l₀,   ε₀ = u/l₀.
// The end-section resultants s_a, s_b (section_response.h) are interpolated linearly along the
// length, which is exact for an unloaded beam; then f = ∫ Bᵀ·s dx integrates in closed form to
//   f_u = (N_a + N_b)/2,  f_θi = −M_a,  f_θj = +M_b  (for each of y, z),  torsion ±GJ·φ/l₀,
// and the consistent tangent is K = W_aᵀ·S_a·D_a + W_bᵀ·S_b·D_b (equal to the 2-point Gauss rule
// of ∫ Bᵀ·S(x)·B dx with S linear, and to the classical matrix of figure 18 when elastic).
#include <array>
#include <vector>

#include <Eigen/Dense>

#include "sim/fe/material.h"
#include "sim/fe/section.h"

namespace sim::fe {

using Vector7d = Eigen::Matrix<double, 7, 1>;
using Matrix7d = Eigen::Matrix<double, 7, 7>;
using Vector12d = Eigen::Matrix<double, 12, 1>;
using Matrix12d = Eigen::Matrix<double, 12, 12>;

// Release codes of one end, in element axes: (Fx, Fy, Fz, Mx, My, Mz), true = released.
using EndReleases = std::array<bool, 6>;

// Columns spanning the released basic deformations (7 × n_released, orthonormal), eq. 68:
//   Fx → u;  Fy → θ̄z_i + θ̄z_j (a transverse slide is a chord rotation);  Fz → θ̄y_i + θ̄y_j;
//   Mx → twist θ̄x_j;  My, Mz at end i → θ̄y_i, θ̄z_i;  at end j → θ̄y_j, θ̄z_j.
Eigen::MatrixXd release_basis(const EndReleases& end_i, const EndReleases& end_j);

// History of one beam (committed at converged steps).
struct BeamHistory {
  std::array<std::vector<FibreState>, 2> fibre;    // end sections a (node i) and b (node j)
  std::array<std::vector<double>, 2> radial_scale;  // local-buckling scale of each point, (0, 1]
  Eigen::VectorXd release;                          // released basic deformations α (eqs. 68–70)
};
BeamHistory initial_beam_history(const Section& section, int nreleased);

// Trial values of one evaluation (workspace), committed into BeamHistory on convergence.
struct BeamTrial {
  std::array<std::vector<FibreState>, 2> fibre;
  std::array<std::vector<double>, 2> stress;           // Pa, per section point
  std::array<Eigen::Vector3d, 2> resultant;            // (N, Mz, My) at ends a, b
  double torque = 0.0;                                 // N·m
  Eigen::VectorXd release;
  Vector7d deformation = Vector7d::Zero();             // d + P·α
  Vector12d end_force_W = Vector12d::Zero();           // nodes on element (F_i, M_i, F_j, M_j), W
  Eigen::Matrix3d R_WR = Eigen::Matrix3d::Identity();  // co-rotated frame of the evaluation
};

struct BasicResponse {
  Vector7d f = Vector7d::Zero();  // (N, m̄_i, m̄_j), conjugate to d
  Matrix7d K = Matrix7d::Zero();  // df/dd, condensed (eq. 71)
};

// (d, committed history) -> condensed basic force and tangent. With releases, α solves
// Pᵀ·f(d + P·α) = 0 by Newton from the committed α (one iteration when elastic); then
//   K* = K − K·P·(Pᵀ·K·P)⁻¹·Pᵀ·K.
BasicResponse beam_basic_response(const Section& section, const Material& material, double length0,
                                  const Eigen::MatrixXd& release_basis, const BeamHistory& history,
                                  const Vector7d& d, BeamTrial& trial);

// An elastic element whose section never buckles (no buckling diameter, or local buckling off)
// responds linearly in its basic deformations: with K the unreleased 7×7 stiffness of
// beam_basic_response, the released deformations are α = A·d, A = −(Pᵀ·K·P)⁻¹·Pᵀ·K, and the
// condensed response is f = K*·d, K* = K − K·P·(Pᵀ·K·P)⁻¹·Pᵀ·K (eq. 71). Both maps are constant,
// so they are formed once per element (seat_builder) instead of at every evaluation.
struct ElasticBasic {
  Matrix7d K = Matrix7d::Zero();                                           // K*
  Eigen::Matrix<double, Eigen::Dynamic, 7, Eigen::ColMajor, 7, 7> A;  // (n_released × 7)
  Eigen::Matrix3d section_S = Eigen::Matrix3d::Zero();                     // ds/de of either end section
};

// True when beam_basic_response is linear for this section and material over the whole history:
// elastic material and a section whose radial scales stay 1 (eq. 77 never applies).
bool basic_response_is_linear(const Section& section, const Material& material, bool local_buckling);

// K* and A of an element for which basic_response_is_linear (radial scales 1).
ElasticBasic elastic_basic(const Section& section, const Material& material, double length0,
                           const Eigen::MatrixXd& release_basis);

// beam_basic_response of a linear element from its precomputed maps: fills trial.release and
// trial.deformation only; the section stresses, resultants and torque follow from the deformation
// when they are needed (elastic_trial_sections).
BasicResponse elastic_basic_response(const ElasticBasic& elastic, const Eigen::MatrixXd& release_basis,
                                     const Vector7d& d, BeamTrial& trial);

// Section state of a linear element's trial from its total deformation trial.deformation
// (d + P·α): point stresses σ = E·ε, resultants, torque and the (unchanged) fibre states, the
// values beam_basic_response leaves.
void elastic_trial_sections(const ElasticBasic& elastic, const Section& section, const Material& material,
                            double length0, const BeamHistory& history, BeamTrial& trial);

// Current co-rotated frame of an element (Battini & Pacoste 2002): r₁ along the chord,
// q = (w_i·R_i + w_j·R_j)·R_E0·e₂, r₃ = r₁ × q / |r₁ × q|, r₂ = r₃ × r₁, w_i + w_j = 1.
// w_i = w_j = ½ normally; an end with released moments does not steer the frame (its weight is
// 0), so that no moment reaches a node through the frame's twist (a ball end carries exactly none).
struct CorotationalFrame {
  Eigen::Matrix3d R_WR;     // columns r₁ r₂ r₃ in W
  double length = 0.0;      // current chord length l, m
  Eigen::Vector3d theta_i;  // θ̄ at end i, rad
  Eigen::Vector3d theta_j;
  Eigen::Vector3d q_i_R, q_j_R;  // R_i·R_E0·e₂ and R_j·R_E0·e₂ in R
  double weight_i = 0.5;         // w_i (w_j = 1 − w_i)
};

// (element ends p_i, p_j, nodal rotations R_i, R_j) -> frame. Throws std::domain_error if the
// element has zero length or twisted through 90° (r₁ ∥ q).
CorotationalFrame corotational_frame(const Eigen::Matrix3d& R_WE0, const Eigen::Vector3d& p_i_W,
                                     const Eigen::Vector3d& p_j_W, const Eigen::Matrix3d& R_i, const Eigen::Matrix3d& R_j,
                                     double weight_i = 0.5);

// w_i for the releases of an element: ½, or 1 / 0 when only end j / end i releases a moment.
double frame_weight_i(const EndReleases& end_i, const EndReleases& end_j);

Vector7d basic_deformation(const CorotationalFrame& frame, double length0);

// (frame, basic force and tangent) -> global end force f (12: F_i, M_i, F_j, M_j in W) and the
// consistent tangent with respect to (δp_i, δw_i, δp_j, δw_j) (spatial spins): the material part
// Bᵀ·K·B plus the geometric terms of the chord, of T_s⁻¹ and of the frame (non-symmetric).
void corotational_response(const CorotationalFrame& frame, const BasicResponse& basic, Vector12d& f_W,
                           Matrix12d* K_W);

// Rigid end offsets (eq. 66 as rigid arms): end = node + r, r = R_node·r₀. Maps the end force and
// tangent to the nodes in place: M_node = M_end + r × F_end, plus the arm's geometric term.
void offset_to_nodes(const Eigen::Vector3d& r_i_W, const Eigen::Vector3d& r_j_W, Vector12d& f_W, Matrix12d* K_W);

}  // namespace sim::fe
