// The LP's columns: edges added to the sparse LP with their bounds and row coefficients, and the expansion of the
// edge set when a node's LP is infeasible among its columns (the 25 nearest edges per city, then every edge).

#include "tsp/branch_and_cut.hpp"
#include "tsp/branch_and_cut_search.hpp"

#include <CoinTypes.hpp>

#include <algorithm>
#include <utility>
#include <vector>

namespace hnav::tsp::detail {

void BranchAndCut::addColumns(const std::vector<std::pair<int, int>>& edges) {
  std::vector<double> lower, upper, obj, elements;
  std::vector<CoinBigIndex> starts{0};
  std::vector<int> rows;
  for (auto [a, b] : edges) {
    const int u = std::min(a, b);
    const int v = std::max(a, b);
    if (col_of_[idx(u, v)] >= 0 || !g_.allowed(u, v)) continue;
    const int col = static_cast<int>(col_edge_.size());
    col_of_[idx(u, v)] = col;
    col_of_[idx(v, u)] = col;
    col_edge_.emplace_back(u, v);
    const bool forced = g_.isForced(u, v);
    const bool gone = eliminated_[idx(u, v)] != 0;
    glb_.push_back(forced ? 1.0 : 0.0);
    gub_.push_back(gone ? 0.0 : 1.0);
    lower.push_back(glb_.back());
    upper.push_back(gub_.back());
    obj.push_back(cost(u, v));
    rows.push_back(u);
    elements.push_back(1.0);
    rows.push_back(v);
    elements.push_back(1.0);
    for (std::size_t r = 0; r < rows_.size(); ++r) {
      const double a_r = coefficient(rows_[r], u, v);
      if (a_r != 0.0) {
        rows.push_back(n_ + static_cast<int>(r));
        elements.push_back(a_r);
      }
    }
    starts.push_back(static_cast<CoinBigIndex>(rows.size()));
  }
  if (lower.empty()) return;
  lp_.addColumns(static_cast<int>(lower.size()), lower.data(), upper.data(), obj.data(), starts.data(), rows.data(),
                 elements.data());
}

bool BranchAndCut::expandColumns() {
  if (expansion_ >= 2) return false;
  ++expansion_;
  std::vector<std::pair<int, int>> edges;
  if (expansion_ == 1) {
    std::vector<int> cand;
    for (int u = 0; u < n_; ++u) {
      cand.clear();
      for (int v = 0; v < n_; ++v)
        if (g_.allowed(u, v) && eliminated_[idx(u, v)] == 0) cand.push_back(v);
      const int k = std::min<int>(25, static_cast<int>(cand.size()));
      std::partial_sort(cand.begin(), cand.begin() + k, cand.end(),
                        [&](int a, int b) { return cost(u, a) < cost(u, b); });
      for (int i = 0; i < k; ++i) edges.emplace_back(u, cand[i]);
    }
  } else {
    for (int u = 0; u < n_; ++u)
      for (int v = u + 1; v < n_; ++v)
        if (g_.allowed(u, v) && eliminated_[idx(u, v)] == 0) edges.emplace_back(u, v);
  }
  addColumns(edges);
  return true;
}

}  // namespace hnav::tsp::detail
