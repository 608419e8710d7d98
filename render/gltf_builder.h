#pragma once
// A glTF 2 binary assembled in memory and written by tinygltf: one buffer holding every array
// (an accessor in a buffer view of its own), materials, meshes, a node tree and one animation.
// Values are stored as given, as floats: what a caller puts in a node's static pose and in its
// first key is the same number in the file (no matrix is decomposed on the way).
#include <tiny_gltf.h>

#include <cstdint>
#include <string>
#include <vector>

#include "render/draw_list.h"

namespace render {

class GltfBuilder {
 public:
  GltfBuilder();

  // Float arrays of `components` (1, 3 or 4) per element, with per-component bounds (the spec
  // requires them for positions and animation inputs; they are written for every float array).
  // `vertex_data`: a vertex attribute (the buffer view's target is ARRAY_BUFFER).
  int add_floats(const std::vector<float>& values, int components, bool vertex_data);
  int add_indices(const std::vector<uint32_t>& indices);

  // An opaque (alpha 255) or blended material of the colour, lit from both sides.
  int add_material(const std::string& name, Rgba colour);
  // A triangle primitive of the batch's positions and normals (its vertex colours are not kept:
  // the material colours the primitive).
  tinygltf::Primitive triangles(const TriangleBatch& batch, int material);
  int add_mesh(const std::string& name, std::vector<tinygltf::Primitive> primitives,
               std::vector<double> weights = {});

  // A node, a child of `parent` (-1: a root of the scene).
  int add_node(tinygltf::Node node, int parent);
  // A LINEAR sampler of `output` over the key times `input`, driving `path` ("translation",
  // "rotation", "scale", "weights") of `node`.
  void animate(int node, const std::string& path, int input, int output);
  size_t animated_nodes() const;

  // The .glb bytes. Throws std::runtime_error when tinygltf fails.
  std::string glb();

 private:
  int add_view(const void* data, size_t bytes, int target);
  tinygltf::Model model_;
};

}  // namespace render
