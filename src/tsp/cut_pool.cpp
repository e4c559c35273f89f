// The pool of cut rows purged from the LP (see CutPool in cuts.hpp).

#include <algorithm>

#include "tsp/cuts.hpp"

namespace hnav::tsp::detail {

void CutPool::add(CutRow row) {
  row.id = -1;
  row.age = 0;
  row.branch = false;
  rows_.push_back(std::move(row));
  if (static_cast<int>(rows_.size()) > capacity_) rows_.erase(rows_.begin());
}

void CutPool::takeViolated(const std::vector<std::pair<int, int>>& edges, const double* x, std::size_t limit,
                           std::vector<CutRow>& out, double comb_min_violation, std::size_t comb_limit) {
  std::vector<int> support;
  const int ncols = static_cast<int>(edges.size());
  for (int j = 0; j < ncols; ++j)
    if (x[j] > kZeroTol) support.push_back(j);
  // (−violation, index): most violated first; combs the filter rejects stay in the pool (violated, so not aged).
  std::vector<std::pair<double, std::size_t>> violated;
  long combs_left = comb_limit > 0 ? static_cast<long>(comb_limit) : -1;
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    double lhs = 0.0;
    for (int j : support) lhs += x[j] * coefficient(rows_[r], edges[j].first, edges[j].second);
    const double violation = rows_[r].rhs - lhs;
    if (violation > kViolation) {
      if (rows_[r].sets.size() == 1 || violation >= comb_min_violation) violated.emplace_back(-violation, r);
    } else {
      ++rows_[r].age;
    }
  }
  std::stable_sort(violated.begin(), violated.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<char> taken(rows_.size(), 0);
  std::size_t count = 0;
  for (const auto& [negative, r] : violated) {
    if (count >= limit) break;
    if (rows_[r].sets.size() > 1) {
      if (combs_left == 0) continue;
      if (combs_left > 0) --combs_left;
    }
    taken[r] = 1;
    ++count;
    out.push_back(std::move(rows_[r]));
  }
  std::vector<CutRow> kept;
  for (std::size_t r = 0; r < rows_.size(); ++r)
    if (taken[r] == 0 && rows_[r].age <= max_age_) kept.push_back(std::move(rows_[r]));
  rows_ = std::move(kept);
}

}  // namespace hnav::tsp::detail
