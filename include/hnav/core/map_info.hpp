#pragma once
/// @file
/// The summary of a map that `hnav map info --json` prints and hnav.map.Map.to_dict() returns.

#include <nlohmann/json.hpp>

namespace hnav {

class OccupancyGrid;

/// {"width", "height" (cells), "resolution" (m), "origin" [x, y, yaw], "size_m" [w, h], "free", "occupied",
/// "unknown" (cell counts), "free_area_m2"}.
nlohmann::json mapInfoJson(const OccupancyGrid& grid);

}  // namespace hnav
