// Strong branching over two kinds of branching objects: fractional edges (children x_e = 0 and x_e = 1) and
// subtour sets S with x(δ(S)) near 3 (children x(δ(S)) = 2 and x(δ(S)) ≥ 4, as in Concorde). Each child LP is
// run for a few dual simplex iterations from the node's basis; the object whose weaker child gains most wins.
// With CLP's hot start (`strong_hot_start`) the node's basis is factorised once and every child restarts from that
// copy, so a child costs its iterations only; without it each child re-factorises from the saved status array.
// The choice only picks the branching object: the proof (each node's rigorous bound) does not depend on it.

#include <algorithm>
#include <memory>
#include <set>

#include "tsp/branch_and_cut_search.hpp"

namespace hnav::tsp::detail {

std::vector<int> BranchAndCut::branchSetRows(const double* x) {
  // Candidates: every set of every cut row (subtour sets, comb handles and teeth) with 2.2 < x(δ(S)) < 3.8,
  // closest to 3 first. Sets that are not yet subtour rows of their own become rows (valid, slack cuts).
  const int ncols = static_cast<int>(col_edge_.size());
  std::vector<std::pair<double, const CutSet*>> sets;
  std::set<std::vector<int>> seen;
  for (const CutRow& row : rows_) {
    for (const CutSet& set : row.sets) {
      if (set.nodes.size() < 2 || !seen.insert(set.nodes).second) continue;
      double cut = 0.0;
      for (int j = 0; j < ncols; ++j)
        if (x[j] > kZeroTol && set.in[col_edge_[j].first] != set.in[col_edge_[j].second]) cut += x[j];
      if (cut > 2.2 && cut < 3.8) sets.emplace_back(std::abs(cut - 3.0), &set);
    }
  }
  std::stable_sort(sets.begin(), sets.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  if (sets.size() > static_cast<std::size_t>(params_.strong_sets)) sets.resize(params_.strong_sets);
  std::vector<int> out;
  std::vector<CutRow> fresh;
  for (const auto& [distance, set] : sets) {
    int found = -1;
    for (std::size_t r = 0; r < rows_.size() && found < 0; ++r)
      if (rows_[r].sets.size() == 1 && rows_[r].sets[0].nodes == set->nodes) found = static_cast<int>(r);
    if (found >= 0) {
      out.push_back(found);
    } else {
      CutRow row;
      row.sets.push_back(*set);
      fresh.push_back(std::move(row));
    }
  }
  if (!fresh.empty()) {
    const int first = static_cast<int>(rows_.size());
    const int count = static_cast<int>(fresh.size());
    addRows(std::move(fresh));  // invalidates `sets`, no longer used
    for (int r = first; r < first + count; ++r) out.push_back(r);
    lp_.dual();  // the new rows are slack: same optimum, and a basis that includes them
  }
  return out;
}

BranchAndCut::Branch BranchAndCut::strongBranch(const double* x_in, int fallback, double z) {
  const int ncols = static_cast<int>(col_edge_.size());
  std::vector<std::pair<double, int>> cand;
  for (int j = 0; j < ncols; ++j) {
    const double f = std::min(x_in[j], 1.0 - x_in[j]);
    if (f > kIntTol) cand.emplace_back(-(f + 1e-9 * cost(col_edge_[j].first, col_edge_[j].second)), j);
  }
  const std::size_t k = std::min<std::size_t>(cand.size(), static_cast<std::size_t>(params_.strong_candidates));
  std::partial_sort(cand.begin(), cand.begin() + static_cast<long>(k), cand.end());
  // Rows branched on stay in the LP for good; past 2n of them (a long search) only edges are tried.
  const long pinned = std::count_if(rows_.begin(), rows_.end(), [](const CutRow& r) { return r.branch; });
  const bool sets = params_.strong_sets > 0 && pinned < std::max(100, 2 * n_);
  const std::vector<int> set_rows = sets ? branchSetRows(x_in) : std::vector<int>{};
  Branch best{fallback, -1};
  if (k + set_rows.size() < 2) return best;
  const int nstatus = ncols + lp_.getNumRows();
  const std::vector<unsigned char> saved(lp_.statusArray(), lp_.statusArray() + nstatus);
  const int saved_iterations = lp_.maximumIterations();
  lp_.setMaximumIterations(params_.strong_iterations);
  // The edge children run on a copy of the node's LP with CLP's hot start: its basis is factorised once and each
  // child restarts from that snapshot. The copy keeps whatever state the hot start leaves (it is discarded), so
  // the search's own LP is untouched. A hot start applies new column bounds but not new row bounds, so the set
  // children re-solve the search's LP from the saved status array.
  std::unique_ptr<ClpSimplex> probe;
  void* hot = nullptr;
  if (params_.strong_hot_start && k > 0) {
    probe = std::make_unique<ClpSimplex>(lp_);
    probe->setIntParam(ClpMaxNumIterationHotStart, params_.strong_iterations);
    probe->markHotStart(hot);
  }
  const double eps = 1e-6 * std::max(1.0, std::abs(z));
  double best_score = -1.0;
  // Solves both children of one object on LP m (apply(0), apply(1)), restoring the node's LP after each.
  auto evaluate = [&](ClpSimplex& m, auto&& apply, auto&& restore, Branch object) {
    double gain[2];
    for (int v = 0; v < 2; ++v) {
      apply(v);
      if (hot != nullptr) {
        m.solveFromHotStart(hot);
      } else {
        m.dual();
      }
      gain[v] = m.isProvenPrimalInfeasible() ? 1e30 : std::max(eps, m.objectiveValue() - z);
      restore();
      if (hot == nullptr) m.copyinStatus(saved.data());
    }
    const double product = std::min(gain[0], 1e15) * std::min(gain[1], 1e15);
    const double score = params_.strong_product ? product
                                                : std::min(gain[0], gain[1]) * 1e3 +
                                                      std::max(gain[0], gain[1]) * 1e-3 + product * 1e-9;
    if (score > best_score) {
      best_score = score;
      best = object;
    }
  };
  ClpSimplex& edge_lp = probe ? *probe : lp_;
  for (std::size_t i = 0; i < k && !timeUp(); ++i) {
    const int col = cand[i].second;
    const double lo = edge_lp.columnLower()[col];
    const double up = edge_lp.columnUpper()[col];
    evaluate(
        edge_lp, [&](int v) { edge_lp.setColumnBounds(col, v, v); }, [&] { edge_lp.setColumnBounds(col, lo, up); },
        Branch{col, -1});
  }
  if (probe) {
    probe->unmarkHotStart(hot);
    hot = nullptr;
    probe.reset();
  }
  for (int r : set_rows) {
    if (timeUp()) break;
    const int row = n_ + r;
    const double lo = lp_.rowLower()[row];
    const double up = lp_.rowUpper()[row];
    evaluate(
        lp_, [&](int v) { v == 0 ? lp_.setRowBounds(row, lo, 2.0) : lp_.setRowBounds(row, 4.0, up); },
        [&] { lp_.setRowBounds(row, lo, up); }, Branch{-1, r});
  }
  lp_.setMaximumIterations(saved_iterations);
  if (best.row >= 0) {
    rows_[best.row].branch = true;  // pinned: open nodes refer to it by id
    best.row = rows_[best.row].id;
  }
  return best;
}

}  // namespace hnav::tsp::detail
