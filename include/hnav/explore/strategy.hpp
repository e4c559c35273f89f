#pragma once
/// @file
/// Exploration strategies behind one small interface (OMPL style): the simulator detects frontiers, measures
/// path distances and executes motion; a strategy only assigns frontiers to graph nodes (if it uses a graph) and
/// picks the next frontier. GreedyFrontier is the ROS exploration stack's nearest-frontier baseline (eq. 3.1
/// without information gain); TourGuided is the TSP-guided strategy of ch. 3.3.

#include <future>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "hnav/core/grid_search.hpp"
#include "hnav/explore/frontier.hpp"
#include "hnav/explore/laser.hpp"
#include "hnav/explore/noise_oracle.hpp"
#include "hnav/explore/topo_metric_graph.hpp"
#include "hnav/explore/tour.hpp"

namespace hnav::explore {

/// What a strategy sees at each decision.
struct DecisionInput {
  const LogOddsMap& map;                  ///< the robot's current map
  Eigen::Vector2d robot;                  ///< metres
  Cell robot_cell;
  double heading_rad = 0.0;               ///< direction of the last motion
  double time_s = 0.0;                    ///< simulated time since the start
  const std::vector<Frontier>* frontiers = nullptr;  ///< set for choose(): reachable, non-blacklisted frontiers
};

/// One exploration strategy; the simulator calls begin() once after the first scan, then per decision
/// prepare(), assigner() (to split frontiers by node) and choose().
class ExplorationStrategy {
 public:
  virtual ~ExplorationStrategy() = default;
  /// "greedy" or "tsp".
  virtual std::string name() const = 0;
  /// Called once after the first scan at the start pose.
  virtual void begin(const DecisionInput& input) = 0;
  /// Called at each decision before frontiers are detected (updates assignments, re-plans).
  virtual void prepare(const DecisionInput& input) = 0;
  /// The assignment of map cells to graph nodes; nullptr when the strategy uses no graph.
  virtual const FrontierAssigner* assigner() const = 0;
  /// True when frontiers of this node must be left alone (skip-nodes: blacklisted).
  virtual bool excludedNode(int node) const = 0;
  /// Index into *input.frontiers of the frontier to explore next, or -1 when none is acceptable.
  virtual int choose(const DecisionInput& input) = 0;
  /// Strategy-specific results for the summary (tour, re-plans …).
  virtual nlohmann::json toJson() const = 0;
};

/// Nearest frontier by path length (α1 · distance + α2 · orientation − α3 · gain; α4 unused).
class GreedyFrontier final : public ExplorationStrategy {
 public:
  /// Throws InputError when !weights.isValid().
  explicit GreedyFrontier(const FrontierCostWeights& weights = {});
  std::string name() const override { return "greedy"; }
  void begin(const DecisionInput&) override {}
  void prepare(const DecisionInput&) override {}
  const FrontierAssigner* assigner() const override { return nullptr; }
  bool excludedNode(int) const override { return false; }
  int choose(const DecisionInput& input) override;
  nlohmann::json toJson() const override { return nlohmann::json::object(); }

 private:
  FrontierCostWeights weights_;
};

/// Options of the TSP-guided strategy.
struct TourGuidedOptions {
  FrontierCostWeights weights;             ///< eq. 3.1 weights and α4
  TourOptions tour;                        ///< closed or open tour, TSP solver options
  double assignment_resolution_m = 0.15;   ///< coarse grid of the frontier assignment (ch. 3.4.4)
  double assignment_period_s = 1.0;        ///< the assignment is recomputed at this period (1 Hz)
  bool replan = true;                      ///< re-plan when a graph edge turns out blocked (ch. 3.3.5)
  double blocked_check_period_s = 5.0;     ///< how often edges are checked against the map
  double blocked_detour_factor = 2.0;      ///< edge blocked when the map path > factor · length + slack
  double blocked_detour_slack_m = 1.0;
  /// An edge whose observed path exceeds that limit gets the observed length (true) instead of being removed;
  /// edges with no path at all are always removed.
  bool correct_long_edges = true;
  double visit_radius_m = 1.0;             ///< a node counts as visited when the robot came this close
  /// A frontier whose node the tour has already passed for the last time (it appeared or was re-assigned late)
  /// is inserted where it is cheapest: explored with the current node's frontiers when the robot is nearer to
  /// it than the graph-nearest node still ahead on the tour is, else it takes that node's d. false: d stays the
  /// past last visit, so the robot turns back at once (eq. 3.3 read literally).
  bool defer_overdue = true;
  /// After the graph was corrected, the re-planned tour replaces the current order only when it is shorter than
  /// continuing that order on the corrected graph by this fraction of the latter (so a small gain never turns
  /// the robot round); otherwise the current order goes on with the corrected distances. 0 (with no declared
  /// noise, declared_noise_m = 0): always the new tour (ch. 3.3.5 as written); the margin in use is
  /// effectiveReplanMargin(), which adds replan_margin_per_noise per metre of declared noise. Default 0.05
  /// (tuning set, session 15: +0.4 points at σ = 0, +1.8 at σ = 1 m).
  double replan_margin = 0.05;
  /// When a re-plan is due, every edge first gets the length of its path on the map as known so far (A* on
  /// the assignment grid, unknown cells free, known walls blocked) instead of the sketch's straight line, so
  /// the new tour is solved on the walks the robot will drive.
  bool refresh_edge_lengths = false;
  /// The tour (at the start and at every re-plan) is solved on the sketch's graph plus, between any two nodes
  /// joined by a path through space the robot has already observed to be free, that path's length when it is
  /// shorter: the map where it is known, the sketch where it is not (an open hall is crossed straight, however
  /// the person drew its lines). Off by default: with the periodic re-plan it let some runs re-plan without end
  /// (docs/benchmarks.md, explore bench-suite).
  bool map_shortcuts = false;
  /// Besides the re-plans for blocked edges, re-plan at this period (simulated seconds) on what the map shows
  /// by then (with map_shortcuts), taking the new tour under the replan_margin rule. 0: never (the default, see
  /// map_shortcuts). With a period, the shortcuts' path searches (one per node) are spread over the decisions
  /// between two re-plans, a slice of nodes each, on the free space observed when that round began, so no
  /// decision does them all; each is at most two periods old when the tour is solved (the known free space only
  /// grows, so an old one is at worst a little long).
  double replan_period_s = 0.0;
  /// A re-planned tour first goes to the node the robot is working towards (the first node of the current tour
  /// not yet visited or seen with no frontier left) and orders only the rest anew, so the robot keeps its target
  /// until it is done instead of turning round whenever the region it stands in, and with it the tour's start,
  /// changes. false: each re-plan orders every remaining node from the current one (ch. 3.3.5 as written),
  /// which can flip between two near-equal tours without end.
  bool commit_to_target = true;
  /// A periodic re-plan's TSP is solved on a worker thread from a copy of what it needs and its tour taken at
  /// the next decision (so the run does not depend on how long the solve took), keeping the exact solve of up
  /// to some 50 nodes off the decision cycle. Re-plans for blocked or lengthened edges are solved at once.
  bool replan_in_background = true;
  /// "The robot may explore the frontier at any time when passing by that node" (ch. 3.3.4): a frontier of a
  /// node later on the tour is explored now, as if it belonged to the node the tour is at, when going there
  /// first lengthens the way to the frontier the tour would pick by at most this many metres (path through
  /// the map as known, unknown as free). So a room seen from its door on the way is done then and not visited
  /// again later, while the tour still decides where the robot heads. 0: the tour's order strictly.
  double passing_detour_m = 0.0;
  /// A blocked or lengthened edge at the node a re-plan would commit to releases that commitment, so the new
  /// tour may order that node like any other (the way to it has just turned out longer than planned).
  bool release_blocked_target = true;
  /// The tour (at the start and at every re-plan) is solved on node-to-node path lengths over the map known by
  /// then, unknown cells free and known walls blocked (explore/map_metric.hpp: one search per node still on the
  /// tour, on the assignment grid), instead of on the sketch's straight lines: an unseen hall costs its straight
  /// crossing, a wall once seen is walked round; the sketch's edges remain only between nodes the map cannot
  /// join. A re-plan's searches run with its solve on the worker thread (replan_in_background), re-plans for
  /// obstructed edges included. Cannot be combined with map_shortcuts (which needs it off).
  bool map_metric = true;
  /// Under map_metric, the cost between two nodes is the sketch's shortest path between them bounded to
  /// [map path, factor · map path] (0: the map path alone; else ≥ 1): the person's lines still say which
  /// unseen walls lie between rooms, the map caps how far a zigzag across open space can mislead.
  double map_metric_sketch_factor = 2.0;
  /// Under map_metric, unknown space counts as free only within this many metres of a node or line of the
  /// sketch (map_metric.hpp sketchBand); space seen free counts anywhere. Unknown space far from every line is
  /// most likely outside the building, e.g. the gap between two wings, which the tour would otherwise hop
  /// across. 0: every unknown cell is free (as without the band).
  double map_metric_band_m = 3.0;
  /// Edge corrections (edges found blocked or lengthened) within this many simulated seconds of the last
  /// re-plan that corrections caused wait, and one re-plan takes them all when the time is up: a sketch whose
  /// nodes are a metre off is corrected edge by edge as the walls come into view, and a re-plan at each check
  /// re-orders the tour again and again. The first correction re-plans at once. 0: every check that corrects an
  /// edge re-plans at once (ch. 3.3.5 as written).
  double correction_batch_s = 60.0;
  /// A safeguard against the tour leading far astray: when the frontier the tour picks is more than this many
  /// times farther (path distance) than greedy's pick, greedy's pick is taken instead, so no single choice can
  /// cost much more than greedy's would (a room's frontier left for a later node while the robot stands in it, a
  /// 30 m leg round a ring past nearer work). 0: off; else ≥ 1. Default 3 (tuning set, session 17, 6 starts:
  /// +0.6 points at σ = 0 and +1.5 at σ = 1 m, buildings below −3 % 3 → 2 and 4 → 2).
  double greedy_fallback_ratio = 3.0;
  /// greedy_fallback_ratio measures against at least this distance (metres), so that a frontier at the robot's
  /// feet does not make every other choice a detour.
  double greedy_fallback_floor_m = 2.0;
  /// At every edge check, a node at least half of whose drawn lines the map contradicts (their path from its
  /// cell is missing or longer than the blocked test allows) moves to the cell within this many metres of its
  /// drawn position where the most of its lines are walkable as drawn (explore/node_anchor.hpp), before the
  /// edges are corrected: the frontier assignment, the edge checks, the visits and the map metric then use it.
  /// A node drawn a metre off, in a wall or the next room, goes back where its lines agree; a move counts as a
  /// correction of the graph (re-planned under correction_batch_s). 0: off.
  double anchor_radius_m = 0.0;
  /// The wall-side rule (explore/node_anchor.hpp wallSideCells): a node with two or more drawn lines, more than
  /// half of which reach it through a wall seen within this many metres of it (plus declared_noise_m), was drawn
  /// across that wall, e.g. a hall's door node a metre into the room; it moves to the free side its lines come
  /// from, once, at the first tour (walls of the first scan) or at an edge check (a move is a graph correction,
  /// re-planned under correction_batch_s). 0: off, the default (tuning set, session 16: 1 m is level at σ = 0 and
  /// loses 0.3 points at σ = 1 m, its moves re-plan the wings).
  double wall_side_radius_m = 0.0;
  /// How far off (metres, one standard deviation per coordinate) the user declares the sketch's node positions
  /// may be; 0: no noise declared. The two *_per_noise fields scale with it, so a rougher sketch makes the
  /// strategy trust what a node's misplacement alone explains less: with 0 they change nothing.
  double declared_noise_m = 0.0;
  /// Added to replan_margin per metre of declared_noise_m (the sum capped at 0.5): at σ = 1 m most edge
  /// corrections are the nodes' own displacement, and a re-plan on them re-orders a tour that was right, so the
  /// new tour must beat the current order by more the rougher the sketch. Default 0.05 (so 0.1 at 1 m declared;
  /// tuning set, session 15: +0.5 points at σ = 1 m over 0.05 flat).
  double replan_margin_per_noise = 0.05;
  /// Added to blocked_detour_slack_m per metre of declared_noise_m: a drawn line whose ends may each be σ off can
  /// be that much longer on the map without being wrong.
  double detour_slack_per_noise = 0.0;

  /// replan_margin + replan_margin_per_noise · declared_noise_m, at most 0.5 (or replan_margin when that is more).
  double effectiveReplanMargin() const;
  /// blocked_detour_slack_m + detour_slack_per_noise · declared_noise_m.
  double effectiveDetourSlack() const;
  /// wall_side_radius_m + declared_noise_m when the rule is on, else 0.
  double effectiveWallSideRadius() const;

  /// True when every field is in range (weights and tour valid, periods and resolution > 0, detour factor ≥ 1,
  /// not both map_metric and map_shortcuts); otherwise false with the reason in *why. TourGuided's constructor throws InputError when false.
  bool isValid(std::string* why) const;
};

/// The TSP-guided exploration of ch. 3.3: frontiers assigned to nodes, cost + α4 · d to the node's last visit.
class TourGuided final : public ExplorationStrategy {
 public:
  /// Throws InputError("tour-guided options", …) when !options.isValid().
  TourGuided(TopoMetricGraph graph, const TourGuidedOptions& options);
  std::string name() const override { return "tsp"; }
  void begin(const DecisionInput& input) override;
  void prepare(const DecisionInput& input) override;
  const FrontierAssigner* assigner() const override { return assigner_.get(); }
  bool excludedNode(int node) const override;
  int choose(const DecisionInput& input) override;
  nlohmann::json toJson() const override;

  /// Diagnosis only (noise_oracle.hpp): `reference` is the noise-free sketch of the graph this strategy was given,
  /// and `oracle` the part of the work done on it. Call before begin(). Throws std::logic_error when the
  /// reference's node count differs from the graph's.
  void setNoiseOracle(TopoMetricGraph reference, NoiseOracle oracle);
  /// Re-plans now (ch. 3.3.5 steps 3–6 on the graph as corrected so far), as prepare() does when an edge was
  /// found blocked or the period is due; with map_shortcuts and no period every shortcut is searched first.
  void replan(const DecisionInput& input) { replan(input, false); }
  /// The tour being followed (after re-planning: the latest one).
  const ExplorationTour& tour() const noexcept { return tour_; }
  /// The first tour, planned at the start.
  const ExplorationTour& initialTour() const noexcept { return initial_tour_; }
  /// The (corrected) graph.
  const TopoMetricGraph& graph() const noexcept { return graph_; }
  /// Edges removed as blocked (node index pairs), in the order found.
  const std::vector<std::pair<int, int>>& blockedEdges() const noexcept { return blocked_; }
  /// Edges whose length was corrected to the observed path (correct_long_edges), in the order found.
  const std::vector<std::pair<int, int>>& lengthenedEdges() const noexcept { return corrected_; }
  /// Node moves made by anchor_radius_m so far.
  int anchorMoves() const noexcept { return anchor_moves_; }
  /// Node moves made by wall_side_radius_m so far.
  int wallSideMoves() const noexcept { return wall_side_moves_; }
  /// Total TSP time (initial solve and re-plans), seconds.
  double tspSeconds() const noexcept { return tsp_seconds_; }
  int startNode() const noexcept { return start_node_; }

 private:
  void updateAssignment(const DecisionInput& input);
  void planFirstTourOnReference(const DecisionInput& input);
  bool checkBlockedEdges(const DecisionInput& input);
  bool anchorNodesOnMap(const DecisionInput& input);
  bool snapNodesToWallSide(const DecisionInput& input);
  TopoMetricGraph planningGraph() const;
  GridSearcher observedFreeSearcher(const LogOddsMap& map) const;
  GridMask metricMask(const LogOddsMap& map) const;
  void refreshShortcuts(GridSearcher& searcher, int first, int count);
  void spreadShortcutRefresh(const DecisionInput& input);
  void setTour(ExplorationTour tour, const AllPairsShortestPaths& paths);
  double effectiveTourDistance(const Frontier& f);
  bool seenWithoutFrontiers(int node, const LogOddsMap& map) const;
  void updateProgress(const DecisionInput& input);
  int committedTarget(int current, const std::vector<int>& remaining) const;
  void takePassingFrontiers(const DecisionInput& input, std::vector<double>& d, int best);
  int greedyFallback(const DecisionInput& input, int best) const;
  struct PendingReplan {
    ExplorationTour tour;
    AllPairsShortestPaths paths;  // clique completion of the graph it was planned on
    bool kept_order = false;      // replan_margin kept the current order
  };
  void replan(const DecisionInput& input, bool background);
  void adopt(PendingReplan replanned, const Eigen::Vector2d& robot);
  int nextTarget(int current) const;
  void countRevisit(const DecisionInput& input);

  TopoMetricGraph graph_;
  TourGuidedOptions options_;
  std::unique_ptr<FrontierAssigner> assigner_;
  ExplorationTour tour_, initial_tour_;
  std::vector<double> tour_distance_;  // eq. 3.3 d per node (-1: not on the tour)
  Eigen::MatrixXd node_distance_;      // shortest paths between nodes on the (corrected) graph
  double progress_m_ = -1.0;           // d of the first tour node not completed: how far along the tour the robot is
  std::vector<bool> completed_;        // per node: visited or seen with no frontier left, once
  struct Deferral {
    double d_m = -1.0;   // d of the graph-nearest node ahead (-1: not computed for this progress_m_)
    double gap_m = 0.0;  // graph distance to it
  };
  std::vector<Deferral> deferral_;     // per overdue node
  std::vector<bool> visited_;
  std::vector<std::pair<int, int>> blocked_, corrected_;
  std::vector<GraphEdge> drawn_edges_;  // the person's lines as given (anchor_radius_m)
  std::vector<Cell> drawn_cells_;       // coarse cell of each node's drawn position (anchor_radius_m)
  int anchor_moves_ = 0;                // node moves made by anchor_radius_m
  std::vector<bool> wall_snapped_;      // per node: moved by wall_side_radius_m (each node moves once)
  int wall_side_moves_ = 0;
  struct PassingLeg {
    int aim_node = -1;       // the node of the frontier the tour picked (passing_detour_m)
    double direct_m = 0.0;   // way from where the robot stood when it first picked that node, metres
    double travelled_m = 0.0;  // driven since then (straight lines between decisions), metres
  };
  PassingLeg passing_;
  std::optional<Eigen::Vector2d> last_robot_;  // robot position at the previous choice
  std::vector<int> obstructed_nodes_;  // ends of the edges the last check removed or lengthened
  std::vector<int> frontier_count_;   // frontiers per node at the last decision
  int start_node_ = -1;
  int replans_ = 0;
  int replans_kept_ = 0;              // re-plans that kept the current order (replan_margin)
  int reversals_ = 0;                 // re-plans whose next target lies behind the robot, seen from the old one
  int revisits_ = 0;                  // entries into a node's region after it was left with no frontier
  int region_ = -1;                   // node whose region the robot stood in at the previous choice
  std::vector<bool> left_done_;       // per node: the robot left its region when it had no frontier
  double tsp_seconds_ = 0.0;
  double last_assignment_s_ = -1e300, last_check_s_ = 0.0, last_replan_s_ = 0.0;
  double last_correction_replan_s_ = -1e300;  // when corrections last caused a re-plan (correction_batch_s)
  bool correction_pending_ = false;   // corrections found that no re-plan has taken yet
  Eigen::MatrixXd known_path_m_;      // map_shortcuts: path through observed free space from row to column node
  int next_shortcut_node_ = 0;        // the node whose shortcut search comes next (spread refresh)
  std::optional<GridSearcher> round_searcher_;  // observed free space at the start of the refresh round
  GridMask band_;                     // map_metric_band_m: coarse cells near the sketch (empty when off)
  std::future<PendingReplan> pending_;  // a periodic re-plan being solved on a worker thread (replan_in_background)
  std::optional<TopoMetricGraph> reference_;  // the noise-free sketch (setNoiseOracle)
  NoiseOracle oracle_ = NoiseOracle::kNone;
};

}  // namespace hnav::explore
