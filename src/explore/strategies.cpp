#include "hnav/explore/strategy.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <future>

#include "hnav/core/error.hpp"
#include "hnav/core/grid_search.hpp"
#include "hnav/explore/map_metric.hpp"
#include "hnav/explore/node_anchor.hpp"

namespace hnav::explore {
namespace {

// Information gain proxy of eq. 3.1: the frontier's length in metres.
double frontierGain(const Frontier& f, double resolution) { return static_cast<double>(f.cells.size()) * resolution; }

}  // namespace

GreedyFrontier::GreedyFrontier(const FrontierCostWeights& weights) : weights_(weights) {
  requireValid(weights, "greedy weights");
}

bool TourGuidedOptions::isValid(std::string* why) const {
  std::string inner;
  if (!weights.isValid(&inner) || !tour.isValid(&inner)) {
    if (why != nullptr) *why = inner;
    return false;
  }
  if (map_metric && map_shortcuts) {
    if (why != nullptr) *why = "map_metric and map_shortcuts exclude each other";
    return false;
  }
  return checkRange(assignment_resolution_m, 0.0, 100.0, "assignment_resolution_m", why, true) &&
         checkRange(assignment_period_s, 0.0, 1e6, "assignment_period_s", why, true) &&
         checkRange(blocked_check_period_s, 0.0, 1e6, "blocked_check_period_s", why, true) &&
         checkRange(blocked_detour_factor, 1.0, 1e6, "blocked_detour_factor", why) &&
         checkRange(blocked_detour_slack_m, 0.0, 1e6, "blocked_detour_slack_m", why) &&
         checkRange(visit_radius_m, 0.0, 1e6, "visit_radius_m", why) &&
         checkRange(replan_margin, 0.0, 1.0, "replan_margin", why) &&
         checkRange(replan_period_s, 0.0, 1e6, "replan_period_s", why) &&
         checkRange(passing_detour_m, 0.0, 1e6, "passing_detour_m", why) &&
         checkRange(correction_batch_s, 0.0, 1e6, "correction_batch_s", why) &&
         checkRange(map_metric_band_m, 0.0, 1e6, "map_metric_band_m", why) &&
         (greedy_fallback_ratio == 0.0 || checkRange(greedy_fallback_ratio, 1.0, 1e6, "greedy_fallback_ratio", why)) &&
         checkRange(greedy_fallback_floor_m, 0.0, 1e6, "greedy_fallback_floor_m", why) &&
         checkRange(anchor_radius_m, 0.0, 1e3, "anchor_radius_m", why) &&
         checkRange(wall_side_radius_m, 0.0, 1e3, "wall_side_radius_m", why) &&
         checkRange(declared_noise_m, 0.0, 1e3, "declared_noise_m", why) &&
         checkRange(replan_margin_per_noise, 0.0, 1.0, "replan_margin_per_noise", why) &&
         checkRange(detour_slack_per_noise, 0.0, 1e3, "detour_slack_per_noise", why) &&
         (map_metric_sketch_factor == 0.0 ||
          checkRange(map_metric_sketch_factor, 1.0, 1e6, "map_metric_sketch_factor", why));
}

double TourGuidedOptions::effectiveReplanMargin() const {
  return std::max(replan_margin, std::min(0.5, replan_margin + replan_margin_per_noise * declared_noise_m));
}

double TourGuidedOptions::effectiveDetourSlack() const {
  return blocked_detour_slack_m + detour_slack_per_noise * declared_noise_m;
}

double TourGuidedOptions::effectiveWallSideRadius() const {
  return wall_side_radius_m > 0.0 ? wall_side_radius_m + declared_noise_m : 0.0;
}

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
  requireValid(options_, "tour-guided options");
  visited_.assign(static_cast<std::size_t>(graph_.numNodes()), false);
  frontier_count_.assign(static_cast<std::size_t>(graph_.numNodes()), 0);
  left_done_.assign(static_cast<std::size_t>(graph_.numNodes()), false);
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
  node_distance_ = paths.distance;
  progress_m_ = -1.0;  // recomputed at the next choice, for the new tour
  completed_.assign(static_cast<std::size_t>(graph_.numNodes()), false);
  deferral_.assign(static_cast<std::size_t>(graph_.numNodes()), Deferral{});
}

double TourGuided::effectiveTourDistance(const Frontier& f) {
  const int node = f.node;
  if (node < 0 || tour_distance_[node] < 0.0) return tour_.length_m;  // off the tour: after the whole tour
  const double d = tour_distance_[node];
  if (!options_.defer_overdue || d >= progress_m_) return d;
  Deferral& later = deferral_[node];
  if (later.d_m < 0.0) {  // the graph-nearest node whose last visit is still ahead (ties: the earlier one)
    later = {tour_.length_m, std::numeric_limits<double>::infinity()};
    for (int u = 0; u < graph_.numNodes(); ++u) {
      const double du = tour_distance_[u];
      if (du < progress_m_) continue;
      const double gap = node_distance_(node, u);
      if (gap < later.gap_m || (gap == later.gap_m && du < later.d_m)) later = {du, gap};
    }
  }
  // Cheapest insertion: now, from where the robot stands, or from that node when the tour gets there.
  const double from_node = assigner_->distanceOf(f.goal) + later.gap_m;
  return f.distance_m <= from_node ? progress_m_ : later.d_m;
}

void TourGuided::begin(const DecisionInput& input) {
  const auto& md = input.map.geometry().metadata();
  const bool reference_positions = reference_ && oracle_ == NoiseOracle::kNodePositions;
  assigner_ = std::make_unique<FrontierAssigner>(input.map.width(), input.map.height(), md.resolution,
                                                 Eigen::Vector2d(md.origin.x, md.origin.y),
                                                 options_.assignment_resolution_m,
                                                 reference_positions ? reference_->positions() : graph_.positions());
  drawn_edges_ = graph_.edges();
  drawn_cells_ = assigner_->nodeCells();  // before the first update: the drawn positions' cells
  updateAssignment(input);
  wall_snapped_.assign(static_cast<std::size_t>(graph_.numNodes()), false);
  if (options_.wall_side_radius_m > 0.0) snapNodesToWallSide(input);
  start_node_ = assigner_->nodeOf(input.robot_cell);
  if (start_node_ < 0) {  // the robot's cell is cut off from every node: take the nearest by straight line
    double best = std::numeric_limits<double>::infinity();
    for (int v = 0; v < graph_.numNodes(); ++v) {
      const double d = (graph_.nodes()[v].position - input.robot).norm();
      if (d < best) best = d, start_node_ = v;
    }
  }
  if (options_.map_shortcuts) {
    known_path_m_ = Eigen::MatrixXd::Constant(graph_.numNodes(), graph_.numNodes(), std::numeric_limits<double>::infinity());
    GridSearcher searcher = observedFreeSearcher(input.map);
    refreshShortcuts(searcher, 0, graph_.numNodes());
  }
  if (options_.map_metric && options_.map_metric_band_m > 0.0) {
    band_ = sketchBand(graph_, input.map.geometry(), assigner_->factor(), assigner_->coarseWidth(),
                       assigner_->coarseHeight(), options_.map_metric_band_m);
  }
  if (reference_ && oracle_ == NoiseOracle::kFirstTour) return planFirstTourOnReference(input);
  std::vector<int> all(static_cast<std::size_t>(graph_.numNodes()));
  for (int v = 0; v < graph_.numNodes(); ++v) all[static_cast<std::size_t>(v)] = v;
  const TopoMetricGraph planning =
      options_.map_metric ? mapMetricGraph(graph_, mapNodeDistances(metricMask(input.map),
                                                                    assigner_->nodeCells(), all,
                                                                    assigner_->coarseResolution()),
                                       options_.map_metric_sketch_factor)
                          : planningGraph();
  const AllPairsShortestPaths paths = planning.completeToClique();
  setTour(planTour(planning, paths, start_node_, planning.exploreNodes(), options_.tour), paths);
  initial_tour_ = tour_;
  last_check_s_ = last_replan_s_ = input.time_s;
}

bool TourGuided::anchorNodesOnMap(const DecisionInput& input) {
  const AnchorRule rule{options_.anchor_radius_m, options_.blocked_detour_factor, options_.effectiveDetourSlack(),
                        assigner_->coarseResolution()};
  const std::vector<Cell> cells = assigner_->nodeCells();
  const std::vector<Cell> anchored =
      anchorNodes(assigner_->coarseTraversable(input.map), drawn_cells_, cells, drawn_edges_, rule);
  bool moved = false;
  for (int v = 0; v < graph_.numNodes(); ++v) {
    if (anchored[v] == cells[v]) continue;
    const Eigen::Vector2d at = assigner_->coarseCentre(anchored[v]);
    assigner_->moveNode(v, at);
    graph_.setPosition(v, at);
    ++anchor_moves_;
    moved = true;
  }
  if (moved) updateAssignment(input);
  return moved;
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
    const double limit = options_.blocked_detour_factor * e.length_m + options_.effectiveDetourSlack();
    if (!path || path->length_cells * res > limit) obstructed_nodes_.insert(obstructed_nodes_.end(), {e.a, e.b});
    if (!path) {
      graph_.removeEdge(e.a, e.b);
      blocked_.emplace_back(e.a, e.b);
      found = true;
    } else if (path->length_cells * res > limit) {
      // Step 1, "correct the user's graph": the passage is much longer than drawn (a node sits in the wrong
      // room, or the door is shut and the way round leads elsewhere). Its length becomes the observed one; where
      // the way round passes other nodes this changes no shortest path, just as removing the edge would.
      graph_.removeEdge(e.a, e.b);
      if (options_.correct_long_edges) {
        graph_.addEdge(e.a, e.b, path->length_cells * res);
        corrected_.emplace_back(e.a, e.b);
      } else {
        blocked_.emplace_back(e.a, e.b);
      }
      found = true;
    }
  }
  if (found && options_.refresh_edge_lengths) {
    for (const GraphEdge& e : std::vector<GraphEdge>(graph_.edges())) {
      const auto path = searcher.aStar(cells[e.a], cells[e.b]);
      if (!path) continue;
      graph_.removeEdge(e.a, e.b);
      graph_.addEdge(e.a, e.b, path->length_cells * res);
    }
  }
  return found;
}

void TourGuided::replan(const DecisionInput& input, bool background) {
  // Step 3: keep explore-nodes not yet visited or still holding frontiers; v_r is the robot's current node.
  int current = assigner_->nodeOf(input.robot_cell);
  if (current < 0) current = start_node_;
  // A node the robot never came near but whose own position it has already observed, with no frontier left,
  // is as done as a visited one: keeping it would route the new tour through explored space for nothing.
  std::vector<int> remaining;
  for (const int v : graph_.exploreNodes()) {
    if (!seenWithoutFrontiers(v, input.map)) remaining.push_back(v);
  }
  // Without a period, re-plans are rare (blocked edges): every shortcut is searched now, on today's map.
  if (options_.map_shortcuts && options_.replan_period_s <= 0.0) {
    GridSearcher searcher = observedFreeSearcher(input.map);
    refreshShortcuts(searcher, 0, graph_.numNodes());
  }
  // Everything the solve needs is copied, so it may run on a worker thread while the robot goes on.
  int target = committedTarget(current, remaining);
  if (options_.release_blocked_target &&
      std::find(obstructed_nodes_.begin(), obstructed_nodes_.end(), target) != obstructed_nodes_.end()) {
    target = -1;
  }
  obstructed_nodes_.clear();
  // Under map_metric the searches from the nodes still on the tour run with the solve, on a copy of the grid.
  std::vector<int> sources = remaining;
  sources.insert(sources.end(), {current, start_node_});
  if (target >= 0) sources.push_back(target);
  std::sort(sources.begin(), sources.end());
  sources.erase(std::unique(sources.begin(), sources.end()), sources.end());
  auto solve = [sketch = options_.map_metric ? graph_ : planningGraph(),
                mask = options_.map_metric ? metricMask(input.map) : GridMask(),
                cells = assigner_->nodeCells(), cell_m = assigner_->coarseResolution(), sources, current, target,
                start = start_node_, remaining, previous = tour_.order, options = options_]() {
    const TopoMetricGraph planning =
        options.map_metric ? mapMetricGraph(sketch, mapNodeDistances(mask, cells, sources, cell_m),
                                            options.map_metric_sketch_factor)
                           : sketch;
    PendingReplan out;
    out.tour = replanTourVia(planning, current, target, start, remaining, options.tour);
    const double margin = options.effectiveReplanMargin();
    if (margin > 0.0) {
      ExplorationTour kept = continueTour(planning, current, start, previous, remaining, options.tour);
      if (out.tour.length_m >= (1.0 - margin) * kept.length_m) {
        kept.tsp_seconds = out.tour.tsp_seconds;
        out.tour = std::move(kept);
        out.kept_order = true;
      }
    }
    out.paths = planning.completeToClique();
    return out;
  };
  if (background) pending_ = std::async(std::launch::async, std::move(solve));
  else adopt(solve(), input.robot);
}

void TourGuided::adopt(PendingReplan replanned, const Eigen::Vector2d& robot) {
  replans_kept_ += replanned.kept_order ? 1 : 0;
  const int current = replanned.tour.order.empty() ? -1 : replanned.tour.order.front();
  const int before = nextTarget(current);
  setTour(std::move(replanned.tour), replanned.paths);
  const int after = nextTarget(current);
  if (before >= 0 && after >= 0 && before != after &&
      (graph_.nodes()[before].position - robot).dot(graph_.nodes()[after].position - robot) < 0.0) {
    ++reversals_;
  }
  ++replans_;
}

int TourGuided::committedTarget(int current, const std::vector<int>& remaining) const {
  if (!options_.commit_to_target || progress_m_ < 0.0) return -1;
  int target = -1;
  for (int v = 0; v < graph_.numNodes(); ++v) {
    if (v == current || completed_[v] || tour_distance_[v] < 0.0) continue;
    if (target < 0 || tour_distance_[v] < tour_distance_[target]) target = v;
  }
  if (target < 0 || std::find(remaining.begin(), remaining.end(), target) == remaining.end()) return -1;
  return target;
}

GridMask TourGuided::metricMask(const LogOddsMap& map) const {
  GridMask open = assigner_->coarseTraversable(map);
  if (band_.width() > 0) closeUnknownOutsideBand(open, map, band_, assigner_->factor());
  return open;
}

GridSearcher TourGuided::observedFreeSearcher(const LogOddsMap& map) const {
  // Coarse cells with no occupied fine cell and at least one observed one (a laser ray crossed them; at 8 m
  // the rays of a 360-beam scan are 0.14 m apart, so most fine cells in between stay unknown): known free.
  GridMask open = assigner_->coarseTraversable(map);
  for (int cy = 0; cy < open.height(); ++cy) {
    for (int cx = 0; cx < open.width(); ++cx) {
      if (!coarseCellObserved(map, cx, cy, assigner_->factor())) open(cx, cy) = 0;
    }
  }
  return GridSearcher(open);
}

void TourGuided::refreshShortcuts(GridSearcher& searcher, int first, int count) {
  const std::vector<Cell>& cells = assigner_->nodeCells();
  const double res = assigner_->coarseResolution();
  const int n = graph_.numNodes();
  for (int i = 0; i < count; ++i) {
    const int a = first + i;
    known_path_m_.row(a).setConstant(std::numeric_limits<double>::infinity());
    if (!searcher.traversable(cells[a])) continue;
    const Cell source[1] = {cells[a]};
    searcher.computeField(source);
    for (int b = 0; b < n; ++b) known_path_m_(a, b) = searcher.fieldDistance(cells[b]) * res;
  }
}

void TourGuided::spreadShortcutRefresh(const DecisionInput& input) {
  // One slice of nodes per decision between two re-plans (decisions come every assignment_period_s or more
  // often), so that every node's search was redone within the period.
  const int n = graph_.numNodes();
  const int decisions = std::max(1, static_cast<int>(std::floor(options_.replan_period_s / options_.assignment_period_s)) - 1);
  const int slice = std::min(n, (n + decisions - 1) / decisions);
  if (next_shortcut_node_ == 0 || !round_searcher_) round_searcher_.emplace(observedFreeSearcher(input.map));
  const int count = std::min(slice, n - next_shortcut_node_);
  refreshShortcuts(*round_searcher_, next_shortcut_node_, count);
  next_shortcut_node_ = (next_shortcut_node_ + count) % n;
}

TopoMetricGraph TourGuided::planningGraph() const {
  if (!options_.map_shortcuts) return graph_;
  TopoMetricGraph out = graph_;
  const AllPairsShortestPaths sketch = graph_.completeToClique();
  for (int a = 0; a < graph_.numNodes(); ++a) {
    for (int b = a + 1; b < graph_.numNodes(); ++b) {
      // Rows searched at different times: the later search saw more free space, so the shorter one holds.
      const double known = std::min(known_path_m_(a, b), known_path_m_(b, a));
      if (std::isfinite(known) && (!sketch.reachable(a, b) || known < sketch.distance(a, b))) out.addEdge(a, b, known);
    }
  }
  return out;
}

void TourGuided::prepare(const DecisionInput& input) {
  // The decision after a background re-plan takes its tour, whatever time the solve took: the same run whatever
  // the machine's load.
  if (pending_.valid()) adopt(pending_.get(), input.robot);
  if (input.time_s - last_assignment_s_ >= options_.assignment_period_s - 1e-9) updateAssignment(input);
  if (options_.replan && input.time_s - last_check_s_ >= options_.blocked_check_period_s) {
    last_check_s_ = input.time_s;
    // A moved node is a correction of the person's graph like a lengthened edge: the next re-plan (batched
    // with the edge corrections) solves the tour from where the nodes now are.
    if (options_.anchor_radius_m > 0.0 && anchorNodesOnMap(input)) correction_pending_ = true;
    if (options_.wall_side_radius_m > 0.0 && snapNodesToWallSide(input)) correction_pending_ = true;
    if (checkBlockedEdges(input)) correction_pending_ = true;
  }
  const bool corrected =
      correction_pending_ && input.time_s - last_correction_replan_s_ >= options_.correction_batch_s - 1e-9;
  bool due = corrected;
  if (options_.replan_period_s > 0.0 && input.time_s - last_replan_s_ >= options_.replan_period_s) due = true;
  if (due) {
    last_replan_s_ = input.time_s;
    if (corrected) last_correction_replan_s_ = input.time_s;
    correction_pending_ = false;  // the re-plan is solved on the graph with every correction so far
    // A periodic re-plan is solved in the background and taken at the next decision; a graph correction at once
    // unless its searches are part of the solve (map_metric).
    replan(input, options_.replan_in_background && (!corrected || options_.map_metric));
  } else if (options_.map_shortcuts && options_.replan_period_s > 0.0) {
    spreadShortcutRefresh(input);
  }
}

bool TourGuided::seenWithoutFrontiers(int node, const LogOddsMap& map) const {
  if (frontier_count_[node] > 0) return false;
  if (visited_[node]) return true;
  const std::optional<Cell> cell = map.geometry().worldToCell(graph_.nodes()[node].position);
  return cell && !map.isUnknown(*cell);
}

void TourGuided::updateProgress(const DecisionInput& input) {
  // A node is completed once it was visited or seen with no frontier left (it stays so when new frontiers turn
  // up there later); the robot is as far along the tour as the d of the first node not completed.
  double progress = tour_.length_m;
  for (int v = 0; v < graph_.numNodes(); ++v) {
    if (tour_distance_[v] < 0.0) continue;
    if (!completed_[v] && seenWithoutFrontiers(v, input.map)) completed_[v] = true;
    if (!completed_[v]) progress = std::min(progress, tour_distance_[v]);
  }
  if (progress != progress_m_) {
    progress_m_ = progress;
    std::fill(deferral_.begin(), deferral_.end(), Deferral{});
  }
}

int TourGuided::choose(const DecisionInput& input) {
  std::fill(frontier_count_.begin(), frontier_count_.end(), 0);
  for (const Frontier& f : *input.frontiers) {
    if (f.node >= 0) ++frontier_count_[f.node];
  }
  updateProgress(input);
  countRevisit(input);
  if (last_robot_) passing_.travelled_m += (input.robot - *last_robot_).norm();
  last_robot_ = input.robot;
  const double res = input.map.geometry().resolution();
  const std::vector<Frontier>& frontiers = *input.frontiers;
  // Nodes off the tour (or unassigned frontiers) come after the whole tour; overdue nodes wait (defer_overdue).
  std::vector<double> d(frontiers.size(), 0.0);
  for (std::size_t i = 0; i < frontiers.size(); ++i) d[i] = effectiveTourDistance(frontiers[i]);
  const auto cheapest = [&] {
    int best = -1;
    double best_cost = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < frontiers.size(); ++i) {
      const Frontier& f = frontiers[i];
      if (excludedNode(f.node)) continue;
      const double cost = frontierCost(options_.weights, f.distance_m,
                                       orientationDifference(input.robot, input.heading_rad, f.centroid),
                                       frontierGain(f, res), d[i]);
      if (cost < best_cost) {
        best_cost = cost;
        best = static_cast<int>(i);
      }
    }
    return best;
  };
  int best = cheapest();
  if (options_.passing_detour_m > 0.0 && best >= 0) {
    takePassingFrontiers(input, d, best);
    best = cheapest();
  }
  return options_.greedy_fallback_ratio > 0.0 && best >= 0 ? greedyFallback(input, best) : best;
}

nlohmann::json TourGuided::toJson() const {
  nlohmann::json blocked = nlohmann::json::array();
  for (const auto& [a, b] : blocked_) blocked.push_back({graph_.nodes()[a].id, graph_.nodes()[b].id});
  nlohmann::json corrected = nlohmann::json::array();
  for (const auto& [a, b] : corrected_) corrected.push_back({graph_.nodes()[a].id, graph_.nodes()[b].id});
  return {{"start_node", start_node_ >= 0 ? graph_.nodes()[start_node_].id : -1},
          {"initial_tour", initial_tour_.toJson()},
          {"tour", tour_.toJson()},
          {"replans", replans_},
          {"replans_kept_order", replans_kept_},
          {"reversals", reversals_},
          {"revisits", revisits_},
          {"blocked_edges", blocked},
          {"lengthened_edges", corrected},
          {"anchor_moves", anchor_moves_},
          {"wall_side_moves", wall_side_moves_},
          {"tsp_seconds", tsp_seconds_}};
}

}  // namespace hnav::explore
