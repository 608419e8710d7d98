#include "render/scene_builder.h"

#include "render/palette.h"

#include <algorithm>

namespace render {

namespace {

// Image scale of a shape reaching `reach` (m) from p, at its side nearest the eye, px/m.
double nearest_scale(const Camera& camera, const Eigen::Vector3d& p, double reach) {
  return camera.pixels_per_metre_at(p - reach * camera.forward());
}

// Slices for a round shape of `radius` (m) about p; `fixed` without a camera.
int slices_for(const Camera* camera, const Eigen::Vector3d& p, double radius, int min_slices, int max_slices, int fixed) {
  if (!camera) return fixed;
  return silhouette_slices(radius * nearest_scale(*camera, p, radius), min_slices, max_slices);
}

// Fewest slices of a parallel (one near a pole, or the equator of an ellipsoid under 6 px): a
// hexagon. The tolerance decides above that.
constexpr int kParallelMinSlices = 6;

void add_occupants(DrawList& list, const sim::Snapshot& snap, const SceneStyle& style, const Camera* camera) {
  for (const auto& e : snap.ellipsoids) {
    if (!camera) {
      add_ellipsoid(list.solid, e.p_WE, e.R_WE, e.semi_axes, region_colour(e.region), style.ellipsoid_stacks,
                    style.ellipsoid_slices);
      continue;
    }
    // Parallels are ellipses of the x and y semi-axes only, each stepped for its own size;
    // meridians span z too (silhouette_slices holds for an ellipse by its largest semi-axis).
    const double scale = nearest_scale(*camera, e.p_WE, e.semi_axes.maxCoeff());
    const int stacks = silhouette_slices(e.semi_axes.maxCoeff() * scale, 12, 64) / 2;
    add_ellipsoid_fitted(list.solid, e.p_WE, e.R_WE, e.semi_axes, region_colour(e.region), stacks,
                         e.semi_axes.head<2>().maxCoeff() * scale, kParallelMinSlices, 64);
  }
  if (!style.joints) return;
  constexpr double kJointRadius = 0.012;  // m
  for (const auto& b : snap.bodies) {
    if (b.parent < 0) continue;  // the root's "joint" is its mass centre: nothing to hint
    const int slices = slices_for(camera, b.p_WJ, kJointRadius, 8, 12, 12);
    add_ellipsoid(list.solid, b.p_WJ, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Constant(kJointRadius), kJointColour,
                  slices / 2, slices);
  }
}

void add_belts(DrawList& list, const sim::Snapshot& snap, const EventScales& scales) {
  for (const auto& belt : snap.belts)
    add_ribbon(list.opaque, belt.path_W, belt.width, colour_map(belt.force / scales.belt_force.max_si),
               snap.R_WS.col(2));  // a straight belt lies with its width along the sled's z
}

// The part of a polyline between fractions f0 < f1 of its vertex parameter (0: first, 1: last).
std::vector<Eigen::Vector3d> sub_polyline(const std::vector<Eigen::Vector3d>& line, double f0, double f1) {
  const double last = static_cast<double>(line.size() - 1);
  auto at = [&](double f) {
    const double u = f * last;
    const size_t k = std::min(static_cast<size_t>(u), line.size() - 2);
    return Eigen::Vector3d(line[k] + (u - static_cast<double>(k)) * (line[k + 1] - line[k]));
  };
  std::vector<Eigen::Vector3d> out{at(f0)};
  for (size_t k = 1; k + 1 < line.size(); ++k)
    if (static_cast<double>(k) > f0 * last && static_cast<double>(k) < f1 * last) out.push_back(line[k]);
  out.push_back(at(f1));
  return out;
}

// A ruptured beam: its length from the intact end and a stub at the broken end, a gap between,
// in the rupture colour (it carries nothing, so no stress colour applies).
void add_broken_beam(DrawList& list, const sim::SnapBeam& beam, int sides) {
  const bool at_j = beam.broken_end == 1;
  add_tube(list.solid, sub_polyline(beam.centerline_W, at_j ? 0.0 : 0.3, at_j ? 0.7 : 1.0), beam.radius, kRuptureColour, sides);
  add_tube(list.solid, sub_polyline(beam.centerline_W, at_j ? 0.88 : 0.0, at_j ? 1.0 : 0.12), beam.radius, kRuptureColour,
           sides);
}

void add_beams(DrawList& list, const sim::Snapshot& snap, const EventScales& scales, const Camera* camera) {
  for (const auto& beam : snap.beams) {
    if (beam.centerline_W.size() < 2) continue;
    // The end nearer the eye sets the sides (a beam is short beside its distance from the eye).
    const Eigen::Vector3d& a = beam.centerline_W.front();
    const Eigen::Vector3d& b = beam.centerline_W.back();
    const bool a_nearer = !camera || (a - camera->eye).dot(camera->forward()) <= (b - camera->eye).dot(camera->forward());
    const int sides = slices_for(camera, a_nearer ? a : b, beam.radius, 8, 12, 12);
    if (beam.broken_end >= 0) {
      add_broken_beam(list, beam, sides);
      continue;
    }
    const std::optional<double> v = beam_colour_value(beam, scales.beam_colouring);
    add_tube(list.solid, beam.centerline_W, beam.radius, v ? colour_map(*v / scales.beam.max_si) : kUnratedBeamColour, sides);
  }
}

void add_surroundings(DrawList& list, const sim::Snapshot& snap, const sim::SceneInfo& scene) {
  for (const auto& s : snap.surfaces) {
    const Rgba fill = surface_colour(s.kind, s.deflection);
    add_quad(list.translucent, s.corners_W, fill);
    // An opaque outline, darker than the fill: a surface seen edge-on (the floor in a side
    // view) still shows as a line.
    const Rgba edge{static_cast<uint8_t>(fill.r * 0.6), static_cast<uint8_t>(fill.g * 0.6), static_cast<uint8_t>(fill.b * 0.6), 255};
    for (int k = 0; k < 4; ++k) add_line(list.lines, s.corners_W[k], s.corners_W[(k + 1) % 4], edge);
  }
  for (const auto& m : snap.meshes) {
    if (m.mesh < 0 || m.mesh >= static_cast<int>(scene.meshes.size())) continue;
    const auto& mesh = scene.meshes[m.mesh];
    add_mesh(list.translucent, mesh.vertices, mesh.triangles, m.R_WM, m.p_WM, mesh_colour());
  }
}

// The bags, translucent: unfolded to their snapshot's scale, flattened by their contact planes.
void add_airbags(DrawList& list, const sim::Snapshot& snap, const Camera* camera) {
  for (const sim::SnapAirbag& bag : snap.airbags) {
    if (!(bag.scale > 0.0)) continue;  // folded: nothing to see
    const Eigen::Vector3d semi_axes = bag.scale * bag.semi_axes;
    const int slices = slices_for(camera, bag.p_WO, semi_axes.maxCoeff(), 16, 64, 32);
    std::vector<ClipPlane> planes;
    for (const sim::SnapAirbagPlane& p : bag.planes) planes.push_back({p.n_W, p.offset});
    add_clipped_ellipsoid(list.translucent, bag.p_WO, bag.R_WB, semi_axes, planes, kAirbagColour, slices / 2, slices);
  }
}

void add_force_arrows(DrawList& list, const sim::Snapshot& snap, const EventScales& scales, const SceneStyle& style) {
  if (!(scales.max_contact_force > 0.0)) return;
  const double metres_per_newton = style.longest_arrow / scales.max_contact_force;
  // The tip at the point of action, the shaft outside the occupant: a force pushing on the body
  // is then seen (drawn from the point outwards it would be buried inside the segment).
  for (const auto& f : snap.forces) {
    const Eigen::Vector3d arrow = f.f_W * metres_per_newton;
    add_arrow(list.opaque, f.p_W - arrow, arrow, 0.004, kArrowColour);
  }
}

}  // namespace

DrawList build_draw_list(const sim::Snapshot& snap, const sim::SceneInfo& scene, const EventScales& scales,
                         const SceneStyle& style, const Camera* camera) {
  DrawList list;
  add_occupants(list, snap, style, camera);
  add_belts(list, snap, scales);
  add_beams(list, snap, scales, camera);
  add_surroundings(list, snap, scene);
  add_airbags(list, snap, camera);
  if (style.force_arrows) add_force_arrows(list, snap, scales, style);
  return list;
}

}  // namespace render
