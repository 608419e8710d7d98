// Tests render/gltf_tracks.cpp: rotation keys stay on one side (no spin the long way round) and
// are unit, polylines of varying point counts are padded with their last point, a quad's frame
// keeps its corners, and the morph weights are one-hot from the second key.
#include <gtest/gtest.h>

#include "render/gltf_tracks.h"

namespace {

using render::Pose;
using V = Eigen::Vector3d;

TEST(GltfTracks, RotationKeysAreUnitAndTakeTheShortWay) {
  Pose a, b;
  a.q = Eigen::Quaterniond(Eigen::AngleAxisd(0.1, V::UnitZ()));
  b.q = Eigen::Quaterniond(Eigen::AngleAxisd(0.2, V::UnitZ()));
  b.q.coeffs() *= -1.02;  // the same rotation as -q, and not unit
  const render::PoseKeys k = render::pose_keys({a, b});
  ASSERT_EQ(k.r.size(), 8u);
  const Eigen::Vector4d q0(k.r[0], k.r[1], k.r[2], k.r[3]), q1(k.r[4], k.r[5], k.r[6], k.r[7]);
  EXPECT_NEAR(q1.norm(), 1.0, 1e-7);
  EXPECT_GT(q0.dot(q1), 0.0);  // flipped back to a's side
  EXPECT_NEAR(q1[3], std::cos(0.1), 1e-7);  // w of 0.2 rad about z
}

TEST(GltfTracks, PolylinesArePaddedWithTheirLastPoint) {
  const render::KeyedPolylines lines = {
      {{V(0, 0, 0), V(1, 0, 0), V(2, 0, 0)}, {V(0, 1, 0), V(0, 2, 0)}},
      {{V(0, 0, 1), V(1, 0, 1)}, {V(0, 1, 1), V(0, 2, 1)}},  // the first line has lost a point
  };
  const render::LineKeys k = render::line_keys(lines);
  ASSERT_EQ(k.base.size(), 3u * 5u);
  ASSERT_EQ(k.targets.size(), 1u);
  // The first line's third vertex at key 1: its last point (1, 0, 1), from (2, 0, 0).
  EXPECT_FLOAT_EQ(k.targets[0][6], -1.0f);
  EXPECT_FLOAT_EQ(k.targets[0][8], 1.0f);
  EXPECT_EQ(k.indices, (std::vector<uint32_t>{0, 1, 1, 2, 3, 4}));
}

TEST(GltfTracks, AQuadKeepsItsCornersInItsFrame) {
  sim::SnapSurface s;
  s.corners_W[0] = V(1, 0, 0), s.corners_W[1] = V(0, 0, 0), s.corners_W[2] = V(0, 1, 0.5), s.corners_W[3] = V(1, 1, 0.5);
  const Pose p = render::surface_pose(s);
  EXPECT_NEAR(p.q.norm(), 1.0, 1e-15);
  EXPECT_LT((p.q * V::UnitX() - V::UnitX()).norm(), 1e-15);  // x toward corner 0
  EXPECT_LT((p.q * V::UnitZ() - V(0, -0.5, 1).normalized()).norm(), 1e-15);  // z its normal
}

TEST(GltfTracks, MorphWeightsAreOneHotFromTheSecondKey) {
  EXPECT_EQ(render::morph_weights(3), (std::vector<float>{0, 0, 1, 0, 0, 1}));
}

}  // namespace
