#pragma once
/// @file
/// The floor grid of a scene (thesis ch. 6.4.2): which cells of the floor are blocked by geometry the robot would
/// hit, the input of the cost map (Alg. 6.1). Scenes are z-up; the floor is the scene's semantic floor part.

#include <string>

#include <Eigen/Core>

#include "hnav/core/grid.hpp"
#include "hnav/scene/pose.hpp"
#include "hnav/scene/scene.hpp"

namespace hnav::nbv {

/// How obstacleMap() rasterises a scene.
struct ObstacleMapOptions {
  int cells = 256;          ///< cells along the longer side of the floor's bounding box
  double min_height = 0.02; ///< metres above the floor's top: geometry entirely below is not an obstacle
  double max_height = 1.0;  ///< metres above the floor's top: geometry entirely above does not block the robot

  /// False (with the reason in *why) for cells outside [2, 8192] or a height band that is empty or not finite.
  bool isValid(std::string* why) const;
};

/// A floor grid: obstacle cells over the floor's bounding box. Cell (x, y) covers
/// [origin.x + x·resolution, origin.x + (x+1)·resolution) × the same in y.
struct FloorGrid {
  GridMask obstacles;                          ///< 1 = blocked
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  ///< world x, y of cell (0, 0)'s lower-left corner, metres
  double resolution = 0.05;                    ///< metres per cell
  double floor_z = 0.0;                        ///< world z of the floor's top, metres

  /// World x, y of a cell's centre (metres).
  Eigen::Vector2d cellCentre(Cell c) const;
};

/// The obstacle map of `scene` at `state`: a cell is blocked when a triangle of any node other than the floor and
/// the camera surfaces overlaps it (conservatively: the triangle's part inside the height band, projected onto
/// the floor, touches the cell's square). Throws InputError("scene", …) when the scene has no floor part or the
/// options are invalid.
FloorGrid obstacleMap(const scene::Scene& scene, const scene::ArticulationState& state,
                      const ObstacleMapOptions& options = {});

/// A copy of `grid` grown to width × height (≥ its size) with the new cells set to `fill`, the old ones at the
/// bottom-left: square grids for the benchmarks. Throws std::logic_error when the new size is smaller.
GridMask padGrid(const GridMask& grid, int width, int height, std::uint8_t fill);

}  // namespace hnav::nbv
