#pragma once
/// @file
/// The articulated 3D scene of thesis ch. 6.3: a node hierarchy with triangle meshes, materials, cameras and
/// lights; articulations (animated nodes, bone chains, URDF joints), each moved by one parameter p ∈ [0, 1]
/// (0 closed, 1 fully open); and the semantic parts the coverage planners need (regions of interest R, camera
/// surfaces C, the floor, object ids). Coordinates are metres in the file's own frame (Collada's up_axis is not
/// applied: the thesis's scenes are z-up).

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "hnav/scene/texture.hpp"

namespace hnav::scene {

/// A surface colour (linear RGB in [0, 1]), optionally modulated by a texture: colour = diffuse × texel.
struct Material {
  std::string name;
  Eigen::Vector3f diffuse{0.8f, 0.8f, 0.8f};
  int texture = -1;  ///< index into Scene::textures, -1 = untextured (meshes without texture coordinates ignore it)
};

/// A bone of a skinned mesh: vertices follow node `node` with the given weights.
struct Bone {
  int node = -1;                                          ///< the bone's node
  Eigen::Matrix4d offset = Eigen::Matrix4d::Identity();   ///< mesh space → bone space in the bind pose
  std::vector<std::pair<std::uint32_t, float>> weights;   ///< (vertex index, weight)
};

/// A triangle mesh in the space of the node(s) that instance it.
struct Mesh {
  std::string name;
  std::vector<Eigen::Vector3f> positions;              ///< metres
  std::vector<Eigen::Vector3f> normals;                ///< unit, one per position
  std::vector<std::array<std::uint32_t, 3>> triangles; ///< indices into positions
  int material = -1;                                   ///< index into Scene::materials, -1 = default grey
  std::vector<Bone> bones;                             ///< empty for rigid meshes
  std::vector<Eigen::Vector2f> uvs;                    ///< texture coordinates, one per position, or empty
};

/// A node of the hierarchy.
struct Node {
  std::string name;
  int parent = -1;                                       ///< -1 for the root
  std::vector<int> children;
  Eigen::Affine3d local = Eigen::Affine3d::Identity();   ///< parent ← node (static pose)
  std::vector<int> meshes;                               ///< indices into Scene::meshes
  std::uint32_t object_id = 0;                           ///< 1-based id of a node with meshes, 0 otherwise
};

/// A pinhole camera attached to a node (Assimp's convention: position, look-at and up in the node's frame).
struct Camera {
  std::string name;
  int node = -1;
  double horizontal_fov = 0.857;  ///< full horizontal field of view, radians
  double aspect = 4.0 / 3.0;      ///< width / height
  double near = 0.01;             ///< metres
  double far = 100.0;             ///< metres
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d look_at{0.0, 0.0, -1.0};
  Eigen::Vector3d up{0.0, 1.0, 0.0};
};

/// A light attached to a node (kept for completeness; renders use a head light).
struct Light {
  std::string name;
  int node = -1;
  std::string type;  ///< "point", "directional", "spot", "ambient", "area"
  Eigen::Vector3f colour{1.0f, 1.0f, 1.0f};
};

/// Keyframes of one node over time (seconds); missing kinds keep the node's static component.
struct KeyframeChannel {
  int node = -1;
  std::vector<std::pair<double, Eigen::Vector3d>> positions;
  std::vector<std::pair<double, Eigen::Quaterniond>> rotations;
  std::vector<std::pair<double, Eigen::Vector3d>> scalings;
};

/// How an articulation moves its node(s).
enum class ArticulationType { kNodeAnimation, kBoneAnimation, kRevolute, kPrismatic, kContinuous };

/// "node-animation", "bone-animation", "revolute", "prismatic", "continuous".
std::string articulationTypeName(ArticulationType type);

/// One articulated object a: p ∈ [0, 1] maps linearly onto [lower, upper] — the animation's time range in
/// seconds, or the joint's range in radians (revolute, continuous) or metres (prismatic).
struct Articulation {
  std::string name;
  ArticulationType type = ArticulationType::kNodeAnimation;
  double lower = 0.0;
  double upper = 1.0;
  std::vector<KeyframeChannel> channels;                  ///< animations: the animated nodes
  int node = -1;                                          ///< joints: the child link's node
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();        ///< joints: unit axis in the joint frame
  Eigen::Affine3d origin = Eigen::Affine3d::Identity();   ///< joints: parent link ← joint frame

  /// The animation time or joint value at p (clamped to [0, 1]).
  double valueAt(double p) const;
};

/// The semantic parts (ch. 6.3) as node indices: regions of interest R, camera surfaces C, the floor.
struct SemanticParts {
  std::vector<int> regions_of_interest;
  std::vector<int> camera_surfaces;
  std::vector<int> floor;
};

/// Node-name rules for SemanticParts (case-insensitive; a node matches when its name starts with a prefix).
struct SemanticRules {
  std::vector<std::string> region_prefixes{"target", "roi"};
  std::vector<std::string> camera_surface_prefixes{"floorprojection", "camerasurface"};
  std::vector<std::string> floor_names{"floor"};  ///< exact names (after lower-casing)
};

/// A loaded or generated scene.
struct Scene {
  std::string source;  ///< file it came from ("" when generated)
  std::vector<Node> nodes;  ///< nodes[0] is the root; parents come before children
  std::vector<Mesh> meshes;
  std::vector<Material> materials;
  std::vector<Texture> textures;             ///< images the materials name
  std::vector<std::string> texture_notes;    ///< textures a file names but that could not be used, and why
  std::vector<Camera> cameras;
  std::vector<Light> lights;
  std::vector<Articulation> articulations;
  SemanticParts semantic;

  /// Index of the node / camera / articulation with that name, -1 when absent.
  int findNode(const std::string& name) const;
  int findCamera(const std::string& name) const;
  int findArticulation(const std::string& name) const;
  /// Assigns object ids (1-based, nodes with meshes in order) and the semantic parts by the rules.
  void classify(const SemanticRules& rules = {});
  /// Checks indices (parents, meshes, triangles, bones, cameras, channels); throws InputError naming `source`.
  void validate() const;
  /// Nodes, meshes, cameras, bounding box (at p = 0 everywhere) and articulations {name, type, range}.
  nlohmann::json infoJson() const;
};

}  // namespace hnav::scene
