#pragma once
// The whole motion as one binary glTF 2 file, written directly (tinygltf), Y-up: a root node
// turns the recording's Z-up frame W to glTF's axes, and under it every part of the first
// snapshot is keyed at every snapshot: the contact ellipsoids (a unit sphere scaled by its
// semi-axes, a node each under its occupant), the contact surfaces (a quad node each, moving
// rigidly with the sled or seat part that carries it), the placed meshes, and the seat beams'
// deformed centre lines and the belts' paths as lines whose vertices move (morph targets).
// docs/rendering.md, "glTF animation". Needs no GL.
#include <filesystem>

#include "sim/core/recording.h"

namespace render {

struct GltfSummary {
  size_t nodes = 0;             // including the root and the group nodes
  size_t animated_nodes = 0;    // nodes with channels
  size_t keys = 0;              // per channel
  double duration = 0.0;        // time of the last key in the file, s (crash time × time scale)
};

// Writes `path` through a temporary file. Key times are the snapshot times multiplied by
// SceneInfo::animation_time_scale. Snapshot times that do not increase are skipped (glTF
// requires increasing key times). Throws std::runtime_error when there are no snapshots or the
// first has nothing to draw.
GltfSummary write_gltf_animation(const sim::Recording& rec, const std::filesystem::path& path);

}  // namespace render
