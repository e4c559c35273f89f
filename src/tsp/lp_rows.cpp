// The cut rows of the search's LP: adding them, and the rules by which slack ones leave (ageing, the purge as a
// node branches or ends, the comb-row limit below the root), into the cut pool when it is on.

#include <CoinTypes.hpp>

#include <algorithm>
#include <cmath>

#include "tsp/branch_and_cut_search.hpp"

namespace hnav::tsp::detail {

void BranchAndCut::addRows(std::vector<CutRow> new_rows) {
  std::vector<double> lower, upper, elements;
  std::vector<CoinBigIndex> starts{0};
  std::vector<int> cols;
  const int ncols = static_cast<int>(col_edge_.size());
  for (auto& row : new_rows) {
    for (int j = 0; j < ncols; ++j) {
      const double a = coefficient(row, col_edge_[j].first, col_edge_[j].second);
      if (a != 0.0) {
        cols.push_back(j);
        elements.push_back(a);
      }
    }
    starts.push_back(static_cast<CoinBigIndex>(cols.size()));
    lower.push_back(row.rhs);
    upper.push_back(COIN_DBL_MAX);
    row.id = next_row_id_++;
    rows_.push_back(std::move(row));
  }
  cuts_ += static_cast<long>(new_rows.size());
  lp_.addRows(static_cast<int>(lower.size()), lower.data(), upper.data(), starts.data(), cols.data(),
              elements.data());
}

bool BranchAndCut::purgeRows(int max_age, int min_rows) {
  const double* y = lp_.dualRowSolution();
  const double* act = lp_.primalRowSolution();
  std::vector<int> drop;
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    const int row = n_ + static_cast<int>(r);
    if (std::abs(y[row]) < 1e-12 && act[row] > rows_[r].rhs + 1e-6) {
      ++rows_[r].age;
    } else {
      rows_[r].age = 0;
    }
    if (rows_[r].age > max_age && !rows_[r].branch) drop.push_back(row);
  }
  if (drop.empty() || static_cast<int>(drop.size()) < min_rows) return false;
  dropRows(drop);
  return true;
}

bool BranchAndCut::capCombRows(int limit, int incoming) {
  const std::vector<std::size_t> drop_rows =
      slackCombRowsToDrop(rows_, lp_.primalRowSolution() + n_, lp_.dualRowSolution() + n_, limit, incoming);
  if (drop_rows.empty()) return false;
  std::vector<int> drop;
  for (std::size_t r : drop_rows) drop.push_back(n_ + static_cast<int>(r));
  dropRows(drop);
  return true;
}

void BranchAndCut::dropRows(const std::vector<int>& drop) {
  lp_.deleteRows(static_cast<int>(drop.size()), drop.data());
  std::vector<CutRow> kept;
  std::size_t d = 0;
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    if (d < drop.size() && drop[d] == n_ + static_cast<int>(r)) {
      ++d;
      if (params_.cut_pool) pool_.add(std::move(rows_[r]));
    } else {
      kept.push_back(std::move(rows_[r]));
    }
  }
  rows_ = std::move(kept);
}

}  // namespace hnav::tsp::detail
