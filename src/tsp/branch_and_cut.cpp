#include "tsp/branch_and_cut.hpp"

#include <CoinTypes.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include "hnav/core/progress.hpp"
#include "tsp/branch_and_cut_search.hpp"

namespace hnav::tsp::detail {

namespace {

/// The power of two that brings the largest allowed cost into [1, 2^16] (1 when it already is, or is 0).
double lpScale(const CoreGraph& g) {
  double largest = 0.0;
  for (int u = 0; u < g.n; ++u)
    for (int v = u + 1; v < g.n; ++v)
      if (g.allowed(u, v)) largest = std::max(largest, g.c(u, v));
  if (largest == 0.0 || (largest >= 1.0 && largest <= 0x1p16)) return 1.0;
  int exponent = 0;
  std::frexp(largest, &exponent);  // largest = f · 2^exponent, f in [0.5, 1)
  return std::ldexp(1.0, largest > 1.0 ? 16 - exponent : 1 - exponent);
}

}  // namespace

std::pair<double, std::size_t> poolCombFilter(const BranchCutParams& params, int depth) {
  if (!params.pool_take_filtered || depth <= 0) return {0.0, 0};
  return {params.deep_comb_min_violation, static_cast<std::size_t>(std::max(0, params.deep_comb_limit))};
}

double poolWeakThreshold(const BranchCutParams& params, int depth) {
  return depth > 0 ? std::max(0.0, params.pool_weak_violation) : 0.0;
}

BranchAndCut::BranchAndCut(const CoreGraph& g, const std::vector<int>& tour, const BranchCutParams& params)
    : g_(g),
      n_(g.n),
      scale_(lpScale(g)),
      params_(params),
      pool_(params.pool_capacity_per_node * g.n, params.pool_max_age),
      best_tour_(tour),
      ub_(g.tourCost(tour) * scale_) {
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
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    if (!rows_[r].branch) continue;
    double rlo = rows_[r].rhs;
    double rup = COIN_DBL_MAX;
    for (auto [id, value] : node.set_fixes) {
      if (id != rows_[r].id) continue;
      if (value == 0) rup = 2.0;
      if (value == 1) rlo = 4.0;
    }
    if (rlo > rup) feasible = false;
    lp_.setRowBounds(n_ + static_cast<int>(r), rlo, std::max(rlo, rup));
  }
  return feasible;
}

bool BranchAndCut::solveLp() {
  const Stopwatch watch;
  const long cut_rows = lp_.getNumRows() - n_;
  ++lp_solves_;
  lp_rows_sum_ += cut_rows;
  lp_rows_max_ = std::max(lp_rows_max_, cut_rows);
  lp_.dual();
  if (!lp_.isProvenOptimal() && !lp_.isProvenPrimalInfeasible()) {
    lp_.primal();
  }
  lp_seconds_ += watch.cpuSeconds();
  return lp_.isProvenOptimal();
}

bool BranchAndCut::resolveFromSlackBasis() {
  const Stopwatch watch;
  lp_.allSlackBasis(true);
  lp_.dual();
  lp_seconds_ += watch.cpuSeconds();
  return lp_.isProvenPrimalInfeasible();
}

std::vector<CutRow> BranchAndCut::separate(const double* x, int depth, bool exact, bool* ran_exact,
                                           bool* weak_pool) {
  *ran_exact = false;
  *weak_pool = false;
  std::vector<CutRow> out = separateSubtourCuts(n_, col_edge_, x);
  if (!params_.blossoms) return out;
  if (out.empty() && params_.cut_pool && depth >= params_.pool_min_depth) {
    // Pooled rows first: re-adding a known violated row is cheaper than finding a new one. With pool_take_filtered,
    // below the root only those the round's comb filter (limitCombRows in processNode) will keep are taken, the
    // others stay pooled, so a round whose pooled rows all fall below deep_comb_min_violation separates instead of
    // branching on nothing.
    // pool_weak_violation: a pool whose violated rows are all weak combs ends the round (the caller branches).
    const auto [comb_min_violation, comb_limit] = poolCombFilter(params_, depth);
    const double weak_below = poolWeakThreshold(params_, depth);
    *weak_pool = pool_.takeViolated(col_edge_, x, static_cast<std::size_t>(std::max(30, n_)), out,
                                    comb_min_violation, comb_limit, weak_below);
    if (*weak_pool) return out;
    pool_rows_ += static_cast<long>(out.size());
    if (static_cast<int>(out.size()) >= params_.pool_enough) return out;
  }
  // Below the root the exact separators may wait until the fast heuristic finds nothing (exact_fallback).
  const bool fallback = params_.exact_fallback && depth > 0;
  if (fallback && out.empty()) separateBlossomsHeuristic(n_, col_edge_, x, out);
  if (out.empty() && exact) {  // exact = false: stopped at this node (exact_stop_fraction)
    if (n_ <= params_.exact_blossom_max_nodes && depth <= params_.exact_blossom_max_depth) {
      separateCombsShrunk(n_, col_edge_, x, out);
      separateBlossomsExact(n_, col_edge_, x, out);
      *ran_exact = true;
    } else if (params_.gomory_hu_blossoms && depth <= params_.gomory_hu_max_depth) {
      separateBlossomsGomoryHu(n_, col_edge_, x, out);
    }
  }
  if (!fallback) separateBlossomsHeuristic(n_, col_edge_, x, out);
  if (params_.tighten_combs && depth <= params_.tighten_max_depth) {
    // Tighten the combs just found and the LP's combs that are nearly tight at x.
    std::vector<const CutRow*> candidates;
    for (const CutRow& r : out)
      if (r.sets.size() > 1) candidates.push_back(&r);
    const double* act = lp_.primalRowSolution();
    for (std::size_t r = 0; r < rows_.size(); ++r)
      if (rows_[r].sets.size() > 1 && act[n_ + static_cast<int>(r)] < rows_[r].rhs + params_.tighten_slack)
        candidates.push_back(&rows_[r]);
    std::vector<CutRow> tightened;
    tightenCombs(n_, col_edge_, x, candidates, tightened);
    for (CutRow& r : tightened) out.push_back(std::move(r));
  }
  return out;
}

BranchAndCut::NodeResult BranchAndCut::processNode(SearchNode& node, std::vector<SearchNode>& children) {
  ++nodes_;
  if (!applyBounds(node)) {
    node.bound = std::numeric_limits<double>::infinity();
    return NodeResult::kPruned;
  }
  double last_bound = -std::numeric_limits<double>::infinity();
  int stalled = 0;
  // exact_stop_fraction: the LP value of the round whose cuts came from the exact separators (NaN: none pending)
  double exact_z = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> history;  // LP value per cutting round of this node
  bool retried = false;          // the integral-node check was repeated from a slack basis
  for (int round = 0;; ++round) {
    if (timeUp()) return NodeResult::kTimeUp;
    if (!solveLp()) {
      if (!lp_.isProvenPrimalInfeasible()) {
        failed_ = true;
        return NodeResult::kFailed;
      }
      // Farkas pricing: closed on CLP's ray checked over every edge, or the edges the ray prices negative are added;
      // the expansion (25 nearest edges per city, then every edge for good) only when the ray says nothing.
      std::vector<std::pair<int, int>> ray_edges;
      if (params_.farkas_pricing && infeasibilityProved(&ray_edges)) {
        node.bound = std::numeric_limits<double>::infinity();
        ++ray_closed_;
        return NodeResult::kPruned;
      }
      if (!ray_edges.empty()) {
        ++ray_priced_;
        addColumns(ray_edges);
        if (!applyBounds(node)) return NodeResult::kPruned;
        continue;
      }
      if (expandColumns()) {
        if (!applyBounds(node)) return NodeResult::kPruned;
        continue;
      }
      // Closed only on a checked certificate; without one the search cannot claim optimality. CLP sometimes
      // declares a node infeasible with no ray (or one too weak for the check): the dual simplex from a slack
      // basis is asked once more. Should it find the LP optimal after all, the node goes on with that solution
      // (its bound is made rigorous below like any other); otherwise the search gives up.
      bool closed = infeasibilityProved();
      if (!closed && resolveFromSlackBasis()) {
        closed = infeasibilityProved();
        if (!closed) {
          failed_ = true;
          return NodeResult::kFailed;
        }
      }
      if (closed) {
        node.bound = std::numeric_limits<double>::infinity();
        return NodeResult::kPruned;
      }
      if (!lp_.isProvenOptimal()) {
        failed_ = true;
        return NodeResult::kFailed;
      }
    }
    std::vector<std::pair<double, std::size_t>> negatives;
    const bool at_root = node.depth == 0;
    const double bound = dualBound(&negatives, nullptr);
    node.bound = std::max(node.bound, bound);
    if (prunable(node.bound)) {
      if (!at_root && params_.purge_on_exit) purgeRows(0, 1);
      return NodeResult::kPruned;
    }
    if (!negatives.empty()) {
      std::sort(negatives.begin(), negatives.end());
      const std::size_t take = std::min<std::size_t>(negatives.size(), static_cast<std::size_t>(std::max(50, n_)));
      std::vector<std::pair<int, int>> edges;
      for (std::size_t i = 0; i < take; ++i) {
        edges.emplace_back(static_cast<int>(negatives[i].second / n_), static_cast<int>(negatives[i].second % n_));
      }
      addColumns(edges);
      if (!applyBounds(node)) return NodeResult::kPruned;
      continue;
    }
    const double* x = lp_.primalColumnSolution();
    int branch_col = mostFractionalColumn(x);
    const double z = lp_.objectiveValue();
    if (z > last_bound + 1e-6 * std::max(1.0, std::abs(z))) {
      stalled = 0;
    } else {
      ++stalled;
    }
    last_bound = std::max(last_bound, z);
    history.push_back(z);
    // Tailing off: few rounds without progress, or (below the root) a bound that rose by less than a fraction of
    // the remaining gap over the last tail_rounds rounds: branching then pays more than cutting.
    const std::size_t w = static_cast<std::size_t>(params_.tail_rounds);
    const bool slow = !at_root && params_.tail_fraction > 0.0 && history.size() > w &&
                      z - history[history.size() - 1 - w] < params_.tail_fraction * (ub_ - z);
    const bool tailing = branch_col >= 0 && (slow || stalled >= (at_root ? 20 : 6));
    if (!at_root && params_.exact_stop_fraction > 0.0 && !std::isnan(exact_z)) {
      if (z - exact_z < params_.exact_stop_fraction * (ub_ - z)) node.exact_stopped = true;
      exact_z = std::numeric_limits<double>::quiet_NaN();
    }
    const Stopwatch separation_watch;
    bool ran_exact = false;
    bool weak_pool = false;
    std::vector<CutRow> cuts = tailing ? std::vector<CutRow>{}
                                       : separate(x, node.depth, at_root || !node.exact_stopped, &ran_exact,
                                                  &weak_pool);
    if (ran_exact && !at_root) ++deep_exact_rounds_;
    if (ran_exact && !cuts.empty()) exact_z = z;
    separation_seconds_ += separation_watch.cpuSeconds();
    if (!at_root && !cuts.empty() && (params_.deep_comb_limit > 0 || params_.deep_comb_min_violation > 0.0))
      limitCombRows(col_edge_, x, params_.deep_comb_min_violation,
                    static_cast<std::size_t>(std::max(0, params_.deep_comb_limit)), cuts);
    if (!cuts.empty()) {
      const std::size_t cap = static_cast<std::size_t>(std::max(30, n_));
      if (cuts.size() > cap) cuts.resize(cap);
      purgeRows(10, std::max(20, n_ / 4));
      if (!at_root && params_.deep_row_limit > 0) {
        const long incoming = std::count_if(cuts.begin(), cuts.end(), [](const CutRow& r) { return r.sets.size() > 1; });
        capCombRows(params_.deep_row_limit, static_cast<int>(incoming));
      }
      addRows(std::move(cuts));
      continue;
    }
    if (at_root && !have_root_) {
      // Fixing adds reduced costs to the bound of the same duals, so both come from this last root LP.
      root_bound_ = dualBound(nullptr, &root_rc_);
      have_root_ = true;
      root_seconds_ = run_watch_.cpuSeconds();
      fixByReducedCost();
      if (params_.root_lk_kicks > 0 && branch_col >= 0) improveTourFromRoot();  // an integral root is a tour
      report(effective(node.bound));
    }
    if (branch_col < 0) {
      // An integral LP optimum: a tour, if the check passes, and the node is closed only if its rigorous bound
      // proves that nothing in it beats the incumbent (an LP solved too loosely for that counts as a failure).
      const bool tour = acceptTour(x);
      if (tour && prunable(node.bound)) {
        if (!at_root && params_.purge_on_exit) purgeRows(0, 1);
        return NodeResult::kPruned;
      }
      // CLP may stop at an integral point that is no tour, or with duals too loose for the rigorous bound: the
      // node's LP is solved once more from a slack basis and the node goes on from that solution (its bound made
      // rigorous as always); a second failure ends the search.
      if (!retried) {
        retried = true;
        lp_.allSlackBasis(true);
        continue;
      }
      failed_ = true;
      return NodeResult::kFailed;
    }
    if (!at_root && params_.deep_purge && purgeRows(0, 1)) {
      // Only slack rows left: the same optimum, and a basis of the smaller LP for strong branching. Should the
      // re-solve fail, the round starts over (its failures are handled as any LP's are).
      if (!solveLp()) continue;
      x = lp_.primalColumnSolution();
      const int purged_col = mostFractionalColumn(x);
      if (purged_col >= 0) branch_col = purged_col;
    }
    if (!at_root && params_.node_fixing) fixAtNode(node);  // for both children
    if (weak_pool) ++weak_pool_branches_;  // counted here: a failed re-solve above starts the round over
    Branch branch{branch_col, -1};
    if (node.depth <= params_.strong_max_depth) {
      const Stopwatch strong_watch;
      branch = strongBranch(x, branch_col, z);
      strong_seconds_ += strong_watch.cpuSeconds();
    }
    appendChildren(node, branch, params_.exact_stop_inherit, children);
    return NodeResult::kBranched;
  }
}

int BranchAndCut::mostFractionalColumn(const double* x) const {
  const int ncols = static_cast<int>(col_edge_.size());
  int branch_col = -1;
  double branch_score = -1.0;
  for (int j = 0; j < ncols; ++j) {
    const double f = std::min(x[j], 1.0 - x[j]);
    if (f <= kIntTol) continue;
    // Most fractional edge; ties go to the dearer edge.
    const double score = f + 1e-9 * cost(col_edge_[j].first, col_edge_[j].second);
    if (score > branch_score) {
      branch_score = score;
      branch_col = j;
    }
  }
  return branch_col;
}

void BranchAndCut::appendChildren(const SearchNode& node, const Branch& branch, bool inherit_exact_stop,
                                  std::vector<SearchNode>& children) {
  for (int value = 0; value <= 1; ++value) {  // the x = 1 (x(δ(S)) ≥ 4) child is processed first
    SearchNode child;
    child.bound = node.bound;
    child.depth = node.depth + 1;
    child.fixes = node.fixes;
    child.set_fixes = node.set_fixes;
    child.exact_stopped = node.exact_stopped && inherit_exact_stop;
    if (branch.row >= 0) {
      child.set_fixes.emplace_back(branch.row, static_cast<char>(value));
    } else {
      child.fixes.emplace_back(branch.col, static_cast<char>(value));
    }
    children.push_back(std::move(child));
  }
}

void BranchAndCut::report(double lower) {
  if (params_.progress == nullptr) return;
  const double gap = ub_ > 0 ? std::max(0.0, (ub_ - lower) / ub_) : 0.0;
  params_.progress->update(1.0 - std::min(1.0, gap), "branch-and-cut");
}

BranchCutOutcome BranchAndCut::run() {
  run_watch_.restart();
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
                      [&](int a, int b) { return cost(u, a) < cost(u, b); });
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
      // Depth first by default (children[1], x = 1, next): every LP re-solves from its parent's basis; best first
      // (params_.best_first) processes no node whose bound a better tour found later would prune.
      for (SearchNode& child : children) {
        if (params_.best_first) {
          open.push(std::move(child));
        } else {
          open.dive(std::move(child));
        }
      }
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
  out.cost = g_.tourCost(best_tour_);
  out.lower_bound = std::max(lower / scale_, -std::numeric_limits<double>::max());
  out.root_bound = have_root_ ? effective(root_bound_) / scale_ : out.lower_bound;
  out.optimal = !stopped && open.empty();
  out.time_limit = stopped && !failed_;
  out.lp_failure = failed_;
  out.nodes = nodes_;
  out.cuts = cuts_;
  out.columns = static_cast<long>(col_edge_.size());
  out.eliminated = eliminated_count_;
  out.lp_seconds = lp_seconds_;
  out.separation_seconds = separation_seconds_;
  out.strong_seconds = strong_seconds_;
  out.lp_rows_max = lp_rows_max_;
  out.pool_rows = pool_rows_;
  out.deep_exact_rounds = deep_exact_rounds_;
  out.weak_pool_branches = weak_pool_branches_;
  out.root_seconds = have_root_ ? root_seconds_ : run_watch_.cpuSeconds();
  out.node_fixed = node_fixed_;
  out.node_fixed_ones = node_fixed_ones_;
  out.ray_closed = ray_closed_;
  out.ray_priced = ray_priced_;
  out.root_lk_gain = root_lk_gain_ / scale_;
  out.lp_rows_mean = lp_solves_ > 0 ? static_cast<double>(lp_rows_sum_) / static_cast<double>(lp_solves_) : 0.0;
  return out;
}

BranchCutOutcome branchAndCut(const CoreGraph& graph, const std::vector<int>& start_tour,
                              const BranchCutParams& params) {
  BranchAndCut solver(graph, start_tour, params);
  return solver.run();
}

}  // namespace hnav::tsp::detail
