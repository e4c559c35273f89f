// The map summary shared by `hnav map info` and the Python module.

#include "hnav/core/map_info.hpp"

#include "hnav/core/occupancy_grid.hpp"

namespace hnav {

nlohmann::json mapInfoJson(const OccupancyGrid& grid) {
  const auto counts = grid.counts();
  const auto& o = grid.metadata().origin;
  const double cell_area = grid.resolution() * grid.resolution();
  return {{"width", grid.width()},
          {"height", grid.height()},
          {"resolution", grid.resolution()},
          {"origin", {o.x, o.y, o.theta}},
          {"size_m", {grid.width() * grid.resolution(), grid.height() * grid.resolution()}},
          {"free", counts.free},
          {"occupied", counts.occupied},
          {"unknown", counts.unknown},
          {"free_area_m2", static_cast<double>(counts.free) * cell_area}};
}

}  // namespace hnav
