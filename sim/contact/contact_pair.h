#pragma once
// A contact pair: any normal law (ExponentialCushion, TabulatedContact, FoamSphereContact,
// SpringDamperContact) plus Coulomb friction, applied to a ContactPoint from any geometry routine.
//
// Per step the solver does, for each pair:
//   fwd_position:  c = contact_ellipsoid_plane(A, B)  (or _ellipsoid, _mesh)
//   fwd_force:     f = pair.force(state, c, motion_A, motion_B)   → f.f_A_W on A at f.p_WC,
//                                                                  −f.f_A_W on B there
//   after an accepted step of length dt: pair.commit(state, c, motion_A, motion_B, dt)
// force() is pure (RK substeps may call it any number of times); commit() advances the history
// (hysteresis, stick spring) and the energy accounts.
#include <algorithm>

#include "sim/contact/contact_point.h"
#include "sim/contact/coulomb_friction.h"

namespace sim::contact {

template <class NormalLaw>
class ContactPair {
 public:
  struct State {
    typename NormalLaw::State normal;
    CoulombFriction::State friction;
  };

  ContactPair(NormalLaw law, CoulombFriction friction) : law_(std::move(law)), friction_(std::move(friction)) {}

  // (state, contact, motions) → force on A and its point of action. Zero when not touching.
  ContactForce force(const State& s, const ContactPoint& c, const BodyMotion& a, const BodyMotion& b) const {
    if (!c.touching()) return make_contact_force(c, 0.0, Eigen::Vector3d::Zero());
    const ContactVelocity v = contact_velocity(c, a, b);
    const double fn = law_.force(s.normal, c.penetration, v.penetration_rate).total;
    return make_contact_force(c, fn, friction_.force(s.friction, v.v_t_W, fn));
  }

  // The deformation-dependent part of force(): the elastic normal force alone (≥ 0), without
  // damping or friction. Continuous in the geometry, unlike force(), whose damping term jumps to
  // C·δ̇ as a contact closes; the seat's equilibrium iterations follow this part.
  ContactForce elastic_force(const State& s, const ContactPoint& c, const BodyMotion& a, const BodyMotion& b) const {
    if (!c.touching()) return make_contact_force(c, 0.0, Eigen::Vector3d::Zero());
    const ContactVelocity v = contact_velocity(c, a, b);
    const double fn = std::max(0.0, law_.force(s.normal, c.penetration, v.penetration_rate).elastic);
    return make_contact_force(c, fn, Eigen::Vector3d::Zero());
  }

  // Accepts a step of length dt (s) that ended in contact state c.
  void commit(State& s, const ContactPoint& c, const BodyMotion& a, const BodyMotion& b, double dt) const {
    const ContactVelocity v = c.in_range ? contact_velocity(c, a, b) : ContactVelocity{};
    const double delta = c.in_range ? c.penetration : -1.0;
    const double fn = c.touching() ? law_.force(s.normal, delta, v.penetration_rate).total : 0.0;
    law_.commit(s.normal, delta, v.penetration_rate);
    friction_.commit(s.friction, c.touching() ? v.v_t_W : Eigen::Vector3d::Zero(), fn, c.n_W, dt);
  }

  // Work done on the pair and energy dissipated by it so far (J).
  double work(const State& s) const { return s.normal.energy.work + s.friction.energy.work; }
  double dissipated(const State& s) const { return s.normal.energy.dissipated() + s.friction.energy.dissipated(); }

  const NormalLaw& law() const { return law_; }
  const CoulombFriction& friction() const { return friction_; }

 private:
  NormalLaw law_;
  CoulombFriction friction_;
};

}  // namespace sim::contact
