#pragma once
// Reading animation.glb back (tinygltf) and validating it (the Khronos glTF validator from
// tools/js, run by node): for tests/render and tests/samples.
#include <tiny_gltf.h>

#include <Eigen/Geometry>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "command_output.h"

namespace gltf_checks {

inline tinygltf::Model load_glb(const std::filesystem::path& path) {
  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  if (!loader.LoadBinaryFromFile(&model, &err, &warn, path.string()))
    throw std::runtime_error("tinygltf could not read " + path.string() + ": " + err);
  return model;
}

// The floats of an accessor (tightly packed, as seatsim writes them).
inline std::vector<float> floats(const tinygltf::Model& m, int accessor) {
  const tinygltf::Accessor& a = m.accessors.at(accessor);
  const tinygltf::BufferView& v = m.bufferViews.at(a.bufferView);
  const size_t n = a.count * tinygltf::GetNumComponentsInType(static_cast<uint32_t>(a.type));
  std::vector<float> out(n);
  std::memcpy(out.data(), m.buffers.at(v.buffer).data.data() + v.byteOffset + a.byteOffset, n * sizeof(float));
  return out;
}

inline int node_named(const tinygltf::Model& m, const std::string& name) {
  for (size_t i = 0; i < m.nodes.size(); ++i)
    if (m.nodes[i].name == name) return static_cast<int>(i);
  throw std::runtime_error("no node named " + name);
}

// The key values of `node`'s channel on `path` ("translation", ...), empty when it has none.
inline std::vector<float> keys(const tinygltf::Model& m, int node, const std::string& path) {
  for (const tinygltf::Animation& a : m.animations)
    for (const tinygltf::AnimationChannel& c : a.channels)
      if (c.target_node == node && c.target_path == path) return floats(m, a.samplers.at(c.sampler).output);
  return {};
}

// The key times (of the first sampler: every sampler of seatsim's has the same input).
inline std::vector<float> key_times(const tinygltf::Model& m) { return floats(m, m.animations.at(0).samplers.at(0).input); }

inline Eigen::Vector3d vec3(const std::vector<float>& v, size_t key) {
  return {v.at(3 * key), v.at(3 * key + 1), v.at(3 * key + 2)};
}
inline Eigen::Quaterniond quat(const std::vector<float>& v, size_t key) {  // stored x, y, z, w
  return {v.at(4 * key + 3), v.at(4 * key), v.at(4 * key + 1), v.at(4 * key + 2)};
}

// exit_code 0: no error, 1: errors, 2: the validator could not run; output: its JSON line (counts,
// then the first errors and warnings).
using Validation = test_command::CommandResult;

inline Validation validate(const std::filesystem::path& glb) {
  return test_command::run_command(std::string("\"") + SEATSIM_NODE + "\" \"" + SEATSIM_GLTF_VALIDATOR + "\" \"" +
                                   glb.string() + "\" 2>&1");
}

}  // namespace gltf_checks
