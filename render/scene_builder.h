#pragma once
// Snapshot -> DrawList: occupant ellipsoids in region colours, joint hints, belts as ribbons and
// beams as tubes coloured on the event's scales, translucent surfaces, meshes and gas bags, force
// arrows.
#include "render/camera.h"
#include "render/draw_list.h"
#include "render/event_scales.h"
#include "sim/core/recording.h"

namespace render {

struct SceneStyle {
  bool joints = true;           // small dark spheres at each SnapBody::p_WJ
  bool force_arrows = false;
  double longest_arrow = 0.25;  // m, drawn length of the event's largest contact force
  int ellipsoid_stacks = 16;    // tessellation without a camera (16 x 32 = 960 triangles an ellipsoid)
  int ellipsoid_slices = 32;
};

// With a camera, ellipsoids, joint hints and tubes are tessellated for the size they are seen at
// (silhouette_slices: outlines within kSilhouetteTolerancePx of the true ones); without one, at
// the style's fixed counts.
DrawList build_draw_list(const sim::Snapshot& snap, const sim::SceneInfo& scene, const EventScales& scales,
                         const SceneStyle& style, const Camera* camera = nullptr);

}  // namespace render
