#include "tsp/branch_and_cut.hpp"

#include <ClpSimplex.hpp>
#include <CoinTypes.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>

#include "tsp/cuts.hpp"
#include "tsp/open_nodes.hpp"

namespace hnav::tsp::detail {
namespace {

class BranchAndCut {
 public:
  BranchAndCut(const CoreGraph& g, const std::vector<int>& tour, const BranchCutParams& params)
      : g_(g), n_(g.n), params_(params), best_tour_(tour), ub_(g.tourCost(tour)) {
    col_of_.assign(static_cast<std::size_t>(n_) * n_, -1);
    eliminated_.assign(static_cast<std::size_t>(n_) * n_, 0);
    w_.assign(static_cast<std::size_t>(n_) * n_, 0.0);
    lp_.setLogLevel(0);
    lp_.resize(n_, 0);
    for (int v = 0; v < n_; ++v) lp_.setRowBounds(v, 2.0, 2.0);
    lp_.setDualTolerance(1e-9);
    lp_.setPrimalTolerance(1e-9);
    lp_.scaling(0);  // 0/1/2 coefficients: nothing to scale, and rescaling every solve is costly
  }

  BranchCutOutcome run();

 private:
  enum class NodeResult { kPruned, kBranched, kTimeUp, kFailed };

  std::size_t idx(int u, int v) const { return static_cast<std::size_t>(u) * n_ + v; }
  bool timeUp() const { return std::chrono::steady_clock::now() > params_.deadline; }
  double effective(double bound) const { return g_.integral ? std::ceil(bound - 1e-7) : bound; }
  bool prunable(double bound) const {
    if (g_.integral) return effective(bound) >= ub_ - 1e-9;
    return bound >= ub_ - 0.5e-9 * std::max(1.0, std::abs(ub_));
  }
  void addColumns(const std::vector<std::pair<int, int>>& edges);
  void addRows(std::vector<CutRow> rows);
  void purgeRows();
  bool applyBounds(const SearchNode& node);
  bool solveLp();
  long double dualBound(std::vector<std::pair<double, std::size_t>>* negatives, std::vector<double>* rc);
  std::vector<CutRow> separate(const double* x, int depth);
  bool expandColumns();
  void fixByReducedCost();
  NodeResult processNode(SearchNode& node, std::vector<SearchNode>& children);
  int strongBranch(const double* x, int fallback, double z);
  void report(double lower);

  const CoreGraph& g_;
  int n_;
  BranchCutParams params_;
  ClpSimplex lp_;
  std::vector<std::pair<int, int>> col_edge_;
  std::vector<int> col_of_;
  std::vector<double> glb_, gub_;
  std::vector<char> eliminated_;
  std::vector<CutRow> rows_;
  std::vector<double> w_;
  int expansion_ = 0;
  std::vector<int> best_tour_;
  double ub_;
  // root data for reduced-cost fixing when the upper bound improves
  bool have_root_ = false;
  double root_bound_ = 0.0;
  std::vector<double> root_rc_;
  long nodes_ = 0;
  long lp_solves_ = 0;
  long pricing_rounds_ = 0;
  long cut_rounds_ = 0;
  long cuts_ = 0;
  long eliminated_count_ = 0;
  bool failed_ = false;
};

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
    obj.push_back(g_.c(u, v));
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
    rows_.push_back(std::move(row));
  }
  cuts_ += static_cast<long>(new_rows.size());
  lp_.addRows(static_cast<int>(lower.size()), lower.data(), upper.data(), starts.data(), cols.data(),
              elements.data());
}

void BranchAndCut::purgeRows() {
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
    if (rows_[r].age > 10) drop.push_back(row);
  }
  if (static_cast<int>(drop.size()) < std::max(20, n_ / 4)) return;
  lp_.deleteRows(static_cast<int>(drop.size()), drop.data());
  std::vector<CutRow> kept;
  std::size_t d = 0;
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    if (d < drop.size() && drop[d] == n_ + static_cast<int>(r)) {
      ++d;
    } else {
      kept.push_back(std::move(rows_[r]));
    }
  }
  rows_ = std::move(kept);
}

bool BranchAndCut::applyBounds(const SearchNode& node) {
  const int ncols = static_cast<int>(col_edge_.size());
  std::vector<double> lo = glb_;
  std::vector<double> up = gub_;
  bool feasible = true;
  for (auto [col, value] : node.fixes) {
    if (value < lo[col] || value > up[col]) feasible = false;
    lo[col] = value;
    up[col] = value;
  }
  for (int j = 0; j < ncols; ++j) lp_.setColumnBounds(j, lo[j], std::max(lo[j], up[j]));
  return feasible;
}

bool BranchAndCut::solveLp() {
  ++lp_solves_;
  lp_.dual();
  if (!lp_.isProvenOptimal() && !lp_.isProvenPrimalInfeasible()) {
    lp_.primal();
  }
  return lp_.isProvenOptimal();
}

long double BranchAndCut::dualBound(std::vector<std::pair<double, std::size_t>>* negatives, std::vector<double>* rc) {
  const double* y = lp_.dualRowSolution();
  const double* lo = lp_.columnLower();
  const double* up = lp_.columnUpper();
  std::vector<double> pi(n_, 0.0);
  long double bound = 0.0L;
  for (int v = 0; v < n_; ++v) bound += 2.0L * y[v];
  std::vector<std::pair<const CutSet*, double>> active;
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    const double yr = std::max(0.0, y[n_ + r]);
    if (yr <= 0.0) continue;
    bound += static_cast<long double>(rows_[r].rhs) * yr;
    for (const auto& s : rows_[r].sets) {
      active.emplace_back(&s, yr);
      for (std::size_t a = 0; a < s.nodes.size(); ++a) {
        const int u = s.nodes[a];
        pi[u] += yr;
        for (std::size_t b = a + 1; b < s.nodes.size(); ++b) w_[idx(u, s.nodes[b])] += yr;
      }
    }
  }
  if (rc != nullptr) rc->assign(static_cast<std::size_t>(n_) * n_, 0.0);
  for (int u = 0; u < n_; ++u) {
    for (int v = u + 1; v < n_; ++v) {
      if (!g_.allowed(u, v) || eliminated_[idx(u, v)] != 0) continue;
      const double r = g_.c(u, v) - y[u] - y[v] - pi[u] - pi[v] + 2.0 * w_[idx(u, v)];
      const int col = col_of_[idx(u, v)];
      const double l = col >= 0 ? lo[col] : 0.0;
      const double h = col >= 0 ? up[col] : 1.0;
      bound += r < 0.0 ? static_cast<long double>(r) * h : static_cast<long double>(r) * l;
      if (col < 0 && r < -1e-9 && negatives != nullptr) negatives->emplace_back(r, idx(u, v));
      if (rc != nullptr) (*rc)[idx(u, v)] = r;
    }
  }
  for (const auto& [s, yr] : active) {
    for (std::size_t a = 0; a < s->nodes.size(); ++a)
      for (std::size_t b = a + 1; b < s->nodes.size(); ++b) w_[idx(s->nodes[a], s->nodes[b])] = 0.0;
  }
  return bound;
}

std::vector<CutRow> BranchAndCut::separate(const double* x, int depth) {
  std::vector<CutRow> out = separateSubtourCuts(n_, col_edge_, x);
  if (params_.blossoms) {
    if (out.empty() && n_ <= params_.exact_blossom_max_nodes && depth <= params_.exact_blossom_max_depth) {
      separateCombsShrunk(n_, col_edge_, x, out);
      separateBlossomsExact(n_, col_edge_, x, out);
    }
    separateBlossomsHeuristic(n_, col_edge_, x, out);
  }
  return out;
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
                        [&](int a, int b) { return g_.c(u, a) < g_.c(u, b); });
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

void BranchAndCut::fixByReducedCost() {
  if (!have_root_) return;
  for (int u = 0; u < n_; ++u) {
    for (int v = u + 1; v < n_; ++v) {
      if (!g_.allowed(u, v) || eliminated_[idx(u, v)] != 0 || g_.isForced(u, v)) continue;
      const double r = root_rc_[idx(u, v)];
      const int col = col_of_[idx(u, v)];
      if (r > 0.0 && prunable(root_bound_ + r)) {
        eliminated_[idx(u, v)] = 1;
        ++eliminated_count_;
        if (col >= 0) gub_[col] = 0.0;
      } else if (r < 0.0 && col >= 0 && prunable(root_bound_ - r)) {
        glb_[col] = 1.0;
      }
    }
  }
}

BranchAndCut::NodeResult BranchAndCut::processNode(SearchNode& node, std::vector<SearchNode>& children) {
  ++nodes_;
  if (!applyBounds(node)) {
    node.bound = std::numeric_limits<double>::infinity();
    return NodeResult::kPruned;
  }
  double last_bound = -std::numeric_limits<double>::infinity();
  int stalled = 0;
  for (int round = 0;; ++round) {
    if (timeUp()) return NodeResult::kTimeUp;
    if (!solveLp()) {
      if (lp_.isProvenPrimalInfeasible()) {
        if (expandColumns()) {
          if (!applyBounds(node)) return NodeResult::kPruned;
          continue;
        }
        node.bound = std::numeric_limits<double>::infinity();
        return NodeResult::kPruned;
      }
      failed_ = true;
      return NodeResult::kFailed;
    }
    std::vector<std::pair<double, std::size_t>> negatives;
    const bool at_root = node.depth == 0;
    const double bound = static_cast<double>(dualBound(&negatives, nullptr));
    node.bound = std::max(node.bound, bound);
    if (prunable(node.bound)) return NodeResult::kPruned;
    if (!negatives.empty()) {
      std::sort(negatives.begin(), negatives.end());
      const std::size_t take = std::min<std::size_t>(negatives.size(), static_cast<std::size_t>(std::max(50, n_)));
      std::vector<std::pair<int, int>> edges;
      for (std::size_t i = 0; i < take; ++i) {
        edges.emplace_back(static_cast<int>(negatives[i].second / n_), static_cast<int>(negatives[i].second % n_));
      }
      ++pricing_rounds_;
      addColumns(edges);
      if (!applyBounds(node)) return NodeResult::kPruned;
      continue;
    }
    const double* x = lp_.primalColumnSolution();
    const int ncols = static_cast<int>(col_edge_.size());
    int branch_col = -1;
    double branch_score = -1.0;
    for (int j = 0; j < ncols; ++j) {
      const double f = std::min(x[j], 1.0 - x[j]);
      if (f <= kIntTol) continue;
      // Most fractional edge; ties go to the dearer edge.
      const double score = f + 1e-9 * g_.c(col_edge_[j].first, col_edge_[j].second);
      if (score > branch_score) {
        branch_score = score;
        branch_col = j;
      }
    }
    const double z = lp_.objectiveValue();
    if (z > last_bound + 1e-6 * std::max(1.0, std::abs(z))) {
      stalled = 0;
    } else {
      ++stalled;
    }
    last_bound = std::max(last_bound, z);
    const bool tailing = branch_col >= 0 && stalled >= (at_root ? 20 : 6);
    std::vector<CutRow> cuts = tailing ? std::vector<CutRow>{} : separate(x, node.depth);
    if (!cuts.empty()) {
      const std::size_t cap = static_cast<std::size_t>(std::max(30, n_));
      if (cuts.size() > cap) cuts.resize(cap);
      purgeRows();
      ++cut_rounds_;
      addRows(std::move(cuts));
      continue;
    }
    if (at_root && !have_root_) {
      root_bound_ = node.bound;
      dualBound(nullptr, &root_rc_);
      have_root_ = true;
      fixByReducedCost();
      report(effective(node.bound));
    }
    if (branch_col < 0) {
      // Integral, connected, degree 2: a tour.
      std::vector<std::vector<int>> adj(n_);
      for (int j = 0; j < ncols; ++j) {
        if (x[j] > 0.5) {
          adj[col_edge_[j].first].push_back(col_edge_[j].second);
          adj[col_edge_[j].second].push_back(col_edge_[j].first);
        }
      }
      std::vector<int> tour{0};
      int prev = -1;
      int cur = 0;
      bool ok = true;
      for (int k = 1; k < n_ && ok; ++k) {
        if (adj[cur].size() != 2) {
          ok = false;
          break;
        }
        const int nxt = adj[cur][0] != prev ? adj[cur][0] : adj[cur][1];
        prev = cur;
        cur = nxt;
        tour.push_back(cur);
      }
      if (ok) {
        const double cost = g_.tourCost(tour);
        if (cost < ub_) {
          ub_ = cost;
          best_tour_ = tour;
          fixByReducedCost();
        }
        node.bound = std::max(node.bound, std::min(z, cost));
        return NodeResult::kPruned;
      }
      failed_ = true;
      return NodeResult::kFailed;
    }
    if (node.depth <= params_.strong_max_depth) branch_col = strongBranch(x, branch_col, z);
    for (int value = 0; value <= 1; ++value) {  // the x = 1 child is processed first
      SearchNode child;
      child.bound = node.bound;
      child.depth = node.depth + 1;
      child.fixes = node.fixes;
      child.fixes.emplace_back(branch_col, static_cast<char>(value));
      children.push_back(std::move(child));
    }
    return NodeResult::kBranched;
  }
}

int BranchAndCut::strongBranch(const double* x_in, int fallback, double z) {
  const int ncols = static_cast<int>(col_edge_.size());
  std::vector<std::pair<double, int>> cand;
  for (int j = 0; j < ncols; ++j) {
    const double f = std::min(x_in[j], 1.0 - x_in[j]);
    if (f > kIntTol) cand.emplace_back(-(f + 1e-9 * g_.c(col_edge_[j].first, col_edge_[j].second)), j);
  }
  const std::size_t k = std::min<std::size_t>(cand.size(), static_cast<std::size_t>(params_.strong_candidates));
  if (k < 2) return fallback;
  std::partial_sort(cand.begin(), cand.begin() + static_cast<long>(k), cand.end());
  const int nstatus = ncols + lp_.getNumRows();
  const std::vector<unsigned char> saved(lp_.statusArray(), lp_.statusArray() + nstatus);
  const int saved_iterations = lp_.maximumIterations();
  lp_.setMaximumIterations(params_.strong_iterations);
  const double eps = 1e-6 * std::max(1.0, std::abs(z));
  int best = fallback;
  double best_score = -1.0;
  for (std::size_t i = 0; i < k && !timeUp(); ++i) {
    const int col = cand[i].second;
    const double lo = lp_.columnLower()[col];
    const double up = lp_.columnUpper()[col];
    double gain[2];
    for (int v = 0; v < 2; ++v) {
      lp_.setColumnBounds(col, v, v);
      lp_.dual();
      gain[v] = lp_.isProvenPrimalInfeasible() ? 1e30 : std::max(eps, lp_.objectiveValue() - z);
      lp_.setColumnBounds(col, lo, up);
      lp_.copyinStatus(saved.data());
    }
    const double score = std::min(gain[0], gain[1]) * 1e3 + std::max(gain[0], gain[1]) * 1e-3 +
                         std::min(gain[0], 1e15) * std::min(gain[1], 1e15) * 1e-9;
    if (score > best_score) {
      best_score = score;
      best = col;
    }
  }
  lp_.setMaximumIterations(saved_iterations);
  return best;
}

void BranchAndCut::report(double lower) {
  if (params_.progress == nullptr) return;
  const double gap = ub_ > 0 ? std::max(0.0, (ub_ - lower) / ub_) : 0.0;
  params_.progress->update(1.0 - std::min(1.0, gap), "branch-and-cut");
}

BranchCutOutcome BranchAndCut::run() {
  // Sparse start: forced edges, k nearest per node, the starting tour.
  std::vector<std::pair<int, int>> edges = g_.forced;
  const int k = n_ <= 40 ? n_ : params_.initial_neighbours;
  std::vector<int> cand;
  for (int u = 0; u < n_; ++u) {
    cand.clear();
    for (int v = 0; v < n_; ++v)
      if (g_.allowed(u, v)) cand.push_back(v);
    const int kk = std::min<int>(k, static_cast<int>(cand.size()));
    std::partial_sort(cand.begin(), cand.begin() + kk, cand.end(),
                      [&](int a, int b) { return g_.c(u, a) < g_.c(u, b); });
    for (int i = 0; i < kk; ++i) edges.emplace_back(u, cand[i]);
  }
  for (std::size_t i = 0; i < best_tour_.size(); ++i)
    edges.emplace_back(best_tour_[i], best_tour_[(i + 1) % best_tour_.size()]);
  addColumns(edges);

  OpenNodes open;
  open.push(SearchNode{});
  double closed_min = std::numeric_limits<double>::infinity();
  bool stopped = false;
  while (!open.empty()) {
    SearchNode node = open.pop();
    if (prunable(node.bound)) {
      closed_min = std::min(closed_min, effective(node.bound));
      continue;
    }
    std::vector<SearchNode> children;
    const NodeResult result = processNode(node, children);
    if (result == NodeResult::kPruned) {
      closed_min = std::min(closed_min, effective(node.bound));
    } else if (result == NodeResult::kBranched) {
      // Depth first (children[1], x = 1, next): every LP re-solves from its parent's basis, and with the LK tour
      // as the upper bound the order barely changes how many nodes must be processed.
      open.dive(std::move(children[0]));
      open.dive(std::move(children[1]));
    } else {
      open.push(std::move(node));
      stopped = true;
      break;
    }
    if (nodes_ % 16 == 0) report(std::min(closed_min, open.empty() ? ub_ : effective(open.minBound())));
  }
  BranchCutOutcome out;
  double lower = std::min(closed_min, ub_);
  if (!open.empty()) lower = std::min(lower, effective(open.minBound()));
  out.tour = best_tour_;
  out.cost = ub_;
  out.lower_bound = std::max(lower, -std::numeric_limits<double>::max());
  out.root_bound = have_root_ ? effective(root_bound_) : out.lower_bound;
  out.optimal = !stopped && open.empty();
  out.time_limit = stopped && !failed_;
  out.lp_failure = failed_;
  out.nodes = nodes_;
  out.cuts = cuts_;
  out.columns = static_cast<long>(col_edge_.size());
  out.eliminated = eliminated_count_;
  return out;
}

}  // namespace

BranchCutOutcome branchAndCut(const CoreGraph& graph, const std::vector<int>& start_tour,
                              const BranchCutParams& params) {
  BranchAndCut solver(graph, start_tour, params);
  return solver.run();
}

}  // namespace hnav::tsp::detail
