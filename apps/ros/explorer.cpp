#include "explorer.hpp"

#include <cmath>
#include <optional>

#include <nlohmann/json.hpp>

#include "hnav/core/error.hpp"
#include "hnav/core/occupancy_grid.hpp"
#include "hnav/explore/decision.hpp"
#include "hnav/explore/laser.hpp"
#include "hnav/explore/robot_planner.hpp"
#include "hnav/explore/simulator.hpp"
#include "hnav/explore/strategy.hpp"
#include "hnav/explore/topo_metric_graph.hpp"

namespace hnav::ros_node {
namespace {

/// Costmap values at or above this count as occupied (map_server's occupied_thresh of 0.65, so the costmap's
/// lethal 100 and inscribed 99 are walls); -1 is unknown, the rest free.
constexpr int kOccupiedCostmapValue = 65;

std::int8_t cellState(std::int8_t value) {
  if (value < 0) return OccupancyGrid::kUnknown;
  return value >= kOccupiedCostmapValue ? OccupancyGrid::kOccupied : OccupancyGrid::kFree;
}

Eigen::Vector2d vec(const Point2& p) { return {p.x, p.y}; }
Point2 point(const Eigen::Vector2d& v) { return {v.x(), v.y()}; }

}  // namespace

struct Explorer::State {
  ExplorerSettings settings;
  explore::SimulatorOptions simulator;      // robot radius, frontier size, timeout, observed-reach rule
  explore::TourGuidedOptions tour_guided;
  std::optional<explore::TopoMetricGraph> graph;
  OccupancyGrid geometry;                   // size, resolution, origin of the costmap (cells unused)
  std::optional<explore::LogOddsMap> map;
  std::optional<explore::RobotPlanner> planner;
  std::vector<Cell> disc, new_occupied;
  std::unique_ptr<explore::ExplorationStrategy> strategy;
  const explore::TourGuided* guided = nullptr;
  std::unique_ptr<explore::DecisionCycle> cycle;
  std::vector<Cell> goal_frontier;
  std::vector<int> walk;
  int tour_version = 0, decisions_before = 0;

  void assign(int x, int y, std::int8_t value) {
    new_occupied.clear();
    map->assignState({x, y}, cellState(value), &new_occupied);
    for (const Cell& c : new_occupied) planner->blockAround(c, disc);
  }

  void begin(const Eigen::Vector2d& robot, Cell cell, double yaw, double time_s) {
    guided = nullptr;
    if (settings.strategy == "tsp") {
      auto g = std::make_unique<explore::TourGuided>(*graph, tour_guided);
      guided = g.get();
      strategy = std::move(g);
    } else {
      explore::FrontierCostWeights w = tour_guided.weights;
      w.alpha4 = 0.0;
      strategy = std::make_unique<explore::GreedyFrontier>(w);
    }
    if (cycle) decisions_before += cycle->decisions();
    cycle = std::make_unique<explore::DecisionCycle>(map->width(), map->height(),
                                                     explore::decisionRules(simulator, geometry.resolution()));
    strategy->begin({*map, robot, cell, yaw, time_s, nullptr});
  }
};

Explorer::Explorer(const ExplorerSettings& settings) : state_(std::make_unique<State>()) {
  State& s = *state_;
  s.settings = settings;
  auto bad = [](const std::string& why) { throw InputError("hnav_explore parameters", why); };
  std::string why;
  if (!checkRange(settings.planner_frequency_hz, 0.0, 1000.0, "planner_frequency", &why, true) ||
      !checkRange(settings.transform_tolerance_s, 0.0, 1e6, "transform_tolerance", &why, true)) {
    bad(why);
  }
  if (settings.strategy != "tsp" && settings.strategy != "greedy") {
    bad("strategy must be tsp or greedy, not '" + settings.strategy + "'");
  }
  if (settings.strategy == "tsp" && settings.graph_file.empty()) bad("strategy tsp needs graph_file");
  if (settings.robot_base_frame.empty() || settings.costmap_topic.empty()) {
    bad("robot_base_frame and costmap_topic must not be empty");
  }
  if (settings.seed < 0) bad("seed must be ≥ 0");
  s.simulator.progress_timeout_s = settings.progress_timeout_s;
  s.simulator.min_frontier_size_m = settings.min_frontier_size_m;
  s.simulator.robot_radius_m = settings.robot_radius_m;
  s.tour_guided.weights = {settings.potential_scale, settings.orientation_scale, settings.gain_scale,
                           settings.tour_scale};
  s.tour_guided.tour.return_to_start = settings.return_to_start;
  s.tour_guided.tour.tsp.seed = static_cast<std::uint64_t>(settings.seed);
  requireValid(s.simulator, "hnav_explore parameters");
  requireValid(s.tour_guided, "hnav_explore parameters");
  if (settings.strategy == "tsp") s.graph = explore::loadTopoMetricGraph(settings.graph_file);
}

Explorer::~Explorer() = default;

bool Explorer::applyGrid(const GridGeometry& g, const std::vector<std::int8_t>& data) {
  State& s = *state_;
  if (g.width <= 0 || g.height <= 0 || !(g.resolution > 0) || !std::isfinite(g.origin_x) ||
      !std::isfinite(g.origin_y) || data.size() != static_cast<std::size_t>(g.width) * g.height) {
    return false;
  }
  const auto& md = s.geometry.metadata();
  const bool same = ready() && g.width == s.geometry.width() && g.height == s.geometry.height() &&
                    std::abs(g.resolution - md.resolution) < 1e-9 && std::abs(g.origin_x - md.origin.x) < 1e-9 &&
                    std::abs(g.origin_y - md.origin.y) < 1e-9;
  if (!same) {
    // A new size or origin (a growing SLAM map): the mirror and the strategy start anew on it.
    MapMetadata meta;
    meta.resolution = g.resolution;
    meta.origin.x = g.origin_x;
    meta.origin.y = g.origin_y;
    s.geometry = OccupancyGrid(g.width, g.height, meta);
    s.map.emplace(s.geometry);
    s.planner.emplace(g.width, g.height, g.resolution, explore::plannerFactor(s.simulator, g.resolution));
    s.disc = explore::discOffsets(s.simulator.robot_radius_m / g.resolution);
    s.strategy.reset();
    s.guided = nullptr;
  }
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) s.assign(x, y, data[static_cast<std::size_t>(y) * g.width + x]);
  }
  return true;
}

bool Explorer::applyUpdate(int x0, int y0, int w, int h, const std::vector<std::int8_t>& data) {
  State& s = *state_;
  if (!ready() || x0 < 0 || y0 < 0 || w < 0 || h < 0 || x0 + w > s.geometry.width() ||
      y0 + h > s.geometry.height() || data.size() != static_cast<std::size_t>(w) * h) {
    return false;
  }
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) s.assign(x0 + x, y0 + y, data[static_cast<std::size_t>(y) * w + x]);
  }
  return true;
}

bool Explorer::ready() const { return state_->map.has_value(); }

bool Explorer::onMap(const Point2& p) const { return ready() && state_->geometry.worldToCell(vec(p)).has_value(); }

CycleResult Explorer::decide(const Point2& robot, double yaw_rad, double time_s) {
  State& s = *state_;
  CycleResult out;
  const std::optional<Cell> cell = s.geometry.worldToCell(vec(robot));
  if (!ready() || !cell) return out;
  if (!s.strategy) s.begin(vec(robot), *cell, yaw_rad, time_s);
  explore::Decision d;
  constexpr int kMaxRetries = 1000;
  for (int i = 0; i < kMaxRetries; ++i) {
    d = s.cycle->decide(*s.strategy, *s.map, *s.planner, vec(robot), *cell, yaw_rad, time_s);
    if (d.outcome != explore::Decision::Outcome::kRetry) break;
  }
  for (const explore::Frontier& f : d.frontiers) {
    std::vector<Point2>& cells = out.frontiers.emplace_back();
    for (const Cell& c : f.cells) cells.push_back(point(s.geometry.cellToWorld(c)));
    out.frontier_goals.push_back(point(s.geometry.cellToWorld(f.goal)));
  }
  out.chosen = d.chosen;
  if (d.outcome == explore::Decision::Outcome::kFinished) {
    out.outcome = CycleResult::Outcome::kFinished;
  } else if (d.outcome == explore::Decision::Outcome::kGoal) {
    out.outcome = CycleResult::Outcome::kGoal;
    out.goal = point(s.geometry.cellToWorld(d.goal));
    s.goal_frontier = d.frontiers[d.chosen].cells;
  }
  if (s.guided != nullptr && s.guided->tour().walk != s.walk) {
    s.walk = s.guided->tour().walk;
    ++s.tour_version;
  }
  return out;
}

void Explorer::blacklistLastGoal() {
  if (state_->cycle) state_->cycle->blacklist(state_->goal_frontier);
}

std::size_t Explorer::lastGoalFrontierCells() const { return state_->goal_frontier.size(); }

int Explorer::decisions() const {
  return state_->decisions_before + (state_->cycle ? state_->cycle->decisions() : 0);
}

std::vector<Point2> Explorer::tourWalk() const {
  std::vector<Point2> out;
  if (state_->guided == nullptr) return out;
  for (const int v : state_->walk) out.push_back(point(state_->guided->graph().nodes()[v].position));
  return out;
}

int Explorer::tourVersion() const { return state_->tour_version; }

GraphDrawing Explorer::graph() const {
  GraphDrawing out;
  const explore::TopoMetricGraph* g = state_->guided != nullptr ? &state_->guided->graph()
                                      : state_->graph ? &*state_->graph : nullptr;
  if (g == nullptr) return out;
  for (const explore::GraphNode& n : g->nodes()) {
    out.nodes.push_back(point(n.position));
    out.explore.push_back(n.label == explore::NodeLabel::kExplore);
  }
  out.edges = g->edgePairs();
  return out;
}

std::string Explorer::summaryJson() const {
  const State& s = *state_;
  nlohmann::json out = {{"decisions", decisions()}};
  if (s.cycle) {
    out["blacklisted_cells"] = s.cycle->blacklisted();
    out["set_aside"] = s.cycle->setAside();
  }
  if (s.strategy) out["strategy"] = s.strategy->toJson();
  return out.dump();
}

}  // namespace hnav::ros_node
