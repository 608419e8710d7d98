#pragma once
// What animation.glb keys: the snapshots it keys on, each part of the first snapshot followed
// through them, and the parts' poses and polylines as the float arrays glTF stores. The static
// pose of a node is taken from the same arrays as its first key, so the two are equal.
#include <Eigen/Geometry>
#include <vector>

#include "sim/core/recording.h"

namespace render {

// Snapshots with increasing times (glTF requires increasing key times), the first one first.
std::vector<size_t> key_frames(const sim::Recording& rec);

// The same part in two snapshots.
bool same_part(const sim::SnapEllipsoid& a, const sim::SnapEllipsoid& b);
bool same_part(const sim::SnapSurface& a, const sim::SnapSurface& b);
bool same_part(const sim::SnapMesh& a, const sim::SnapMesh& b);
bool same_part(const sim::SnapBeam& a, const sim::SnapBeam& b);
bool same_part(const sim::SnapBelt& a, const sim::SnapBelt& b);
bool same_part(const sim::SnapAirbag& a, const sim::SnapAirbag& b);

// Part `i` of the first key's snapshot at every key: the part at the same place in that key's
// snapshot when it is the same part, else the last one found (a part a snapshot lacks holds).
template <class Part>
std::vector<const Part*> part_track(const sim::Recording& rec, const std::vector<size_t>& keys,
                                    std::vector<Part> sim::Snapshot::*parts, size_t i) {
  std::vector<const Part*> track;
  const Part* held = &(rec.snapshots[keys.front()].*parts)[i];
  for (const size_t k : keys) {
    const std::vector<Part>& in_key = rec.snapshots[k].*parts;
    if (i < in_key.size() && same_part(in_key[i], *held)) held = &in_key[i];
    track.push_back(held);
  }
  return track;
}

// A node's pose in the root's frame (W): x_W = t + q·diag(s)·x_node.
struct Pose {
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  Eigen::Vector3d s = Eigen::Vector3d::Ones();
};
Pose ellipsoid_pose(const sim::SnapEllipsoid& e);  // of the unit sphere
Pose mesh_pose(const sim::SnapMesh& m);            // of the mesh's own frame M
// Of the unit sphere, scaled by the unfolding (0 while folded: the node is then a point). The
// contact planes' flattening is not keyed (a node's pose cannot carry it; the frames show it).
Pose airbag_pose(const sim::SnapAirbag& a);
// A frame of the quad: origin at corner 1 (where its edges meet), x along corner 0, z its normal.
// A rigid quad keeps its corners in this frame, so its node moves as the quad does.
Pose surface_pose(const sim::SnapSurface& s);

// A pose track as glTF stores it, floats: translations (3 a key), unit rotations x, y, z, w
// (4 a key; normalised in double, each on the side of the previous key's so that no key turns the
// long way round) and scales (3 a key).
struct PoseKeys {
  std::vector<float> t, r, s;
};
PoseKeys pose_keys(const std::vector<Pose>& poses);

// Polylines keyed as one LINES primitive with a morph target per key after the first: every
// polyline padded to the most points it has at any key (its last point repeated), the first
// key's points as the base and each later key's displacements from them.
struct LineKeys {
  std::vector<float> base;                  // 3 a vertex
  std::vector<std::vector<float>> targets;  // per key after the first: 3 a vertex
  std::vector<uint32_t> indices;            // 2 a segment
};
// polylines[k][i]: polyline i at key k (the same count at every key; at the first key, each with
// a point or more).
using KeyedPolylines = std::vector<std::vector<std::vector<Eigen::Vector3d>>>;
LineKeys line_keys(const KeyedPolylines& polylines);

// The morph weights of `keys` keys, keys - 1 a key: all zero at the first key (the base), then
// target k - 1 alone at key k. Linear interpolation between keys then moves every vertex on the
// straight line between its positions at the two keys.
std::vector<float> morph_weights(size_t keys);

}  // namespace render
