#pragma once
/// @file
/// A scene at one articulation state: node poses and world-space triangles (rigid meshes transformed, skinned
/// meshes deformed on the CPU), the input of both the GL renderer and the ray caster.

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "hnav/scene/scene.hpp"

namespace hnav::scene {

/// The position p ∈ [0, 1] of every articulation, indexed like Scene::articulations (default 0: closed).
struct ArticulationState {
  std::vector<double> p;

  /// All articulations of `scene` at `value`.
  static ArticulationState uniform(const Scene& scene, double value = 0.0);
  /// Sets articulation `name` to p; throws InputError naming `source` when the name is unknown or p ∉ [0, 1].
  void set(const Scene& scene, const std::string& name, double value, const std::string& source = "--articulate");
  /// Parses "NAME=P" and sets it.
  void parseAndSet(const Scene& scene, const std::string& assignment);
};

/// World-space triangles of a posed scene with per-vertex normals, colours, object ids and texture coordinates;
/// a surface's colour is colours × sampleTexture(textures[texture_id], uv) where the vertex has a texture.
struct PosedGeometry {
  std::vector<Eigen::Vector3f> positions;               ///< world, metres
  std::vector<Eigen::Vector3f> normals;                 ///< world, unit
  std::vector<Eigen::Vector3f> colours;                 ///< diffuse colour of the vertex's material
  std::vector<std::uint32_t> object_ids;                ///< object id of the vertex's node
  std::vector<Eigen::Vector2f> uvs;                     ///< the mesh's texture coordinates (kept without a texture: ch. 6 texel grids), (0, 0) without
  std::vector<std::int32_t> texture_ids;                ///< index into `textures` of the vertex's material, -1 = none
  std::vector<Texture> textures;                        ///< the scene's textures
  std::vector<std::array<std::uint32_t, 3>> triangles;  ///< indices into the arrays above

  /// Axis-aligned bounds (min, max); both zero when empty.
  std::pair<Eigen::Vector3d, Eigen::Vector3d> bounds() const;
};

/// The node's local transform at time t (seconds): linear interpolation of positions and scalings, slerp of
/// rotations, clamped at the ends; kinds without keys keep `rest`'s component.
Eigen::Affine3d evaluateChannel(const KeyframeChannel& channel, double t, const Eigen::Affine3d& rest);

/// World ← node transform of every node at `state` (throws InputError when the state's size is wrong).
std::vector<Eigen::Affine3d> nodeWorldTransforms(const Scene& scene, const ArticulationState& state);

/// The scene's triangles in world coordinates at `state`.
PosedGeometry poseScene(const Scene& scene, const ArticulationState& state);

}  // namespace hnav::scene
