#include "sim/solver/wsu_airbag_run.h"

#include <algorithm>

#include "sim/airbag/bag_geometry.h"
#include "sim/multibody/kinematics.h"
#include "sim/multibody/point_kinematics.h"
#include "sim/solver/dynamics.h"
#include "sim/solver/state.h"

namespace sim::solver {
namespace {

// The torso's c.g. (the torso ellipsoid's centre) in S.
Eigen::Vector3d torso_in_sled(const State& s, const WsuAirbagModel& a) {
  return s.sled.R_WS.transpose() * (s.ellipsoid_W[a.torso].p_WE - s.sled.p_WSo_W);
}

}  // namespace

void initial_wsu_airbags(const Model& m, State& s) {
  s.wsu_airbag.clear();
  for (const WsuAirbagModel& a : m.wsu_airbags) s.wsu_airbag.push_back(airbag::wsu_initial(a.params));
}

void locate_wsu_airbag(const Model& m, State& s, size_t i) {
  const WsuAirbagModel& a = m.wsu_airbags[i];
  const airbag::WsuBagState& bag = s.wsu_airbag[i];
  WsuAirbagResult& r = s.wsu_airbag_result[i];
  r.bag_force = airbag::wsu_force_now(a.params, bag, torso_in_sled(s, a));
  r.deflection.assign(a.ellipsoids.size(), 0.0);
  r.p_W.assign(a.ellipsoids.size(), Eigen::Vector3d::Zero());
  if (bag.t_contact < 0.0) return;
  const Eigen::Vector3d n_W = s.sled.R_WS * a.params.axis;  // into the bag
  const Eigen::Vector3d plane_W = s.sled.p_WSo_W + s.sled.R_WS * (a.p_SA - bag.R_tau * a.params.axis);
  for (size_t k = 0; k < a.ellipsoids.size(); ++k) {
    const contact::Ellipsoid& e = s.ellipsoid_W[a.ellipsoids[k]];
    r.p_W[k] = e.p_WE + e.support_offset(n_W);
    r.deflection[k] = (r.p_W[k] - plane_W).dot(n_W);
  }
}

void wsu_airbag_force(const Model& m, State& s, size_t i) {
  const WsuAirbagModel& a = m.wsu_airbags[i];
  WsuAirbagResult& r = s.wsu_airbag_result[i];
  r.f_W.assign(a.ellipsoids.size(), Eigen::Vector3d::Zero());
  r.force = 0.0;
  if (!(r.bag_force > 0.0)) return;
  const Eigen::Vector3d n_W = s.sled.R_WS * a.params.axis;
  const double share = r.bag_force / static_cast<double>(a.ellipsoids.size());  // F_T / TNE
  for (size_t k = 0; k < a.ellipsoids.size(); ++k) {
    if (!(r.deflection[k] > 0.0)) continue;
    const double eta = std::min(r.deflection[k] / a.full_force_deflection, 1.0);
    r.f_W[k] = -eta * share * n_W;
    r.force += eta * share;
    const int body = m.ellipsoids[a.ellipsoids[k]].body;
    mb::add_point_force_W(m.tree, s.f_ext_W, body, r.p_W[k], r.f_W[k]);
    s.power += r.f_W[k].dot(mb::v_WBo_W(s.data, body) + mb::w_WB_W(s.data, body).cross(r.p_W[k] - s.data.X_WB[body].p()));
  }
}

void commit_wsu_airbag(const Model& m, State& s, size_t i, double dt) {
  const WsuAirbagModel& a = m.wsu_airbags[i];
  const Eigen::Vector3d p_WA = s.sled.p_WSo_W + s.sled.R_WS * a.p_SA;
  // (2.2): any named ellipsoid overlapping the free bag's sphere of radius R.
  auto touching = [&](double R) {
    const airbag::BagShape sphere{Eigen::Vector3d::Constant(R)};
    return std::any_of(a.ellipsoids.begin(), a.ellipsoids.end(), [&](int e) {
      return airbag::bag_contact(sphere, s.sled.R_WS, p_WA, s.ellipsoid_W[e]).touching();
    });
  };
  airbag::wsu_commit(a.params, s.wsu_airbag[i], s.mb.t, dt, torso_in_sled(s, a), touching);
}

}  // namespace sim::solver
