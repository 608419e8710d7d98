#include "sim/fe/beam_element.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "sim/fe/rotation.h"
#include "sim/fe/section_response.h"

namespace sim::fe {
namespace {

// Basic DoF indices.
constexpr int kU = 0, kTxI = 1, kTyI = 2, kTzI = 3, kTxJ = 4, kTyJ = 5, kTzJ = 6;

// Generalised strains at the end sections, e_a = D_a·d, e_b = D_b·d, rows (ε₀, κz, κy).
Eigen::Matrix<double, 3, 7> strain_matrix(int end, double length0) {
  Eigen::Matrix<double, 3, 7> D = Eigen::Matrix<double, 3, 7>::Zero();
  const double near = end == 0 ? -4.0 : 4.0, far = end == 0 ? -2.0 : 2.0;
  D(0, kU) = 1.0 / length0;
  D(1, end == 0 ? kTzI : kTzJ) = near / length0;
  D(1, end == 0 ? kTzJ : kTzI) = far / length0;
  D(2, end == 0 ? kTyI : kTyJ) = near / length0;
  D(2, end == 0 ? kTyJ : kTyI) = far / length0;
  return D;
}

// f = W_aᵀ·s_a + W_bᵀ·s_b: half the axial force from each end, the end moment at its own node.
Eigen::Matrix<double, 3, 7> work_matrix(int end) {
  Eigen::Matrix<double, 3, 7> W = Eigen::Matrix<double, 3, 7>::Zero();
  const double sign = end == 0 ? -1.0 : 1.0;
  W(0, kU) = 0.5;
  W(1, end == 0 ? kTzI : kTzJ) = sign;
  W(2, end == 0 ? kTyI : kTyJ) = sign;
  return W;
}

// Unreleased response at the total basic deformation d.
BasicResponse basic_unreleased(const Section& section, const Material& material, double length0,
                               const BeamHistory& history, const Vector7d& d, BeamTrial& trial) {
  BasicResponse r;
  for (int end = 0; end < 2; ++end) {
    const Eigen::Matrix<double, 3, 7> D = strain_matrix(end, length0);
    const Eigen::Matrix<double, 3, 7> W = work_matrix(end);
    const SectionResponse sr = integrate_section(section, material, D * d, history.fibre[end],
                                                 history.radial_scale[end], trial.fibre[end], trial.stress[end]);
    trial.resultant[end] = sr.s;
    r.f += W.transpose() * sr.s;
    r.K += W.transpose() * sr.S * D;
  }
  const double gj = material.G * section.J / length0;  // elastic torsion (SOM-TA 3.2)
  trial.torque = gj * (d(kTxJ) - d(kTxI));
  r.f(kTxI) -= trial.torque;
  r.f(kTxJ) += trial.torque;
  r.K(kTxI, kTxI) += gj;
  r.K(kTxJ, kTxJ) += gj;
  r.K(kTxI, kTxJ) -= gj;
  r.K(kTxJ, kTxI) -= gj;
  return r;
}

}  // namespace

Eigen::MatrixXd release_basis(const EndReleases& end_i, const EndReleases& end_j) {
  std::vector<Vector7d> columns;
  auto unit = [](std::initializer_list<int> idx) {
    Vector7d v = Vector7d::Zero();
    for (int k : idx) v(k) = 1.0;
    return v;
  };
  const bool axial = end_i[0] || end_j[0], shear_y = end_i[1] || end_j[1], shear_z = end_i[2] || end_j[2];
  const bool twist = end_i[3] || end_j[3];
  if (axial) columns.push_back(unit({kU}));
  if (shear_y) columns.push_back(unit({kTzI, kTzJ}));
  if (shear_z) columns.push_back(unit({kTyI, kTyJ}));
  if (twist) columns.push_back(unit({kTxJ}));
  if (end_i[4]) columns.push_back(unit({kTyI}));
  if (end_i[5]) columns.push_back(unit({kTzI}));
  if (end_j[4]) columns.push_back(unit({kTyJ}));
  if (end_j[5]) columns.push_back(unit({kTzJ}));
  // Orthonormal basis of their span (shear with both moments released is one redundant column).
  Eigen::MatrixXd basis(7, 0);
  for (const Vector7d& c : columns) {
    Vector7d v = c;
    for (int k = 0; k < basis.cols(); ++k) v -= basis.col(k).dot(v) * basis.col(k);
    if (v.norm() < 1e-9) continue;
    basis.conservativeResize(7, basis.cols() + 1);
    basis.col(basis.cols() - 1) = v.normalized();
  }
  return basis;
}

double frame_weight_i(const EndReleases& end_i, const EndReleases& end_j) {
  const bool moment_i = end_i[3] || end_i[4] || end_i[5], moment_j = end_j[3] || end_j[4] || end_j[5];
  if (moment_j && !moment_i) return 1.0;
  if (moment_i && !moment_j) return 0.0;
  return 0.5;
}

BeamHistory initial_beam_history(const Section& section, int nreleased) {
  BeamHistory h;
  for (int end = 0; end < 2; ++end) {
    h.fibre[end].assign(section.points.size(), FibreState{});
    h.radial_scale[end].assign(section.points.size(), 1.0);
  }
  h.release = Eigen::VectorXd::Zero(nreleased);
  return h;
}

BasicResponse beam_basic_response(const Section& section, const Material& material, double length0,
                                  const Eigen::MatrixXd& P, const BeamHistory& history, const Vector7d& d,
                                  BeamTrial& trial) {
  trial.release = history.release;
  if (P.cols() == 0) {
    trial.deformation = d;
    return basic_unreleased(section, material, length0, history, d, trial);
  }
  // Static condensation (eqs. 68–71) with the released deformations as element-internal unknowns:
  // Newton on Pᵀ·f(d + P·α) = 0 from the committed α, backtracking unless |r| falls by step/2
  // (plain Newton zig-zags across the kinks of a plastic section). Should Newton stall at a kink,
  // the iteration continues with a secant (Broyden) update of the elastic stiffness, reset to the
  // elastic stiffness whenever |r| grows: the elastic iteration alone converges monotonically
  // because every tangent modulus lies in (0, E], the secant update makes it fast.
  BasicResponse r;
  const double tolerance = 1e-12 * material.E * section.area * std::max(length0, 1e-3);  // N·m
  Eigen::VectorXd alpha_prev = trial.release, dalpha;
  double residual_prev = std::numeric_limits<double>::infinity(), step = 1.0;
  bool converged = false, elastic_iteration = false;
  Eigen::MatrixXd elastic_rr, secant;
  Eigen::VectorXd alpha_last, residual_last;
  double norm_last = std::numeric_limits<double>::infinity();
  for (int iter = 0; iter < 300; ++iter) {
    trial.deformation = d + P * trial.release;
    r = basic_unreleased(section, material, length0, history, trial.deformation, trial);
    const Eigen::VectorXd residual = P.transpose() * r.f;
    const double norm = residual.norm();
    if (norm <= std::max(tolerance, 1e-10 * r.f.cwiseAbs().maxCoeff())) {
      converged = true;
      break;
    }
    if (elastic_iteration) {
      const Eigen::VectorXd ds = trial.release - alpha_last, dy = residual - residual_last;
      if (norm > norm_last) {
        secant = elastic_rr;  // the secant model failed: back to the elastic stiffness
      } else if (ds.squaredNorm() > 0.0) {
        secant += (dy - secant * ds) * ds.transpose() / ds.squaredNorm();  // Broyden update
      }
      alpha_last = trial.release;
      residual_last = residual;
      norm_last = norm;
      Eigen::VectorXd step_alpha = secant.fullPivLu().solve(residual);
      if (!step_alpha.allFinite()) step_alpha = elastic_rr.ldlt().solve(residual), secant = elastic_rr;
      trial.release -= step_alpha;
      continue;
    }
    if (norm > (1.0 - 0.5 * step) * residual_prev) {  // backtrack along the last direction
      if (step > 1e-3) {
        step *= 0.5;
        trial.release = alpha_prev + step * dalpha;
        continue;
      }
      Material elastic = material;  // stalled: switch to the elastic stiffness
      elastic.yield1 = elastic.yield2 = std::numeric_limits<double>::infinity();
      BeamTrial scratch = trial;
      const BasicResponse e = basic_unreleased(section, elastic, length0, history, trial.deformation, scratch);
      elastic_rr = P.transpose() * e.K * P;
      secant = elastic_rr;
      elastic_iteration = true;
      alpha_last = trial.release;
      residual_last = residual;
      norm_last = norm;
      trial.release -= elastic_rr.ldlt().solve(residual);
      continue;
    }
    dalpha = -(P.transpose() * r.K * P).ldlt().solve(residual);
    alpha_prev = trial.release;
    residual_prev = norm;
    step = 1.0;
    trial.release += dalpha;
  }
  if (!converged) throw std::domain_error("released end forces did not converge");
  const Eigen::MatrixXd KP = r.K * P;
  const Eigen::MatrixXd Krr = P.transpose() * KP;
  const Eigen::MatrixXd PtK = P.transpose() * r.K;
  r.K -= KP * Krr.fullPivLu().solve(PtK);  // eq. 71
  r.f -= P * (P.transpose() * r.f);         // remove the (converged, ~0) released components
  return r;
}

bool basic_response_is_linear(const Section& section, const Material& material, bool local_buckling) {
  return material.elastic() && (!local_buckling || !std::isfinite(local_buckling_stress(section, material)));
}

ElasticBasic elastic_basic(const Section& section, const Material& material, double length0, const Eigen::MatrixXd& P) {
  BeamTrial scratch;
  const BeamHistory history = initial_beam_history(section, static_cast<int>(P.cols()));
  const BasicResponse r = basic_unreleased(section, material, length0, history, Vector7d::Zero(), scratch);
  ElasticBasic e;
  e.K = r.K;
  e.section_S = integrate_section(section, material, Eigen::Vector3d::Zero(), history.fibre[0], history.radial_scale[0],
                                  scratch.fibre[0], scratch.stress[0]).S;
  e.A.resize(P.cols(), 7);
  if (P.cols() == 0) return e;
  const Eigen::MatrixXd KP = r.K * P;
  const Eigen::MatrixXd Krr = P.transpose() * KP;
  const Eigen::MatrixXd PtK = P.transpose() * r.K;
  const Eigen::MatrixXd Krr_inv_PtK = Krr.fullPivLu().solve(PtK);
  e.A = -Krr_inv_PtK;
  e.K -= KP * Krr_inv_PtK;  // eq. 71
  return e;
}

BasicResponse elastic_basic_response(const ElasticBasic& e, const Eigen::MatrixXd& P, const Vector7d& d,
                                     BeamTrial& trial) {
  BasicResponse r;
  r.f.noalias() = e.K * d;
  r.K = e.K;
  trial.deformation = d;
  if (P.cols() == 0) return r;
  trial.release.noalias() = e.A * d;
  trial.deformation.noalias() += P * trial.release;
  return r;
}

void elastic_trial_sections(const ElasticBasic& elastic, const Section& section, const Material& material,
                            double length0, const BeamHistory& history, BeamTrial& trial) {
  // integrate_section's elastic branch without its section sums (they are elastic.section_S).
  const size_t n = section.points.size();
  for (int end = 0; end < 2; ++end) {
    const Eigen::Vector3d e = strain_matrix(end, length0) * trial.deformation;
    trial.fibre[end] = history.fibre[end];
    trial.stress[end].resize(n);
    const std::vector<double>& scale = history.radial_scale[end];
    for (size_t k = 0; k < n; ++k) {
      const SectionPoint& p = section.points[k];
      const double y = -scale[k] * p.y, z = scale[k] * p.z;
      trial.stress[end][k] = material.E * (e[0] + y * e[1] + z * e[2]);
    }
    trial.resultant[end] = elastic.section_S * e;
  }
  trial.torque = material.G * section.J / length0 * (trial.deformation(kTxJ) - trial.deformation(kTxI));
}

CorotationalFrame corotational_frame(const Eigen::Matrix3d& R_WE0, const Eigen::Vector3d& p_i_W,
                                     const Eigen::Vector3d& p_j_W, const Eigen::Matrix3d& R_i,
                                     const Eigen::Matrix3d& R_j, double weight_i) {
  CorotationalFrame fr;
  fr.weight_i = weight_i;
  const Eigen::Vector3d chord = p_j_W - p_i_W;
  fr.length = chord.norm();
  if (!(fr.length > 0.0)) throw std::domain_error("beam: element collapsed to zero length");
  const Eigen::Vector3d r1 = chord / fr.length;
  const Eigen::Vector3d q_i = R_i * R_WE0.col(1), q_j = R_j * R_WE0.col(1);
  const Eigen::Vector3d n3 = r1.cross(weight_i * q_i + (1.0 - weight_i) * q_j);
  if (n3.norm() < 1e-8) throw std::domain_error("beam: element frame undefined (chord parallel to the y reference)");
  const Eigen::Vector3d r3 = n3.normalized();
  fr.R_WR.col(0) = r1;
  fr.R_WR.col(1) = r3.cross(r1);
  fr.R_WR.col(2) = r3;
  fr.theta_i = rotation_vector(fr.R_WR.transpose() * R_i * R_WE0);
  fr.theta_j = rotation_vector(fr.R_WR.transpose() * R_j * R_WE0);
  fr.q_i_R = fr.R_WR.transpose() * q_i;
  fr.q_j_R = fr.R_WR.transpose() * q_j;
  return fr;
}

Vector7d basic_deformation(const CorotationalFrame& frame, double length0) {
  Vector7d d;
  d << frame.length - length0, frame.theta_i, frame.theta_j;
  return d;
}

void corotational_response(const CorotationalFrame& fr, const BasicResponse& basic, Vector12d& f_W, Matrix12d* K_W) {
  // All matrices below act on local components δd̄ = Eᵀ·δd, E = diag(R, R, R, R).
  const double l = fr.length;
  const double wi = fr.weight_i, wj = 1.0 - fr.weight_i;
  const Eigen::Vector3d q = wi * fr.q_i_R + wj * fr.q_j_R;
  const double eta = q(0) / q(1);
  const double eta11 = fr.q_i_R(0) / q(1), eta12 = fr.q_i_R(1) / q(1);
  const double eta21 = fr.q_j_R(0) / q(1), eta22 = fr.q_j_R(1) / q(1);

  // Spin of the element frame δw_r = Gᵀ·δd̄ (3 × 12).
  Eigen::Matrix<double, 3, 12> Gt = Eigen::Matrix<double, 3, 12>::Zero();
  Gt(0, 2) = eta / l;   Gt(0, 3) = wi * eta12;  Gt(0, 4) = -wi * eta11;
  Gt(0, 8) = -eta / l;  Gt(0, 9) = wj * eta22;  Gt(0, 10) = -wj * eta21;
  Gt(1, 2) = 1.0 / l;   Gt(1, 8) = -1.0 / l;
  Gt(2, 1) = -1.0 / l;  Gt(2, 7) = 1.0 / l;

  // Local end spins δw̄ = P·δd̄ (6 × 12), chord rate δu = r·δd̄.
  Eigen::Matrix<double, 6, 12> P = Eigen::Matrix<double, 6, 12>::Zero();
  P.block<3, 3>(0, 3).setIdentity();
  P.block<3, 3>(3, 9).setIdentity();
  P.block<3, 12>(0, 0) -= Gt;
  P.block<3, 12>(3, 0) -= Gt;
  Eigen::Matrix<double, 1, 12> r = Eigen::Matrix<double, 1, 12>::Zero();
  r(0) = -1.0;
  r(6) = 1.0;

  // δθ̄ = T_s⁻¹(θ̄)·δw̄ (block diagonal B_a); B = [r; B_a·P] (7 × 12).
  Eigen::Matrix<double, 6, 6> Ba = Eigen::Matrix<double, 6, 6>::Zero();
  Ba.block<3, 3>(0, 0) = tangent_inverse(fr.theta_i);
  Ba.block<3, 3>(3, 3) = tangent_inverse(fr.theta_j);

  const double N = basic.f(0);
  const Eigen::Matrix<double, 6, 1> m = basic.f.tail<6>();
  Eigen::Matrix<double, 6, 1> mbar;  // moments conjugate to the spins, B_aᵀ·m
  mbar.head<3>().noalias() = Ba.block<3, 3>(0, 0).transpose() * m.head<3>();
  mbar.tail<3>().noalias() = Ba.block<3, 3>(3, 3).transpose() * m.tail<3>();
  // f = Bᵀ·f_basic = rᵀ·N + Pᵀ·m̄ (B itself only for the tangent).
  Vector12d f_local;
  f_local.noalias() = P.transpose() * mbar;
  f_local(0) -= N;
  f_local(6) += N;

  const Eigen::Matrix3d R = fr.R_WR;
  for (int b = 0; b < 4; ++b) f_W.segment<3>(3 * b) = R * f_local.segment<3>(3 * b);
  if (K_W == nullptr) return;

  // 1. Material part.
  Eigen::Matrix<double, 7, 12> B;  // B_a is block diagonal: one 3 × 3 block per end
  B.row(0) = r;
  B.middleRows<3>(1).noalias() = Ba.block<3, 3>(0, 0) * P.topRows<3>();
  B.bottomRows<3>().noalias() = Ba.block<3, 3>(3, 3) * P.bottomRows<3>();
  // Small fixed sizes: coefficient-based products (Eigen sends products of more than ~20 in
  // rows + cols + depth to its blocked GEMM, whose packing dominates at these sizes).
  const Eigen::Matrix<double, 7, 12> KB = basic.K.lazyProduct(B);
  Matrix12d K;
  K.noalias() = B.transpose().lazyProduct(KB);
  // 2. Chord rotation: δr₁ = (I − r₁r₁ᵀ)/l·(δp_j − δp_i), times N.
  const Eigen::Matrix3d D3 = Eigen::Vector3d(0.0, 1.0, 1.0).asDiagonal() * (1.0 / l);
  K.block<3, 3>(0, 0) += N * D3;
  K.block<3, 3>(6, 6) += N * D3;
  K.block<3, 3>(0, 6) -= N * D3;
  K.block<3, 3>(6, 0) -= N * D3;
  // 3. Variation of T_s⁻ᵀ at fixed m: Pᵀ·K_h·P.
  Eigen::Matrix<double, 6, 12> KhP;  // K_h is block diagonal too
  const Eigen::Matrix3d Kh_i = tangent_inverse_transpose_derivative(fr.theta_i, m.head<3>()) * Ba.block<3, 3>(0, 0);
  const Eigen::Matrix3d Kh_j = tangent_inverse_transpose_derivative(fr.theta_j, m.tail<3>()) * Ba.block<3, 3>(3, 3);
  KhP.topRows<3>().noalias() = Kh_i * P.topRows<3>();
  KhP.bottomRows<3>().noalias() = Kh_j * P.bottomRows<3>();
  K.noalias() += P.transpose().lazyProduct(KhP);
  // 4. Rotation of the frame carrying the moment part n = Pᵀ·m̄: −Q·Gᵀ, Q = [S(n₁); …; S(n₄)].
  const Vector12d n = P.transpose() * mbar;
  Eigen::Matrix<double, 12, 3> Q;
  for (int b = 0; b < 4; ++b) Q.block<3, 3>(3 * b, 0) = skew(n.segment<3>(3 * b));
  K.noalias() -= Q.lazyProduct(Gt);
  // 5. Variation of G at fixed m̄: −Σ_k v_k·∂G[:,k]/∂d̄, v = m̄_i + m̄_j.
  const Eigen::Vector3d v = mbar.head<3>() + mbar.tail<3>();
  auto dq = [&](const Eigen::Vector3d& qk, int node) {  // ∂q̄_k/∂d̄ = −S(q̄_k)·(Sel_k − Gᵀ)
    Eigen::Matrix<double, 3, 12> sel_minus_g = -Gt;
    sel_minus_g.block<3, 3>(0, node == 0 ? 3 : 9) += Eigen::Matrix3d::Identity();
    return Eigen::Matrix<double, 3, 12>(-skew(qk) * sel_minus_g);
  };
  const Eigen::Matrix<double, 3, 12> dqi = dq(fr.q_i_R, 0), dqj = dq(fr.q_j_R, 1);
  const Eigen::Matrix<double, 3, 12> dqm = wi * dqi + wj * dqj;
  auto ratio = [&](const Eigen::Matrix<double, 1, 12>& dnum, double value) {  // δ(num/q̄₂)
    return Eigen::Matrix<double, 1, 12>((dnum - value * dqm.row(1)) / q(1));
  };
  const Eigen::Matrix<double, 1, 12> deta = ratio(dqm.row(0), eta);
  const Eigen::Matrix<double, 1, 12> deta11 = ratio(dqi.row(0), eta11), deta12 = ratio(dqi.row(1), eta12);
  const Eigen::Matrix<double, 1, 12> deta21 = ratio(dqj.row(0), eta21), deta22 = ratio(dqj.row(1), eta22);
  const Eigen::Matrix<double, 1, 12> dinv_l = -r / (l * l);  // δ(1/l)
  Matrix12d dGv = Matrix12d::Zero();                          // Σ_k v_k·∂G[:,k]/∂d̄
  const Eigen::Matrix<double, 1, 12> deta_l = deta / l + eta * dinv_l;
  dGv.row(2) += v(0) * deta_l;
  dGv.row(8) -= v(0) * deta_l;
  dGv.row(3) += v(0) * wi * deta12;
  dGv.row(4) -= v(0) * wi * deta11;
  dGv.row(9) += v(0) * wj * deta22;
  dGv.row(10) -= v(0) * wj * deta21;
  dGv.row(2) += v(1) * dinv_l;
  dGv.row(8) -= v(1) * dinv_l;
  dGv.row(1) -= v(2) * dinv_l;
  dGv.row(7) += v(2) * dinv_l;
  K -= dGv;

  // Back to W: K_W = E·K·Eᵀ.
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b) K_W->block<3, 3>(3 * a, 3 * b) = R * K.block<3, 3>(3 * a, 3 * b) * R.transpose();
}

void offset_to_nodes(const Eigen::Vector3d& r_i_W, const Eigen::Vector3d& r_j_W, Vector12d& f_W, Matrix12d* K_W) {
  // δp_end = δp_node − S(r)·δw  =>  T = [[I, −S(r)], [0, I]] per end.
  Matrix12d T = Matrix12d::Identity();
  T.block<3, 3>(0, 3) = -skew(r_i_W);
  T.block<3, 3>(6, 9) = -skew(r_j_W);
  const Vector12d f_end = f_W;
  f_W = T.transpose() * f_end;
  if (K_W == nullptr) return;
  const Matrix12d KT = K_W->lazyProduct(T);
  K_W->noalias() = T.transpose().lazyProduct(KT);
  K_W->block<3, 3>(3, 3) += skew(f_end.segment<3>(0)) * skew(r_i_W);  // δ(r × F) from δr = −S(r)·δw
  K_W->block<3, 3>(9, 9) += skew(f_end.segment<3>(6)) * skew(r_j_W);
}

}  // namespace sim::fe
