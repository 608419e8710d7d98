#pragma once
// One view of one print interval: its camera, its 3-D draw list (scene + grid) and its 2-D
// overlay (title block, time, legends, grid scale, head/chest/pelvis traces).
#include <string>

#include "render/camera.h"
#include "render/draw_list.h"
#include "render/event_scales.h"
#include "render/gl_renderer.h"
#include "render/grid.h"
#include "render/overlay.h"
#include "render/scene_builder.h"
#include "sim/core/recording.h"

namespace render {

// Fixed for a whole view: the fitted camera rig, the grid, and what of the frame stays put in
// the image: the grid's lines in F with the rig's camera in F (no lines without a grid).
struct ViewPlan {
  sim::ViewSpec spec;
  CameraRig rig;
  Grid grid;
  StaticLayer fixed;
};

// (view spec, recording) -> plan: camera fitted to the event box in the view's frame.
ViewPlan plan_view(const sim::ViewSpec& spec, const sim::Recording& rec);

Camera frame_camera(const ViewPlan& plan, const sim::Snapshot& snap);

// Scene geometry of snapshot `frame` plus the grid, in W: the whole frame as one list.
DrawList frame_draw_list(const ViewPlan& plan, const sim::Recording& rec, size_t frame, const EventScales& scales,
                         const SceneStyle& style);

// The same without the grid: what is drawn over the view's static layer (ViewPlan::fixed).
DrawList frame_scene_list(const ViewPlan& plan, const sim::Recording& rec, size_t frame, const EventScales& scales,
                          const SceneStyle& style);

// Everything written over the rendered pixels of snapshot `frame`.
Overlay frame_overlay(const ViewPlan& plan, const sim::Recording& rec, size_t frame, const Camera& camera,
                      const EventScales& scales, const std::string& program_version);

// Text scale of a frame: 1 at 800 x 600, in proportion to the smaller ratio, within [0.6, 2].
double text_scale(int width, int height);

// The bands the title block and legends take, at that scale.
FrameMargins frame_margins(int width, int height);

// "TIME = 0.0400 SEC"
std::string time_label(double t);

}  // namespace render
