// The exact search's second upper bound: Lin–Kernighan from the incumbent once the root LP is cut, on candidate
// lists taken from the root's reduced costs (BranchCutParams::root_lk_kicks). The LP's support and its cheapest
// non-basic edges describe the optimal tours better than the nearest neighbours do, and a depth-first search
// prunes little while its incumbent is far above the optimum.

#include <algorithm>
#include <chrono>

#include "tsp/branch_and_cut_search.hpp"
#include "tsp/lk_core.hpp"

namespace hnav::tsp::detail {

std::vector<std::vector<int>> reducedCostCandidates(const CoreGraph& graph, const std::vector<double>& rc,
                                                    const std::vector<char>& eliminated, int k) {
  const int n = graph.n;
  const auto at = [n](int u, int v) { return static_cast<std::size_t>(u) * n + v; };
  std::vector<std::vector<int>> lists(n);
  std::vector<int> cand;
  for (int u = 0; u < n; ++u) {
    cand.clear();
    for (int v = 0; v < n; ++v)
      if (v != u && graph.allowed(u, v) && eliminated[at(std::min(u, v), std::max(u, v))] == 0) cand.push_back(v);
    const auto cheaper = [&](int a, int b) {
      return graph.c(u, a) < graph.c(u, b) || (graph.c(u, a) == graph.c(u, b) && a < b);
    };
    const auto reduced = [&](int v) { return rc[at(std::min(u, v), std::max(u, v))]; };
    const int kk = std::min<int>(std::max(0, k), static_cast<int>(cand.size()));
    std::partial_sort(cand.begin(), cand.begin() + kk, cand.end(), [&](int a, int b) {
      const double ra = reduced(a);
      const double rb = reduced(b);
      return ra != rb ? ra < rb : cheaper(a, b);
    });
    cand.resize(kk);
    // LK stops scanning a list at the first neighbour too dear for a gain, so each list is sorted by cost.
    std::sort(cand.begin(), cand.end(), cheaper);
    lists[u] = cand;
  }
  return lists;
}

void BranchAndCut::improveTourFromRoot() {
  if (!have_root_ || n_ < 8) return;
  const double left = std::chrono::duration<double>(params_.deadline - std::chrono::steady_clock::now()).count();
  if (left <= 0.0) return;
  // root_rc_ holds the reduced costs of the root's last duals (u < v); edges at their upper bound come first.
  const std::vector<std::vector<int>> lists =
      reducedCostCandidates(g_, root_rc_, eliminated_, std::max(1, params_.root_lk_neighbours));
  LkParams lk;
  lk.candidates = &lists;
  lk.max_kicks = static_cast<long>(params_.root_lk_kicks) * n_;
  lk.seed = 0x2f6b0c1d9e3a5b47ULL + static_cast<std::uint64_t>(n_);
  lk.time_limit_s = 0.25 * left;  // the kicks normally end it first
  const LkOutcome better = improveTour(g_, best_tour_, lk);
  const double cost = g_.tourCost(better.tour) * scale_;  // recomputed from the costs (exact: scale_ is 2^k)
  if (cost < ub_) {
    root_lk_gain_ += ub_ - cost;
    ub_ = cost;
    best_tour_ = better.tour;
    fixByReducedCost();
  }
}

}  // namespace hnav::tsp::detail
