#include "hnav/explore/tour.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "hnav/core/error.hpp"
#include "hnav/core/progress.hpp"

namespace hnav::explore {
namespace {

constexpr double kMillimetresPerMetre = 1000.0;

// Cost between two graph nodes in the completed clique (finite even when a blocked edge split the graph).
double cliqueCost(const TopoMetricGraph& graph, const AllPairsShortestPaths& paths, int a, int b,
                  const TourOptions& options) {
  if (paths.reachable(a, b)) return paths.distance(a, b);
  return (graph.nodes()[a].position - graph.nodes()[b].position).norm() + options.disconnected_penalty_m;
}

// Walk on the graph through `order` (ch. 3.3.2: clique edges replaced by their shortest paths).
std::vector<int> expandOrder(const AllPairsShortestPaths& paths, const std::vector<int>& order, bool closed) {
  std::vector<int> walk;
  if (order.empty()) return walk;
  walk.push_back(order.front());
  const std::size_t legs = closed ? order.size() : order.size() - 1;
  for (std::size_t i = 0; i < legs; ++i) {
    const int a = order[i], b = order[(i + 1) % order.size()];
    if (a == b) continue;
    const std::vector<int> leg = paths.path(a, b);
    if (leg.empty()) {
      walk.push_back(b);  // disconnected in the graph: jump (the robot plans on the map anyway)
    } else {
      walk.insert(walk.end(), leg.begin() + 1, leg.end());
    }
  }
  return walk;
}

// Sum over the walk's nodes of the distance along it to their last visit (eq. 3.3 d).
double sumOfLastVisits(const AllPairsShortestPaths& paths, const std::vector<int>& walk, int num_nodes) {
  ExplorationTour probe;
  probe.walk = walk;
  double sum = 0.0;
  for (const double d : probe.lastVisitDistances(paths, num_nodes)) sum += std::max(d, 0.0);
  return sum;
}

// Fills tour->walk and tour->length_m from tour->order and tour->closed. The length is what the robot would
// drive: a jump between parts the blocked edges disconnected counts with its straight-line distance, not with
// the penalty that only steers the TSP.
void expandTour(const TopoMetricGraph& graph, const AllPairsShortestPaths& paths, const TourOptions& options,
                ExplorationTour* tour) {
  tour->walk = expandOrder(paths, tour->order, tour->closed);
  tour->length_m = 0.0;
  for (std::size_t i = 1; i < tour->walk.size(); ++i) {
    tour->length_m += cliqueCost(graph, paths, tour->walk[i - 1], tour->walk[i], options);
    if (!paths.reachable(tour->walk[i - 1], tour->walk[i])) tour->length_m -= options.disconnected_penalty_m;
  }
}

// Picks the walking direction of a closed tour over `order` (order[0] = start) per `direction`.
bool walkReversed(const TopoMetricGraph& graph, const AllPairsShortestPaths& paths, const std::vector<int>& order,
                  const TourOptions& options) {
  if (order.size() < 3) return false;
  switch (options.direction) {
    case TourDirection::kAsSolved:
      return false;
    case TourDirection::kNearerFirst: {
      const double first = cliqueCost(graph, paths, order[0], order[1], options);
      const double last = cliqueCost(graph, paths, order[0], order.back(), options);
      return last < first;
    }
    case TourDirection::kEarlierCompletion: {
      std::vector<int> reversed(order.rbegin(), order.rend() - 1);
      reversed.insert(reversed.begin(), order[0]);
      return sumOfLastVisits(paths, expandOrder(paths, reversed, true), graph.numNodes()) <
             sumOfLastVisits(paths, expandOrder(paths, order, true), graph.numNodes());
    }
  }
  return false;
}

ExplorationTour solveOver(const TopoMetricGraph& graph, const AllPairsShortestPaths& paths,
                          const std::vector<int>& cities, int end_city, const TourOptions& options) {
  // cities[0] is the start. end_city: index into cities of a fixed end, or -1.
  const int n = static_cast<int>(cities.size());
  ExplorationTour tour;
  tour.closed = options.return_to_start && end_city < 0;
  if (n == 1) {
    tour.order = cities;
    tour.walk = cities;
    tour.optimal = true;
    return tour;
  }
  std::vector<double> costs(static_cast<std::size_t>(n) * n, 0.0);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      // Whole millimetres: with integer costs the exact solver may round its bounds up, which is what lets it
      // prove shortest-path metrics optimal quickly (the order is optimal to within n · 0.5 mm).
      if (i != j) {
        costs[static_cast<std::size_t>(i) * n + j] =
            std::round(cliqueCost(graph, paths, cities[i], cities[j], options) * kMillimetresPerMetre);
      }
    }
  }
  tsp::TspProblem problem = tsp::TspProblem::fromMatrix(n, std::move(costs), "exploration");
  if (end_city > 0) problem.setFixedEnds(0, end_city);
  else if (options.return_to_start) problem.setClosedTour(0);
  else problem.setOpenPath(0);
  const Stopwatch watch;
  const tsp::TspSummary summary = tsp::TspSolver::solve(problem, options.tsp);
  tour.tsp_seconds = watch.wallSeconds();
  tour.optimal = summary.optimal;
  for (const int c : summary.tour) tour.order.push_back(cities[c]);
  if (tour.closed && walkReversed(graph, paths, tour.order, options)) std::reverse(tour.order.begin() + 1, tour.order.end());
  expandTour(graph, paths, options, &tour);
  return tour;
}

std::vector<int> withStartFirst(int start, std::vector<int> nodes) {
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  std::erase(nodes, start);
  nodes.insert(nodes.begin(), start);
  return nodes;
}

}  // namespace

TourDirection parseTourDirection(const std::string& name) {
  if (name == "solver") return TourDirection::kAsSolved;
  if (name == "nearer-first") return TourDirection::kNearerFirst;
  if (name == "earlier-completion") return TourDirection::kEarlierCompletion;
  throw InputError("tour direction", "unknown '" + name + "' (solver, nearer-first, earlier-completion)");
}

bool TourOptions::isValid(std::string* why) const {
  std::string tsp_why;
  if (!tsp.isValid(&tsp_why)) {
    if (why != nullptr) *why = "tsp: " + tsp_why;
    return false;
  }
  return checkRange(disconnected_penalty_m, 0.0, 1e9, "disconnected_penalty_m", why);
}

std::string tourDirectionName(TourDirection direction) {
  switch (direction) {
    case TourDirection::kAsSolved: return "solver";
    case TourDirection::kNearerFirst: return "nearer-first";
    case TourDirection::kEarlierCompletion: return "earlier-completion";
  }
  return "solver";
}

std::vector<double> ExplorationTour::lastVisitDistances(const AllPairsShortestPaths& paths, int num_nodes) const {
  std::vector<double> d(static_cast<std::size_t>(num_nodes), -1.0);
  double along = 0.0;
  for (std::size_t i = 0; i < walk.size(); ++i) {
    if (i > 0) {
      const double leg = paths.distance(walk[i - 1], walk[i]);
      along += std::isfinite(leg) ? leg : 0.0;
    }
    d[walk[i]] = along;
  }
  return d;
}

nlohmann::json ExplorationTour::toJson() const {
  return {{"order", order},       {"walk", walk},           {"closed", closed},
          {"length_m", length_m}, {"tsp_seconds", tsp_seconds}, {"optimal", optimal}};
}

ExplorationTour planTour(const TopoMetricGraph& graph, const AllPairsShortestPaths& paths, int start,
                         std::vector<int> nodes, const TourOptions& options) {
  requireValid(options, "tour options");
  if (start < 0 || start >= graph.numNodes()) throw std::logic_error("planTour: unknown start node");
  return solveOver(graph, paths, withStartFirst(start, std::move(nodes)), -1, options);
}

ExplorationTour planTour(const TopoMetricGraph& graph, int start, const TourOptions& options) {
  return planTour(graph, graph.completeToClique(), start, graph.exploreNodes(), options);
}

ExplorationTour replanTour(const TopoMetricGraph& graph, int current, int original_start,
                           const std::vector<int>& remaining, const TourOptions& options) {
  if (current < 0 || current >= graph.numNodes() || original_start < 0 || original_start >= graph.numNodes()) {
    throw std::logic_error("replanTour: unknown node");
  }
  requireValid(options, "tour options");
  const AllPairsShortestPaths paths = graph.completeToClique();
  std::vector<int> cities = withStartFirst(current, remaining);
  if (!options.return_to_start || original_start == current) {
    // 4b (or back at the start already): an open path from the current node, or a closed tour.
    return solveOver(graph, paths, cities, -1, options);
  }
  // 4a: the path must end at the original start: fixed ends current → original_start.
  std::erase(cities, original_start);
  cities.push_back(original_start);
  ExplorationTour tour = solveOver(graph, paths, cities, static_cast<int>(cities.size()) - 1, options);
  tour.closed = false;
  return tour;
}

ExplorationTour replanTourVia(const TopoMetricGraph& graph, int current, int first, int original_start,
                              const std::vector<int>& remaining, const TourOptions& options) {
  if (first < 0 || first == current || first == original_start) {
    return replanTour(graph, current, original_start, remaining, options);
  }
  if (current < 0 || current >= graph.numNodes() || first >= graph.numNodes()) {
    throw std::logic_error("replanTourVia: unknown node");
  }
  std::vector<int> rest = remaining;
  std::erase(rest, current);
  ExplorationTour from_first = replanTour(graph, first, original_start, rest, options);
  const AllPairsShortestPaths paths = graph.completeToClique();
  ExplorationTour tour;
  tour.order = from_first.order;
  tour.order.insert(tour.order.begin(), current);
  tour.closed = false;  // from `first` the path ends at the original start (4a) or anywhere (4b), never at `current`
  tour.tsp_seconds = from_first.tsp_seconds;
  tour.optimal = false;
  expandTour(graph, paths, options, &tour);
  return tour;
}

ExplorationTour continueTour(const TopoMetricGraph& graph, int current, int original_start,
                             const std::vector<int>& previous_order, const std::vector<int>& remaining,
                             const TourOptions& options) {
  if (current < 0 || current >= graph.numNodes() || original_start < 0 || original_start >= graph.numNodes()) {
    throw std::logic_error("continueTour: unknown node");
  }
  const AllPairsShortestPaths paths = graph.completeToClique();
  const bool back = options.return_to_start && original_start != current;
  ExplorationTour tour;
  tour.order.push_back(current);
  auto wanted = [&](int v) {
    return v != current && !(back && v == original_start) &&
           std::find(remaining.begin(), remaining.end(), v) != remaining.end() &&
           std::find(tour.order.begin(), tour.order.end(), v) == tour.order.end();
  };
  for (const int v : previous_order) {
    if (wanted(v)) tour.order.push_back(v);
  }
  for (const int v : remaining) {  // nodes the previous order did not hold go last
    if (wanted(v)) tour.order.push_back(v);
  }
  if (back) tour.order.push_back(original_start);
  tour.closed = options.return_to_start && !back;
  tour.optimal = false;
  expandTour(graph, paths, options, &tour);
  return tour;
}

}  // namespace hnav::explore
