#pragma once
// What a picture of one instant needs, and nothing more. The solver fills one Snapshot per
// print interval; render/ draws it; nothing in a Snapshot refers back to solver internals.
//
// Frames: W is the inertial (ground) frame, z up. S is the sled/aircraft frame that follows the
// crash pulse (x forward, y to the occupant's left, z up). All positions here are in W.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace sim {

// Body regions, for colouring (a colour per region, the same on every frame).
enum class BodyRegion { Head, Neck, Torso, Pelvis, UpperArm, Forearm, Thigh, LowerLeg, Foot, Other };

// One contact ellipsoid of a segment, as drawn: x = p_WE + R_WE * diag(semi_axes) * u, |u| = 1.
struct SnapEllipsoid {
  int occupant = 0;                // index into SceneInfo::occupants
  std::string body;                // segment name, e.g. "head"
  std::string name;                // ellipsoid name, e.g. "head" or "right_knee"
  BodyRegion region = BodyRegion::Other;
  Eigen::Vector3d p_WE = Eigen::Vector3d::Zero();        // centre, m
  Eigen::Matrix3d R_WE = Eigen::Matrix3d::Identity();    // axes
  Eigen::Vector3d semi_axes = Eigen::Vector3d::Ones();   // a, b, c along the ellipsoid's x, y, z, m
};

// A segment's frame, for joint hints and the head/chest/pelvis path traces.
struct SnapBody {
  int occupant = 0;
  std::string name;                                      // "head", "upper_torso", "pelvis", ...
  int parent = -1;                                       // index into Snapshot::bodies, -1 for the root
  Eigen::Vector3d p_WBcm = Eigen::Vector3d::Zero();      // mass centre, m
  Eigen::Matrix3d R_WB = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p_WJ = Eigen::Vector3d::Zero();        // the joint to its parent (= p_WBcm for the root), m
};

// A belt as a polyline over the body, with its tension for colouring.
struct SnapBelt {
  std::string name;
  std::vector<Eigen::Vector3d> path_W;  // anchor ... body ... anchor/buckle, m
  double force = 0.0;                   // tension, N (>= 0)
  double width = 0.05;                  // webbing width, m
};

// A seat beam along its deformed centre line.
struct SnapBeam {
  int element = 0;                          // element id as numbered in the deck
  std::vector<Eigen::Vector3d> centerline_W;  // >= 2 points from node i to node j, m
  double radius = 0.01;                     // drawn tube radius, m
  double stress = 0.0;                      // peak |axial fibre stress| in the element, Pa
  double plastic_strain = 0.0;              // peak equivalent plastic strain, 1
  bool is_absorber = false;
  double yield_allowable = 0.0;             // Fty of its material, Pa (0: not given), for stress / allowable
  int broken_end = -1;                      // -1: intact; 0, 1: ruptured at end i, j (carries nothing)
};

enum class SurfaceKind { Cushion, Floor, SeatInFront, Headrest, Plane, Footrest };

// A flat rectangle (parallelogram) surface: corners c0, c1, c2, c3 in order, m.
struct SnapSurface {
  std::string name;
  SurfaceKind kind = SurfaceKind::Plane;
  Eigen::Vector3d corners_W[4];
  double deflection = 0.0;  // current deepest penetration into it, m (for tinting)
};

// A loaded triangle mesh placed in W.
struct SnapMesh {
  int mesh = 0;  // index into SceneInfo::meshes
  Eigen::Matrix3d R_WM = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p_WM = Eigen::Vector3d::Zero();
};

// A contact force for the optional force arrows.
struct SnapForce {
  std::string label;                      // "center.pelvis/seat_cushion"
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  // point of action, m
  Eigen::Vector3d f_W = Eigen::Vector3d::Zero();  // force on the occupant, N
};

// A gas bag as drawn (docs/airbag.md, "In the frames"): the ellipsoid x = p_WO + R_WB·diag(s·semi_axes)·u
// grown from its mount, p_WO here being the drawn centre p_WM + s·(p_WO,full − p_WM), cut by each
// contact plane {x : n·x ≤ offset} (n from the bag into the occupant, at the base of the cap the
// occupant takes from the full bag). s is the unfolding: (V_gas/V_full)^(1/3) while slack, 1 taut.
struct SnapAirbagPlane {
  Eigen::Vector3d n_W = Eigen::Vector3d::UnitX();  // unit, out of the bag
  double offset = 0.0;                              // m: the plane is n·x = offset
};
struct SnapAirbag {
  std::string name;
  Eigen::Vector3d p_WO = Eigen::Vector3d::Zero();        // drawn centre, m
  Eigen::Matrix3d R_WB = Eigen::Matrix3d::Identity();    // axes
  Eigen::Vector3d semi_axes = Eigen::Vector3d::Zero();   // fully unfolded, m
  double scale = 0.0;                                    // unfolding, 0 (folded) .. 1 (taut)
  std::vector<SnapAirbagPlane> planes;                   // the contact faces
};

struct Snapshot {
  double time = 0.0;                                  // s
  Eigen::Matrix3d R_WS = Eigen::Matrix3d::Identity();  // sled attitude
  Eigen::Vector3d p_WS = Eigen::Vector3d::Zero();      // sled origin, m
  std::vector<SnapBody> bodies;
  std::vector<SnapEllipsoid> ellipsoids;
  std::vector<SnapBelt> belts;
  std::vector<SnapBeam> beams;
  std::vector<SnapSurface> surfaces;
  std::vector<SnapMesh> meshes;
  std::vector<SnapForce> forces;
  std::vector<SnapAirbag> airbags;
};

}  // namespace sim
