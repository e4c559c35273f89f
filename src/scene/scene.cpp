// Scene bookkeeping: names, semantic classification, validation, the `scene info` summary.

#include "hnav/scene/scene.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "hnav/core/error.hpp"
#include "hnav/scene/pose.hpp"

namespace hnav::scene {
namespace {

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

bool startsWithAny(const std::string& name, const std::vector<std::string>& prefixes) {
  for (const auto& prefix : prefixes) {
    if (name.rfind(lower(prefix), 0) == 0) return true;
  }
  return false;
}

template <typename T>
int findByName(const std::vector<T>& items, const std::string& name) {
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (items[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

nlohmann::json names(const Scene& scene, const std::vector<int>& nodes) {
  nlohmann::json list = nlohmann::json::array();
  for (int n : nodes) list.push_back(scene.nodes[static_cast<std::size_t>(n)].name);
  return list;
}

}  // namespace

std::string articulationTypeName(ArticulationType type) {
  switch (type) {
    case ArticulationType::kNodeAnimation: return "node-animation";
    case ArticulationType::kBoneAnimation: return "bone-animation";
    case ArticulationType::kRevolute: return "revolute";
    case ArticulationType::kPrismatic: return "prismatic";
    case ArticulationType::kContinuous: return "continuous";
  }
  return "unknown";
}

double Articulation::valueAt(double p) const { return lower + std::clamp(p, 0.0, 1.0) * (upper - lower); }

int Scene::findNode(const std::string& name) const { return findByName(nodes, name); }
int Scene::findCamera(const std::string& name) const { return findByName(cameras, name); }
int Scene::findArticulation(const std::string& name) const { return findByName(articulations, name); }

void Scene::classify(const SemanticRules& rules) {
  semantic = SemanticParts{};
  std::uint32_t next_id = 1;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    Node& node = nodes[i];
    node.object_id = node.meshes.empty() ? 0 : next_id++;
    if (node.meshes.empty()) continue;
    const std::string name = lower(node.name);
    const int index = static_cast<int>(i);
    if (startsWithAny(name, rules.camera_surface_prefixes)) {
      semantic.camera_surfaces.push_back(index);
    } else if (startsWithAny(name, rules.region_prefixes)) {
      semantic.regions_of_interest.push_back(index);
    } else if (std::find(rules.floor_names.begin(), rules.floor_names.end(), name) != rules.floor_names.end()) {
      semantic.floor.push_back(index);
    }
  }
}

void Scene::validate() const {
  const auto fail = [&](const std::string& what) { throw InputError(source.empty() ? "scene" : source, what); };
  const auto node_count = static_cast<int>(nodes.size());
  if (nodes.empty()) fail("no nodes");
  for (int i = 0; i < node_count; ++i) {
    const Node& node = nodes[static_cast<std::size_t>(i)];
    if ((i == 0) != (node.parent < 0) || node.parent >= i) fail("node '" + node.name + "' has a bad parent");
    for (int m : node.meshes) {
      if (m < 0 || m >= static_cast<int>(meshes.size())) fail("node '" + node.name + "' names a missing mesh");
    }
    if (!node.local.matrix().allFinite()) fail("node '" + node.name + "' has a non-finite transform");
  }
  std::size_t triangles = 0;
  for (const Mesh& mesh : meshes) {
    const auto n = static_cast<std::uint32_t>(mesh.positions.size());
    if (mesh.normals.size() != mesh.positions.size()) fail("mesh '" + mesh.name + "' lacks normals");
    for (const auto& t : mesh.triangles) {
      if (t[0] >= n || t[1] >= n || t[2] >= n) fail("mesh '" + mesh.name + "' has a vertex index out of range");
    }
    for (const auto& p : mesh.positions) {
      if (!p.allFinite()) fail("mesh '" + mesh.name + "' has a non-finite vertex");
    }
    if (mesh.material >= static_cast<int>(materials.size())) fail("mesh '" + mesh.name + "' names a missing material");
    if (!mesh.uvs.empty() && mesh.uvs.size() != mesh.positions.size()) {
      fail("mesh '" + mesh.name + "' has texture coordinates for only some vertices");
    }
    for (const auto& uv : mesh.uvs) {
      if (!uv.allFinite()) fail("mesh '" + mesh.name + "' has a non-finite texture coordinate");
    }
    for (const Bone& bone : mesh.bones) {
      if (bone.node < 0 || bone.node >= node_count) fail("mesh '" + mesh.name + "' has a bone without a node");
      for (const auto& [v, w] : bone.weights) {
        if (v >= n || !std::isfinite(w)) fail("mesh '" + mesh.name + "' has a bone weight out of range");
      }
    }
    triangles += mesh.triangles.size();
  }
  if (triangles == 0) fail("contains no triangles");
  for (const Material& material : materials) {
    if (material.texture >= static_cast<int>(textures.size())) fail("material '" + material.name + "' names a missing texture");
  }
  for (const Texture& texture : textures) {
    if (!texture.isValid()) fail("texture '" + texture.name + "' has a bad size");
  }
  for (const Camera& camera : cameras) {
    if (camera.node < 0 || camera.node >= node_count) fail("camera '" + camera.name + "' has no node");
    if (!(camera.horizontal_fov > 0.0 && camera.horizontal_fov < M_PI) || !(camera.aspect > 0.0)) {
      fail("camera '" + camera.name + "' has a bad field of view or aspect ratio");
    }
  }
  for (const Articulation& a : articulations) {
    if (!(std::isfinite(a.lower) && std::isfinite(a.upper))) fail("articulation '" + a.name + "' has a bad range");
    for (const auto& channel : a.channels) {
      if (channel.node < 0 || channel.node >= node_count) fail("articulation '" + a.name + "' animates no node");
    }
    const bool joint = a.type == ArticulationType::kRevolute || a.type == ArticulationType::kPrismatic ||
                       a.type == ArticulationType::kContinuous;
    if (joint && (a.node <= 0 || a.node >= node_count)) fail("joint '" + a.name + "' moves no node");
  }
}

nlohmann::json Scene::infoJson() const {
  std::size_t vertices = 0;
  std::size_t triangles = 0;
  std::size_t bones = 0;
  for (const Mesh& mesh : meshes) {
    vertices += mesh.positions.size();
    triangles += mesh.triangles.size();
    bones += mesh.bones.size();
  }
  const auto [lo, hi] = poseScene(*this, ArticulationState::uniform(*this, 0.0)).bounds();
  nlohmann::json node_list = nlohmann::json::array();
  for (const Node& node : nodes) {
    nlohmann::json entry{{"name", node.name}, {"parent", node.parent < 0 ? "" : nodes[static_cast<std::size_t>(node.parent)].name},
                         {"meshes", node.meshes.size()}};
    if (node.object_id != 0) entry["object_id"] = node.object_id;
    node_list.push_back(entry);
  }
  nlohmann::json camera_list = nlohmann::json::array();
  for (const Camera& camera : cameras) {
    camera_list.push_back({{"name", camera.name},
                           {"horizontal_fov_deg", camera.horizontal_fov * 180.0 / M_PI},
                           {"aspect", camera.aspect}});
  }
  nlohmann::json articulation_list = nlohmann::json::array();
  for (const Articulation& a : articulations) {
    nlohmann::json moved = nlohmann::json::array();
    for (const auto& channel : a.channels) moved.push_back(nodes[static_cast<std::size_t>(channel.node)].name);
    if (a.node >= 0) moved.push_back(nodes[static_cast<std::size_t>(a.node)].name);
    articulation_list.push_back(
        {{"name", a.name}, {"type", articulationTypeName(a.type)}, {"range", {a.lower, a.upper}}, {"nodes", moved}});
  }
  nlohmann::json light_list = nlohmann::json::array();
  for (const Light& light : lights) light_list.push_back({{"name", light.name}, {"type", light.type}});
  nlohmann::json material_list = nlohmann::json::array();
  for (const Material& material : materials) material_list.push_back(material.name);
  nlohmann::json texture_list = nlohmann::json::array();
  for (const Texture& texture : textures) {
    texture_list.push_back({{"name", texture.name}, {"width", texture.width}, {"height", texture.height}});
  }
  std::size_t textured_meshes = 0;
  for (const Mesh& mesh : meshes) {
    if (!mesh.uvs.empty()) ++textured_meshes;
  }
  return {{"source", source},
          {"nodes", node_list},
          {"meshes", meshes.size()},
          {"vertices", vertices},
          {"triangles", triangles},
          {"bones", bones},
          {"meshes_with_texture_coordinates", textured_meshes},
          {"textures", texture_list},
          {"texture_notes", texture_notes},
          {"materials", material_list},
          {"cameras", camera_list},
          {"lights", light_list},
          {"bounding_box", {{"min", {lo.x(), lo.y(), lo.z()}}, {"max", {hi.x(), hi.y(), hi.z()}}}},
          {"articulations", articulation_list},
          {"semantic",
           {{"regions_of_interest", names(*this, semantic.regions_of_interest)},
            {"camera_surfaces", names(*this, semantic.camera_surfaces)},
            {"floor", names(*this, semantic.floor)}}}};
}

}  // namespace hnav::scene
