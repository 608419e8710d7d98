#include "render/gltf_export.h"

#include <cctype>
#include <map>
#include <stdexcept>

#include "render/gltf_builder.h"
#include "render/gltf_tracks.h"
#include "render/palette.h"
#include "sim/core/atomic_file.h"

namespace render {

namespace {

// glTF is Y-up with the asset's front along +Z and its left along +X; W is Z-up with x forward
// (the sled's travel) and y to the occupant's left. The root turns W's x, y, z onto glTF's z, x,
// y: −120° about (1, 1, 1), a quaternion (x, y, z, w) whose components are exact in float.
const std::vector<double> kWToGltf = {-0.5, -0.5, -0.5, 0.5};

constexpr int kSphereStacks = 12, kSphereSlices = 24;

// Node names three.js keeps as they are (its PropertyBinding strips [ ] . : / from them) and
// Blender too: ASCII letters, digits, '_' and '-', unique in the file.
class NodeNames {
 public:
  std::string unique(const std::string& wanted) {
    std::string name;
    for (const char c : wanted) name += std::isalnum(static_cast<unsigned char>(c)) || c == '-' ? c : '_';
    if (const int n = used_[name]++; n > 0) name += "_" + std::to_string(n + 1);
    return name;
  }

 private:
  std::map<std::string, int> used_;
};

struct Export {
  const sim::Recording& rec;
  std::vector<size_t> keys;
  GltfBuilder gltf;
  NodeNames names;
  int times = -1;  // the key times' accessor
  size_t nodes = 0;
};

int add_group(Export& x, const std::string& name, int parent) {
  tinygltf::Node node;
  node.name = x.names.unique(name);
  ++x.nodes;
  return x.gltf.add_node(node, parent);
}

// A node showing `mesh` along a pose track: its static pose is the first key's.
void add_posed_node(Export& x, const std::string& name, int mesh, int parent, const std::vector<Pose>& track,
                    bool scaled) {
  const PoseKeys k = pose_keys(track);
  tinygltf::Node node;
  node.name = x.names.unique(name);
  node.mesh = mesh;
  node.translation.assign(k.t.begin(), k.t.begin() + 3);
  node.rotation.assign(k.r.begin(), k.r.begin() + 4);
  if (scaled) node.scale.assign(k.s.begin(), k.s.begin() + 3);
  const int index = x.gltf.add_node(node, parent);
  ++x.nodes;
  if (x.keys.size() < 2) return;
  x.gltf.animate(index, "translation", x.times, x.gltf.add_floats(k.t, 3, false));
  x.gltf.animate(index, "rotation", x.times, x.gltf.add_floats(k.r, 4, false));
  if (scaled) x.gltf.animate(index, "scale", x.times, x.gltf.add_floats(k.s, 3, false));
}

template <class Part, class PoseOf>
std::vector<Pose> pose_track(const Export& x, std::vector<Part> sim::Snapshot::*parts, size_t i, PoseOf pose_of) {
  std::vector<Pose> poses;
  for (const Part* p : part_track(x.rec, x.keys, parts, i)) poses.push_back(pose_of(*p));
  return poses;
}

std::string occupant_name(const sim::Recording& rec, int occupant) {
  if (occupant >= 0 && occupant < static_cast<int>(rec.scene.occupants.size()) && !rec.scene.occupants[occupant].name.empty())
    return rec.scene.occupants[occupant].name;
  return "occupant" + std::to_string(occupant);
}

// Ellipsoids under a node per occupant, a unit sphere mesh per body region in use.
void add_ellipsoids(Export& x, int root) {
  const std::vector<sim::SnapEllipsoid>& first = x.rec.snapshots[x.keys.front()].ellipsoids;
  std::map<int, int> group_of_occupant, mesh_of_region;
  for (const sim::SnapEllipsoid& e : first)
    if (!group_of_occupant.count(e.occupant)) group_of_occupant[e.occupant] = -1;
  for (auto& [occupant, group] : group_of_occupant) group = add_group(x, occupant_name(x.rec, occupant), root);
  for (size_t i = 0; i < first.size(); ++i) {
    const sim::SnapEllipsoid& e = first[i];
    auto [m, added] = mesh_of_region.try_emplace(static_cast<int>(e.region), -1);
    if (added) {
      TriangleBatch sphere;
      add_ellipsoid(sphere, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity(), Eigen::Vector3d::Ones(),
                    region_colour(e.region), kSphereStacks, kSphereSlices);
      const std::string region = region_name(e.region);
      m->second = x.gltf.add_mesh("ellipsoid_" + region,
                                  {x.gltf.triangles(sphere, x.gltf.add_material(region, region_colour(e.region)))});
    }
    add_posed_node(x, occupant_name(x.rec, e.occupant) + "_" + e.body + "_" + e.name, m->second,
                   group_of_occupant.at(e.occupant), pose_track(x, &sim::Snapshot::ellipsoids, i, ellipsoid_pose), true);
  }
}

// A node per gas bag: a translucent unit sphere growing and moving with the bag.
void add_airbags(Export& x, int root) {
  const std::vector<sim::SnapAirbag>& first = x.rec.snapshots[x.keys.front()].airbags;
  if (first.empty()) return;
  const int group = add_group(x, "airbags", root);
  TriangleBatch sphere;
  add_ellipsoid(sphere, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity(), Eigen::Vector3d::Ones(), kAirbagColour,
                kSphereStacks, kSphereSlices);
  const int mesh = x.gltf.add_mesh("airbag", {x.gltf.triangles(sphere, x.gltf.add_material("airbag", kAirbagColour))});
  for (size_t i = 0; i < first.size(); ++i)
    add_posed_node(x, "airbag_" + first[i].name, mesh, group, pose_track(x, &sim::Snapshot::airbags, i, airbag_pose), true);
}

// A node per contact surface: its quad in the quad's own frame, moving as the quad does.
void add_surfaces(Export& x, int root) {
  const std::vector<sim::SnapSurface>& first = x.rec.snapshots[x.keys.front()].surfaces;
  if (first.empty()) return;
  const int group = add_group(x, "surfaces", root);
  for (size_t i = 0; i < first.size(); ++i) {
    const sim::SnapSurface& s = first[i];
    const std::vector<Pose> track = pose_track(x, &sim::Snapshot::surfaces, i, surface_pose);
    const Eigen::Quaterniond to_quad = track.front().q.conjugate();
    Eigen::Vector3d corners[4];
    for (int c = 0; c < 4; ++c) corners[c] = to_quad * (s.corners_W[c] - track.front().t);
    TriangleBatch quad;
    const Rgba colour = surface_colour(s.kind, 0.0);
    add_quad(quad, corners, colour);
    const int mesh = x.gltf.add_mesh("surface_" + s.name, {x.gltf.triangles(quad, x.gltf.add_material(s.name, colour))});
    add_posed_node(x, "surface_" + s.name, mesh, group, track, false);
  }
}

// A node per placed mesh (contact meshes: a seat in front, a bulkhead), a glTF mesh per SceneMesh.
void add_meshes(Export& x, int root) {
  const std::vector<sim::SnapMesh>& first = x.rec.snapshots[x.keys.front()].meshes;
  const std::vector<sim::SceneMesh>& scene = x.rec.scene.meshes;
  std::map<int, int> gltf_mesh;
  int group = -1;
  for (size_t i = 0; i < first.size(); ++i) {
    const int m = first[i].mesh;
    if (m < 0 || m >= static_cast<int>(scene.size()) || scene[m].triangles.empty()) continue;
    if (group < 0) group = add_group(x, "meshes", root);
    auto [g, added] = gltf_mesh.try_emplace(m, -1);
    if (added) {
      TriangleBatch batch;
      add_mesh(batch, scene[m].vertices, scene[m].triangles, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(),
               mesh_colour());
      const int material = x.gltf.add_material(scene[m].name, mesh_colour());
      g->second = x.gltf.add_mesh("mesh_" + scene[m].name, {x.gltf.triangles(batch, material)});
    }
    add_posed_node(x, "mesh_" + scene[m].name, g->second, group, pose_track(x, &sim::Snapshot::meshes, i, mesh_pose), false);
  }
}

// Polylines as one node of lines whose vertices follow them.
void add_lines(Export& x, const std::string& name, const KeyedPolylines& polylines, Rgba colour, int root) {
  if (polylines.front().empty()) return;
  const LineKeys k = line_keys(polylines);
  tinygltf::Primitive lines;
  lines.attributes["POSITION"] = x.gltf.add_floats(k.base, 3, true);
  lines.indices = x.gltf.add_indices(k.indices);
  lines.material = x.gltf.add_material(name, colour);
  lines.mode = TINYGLTF_MODE_LINE;
  for (const std::vector<float>& target : k.targets)
    lines.targets.push_back({{"POSITION", x.gltf.add_floats(target, 3, true)}});
  tinygltf::Node node;
  node.name = x.names.unique(name);
  node.mesh = x.gltf.add_mesh(name, {lines}, std::vector<double>(k.targets.size(), 0.0));  // the first key's shape
  const int index = x.gltf.add_node(node, root);
  ++x.nodes;
  if (!k.targets.empty()) x.gltf.animate(index, "weights", x.times, x.gltf.add_floats(morph_weights(x.keys.size()), 1, false));
}

// The points of every part's `points` at every key, for the parts of the first key with two or more.
template <class Part>
KeyedPolylines polylines(const Export& x, std::vector<Part> sim::Snapshot::*parts, std::vector<Eigen::Vector3d> Part::*points) {
  KeyedPolylines out(x.keys.size());
  const std::vector<Part>& first = x.rec.snapshots[x.keys.front()].*parts;
  for (size_t i = 0; i < first.size(); ++i) {
    if ((first[i].*points).size() < 2) continue;
    const std::vector<const Part*> track = part_track(x.rec, x.keys, parts, i);
    for (size_t k = 0; k < track.size(); ++k) out[k].push_back(track[k]->*points);
  }
  return out;
}

}  // namespace

GltfSummary write_gltf_animation(const sim::Recording& rec, const std::filesystem::path& path) {
  if (rec.snapshots.empty()) throw std::runtime_error("write_gltf_animation: the recording has no snapshots");
  Export x{rec, key_frames(rec), {}, {}, -1, 0};
  std::vector<float> times;
  for (const size_t k : x.keys) times.push_back(static_cast<float>(rec.snapshots[k].time * rec.scene.animation_time_scale));
  if (x.keys.size() > 1) x.times = x.gltf.add_floats(times, 1, false);

  tinygltf::Node root;
  root.name = x.names.unique("seatsim");
  root.rotation = kWToGltf;
  const int r = x.gltf.add_node(root, -1);
  ++x.nodes;
  add_ellipsoids(x, r);
  add_surfaces(x, r);
  add_airbags(x, r);
  add_meshes(x, r);
  add_lines(x, "seat_beams", polylines(x, &sim::Snapshot::beams, &sim::SnapBeam::centerline_W), kUnratedBeamColour, r);
  add_lines(x, "belts", polylines(x, &sim::Snapshot::belts, &sim::SnapBelt::path_W), colour_map(0.0), r);
  if (x.nodes == 1) throw std::runtime_error("write_gltf_animation: the first snapshot has nothing to export");

  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  sim::write_file_atomic(path, x.gltf.glb());
  return {x.nodes, x.gltf.animated_nodes(), x.keys.size(), times.back()};
}

}  // namespace render
