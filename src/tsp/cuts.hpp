#pragma once
// Internal: cut rows of the TSP LP and their separation on an LP solution x over the columns `edges`:
// subtour cuts (connected components, then Stoer–Wagner phase cuts on the graph with 1-edges shrunk) and blossom
// combs (Padberg–Rao exact odd-cut separation, Letchford–Reinelt–Theis blossoms from a Gomory–Hu tree, a fast
// heuristic from fractional components, local tightening of combs) and a pool of rows that left the LP.

#include <utility>
#include <vector>

#include "hnav/tsp/min_cut.hpp"

namespace hnav::tsp::detail {

inline constexpr double kZeroTol = 1e-9;    ///< support-graph threshold
inline constexpr double kIntTol = 1e-6;     ///< x within this of 0 or 1 counts as integral
inline constexpr double kViolation = 1e-6;  ///< minimum violation of an added cut

/// One node set of a cut row (stored as its smaller side, since δ(S) = δ(V \ S)).
struct CutSet {
  std::vector<int> nodes;  ///< sorted
  std::vector<char> in;    ///< membership, size n
};

/// A row Σ_S x(δ(S)) ≥ rhs: a subtour cut (one set, rhs 2) or a blossom (handle and k teeth, rhs 3k + 1).
struct CutRow {
  std::vector<CutSet> sets;
  double rhs = 2.0;
  int age = 0;          ///< rounds the row has been slack with a zero dual
  int id = -1;          ///< stable identity in the LP (assigned by the search; rows are purged and reordered)
  bool branch = false;  ///< a subtour row that search nodes branch on: never purged
};

/// The coefficient of edge (u, v) in a row: the number of its sets that the edge crosses.
inline double coefficient(const CutRow& row, int u, int v) {
  double a = 0.0;
  for (const auto& s : row.sets) a += s.in[u] != s.in[v] ? 1.0 : 0.0;
  return a;
}

/// A cut set of the n nodes from a node list (normalised to the smaller side).
CutSet makeCutSet(int n, std::vector<int> nodes);

/// The children of each node of a Gomory–Hu cut tree (rooted at 0).
std::vector<std::vector<int>> cutTreeChildren(const CutTree& tree);
/// One side of tree edge (v, parent[v]): side[a] = 1 for a in v's subtree, 0 elsewhere (side is resized to fit).
void markSubtree(const std::vector<std::vector<int>>& children, int v, std::vector<char>& side);

/// Violated subtour cuts x(δ(S)) ≥ 2 (exact: none returned means none exists up to kViolation).
std::vector<CutRow> separateSubtourCuts(int n, const std::vector<std::pair<int, int>>& edges, const double* x);

/// Most violated blossoms by Padberg–Rao (minimum odd cut of the split support graph via a Gomory–Hu tree).
void separateBlossomsExact(int n, const std::vector<std::pair<int, int>>& edges, const double* x,
                           std::vector<CutRow>& out);

/// Combs with path teeth: Padberg–Rao blossoms on the graph with 1-edge paths shrunk, expanded (disjoint teeth).
void separateCombsShrunk(int n, const std::vector<std::pair<int, int>>& edges, const double* x,
                         std::vector<CutRow>& out);

/// Blossoms whose handles are components of fractional edges (several thresholds), teeth the heaviest crossings.
void separateBlossomsHeuristic(int n, const std::vector<std::pair<int, int>>& edges, const double* x,
                               std::vector<CutRow>& out);

/// Most violated blossoms (and others) from the fundamental cuts of a Gomory–Hu tree of min(x, 1 − x) over the
/// support graph, each with its best odd set of edge teeth (Letchford–Reinelt–Theis: n − 1 maximum flows).
void separateBlossomsGomoryHu(int n, const std::vector<std::pair<int, int>>& edges, const double* x,
                              std::vector<CutRow>& out);

/// Violated combs obtained from the candidate combs (rows with k ≥ 3 odd pairwise disjoint teeth, each meeting the
/// handle and its complement) by moving single nodes into or out of the handle or a tooth while that lowers the
/// comb's left-hand side; candidates that are no such comb are skipped.
void tightenCombs(int n, const std::vector<std::pair<int, int>>& edges, const double* x,
                  const std::vector<const CutRow*>& candidates, std::vector<CutRow>& out);

/// Keeps every subtour row of `rows` and, of its comb rows (two or more sets), those violated at x by at least
/// min_violation, the most violated first, at most limit of them (0 = no limit). Subtour rows are never dropped: a
/// node whose x is integral must always get the subtour cuts it violates, and a comb no tour violates.
void limitCombRows(const std::vector<std::pair<int, int>>& edges, const double* x, double min_violation,
                   std::size_t limit, std::vector<CutRow>& rows);

/// The comb rows (two or more sets, unpinned) to drop so that at most limit − incoming remain: of those slack at the
/// LP point (activity above rhs by more than 1e-6) with a zero dual, the longest slack (age) first, then the most
/// slack; fewer when too few are slack. activity and dual are per row of `rows`. Indices ascending.
std::vector<std::size_t> slackCombRowsToDrop(const std::vector<CutRow>& rows, const double* activity,
                                             const double* dual, long limit, long incoming);

/// Rows that left the LP (purged as slack), kept to be re-added when an LP solution violates them again, which
/// costs one pass over the support per row instead of a new separation. Rows unviolated for max_age checks, and
/// the oldest beyond the capacity, are forgotten.
class CutPool {
 public:
  CutPool(int capacity, int max_age) : capacity_(capacity), max_age_(max_age) {}
  /// Adds a row (its LP identity and age reset).
  void add(CutRow row);
  /// Moves the rows violated by more than kViolation at x (edges: the LP columns) into out, most violated first,
  /// at most limit; of the comb rows (two or more sets) only those violated by at least comb_min_violation, at
  /// most comb_limit of them (0 = no limit), as limitCombRows would keep them. Violated rows not taken stay in the
  /// pool unaged; every unviolated row ages by one check.
  /// weak_below > 0 (pool_weak_violation): when rows are violated but every one of them is a comb violated by less
  /// than weak_below, none is taken, all of them leave the pool and the call returns true (the round is tailing
  /// off: branch); otherwise it returns false.
  bool takeViolated(const std::vector<std::pair<int, int>>& edges, const double* x, std::size_t limit,
                    std::vector<CutRow>& out, double comb_min_violation = 0.0, std::size_t comb_limit = 0,
                    double weak_below = 0.0);
  std::size_t size() const { return rows_.size(); }

 private:
  int capacity_;
  int max_age_;
  std::vector<CutRow> rows_;  ///< oldest first
};

}  // namespace hnav::tsp::detail
