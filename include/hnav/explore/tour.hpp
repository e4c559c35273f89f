#pragma once
/// @file
/// The global exploration strategy of ch. 3.3.2–3.3.5: an exact TSP over the clique completion of the user's
/// graph (closed tour, or an open path with zero-cost return edges), expanded back into a walk on the graph, the
/// distance d along it to each node's last visit (eq. 3.2–3.3), and re-planning from the current node over the
/// remaining nodes (steps 3–6, variants 4a and 4b).

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hnav/explore/topo_metric_graph.hpp"
#include "hnav/tsp/solver.hpp"

namespace hnav::explore {

/// Which way round a closed tour is walked; the TSP fixes only the cycle, both directions are equally short.
enum class TourDirection {
  kAsSolved,         ///< the direction the solver returned (arbitrary)
  kNearerFirst,      ///< start with the nearer of the start's two tour neighbours
  kEarlierCompletion ///< the direction whose explore-nodes get their last visit earlier on average (sum of d)
};

/// Parses "solver", "nearer-first" or "earlier-completion"; throws InputError("tour direction", …) otherwise.
TourDirection parseTourDirection(const std::string& name);
/// The name parseTourDirection() accepts.
std::string tourDirectionName(TourDirection direction);

/// Options of planTour() and replanTour().
struct TourOptions {
  bool return_to_start = true;       ///< closed tour (ch. 3.3.2) or open path ending anywhere (--no-return)
  /// Exact solver (auto = exact up to 1000 cities) with a time limit; the costs go to it in whole millimetres,
  /// so its bounds round up as on TSPLIB instances. Should a proof still run out of time, the best tour found
  /// is used and ExplorationTour::optimal is false.
  tsp::TspSolverOptions tsp = [] {
    tsp::TspSolverOptions o;
    o.time_limit_s = 5.0;
    return o;
  }();
  /// Cost (metres) used between nodes that the graph cannot connect (a blocked edge split it): their Euclidean
  /// distance plus this penalty, so the TSP stays finite and such pairs are used last.
  double disconnected_penalty_m = 1e4;
  /// Direction of a closed tour (open paths and fixed ends have only one).
  TourDirection direction = TourDirection::kAsSolved;

  /// True when the TSP options are valid and the penalty is finite in [0, 1e9]; else false with the reason.
  bool isValid(std::string* why) const;
};

/// A planned exploration tour.
struct ExplorationTour {
  std::vector<int> order;   ///< TSP visiting order: node indices, starting at the start node (each once)
  std::vector<int> walk;    ///< the expanded walk on the graph (ch. 3.3.2 T): node indices, revisits included
  bool closed = true;       ///< whether the walk returns to its first node
  double length_m = 0.0;    ///< length of the walk
  double tsp_seconds = 0.0; ///< wall-clock time of the TSP solve
  bool optimal = false;     ///< the TSP solver proved the order optimal

  /// Eq. 3.2–3.3: per node index, the distance along the walk from its start to the walk's last pass through
  /// the node; -1 for nodes the walk never visits.
  std::vector<double> lastVisitDistances(const AllPairsShortestPaths& paths, int num_nodes) const;
  /// JSON: order, walk, closed, length_m, tsp_seconds, optimal.
  nlohmann::json toJson() const;
};

/// Plans the tour over `nodes` (node indices; the start is added when missing) starting at node index `start`,
/// on the clique completion `paths` of `graph`. Closed when options.return_to_start, else an open path
/// (ch. 3.3.2: zero-cost edges back to the start). Throws InputError for invalid options, std::logic_error for
/// an unknown start node.
ExplorationTour planTour(const TopoMetricGraph& graph, const AllPairsShortestPaths& paths, int start,
                         std::vector<int> nodes, const TourOptions& options);

/// Plans the tour over all explore-nodes of `graph` from node index `start` (clique completion by Johnson).
ExplorationTour planTour(const TopoMetricGraph& graph, int start, const TourOptions& options);

/// Re-planning of ch. 3.3.5 after the graph was corrected (step 1, done by the caller): completes `graph` to a
/// clique (2), keeps the `remaining` nodes plus the current node `current` (3), and from `current` plans a path
/// that ends at `original_start` when options.return_to_start (4a: fixed ends) or anywhere (4b: open path),
/// solves it (5) and expands it on the corrected graph (6).
ExplorationTour replanTour(const TopoMetricGraph& graph, int current, int original_start,
                           const std::vector<int>& remaining, const TourOptions& options);

/// replanTour() whose path must go from `current` to `first` before any other node (the target the robot is
/// committed to), the rest ordered by the TSP from there. `first` < 0, equal to `current` or to
/// `original_start` (whose visit is the return) leaves the order free, as replanTour().
ExplorationTour replanTourVia(const TopoMetricGraph& graph, int current, int first, int original_start,
                              const std::vector<int>& remaining, const TourOptions& options);

/// The alternative to re-planning: the remaining nodes in the order of the previous tour, from `current`,
/// ending at `original_start` when options.return_to_start (nodes of `remaining` that the previous order lacks
/// go last), expanded and measured on the corrected `graph`. No TSP is solved (tsp_seconds 0, optimal false).
ExplorationTour continueTour(const TopoMetricGraph& graph, int current, int original_start,
                             const std::vector<int>& previous_order, const std::vector<int>& remaining,
                             const TourOptions& options);

}  // namespace hnav::explore
