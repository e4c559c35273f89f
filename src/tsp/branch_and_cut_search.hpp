#pragma once
// Internal: the state of one branch-and-cut search (sparse CLP model, cut rows, upper bound) shared by
// branch_and_cut.cpp (LP, cutting, pricing, node loop), safe_bound.cpp (what the proof rests on: the rigorous dual
// bound, reduced-cost fixing, the check of accepted tours) and strong_branching.cpp (the branching object).
//
// Units: the LP sees every cost times scale_, a power of two that brings the largest cost into [1, 2^16] (1 when it
// already is). The scaling is exact, so bounds and tour costs convert back without rounding, and CLP's absolute
// tolerances (1e-9) act as tolerances relative to the cost scale. ub_, node bounds and reduced costs are in LP units.

#include <ClpSimplex.hpp>

#include <chrono>
#include <cmath>
#include <utility>
#include <vector>

#include "tsp/branch_and_cut.hpp"
#include "tsp/cuts.hpp"
#include "tsp/open_nodes.hpp"

namespace hnav::tsp::detail {

/// One exact search: construct, then run() once.
class BranchAndCut {
 public:
  BranchAndCut(const CoreGraph& g, const std::vector<int>& tour, const BranchCutParams& params);
  BranchCutOutcome run();

 private:
  enum class NodeResult { kPruned, kBranched, kTimeUp, kFailed };
  /// What a node branches on: a column (children x_e = 0 and x_e = 1) or a subtour row (x(δ(S)) = 2 and ≥ 4).
  struct Branch {
    int col = -1;  ///< column index, or -1
    int row = -1;  ///< row id (CutRow::id) of a subtour row, or -1
  };

  std::size_t idx(int u, int v) const { return static_cast<std::size_t>(u) * n_ + v; }
  bool timeUp() const { return std::chrono::steady_clock::now() > params_.deadline; }
  /// Cost of edge (u, v) in LP units.
  double cost(int u, int v) const { return g_.c(u, v) * scale_; }
  /// The best bound a rigorous lower bound on a node implies: for integer costs no tour costs less than the next
  /// integer (in problem units) at or above it, so it is rounded up exactly, without a tolerance.
  double effective(double bound) const { return g_.integral ? std::ceil(bound / scale_) * scale_ : bound; }
  /// A node whose rigorous lower bound is this cannot hold a better tour: for integer costs none cheaper than ub_
  /// (exact), for real costs none cheaper by more than 0.5e-9 relative (so `optimal` means within 1e-9).
  bool prunable(double bound) const {
    if (g_.integral) return effective(bound) >= ub_;
    return bound >= ub_ - 0.5e-9 * std::max(1.0, std::abs(ub_));
  }
  void addColumns(const std::vector<std::pair<int, int>>& edges);
  void addRows(std::vector<CutRow> rows);
  /// Drops the unpinned rows slack with a zero dual for more than max_age rounds (ages counted here), if at least
  /// min_rows of them (and one) are found; true when rows were dropped.
  bool purgeRows(int max_age, int min_rows);
  /// deep_row_limit: drops slack zero-dual comb rows (longest slack, then most slack first) until at most
  /// limit − incoming unpinned comb rows remain, or none such is left; true when rows were dropped.
  bool capCombRows(int limit, int incoming);
  /// Drops rows at `drop` (LP row indices, ascending) from the LP and rows_, into the pool when it is on.
  void dropRows(const std::vector<int>& drop);
  bool applyBounds(const SearchNode& node);
  bool solveLp();
  /// Re-solves the node's LP with the dual simplex from a slack basis; true if CLP finds it infeasible again.
  bool resolveFromSlackBasis();
  // safe_bound.cpp
  /// Rigorous lower bound B(y) of the node from the current LP duals (LP units); the negative reduced costs of
  /// edges outside the LP into *negatives, all reduced costs into *rc (root fixing), when given.
  /// With col_rc, (reduced cost, its rounding-error bound) per LP column (node fixing).
  double dualBound(std::vector<std::pair<double, std::size_t>>* negatives, std::vector<double>* rc,
                   std::vector<std::pair<double, double>>* col_rc = nullptr);
  /// B(y) for row multipliers y with the costs times cost_weight (1, or 0 for an infeasibility certificate).
  double lagrangianBound(const double* y, double cost_weight, std::vector<std::pair<double, std::size_t>>* negatives,
                         std::vector<double>* rc, std::vector<std::pair<double, double>>* col_rc = nullptr);
  /// node_fixing, as the node branches: fixes, for its subtree (node.fixes, which its children inherit; the LP's
  /// bounds stay as they are for strong branching), every column free at the LP's bounds whose reduced cost at the
  /// current duals shows that forcing it the other way lifts the rigorous bound B of those duals to where the node
  /// would be pruned; returns how many.
  int fixAtNode(SearchNode& node);
  /// True when CLP's infeasibility ray, checked rigorously, proves the node's LP infeasible. Otherwise, with
  /// ray_edges, the edges outside the LP (at most max(50, n), most negative first) whose ray reduced costs keep the
  /// ray from proving the node, when the ray proves the LP's own columns infeasible (none: cleared or untouched).
  bool infeasibilityProved(std::vector<std::pair<int, int>>* ray_edges = nullptr);
  /// The cuts of one round at x; exact = false leaves out Padberg–Rao and the path-tooth combs. *ran_exact tells
  /// whether those ran, *weak_pool whether the round stopped on a weak pool (pool_weak_violation; no cuts then).
  std::vector<CutRow> separate(const double* x, int depth, bool exact, bool* ran_exact, bool* weak_pool);
  bool expandColumns();
  void fixByReducedCost();
  NodeResult processNode(SearchNode& node, std::vector<SearchNode>& children);
  /// The LP column to branch on when no cut is found: the most fractional edge, or -1 if x is integral.
  int mostFractionalColumn(const double* x) const;
  /// The two children of a node branching on `branch` (the x = 1 / x(δ(S)) ≥ 4 child first when popped).
  static void appendChildren(const SearchNode& node, const Branch& branch, bool inherit_exact_stop,
                             std::vector<SearchNode>& children);
  bool acceptTour(const double* x);
  // root_tour.cpp
  /// root_lk_kicks: Lin–Kernighan from the incumbent on the root's reduced-cost candidate lists; a better tour
  /// becomes the incumbent (and re-fixes by the root's reduced costs).
  void improveTourFromRoot();
  // strong_branching.cpp
  Branch strongBranch(const double* x, int fallback, double z);
  std::vector<int> branchSetRows(const double* x);
  void report(double lower);

  const CoreGraph& g_;
  int n_;
  double scale_ = 1.0;          ///< LP units per problem unit (a power of two)
  BranchCutParams params_;
  ClpSimplex lp_;
  std::vector<std::pair<int, int>> col_edge_;  ///< column -> edge (u < v)
  std::vector<int> col_of_;                    ///< n*n: edge -> column or -1
  std::vector<double> glb_, gub_;              ///< global column bounds (forced edges, reduced-cost fixing)
  std::vector<char> eliminated_;               ///< n*n: edges fixed to 0 for good
  std::vector<CutRow> rows_;                   ///< cut rows; LP row n + r is rows_[r]
  CutPool pool_;                               ///< rows purged from the LP
  std::vector<double> w_;                      ///< n*n scratch of dualBound
  int expansion_ = 0;
  int next_row_id_ = 0;
  std::vector<int> best_tour_;
  double ub_;
  // root data for reduced-cost fixing when the upper bound improves
  bool have_root_ = false;
  double root_bound_ = 0.0;
  std::vector<double> root_rc_;
  std::vector<double> root_magnitude_;  ///< per node |y_v| + 2 Σ |y_r| over cut sets holding v, root duals
  double root_gamma_ = 0.0;             ///< relative rounding-error factor of root_rc_ (see safe_bound.cpp)
  std::vector<double> magnitude_scratch_;  ///< dualBound's per-node magnitudes (kept to reuse the storage)
  long nodes_ = 0;
  long cuts_ = 0;
  double lp_seconds_ = 0.0;          ///< profile: CPU seconds of node LP solves
  double separation_seconds_ = 0.0;  ///< profile: CPU seconds of separation
  double strong_seconds_ = 0.0;      ///< profile: CPU seconds of strong branching
  long lp_solves_ = 0;               ///< profile: node LP solves
  long lp_rows_sum_ = 0;             ///< profile: cut rows summed over those solves
  long lp_rows_max_ = 0;             ///< profile: most cut rows of one
  long pool_rows_ = 0;               ///< rows taken back from the pool
  long deep_exact_rounds_ = 0;       ///< rounds below the root that ran the exact separators
  long weak_pool_branches_ = 0;      ///< nodes that branched on a weak pool
  long ray_closed_ = 0;              ///< see BranchCutOutcome::ray_closed
  long ray_priced_ = 0;              ///< see BranchCutOutcome::ray_priced
  long node_fixed_ones_ = 0;         ///< of node_fixed_, the columns fixed to 1
  long node_fixed_ = 0;              ///< columns fixed by node_fixing
  double root_seconds_ = 0.0;        ///< CPU seconds until the root's cutting ended
  Stopwatch run_watch_;              ///< started by run()
  double root_lk_gain_ = 0.0;        ///< incumbent shortened by improveTourFromRoot (LP units)
  long eliminated_count_ = 0;
  bool failed_ = false;
};

}  // namespace hnav::tsp::detail
