#include "render/gltf_builder.h"

#include <algorithm>
#include <cstring>
#include <set>
#include <sstream>
#include <stdexcept>

namespace render {

namespace {

int accessor_type(int components) {
  switch (components) {
    case 1: return TINYGLTF_TYPE_SCALAR;
    case 3: return TINYGLTF_TYPE_VEC3;
    case 4: return TINYGLTF_TYPE_VEC4;
    default: throw std::invalid_argument("GltfBuilder: " + std::to_string(components) + " components");
  }
}

}  // namespace

GltfBuilder::GltfBuilder() {
  model_.asset.version = "2.0";
  model_.asset.generator = "seatsim";
  model_.buffers.emplace_back();
  model_.scenes.emplace_back();
  model_.defaultScene = 0;
}

int GltfBuilder::add_view(const void* data, size_t bytes, int target) {
  std::vector<unsigned char>& buffer = model_.buffers[0].data;
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = buffer.size();  // every element is 4 bytes: views stay 4-byte aligned
  view.byteLength = bytes;
  view.target = target;
  buffer.resize(buffer.size() + bytes);
  std::memcpy(buffer.data() + view.byteOffset, data, bytes);
  model_.bufferViews.push_back(view);
  return static_cast<int>(model_.bufferViews.size() - 1);
}

int GltfBuilder::add_floats(const std::vector<float>& values, int components, bool vertex_data) {
  if (values.empty() || values.size() % components != 0)
    throw std::invalid_argument("GltfBuilder: a float array of " + std::to_string(values.size()) + " values");
  tinygltf::Accessor a;
  a.bufferView = add_view(values.data(), values.size() * sizeof(float), vertex_data ? TINYGLTF_TARGET_ARRAY_BUFFER : 0);
  a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  a.type = accessor_type(components);
  a.count = values.size() / components;
  a.minValues.assign(values.begin(), values.begin() + components);
  a.maxValues = a.minValues;
  for (size_t i = components; i < values.size(); ++i) {
    double& lo = a.minValues[i % components];
    double& hi = a.maxValues[i % components];
    lo = std::min<double>(lo, values[i]);
    hi = std::max<double>(hi, values[i]);
  }
  model_.accessors.push_back(a);
  return static_cast<int>(model_.accessors.size() - 1);
}

int GltfBuilder::add_indices(const std::vector<uint32_t>& indices) {
  tinygltf::Accessor a;
  a.bufferView = add_view(indices.data(), indices.size() * sizeof(uint32_t), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  a.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
  a.type = TINYGLTF_TYPE_SCALAR;
  a.count = indices.size();
  model_.accessors.push_back(a);
  return static_cast<int>(model_.accessors.size() - 1);
}

int GltfBuilder::add_material(const std::string& name, Rgba colour) {
  tinygltf::Material m;
  m.name = name;
  m.pbrMetallicRoughness.baseColorFactor = {colour.r / 255.0, colour.g / 255.0, colour.b / 255.0, colour.a / 255.0};
  m.pbrMetallicRoughness.metallicFactor = 0.0;  // painted and plastic parts, not metal
  m.pbrMetallicRoughness.roughnessFactor = 0.8;
  m.alphaMode = colour.a < 255 ? "BLEND" : "OPAQUE";
  m.doubleSided = true;  // surfaces and belts are seen from both sides
  model_.materials.push_back(m);
  return static_cast<int>(model_.materials.size() - 1);
}

tinygltf::Primitive GltfBuilder::triangles(const TriangleBatch& batch, int material) {
  std::vector<float> positions, normals;
  for (const Vertex& v : batch.vertices) {
    positions.insert(positions.end(), v.p, v.p + 3);
    normals.insert(normals.end(), v.n, v.n + 3);
  }
  tinygltf::Primitive p;
  p.attributes["POSITION"] = add_floats(positions, 3, true);
  p.attributes["NORMAL"] = add_floats(normals, 3, true);
  p.indices = add_indices(batch.indices);
  p.material = material;
  p.mode = TINYGLTF_MODE_TRIANGLES;
  return p;
}

int GltfBuilder::add_mesh(const std::string& name, std::vector<tinygltf::Primitive> primitives, std::vector<double> weights) {
  tinygltf::Mesh m;
  m.name = name;
  m.primitives = std::move(primitives);
  m.weights = std::move(weights);
  model_.meshes.push_back(m);
  return static_cast<int>(model_.meshes.size() - 1);
}

int GltfBuilder::add_node(tinygltf::Node node, int parent) {
  const int index = static_cast<int>(model_.nodes.size());
  model_.nodes.push_back(std::move(node));
  if (parent < 0)
    model_.scenes[0].nodes.push_back(index);
  else
    model_.nodes.at(parent).children.push_back(index);
  return index;
}

void GltfBuilder::animate(int node, const std::string& path, int input, int output) {
  if (model_.animations.empty()) {
    model_.animations.emplace_back();
    model_.animations[0].name = "motion";
  }
  tinygltf::Animation& a = model_.animations[0];
  tinygltf::AnimationSampler s;
  s.input = input;
  s.output = output;
  s.interpolation = "LINEAR";
  a.samplers.push_back(s);
  tinygltf::AnimationChannel c;
  c.sampler = static_cast<int>(a.samplers.size() - 1);
  c.target_node = node;
  c.target_path = path;
  a.channels.push_back(c);
}

size_t GltfBuilder::animated_nodes() const {
  std::set<int> nodes;
  for (const tinygltf::Animation& a : model_.animations)
    for (const tinygltf::AnimationChannel& c : a.channels) nodes.insert(c.target_node);
  return nodes.size();
}

std::string GltfBuilder::glb() {
  std::ostringstream out;
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&model_, out, false, true))
    throw std::runtime_error("GltfBuilder: tinygltf could not write the glb");
  return out.str();
}

}  // namespace render
