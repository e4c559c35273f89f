// `hnav nbv cost-map`: a scene's floor grid and cost map as pictures and JSON.

#include "hnav/nbv/cost_map_job.hpp"

#include <algorithm>
#include <cmath>

#include "hnav/core/error.hpp"
#include "hnav/core/image.hpp"
#include "hnav/core/io.hpp"
#include "hnav/core/progress.hpp"
#include "hnav/scene/load.hpp"
#include "hnav/scene/pose.hpp"

namespace hnav::nbv {
namespace {

// A picture of a grid with row height − 1 at the top; `colour` gives a cell's RGB.
template <typename Colour>
Image8 gridPicture(int width, int height, Colour colour) {
  Image8 image{width, height, 3, std::vector<std::uint8_t>(static_cast<std::size_t>(width) * height * 3)};
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const std::array<std::uint8_t, 3> rgb = colour(x, y);
      const std::size_t i = (static_cast<std::size_t>(height - 1 - y) * width + x) * 3;
      std::copy(rgb.begin(), rgb.end(), image.pixels.begin() + static_cast<std::ptrdiff_t>(i));
    }
  }
  return image;
}

std::uint8_t grey(double fraction) {
  return static_cast<std::uint8_t>(std::lround(255.0 * std::clamp(fraction, 0.0, 1.0)));
}

}  // namespace

bool CostMapJob::isValid(std::string* why) const {
  if (scene_file.empty() || out.empty()) {
    if (why) *why = scene_file.empty() ? "the scene file is empty" : "the output directory is empty";
    return false;
  }
  return obstacles.isValid(why) && cost.isValid(why);
}

nlohmann::json runCostMapJob(const CostMapJob& job, const gl::Context* context) {
  requireValid(job, "cost map job");
  const scene::Scene scene = scene::loadScene(job.scene_file);
  scene::ArticulationState state = scene::ArticulationState::uniform(scene);
  for (const std::string& assignment : job.articulate) state.parseAndSet(scene, assignment);
  const FloorGrid floor = obstacleMap(scene, state, job.obstacles);
  const CostMap exact = costMapCpu(floor.obstacles, floor.resolution, job.cost);

  nlohmann::json summary = {{"scene", job.scene_file.string()},
                            {"width", floor.obstacles.width()},
                            {"height", floor.obstacles.height()},
                            {"resolution_m", floor.resolution},
                            {"origin_m", {floor.origin.x(), floor.origin.y()}},
                            {"floor_z_m", floor.floor_z}};
  CostMap map = exact;
  if (context != nullptr) {
    GlCostMapper mapper(*context);
    Stopwatch watch;
    map = mapper.compute(floor.obstacles, floor.resolution, job.cost);
    summary["implementation"] = "gl";
    summary["renderer"] = context->features().renderer;
    summary["gl_seconds"] = watch.wallSeconds();
    summary["jfa_error"] = compareDistances(map.distance, exact.distance, floor.resolution).toJson();
  } else {
    summary["implementation"] = "cpu";
  }
  std::size_t obstacles = 0, lethal = 0;
  float farthest = 0.0f;
  for (std::size_t i = 0; i < map.cost.size(); ++i) {
    obstacles += floor.obstacles[i];
    lethal += std::isinf(map.cost[i]) && floor.obstacles[i] == 0 ? 1 : 0;
    if (std::isfinite(map.distance[i])) farthest = std::max(farthest, map.distance[i]);
  }
  summary["obstacle_cells"] = obstacles;
  summary["lethal_free_cells"] = lethal;
  summary["max_distance_m"] = farthest;

  const int w = floor.obstacles.width(), h = floor.obstacles.height();
  const Image8 obstacles_png = gridPicture(w, h, [&](int x, int y) {
    const std::uint8_t v = floor.obstacles(x, y) != 0 ? 0 : 255;
    return std::array<std::uint8_t, 3>{v, v, v};
  });
  const Image8 distance_png = gridPicture(w, h, [&](int x, int y) {
    const float d = map.distance(x, y);
    const std::uint8_t v = std::isfinite(d) && farthest > 0.0f ? grey(d / farthest) : 255;
    return std::array<std::uint8_t, 3>{v, v, v};
  });
  const double edge = job.cost.edge_cost > 0.0 ? job.cost.edge_cost : 1.0;
  const Image8 cost_png = gridPicture(w, h, [&](int x, int y) {
    if (floor.obstacles(x, y) != 0) return std::array<std::uint8_t, 3>{0, 0, 0};
    const float c = map.cost(x, y);
    if (std::isinf(c)) return std::array<std::uint8_t, 3>{128, 0, 0};
    const std::uint8_t v = grey(1.0 - 0.8 * c / edge);
    return std::array<std::uint8_t, 3>{v, v, v};
  });
  std::filesystem::create_directories(job.out);
  writeFileAtomic(job.out / "obstacles.png", encodePng(obstacles_png));
  writeFileAtomic(job.out / "distance.png", encodePng(distance_png));
  writeFileAtomic(job.out / "cost.png", encodePng(cost_png));
  summary["files"] = {"obstacles.png", "distance.png", "cost.png", "cost_map.json"};
  writeJsonAtomic(job.out / "cost_map.json", summary);
  return summary;
}

}  // namespace hnav::nbv
