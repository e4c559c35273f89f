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

bool CutPool::takeViolated(const std::vector<std::pair<int, int>>& edges, const double* x, std::size_t limit,
                           std::vector<CutRow>& out, double comb_min_violation, std::size_t comb_limit,
                           double weak_below) {
  std::vector<int> support;
  const int ncols = static_cast<int>(edges.size());
  for (int j = 0; j < ncols; ++j)
    if (x[j] > kZeroTol) support.push_back(j);
  // (lhs − rhs, index): most violated first, ties by index. Combs the filter rejects stay in the pool (violated, so
  // not aged); with no filter (comb_min_violation 0, comb_limit 0) this takes what it took before the filter.
  std::vector<std::pair<double, std::size_t>> violated;
  std::vector<std::size_t> weak;  // violated combs below weak_below (weak_below > 0 only)
  bool strong = false;            // a violated row that is no such comb
  long combs_left = comb_limit > 0 ? static_cast<long>(comb_limit) : -1;
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    double lhs = 0.0;
    for (int j : support) lhs += x[j] * coefficient(rows_[r], edges[j].first, edges[j].second);
    if (lhs < rows_[r].rhs - kViolation) {
      const bool comb = rows_[r].sets.size() > 1;
      if (weak_below > 0.0 && comb && rows_[r].rhs - lhs < weak_below) {
        weak.push_back(r);
      } else {
        strong = true;
      }
      const bool kept_by_filter = !comb || rows_[r].rhs - lhs >= comb_min_violation;
      if (kept_by_filter) violated.emplace_back(lhs - rows_[r].rhs, r);
    } else {
      ++rows_[r].age;
    }
  }
  if (!weak.empty() && !strong) {
    // Tailing off: the only violated known rows are weak combs. They leave the pool (a child's LP, close to this
    // one, would find them again and branch at once too), the unviolated ones stay as they are, aged.
    std::vector<char> gone(rows_.size(), 0);
    for (std::size_t r : weak) gone[r] = 1;
    std::vector<CutRow> rest;
    for (std::size_t r = 0; r < rows_.size(); ++r)
      if (gone[r] == 0 && rows_[r].age <= max_age_) rest.push_back(std::move(rows_[r]));
    rows_ = std::move(rest);
    return true;
  }
  std::sort(violated.begin(), violated.end());
  std::vector<char> taken(rows_.size(), 0);
  std::size_t count = 0;
  for (const auto& [slack, r] : violated) {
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
  return false;
}

}  // namespace hnav::tsp::detail
