#include "hnav/viz/map_pictures.hpp"

#include <algorithm>
#include <cmath>

#include "hnav/viz/picture.hpp"

namespace hnav {

void saveInflationPicture(const OccupancyGrid& map, const MapPathPlanner& planner, double scale,
                          const std::filesystem::path& png) {
  const Color band{0.9, 0.3, 0.2, 0.45};
  MapPicture picture(map, scale);
  picture.drawMask(planner.inflationBand(), band);
  picture.drawScaleBar();
  const std::vector<LegendEntry> legend = {{"inflated by robot radius", band}};
  picture.drawLegend(legend);
  picture.savePng(png);
}

float saveClearancePicture(const OccupancyGrid& map, const MapPathPlanner& planner, double scale,
                           const std::filesystem::path& png) {
  MapPicture picture(map, scale);
  const Grid2D<float>& field = planner.clearance();
  float vmax = 0.0f;
  for (const float v : field.data()) {
    if (std::isfinite(v)) vmax = std::max(vmax, v);
  }
  picture.drawHeatmap(field, 0.0, std::max(1e-3f, vmax));
  picture.drawScaleBar();
  picture.savePng(png);
  return vmax;
}

void savePathPicture(const OccupancyGrid& map, const std::vector<Eigen::Vector2d>& waypoints,
                     const std::filesystem::path& png) {
  MapPicture picture(map, map.width() < 400 ? 4.0 : 1.0);
  picture.drawPath(waypoints, paletteColor(0), 3.0);
  if (!waypoints.empty()) {
    const std::vector<Eigen::Vector2d> ends = {waypoints.front(), waypoints.back()};
    picture.drawPoints(ends, paletteColor(1), 6.0, colors::kBlack);
  }
  picture.drawScaleBar();
  picture.savePng(png);
}

void saveFloorPlanPicture(const FloorPlan& plan, const std::filesystem::path& png) {
  std::vector<Eigen::Vector2d> nodes;
  for (const FloorPlanRoom& r : plan.rooms) nodes.push_back(r.center());
  std::vector<std::pair<int, int>> edges;
  for (const FloorPlanDoor& d : plan.doors) edges.emplace_back(d.room_a, d.room_b);
  MapPicture picture(plan.map, 2.0);
  picture.drawGraph(nodes, edges, paletteColor(0), paletteColor(0).withAlpha(0.6), 5.0, 2.0);
  picture.drawScaleBar();
  picture.savePng(png);
}

}  // namespace hnav
