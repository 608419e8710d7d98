// Tests render/gltf_export.cpp: animation.glb passes the Khronos validator; read back with
// tinygltf, every node's static pose is its first key and the first snapshot's, rotations are unit,
// the surfaces move with the sled, the beams' and belts' vertices reach each snapshot's points,
// the root turns Z-up to Y-up, the names survive three.js and the time scale stretches the keys.
#include <gtest/gtest.h>

#include <regex>
#include <set>

#include "gltf_checks.h"
#include "image_checks.h"
#include "render/gltf_export.h"
#include "synthetic_scene.h"

namespace {

using gltf_checks::keys;
using gltf_checks::load_glb;
using gltf_checks::node_named;

constexpr double kSledSpeed = 5.0;  // m/s: the sled moves 1 m over the 0.2 s

std::filesystem::path write(const sim::Recording& rec, const std::string& name) {
  const auto path = render_test::output_dir("gltf_" + name) / "animation.glb";  // a folder a test: ctest runs them at once
  render::write_gltf_animation(rec, path);
  return path;
}

TEST(GltfExport, TheKhronosValidatorFindsNoError) {
  const auto path = write(render_test::seated_recording(9, kSledSpeed), "validated");
  const gltf_checks::Validation v = gltf_checks::validate(path);
  EXPECT_EQ(v.exit_code, 0) << v.output;
  EXPECT_NE(v.output.find("\"errors\":0,"), std::string::npos) << v.output;
}

TEST(GltfExport, ValidatorReportsAnError) {  // the check above can fail: a file with a non-unit rotation
  const auto path = write(render_test::seated_recording(3), "broken");
  tinygltf::Model m = load_glb(path);
  m.nodes.at(node_named(m, "center_head_head")).rotation = {0.0, 0.0, 0.0, 0.9};
  tinygltf::TinyGLTF writer;
  ASSERT_TRUE(writer.WriteGltfSceneToFile(&m, path.string(), true, true, false, true));
  const gltf_checks::Validation v = gltf_checks::validate(path);
  EXPECT_EQ(v.exit_code, 1) << v.output;
  EXPECT_NE(v.output.find("ROTATION_NON_UNIT"), std::string::npos) << v.output;
}

TEST(GltfExport, StaticPosesAreTheFirstKeysAndTheFirstSnapshot) {
  const sim::Recording rec = render_test::seated_recording(9, kSledSpeed);
  const tinygltf::Model m = load_glb(write(rec, "poses"));
  ASSERT_EQ(m.animations.size(), 1u);
  ASSERT_EQ(rec.snapshots.front().ellipsoids.size(), 15u);
  for (const sim::SnapEllipsoid& e : rec.snapshots.front().ellipsoids) {
    SCOPED_TRACE(e.name);
    const int n = node_named(m, "center_" + e.body + "_" + e.name);
    const tinygltf::Node& node = m.nodes[n];
    const std::vector<float> t = keys(m, n, "translation"), r = keys(m, n, "rotation"), s = keys(m, n, "scale");
    ASSERT_EQ(t.size(), 3u * 9u);
    ASSERT_EQ(r.size(), 4u * 9u);
    ASSERT_EQ(s.size(), 3u * 9u);
    for (int i = 0; i < 3; ++i) {  // exactly the first key
      EXPECT_EQ(node.translation.at(i), t[i]);
      EXPECT_EQ(node.scale.at(i), s[i]);
    }
    for (int i = 0; i < 4; ++i) EXPECT_EQ(node.rotation.at(i), r[i]);
    EXPECT_LT((gltf_checks::vec3(t, 0) - e.p_WE).norm(), 1e-6);
    EXPECT_LT((gltf_checks::vec3(s, 0) - e.semi_axes).norm(), 1e-6);
    EXPECT_LT((gltf_checks::quat(r, 0).toRotationMatrix() - e.R_WE).norm(), 1e-6);
    for (size_t k = 0; k < 9; ++k) EXPECT_NEAR(gltf_checks::quat(r, k).norm(), 1.0, 1e-6) << "key " << k;
    const sim::SnapEllipsoid& last = rec.snapshots.back().ellipsoids[&e - rec.snapshots.front().ellipsoids.data()];
    EXPECT_LT((gltf_checks::vec3(t, 8) - last.p_WE).norm(), 1e-6);
    EXPECT_LT((gltf_checks::quat(r, 8).toRotationMatrix() - last.R_WE).norm(), 1e-6);
  }
  const std::vector<float> times = gltf_checks::key_times(m);
  ASSERT_EQ(times.size(), 9u);
  EXPECT_NEAR(times[1], 0.025, 1e-7);
  EXPECT_NEAR(times[8], 0.2, 1e-7);
}

// A surface node's quad, posed at key k: its mesh's vertices through the key's translation and rotation.
std::vector<Eigen::Vector3d> posed_quad(const tinygltf::Model& m, int node, size_t k) {
  const tinygltf::Primitive& quad = m.meshes.at(m.nodes[node].mesh).primitives.at(0);
  const std::vector<float> local = gltf_checks::floats(m, quad.attributes.at("POSITION"));
  const Eigen::Vector3d t = gltf_checks::vec3(keys(m, node, "translation"), k);
  const Eigen::Quaterniond q = gltf_checks::quat(keys(m, node, "rotation"), k);
  std::vector<Eigen::Vector3d> out;
  for (size_t v = 0; v < local.size() / 3; ++v) out.push_back(t + q * gltf_checks::vec3(local, v));
  return out;
}

TEST(GltfExport, SurfacesMoveWithTheSled) {
  const sim::Recording rec = render_test::seated_recording(9, kSledSpeed);
  const tinygltf::Model m = load_glb(write(rec, "sled"));
  const Eigen::Vector3d sled_travel = rec.snapshots.back().p_WS - rec.snapshots.front().p_WS;
  ASSERT_NEAR(sled_travel.x(), 1.0, 1e-12);
  for (size_t i = 0; i < rec.snapshots.front().surfaces.size(); ++i) {
    const sim::SnapSurface& first = rec.snapshots.front().surfaces[i];
    SCOPED_TRACE(first.name);
    const int n = node_named(m, "surface_" + first.name);
    const std::vector<float> t = keys(m, n, "translation");
    ASSERT_EQ(t.size(), 3u * 9u);
    EXPECT_LT((gltf_checks::vec3(t, 8) - gltf_checks::vec3(t, 0) - sled_travel).norm(), 1e-6);
    // The quad drawn at the first and last keys has the snapshots' corners.
    for (size_t k : {size_t{0}, size_t{8}}) {
      const std::vector<Eigen::Vector3d> drawn = posed_quad(m, n, k);
      const sim::SnapSurface& s = rec.snapshots[k].surfaces[i];
      ASSERT_EQ(drawn.size(), 4u);
      for (int c = 0; c < 4; ++c) EXPECT_LT((drawn[c] - s.corners_W[c]).norm(), 1e-6) << "key " << k << ", corner " << c;
    }
  }
}

// Vertex v of a lines node's mesh at key k: the base plus morph target k - 1.
Eigen::Vector3d line_vertex(const tinygltf::Model& m, int node, size_t k, size_t v) {
  const tinygltf::Primitive& p = m.meshes.at(m.nodes[node].mesh).primitives.at(0);
  Eigen::Vector3d x = gltf_checks::vec3(gltf_checks::floats(m, p.attributes.at("POSITION")), v);
  if (k > 0) x += gltf_checks::vec3(gltf_checks::floats(m, p.targets.at(k - 1).at("POSITION")), v);
  return x;
}

TEST(GltfExport, BeamsAndBeltsReachEverySnapshotsPoints) {
  const sim::Recording rec = render_test::seated_recording(5, kSledSpeed);
  const tinygltf::Model m = load_glb(write(rec, "lines"));
  const int beams = node_named(m, "seat_beams"), belts = node_named(m, "belts");
  const std::vector<float> weights = keys(m, beams, "weights");
  ASSERT_EQ(weights.size(), 5u * 4u);  // 4 targets, one-hot from the second key
  for (size_t k = 0; k < 5; ++k) {
    for (size_t t = 0; t < 4; ++t) EXPECT_EQ(weights[4 * k + t], k > 0 && t == k - 1 ? 1.0f : 0.0f);
    size_t v = 0;
    for (const sim::SnapBeam& b : rec.snapshots[k].beams)
      for (const Eigen::Vector3d& p : b.centerline_W) EXPECT_LT((line_vertex(m, beams, k, v++) - p).norm(), 1e-6);
    v = 0;
    for (const Eigen::Vector3d& p : rec.snapshots[k].belts.at(0).path_W)
      EXPECT_LT((line_vertex(m, belts, k, v++) - p).norm(), 1e-6);
  }
  EXPECT_EQ(m.meshes.at(m.nodes[beams].mesh).primitives.at(0).mode, TINYGLTF_MODE_LINE);
}

TEST(GltfExport, PlacedMeshesFollowTheirPoses) {
  sim::Recording rec = render_test::seated_recording(5, kSledSpeed);
  rec.scene.meshes.push_back({"bulkhead", "bulkhead.stl", {{0, 0, 0}, {0, 0.5f, 0}, {0, 0, 0.5f}}, {{0, 1, 2}}});
  for (sim::Snapshot& s : rec.snapshots) {  // ahead of the seat, carried by the sled and turning
    const Eigen::Matrix3d R = Eigen::AngleAxisd(s.time, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    s.meshes.push_back({0, R, s.p_WS + Eigen::Vector3d(0.9, 0, 0)});
  }
  const auto path = write(rec, "meshes");
  const gltf_checks::Validation v = gltf_checks::validate(path);
  EXPECT_EQ(v.exit_code, 0) << v.output;
  const tinygltf::Model m = load_glb(path);
  const int n = node_named(m, "mesh_bulkhead");
  const std::vector<float> t = keys(m, n, "translation"), r = keys(m, n, "rotation");
  for (size_t k = 0; k < 5; ++k) {
    EXPECT_LT((gltf_checks::vec3(t, k) - rec.snapshots[k].meshes[0].p_WM).norm(), 1e-6) << "key " << k;
    EXPECT_LT((gltf_checks::quat(r, k).toRotationMatrix() - rec.snapshots[k].meshes[0].R_WM).norm(), 1e-6) << "key " << k;
  }
}

TEST(GltfExport, RootTurnsZUpToYUp) {
  const tinygltf::Model m = load_glb(write(render_test::seated_recording(2), "root"));
  ASSERT_EQ(m.scenes.at(0).nodes.size(), 1u);
  const tinygltf::Node& root = m.nodes.at(m.scenes[0].nodes[0]);
  const Eigen::Quaterniond q(root.rotation.at(3), root.rotation.at(0), root.rotation.at(1), root.rotation.at(2));
  EXPECT_DOUBLE_EQ(q.norm(), 1.0);
  EXPECT_LT((q * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitY()).norm(), 1e-15);  // up
  EXPECT_LT((q * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitZ()).norm(), 1e-15);  // forward: glTF's front
  EXPECT_LT((q * Eigen::Vector3d::UnitY() - Eigen::Vector3d::UnitX()).norm(), 1e-15);  // left
}

TEST(GltfExport, NodeNamesAreUniquePlainAscii) {
  sim::Recording rec = render_test::seated_recording(2);
  rec.scene.occupants[0].name = "row.1/seat:A [ü]";
  for (sim::Snapshot& s : rec.snapshots) s.ellipsoids.push_back(s.ellipsoids.front());  // a repeated name
  const tinygltf::Model m = load_glb(write(rec, "names"));
  std::set<std::string> names;
  for (const tinygltf::Node& n : m.nodes) {
    EXPECT_TRUE(std::regex_match(n.name, std::regex("[A-Za-z0-9_-]+"))) << n.name;
    EXPECT_TRUE(names.insert(n.name).second) << n.name;
  }
  EXPECT_EQ(names.count("row_1_seat_A_____"), 1u);
}

TEST(GltfExport, TimeScaleStretchesTheKeys) {
  sim::Recording rec = render_test::seated_recording(9);
  rec.scene.animation_time_scale = 10.0;
  const auto path = render_test::output_dir("gltf_slow") / "animation.glb";
  EXPECT_NEAR(render::write_gltf_animation(rec, path).duration, 2.0, 1e-6);
  const std::vector<float> times = gltf_checks::key_times(load_glb(path));
  ASSERT_EQ(times.size(), 9u);
  EXPECT_NEAR(times[1], 0.25, 1e-6);
  EXPECT_NEAR(times[8], 2.0, 1e-6);
}

TEST(GltfExport, SummaryCountsNodes) {
  const render::GltfSummary summary = render::write_gltf_animation(render_test::seated_recording(9),
                                                                   render_test::output_dir("gltf_summary") / "animation.glb");
  // root, the occupant and its 15 ellipsoids, the surfaces group and its 4 quads, beams, belts
  EXPECT_EQ(summary.nodes, 1u + 1u + 15u + 1u + 4u + 1u + 1u);
  EXPECT_EQ(summary.animated_nodes, 15u + 4u + 2u);
  EXPECT_EQ(summary.keys, 9u);
}

TEST(GltfExport, SameRecordingSameBytes) {
  const sim::Recording rec = render_test::seated_recording(4);
  const auto dir = render_test::output_dir("gltf_twice");
  render::write_gltf_animation(rec, dir / "a.glb");
  render::write_gltf_animation(rec, dir / "b.glb");
  EXPECT_EQ(render_test::file_bytes(dir / "a.glb"), render_test::file_bytes(dir / "b.glb"));
}

TEST(GltfExport, NonIncreasingTimesAreSkippedAndEmptyRecordingsRefused) {
  sim::Recording rec = render_test::seated_recording(4);
  rec.snapshots.push_back(rec.snapshots.back());  // a repeated last time
  const auto dir = render_test::output_dir("gltf_repeat");
  EXPECT_EQ(render::write_gltf_animation(rec, dir / "a.glb").keys, 4u);
  EXPECT_THROW(render::write_gltf_animation(sim::Recording{}, dir / "b.glb"), std::runtime_error);
}

}  // namespace
