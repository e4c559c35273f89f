#pragma once
/// @file
/// Collision-free shortest paths for a round robot on an occupancy grid: obstacles (occupied and, unless told
/// otherwise, unknown cells) are inflated by the robot radius with the exact distance transform, then A* runs on
/// the 8-connected free cells.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "hnav/core/grid.hpp"
#include "hnav/core/occupancy_grid.hpp"

namespace hnav {

/// Options of MapPathPlanner.
struct MapPathOptions {
  double robot_radius_m = 0.2;    ///< obstacles are grown by this radius (metres, in [0, 1e4])
  bool unknown_is_free = false;   ///< plan through unknown cells (as towards frontiers); false: unknown is a wall

  bool isValid(std::string* error) const;
};

/// A planned path in world coordinates.
struct MapPath {
  std::vector<Eigen::Vector2d> waypoints;  ///< cell centres from start to goal, metres
  double length_m = 0.0;                   ///< length of the 8-connected cell path, metres
  double straight_line_m = 0.0;            ///< Euclidean distance between the start and goal cell centres
  std::size_t expansions = 0;              ///< cells A* expanded
};

/// Plans shortest paths on one map; the inflated configuration space is built once and reused.
class MapPathPlanner {
 public:
  /// Throws InputError when !options.isValid().
  MapPathPlanner(const OccupancyGrid& map, const MapPathOptions& options);

  /// The path from `start` to `goal` (world metres), nullopt when the goal cannot be reached. Throws InputError
  /// (source "--from"/"--to" as named by start_name/goal_name) when an end lies outside the map or in an
  /// inflated obstacle.
  std::optional<MapPath> plan(const Eigen::Vector2d& start, const Eigen::Vector2d& goal,
                              const std::string& start_name = "start", const std::string& goal_name = "goal") const;

  /// 1 where the robot's centre may be (free and at least the radius from every obstacle).
  const GridMask& configurationSpace() const noexcept { return free_; }
  /// 1 where the map is free but the robot's centre may not be (within the radius of an obstacle): the band the
  /// inflation adds, for pictures.
  GridMask inflationBand() const;
  /// Distance (metres) from each cell to the nearest obstacle.
  const Grid2D<float>& clearance() const noexcept { return clearance_m_; }

 private:
  Cell endCell(const Eigen::Vector2d& world, const std::string& name) const;
  const OccupancyGrid& map_;
  MapPathOptions options_;
  Grid2D<float> clearance_m_;
  GridMask free_;
};

}  // namespace hnav
