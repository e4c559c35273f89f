#include "hnav/core/map_path.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "hnav/core/distance_transform.hpp"
#include "hnav/core/error.hpp"
#include "hnav/core/grid_search.hpp"

namespace hnav {

bool MapPathOptions::isValid(std::string* error) const {
  return checkRange(robot_radius_m, 0.0, 1e4, "robot_radius_m", error);
}

MapPathPlanner::MapPathPlanner(const OccupancyGrid& map, const MapPathOptions& options)
    : map_(map), options_(options) {
  std::string error;
  requireValid(options, "MapPathOptions");
  GridMask obstacles(map.width(), map.height(), 0);
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const std::int8_t v = map.cells()[i];
    obstacles[i] = (map.isOccupied(map.cells().cellOf(i)) || (v < 0 && !options.unknown_is_free)) ? 1 : 0;
  }
  const Grid2D<float> distance_cells = euclideanDistanceTransform(obstacles);
  clearance_m_ = Grid2D<float>(map.width(), map.height());
  free_ = GridMask(map.width(), map.height(), 0);
  const double radius_cells = options.robot_radius_m / map.resolution();
  for (std::size_t i = 0; i < free_.size(); ++i) {
    clearance_m_[i] = static_cast<float>(distance_cells[i] * map.resolution());
    free_[i] = obstacles[i] == 0 && distance_cells[i] > radius_cells ? 1 : 0;
  }
}

GridMask MapPathPlanner::inflationBand() const {
  GridMask band(free_.width(), free_.height(), 0);
  for (std::size_t i = 0; i < band.size(); ++i) band[i] = !free_[i] && map_.isFree(map_.cells().cellOf(i));
  return band;
}

Cell MapPathPlanner::endCell(const Eigen::Vector2d& world, const std::string& name) const {
  std::ostringstream where;
  where << "(" << world.x() << ", " << world.y() << ")";
  if (!world.allFinite()) throw InputError(name, "coordinates must be finite numbers");
  const auto cell = map_.worldToCell(world);
  if (!cell) throw InputError(name, where.str() + " lies outside the map");
  if (!free_[*cell]) {
    throw InputError(name, where.str() + " is not free space for a robot of radius " +
                               std::to_string(options_.robot_radius_m) + " m");
  }
  return *cell;
}

std::optional<MapPath> MapPathPlanner::plan(const Eigen::Vector2d& start, const Eigen::Vector2d& goal,
                                            const std::string& start_name, const std::string& goal_name) const {
  const Cell s = endCell(start, start_name);
  const Cell g = endCell(goal, goal_name);
  GridSearcher searcher(free_);
  const auto path = searcher.aStar(s, g);
  if (!path) return std::nullopt;
  MapPath result;
  result.waypoints.reserve(path->cells.size());
  for (const Cell& c : path->cells) result.waypoints.push_back(map_.cellToWorld(c));
  result.length_m = path->length_cells * map_.resolution();
  result.straight_line_m = (map_.cellToWorld(s) - map_.cellToWorld(g)).norm();
  result.expansions = searcher.lastExpansions();
  return result;
}

}  // namespace hnav
