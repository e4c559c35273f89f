#pragma once
// Internal: exact branch-and-cut on the subtour-elimination LP of a core graph, solved with COIN-OR CLP.

#include <chrono>
#include <cstddef>
#include <utility>
#include <vector>

#include "hnav/core/progress.hpp"
#include "tsp/core_graph.hpp"

namespace hnav::tsp::detail {

/// Settings of the exact search.
struct BranchCutParams {
  std::chrono::steady_clock::time_point deadline;  ///< wall-clock end of the search
  int initial_neighbours = 8;                       ///< k of the k-nearest edges the sparse LP starts from
  bool blossoms = true;                             ///< add fast-blossom comb cuts
  int exact_blossom_max_nodes = 400;                ///< Padberg–Rao blossoms and path-tooth combs up to this n
  int exact_blossom_max_depth = 0;                  ///< ... and at branch-and-bound depths up to this
  /// Below the root, run those exact separators only in rounds where the subtour and fast-blossom separators
  /// found nothing (false: in every round without subtour cuts, as at the root).
  bool exact_fallback = false;
  bool gomory_hu_blossoms = false;                  ///< elsewhere, Letchford–Reinelt–Theis blossoms ...
  int gomory_hu_max_depth = 1000000;                ///< ... at depths up to this
  bool tighten_combs = false;                       ///< tighten new combs and the LP's nearly tight ones ...
  int tighten_max_depth = 1000000;                  ///< ... at depths up to this
  double tighten_slack = 0.1;                       ///< LP combs with x-slack below this are tightened
  bool cut_pool = false;                            ///< keep purged rows and re-add them when violated
  int pool_enough = 1;                              ///< this many pooled rows skip the blossom separators
  /// The pool is searched at depths from this on (0: the root too; 1: the root separates as without a pool, and its
  /// purged rows still go to the pool).
  int pool_min_depth = 0;
  int pool_capacity_per_node = 20;                  ///< pool size limit, rows per city
  int pool_max_age = 200;                           ///< pooled rows unviolated for this many checks are dropped
  /// Below the root, the pool hands out only the comb rows the round's comb filter (deep_comb_min_violation,
  /// deep_comb_limit) keeps, the others stay pooled; false (default): every violated pooled row, and the filter
  /// then drops the combs it rejects. Off: on the tuning seeds 1–5 it took 129.8 → 144.1 s CPU on 19 instances
  /// (docs/benchmarks.md, "Stopping exact separation below the root").
  bool pool_take_filtered = false;
  /// Cheap branching below the root (a tailing-off test that costs one pass over the pool): in a round whose subtour
  /// separation finds nothing, when the cut pool holds violated rows and every one is a comb violated by less than
  /// this, the node branches at once, without the blossom separators, and those rows leave the pool (so that the
  /// children, whose LPs are close to this one, separate instead of branching on the same rows); 0 = off (default;
  /// the solver's schedule for symmetric instances sets 0.2). The pool did this unintentionally with 0.1 before
  /// (= deep_comb_min_violation: the round's filter dropped every pooled row); docs/benchmarks.md, "Cheap branching
  /// on a weak pool".
  double pool_weak_violation = 0.0;
  /// Below the root, a node stops running the exact separators (Padberg–Rao blossoms, path-tooth combs, and
  /// the Gomory–Hu blossom fallback with them) for the rest of its cutting rounds once a round that ran them
  /// raised its LP value by less than this fraction of the remaining gap (incumbent − LP value); subtour cuts,
  /// the pool and the fast heuristic still run (default 0: off; 0.1 with pool_take_filtered took the report seeds
  /// 56–60 from 166.2 to 194.5 s CPU, docs/benchmarks.md).
  double exact_stop_fraction = 0.0;
  /// ... and the node's children (and their subtrees) start with the exact separators stopped too.
  bool exact_stop_inherit = false;
  int tail_rounds = 3;                              ///< below the root, cutting stops when the last tail_rounds
  double tail_fraction = 0.0;                       ///< ... rounds raised the bound by less than this of the gap (0 = off)
  int strong_candidates = 0;                        ///< fractional edges tried by strong branching (0 = off)
  int strong_sets = 0;                              ///< subtour sets with x(δ(S)) near 3 tried too (0 = off)
  int strong_max_depth = 8;                         ///< strong branching only down to this depth
  int strong_iterations = 100;                      ///< dual simplex iterations per strong-branching child
  /// Strong-branching children restart from one factorised copy of the node's basis (CLP's hot start) instead of
  /// re-factorising from its status array each time.
  bool strong_hot_start = true;
  /// Below the root, the comb rows (blossoms and combs) one cutting round may add: the most violated, at most this
  /// many (0 = no limit beyond the max(30, n) rows of any round), each violated by at least deep_comb_min_violation.
  int deep_comb_limit = 0;
  double deep_comb_min_violation = 0.0;             ///< ... (0 = every violated comb, kViolation)
  /// Below the root, a node about to branch drops every slack row with a zero dual at once (false: only rows slack
  /// for more than 10 rounds, and only when at least max(20, n / 4) of them have piled up).
  bool deep_purge = false;
  /// Below the root, a node that ends without branching (pruned or proved after an optimal LP) drops every slack
  /// row with a zero dual as well, so the rows a closed subtree added do not pass on to the next node's LP
  /// (false: rows leave only as deep_purge and the age rule say).
  bool purge_on_exit = false;
  /// Below the root, the most unpinned comb rows (two or more sets) the LP may hold: when a round's new rows would
  /// pass it, the LP's slack comb rows with a zero dual leave first, longest slack first (then most slack), until
  /// they fit or none is left (0 = no limit). Tight rows and subtour rows are never dropped by it.
  int deep_row_limit = 0;
  /// Strong-branching score: true = product of the two children's bound gains (Concorde's rule), false = the
  /// weaker child's gain first (the product only breaks ties).
  bool strong_product = false;
  /// Node order: true = the open node of least bound next (best first), false = depth first (each LP re-solves
  /// from its parent's basis).
  bool best_first = false;
  /// Below the root, reduced-cost fixing at every node that branches: an LP column free in the node whose rigorous
  /// reduced cost r (the duals and error margin of the node's bound B, safe_bound.cpp) shows that B + |r| cannot
  /// beat the incumbent is fixed (to 0 when r > 0, to 1 when r < 0) in both children and their subtrees (default
  /// false: only the root's reduced costs fix edges, for good).
  bool node_fixing = false;
  /// node_fixing fixes columns to 1 as well (r < 0; default true); false fixes only to 0 (r > 0): screened on the
  /// tuning set, not adopted (uniform/300/4 1.44 × main's CPU; docs/benchmarks.md, "Why node fixing saved no CPU").
  bool node_fix_ones = true;
  /// A node LP that CLP finds infeasible is first checked against CLP's ray over every edge (closed when it proves
  /// the node) and otherwise gets the edges outside the LP that the ray prices negative (Farkas pricing); false:
  /// the LP grows by the 25 nearest edges per city, then by every edge for the rest of the search, before the ray
  /// is checked (default true).
  bool farkas_pricing = true;
  /// After the root's cutting, Lin–Kernighan from the incumbent with this many kicks per city (0 = off, default),
  /// its candidate lists the root_lk_neighbours edges of least root reduced cost at each city (the LP's support
  /// first): a better tour becomes the incumbent and re-runs the root's reduced-cost fixing.
  int root_lk_kicks = 0;
  int root_lk_neighbours = 10;                      ///< candidate list length of that run (default 10)
  Progress* progress = nullptr;                     ///< reports 1 - gap
};

/// The comb filter the cut pool applies when it hands out rows at a node of this depth: (least comb violation,
/// most combs), (deep_comb_min_violation, deep_comb_limit) below the root with pool_take_filtered, else (0, 0): none.
std::pair<double, std::size_t> poolCombFilter(const BranchCutParams& params, int depth);

/// The weak-pool threshold a node of this depth uses: pool_weak_violation below the root, 0 (off) at the root.
double poolWeakThreshold(const BranchCutParams& params, int depth);

/// Lin–Kernighan candidate lists from reduced costs (root_lk_kicks): per node u, the k allowed neighbours v with
/// eliminated[u·n + v] = 0 of least rc[min(u, v)·n + max(u, v)] (ties: cheaper, then lower index), sorted by cost.
std::vector<std::vector<int>> reducedCostCandidates(const CoreGraph& graph, const std::vector<double>& rc,
                                                    const std::vector<char>& eliminated, int k);

/// What the search proved.
struct BranchCutOutcome {
  std::vector<int> tour;     ///< best core tour (the given one if nothing better was found)
  double cost = 0.0;         ///< its cost
  double lower_bound = 0.0;  ///< rigorous lower bound on every core tour (rounded up for integral costs)
  double root_bound = 0.0;   ///< bound of the root LP after cutting and pricing
  bool optimal = false;      ///< the search finished: cost is optimal (exactly for integral costs, else 1e-9 rel.)
  bool time_limit = false;   ///< stopped by the deadline
  bool lp_failure = false;   ///< CLP failed, or an answer of it failed a check (tour, certificate); bound valid
  long nodes = 0;            ///< branch-and-bound nodes processed
  long cuts = 0;             ///< cuts added
  long columns = 0;          ///< edges in the LP at the end
  long eliminated = 0;       ///< edges removed by reduced-cost fixing
  double lp_seconds = 0.0;          ///< CPU seconds in the node LP solves (strong branching excluded)
  double separation_seconds = 0.0;  ///< CPU seconds in cut separation
  double strong_seconds = 0.0;      ///< CPU seconds in strong branching (its child LPs included)
  long lp_rows_max = 0;             ///< most cut rows (beyond the n degree rows) in a node LP solved
  double lp_rows_mean = 0.0;        ///< cut rows per node LP solve, on average
  long pool_rows = 0;               ///< rows taken back from the cut pool (counted in cuts as well)
  long deep_exact_rounds = 0;       ///< cutting rounds below the root that ran the exact separators
  long weak_pool_branches = 0;      ///< nodes that branched on a weak pool (pool_weak_violation)
  double root_seconds = 0.0;        ///< CPU seconds from the start of the search until the root's cutting ended
  long node_fixed = 0;              ///< columns fixed in a subtree by node_fixing
  long node_fixed_ones = 0;         ///< of node_fixed, the columns fixed to 1
  long ray_closed = 0;              ///< infeasible node LPs closed by their ray before any edge was added
  long ray_priced = 0;              ///< infeasible node LPs that got the edges their ray priced (farkas_pricing)
  double root_lk_gain = 0.0;        ///< how much the root_lk_kicks run shortened the incumbent (problem units)
};

/// Proves the given feasible tour optimal or finds a better one (until the deadline).
BranchCutOutcome branchAndCut(const CoreGraph& graph, const std::vector<int>& start_tour,
                              const BranchCutParams& params);

}  // namespace hnav::tsp::detail
