#pragma once
// MuJoCo as an independent oracle for sim/multibody (tests and bench). libmujoco (Debian
// libmujoco-dev 2.2.2) is loaded at run time with dlopen, so nothing links against it and no CMake
// change is needed; ok() is false when it is not installed. Include only if
// __has_include(<mujoco/mujoco.h>).
//
// MjcfWriter writes a Tree as MJCF: free -> freejoint, ball and flexion-torsion -> ball, cardan ->
// hinges x, y', z'' in one body (MuJoCo composes a body's joints intrinsically), hinge/slider as
// such, fixed -> no joint. Bodies must be in pre-order (true for the sample trees).
// to_mujoco / from_mujoco / from_mujoco_qacc convert the state: only the free joint differs (MuJoCo's qvel is
// (world linear velocity, local angular velocity)).
#include <dlfcn.h>
#include <mujoco/mujoco.h>

#include <Eigen/Eigenvalues>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <string>

#include "sim/multibody/rotation.h"
#include "sim/multibody/tree.h"
#include "sim/multibody/configuration.h"

namespace sim::mb::oracle {

struct MuJoCo {
  void* lib = dlopen("libmujoco.so.2.2.2", RTLD_NOW);
  decltype(&mj_loadXML) loadXML = lib ? reinterpret_cast<decltype(&mj_loadXML)>(dlsym(lib, "mj_loadXML")) : nullptr;
  decltype(&mj_makeData) makeData = lib ? reinterpret_cast<decltype(&mj_makeData)>(dlsym(lib, "mj_makeData")) : nullptr;
  decltype(&mj_forward) forward = lib ? reinterpret_cast<decltype(&mj_forward)>(dlsym(lib, "mj_forward")) : nullptr;
  decltype(&mj_step) step = lib ? reinterpret_cast<decltype(&mj_step)>(dlsym(lib, "mj_step")) : nullptr;
  decltype(&mj_deleteData) deleteData = lib ? reinterpret_cast<decltype(&mj_deleteData)>(dlsym(lib, "mj_deleteData")) : nullptr;
  decltype(&mj_deleteModel) deleteModel = lib ? reinterpret_cast<decltype(&mj_deleteModel)>(dlsym(lib, "mj_deleteModel")) : nullptr;
  decltype(&mj_name2id) name2id = lib ? reinterpret_cast<decltype(&mj_name2id)>(dlsym(lib, "mj_name2id")) : nullptr;
  bool ok() const { return loadXML && makeData && forward && step && deleteData && deleteModel && name2id; }
};

struct MjcfWriter {
  const Tree& t;
  std::ostringstream out;
  void body(int i, int depth) {
    const Transform& X = t.body_X_tree[i];
    const Quat r(X.R());
    const SpatialInertia& I = t.body_inertia[i];
    const Vec3 c = I.mass_centre();
    const Mat3 Ic = I.rotational_about_origin() + I.mass() * skew(c) * skew(c);
    out << std::string(depth, ' ') << "<body name='" << t.body_name[i] << "' pos='" << X.p().transpose() << "' quat='" << r.w() << " "
        << r.x() << " " << r.y() << " " << r.z() << "'>\n";
    // Principal axes computed here in double precision (MuJoCo's own fullinertia decomposition
    // is iterative and agrees only to ~1e-8 for the rotated head inertia).
    const Eigen::SelfAdjointEigenSolver<Mat3> es(Ic);
    Mat3 E = es.eigenvectors();
    if (E.determinant() < 0) E.col(2) = -E.col(2);
    const Quat ri(E);
    out << "<inertial pos='" << c.transpose() << "' mass='" << I.mass() << "' quat='" << ri.w() << " " << ri.x() << " " << ri.y()
        << " " << ri.z() << "' diaginertia='" << es.eigenvalues().transpose() << "'/>\n";
    std::visit([&](const auto& j) { joint(j); }, t.body_joint[i]);
    for (int k = i + 1; k < t.nbody; ++k)
      if (t.body_parent[k] == i) body(k, depth + 1);
    out << "</body>\n";
  }
  void joint(const JointFree&) { out << "<freejoint/>\n"; }
  void joint(const JointBall&) { out << "<joint type='ball'/>\n"; }
  void joint(const JointFlexionTorsion&) { out << "<joint type='ball'/>\n"; }
  void joint(const JointHinge& h) { out << "<joint type='hinge' axis='" << h.axis.transpose() << "'/>\n"; }
  void joint(const JointSlider& h) { out << "<joint type='slide' axis='" << h.axis.transpose() << "'/>\n"; }
  void joint(const JointFixed&) {}
  // MuJoCo's slide x, slide z, hinge y span the same motions (in other coordinates: v here is in C).
  void joint(const JointPlanar&) {
    out << "<joint type='slide' axis='1 0 0'/>\n<joint type='slide' axis='0 0 1'/>\n<joint type='hinge' axis='0 1 0'/>\n";
  }
  // No MuJoCo joint moves a body along a circular arc of variable length.
  void joint(const JointArcBeam&) { throw std::logic_error("MjcfWriter: an arc_beam joint has no MJCF equivalent"); }
  void joint(const JointCardan& c) {
    const char* axes[3] = {"1 0 0", "0 1 0", "0 0 1"};
    for (int k = 0; k < c.naxes; ++k) out << "<joint type='hinge' axis='" << axes[k] << "'/>\n";
  }
  std::string xml() {
    out.precision(17);
    out << "<mujoco><option gravity='" << t.gravity_W.transpose() << "' timestep='1e-4' integrator='RK4'/><worldbody>\n";
    for (int i = 0; i < t.nbody; ++i)
      if (t.body_parent[i] < 0) body(i, 1);
    out << "</worldbody></mujoco>\n";
    return out.str();
  }
};

// seatsim (q, v) -> MuJoCo (qpos, qvel); qacc -> seatsim vdot. Only the free root differs: MuJoCo's
// free-joint qvel is (world linear velocity, local angular velocity), qacc its time derivative.
inline void to_mujoco(const Tree& t, const VecX& q, const VecX& v, mjData* d) {
  for (int i = 0; i < t.nq; ++i) d->qpos[i] = q[i];
  for (int i = 0; i < t.nv; ++i) d->qvel[i] = v[i];
  for (int b = 0; b < t.nbody; ++b) {
    if (!std::holds_alternative<JointFree>(t.body_joint[b])) continue;
    const int a = t.body_v_adr[b];
    const Mat3 R = quat_from(q.data() + t.body_q_adr[b] + 3).normalized().toRotationMatrix();
    const Vec3 vw = R * v.segment<3>(a + 3);
    for (int k = 0; k < 3; ++k) { d->qvel[a + k] = vw[k]; d->qvel[a + 3 + k] = v[a + k]; }
  }
}
// MuJoCo (qpos, qvel) -> seatsim (q, v), the inverse of to_mujoco.
inline void from_mujoco(const Tree& t, const mjData* d, VecX& q, VecX& v) {
  q.resize(t.nq);
  v.resize(t.nv);
  for (int i = 0; i < t.nq; ++i) q[i] = d->qpos[i];
  for (int i = 0; i < t.nv; ++i) v[i] = d->qvel[i];
  for (int b = 0; b < t.nbody; ++b) {
    if (!std::holds_alternative<JointFree>(t.body_joint[b])) continue;
    const int a = t.body_v_adr[b];
    const Mat3 R = quat_from(q.data() + t.body_q_adr[b] + 3).normalized().toRotationMatrix();
    const Vec3 vw(d->qvel[a], d->qvel[a + 1], d->qvel[a + 2]);
    v.segment<3>(a) = Vec3(d->qvel[a + 3], d->qvel[a + 4], d->qvel[a + 5]);
    v.segment<3>(a + 3) = R.transpose() * vw;
  }
}
inline VecX from_mujoco_qacc(const Tree& t, const VecX& q, const VecX& v, const mjData* d) {
  VecX vdot(t.nv);
  for (int i = 0; i < t.nv; ++i) vdot[i] = d->qacc[i];
  for (int b = 0; b < t.nbody; ++b) {
    if (!std::holds_alternative<JointFree>(t.body_joint[b])) continue;
    const int a = t.body_v_adr[b];
    const Mat3 R = quat_from(q.data() + t.body_q_adr[b] + 3).normalized().toRotationMatrix();
    const Vec3 aw(d->qacc[a], d->qacc[a + 1], d->qacc[a + 2]);
    const Vec3 w = v.segment<3>(a), vb = v.segment<3>(a + 3);
    vdot.segment<3>(a) = Vec3(d->qacc[a + 3], d->qacc[a + 4], d->qacc[a + 5]);
    vdot.segment<3>(a + 3) = R.transpose() * aw - w.cross(vb);  // d/dt(R v_B) = R(ω × v_B + v̇_B)
  }
  return vdot;
}

// Writes the MJCF to a temporary file named after `tag` and loads it; nullptr and `error` on failure.
inline mjModel* load_model(const MuJoCo& mj, const Tree& t, const std::string& tag, std::string& error) {
  const std::string path = "/tmp/seatsim_mujoco_oracle_" + tag + ".xml";
  FILE* f = std::fopen(path.c_str(), "w");
  if (!f) {
    error = "cannot write " + path;
    return nullptr;
  }
  const std::string xml = MjcfWriter{t, {}}.xml();
  std::fputs(xml.c_str(), f);
  std::fclose(f);
  char err[1000] = "";
  mjModel* m = mj.loadXML(path.c_str(), nullptr, err, sizeof err);
  if (!m) error = err;
  return m;
}

}  // namespace sim::mb::oracle
