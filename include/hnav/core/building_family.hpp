#pragma once
/// @file
/// A seeded family of building floor plans of the kinds people live and work in, for benchmarks that nobody can
/// tune to: a long corridor with rooms on both sides, corridors around a core, an open-plan hall with side rooms,
/// and several wings off a spine. Rooms, corridors and doors are rectangles in metres, rasterised like
/// generateFloorPlan's plans (walls between spaces, unknown outside the building). Corridors and the hall are
/// marked as such, so a person's sketch can put nodes in front of their doors instead of at their centres.

#include <cstdint>
#include <string>

#include "hnav/core/floor_plan.hpp"

namespace hnav {

/// The kinds of building of the family.
enum class BuildingKind { kCorridor, kRing, kHall, kWings };

/// "corridor", "ring", "hall" or "wings".
std::string toString(BuildingKind kind);
/// Parses toString()'s names; throws InputError("building kind", …) for anything else.
BuildingKind parseBuildingKind(const std::string& name);
/// The kind a family seed builds: the four kinds in turn (seed 1 corridor, 2 ring, 3 hall, 4 wings, 5 corridor …).
BuildingKind buildingKindOfSeed(std::uint64_t seed);

/// Options of generateBuilding(). Sizes of rooms and corridors are drawn from the seed; lengths in metres.
struct BuildingOptions {
  BuildingKind kind = BuildingKind::kCorridor;
  std::uint64_t seed = 1;               ///< every random choice (sizes, doors, furniture) is drawn from it
  double resolution = 0.05;             ///< metres per cell, in [0.01, 0.1]
  double wall_thickness_m = 0.15;       ///< between any two spaces and around the building
  double door_width_m = 0.9;
  double extra_door_probability = 0.2;  ///< chance that two adjacent rooms get a door between them too
  double furniture_probability = 0.4;   ///< chance that a room holds a box-shaped obstacle (halls hold several)
  double margin_m = 0.5;                ///< unknown border around the building

  /// True when every field is in range; otherwise false with the reason in *why.
  bool isValid(std::string* why) const;
};

/// Generates one building; the same options give the same plan. Every room is reachable from every corridor.
/// FloorPlanRoom::corridor marks corridors and the hall. Throws InputError when !options.isValid().
FloorPlan generateBuilding(const BuildingOptions& options);

}  // namespace hnav
