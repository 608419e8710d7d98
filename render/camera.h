#pragma once
// A camera as a value: where it is, what it looks at, how it projects. No globals; the renderer
// and the 2-D overlay both take a Camera, so text and traces land where the pixels are.
//
//   pixel (x, y): x to the right, y down from the top-left corner of the image; pixel (i, j)
//   covers [i, i+1) x [j, j+1), so its centre is at (i + 0.5, j + 0.5).
#include <Eigen/Core>
#include <string>
#include <string_view>

#include "render/bounds.h"
#include "sim/core/view.h"

namespace render {

struct Camera {
  std::string name = "left";                            // view name (folder frames/<name>/)
  Eigen::Vector3d eye = Eigen::Vector3d(0, 3, 0.8);     // m
  Eigen::Vector3d target = Eigen::Vector3d(0, 0, 0.8);  // m
  Eigen::Vector3d up = Eigen::Vector3d(0, 0, 1);        // need not be orthogonal to the view direction
  bool perspective = false;
  double fov_y = 0.5235987755982988;  // vertical field of view (perspective), rad
  double ortho_height = 2.0;          // visible height (orthographic), m
  double near_clip = 0.01;            // m
  double far_clip = 100.0;            // m
  int width = 800;                    // px
  int height = 600;                   // px

  // Orthonormal camera axes: forward (eye -> target), right, and up as seen in the image.
  Eigen::Vector3d forward() const;
  Eigen::Vector3d right() const;
  Eigen::Vector3d image_up() const;

  Eigen::Matrix4d view_matrix() const;        // world -> eye coordinates (OpenGL: looking down -z)
  Eigen::Matrix4d projection_matrix() const;  // eye -> clip coordinates
  // p -> (pixel x, pixel y from the top, NDC depth in [-1, 1]).
  Eigen::Vector3d project(const Eigen::Vector3d& p) const;
  // Image scale at the target's depth, px/m (exact everywhere for orthographic cameras).
  double pixels_per_metre() const;
  // Image scale at point p, px/m: pixels_per_metre() when orthographic; at p's depth along the
  // view direction when perspective (depth taken no smaller than near_clip).
  double pixels_per_metre_at(const Eigen::Vector3d& p) const;
};

// Where the text bands go: fitted framing keeps the scene inside the image minus these.
struct FrameMargins {
  int top_px = 84;     // title block
  int bottom_px = 64;  // legends and grid scale
  int side_px = 24;
};

// A view's camera in its own frame F (W, or the sled frame S when riding), fitted once to the
// whole event so that it does not jump between frames.
struct CameraRig {
  Camera camera_F;
  bool ride_on_sled = false;
};

// Unit vector from the target towards the eye for a preset, in F (x forward, y to the
// occupant's left, z up): left +y, right -y, front +x, rear -x, top +z, oblique (1, 1, 0.6)/|.|.
// Throws std::invalid_argument naming the preset when it is unknown.
Eigen::Vector3d preset_direction(std::string_view preset);

// (view spec, event box in F, margins) -> rig. Presets aim at the box and fit it (orthographic:
// the visible height, unless ViewSpec::height is set; perspective: the distance). "custom" keeps
// eye/target/up and fits only an unset orthographic height. Throws std::invalid_argument for a
// bad spec (size, field of view, degenerate up or eye == target).
CameraRig make_camera_rig(const sim::ViewSpec& spec, const Aabb& event_box_F, const FrameMargins& margins = {});

// The world camera of one frame: the rig's camera carried by the sled pose when it rides on it.
Camera place_camera(const CameraRig& rig, const Eigen::Matrix3d& R_WS, const Eigen::Vector3d& p_WS);

}  // namespace render
