#include "hnav/explore/run_picture.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "hnav/core/error.hpp"
#include "hnav/core/io.hpp"
#include "hnav/viz/color.hpp"
#include "hnav/viz/picture.hpp"
#include "hnav/viz/plot.hpp"

namespace hnav::explore {

double runPictureScale(const OccupancyGrid& map) {
  return std::clamp(1200.0 / std::max(map.width(), map.height()), 0.5, 8.0);
}

void saveRunPicture(const SimulationSummary& run, const TopoMetricGraph& graph, const std::vector<int>& walk,
                    const std::filesystem::path& png) {
  MapPicture picture(run.final_map, runPictureScale(run.final_map));
  const std::vector<Eigen::Vector2d> positions = graph.positions();
  const auto edges = graph.edgePairs();
  std::vector<Eigen::Vector2d> tour;
  for (const int v : walk) tour.push_back(positions[v]);
  if (tour.size() > 1) picture.drawPath(tour, paletteColor(2).withAlpha(0.45), 7.0);
  picture.drawGraph(positions, edges, paletteColor(0), colors::kBlack.withAlpha(0.35), 4.0, 1.0);
  picture.drawPath(run.trajectory, paletteColor(1), 2.0);
  if (!run.trajectory.empty()) {
    const std::vector<Eigen::Vector2d> ends = {run.trajectory.front(), run.trajectory.back()};
    picture.drawPoints(ends, paletteColor(3), 5.0, colors::kBlack);
  }
  const std::string distance = std::to_string(static_cast<int>(std::lround(run.travelled_m)));
  const std::vector<LegendEntry> legend = {{"graph", paletteColor(0), LegendEntry::Kind::kPoint},
                                           {"TSP tour", paletteColor(2), LegendEntry::Kind::kLine},
                                           {"trajectory (" + distance + " m)", paletteColor(1), LegendEntry::Kind::kLine}};
  picture.drawLegend(legend);
  picture.drawScaleBar();
  picture.savePng(png);
}

void saveGraphPicture(const OccupancyGrid& map, const TopoMetricGraph& graph, const std::filesystem::path& png) {
  MapPicture picture(map, runPictureScale(map));
  const auto positions = graph.positions();
  const auto edges = graph.edgePairs();
  picture.drawGraph(positions, edges, paletteColor(0), paletteColor(0).withAlpha(0.6), 4.0, 1.5);
  picture.drawScaleBar();
  picture.savePng(png);
}

void saveGraphReviewPicture(const OccupancyGrid& map, const TopoMetricGraph& graph, double grid_m,
                            const std::filesystem::path& png) {
  MapPicture picture(map, std::max(1.0, runPictureScale(map)));
  if (grid_m > 0) {
    const auto& o = map.metadata().origin;
    const double w = map.width() * map.resolution(), h = map.height() * map.resolution();
    for (double x = std::ceil(o.x / grid_m) * grid_m; x <= o.x + w; x += grid_m) {
      const std::vector<Eigen::Vector2d> line = {{x, o.y}, {x, o.y + h}};
      picture.drawPath(line, colors::kGrey.withAlpha(0.35), 1.0);
      picture.drawLabel({x, o.y + 0.2}, formatTick(x, grid_m), colors::kDarkGrey, 10.0);
    }
    for (double y = std::ceil(o.y / grid_m) * grid_m; y <= o.y + h; y += grid_m) {
      const std::vector<Eigen::Vector2d> line = {{o.x, y}, {o.x + w, y}};
      picture.drawPath(line, colors::kGrey.withAlpha(0.35), 1.0);
      picture.drawLabel({o.x + 0.2, y}, formatTick(y, grid_m), colors::kDarkGrey, 10.0);
    }
  }
  const auto positions = graph.positions();
  const auto edges = graph.edgePairs();
  picture.drawGraph(positions, edges, paletteColor(0), paletteColor(0).withAlpha(0.7), 4.0, 1.5);
  std::vector<Eigen::Vector2d> skipped;
  for (const GraphNode& n : graph.nodes()) {
    if (n.label == NodeLabel::kSkip) skipped.push_back(n.position);
    picture.drawLabel(n.position, std::to_string(n.id), colors::kBlack, 11.0);
  }
  picture.drawPoints(skipped, paletteColor(3), 4.0, colors::kBlack);
  const std::vector<LegendEntry> legend = {{"explore node", paletteColor(0), LegendEntry::Kind::kPoint},
                                           {"skip node", paletteColor(3), LegendEntry::Kind::kPoint}};
  picture.drawLegend(legend);
  picture.drawScaleBar();
  picture.savePng(png);
}

FrameRecorder::FrameRecorder(std::filesystem::path dir, int every, const TopoMetricGraph* graph)
    : dir_(std::move(dir)), every_(every), graph_(graph) {
  if (every_ < 1) throw InputError("frame recorder", "FrameRecorder: every must be at least 1");
  ensureDirectory(dir_);
}

void FrameRecorder::onDecision(const DecisionSnapshot& s) {
  if (s.map == nullptr || s.trajectory == nullptr || s.frontiers == nullptr) return;
  if (s.decision % every_ != 0 && s.chosen >= 0) return;  // every n-th decision, and the last one
  const OccupancyGrid grid = s.map->toOccupancyGrid();
  MapPicture picture(grid, runPictureScale(grid));
  if (graph_ != nullptr) {
    picture.drawGraph(graph_->positions(), graph_->edgePairs(), paletteColor(0), colors::kBlack.withAlpha(0.3), 3.5,
                      1.0);
  }
  GridMask frontier_cells(grid.width(), grid.height(), 0);
  for (const Frontier& f : *s.frontiers) {
    for (const Cell& c : f.cells) frontier_cells[c] = 1;
  }
  picture.drawMask(frontier_cells, paletteColor(4));
  picture.drawPath(*s.trajectory, paletteColor(1), 2.0);
  if (s.chosen >= 0) {
    const Eigen::Vector2d goal = grid.cellToWorld((*s.frontiers)[static_cast<std::size_t>(s.chosen)].goal);
    const Eigen::Vector2d points[1] = {goal};
    picture.drawPoints(points, paletteColor(3), 6.0, colors::kBlack);
  }
  if (!s.trajectory->empty()) {
    const Eigen::Vector2d robot[1] = {s.trajectory->back()};
    picture.drawPoints(robot, paletteColor(1), 5.0, colors::kBlack);
  }
  const std::string label = "decision " + std::to_string(s.decision) + ", " +
                            std::to_string(static_cast<int>(std::lround(s.travelled_m))) + " m";
  const std::vector<LegendEntry> legend = {{label, paletteColor(1), LegendEntry::Kind::kLine},
                                           {"frontiers", paletteColor(4), LegendEntry::Kind::kPoint},
                                           {"chosen goal", paletteColor(3), LegendEntry::Kind::kPoint}};
  picture.drawLegend(legend);
  picture.drawScaleBar();
  char name[32];
  std::snprintf(name, sizeof name, "frame_%05d.png", written_);
  picture.savePng(dir_ / name);
  ++written_;
}

}  // namespace hnav::explore
