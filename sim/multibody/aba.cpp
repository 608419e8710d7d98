#include "sim/multibody/aba.h"

#include <Eigen/Cholesky>
#include <stdexcept>

#include "sim/multibody/kinematics.h"

namespace sim::mb {

namespace {

// D⁻¹ for the small SPD joint matrix D = Sᵀ Iᴬ S (n = nv of one joint). A numeric helper, not a
// joint-type branch: fixed-size code for the sizes that occur (1, 2, 3, 6) is ~3× faster than the
// dynamic-size Cholesky.
JointMatrix inverse_spd(const JointMatrix& D) {
  switch (D.rows()) {
    case 1: return JointMatrix::Constant(1, 1, 1.0 / D(0, 0));
    case 2: return JointMatrix(Eigen::Matrix2d(D).inverse());
    case 3: return JointMatrix(Eigen::Matrix3d(D).inverse());
    case 6: return JointMatrix(Eigen::Matrix<double, 6, 6>(D).llt().solve(Mat6::Identity()));
    default: return D.llt().solve(JointMatrix::Identity(D.rows(), D.cols()));
  }
}

// Pass 2 for body i with a joint of N DoFs (N > 0): U = I^A S, D⁻¹, u, and the articulated
// inertia and bias I^a, p^a handed to the parent. Fixed-size for the DoF counts that occur, so
// Eigen unrolls the 6×N products (a dynamic-size 6×N product pays its size dispatch each call).
template <int N>
void articulate_body(const Tree& tree, const VecX& tau, TreeData& d, int i, Mat6& Ia, Force& pa) {
  using MatS = Eigen::Matrix<double, 6, N>;
  using MatD = Eigen::Matrix<double, N, N>;
  const int n = tree.body_nv[i];
  const MatS S = d.joint[i].S.leftCols(n);
  const MatS U = d.IA[i] * S;
  const MatD D = S.transpose() * U;
  MatD Dinv;
  if constexpr (N <= 3) Dinv = D.inverse();
  else Dinv = D.llt().solve(MatD::Identity());
  const Eigen::Matrix<double, N, 1> u = tau.segment(tree.body_v_adr[i], n) - S.transpose() * d.pA[i].vector();
  const MatS UDinv = U * Dinv;
  d.U[i] = U;
  d.Dinv[i] = Dinv;
  d.u[i] = u;
  Ia.noalias() -= UDinv * U.transpose();
  pa = d.pA[i] + Force(Vec6(Ia * d.c[i].vector() + UDinv * u));
}

// Pass 2 for a one-DoF joint (hinge, slider): the same in scalars.
void articulate_body_1(const Tree& tree, const VecX& tau, TreeData& d, int i, Mat6& Ia, Force& pa) {
  const Vec6 S = d.joint[i].S.col(0);
  const Vec6 U = d.IA[i] * S;
  const double Dinv = 1.0 / S.dot(U);
  const double u = tau(tree.body_v_adr[i]) - S.dot(d.pA[i].vector());
  d.U[i] = U;
  d.Dinv[i] = JointMatrix::Constant(1, 1, Dinv);
  d.u[i] = JointVector::Constant(1, u);
  Ia.noalias() -= (Dinv * U) * U.transpose();
  pa = d.pA[i] + Force(Vec6(Ia * d.c[i].vector() + (Dinv * u) * U));
}

// Pass 2 for a joint of any DoF count (dynamic sizes).
void articulate_body_any(const Tree& tree, const VecX& tau, TreeData& d, int i, Mat6& Ia, Force& pa) {
  const MotionSubspace& S = d.joint[i].S;
  d.U[i] = d.IA[i] * S;
  const JointMatrix D = S.transpose() * d.U[i];
  d.Dinv[i] = inverse_spd(D);
  d.u[i] = tau.segment(tree.body_v_adr[i], tree.body_nv[i]) - S.transpose() * d.pA[i].vector();
  const MotionSubspace UDinv = d.U[i] * d.Dinv[i];
  Ia -= UDinv * d.U[i].transpose();
  pa = d.pA[i] + Force(Vec6(Ia * d.c[i].vector() + UDinv * d.u[i]));
}

}  // namespace

VecX aba(const Tree& tree, const VecX& q, const VecX& v, const VecX& tau, const BodyForces& f_ext_W, TreeData& d) {
  forward_kinematics(tree, q, v, d);
  return aba_from_kinematics(tree, tau, f_ext_W, d);
}

VecX aba_from_kinematics(const Tree& tree, const VecX& tau, const BodyForces& f_ext_W, TreeData& d) {
  VecX qdd;
  aba_from_kinematics(tree, tau, f_ext_W, d, qdd);
  return qdd;
}

void aba_from_kinematics(const Tree& tree, const VecX& tau, const BodyForces& f_ext_W, TreeData& d, VecX& qdd) {
  if (tau.size() != tree.nv) throw std::invalid_argument("aba: tau has the wrong size");
  if (!f_ext_W.empty() && static_cast<int>(f_ext_W.size()) != tree.nbody)
    throw std::invalid_argument("aba: f_ext_W must have nbody entries or none");
  // Pass 1 (outward): v_i, c_i (forward_kinematics, done); I^A_i = I_i; p^A_i = v × I v − ᶦX₀* f_ext.
  for (int i = 0; i < tree.nbody; ++i) {
    const SpatialInertia& I = tree.body_inertia[i];
    d.IA[i] = I.matrix();
    d.pA[i] = crf(d.V_WB[i], I * d.V_WB[i]);
    if (!f_ext_W.empty()) d.pA[i] -= d.X_WB[i].apply_transpose(f_ext_W[i]);
  }
  // Pass 2 (inward): U = I^A S, D = Sᵀ U, u = τ − Sᵀ p^A; I^a = I^A − U D⁻¹ Uᵀ;
  // p^a = p^A + I^a c + U D⁻¹ u; I^A_λ += ᵏX_i* I^a ᶦX_λ; p^A_λ += ᵏX_i* p^a.
  for (int i = tree.nbody - 1; i >= 0; --i) {
    Mat6 Ia = d.IA[i];
    Force pa = d.pA[i] + Force(Vec6(Ia * d.c[i].vector()));
    switch (tree.body_nv[i]) {
      case 0: break;
      case 1: articulate_body_1(tree, tau, d, i, Ia, pa); break;
      case 2: articulate_body<2>(tree, tau, d, i, Ia, pa); break;
      case 3: articulate_body<3>(tree, tau, d, i, Ia, pa); break;
      case 6: articulate_body<6>(tree, tau, d, i, Ia, pa); break;
      default: articulate_body_any(tree, tau, d, i, Ia, pa);
    }
    const int lambda = tree.body_parent[i];
    if (lambda >= 0) {
      d.IA[lambda] += d.X_PB[i].apply_articulated(Ia);  // ᵏX_i* Iᵃ ᶦX_λ
      d.pA[lambda] += d.X_PB[i].apply(pa);
    }
  }
  // Pass 3 (outward): a'_i = ᶦX_λ a_λ + c_i; q̈_i = D⁻¹(u − Uᵀ a'_i); a_i = a'_i + S q̈_i.
  const Motion a0(Vec3::Zero(), Vec3(-tree.gravity_W));
  qdd.resize(tree.nv);
  for (int i = 0; i < tree.nbody; ++i) {
    const int lambda = tree.body_parent[i];
    Motion a = d.X_PB[i].apply_transpose(lambda < 0 ? a0 : d.a[lambda]) + d.c[i];
    const int ni = tree.body_nv[i];
    if (ni > 0) {
      const JointVector qdd_i = d.Dinv[i] * (d.u[i] - d.U[i].transpose() * a.vector());
      qdd.segment(tree.body_v_adr[i], ni) = qdd_i;
      a += Motion(Vec6(d.joint[i].S * qdd_i));
    }
    d.a[i] = a;
    d.A_WB[i] = a - d.X_WB[i].apply_transpose(a0);  // kinematic acceleration, as forward_acceleration gives
  }
}

}  // namespace sim::mb
