// Tests render/draw_list.cpp and render/grid.cpp: tessellated shapes lie on the surfaces they
// stand for, ribbons lie across their bends, and the grid has the spacing the deck units ask for.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "render/draw_list.h"
#include "render/grid.h"
#include "sim/core/units.h"

namespace {

Eigen::Vector3d pos(const render::Vertex& v) { return {v.p[0], v.p[1], v.p[2]}; }
Eigen::Vector3d nrm(const render::Vertex& v) { return {v.n[0], v.n[1], v.n[2]}; }

TEST(DrawList, EllipsoidVerticesAndNormalsAreOnTheEllipsoid) {
  const Eigen::Vector3d p(0.3, -0.2, 0.9), semi(0.12, 0.08, 0.05);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  render::TriangleBatch b;
  render::add_ellipsoid(b, p, R, semi, {1, 2, 3, 255}, 8, 16);
  EXPECT_EQ(b.triangle_count(), 2u * 8 * 16 - 2 * 16);  // the poles' rows are fans
  for (const auto& v : b.vertices) {
    const Eigen::Vector3d u = semi.cwiseInverse().asDiagonal() * (R.transpose() * (pos(v) - p));
    EXPECT_NEAR(u.norm(), 1.0, 1e-6);  // float positions: ~1e-7 m of 0.1 m
    // The normal is the gradient of |diag(1/s) Rᵀ (x − p)|², normalised.
    const Eigen::Vector3d g = (R * semi.cwiseInverse().cwiseAbs2().asDiagonal() * R.transpose() * (pos(v) - p)).normalized();
    EXPECT_GT(nrm(v).dot(g), 1.0 - 1e-5);
  }
  for (uint32_t i : b.indices) EXPECT_LT(i, b.vertices.size());
}

TEST(DrawList, TubeRingsAreAtTheRadius) {
  render::TriangleBatch b;
  const std::vector<Eigen::Vector3d> line{{0, 0, 0}, {0, 0, 0.2}, {0.05, 0, 0.4}};
  render::add_tube(b, line, 0.01, {1, 2, 3, 255}, 12);
  // The first 3 rings of 12 vertices: at the radius from their centre, normal pointing out.
  for (size_t i = 0; i < 3; ++i)
    for (size_t k = 0; k < 12; ++k) {
      const auto& v = b.vertices[i * 12 + k];
      EXPECT_NEAR((pos(v) - line[i]).norm(), 0.01, 1e-6);
      EXPECT_NEAR(nrm(v).dot((pos(v) - line[i]).normalized()), 1.0, 1e-5);
    }
}

TEST(DrawList, RibbonWrappedRoundAnAxisIsAsWideAsTheBeltAlongThatAxis) {
  // A lap belt round a pelvis-like arc about z: the webbing's width must be along z.
  std::vector<Eigen::Vector3d> path;
  for (int k = 0; k <= 8; ++k) {
    const double a = -1.2 + 2.4 * k / 8.0;
    path.push_back({0.15 * std::cos(a), 0.15 * std::sin(a), 0.5});
  }
  render::TriangleBatch b;
  render::add_ribbon(b, path, 0.05, {1, 2, 3, 255}, Eigen::Vector3d::UnitX());
  ASSERT_EQ(b.vertices.size(), 2 * path.size());
  for (size_t i = 0; i < path.size(); ++i) {
    const Eigen::Vector3d across = pos(b.vertices[2 * i + 1]) - pos(b.vertices[2 * i]);
    EXPECT_NEAR(across.norm(), 0.05, 1e-6);
    EXPECT_NEAR(std::abs(across.normalized().z()), 1.0, 1e-6);
  }
  // A straight belt takes the fallback direction.
  render::TriangleBatch s;
  render::add_ribbon(s, {{0, 0, 0}, {1, 0, 0}}, 0.05, {1, 2, 3, 255}, Eigen::Vector3d::UnitZ());
  EXPECT_NEAR(std::abs((pos(s.vertices[1]) - pos(s.vertices[0])).normalized().z()), 1.0, 1e-9);
}

TEST(DrawList, ArrowReachesItsTip) {
  render::TriangleBatch b;
  render::add_arrow(b, {0, 0, 0}, {0, 0, 0.3}, 0.004, {1, 2, 3, 255});
  double top = -1;
  for (const auto& v : b.vertices) top = std::max(top, static_cast<double>(v.p[2]));
  EXPECT_NEAR(top, 0.3, 1e-6);
}

TEST(Grid, SpacingFollowsTheDeckUnitsAndScreenScale) {
  const render::Aabb box(Eigen::Vector3d(-0.3, -0.3, 0), Eigen::Vector3d(0.9, 0.3, 1.3));
  render::Camera cam;  // from +y, looking at the box
  cam.eye = {0.3, 5, 0.65};
  cam.target = {0.3, 0, 0.65};
  cam.ortho_height = 1.6;  // 600 px: 375 px/m, so 0.1 m = 37.5 px
  const auto fine = render::make_grid(cam, box, sim::UnitSystem::SI);
  EXPECT_DOUBLE_EQ(fine.spacing, 0.1);
  EXPECT_EQ(fine.label, "GRID 0.1 M");
  cam.ortho_height = 4.0;  // 150 px/m: 0.1 m = 15 px, too dense
  EXPECT_DOUBLE_EQ(render::make_grid(cam, box, sim::UnitSystem::SI).spacing, 0.25);
  const auto ft = render::make_grid(cam, box, sim::UnitSystem::English);
  EXPECT_DOUBLE_EQ(ft.spacing, sim::kFoot);
  EXPECT_EQ(ft.label, "GRID 1 FT");
  // Behind the box as seen from +y: the plane y below the box's y min, lines on multiples.
  EXPECT_EQ(ft.normal_axis, 1);
  EXPECT_LT(ft.plane, -0.3);
  EXPECT_NEAR(std::remainder(ft.lo.x(), sim::kFoot), 0.0, 1e-9);
  render::DrawList list;
  render::add_grid(list, ft, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero());
  ASSERT_FALSE(list.lines.empty());
  for (const auto& v : list.lines) EXPECT_NEAR(v.p[1], ft.plane, 1e-6);
}

}  // namespace

// The solids are drawn with back faces culled (gl_renderer.cpp): every triangle must be wound
// counter-clockwise seen from outside, i.e. its face normal along its vertices' outward normals.
void expect_wound_outwards(const render::TriangleBatch& b) {
  ASSERT_EQ(b.indices.size() % 3, 0u);
  for (size_t t = 0; t < b.indices.size(); t += 3) {
    const auto& v0 = b.vertices[b.indices[t]];
    const auto& v1 = b.vertices[b.indices[t + 1]];
    const auto& v2 = b.vertices[b.indices[t + 2]];
    const Eigen::Vector3d face = (pos(v1) - pos(v0)).cross(pos(v2) - pos(v0));
    ASSERT_GT(face.norm(), 0.0) << "degenerate triangle " << t / 3;
    EXPECT_GT(face.normalized().dot((nrm(v0) + nrm(v1) + nrm(v2)).normalized()), 0.5) << "triangle " << t / 3;
  }
}

TEST(DrawList, EllipsoidTrianglesFaceOutwards) {
  render::TriangleBatch b;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  render::add_ellipsoid(b, {0.1, -0.2, 0.3}, R, {0.12, 0.05, 0.08}, {1, 2, 3, 255}, 7, 14);
  expect_wound_outwards(b);
}

TEST(DrawList, TubeTrianglesFaceOutwardsAndItsEndsAreRound) {
  const std::vector<Eigen::Vector3d> line{{0, 0, 0}, {0, 0, 0.2}, {0.05, 0, 0.4}};
  for (int sides : {8, 10, 12}) {
    render::TriangleBatch b;
    render::add_tube(b, line, 0.01, {1, 2, 3, 255}, sides);
    expect_wound_outwards(b);
    // Past each end the tube is a half-sphere: nothing further than the radius from the end
    // point, and its pole exactly the radius beyond it along the end segment.
    const Eigen::Vector3d out_front = (line[0] - line[1]).normalized(), out_back = (line[2] - line[1]).normalized();
    double front_reach = 0, back_reach = 0;
    for (const auto& v : b.vertices) {
      const Eigen::Vector3d p = pos(v);
      const double beyond_front = (p - line[0]).dot(out_front), beyond_back = (p - line[2]).dot(out_back);
      if (beyond_front > 1e-9) EXPECT_LE((p - line[0]).norm(), 0.01 + 1e-6);
      if (beyond_back > 1e-9) EXPECT_LE((p - line[2]).norm(), 0.01 + 1e-6);
      front_reach = std::max(front_reach, beyond_front), back_reach = std::max(back_reach, beyond_back);
    }
    EXPECT_NEAR(front_reach, 0.01, 1e-6) << sides;  // float positions: ~1e-7 m
    EXPECT_NEAR(back_reach, 0.01, 1e-6) << sides;
  }
}

TEST(DrawList, ATubeShorterThanItsRadiusKeepsWholeSpheresAtItsEnds) {
  const std::vector<Eigen::Vector3d> stub{{0, 0, 0}, {0, 0, 0.005}};
  render::TriangleBatch b;
  render::add_tube(b, stub, 0.01, {1, 2, 3, 255}, 12);
  expect_wound_outwards(b);
  // The top end's whole sphere has its far pole the radius below that end, inside the stub.
  bool far_pole = false;
  for (const auto& v : b.vertices) far_pole = far_pole || (pos(v) - Eigen::Vector3d(0, 0, -0.005)).norm() < 1e-6;
  EXPECT_TRUE(far_pole);
}

TEST(DrawList, SilhouetteSlicesKeepTheOutlineWithinTheTolerance) {
  const double eps = render::kSilhouetteTolerancePx;
  for (double r : {3.0, 10.0, 40.0, 80.0, 150.0}) {
    const int n = render::silhouette_slices(r, 4, 200);
    EXPECT_EQ(n % 2, 0) << r;
    EXPECT_LE(r * (1 - std::cos(sim::kPi / n)), eps) << r;        // within the tolerance
    EXPECT_GT(r * (1 - std::cos(sim::kPi / (n - 2))), eps) << r;  // and no more slices than that needs
  }
  EXPECT_EQ(render::silhouette_slices(0.1, 12, 64), 12);   // clamped below
  EXPECT_EQ(render::silhouette_slices(1e4, 12, 64), 64);   // and above
  // The fixed 32 slices of before hold the tolerance up to r = 0.25 / (1 − cos(π/32)) = 51.9 px.
  EXPECT_EQ(render::silhouette_slices(51.0, 12, 64), 32);
  EXPECT_EQ(render::silhouette_slices(53.0, 12, 64), 34);
}

namespace {

// add_ellipsoid_fitted: a big ellipsoid (equator 120 px), rotated.
struct FittedEllipsoid {
  Eigen::Vector3d p{0.1, -0.2, 0.3}, semi{0.12, 0.08, 0.2};
  Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  double equator_px = 120.0;
  int stacks = 24;
  render::TriangleBatch batch;
  FittedEllipsoid() { render::add_ellipsoid_fitted(batch, p, R, semi, {1, 2, 3, 255}, stacks, equator_px, 6, 64); }
  // u of a vertex: its point on the unit sphere.
  Eigen::Vector3d u(const render::Vertex& v) const { return semi.cwiseInverse().asDiagonal() * (R.transpose() * (pos(v) - p)); }
};

}  // namespace

TEST(DrawList, FittedEllipsoidVerticesAndNormalsAreOnTheEllipsoidAndItsTrianglesFaceOutwards) {
  const FittedEllipsoid e;
  for (const auto& v : e.batch.vertices) {
    EXPECT_NEAR(e.u(v).norm(), 1.0, 1e-6);  // float positions: ~1e-7 m of 0.1 m
    const Eigen::Vector3d g = (e.R * e.semi.cwiseInverse().cwiseAbs2().asDiagonal() * e.R.transpose() * (pos(v) - e.p)).normalized();
    EXPECT_GT(nrm(v).dot(g), 1.0 - 1e-5);
  }
  for (uint32_t i : e.batch.indices) EXPECT_LT(i, e.batch.vertices.size());
  expect_wound_outwards(e.batch);
}

// Stitching parallels of different slice counts must leave no hole and no overlap: every edge
// of a closed surface belongs to exactly two triangles, once in each direction. Vertices that
// coincide (each parallel's seam vertex at phi = 0 and 2 pi) are merged by position first.
TEST(DrawList, FittedEllipsoidIsClosed) {
  const FittedEllipsoid e;
  std::vector<uint32_t> id(e.batch.vertices.size());
  for (size_t i = 0; i < id.size(); ++i) {
    id[i] = static_cast<uint32_t>(i);
    for (size_t k = 0; k < i; ++k)
      if ((pos(e.batch.vertices[i]) - pos(e.batch.vertices[k])).norm() < 1e-7) {
        id[i] = id[k];
        break;
      }
  }
  std::map<std::pair<uint32_t, uint32_t>, int> directed;
  for (size_t t = 0; t < e.batch.indices.size(); t += 3)
    for (int k = 0; k < 3; ++k) ++directed[{id[e.batch.indices[t + k]], id[e.batch.indices[t + (k + 1) % 3]]}];
  for (const auto& [edge, count] : directed) {
    EXPECT_EQ(count, 1) << "edge " << edge.first << "-" << edge.second << " used twice the same way";
    EXPECT_EQ(directed.count({edge.second, edge.first}), 1u) << "edge " << edge.first << "-" << edge.second << " has no twin";
  }
  // Euler: V − E + F = 2 for a sphere.
  std::set<uint32_t> vertices(id.begin(), id.end());
  const long V = static_cast<long>(vertices.size()), E = static_cast<long>(directed.size()) / 2,
             F = static_cast<long>(e.batch.triangle_count());
  EXPECT_EQ(V - E + F, 2);
}

// Each parallel's chords stay within the tolerance (in pixels, the equator's scale), and near
// the poles the parallels have fewer slices than the equator: fewer triangles than add_ellipsoid
// with the equator's slices everywhere.
TEST(DrawList, FittedEllipsoidParallelsHoldTheToleranceWithFewerTriangles) {
  const FittedEllipsoid e;
  const double px_per_unit = e.equator_px;  // u-space parallel radius sin(theta) <-> equator_px * sin(theta) px
  std::map<long, std::vector<Eigen::Vector3d>> parallels;  // by polar angle step
  for (const auto& v : e.batch.vertices) {
    const Eigen::Vector3d u = e.u(v);
    parallels[std::lround(std::acos(std::clamp(u.z(), -1.0, 1.0)) / sim::kPi * e.stacks)].push_back(u);
  }
  ASSERT_EQ(parallels.size(), static_cast<size_t>(e.stacks + 1));
  int equator_slices = 0;
  for (const auto& [i, ring] : parallels) {
    if (i == 0 || i == e.stacks) continue;
    const int n = static_cast<int>(ring.size()) - 1;  // the seam vertex is repeated
    const double radius_px = px_per_unit * std::sin(sim::kPi * i / e.stacks);
    EXPECT_LE(radius_px * (1 - std::cos(sim::kPi / n)), render::kSilhouetteTolerancePx + 1e-9) << "parallel " << i;
    equator_slices = std::max(equator_slices, n);
  }
  EXPECT_EQ(equator_slices, render::silhouette_slices(e.equator_px, 6, 64));
  render::TriangleBatch uv;
  render::add_ellipsoid(uv, e.p, e.R, e.semi, {1, 2, 3, 255}, e.stacks, equator_slices);
  EXPECT_LT(e.batch.triangle_count(), uv.triangle_count() * 9 / 10);
}
