#pragma once
/// @file
/// Making the planner's voxel map (ch. 5.6.1): a mesh scene voxelised by sampling its surfaces, or an OctoMap
/// (`.bt`, `.ot`) read as stored; the region of interest chosen by node names, a box or a material, the floor
/// filtered out of it; free space = the voxels reachable from the room's interior (a flood fill from the robot's
/// start). Also the 2D floor map under the robot (obstacles between the floor and the robot's height) and writing
/// the map back as an OctoMap.

#include "hnav/core/occupancy_grid.hpp"
#include "hnav/coverage/voxel_map.hpp"
#include "hnav/scene/pose.hpp"
#include "hnav/scene/scene.hpp"

#include <Eigen/Geometry>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace hnav::coverage {

/// Which occupied voxels the camera must see. Empty rules mean the scene's own regions of interest (nodes named
/// target* / roi*). Node names include the nodes below them; the floor never belongs to the ROI.
struct RoiSelection {
  std::vector<std::string> nodes;      ///< exact node names
  std::vector<std::string> materials;  ///< exact material names
  std::vector<Eigen::AlignedBox3d> boxes;  ///< world boxes (m, after the up-axis turn); every occupied voxel inside
  bool empty() const { return nodes.empty() && materials.empty() && boxes.empty(); }
  /// Parses one `--roi` value: "node:NAME", "material:NAME" or "box:x0,y0,z0,x1,y1,z1"; throws InputError("--roi").
  void add(const std::string& rule);
};

/// How the voxel map is made.
struct SceneMapOptions {
  double resolution = 0.05;  ///< voxel edge (m), as the thesis's 5 cm maps
  /// Which file axis points up: "z" (as stored), "y", "x", or "-z"/"-y"/"-x"; the map is turned so it is z-up.
  std::string up_axis = "z";
  double headroom = 0.3;      ///< free layers added above the scene's top (m), so rays can pass over objects
  double robot_height = 0.6;  ///< obstacles of the 2D floor map lie between the floor layer and this height (m)
  bool isValid(std::string* why = nullptr) const;
};

/// The planner's world: the voxel map and the 2D floor map beneath it, with the start the free space grew from.
struct SceneMap {
  VoxelMap voxels;
  /// Cells: occupied where an occupied voxel lies above the floor layer and below robot_height, free where the
  /// floor is known, unknown where no floor voxel was seen (outside the scene).
  OccupancyGrid floor;
  Eigen::Vector2d start = Eigen::Vector2d::Zero();  ///< robot start (m): given, or the free cell farthest from obstacles
  std::string source;                               ///< the file it came from
};

/// Rotation that turns a file whose `up_axis` points up into a z-up frame; throws InputError("--up-axis").
Eigen::Matrix3d upAxisRotation(const std::string& up_axis);

/// Voxelises `scene` at `state`: every triangle sampled at a third of a voxel; the floor layer is centred on the top
/// of the floor nodes (else on the lowest point of the scene). ROI voxels come from `roi`. Free space is flood-filled from
/// `start` (or the free cell farthest from obstacles). An ROI voxel that also holds another surface gets an
/// occluder (VoxelMap::setOccluder) pointing from its ROI samples to the other surface's. Throws InputError naming `scene.source` when the ROI is
/// empty or the scene is too large, "--start" when the start is off the floor or inside an obstacle.
SceneMap voxeliseScene(const scene::Scene& scene, const scene::ArticulationState& state, const RoiSelection& roi,
                       const SceneMapOptions& options, const std::optional<Eigen::Vector2d>& start = std::nullopt);

/// Reads an OctoMap file (.bt binary or .ot full) as stored: occupied leaves become occupied voxels (the file's
/// resolution is kept; options.resolution is ignored), the lowest occupied layer is the floor. ROI: boxes only
/// (none = every occupied voxel above the floor). Throws InputError naming the file when it is not an OctoMap.
SceneMap loadOctomap(const std::filesystem::path& path, const RoiSelection& roi, const SceneMapOptions& options,
                     const std::optional<Eigen::Vector2d>& start = std::nullopt);

/// Loads a scene file (mesh or .bt/.ot) and makes its map; `articulations` are "NAME=P" settings ("*=P": all).
SceneMap loadSceneMap(const std::filesystem::path& path, const std::vector<std::string>& articulations,
                      const RoiSelection& roi, const SceneMapOptions& options,
                      const std::optional<Eigen::Vector2d>& start = std::nullopt);

/// Writes the occupied and free voxels as a binary OctoMap (.bt), atomically. OctoMap's voxels lie on a fixed
/// lattice (multiples of the resolution), so the map is moved onto it by the returned shift (m, each component
/// under half a voxel): a voxel centred at c is written at c − shift.
Eigen::Vector3d saveOctomap(const VoxelMap& map, const std::filesystem::path& path);

/// Completes a map whose occupied voxels and ROI are set: the 2D floor map, the start, the free-space flood fill.
void finishSceneMap(SceneMap& map, const SceneMapOptions& options, const std::optional<Eigen::Vector2d>& start);

}  // namespace hnav::coverage
