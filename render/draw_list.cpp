#include "render/draw_list.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "sim/core/units.h"

namespace render {

namespace {

Vertex make_vertex(const Eigen::Vector3d& p, const Eigen::Vector3d& n, Rgba c) {
  return {{static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())},
          {static_cast<float>(n.x()), static_cast<float>(n.y()), static_cast<float>(n.z())},
          {c.r, c.g, c.b, c.a}};
}

uint32_t push(TriangleBatch& b, const Eigen::Vector3d& p, const Eigen::Vector3d& n, Rgba c) {
  b.vertices.push_back(make_vertex(p, n, c));
  return static_cast<uint32_t>(b.vertices.size() - 1);
}

void tri(TriangleBatch& b, uint32_t i, uint32_t j, uint32_t k) {
  b.indices.insert(b.indices.end(), {i, j, k});
}

// Any unit vector perpendicular to t.
Eigen::Vector3d perpendicular(const Eigen::Vector3d& t) {
  const Eigen::Vector3d a = std::abs(t.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return t.cross(a).normalized();
}

// Rings of `sides` vertices round each centre, quads between consecutive rings.
void ring_strip(TriangleBatch& b, const std::vector<Eigen::Vector3d>& centres, const std::vector<Eigen::Vector3d>& e1,
                const std::vector<Eigen::Vector3d>& e2, const std::vector<double>& radii, Rgba c, int sides) {
  const uint32_t first = static_cast<uint32_t>(b.vertices.size());
  for (size_t i = 0; i < centres.size(); ++i) {
    for (int k = 0; k < sides; ++k) {
      const double phi = 2.0 * sim::kPi * k / sides;
      const Eigen::Vector3d n = std::cos(phi) * e1[i] + std::sin(phi) * e2[i];
      push(b, centres[i] + radii[i] * n, n, c);
    }
  }
  for (size_t i = 0; i + 1 < centres.size(); ++i) {
    for (int k = 0; k < sides; ++k) {
      const uint32_t a0 = first + static_cast<uint32_t>(i * sides + k);
      const uint32_t a1 = first + static_cast<uint32_t>(i * sides + (k + 1) % sides);
      const uint32_t b0 = a0 + sides, b1 = a1 + sides;
      tri(b, a0, a1, b1);
      tri(b, a0, b1, b0);
    }
  }
}

}  // namespace

int silhouette_slices(double radius_px, int min_slices, int max_slices) {
  const double r = std::max(radius_px, kSilhouetteTolerancePx);
  const double n = sim::kPi / std::acos(1.0 - kSilhouetteTolerancePx / r);
  const int even = 2 * static_cast<int>(std::ceil(0.5 * n));
  return std::clamp(even, min_slices, max_slices);
}

namespace {

// Rows i = 0..rows of the ellipsoid x = p + M·u, u at polar angle π·i/stacks from R's +z pole;
// quads between rows, single triangles at a pole row (i = 0 or i = stacks).
void add_ellipsoid_rows(TriangleBatch& batch, const Eigen::Vector3d& p, const Eigen::Matrix3d& R,
                        const Eigen::Vector3d& semi_axes, Rgba colour, int stacks, int rows, int slices) {
  const Eigen::Matrix3d M = R * semi_axes.asDiagonal();
  const Eigen::Matrix3d N = R * semi_axes.cwiseInverse().asDiagonal();
  const uint32_t first = static_cast<uint32_t>(batch.vertices.size());
  for (int i = 0; i <= rows; ++i) {
    const double theta = sim::kPi * i / stacks;  // from the +z pole
    for (int j = 0; j <= slices; ++j) {
      const double phi = 2.0 * sim::kPi * j / slices;
      const Eigen::Vector3d u(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
      push(batch, p + M * u, (N * u).normalized(), colour);
    }
  }
  const uint32_t row = static_cast<uint32_t>(slices + 1);
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < slices; ++j) {
      const uint32_t a = first + i * row + j, b = a + row;
      if (i > 0) tri(batch, a, b, a + 1);
      if (i + 1 < stacks) tri(batch, a + 1, b, b + 1);
    }
  }
}

// The round end of a tube at `centre`, whose end segment points out of the tube along
// `end_segment`: the half-sphere beyond the end when that segment is at least `radius` long (the
// tube then holds the other half), else the whole sphere.
void add_tube_end(TriangleBatch& batch, const Eigen::Vector3d& centre, const Eigen::Vector3d& end_segment, double radius,
                  Rgba colour, int sides) {
  const int half = std::max(1, (sides + 3) / 4);  // rows from the pole to the equator
  const double length = end_segment.norm();
  const Eigen::Vector3d outward = length > 0 ? Eigen::Vector3d(end_segment / length) : Eigen::Vector3d::UnitZ();
  const Eigen::Matrix3d R = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), outward).toRotationMatrix();
  const int rows = length >= radius ? half : 2 * half;
  add_ellipsoid_rows(batch, centre, R, Eigen::Vector3d::Constant(radius), colour, 2 * half, rows, sides);
}

}  // namespace

void add_ellipsoid(TriangleBatch& batch, const Eigen::Vector3d& p, const Eigen::Matrix3d& R,
                   const Eigen::Vector3d& semi_axes, Rgba colour, int stacks, int slices) {
  add_ellipsoid_rows(batch, p, R, semi_axes, colour, stacks, stacks, slices);
}

void add_clipped_ellipsoid(TriangleBatch& batch, const Eigen::Vector3d& p, const Eigen::Matrix3d& R,
                           const Eigen::Vector3d& semi_axes, const std::vector<ClipPlane>& planes, Rgba colour,
                           int stacks, int slices) {
  const size_t first = batch.vertices.size();
  add_ellipsoid(batch, p, R, semi_axes, colour, stacks, slices);
  for (size_t i = first; i < batch.vertices.size(); ++i) {
    Vertex& v = batch.vertices[i];
    Eigen::Vector3d x(v.p[0], v.p[1], v.p[2]);
    for (const ClipPlane& plane : planes) {
      const double beyond = plane.n.dot(x) - plane.offset;
      if (!(beyond > 0.0)) continue;
      x -= beyond * plane.n;
      v = make_vertex(x, plane.n, colour);
    }
  }
}

void add_ellipsoid_fitted(TriangleBatch& batch, const Eigen::Vector3d& p, const Eigen::Matrix3d& R,
                          const Eigen::Vector3d& semi_axes, Rgba colour, int stacks, double equator_radius_px,
                          int min_slices, int max_slices) {
  const Eigen::Matrix3d M = R * semi_axes.asDiagonal();
  const Eigen::Matrix3d N = R * semi_axes.cwiseInverse().asDiagonal();
  // Parallel i: its first vertex and its slice count (0 at a pole: one vertex). Each parallel
  // repeats its first vertex at phi = 2 pi, so the stitching below never wraps.
  std::vector<uint32_t> first(stacks + 1);
  std::vector<int> slices(stacks + 1);
  for (int i = 0; i <= stacks; ++i) {
    const double theta = sim::kPi * i / stacks;  // from the +z pole
    const bool pole = i == 0 || i == stacks;
    slices[i] = pole ? 0 : silhouette_slices(equator_radius_px * std::sin(theta), min_slices, max_slices);
    first[i] = static_cast<uint32_t>(batch.vertices.size());
    for (int j = 0; j <= slices[i]; ++j) {
      const double phi = pole ? 0.0 : 2.0 * sim::kPi * j / slices[i];
      const Eigen::Vector3d u(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
      push(batch, p + M * u, (N * u).normalized(), colour);
    }
  }
  // Between parallels A (nearer the +z pole) and B: walk both by increasing phi, each step a
  // triangle to the next vertex of the parallel whose next vertex comes first (ties: A's), wound
  // as add_ellipsoid_rows's: (A_j, B_k, A_j+1) or (A_j, B_k, B_k+1).
  for (int i = 0; i < stacks; ++i) {
    const long na = slices[i], nb = slices[i + 1];
    long ja = 0, jb = 0;
    while (ja < na || jb < nb) {
      const uint32_t a = first[i] + static_cast<uint32_t>(ja), b = first[i + 1] + static_cast<uint32_t>(jb);
      // A's next phi (ja + 1)/na against B's (jb + 1)/nb, compared exactly in integers.
      const bool advance_a = jb == nb || (ja < na && (ja + 1) * nb <= (jb + 1) * na);
      if (advance_a) tri(batch, a, b, a + 1), ++ja;
      else tri(batch, a, b, b + 1), ++jb;
    }
  }
}

void add_tube(TriangleBatch& batch, const std::vector<Eigen::Vector3d>& path, double radius, Rgba colour, int sides) {
  if (path.size() < 2) return;
  const size_t n = path.size();
  std::vector<Eigen::Vector3d> e1(n), e2(n);
  std::vector<double> radii(n, radius);
  // Rotation-minimising frames by projection: carry e1 along, removing its tangent part.
  Eigen::Vector3d t_prev = (path[1] - path[0]).normalized();
  Eigen::Vector3d d = perpendicular(t_prev);
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d t_next = i + 1 < n ? (path[i + 1] - path[i]).normalized() : t_prev;
    Eigen::Vector3d t = (t_prev + t_next);
    t = t.norm() > 1e-9 ? t.normalized() : t_next;
    d = (d - d.dot(t) * t);
    d = d.norm() > 1e-9 ? d.normalized() : perpendicular(t);
    e1[i] = d;
    e2[i] = t.cross(d);
    t_prev = t_next;
  }
  ring_strip(batch, path, e1, e2, radii, colour, sides);
  const Eigen::Vector3d first_segment = path[1] - path[0], last_segment = path[n - 1] - path[n - 2];
  add_tube_end(batch, path.front(), -first_segment, radius, colour, sides);
  add_tube_end(batch, path.back(), last_segment, radius, colour, sides);
}

void add_ribbon(TriangleBatch& batch, const std::vector<Eigen::Vector3d>& path, double width, Rgba colour,
                const Eigen::Vector3d& fallback_width_dir) {
  const size_t n = path.size();
  if (n < 2) return;
  std::vector<Eigen::Vector3d> tangent(n - 1);
  for (size_t i = 0; i + 1 < n; ++i) tangent[i] = (path[i + 1] - path[i]).normalized();
  // Binormal at interior points with a real bend; sign kept consistent along the path.
  std::vector<Eigen::Vector3d> w(n, Eigen::Vector3d::Zero());
  std::vector<bool> known(n, false);
  Eigen::Vector3d last = fallback_width_dir;
  for (size_t i = 1; i + 1 < n; ++i) {
    Eigen::Vector3d b = tangent[i - 1].cross(tangent[i]);
    if (b.norm() < 1e-3) continue;  // under ~0.06 deg of bend: no direction to trust
    b.normalize();
    if (b.dot(last) < 0) b = -b;
    w[i] = b, known[i] = true, last = b;
  }
  // Fill the rest from the nearest known point before (or after) it.
  int first_known = -1;
  for (size_t i = 0; i < n; ++i)
    if (known[i]) { first_known = static_cast<int>(i); break; }
  for (size_t i = 0; i < n; ++i) {
    if (known[i]) continue;
    if (first_known < 0) w[i] = fallback_width_dir;
    else if (static_cast<int>(i) < first_known) w[i] = w[first_known];
    else w[i] = w[i - 1];
  }
  const uint32_t first = static_cast<uint32_t>(batch.vertices.size());
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d t = i + 1 < n ? tangent[i] : tangent[n - 2];
    Eigen::Vector3d wi = w[i] - w[i].dot(t) * t;  // exactly across the belt
    wi = wi.norm() > 1e-9 ? wi.normalized() : perpendicular(t);
    const Eigen::Vector3d normal = t.cross(wi);
    push(batch, path[i] - 0.5 * width * wi, normal, colour);
    push(batch, path[i] + 0.5 * width * wi, normal, colour);
  }
  for (uint32_t i = 0; i + 1 < n; ++i) {
    const uint32_t a = first + 2 * i;
    tri(batch, a, a + 1, a + 3);
    tri(batch, a, a + 3, a + 2);
  }
}

void add_quad(TriangleBatch& batch, const Eigen::Vector3d (&c)[4], Rgba colour) {
  Eigen::Vector3d n = (c[1] - c[0]).cross(c[2] - c[0]);
  n = n.norm() > 0 ? n.normalized() : Eigen::Vector3d::UnitZ();
  const uint32_t a = push(batch, c[0], n, colour);
  push(batch, c[1], n, colour), push(batch, c[2], n, colour), push(batch, c[3], n, colour);
  tri(batch, a, a + 1, a + 2);
  tri(batch, a, a + 2, a + 3);
}

void add_mesh(TriangleBatch& batch, const std::vector<Eigen::Vector3f>& vertices,
              const std::vector<Eigen::Vector3i>& triangles, const Eigen::Matrix3d& R, const Eigen::Vector3d& p,
              Rgba colour) {
  const int nv = static_cast<int>(vertices.size());
  for (const auto& t : triangles) {
    if (t.minCoeff() < 0 || t.maxCoeff() >= nv) continue;  // a malformed triangle is skipped, not drawn wild
    const Eigen::Vector3d a = R * vertices[t[0]].cast<double>() + p;
    const Eigen::Vector3d b = R * vertices[t[1]].cast<double>() + p;
    const Eigen::Vector3d c = R * vertices[t[2]].cast<double>() + p;
    Eigen::Vector3d n = (b - a).cross(c - a);
    if (n.norm() == 0) continue;
    n.normalize();
    const uint32_t i = push(batch, a, n, colour);
    push(batch, b, n, colour), push(batch, c, n, colour);
    tri(batch, i, i + 1, i + 2);
  }
}

void add_arrow(TriangleBatch& batch, const Eigen::Vector3d& tail, const Eigen::Vector3d& vec, double radius, Rgba colour) {
  const double length = vec.norm();
  if (length < 1e-9) return;
  const Eigen::Vector3d t = vec / length;
  const double head = std::min(0.35 * length, 6.0 * radius);
  const Eigen::Vector3d e1 = perpendicular(t), e2 = t.cross(e1);
  const Eigen::Vector3d neck = tail + t * (length - head);
  ring_strip(batch, {tail, neck}, {e1, e1}, {e2, e2}, {radius, radius}, colour, 10);
  // Cone: a ring at the neck and the tip, normals tilted by the cone's half-angle.
  const double r_head = 2.5 * radius;
  const uint32_t first = static_cast<uint32_t>(batch.vertices.size());
  const int sides = 10;
  for (int k = 0; k < sides; ++k) {
    const double phi = 2.0 * sim::kPi * k / sides;
    const Eigen::Vector3d radial = std::cos(phi) * e1 + std::sin(phi) * e2;
    const Eigen::Vector3d n = (radial * head + t * r_head).normalized();
    push(batch, neck + r_head * radial, n, colour);
    push(batch, tail + vec, n, colour);
  }
  for (int k = 0; k < sides; ++k) {
    const uint32_t a = first + 2 * k, b = first + 2 * ((k + 1) % sides);
    tri(batch, a, b, a + 1);
  }
}

void add_line(std::vector<Vertex>& lines, const Eigen::Vector3d& a, const Eigen::Vector3d& b, Rgba colour) {
  lines.push_back(make_vertex(a, Eigen::Vector3d::Zero(), colour));
  lines.push_back(make_vertex(b, Eigen::Vector3d::Zero(), colour));
}

}  // namespace render
