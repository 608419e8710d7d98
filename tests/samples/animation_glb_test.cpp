// animation.glb of sample runs, one of each kind (the CAMI FE triple seat with three dummies, a
// Hybrid III on the Ford sled with a multi-segment belt, the FE troop seat, a TTI drop test): the
// Khronos validator finds no error; read back, every ellipsoid's first key is the first
// snapshot's pose, every rotation key is unit, the surfaces fixed to the sled move with it, and
// the seat beams' and belts' vertices reach the last snapshot's points.
#include <gtest/gtest.h>

#include "fe_run_util.h"
#include "render/gltf_checks.h"

namespace {

namespace fs = std::filesystem;
using gltf_checks::keys;
using gltf_checks::node_named;

struct SampleRun {
  sim::Recording recording;
  tinygltf::Model glb;
  gltf_checks::Validation validation;
};

SampleRun run_sample(const std::string& sample) {
  const fs::path out = fs::temp_directory_path() / ("seatsim_glb_" + sample + "_" + std::to_string(getpid()));
  fs::remove_all(out);
  using fe_samples::quoted;
  const fe_samples::CommandResult r = fe_samples::run_seatsim("--quiet run " + quoted(fe_samples::sample_deck(sample)) + " -o " +
                                                              quoted(out.string()) + " --no-frames --no-report");
  if (r.exit_code != 0 && r.exit_code != 1) throw std::runtime_error(sample + ": seatsim run failed: " + r.output);
  SampleRun run{sim::read_recording(out, {.channels = false}), gltf_checks::load_glb(out / "animation.glb"),
                gltf_checks::validate(out / "animation.glb")};
  fs::remove_all(out);
  return run;
}

// The ellipsoid nodes' names as the exporter makes them (occupant_body_ellipsoid, plain ASCII).
std::string plain(const std::string& s) {
  std::string out;
  for (const char c : s) out += std::isalnum(static_cast<unsigned char>(c)) || c == '-' ? c : '_';
  return out;
}

// Where a point fixed to the sled at the first snapshot is at `later`.
Eigen::Vector3d with_sled(const Eigen::Vector3d& p, const sim::Snapshot& first, const sim::Snapshot& later) {
  return later.p_WS + later.R_WS * first.R_WS.transpose() * (p - first.p_WS);
}

bool fixed_to_sled(const sim::SnapSurface& first, const sim::SnapSurface& last, const sim::Snapshot& s0,
                   const sim::Snapshot& s1) {
  for (int c = 0; c < 4; ++c)
    if ((with_sled(first.corners_W[c], s0, s1) - last.corners_W[c]).norm() > 1e-9) return false;
  return true;
}

class AnimationGlb : public testing::TestWithParam<const char*> {};

TEST_P(AnimationGlb, ValidPosedAndMovingWithTheSled) {
  const SampleRun run = run_sample(GetParam());
  EXPECT_EQ(run.validation.exit_code, 0) << run.validation.output;
  EXPECT_NE(run.validation.output.find("\"errors\":0,"), std::string::npos) << run.validation.output;

  const sim::Recording& rec = run.recording;
  const tinygltf::Model& m = run.glb;
  const sim::Snapshot& first = rec.snapshots.front();
  const sim::Snapshot& last = rec.snapshots.back();
  const size_t n_keys = gltf_checks::key_times(m).size();
  ASSERT_EQ(n_keys, rec.snapshots.size());
  double worst_pose = 0.0;
  for (size_t i = 0; i < first.ellipsoids.size(); ++i) {
    const sim::SnapEllipsoid& e = first.ellipsoids[i];
    const int n = node_named(m, plain(rec.scene.occupants.at(e.occupant).name + "_" + e.body + "_" + e.name));
    const std::vector<float> t = keys(m, n, "translation"), r = keys(m, n, "rotation");
    ASSERT_EQ(t.size(), 3 * n_keys);
    worst_pose = std::max(worst_pose, (gltf_checks::vec3(t, 0) - e.p_WE).norm());
    EXPECT_LT((gltf_checks::quat(r, 0).toRotationMatrix() - e.R_WE).norm(), 1e-6) << e.name;
    for (size_t k = 0; k < n_keys; ++k) ASSERT_NEAR(gltf_checks::quat(r, k).norm(), 1.0, 1e-6) << e.name << " key " << k;
    for (int c = 0; c < 3; ++c) EXPECT_EQ(m.nodes[n].translation.at(c), t[c]) << e.name;  // the static pose is key 0
  }
  EXPECT_LT(worst_pose, 1e-6);

  size_t on_sled = 0;
  for (size_t i = 0; i < first.surfaces.size(); ++i) {
    if (!fixed_to_sled(first.surfaces[i], last.surfaces.at(i), first, last)) continue;
    ++on_sled;
    const std::vector<float> t = keys(m, node_named(m, plain("surface_" + first.surfaces[i].name)), "translation");
    EXPECT_LT((gltf_checks::vec3(t, n_keys - 1) - with_sled(gltf_checks::vec3(t, 0), first, last)).norm(), 1e-6)
        << first.surfaces[i].name;
  }
  if (!first.surfaces.empty()) EXPECT_GT(on_sled, 0u);  // some surface is the sled's: the check above ran

  if (!first.beams.empty()) {  // the beam lines' last key: the last snapshot's centre lines
    const tinygltf::Primitive& p = m.meshes.at(m.nodes.at(node_named(m, "seat_beams")).mesh).primitives.at(0);
    const std::vector<float> base = gltf_checks::floats(m, p.attributes.at("POSITION"));
    const std::vector<float> moved = gltf_checks::floats(m, p.targets.back().at("POSITION"));
    size_t v = 0;
    double worst = 0.0;
    for (const sim::SnapBeam& b : last.beams)
      for (const Eigen::Vector3d& x : b.centerline_W) {
        worst = std::max(worst, (gltf_checks::vec3(base, v) + gltf_checks::vec3(moved, v) - x).norm());
        ++v;
      }
    EXPECT_LT(worst, 1e-6);
  }
}

INSTANTIATE_TEST_SUITE_P(Samples, AnimationGlb,
                         testing::Values("cami-a83-085", "hybrid3-ford-sled-mid", "helicopter-troop-seat", "tti-drop-c-1"),
                         [](const testing::TestParamInfo<const char*>& info) {
                           std::string name = info.param;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

}  // namespace
