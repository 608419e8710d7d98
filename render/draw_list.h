#pragma once
// What the GPU draws for one frame: world-space triangles and lines with per-vertex colour.
// Built on the CPU in a fixed order from a Snapshot, so the same snapshot always gives the
// same buffers (and llvmpipe the same pixels).
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "render/image.h"

namespace render {

struct Vertex {
  float p[3];       // position, m (world)
  float n[3];       // unit normal (zero for lines)
  uint8_t rgba[4];  // colour, alpha 255 unless translucent
};

struct TriangleBatch {
  std::vector<Vertex> vertices;
  std::vector<uint32_t> indices;  // 3 per triangle
  size_t triangle_count() const { return indices.size() / 3; }
};

struct DrawList {
  // Closed surfaces wound counter-clockwise seen from outside (ellipsoids, joint hints, tubes with
  // their round ends): drawn with back faces culled, half their triangles never rasterised.
  TriangleBatch solid;
  TriangleBatch opaque;       // two-sided: belts, force arrows
  TriangleBatch translucent;  // cushions, floors, planes, meshes: drawn after, without depth writes
  std::vector<Vertex> lines;  // pairs of vertices: grid, surface outlines
};

// ---- tessellation: each appends to a batch -----------------------------------------------------

// Slices round a silhouette of radius `radius_px` (px) so that the chord between two vertices
// departs from the true outline by at most kSilhouetteTolerancePx: the sagitta
// r·(1 − cos(π/n)) ≤ ε, i.e. n ≥ π / acos(1 − ε/r). Even, within [min_slices, max_slices].
// It holds for an ellipse of largest semi-axis r stepped by the same parametric angle too: a
// chord departs from the curve by at most (Δt²/8)·max|x''| and x'' = −x there, |x| ≤ r.
constexpr double kSilhouetteTolerancePx = 0.25;
int silhouette_slices(double radius_px, int min_slices, int max_slices);

// x = p + R·diag(semi_axes)·u over the unit sphere u, with `stacks` x `slices` quads.
// Normals are R·diag(1/semi_axes)·u normalised (the ellipsoid's true normals). Triangles are
// counter-clockwise seen from outside, as are those of add_tube.
void add_ellipsoid(TriangleBatch& batch, const Eigen::Vector3d& p, const Eigen::Matrix3d& R,
                   const Eigen::Vector3d& semi_axes, Rgba colour, int stacks = 16, int slices = 32);

// The same ellipsoid with each parallel stepped for its own size: parallel i (polar angle
// θ = π·i/stacks) is an ellipse of semi-axes a·sinθ, b·sinθ, so it gets
// silhouette_slices(equator_radius_px·sinθ, min_slices, max_slices) slices and its chords depart
// from it by at most kSilhouetteTolerancePx, as the equator's do: fewer than the equator's near
// the poles. Neighbouring parallels are stitched in order of longitude. Same vertices' form,
// normals and winding as add_ellipsoid; `equator_radius_px` is max(a, b) in pixels.
void add_ellipsoid_fitted(TriangleBatch& batch, const Eigen::Vector3d& p, const Eigen::Matrix3d& R,
                          const Eigen::Vector3d& semi_axes, Rgba colour, int stacks, double equator_radius_px,
                          int min_slices, int max_slices);

// A half-space kept by add_clipped_ellipsoid: n·x ≤ offset (n unit, m).
struct ClipPlane {
  Eigen::Vector3d n = Eigen::Vector3d::UnitX();
  double offset = 0.0;
};

// add_ellipsoid's ellipsoid flattened by each plane: a vertex beyond a plane is moved onto it along
// its normal (and takes the plane's normal). For one plane that is exact up to the tessellation:
// the part of a convex body beyond a plane projects onto the plane inside the body's section by
// it, so the flattened face is the section and the outline stops at the plane. Planes are applied
// in order; a later one may move a vertex back past an earlier one by the second order of their
// angle (ASSUMED good enough for a picture).
void add_clipped_ellipsoid(TriangleBatch& batch, const Eigen::Vector3d& p, const Eigen::Matrix3d& R,
                           const Eigen::Vector3d& semi_axes, const std::vector<ClipPlane>& planes, Rgba colour,
                           int stacks, int slices);

// A tube of `radius` along the polyline (rotation-minimising frames), with round joints at its
// ends so that consecutive beam elements meet without gaps: a half-sphere beyond each end (the
// tube itself holds the other half when its end segment is at least `radius` long; a shorter
// one gets the whole sphere).
void add_tube(TriangleBatch& batch, const std::vector<Eigen::Vector3d>& path, double radius, Rgba colour, int sides = 12);

// A flat ribbon of `width` along the polyline. The width direction at a bend is the bend's
// binormal (t_prev × t_next): for webbing wrapped round a body that is the webbing's width
// direction. Straight runs take the nearest bend's; a straight belt takes `fallback_width_dir`.
void add_ribbon(TriangleBatch& batch, const std::vector<Eigen::Vector3d>& path, double width, Rgba colour,
                const Eigen::Vector3d& fallback_width_dir);

// Two triangles c0 c1 c2, c0 c2 c3 with the flat normal.
void add_quad(TriangleBatch& batch, const Eigen::Vector3d (&corners)[4], Rgba colour);

// Triangles of a mesh, transformed by (R, p), flat-shaded.
void add_mesh(TriangleBatch& batch, const std::vector<Eigen::Vector3f>& vertices,
              const std::vector<Eigen::Vector3i>& triangles, const Eigen::Matrix3d& R, const Eigen::Vector3d& p,
              Rgba colour);

// An arrow from `tail` to `tail + vec`: a shaft of `radius` and a cone head.
void add_arrow(TriangleBatch& batch, const Eigen::Vector3d& tail, const Eigen::Vector3d& vec, double radius, Rgba colour);

void add_line(std::vector<Vertex>& lines, const Eigen::Vector3d& a, const Eigen::Vector3d& b, Rgba colour);

}  // namespace render
