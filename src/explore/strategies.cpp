#include "hnav/explore/strategy.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "hnav/core/grid_search.hpp"

namespace hnav::explore {
namespace {

// Information gain proxy of eq. 3.1: the frontier's length in metres.
double frontierGain(const Frontier& f, double resolution) { return static_cast<double>(f.cells.size()) * resolution; }

}  // namespace

int GreedyFrontier::choose(const DecisionInput& input) {
  int best = -1;
  double best_cost = std::numeric_limits<double>::infinity();
  const double res = input.map.geometry().resolution();
  for (std::size_t i = 0; i < input.frontiers->size(); ++i) {
    const Frontier& f = (*input.frontiers)[i];
    const double cost = frontierCost(weights_, f.distance_m, orientationDifference(input.robot, input.heading_rad,
                                                                                   f.centroid),
                                     frontierGain(f, res), 0.0);
    if (cost < best_cost) {
      best_cost = cost;
      best = static_cast<int>(i);
    }
  }
  return best;
}

TourGuided::TourGuided(TopoMetricGraph graph, const TourGuidedOptions& options)
    : graph_(std::move(graph)), options_(options) {
  visited_.assign(static_cast<std::size_t>(graph_.numNodes()), false);
  frontier_count_.assign(static_cast<std::size_t>(graph_.numNodes()), 0);
}

bool TourGuided::excludedNode(int node) const {
  return node >= 0 && node < graph_.numNodes() && graph_.nodes()[node].label == NodeLabel::kSkip;
}

void TourGuided::updateAssignment(const DecisionInput& input) {
  assigner_->update(input.map);
  last_assignment_s_ = input.time_s;
  for (int v = 0; v < graph_.numNodes(); ++v) {
    if ((graph_.nodes()[v].position - input.robot).norm() <= options_.visit_radius_m) visited_[v] = true;
  }
}

void TourGuided::setTour(ExplorationTour tour, const AllPairsShortestPaths& paths) {
  tour_ = std::move(tour);
  tsp_seconds_ += tour_.tsp_seconds;
  tour_distance_ = tour_.lastVisitDistances(paths, graph_.numNodes());
}

void TourGuided::begin(const DecisionInput& input) {
  const auto& md = input.map.geometry().metadata();
  assigner_ = std::make_unique<FrontierAssigner>(input.map.width(), input.map.height(), md.resolution,
                                                 Eigen::Vector2d(md.origin.x, md.origin.y),
                                                 options_.assignment_resolution_m, graph_.positions());
  updateAssignment(input);
  start_node_ = assigner_->nodeOf(input.robot_cell);
  if (start_node_ < 0) {  // the robot's cell is cut off from every node: take the nearest by straight line
    double best = std::numeric_limits<double>::infinity();
    for (int v = 0; v < graph_.numNodes(); ++v) {
      const double d = (graph_.nodes()[v].position - input.robot).norm();
      if (d < best) best = d, start_node_ = v;
    }
  }
  const AllPairsShortestPaths paths = graph_.completeToClique();
  setTour(planTour(graph_, paths, start_node_, graph_.exploreNodes(), options_.tour), paths);
  initial_tour_ = tour_;
  last_check_s_ = input.time_s;
}

bool TourGuided::checkBlockedEdges(const DecisionInput& input) {
  const GridMask open = assigner_->coarseTraversable(input.map);
  GridSearcher searcher(open);
  const std::vector<Cell>& cells = assigner_->nodeCells();
  const double res = assigner_->coarseResolution();
  bool found = false;
  const std::vector<GraphEdge> edges = graph_.edges();
  for (const GraphEdge& e : edges) {
    const auto path = searcher.aStar(cells[e.a], cells[e.b]);
    const double limit = options_.blocked_detour_factor * e.length_m + options_.blocked_detour_slack_m;
    if (!path || path->length_cells * res > limit) {
      graph_.removeEdge(e.a, e.b);
      blocked_.emplace_back(e.a, e.b);
      found = true;
    }
  }
  return found;
}

void TourGuided::replan(const DecisionInput& input) {
  // Step 3: keep explore-nodes not yet visited or still holding frontiers; v_r is the robot's current node.
  int current = assigner_->nodeOf(input.robot_cell);
  if (current < 0) current = start_node_;
  // A node the robot never came near but whose own position it has already observed, with no frontier left,
  // is as done as a visited one: keeping it would route the new tour through explored space for nothing.
  std::vector<int> remaining;
  for (const int v : graph_.exploreNodes()) {
    const std::optional<Cell> cell = input.map.geometry().worldToCell(graph_.nodes()[v].position);
    const bool seen = cell && !input.map.isUnknown(*cell);
    if ((!visited_[v] && !seen) || frontier_count_[v] > 0) remaining.push_back(v);
  }
  ExplorationTour tour = replanTour(graph_, current, start_node_, remaining, options_.tour);
  setTour(std::move(tour), graph_.completeToClique());
  ++replans_;
}

void TourGuided::prepare(const DecisionInput& input) {
  if (input.time_s - last_assignment_s_ >= options_.assignment_period_s - 1e-9) updateAssignment(input);
  if (options_.replan && input.time_s - last_check_s_ >= options_.blocked_check_period_s) {
    last_check_s_ = input.time_s;
    if (checkBlockedEdges(input)) replan(input);
  }
}

int TourGuided::choose(const DecisionInput& input) {
  std::fill(frontier_count_.begin(), frontier_count_.end(), 0);
  for (const Frontier& f : *input.frontiers) {
    if (f.node >= 0) ++frontier_count_[f.node];
  }
  int best = -1;
  double best_cost = std::numeric_limits<double>::infinity();
  const double res = input.map.geometry().resolution();
  for (std::size_t i = 0; i < input.frontiers->size(); ++i) {
    const Frontier& f = (*input.frontiers)[i];
    if (excludedNode(f.node)) continue;
    // Nodes off the tour (or unassigned frontiers) come after the whole tour.
    const double d = (f.node >= 0 && tour_distance_[f.node] >= 0.0) ? tour_distance_[f.node] : tour_.length_m;
    const double cost = frontierCost(options_.weights, f.distance_m,
                                     orientationDifference(input.robot, input.heading_rad, f.centroid),
                                     frontierGain(f, res), d);
    if (cost < best_cost) {
      best_cost = cost;
      best = static_cast<int>(i);
    }
  }
  return best;
}

nlohmann::json TourGuided::toJson() const {
  nlohmann::json blocked = nlohmann::json::array();
  for (const auto& [a, b] : blocked_) blocked.push_back({graph_.nodes()[a].id, graph_.nodes()[b].id});
  return {{"start_node", start_node_ >= 0 ? graph_.nodes()[start_node_].id : -1},
          {"initial_tour", initial_tour_.toJson()},
          {"tour", tour_.toJson()},
          {"replans", replans_},
          {"blocked_edges", blocked},
          {"tsp_seconds", tsp_seconds_}};
}

}  // namespace hnav::explore
