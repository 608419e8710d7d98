#include "sim/restraint/planar_wrap.h"

#include <Eigen/Geometry>
#include <array>
#include <cmath>

namespace sim::restraint {
namespace {

// 16-point Gauss-Legendre nodes and weights on [−1, 1] (positive half; symmetric).
constexpr std::array<double, 8> kGaussX = {0.0950125098376374, 0.2816035507792589, 0.4580167776572274,
                                           0.6178762444026438, 0.7554044083550030, 0.8656312023878318,
                                           0.9445750230732326, 0.9894009349916499};
constexpr std::array<double, 8> kGaussW = {0.1894506104550685, 0.1826034150449236, 0.1691565193950025,
                                           0.1495959888165767, 0.1246289712555339, 0.0951585116824928,
                                           0.0622535239386479, 0.0271524594117541};

// The section circle in the unit-sphere space y: y(θ) = c + r (u cos θ + v sin θ).
struct Circle {
  Eigen::Vector3d c, u, v;
  double r = 0.0;
  Eigen::Vector3d at(double theta) const { return c + r * (u * std::cos(theta) + v * std::sin(theta)); }
  Eigen::Vector3d tangent(double theta) const { return r * (-u * std::sin(theta) + v * std::cos(theta)); }
};

double angle_of(const Circle& k, const Eigen::Vector3d& y) {
  const Eigen::Vector3d d = y - k.c;
  return std::atan2(d.dot(k.v), d.dot(k.u));
}

}  // namespace

bool planar_wrap(const Eigen::Vector3d& start_W, const Eigen::Vector3d& end_W, const WrapObstacle& obstacle,
                 const Eigen::Vector3d& plane_n_W, int nodes, PlanarWrap& out) {
  const contact::Ellipsoid& e = obstacle.ellipsoid;
  const Eigen::Vector3d& a = e.semi_axes;
  auto to_y = [&](const Eigen::Vector3d& x_W) -> Eigen::Vector3d { return (e.R_WE.transpose() * (x_W - e.p_WE)).cwiseQuotient(a); };
  auto to_W = [&](const Eigen::Vector3d& y) -> Eigen::Vector3d { return e.p_WE + e.R_WE * y.cwiseProduct(a); };
  const Eigen::Vector3d yS = to_y(start_W), yP = to_y(end_W);
  // The plane in y-space: normal m (a covector: n_E scaled by a), through yS.
  const Eigen::Vector3d m = (e.R_WE.transpose() * plane_n_W).cwiseProduct(a).normalized();
  const double h = m.dot(yS);
  auto straight = [&] {
    out.nodes_W.resize(nodes);
    for (int i = 0; i < nodes; ++i) out.nodes_W[i] = start_W + (end_W - start_W) * (static_cast<double>(i) / (nodes - 1));
    out.touching.assign(nodes, -1);
    out.length = (end_W - start_W).norm();
    out.arc_mid_W.reset();
    return true;
  };
  Circle k;
  k.c = h * m;
  const double r2 = 1.0 - h * h;
  // The guide direction: the wrap side, projected into the plane.
  const Eigen::Vector3d g_raw = obstacle.wrap_side_E.cwiseQuotient(a);
  Eigen::Vector3d g = g_raw - g_raw.dot(m) * m;
  if (r2 <= 0.0) return straight();   // the plane misses the ellipsoid, and so does the line in it
  if (g.norm() < 1e-12) return false;  // the wrap side is normal to the plane: no side to choose
  k.r = std::sqrt(r2);
  k.u = g.normalized();
  k.v = m.cross(k.u);
  // The belt runs from the start over the guide side (θ = 0) to the end. Measure angles ψ = σθ
  // so that the start is at ψ_S ∈ (0, π] and the end at ψ_E ∈ [−π, 0): the taut path leaves the
  // start tangent at ψ_S − α_S and reaches the end's tangent at ψ_E + α_E (α = acos(r/d), d the
  // end's distance from the centre), the belt turning monotonically through the guide side. When
  // these tangent points pass each other the straight line clears the body on the guide side (the
  // belt lies in front of a body that has moved away from it); otherwise the body is between the
  // line and the belt, however far it has moved through the line, and the belt wraps it. The rule
  // is continuous: the arc shrinks to nothing exactly when the line becomes tangent.
  const Eigen::Vector3d wS = yS - k.c, wP = yP - k.c;
  const double dS = wS.norm(), dP = wP.norm();
  if (dS <= k.r * (1.0 + 1e-12) || dP <= k.r * (1.0 + 1e-12)) return false;  // an end inside the section
  const double phiS = angle_of(k, yS), phiP = angle_of(k, yP);
  if ((phiS > 0.0) == (phiP > 0.0)) return false;  // both ends on one side of the guide: ambiguous
  const double sigma = phiS > 0.0 ? 1.0 : -1.0;
  const double tS = sigma * phiS - std::acos(k.r / dS);  // ψ of the start's tangent point
  const double tP = sigma * phiP + std::acos(k.r / dP);  // ψ of the end's tangent point
  if (tS <= tP) return straight();
  const double t1 = sigma * tS, span = sigma * (tP - tS);  // θ from the start's tangent point
  // Nodes: start, n−2 on the arc (T1 … T2 evenly in θ), end. Equal steps in θ: each node is the
  // last one turned by δ (two sines for the arc instead of two per node; round-off ~n·ε).
  out.nodes_W.resize(nodes);
  out.touching.assign(nodes, 0);
  out.nodes_W.front() = start_W;
  out.nodes_W.back() = end_W;
  out.touching.front() = out.touching.back() = -1;
  const double delta = span / (nodes - 3);
  const double cos_d = std::cos(delta), sin_d = std::sin(delta);
  double c = std::cos(t1), s = std::sin(t1);
  for (int i = 1; i < nodes - 1; ++i) {
    out.nodes_W[i] = to_W(k.c + k.r * (k.u * c + k.v * s));
    const double c_next = c * cos_d - s * sin_d;
    s = s * cos_d + c * sin_d;
    c = c_next;
  }
  out.arc_mid_W = to_W(k.at(t1 + 0.5 * span));
  // Exact length: straight parts plus ∫|dX/dθ| dθ over the arc, the Gauss points at mid ± x_j·half
  // by the angle sums (one sine and cosine per pair of points).
  double arc = 0.0;
  const double half = 0.5 * span, mid = t1 + half;
  const double cos_m = std::cos(mid), sin_m = std::sin(mid);
  for (size_t j = 0; j < kGaussX.size(); ++j) {
    const double cos_x = std::cos(half * kGaussX[j]), sin_x = std::sin(half * kGaussX[j]);
    for (double sgn : {-1.0, 1.0}) {
      const double sin_th = sin_m * cos_x + sgn * cos_m * sin_x, cos_th = cos_m * cos_x - sgn * sin_m * sin_x;
      const Eigen::Vector3d tangent_y = k.r * (-k.u * sin_th + k.v * cos_th);
      arc += kGaussW[j] * (e.R_WE * tangent_y.cwiseProduct(a)).norm();
    }
  }
  arc *= std::abs(half);
  out.length = (out.nodes_W[1] - start_W).norm() + arc + (end_W - out.nodes_W[nodes - 2]).norm();
  return true;
}

std::optional<PlanarWrap> planar_wrap(const Eigen::Vector3d& start_W, const Eigen::Vector3d& end_W,
                                      const WrapObstacle& obstacle, const Eigen::Vector3d& plane_n_W, int nodes) {
  PlanarWrap out;
  if (!planar_wrap(start_W, end_W, obstacle, plane_n_W, nodes, out)) return std::nullopt;
  return out;
}

}  // namespace sim::restraint
