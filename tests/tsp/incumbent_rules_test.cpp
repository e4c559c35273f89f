// Rules of the exact search that lean on the incumbent: the Lin–Kernighan run after the root
// (BranchCutParams::root_lk_kicks, src/tsp/root_tour.cpp), whose candidate lists are the edges of least root reduced
// cost and whose better tour becomes the incumbent without changing what the search proves; and reduced-cost fixing
// at the nodes that branch (node_fixing, safe_bound.cpp), which fixes columns in the subtrees and proves the same
// optimum; and the Farkas pricing of node LPs found infeasible (farkas_pricing), which node fixing makes common.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <random>

#include "cut_test_support.hpp"
#include "hnav/tsp/problem.hpp"
#include "tsp/branch_and_cut.hpp"
#include "tsp/core_graph.hpp"

namespace hnav::tsp::detail {
namespace {

/// n uniform random cities on the integer points of a 1000 square, EUC_2D costs.
TspProblem rootTourTestProblem(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> u(0, 1000);
  std::vector<std::pair<int, int>> pts(static_cast<std::size_t>(n));
  for (auto& p : pts) p = {u(rng), u(rng)};
  return cut_test_support::euclideanProblem(pts, "root_tour_test");
}

/// The search settings these tests start from: a minute, Padberg–Rao at every depth, the root LK with 2 n kicks.
BranchCutParams incumbentTestParams() {
  BranchCutParams p;
  p.deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  p.exact_blossom_max_depth = 1000000;
  p.root_lk_kicks = 2;
  return p;
}

/// Both searches from the same start, the first with p, the second with q; true when both proved their optimum.
bool solveBothTo(const CoreGraph& g, const std::vector<int>& start, const BranchCutParams& p, const BranchCutParams& q,
                 BranchCutOutcome& a, BranchCutOutcome& b) {
  a = branchAndCut(g, start, p);
  b = branchAndCut(g, start, q);
  return a.optimal && b.optimal;
}

TEST(RootTour, CandidatesAreTheLeastReducedCostEdgesSortedByCost) {
  const Reduction reduction(rootTourTestProblem(12, 3));
  const CoreGraph& g = reduction.graph();
  const int n = g.n;
  // Reduced costs that disagree with the costs: rc(u, v) = ((u + v) mod 5) − 2, eliminated edges (0, v ≥ 9).
  std::vector<double> rc(static_cast<std::size_t>(n) * n, 0.0);
  std::vector<char> eliminated(static_cast<std::size_t>(n) * n, 0);
  for (int u = 0; u < n; ++u)
    for (int v = u + 1; v < n; ++v) rc[static_cast<std::size_t>(u) * n + v] = ((u + v) % 5) - 2.0;
  // Marked in the upper triangle only, as the solver marks them (u < v).
  for (int v = 9; v < n; ++v) eliminated[v] = 1;
  const auto gone = [&](int u, int v) { return eliminated[static_cast<std::size_t>(std::min(u, v)) * n + std::max(u, v)]; };
  const int k = 4;
  const auto lists = reducedCostCandidates(g, rc, eliminated, k);
  ASSERT_EQ(static_cast<int>(lists.size()), n);
  for (int u = 0; u < n; ++u) {
    ASSERT_EQ(static_cast<int>(lists[u].size()), k) << u;
    double worst_in = -1e9;
    for (int v : lists[u]) {
      EXPECT_NE(v, u);
      EXPECT_EQ(gone(u, v), 0) << u << "-" << v;
      worst_in = std::max(worst_in, rc[static_cast<std::size_t>(std::min(u, v)) * n + std::max(u, v)]);
    }
    for (std::size_t i = 1; i < lists[u].size(); ++i)
      EXPECT_LE(g.c(u, lists[u][i - 1]), g.c(u, lists[u][i])) << "list of " << u << " not sorted by cost";
    // No edge left out has a smaller reduced cost than one taken.
    for (int v = 0; v < n; ++v) {
      if (v == u || gone(u, v) != 0) continue;
      if (std::find(lists[u].begin(), lists[u].end(), v) != lists[u].end()) continue;
      EXPECT_GE(rc[static_cast<std::size_t>(std::min(u, v)) * n + std::max(u, v)], worst_in) << u << "-" << v;
    }
  }
}

TEST(RootTour, ABetterTourAfterTheRootBecomesTheIncumbentAndTheProofStands) {
  const Reduction reduction(cut_test_support::rattledGridProblem(7, 7));
  const CoreGraph& g = reduction.graph();
  const std::vector<int> start = cut_test_support::identityTour(g);  // a poor tour: the root LK has something to find
  const BranchCutParams on = incumbentTestParams();
  BranchCutParams off = on;
  off.root_lk_kicks = 0;
  const BranchCutOutcome a = branchAndCut(g, start, off);
  const BranchCutOutcome b = branchAndCut(g, start, on);
  ASSERT_TRUE(a.optimal);
  ASSERT_TRUE(b.optimal);
  ASSERT_GT(a.nodes, 1) << "the root LP is integral: the run after it goes untested";
  EXPECT_EQ(a.root_lk_gain, 0.0) << "off, no run";
  EXPECT_GT(b.root_lk_gain, 0.0) << "the identity tour survived the root LK";
  EXPECT_LE(b.root_lk_gain, g.tourCost(start) - b.cost);
  EXPECT_DOUBLE_EQ(a.cost, b.cost);
  EXPECT_DOUBLE_EQ(b.cost, g.tourCost(b.tour));
  EXPECT_DOUBLE_EQ(a.root_bound, b.root_bound) << "the run comes after the root's cutting";
}

TEST(RootTour, NodeFixingFixesColumnsBelowTheRootAndProvesTheSameOptimum) {
  const Reduction reduction(cut_test_support::rattledGridProblem(7, 7));
  const CoreGraph& g = reduction.graph();
  const std::vector<int> start = cut_test_support::identityTour(g);
  const BranchCutParams off = incumbentTestParams();  // the root LK: a good incumbent early
  BranchCutParams on = off;
  on.node_fixing = true;
  BranchCutOutcome a, b;
  ASSERT_TRUE(solveBothTo(g, start, off, on, a, b));
  ASSERT_GT(a.nodes, 1);
  EXPECT_EQ(a.node_fixed, 0) << "off, nothing fixed at the nodes";
  EXPECT_GT(b.node_fixed, 0) << "no column was ever fixed below the root";
  EXPECT_DOUBLE_EQ(a.cost, b.cost);
  EXPECT_DOUBLE_EQ(b.cost, g.tourCost(b.tour));
  EXPECT_DOUBLE_EQ(a.root_bound, b.root_bound) << "node fixing acts below the root only";
  EXPECT_GT(b.node_fixed_ones, 0) << "node_fix_ones (default true): nothing fixed to 1";
  BranchCutParams zeros = on;
  zeros.node_fix_ones = false;
  const BranchCutOutcome c = branchAndCut(g, start, zeros);
  ASSERT_TRUE(c.optimal);
  EXPECT_GT(c.node_fixed, 0);
  EXPECT_EQ(c.node_fixed_ones, 0) << "node_fix_ones false fixes to 0 only";
  EXPECT_DOUBLE_EQ(a.cost, c.cost);
}

TEST(RootTour, AnInfeasibleNodeIsClosedByItsRayWithoutAddingEveryEdge) {
  // 60 cities, a sparse start (3 nearest edges per city) and node fixing: a child LP becomes infeasible in the LP's
  // columns. Farkas pricing closes it on CLP's ray, checked over every edge; without it the LP first grows by the
  // 25 nearest edges per city and then by every edge, for the rest of the search.
  const Reduction reduction(rootTourTestProblem(60, 3));
  const CoreGraph& g = reduction.graph();
  const std::vector<int> start = cut_test_support::identityTour(g);
  BranchCutParams on = incumbentTestParams();
  on.node_fixing = true;
  on.initial_neighbours = 3;
  BranchCutParams off = on;
  off.farkas_pricing = false;
  BranchCutOutcome a, b;
  ASSERT_TRUE(solveBothTo(g, start, on, off, a, b));
  EXPECT_GT(a.ray_closed + a.ray_priced, 0) << "no infeasible node met: the rule goes untested";
  EXPECT_EQ(b.ray_closed + b.ray_priced, 0) << "off, no ray pricing";
  EXPECT_LT(2 * a.columns, b.columns) << "the LP grew as without the ray";
  EXPECT_DOUBLE_EQ(a.cost, b.cost);
  EXPECT_DOUBLE_EQ(a.cost, g.tourCost(a.tour));
  EXPECT_DOUBLE_EQ(a.lower_bound, b.lower_bound);
}

}  // namespace
}  // namespace hnav::tsp::detail
