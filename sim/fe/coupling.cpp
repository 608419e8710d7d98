#include "sim/fe/coupling.h"

#include <stdexcept>

#include "sim/fe/queries.h"

namespace sim::fe {
namespace {

std::array<double, 4> bilinear_weights(double xi, double eta) {
  return {(1 - xi) * (1 - eta), xi * (1 - eta), (1 - xi) * eta, xi * eta};
}

void check_quad(const SeatModel& m, const Quad& q) {
  for (int n : q)
    if (n < 0 || n >= m.nnode) throw std::invalid_argument("quad: node index out of range");
}

// The bilinear point (ξ, η) of corners c.
Eigen::Vector3d bilinear_point(const std::array<Eigen::Vector3d, 4>& c, double xi, double eta) {
  const std::array<double, 4> w = bilinear_weights(xi, eta);
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (int k = 0; k < 4; ++k) p += w[k] * c[k];
  return p;
}

std::array<Eigen::Vector3d, 4> corners(const SeatModel& m, const SeatState& s, const Quad& q) {
  check_quad(m, q);
  std::array<Eigen::Vector3d, 4> c;
  for (int k = 0; k < 4; ++k) c[k] = node_position(m, s, q[k]);
  return c;
}

}  // namespace

Eigen::Vector3d quad_point(const SeatModel& m, const SeatState& s, const Quad& q, double xi, double eta) {
  return bilinear_point(corners(m, s, q), xi, eta);
}

Eigen::Vector2d quad_coordinates(const SeatModel& m, const SeatState& s, const Quad& q, const Eigen::Vector3d& p_W) {
  const std::array<Eigen::Vector3d, 4> c = corners(m, s, q);
  // Newton on ½|r|²: the Hessian is JᵀJ plus r·∂²p/∂ξ∂η off the diagonal (the twist of a warped
  // quad, t = r₀ − r₁ − f₀ + f₁), which Gauss–Newton leaves out and then converges only linearly
  // (6–7 iterations on the seat's pans). Where that term makes the Hessian indefinite (a point
  // far off a strongly warped quad) the Gauss–Newton step is taken. Same stationary point.
  const Eigen::Vector3d twist = c[0] - c[1] - c[2] + c[3];
  Eigen::Vector2d x(0.5, 0.5);
  for (int iter = 0; iter < 20; ++iter) {
    const double xi = x(0), eta = x(1);
    const Eigen::Vector3d r = bilinear_point(c, xi, eta) - p_W;
    Eigen::Matrix<double, 3, 2> J;
    J.col(0) = (1 - eta) * (c[1] - c[0]) + eta * (c[3] - c[2]);
    J.col(1) = (1 - xi) * (c[2] - c[0]) + xi * (c[3] - c[1]);
    Eigen::Matrix2d H = J.transpose() * J;
    const double h12 = r.dot(twist);
    if (H.determinant() > h12 * h12) H(0, 1) += h12, H(1, 0) += h12;
    const Eigen::Vector2d dx = H.ldlt().solve(-J.transpose() * r);
    x += dx;
    if (dx.norm() < 1e-13) break;
  }
  return x;
}

void add_force_on_quad(const SeatModel& m, const SeatState& s, const Quad& q, const Eigen::Vector3d& p_W,
                       const Eigen::Vector3d& F_W, Eigen::VectorXd& load) {
  const Eigen::Vector2d x = quad_coordinates(m, s, q, p_W);
  const std::array<double, 4> w = bilinear_weights(x(0), x(1));
  for (int k = 0; k < 4; ++k) load.segment<3>(6 * q[k]) += w[k] * F_W;
}

Eigen::Vector3d point_on_node(const SeatModel& m, const SeatState& s, int node, const Eigen::Vector3d& r0_W) {
  return node_position(m, s, node) + s.node_R_W.at(node) * r0_W;
}

void add_force_on_node(const SeatModel& m, const SeatState& s, int node, const Eigen::Vector3d& r0_W,
                       const Eigen::Vector3d& F_W, Eigen::VectorXd& load) {
  if (node < 0 || node >= m.nnode) throw std::invalid_argument("add_force_on_node: node index out of range");
  load.segment<3>(6 * node) += F_W;
  load.segment<3>(6 * node + 3) += (s.node_R_W[node] * r0_W).cross(F_W);
}

}  // namespace sim::fe
