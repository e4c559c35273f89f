#pragma once
/// @file
/// Procedural floor plans: seeded, office-like buildings of rooms split by walls with doors, as ground-truth
/// occupancy grids. The demo and the quick tests run on these, so a fresh clone needs no external data.

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "hnav/core/occupancy_grid.hpp"

namespace hnav {

/// Options of generateFloorPlan(). Lengths in metres.
struct FloorPlanOptions {
  double width_m = 24.0;                ///< building width (x), outer walls included
  double height_m = 16.0;               ///< building depth (y)
  double resolution = 0.05;             ///< metres per cell
  double min_room_m = 3.0;              ///< no room side shorter than this
  double max_room_m = 7.0;              ///< rooms with a longer side are split further
  double wall_thickness_m = 0.15;       ///< interior and outer walls
  double door_width_m = 0.9;            ///< clear width of each door
  double extra_door_probability = 0.3;  ///< chance that two adjacent rooms get a second connection (loops)
  double furniture_probability = 0.5;   ///< chance that a room holds one box-shaped obstacle
  double margin_m = 0.5;                ///< unknown border around the building
  std::uint64_t seed = 1;               ///< every random choice is drawn from this seed

  /// True when the options describe a buildable plan; otherwise *error says which field is wrong.
  bool isValid(std::string* error) const;
};

/// A room of a floor plan: its free interior and a name.
struct FloorPlanRoom {
  int id = 0;
  std::string name;
  Eigen::AlignedBox2d bounds;  ///< interior (free) rectangle in world metres
  /// A corridor or open hall (generateBuilding): people mark the places in front of its doors, not its centre.
  bool corridor = false;
  Eigen::Vector2d center() const { return bounds.center(); }
  /// A free point 0.5 m inside the room's lower-left corner: never covered by furniture (which keeps 1 m from
  /// the walls), so robots of radius < 0.5 m can start or stop there.
  Eigen::Vector2d anchor() const { return bounds.min() + Eigen::Vector2d(0.5, 0.5); }
};

/// A door between two rooms, at the centre of its opening.
struct FloorPlanDoor {
  int room_a = 0;
  int room_b = 0;
  Eigen::Vector2d position;  ///< world metres
};

/// A generated building: ground-truth map (free, walls, unknown margin) plus its rooms and doors.
struct FloorPlan {
  OccupancyGrid map;
  std::vector<FloorPlanRoom> rooms;
  std::vector<FloorPlanDoor> doors;
};

/// Generates a floor plan; the same options (seed included) give the same plan. Every room is reachable from
/// every other through doors. Throws InputError when !options.isValid().
FloorPlan generateFloorPlan(const FloorPlanOptions& options);

}  // namespace hnav
