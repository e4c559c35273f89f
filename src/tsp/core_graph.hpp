#pragma once
// Internal: every TspProblem variant reduced to one symmetric closed-tour instance on a "core graph" whose
// forbidden edges cost +inf and whose forced edges must be in every tour. Closed symmetric problems map to
// themselves; open paths get a dummy city; fixed ends get a forced zero-cost edge; asymmetric problems use the
// 2n-node transformation (city i -> in-node i and out-node m+i joined by a forced edge; arc i->j becomes edge
// (m+i, j)). No big-M constants are used, so real-valued costs stay exact.

#include <array>
#include <limits>
#include <utility>
#include <vector>

#include "hnav/tsp/problem.hpp"

namespace hnav::tsp::detail {

inline constexpr double kForbidden = std::numeric_limits<double>::infinity();

/// A symmetric closed-tour instance with forbidden (+inf) and forced edges.
struct CoreGraph {
  int n = 0;
  std::vector<double> cost;                       ///< n*n, symmetric, +inf = forbidden, diagonal +inf
  std::vector<std::pair<int, int>> forced;        ///< edges every tour must use
  std::vector<std::array<int, 2>> forced_mates;   ///< per node its forced partners (-1 = none)
  bool integral = false;                          ///< all finite costs are integers

  double c(int i, int j) const { return cost[static_cast<std::size_t>(i) * n + j]; }
  bool allowed(int i, int j) const { return i != j && c(i, j) < kForbidden; }
  bool isForced(int i, int j) const { return forced_mates[i][0] == j || forced_mates[i][1] == j; }
  /// Sum of costs around a cyclic core tour (+inf if it uses a forbidden edge).
  double tourCost(const std::vector<int>& tour) const;
};

/// The map between a TspProblem's routes and core-graph tours.
class Reduction {
 public:
  explicit Reduction(const TspProblem& problem);
  const CoreGraph& graph() const { return graph_; }
  /// The core tour of a valid route of the problem.
  std::vector<int> toCore(const std::vector<int>& route) const;
  /// The route of a core tour that uses every forced edge and no forbidden one.
  std::vector<int> fromCore(const std::vector<int>& tour) const;

 private:
  void addForced(int a, int b);
  const TspProblem& problem_;
  CoreGraph graph_;
  bool asymmetric_ = false;
  bool dummy_ = false;
  int m_ = 0;  ///< cities of the directed closed instance (n, or n+1 with the dummy)
};

/// A feasible starting route for any problem kind: nearest neighbour from start() (ending at end()).
std::vector<int> nearestNeighbourRoute(const TspProblem& problem);

}  // namespace hnav::tsp::detail
