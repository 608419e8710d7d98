#include "render/camera.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "sim/core/units.h"

namespace render {

Eigen::Vector3d Camera::forward() const { return (target - eye).normalized(); }
Eigen::Vector3d Camera::right() const { return forward().cross(up).normalized(); }
Eigen::Vector3d Camera::image_up() const { return right().cross(forward()); }

Eigen::Matrix4d Camera::view_matrix() const {
  const Eigen::Vector3d f = forward(), r = right(), u = image_up();
  Eigen::Matrix4d V = Eigen::Matrix4d::Identity();
  V.block<1, 3>(0, 0) = r.transpose();
  V.block<1, 3>(1, 0) = u.transpose();
  V.block<1, 3>(2, 0) = -f.transpose();
  V(0, 3) = -r.dot(eye);
  V(1, 3) = -u.dot(eye);
  V(2, 3) = f.dot(eye);
  return V;
}

Eigen::Matrix4d Camera::projection_matrix() const {
  const double aspect = static_cast<double>(width) / height;
  const double n = near_clip, f = far_clip;
  Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
  if (perspective) {  // gluPerspective
    const double t = 1.0 / std::tan(0.5 * fov_y);
    P(0, 0) = t / aspect;
    P(1, 1) = t;
    P(2, 2) = (f + n) / (n - f);
    P(2, 3) = 2.0 * f * n / (n - f);
    P(3, 2) = -1.0;
  } else {  // glOrtho(-w/2, w/2, -h/2, h/2, n, f)
    const double half_h = 0.5 * ortho_height, half_w = half_h * aspect;
    P(0, 0) = 1.0 / half_w;
    P(1, 1) = 1.0 / half_h;
    P(2, 2) = -2.0 / (f - n);
    P(2, 3) = -(f + n) / (f - n);
    P(3, 3) = 1.0;
  }
  return P;
}

Eigen::Vector3d Camera::project(const Eigen::Vector3d& p) const {
  const Eigen::Vector4d clip = projection_matrix() * view_matrix() * p.homogeneous();
  const Eigen::Vector3d ndc = clip.head<3>() / clip.w();
  return {0.5 * (ndc.x() + 1.0) * width, 0.5 * (1.0 - ndc.y()) * height, ndc.z()};
}

double Camera::pixels_per_metre() const {
  if (!perspective) return height / ortho_height;
  const double distance = (target - eye).norm();
  return height / (2.0 * distance * std::tan(0.5 * fov_y));
}

double Camera::pixels_per_metre_at(const Eigen::Vector3d& p) const {
  if (!perspective) return height / ortho_height;
  const double depth = std::max((p - eye).dot(forward()), near_clip);
  return height / (2.0 * depth * std::tan(0.5 * fov_y));
}

Eigen::Vector3d preset_direction(std::string_view preset) {
  if (preset == "left") return {0, 1, 0};
  if (preset == "right") return {0, -1, 0};
  if (preset == "front") return {1, 0, 0};
  if (preset == "rear") return {-1, 0, 0};
  if (preset == "top") return {0, 0, 1};
  if (preset == "oblique") return Eigen::Vector3d(1, 1, 0.6).normalized();
  throw std::invalid_argument("view preset '" + std::string(preset) +
                              "' is not one of left, right, front, rear, top, oblique, custom");
}

namespace {

void check_spec(const sim::ViewSpec& spec) {
  const std::string where = "view '" + spec.name + "': ";
  if (spec.name.empty()) throw std::invalid_argument("view: name must not be empty");
  if (spec.width < 16 || spec.height_px < 16 || spec.width > 8192 || spec.height_px > 8192)
    throw std::invalid_argument(where + "width/height_px must be 16..8192 px");
  if (spec.perspective && !(spec.fov_deg > 1.0 && spec.fov_deg < 170.0))
    throw std::invalid_argument(where + "fov_deg must be in (1, 170) deg");
  if (spec.height && !(*spec.height > 0.0)) throw std::invalid_argument(where + "height must be > 0 m");
}

// The box's 8 corners relative to `centre`, in camera axes (right, up, towards the eye).
std::array<Eigen::Vector3d, 8> corners_in_camera(const Aabb& box, const Eigen::Vector3d& centre, const Camera& cam) {
  const Eigen::Vector3d r = cam.right(), u = cam.image_up(), b = -cam.forward();
  std::array<Eigen::Vector3d, 8> out;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d d = box.corner(static_cast<Aabb::CornerType>(i)) - centre;
    out[i] = {d.dot(r), d.dot(u), d.dot(b)};
  }
  return out;
}

// Orthographic: height fitting the box in the image minus the margins, and the target that
// centres the box in that inner rectangle.
void fit_orthographic(Camera& cam, const Aabb& box, const FrameMargins& m, bool keep_target, bool keep_height) {
  const Eigen::Vector3d centre = keep_target ? cam.target : box.center();
  double r_lo = 0, r_hi = 0, u_lo = 0, u_hi = 0;
  for (const auto& c : corners_in_camera(box, centre, cam)) {
    r_lo = std::min(r_lo, c.x()), r_hi = std::max(r_hi, c.x());
    u_lo = std::min(u_lo, c.y()), u_hi = std::max(u_hi, c.y());
  }
  if (keep_target) {  // symmetric about the given target
    r_hi = std::max(-r_lo, r_hi), r_lo = -r_hi;
    u_hi = std::max(-u_lo, u_hi), u_lo = -u_hi;
  }
  const double inner_w = std::max(8, cam.width - 2 * m.side_px);
  const double inner_h = std::max(8, cam.height - m.top_px - m.bottom_px);
  if (!keep_height) {
    const double m_per_px = std::max({(r_hi - r_lo) / inner_w, (u_hi - u_lo) / inner_h, 1e-4});
    cam.ortho_height = m_per_px * cam.height;
  }
  if (keep_target) return;
  const double m_per_px = cam.ortho_height / cam.height;
  // The inner rectangle's centre sits (top - bottom)/2 px below the image centre.
  const double shift_up = 0.5 * (m.top_px - m.bottom_px) * m_per_px;
  const Eigen::Vector3d t = centre + cam.right() * 0.5 * (r_lo + r_hi) + cam.image_up() * (0.5 * (u_lo + u_hi) + shift_up);
  cam.eye += t - cam.target;
  cam.target = t;
}

// Perspective: the smallest distance at which every box corner is inside the inner rectangle's
// field of view, then the target raised by the margin difference at that distance.
void fit_perspective(Camera& cam, const Aabb& box, const FrameMargins& m) {
  const Eigen::Vector3d centre = box.center();
  const double tan_y = std::tan(0.5 * cam.fov_y);
  const double tan_x = tan_y * cam.width / cam.height;
  const double inner_x = tan_x * std::max(8, cam.width - 2 * m.side_px) / cam.width;
  const double inner_y = tan_y * std::max(8, cam.height - m.top_px - m.bottom_px) / cam.height;
  double distance = 0.1;
  for (const auto& c : corners_in_camera(box, centre, cam))
    distance = std::max({distance, c.z() + std::abs(c.x()) / inner_x, c.z() + std::abs(c.y()) / inner_y});
  distance *= 1.04;  // the shifted target below moves corners by a few pixels
  const double m_per_px = 2.0 * distance * tan_y / cam.height;
  const Eigen::Vector3d t = centre + cam.image_up() * 0.5 * (m.top_px - m.bottom_px) * m_per_px;
  const Eigen::Vector3d back = -cam.forward();
  cam.target = t;
  cam.eye = t + back * distance;
}

}  // namespace

CameraRig make_camera_rig(const sim::ViewSpec& spec, const Aabb& event_box_F, const FrameMargins& margins) {
  check_spec(spec);
  Camera cam;
  cam.name = spec.name;
  cam.perspective = spec.perspective;
  cam.fov_y = spec.fov_deg * sim::kDegree;
  cam.width = spec.width;
  cam.height = spec.height_px;
  const Aabb box = event_box_F.isEmpty() ? Aabb(Eigen::Vector3d(-0.5, -0.5, 0), Eigen::Vector3d(0.5, 0.5, 1.0)) : event_box_F;
  const double diagonal = std::max(box.diagonal().norm(), 0.1);

  const bool custom = spec.preset == "custom";
  if (custom) {
    cam.eye = spec.eye;
    cam.target = spec.target;
    cam.up = spec.up;
  } else {
    const Eigen::Vector3d towards_eye = preset_direction(spec.preset);
    cam.up = spec.preset == "top" ? Eigen::Vector3d(1, 0, 0) : Eigen::Vector3d(0, 0, 1);
    cam.target = box.center();
    cam.eye = cam.target + towards_eye * (2.0 * diagonal + 1.0);
  }
  if ((cam.target - cam.eye).norm() < 1e-9) throw std::invalid_argument("view '" + spec.name + "': eye == target");
  if (cam.forward().cross(cam.up).norm() < 1e-6)
    throw std::invalid_argument("view '" + spec.name + "': up is parallel to the view direction");

  if (cam.perspective) {
    if (!custom) fit_perspective(cam, box, margins);
  } else {
    if (spec.height) cam.ortho_height = *spec.height;
    fit_orthographic(cam, box, margins, custom, spec.height.has_value());
  }
  // Clip planes: everything within a few diagonals of the box; floors beyond are cut, harmlessly.
  const double distance = (cam.target - cam.eye).norm();
  cam.near_clip = cam.perspective ? std::max(0.01, 0.05 * distance) : 0.01;
  cam.far_clip = distance + 4.0 * diagonal + 20.0;
  return {cam, spec.ride_on_sled};
}

Camera place_camera(const CameraRig& rig, const Eigen::Matrix3d& R_WS, const Eigen::Vector3d& p_WS) {
  Camera cam = rig.camera_F;
  if (!rig.ride_on_sled) return cam;
  cam.eye = R_WS * rig.camera_F.eye + p_WS;
  cam.target = R_WS * rig.camera_F.target + p_WS;
  cam.up = R_WS * rig.camera_F.up;
  return cam;
}

}  // namespace render
