// The demo's core section: maps, inflation, clearance, shortest paths and plots on a generated floor plan,
// and on the Intel Research Lab map when $HNAV_DATA_DIR has it.

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

#include "hnav/core/distance_transform.hpp"
#include "hnav/core/floor_plan.hpp"
#include "hnav/core/grid_search.hpp"
#include "hnav/core/io.hpp"
#include "hnav/core/map_path.hpp"
#include "hnav/viz/picture.hpp"
#include "hnav/viz/plot.hpp"
#include "demo/format.hpp"
#include "hnav/demo/demo.hpp"

namespace hnav::demo {
namespace {

float maxFinite(const Grid2D<float>& field) {
  float m = 0.0f;
  for (const float v : field.data()) if (std::isfinite(v)) m = std::max(m, v);
  return m;
}

/// Detour ratio (path / straight line) and A* vs Dijkstra expansions for random pairs of robot-free cells.
struct PairStatistics {
  std::vector<std::string> bins;
  std::vector<double> detour_mean, detour_std, astar_expansions, dijkstra_expansions, bin_centres;
  int pairs = 0;
};

PairStatistics samplePairs(const OccupancyGrid& map, const MapPathPlanner& planner, std::uint64_t seed, int pairs,
                           Progress* progress) {
  const GridMask& space = planner.configurationSpace();
  std::vector<Cell> free_cells;
  for (std::size_t i = 0; i < space.size(); ++i) if (space[i]) free_cells.push_back(space.cellOf(i));
  PairStatistics stats;
  if (free_cells.size() < 2) return stats;
  const double bin_m = 5.0;
  const int bins = 6;
  std::vector<std::vector<double>> ratios(bins);
  std::vector<double> astar(bins, 0.0), dijkstra(bins, 0.0);
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, free_cells.size() - 1);
  GridSearcher searcher(space);
  for (int k = 0; k < pairs; ++k) {
    const Cell a = free_cells[pick(rng)], b = free_cells[pick(rng)];
    const double straight = (map.cellToWorld(a) - map.cellToWorld(b)).norm();
    const int bin = std::min(bins - 1, static_cast<int>(straight / bin_m));
    const auto path = searcher.aStar(a, b);
    if (!path || straight <= 0.0) continue;
    const double astar_expansions = static_cast<double>(searcher.lastExpansions());
    searcher.dijkstra(std::vector<Cell>{a});
    ratios[static_cast<std::size_t>(bin)].push_back(path->length_cells * map.resolution() / straight);
    astar[static_cast<std::size_t>(bin)] += astar_expansions;
    dijkstra[static_cast<std::size_t>(bin)] += static_cast<double>(searcher.lastExpansions());
    ++stats.pairs;
    if (progress != nullptr && k % 10 == 0) progress->update(static_cast<double>(k) / pairs, "core: path statistics");
  }
  for (int b = 0; b < bins; ++b) {
    const auto& r = ratios[static_cast<std::size_t>(b)];
    if (r.empty()) continue;
    double mean = 0.0, var = 0.0;
    for (const double v : r) mean += v;
    mean /= static_cast<double>(r.size());
    for (const double v : r) var += (v - mean) * (v - mean);
    const double sd = r.size() > 1 ? std::sqrt(var / static_cast<double>(r.size() - 1)) : 0.0;
    stats.bins.push_back(b + 1 < bins ? fixed(b * bin_m, 0) + "–" + fixed((b + 1) * bin_m, 0) + " m"
                                      : "≥ " + fixed(b * bin_m, 0) + " m");
    stats.bin_centres.push_back((b + 0.5) * bin_m);
    stats.detour_mean.push_back(mean);
    stats.detour_std.push_back(sd);
    stats.astar_expansions.push_back(astar[static_cast<std::size_t>(b)] / static_cast<double>(r.size()));
    stats.dijkstra_expansions.push_back(dijkstra[static_cast<std::size_t>(b)] / static_cast<double>(r.size()));
  }
  return stats;
}

nlohmann::json floorPlanPart(ReportSection& section, const DemoOptions& options, Progress* progress) {
  const std::filesystem::path dir = options.out / "core";
  const FloorPlanOptions plan_options = demoFloorPlanOptions(options.seed);
  progress->update(0.0, "core: floor plan");
  const FloorPlan plan = generateFloorPlan(plan_options);
  saveMap(plan.map, dir / "floorplan.yaml");

  progress->update(0.1, "core: inflation and clearance");
  const MapPathPlanner planner(plan.map, MapPathOptions{});
  // The longest shortest path between two room anchors.
  std::vector<Cell> anchors;
  for (const auto& room : plan.rooms) anchors.push_back(*plan.map.worldToCell(room.anchor()));
  const Grid2D<double> from_first = gridDijkstra(planner.configurationSpace(), std::vector<Cell>{anchors.front()});
  std::size_t far = 0;
  for (std::size_t i = 0; i < anchors.size(); ++i) {
    if (std::isfinite(from_first[anchors[i]]) && from_first[anchors[i]] > from_first[anchors[far]]) far = i;
  }
  const auto path = planner.plan(plan.rooms.front().anchor(), plan.rooms[far].anchor());

  progress->update(0.2, "core: pictures");
  MapPicture picture(plan.map, 1.6);
  picture.drawMask(planner.inflationBand(), Color{0.9, 0.35, 0.2, 0.45});
  std::vector<Eigen::Vector2d> nodes;
  std::vector<std::pair<int, int>> edges;
  for (const auto& room : plan.rooms) nodes.push_back(room.center());
  for (const auto& door : plan.doors) {
    nodes.push_back(door.position);
    const int d = static_cast<int>(nodes.size()) - 1;
    edges.emplace_back(door.room_a, d);
    edges.emplace_back(d, door.room_b);
  }
  picture.drawGraph(nodes, edges, paletteColor(2), paletteColor(2).withAlpha(0.7), 4.0, 1.5);
  if (path) {
    picture.drawPath(path->waypoints, paletteColor(0), 3.0);
    const std::vector<Eigen::Vector2d> ends = {path->waypoints.front(), path->waypoints.back()};
    picture.drawPoints(ends, paletteColor(1), 6.0, colors::kBlack);
  }
  for (const auto& room : plan.rooms) picture.drawLabel(room.center(), room.name, colors::kBlack, 11.0);
  const std::vector<LegendEntry> legend = {
      {"inflated by robot radius 0.2 m", Color{0.9, 0.35, 0.2, 0.45}, LegendEntry::Kind::kPatch},
      {"rooms and doors (graph)", paletteColor(2), LegendEntry::Kind::kLine},
      {"shortest path (A*)", paletteColor(0), LegendEntry::Kind::kLine}};
  picture.drawLegend(legend);
  picture.drawScaleBar();
  const std::string map_png = picture.encodePng();
  writeFileAtomic(dir / "floorplan-path.png", map_png);

  MapPicture clearance(plan.map, 1.6);
  const float max_clearance = maxFinite(planner.clearance());
  clearance.drawHeatmap(planner.clearance(), 0.0, std::max(1e-3f, max_clearance));
  clearance.drawScaleBar();
  const std::string clearance_png = clearance.encodePng();
  writeFileAtomic(dir / "floorplan-clearance.png", clearance_png);

  ScopedProgress pairs_progress(progress, 0.3, 0.7);
  const PairStatistics stats = samplePairs(plan.map, planner, options.seed, 200, &pairs_progress);
  Plot detour("Detour of shortest paths over the straight line");
  detour.setXLabel("straight-line distance between start and goal");
  detour.setYLabel("path length / straight line");
  detour.addBars(stats.bins, "mean ± 1 s.d.", stats.detour_mean, stats.detour_std);
  const std::string detour_svg = detour.encodeSvg();
  writeFileAtomic(dir / "detour.svg", detour_svg);
  Plot expansions("Cells expanded per query: A* (octile heuristic) vs Dijkstra");
  expansions.setXLabel("straight-line distance (m, bin centre)");
  expansions.setYLabel("cells expanded");
  expansions.setLogY(true);
  expansions.addLine("Dijkstra (full field)", stats.bin_centres, stats.dijkstra_expansions);
  expansions.addLine("A*", stats.bin_centres, stats.astar_expansions);
  const std::string expansions_svg = expansions.encodeSvg();
  writeFileAtomic(dir / "expansions.svg", expansions_svg);

  const auto counts = plan.map.counts();
  const double path_m = path ? path->length_m : std::nan("");
  const double straight_m = path ? path->straight_line_m : std::nan("");
  section.paragraph("A procedural office floor (seed " + std::to_string(options.seed) + ", " +
                    fixed(plan_options.width_m, 0) + " m × " + fixed(plan_options.height_m, 0) +
                    " m at 5 cm per cell): rooms split by walls, connected by doors, some furniture. hnav::core "
                    "inflates the obstacles by the robot radius with the exact Euclidean distance transform "
                    "(Felzenszwalb–Huttenlocher) and plans 8-connected shortest paths with A*.");
  section.metrics({{"cells", std::to_string(plan.map.width()) + " × " + std::to_string(plan.map.height())},
                   {"rooms / doors", std::to_string(plan.rooms.size()) + " / " + std::to_string(plan.doors.size())},
                   {"free area", fixed(static_cast<double>(counts.free) * 0.05 * 0.05, 1) + " m²"},
                   {"longest room-to-room path", fixed(path_m, 2) + " m"},
                   {"straight line", fixed(straight_m, 2) + " m"},
                   {"A* expansions", path ? std::to_string(path->expansions) : "-"}});
  section.pngFigure(map_png, "Generated floor plan: inflation band (red), room/door graph (green), the longest "
                             "shortest path between two room anchors (blue).");
  section.pngFigure(clearance_png, "Clearance: distance to the nearest obstacle (viridis, 0 to " +
                                       fixed(max_clearance, 2) + " m).");
  section.svgFigure(detour_svg, "Detour ratio of " + std::to_string(stats.pairs) +
                                    " random start/goal pairs, by straight-line distance (error bars: 1 s.d.).");
  section.svgFigure(expansions_svg, "Search effort of the same queries (log scale): A* expands a fraction of the "
                                    "cells Dijkstra's full distance field touches.");
  return {{"rooms", plan.rooms.size()},   {"doors", plan.doors.size()},  {"path_m", path_m},
          {"straight_line_m", straight_m}, {"pairs", stats.pairs},        {"free_cells", counts.free}};
}

nlohmann::json intelPart(ReportSection& section, const DemoOptions& options, Progress* progress) {
  const auto yaml = findDataFile("maps/intel.yaml");
  if (!options.use_data_dir || !yaml) {
    section.note("Intel Research Lab map: skipped (" + (dataDirectory() / "maps/intel.yaml").string() +
                 " not found; set HNAV_DATA_DIR to show it).");
    return {{"intel", "skipped"}};
  }
  progress->update(0.75, "core: Intel map");
  const OccupancyGrid map = loadMap(*yaml);
  const MapPathPlanner planner(map, MapPathOptions{});
  // A long path: from the first robot-free cell to the farthest cell reachable from it.
  const GridMask& space = planner.configurationSpace();
  std::optional<Cell> start;
  std::size_t largest = 0;
  // Start in the biggest region: try a few seeds spread over the map and keep the one that reaches most cells.
  for (int k = 1; k <= 5; ++k) {
    const Cell probe{map.width() * k / 6, map.height() / 2};
    Cell best = probe;
    double best_d = 1e300;
    for (std::size_t i = 0; i < space.size(); ++i) {
      if (!space[i]) continue;
      const Cell c = space.cellOf(i);
      const double d = std::hypot(c.x - probe.x, c.y - probe.y);
      if (d < best_d) best_d = d, best = c;
    }
    const Grid2D<double> field = gridDijkstra(space, std::vector<Cell>{best});
    const auto reached = static_cast<std::size_t>(
        std::count_if(field.data().begin(), field.data().end(), [](double v) { return std::isfinite(v); }));
    if (reached > largest) largest = reached, start = best;
  }
  nlohmann::json numbers = {{"intel_free_cells", map.counts().free}};
  MapPicture picture(map, 1.0);
  picture.drawMask(planner.inflationBand(), Color{0.9, 0.35, 0.2, 0.45});
  if (start) {
    const Grid2D<double> field = gridDijkstra(space, std::vector<Cell>{*start});
    Cell far = *start;
    for (std::size_t i = 0; i < field.size(); ++i) {
      if (std::isfinite(field[i]) && field[i] > field[far]) far = field.cellOf(i);
    }
    const auto path = planner.plan(map.cellToWorld(*start), map.cellToWorld(far));
    if (path) {
      picture.drawPath(path->waypoints, paletteColor(0), 2.5);
      const std::vector<Eigen::Vector2d> ends = {path->waypoints.front(), path->waypoints.back()};
      picture.drawPoints(ends, paletteColor(1), 5.0, colors::kBlack);
      numbers["intel_path_m"] = path->length_m;
      numbers["intel_straight_line_m"] = path->straight_line_m;
    }
  }
  picture.drawScaleBar();
  const std::string png = picture.encodePng();
  writeFileAtomic(options.out / "core" / "intel-path.png", png);
  const auto counts = map.counts();
  section.paragraph("The Intel Research Lab map (real SLAM result, " + std::to_string(map.width()) + " × " +
                    std::to_string(map.height()) + " cells at 5 cm) read from " + yaml->string() + ".");
  section.metrics({{"free cells", std::to_string(counts.free)},
                   {"occupied cells", std::to_string(counts.occupied)},
                   {"unknown cells", std::to_string(counts.unknown)},
                   {"reachable from start", std::to_string(largest) + " cells"},
                   {"longest path from start", numbers.contains("intel_path_m")
                                                    ? fixed(numbers["intel_path_m"].get<double>(), 1) + " m"
                                                    : "-"}});
  section.pngFigure(png, "Intel Research Lab: inflation band (red) and the shortest path to the farthest "
                         "reachable cell (blue).");
  return numbers;
}

}  // namespace

nlohmann::json addCoreSection(HtmlReport& report, const DemoOptions& options, Progress* progress) {
  SilentProgress silent;
  Progress* p = progress != nullptr ? progress : &silent;
  ReportSection& section = report.addSection("core", "core — maps, distance transforms, shortest paths");
  nlohmann::json numbers = floorPlanPart(section, options, p);
  numbers.update(intelPart(section, options, p));
  p->update(1.0, "core: done");
  return numbers;
}

}  // namespace hnav::demo
