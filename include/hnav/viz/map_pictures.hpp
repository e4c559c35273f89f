#pragma once
/// @file
/// The pictures of `hnav map render|path|generate`: a map with the band its robot-radius inflation adds, its
/// clearance field as a heat map, a planned path with its ends, and a generated floor plan with its room graph.
/// Each is written as a PNG.

#include <filesystem>
#include <vector>

#include <Eigen/Core>

#include "hnav/core/floor_plan.hpp"
#include "hnav/core/map_path.hpp"
#include "hnav/core/occupancy_grid.hpp"

namespace hnav {

/// The map with the inflation band of `planner` (cells within the robot radius of a wall) shaded, a legend and a
/// scale bar; `scale` pixels per cell.
void saveInflationPicture(const OccupancyGrid& map, const MapPathPlanner& planner, double scale,
                          const std::filesystem::path& png);

/// The clearance field of `planner` (metres to the nearest wall) as a heat map from 0 to its largest finite
/// value, with a scale bar; returns that largest value (0 when none is finite).
float saveClearancePicture(const OccupancyGrid& map, const MapPathPlanner& planner, double scale,
                           const std::filesystem::path& png);

/// A path (world metres) over its map with both ends marked; 4 pixels per cell for maps under 400 cells wide,
/// else 1.
void savePathPicture(const OccupancyGrid& map, const std::vector<Eigen::Vector2d>& waypoints,
                     const std::filesystem::path& png);

/// A generated floor plan at 2 pixels per cell with its room graph: room centres joined where a door connects
/// two rooms.
void saveFloorPlanPicture(const FloorPlan& plan, const std::filesystem::path& png);

}  // namespace hnav
