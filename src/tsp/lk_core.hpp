#pragma once
// Internal: Lin–Kernighan style local search on a core graph (forbidden edges are never added, forced edges
// never removed), shared by the public heuristic and the exact solver's upper bound.

#include <cstdint>
#include <vector>

#include "tsp/core_graph.hpp"

namespace hnav::tsp::detail {

/// Knobs of the core local search.
struct LkParams {
  int neighbours = 10;          ///< candidate list length (k nearest by cost)
  int max_depth = 50;           ///< longest chain of flips in one LK move
  long max_kicks = -1;          ///< segment double-bridge kicks after the first local optimum; -1 = 10 n
  double time_limit_s = 1.0;    ///< wall-clock limit of the whole search
  std::uint64_t seed = 1;       ///< seed of the kicks
  /// Candidate lists to use instead of the `neighbours` nearest: per node, allowed neighbours sorted by cost
  /// (nullptr = the nearest; the exact search passes the root LP's lowest reduced-cost edges).
  const std::vector<std::vector<int>>* candidates = nullptr;
};

/// The best tour found.
struct LkOutcome {
  std::vector<int> tour;  ///< cyclic order of core nodes
  double cost = 0.0;
  long kicks = 0;         ///< kicks tried
  long improvements = 0;  ///< kicks that gave a better tour
};

/// k nearest allowed neighbours of every node, nearest first.
std::vector<std::vector<int>> nearestNeighbours(const CoreGraph& graph, int k);

/// Improves a feasible starting tour (forced edges used, no forbidden edge) by LK moves, or-opt and kicks.
LkOutcome improveTour(const CoreGraph& graph, std::vector<int> start, const LkParams& params);

/// `threads` independent improveTour runs from the same start in parallel, run t with a seed derived from
/// (params.seed, t) (run 0 uses params.seed itself, so threads = 1 is improveTour); the cheapest tour wins, ties
/// to the lowest t, so the result does not depend on scheduling. kicks and improvements are summed.
LkOutcome improveTourParallel(const CoreGraph& graph, const std::vector<int>& start, const LkParams& params,
                              int threads);

}  // namespace hnav::tsp::detail
