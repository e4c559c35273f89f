// The cut pool and the separation schedules of the exact search (src/tsp/branch_and_cut.cpp, cut_pool.cpp): the
// pool returns only violated rows, keeps what the round's comb filter rejects when asked to, and ends a round on a
// weak pool (pool_weak_violation); every separation schedule proves the same optimum; strong branching's hot start
// chooses as a cold re-solve; purged rows come back from the pool below the root only; the exact-separation stop
// rule and weak-pool branching act below the root only. The separators themselves: cut_separation_test.cpp.

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <numeric>
#include <random>

#include "cut_test_support.hpp"
#include "hnav/tsp/problem.hpp"
#include "tsp/branch_and_cut.hpp"
#include "tsp/core_graph.hpp"
#include "tsp/cuts.hpp"

namespace hnav::tsp::detail {
namespace {

using cut_test_support::euclideanProblem;
using cut_test_support::rattledGridProblem;
using cut_test_support::rowLhs;
using cut_test_support::twoTriangles;

TEST(CutSeparation, PoolReturnsOnlyViolatedRowsAndForgetsOldOnes) {
  const auto [edges, x] = twoTriangles();
  std::vector<CutRow> blossoms;
  separateBlossomsGomoryHu(8, edges, x.data(), blossoms);
  ASSERT_FALSE(blossoms.empty());
  CutPool pool(10, 1);
  CutRow subtour;
  subtour.sets.push_back(makeCutSet(8, {0, 1, 2, 3, 4, 5}));  // x(δ(S)) = 2: satisfied
  pool.add(subtour);
  pool.add(blossoms[0]);
  std::vector<CutRow> out;
  pool.takeViolated(edges, x.data(), 5, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].sets.size(), 4u);
  EXPECT_EQ(pool.size(), 1u);  // the subtour row stays, one check old
  out.clear();
  pool.takeViolated(edges, x.data(), 5, out);
  EXPECT_TRUE(out.empty());
  EXPECT_EQ(pool.size(), 0u);  // unviolated for more than max_age checks
}

/// At twoTriangles' point: a blossom Padberg–Rao finds there (violated by 1) and a single-set row violated by 1
/// (x(δ({6, 7})) = 2 with its rhs raised to 3 for the tests: never filtered as a comb).
std::pair<CutRow, CutRow> violatedPoolRows(const cut_test_support::Edges& edges, const std::vector<double>& x) {
  std::vector<CutRow> blossoms;
  separateBlossomsExact(8, edges, x.data(), blossoms);
  EXPECT_FALSE(blossoms.empty());
  if (blossoms.empty()) return {};
  EXPECT_NEAR(blossoms[0].rhs - rowLhs(blossoms[0], edges, x), 1.0, 1e-12);
  CutRow subtour;
  subtour.sets.push_back(makeCutSet(8, {6, 7}));
  subtour.rhs = 3.0;
  return {blossoms[0], subtour};
}

TEST(CutSeparation, PoolKeepsTheCombsTheRoundsFilterRejects) {
  // With pool_take_filtered, below the root the pool hands out only the combs the round keeps (violated by
  // deep_comb_min_violation, at most deep_comb_limit of them); pooled combs it would reject stay in the pool (taken
  // and then filtered out they were lost, and the round branched without separating).
  const auto [edges, x] = twoTriangles();
  const auto [blossom, subtour] = violatedPoolRows(edges, x);
  CutPool pool(10, 5);
  pool.add(blossom);
  pool.add(blossom);
  pool.add(subtour);
  BranchCutParams params;
  params.pool_take_filtered = true;
  params.deep_comb_min_violation = 1.5;
  params.deep_comb_limit = 10;
  std::vector<CutRow> out;
  const auto take = [&](int depth) {
    const auto [min_violation, limit] = poolCombFilter(params, depth);
    pool.takeViolated(edges, x.data(), 30, out, min_violation, limit);
  };
  take(1);  // combs violated by less than 1.5: stay
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].sets.size(), 1u);
  EXPECT_EQ(pool.size(), 2u);
  out.clear();
  params.deep_comb_min_violation = 0.1;
  params.deep_comb_limit = 1;
  take(2);  // at most one comb: the other stays
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].sets.size(), 4u);
  EXPECT_EQ(pool.size(), 1u);
  out.clear();
  take(0);  // unfiltered at the root: the last one comes back
  EXPECT_EQ(out.size(), 1u);
  EXPECT_EQ(pool.size(), 0u);
  // Off (the default), the pool is unfiltered below the root too: both combs come back at once.
  params.pool_take_filtered = false;
  pool.add(blossom);
  pool.add(blossom);
  out.clear();
  take(1);
  EXPECT_EQ(out.size(), 2u);
  EXPECT_EQ(pool.size(), 0u);
}

// pool_weak_violation: a pool whose violated rows are all combs violated by less than the threshold ends the round
// (takeViolated returns true): nothing is taken and those combs leave the pool; a violated subtour row or a comb
// violated by at least the threshold makes it an ordinary take.
TEST(CutSeparation, WeakPoolEndsTheRoundAndDropsItsWeakCombs) {
  const auto [edges, x] = twoTriangles();
  const auto [blossom, subtour] = violatedPoolRows(edges, x);
  CutRow satisfied;  // x(δ(S)) = 2: not violated
  satisfied.sets.push_back(makeCutSet(8, {0, 1, 2, 3, 4, 5}));
  CutPool pool(10, 5);
  pool.add(satisfied);
  pool.add(blossom);
  pool.add(blossom);
  std::vector<CutRow> out;
  EXPECT_TRUE(pool.takeViolated(edges, x.data(), 30, out, 0.0, 0, 1.5));  // both combs weak: the round ends
  EXPECT_TRUE(out.empty());
  EXPECT_EQ(pool.size(), 1u) << "the weak combs leave, the satisfied row stays";
  EXPECT_FALSE(pool.takeViolated(edges, x.data(), 30, out, 0.0, 0, 0.0));  // off: nothing left to take
  EXPECT_TRUE(out.empty());
  pool.add(blossom);
  pool.add(subtour);
  EXPECT_FALSE(pool.takeViolated(edges, x.data(), 30, out, 0.0, 0, 1.5));  // a violated subtour row: no tailing
  EXPECT_EQ(out.size(), 2u);
  EXPECT_EQ(pool.size(), 1u);
  out.clear();
  pool.add(blossom);
  EXPECT_FALSE(pool.takeViolated(edges, x.data(), 30, out, 0.0, 0, 0.5));  // violated by 1 ≥ 0.5: a strong comb
  EXPECT_EQ(out.size(), 1u);
}

/// Padberg–Rao and path-tooth combs at every depth with strong branching on 5 edges and 10 sets (15 iterations, to
/// depth 30), as the solver runs symmetric instances; 60 s to finish.
BranchCutParams exactEverywhereParams() {
  BranchCutParams p;
  p.deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  p.exact_blossom_max_depth = 1000000;
  p.strong_candidates = 5;
  p.strong_sets = 10;
  p.strong_iterations = 15;
  p.strong_max_depth = 30;
  return p;
}

/// The solver's schedule for symmetric instances without the exact-separation stop (the pool and row caps below the
/// root), with the given limit on unpinned comb rows.
BranchCutParams pooledScheduleParamsForTests(int deep_row_limit) {
  BranchCutParams p = exactEverywhereParams();
  p.deep_comb_limit = 10;
  p.deep_comb_min_violation = 0.1;
  p.deep_purge = p.purge_on_exit = p.cut_pool = true;
  p.deep_row_limit = deep_row_limit;
  p.pool_min_depth = 1;
  return p;
}

}  // namespace

// Every separation schedule proves the same optimum: Padberg–Rao at the root only, the one with
// Letchford–Reinelt–Theis blossoms, comb tightening, the cut pool and the tailing rule at every depth, and
// Padberg–Rao at every depth with strong branching, depth or best first, on a rattled
// 7 × 7 grid with integer costs (many ties, so the search branches), started from the identity tour.
TEST(CutSeparation, EverySeparationScheduleProvesTheSameOptimum) {
  const Reduction reduction(rattledGridProblem(7, 7));
  const std::vector<int> start = cut_test_support::identityTour(reduction.graph());
  BranchCutParams plain;
  plain.deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  plain.exact_blossom_max_depth = 0;
  BranchCutParams all = plain;
  all.gomory_hu_blossoms = true;
  all.tighten_combs = true;
  all.cut_pool = true;
  all.tail_fraction = 0.05;
  all.gomory_hu_max_depth = all.tighten_max_depth = 1000000;
  BranchCutParams root_only = all;
  root_only.gomory_hu_max_depth = root_only.tighten_max_depth = 0;
  // Padberg–Rao at every depth with strong branching, then with the product score, best-first node order and
  // Padberg–Rao only where the fast heuristic fails: the order changes which tours are found first, not the optimum.
  const BranchCutParams exact_everywhere = exactEverywhereParams();
  BranchCutParams best_first = exact_everywhere;
  best_first.strong_product = true;
  best_first.best_first = true;
  best_first.exact_fallback = true;
  // Comb rows below the root capped (the most violated two per round, none under 0.1) and slack rows purged as a
  // node branches; and strong branching without CLP's hot start.
  BranchCutParams capped = exact_everywhere;
  capped.deep_comb_limit = 2;
  capped.deep_comb_min_violation = 0.1;
  capped.deep_purge = true;
  BranchCutParams cold = capped;
  cold.strong_hot_start = false;
  // The LP's rows kept small below the root: slack rows leave as any node ends, at most three unpinned combs stay,
  // and what leaves goes to the pool, from which it returns when violated again (below the root only).
  BranchCutParams tidy = capped;
  tidy.purge_on_exit = true;
  tidy.deep_row_limit = 3;
  tidy.cut_pool = true;
  tidy.pool_min_depth = 1;
  const BranchCutOutcome a = branchAndCut(reduction.graph(), start, plain);
  ASSERT_TRUE(a.optimal);
  EXPECT_GT(a.nodes, 1) << "the instance no longer branches: the schedules below the root go untested";
  EXPECT_DOUBLE_EQ(a.cost, reduction.graph().tourCost(a.tour));
  EXPECT_LE(a.root_bound, a.cost);
  // With the pool searched below the root only, the root separates as without a pool: the same root bound.
  capped.deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  const BranchCutOutcome c = branchAndCut(reduction.graph(), start, capped);
  tidy.deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  const BranchCutOutcome t = branchAndCut(reduction.graph(), start, tidy);
  EXPECT_DOUBLE_EQ(t.root_bound, c.root_bound);
  EXPECT_EQ(c.pool_rows, 0) << "no pool, no pooled rows";
  for (BranchCutParams params : {all, root_only, exact_everywhere, best_first, capped, cold, tidy}) {
    params.deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);  // each solve its own minute
    const BranchCutOutcome b = branchAndCut(reduction.graph(), start, params);
    ASSERT_TRUE(b.optimal);
    EXPECT_DOUBLE_EQ(b.cost, a.cost);
    EXPECT_DOUBLE_EQ(b.cost, reduction.graph().tourCost(b.tour));
    EXPECT_LE(b.root_bound, b.cost);
    EXPECT_LE(b.lp_rows_mean, static_cast<double>(b.lp_rows_max));
  }
}

// On edge candidates alone, with every strong-branching child solved to its optimum, CLP's hot start must give each
// child the same bound change as a cold re-solve from the node's basis: the same gains (the children's LP optima),
// so the same branching and the same tree. (Under an iteration limit the two may pivot differently.)
TEST(CutSeparation, StrongBranchingHotStartChoosesAsColdOnEdges) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> coordinate(0, 1000);
  const int n = 60;
  std::vector<std::pair<int, int>> pts;
  for (int i = 0; i < n; ++i) pts.emplace_back(coordinate(rng), coordinate(rng));
  const Reduction reduction(euclideanProblem(pts, "uniform60"));
  const std::vector<int> start = cut_test_support::identityTour(reduction.graph());
  BranchCutParams hot;
  hot.deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  hot.strong_candidates = 5;
  hot.strong_iterations = 100000;
  hot.strong_max_depth = 30;
  hot.blossoms = false;  // subtour cuts only: a weak LP, so the search branches
  BranchCutParams cold = hot;
  cold.strong_hot_start = false;
  const BranchCutOutcome a = branchAndCut(reduction.graph(), start, hot);
  const BranchCutOutcome b = branchAndCut(reduction.graph(), start, cold);
  ASSERT_TRUE(a.optimal);
  ASSERT_TRUE(b.optimal);
  EXPECT_GT(a.nodes, 3) << "too few branchings to compare the two";
  EXPECT_EQ(a.nodes, b.nodes);
  EXPECT_DOUBLE_EQ(a.cost, b.cost);
}

// Rows that slack-row purges and the row limit take out below the root go to the pool and come back from it when
// violated again, but only at depths from pool_min_depth on: searched from depth 1 the pool returns rows, searched
// from no reachable depth it returns none, and both searches prove the same optimum.
TEST(CutSeparation, PurgedRowsComeBackFromThePoolBelowTheRootOnly) {
  const Reduction reduction(rattledGridProblem(9, 3));  // a 9 × 9 grid that branches (20 nodes)
  const std::vector<int> start = cut_test_support::identityTour(reduction.graph());
  // The solver's schedule, with a tighter row limit so that rows leave often.
  BranchCutParams tidy = pooledScheduleParamsForTests(20);
  BranchCutParams never = tidy;
  never.pool_min_depth = 1000000;
  const BranchCutOutcome a = branchAndCut(reduction.graph(), start, tidy);
  const BranchCutOutcome b = branchAndCut(reduction.graph(), start, never);
  ASSERT_TRUE(a.optimal);
  ASSERT_TRUE(b.optimal);
  EXPECT_GT(a.nodes, 1) << "the instance no longer branches: the pool below the root goes untested";
  EXPECT_GT(a.pool_rows, 0);
  EXPECT_EQ(b.pool_rows, 0);
  EXPECT_DOUBLE_EQ(a.cost, b.cost);
  EXPECT_DOUBLE_EQ(a.root_bound, b.root_bound);
}

TEST(CutSeparation, ExactStopRuleEndsExactSeparationAtANodeWhenItsRoundGainsTooLittle) {
  const Reduction reduction(rattledGridProblem(7, 3));  // a 7 × 7 grid that branches (5 nodes)
  const std::vector<int> start = cut_test_support::identityTour(reduction.graph());
  const BranchCutParams base = pooledScheduleParamsForTests(100);
  BranchCutParams stop = base;
  stop.exact_stop_fraction = 1e9;  // no round gains that much: one exact round with cuts per node, then no more
  const BranchCutOutcome a = branchAndCut(reduction.graph(), start, base);
  stop.deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  const BranchCutOutcome b = branchAndCut(reduction.graph(), start, stop);
  ASSERT_TRUE(a.optimal);
  ASSERT_TRUE(b.optimal);
  EXPECT_DOUBLE_EQ(a.cost, b.cost);
  EXPECT_DOUBLE_EQ(a.root_bound, b.root_bound);  // the root is never stopped
  ASSERT_GT(a.nodes, 1);
  EXPECT_GT(a.deep_exact_rounds, a.nodes - 1) << "without the rule some node runs exact separation twice";
  EXPECT_LE(b.deep_exact_rounds, b.nodes - 1);
  BranchCutParams subtree = stop;  // 0.1 (the tuned fraction), inherited by subtrees: the same optimum and root
  subtree.exact_stop_fraction = 0.1;
  subtree.exact_stop_inherit = true;
  subtree.deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  const BranchCutOutcome c = branchAndCut(reduction.graph(), start, subtree);
  ASSERT_TRUE(c.optimal);
  EXPECT_DOUBLE_EQ(c.cost, a.cost);
  EXPECT_DOUBLE_EQ(c.root_bound, a.root_bound);
}

// Weak-pool branching (pool_weak_violation) acts below the root only and keeps the proof: the threshold is 0 at the
// root; with a threshold every pooled comb is under, nodes below the root branch on the pool (counted), the root
// bound is that of the same schedule without the rule, with the pool searched at the root too, and the optimum is
// the same.
TEST(CutSeparation, WeakPoolBranchingActsBelowTheRootOnly) {
  BranchCutParams params;
  EXPECT_EQ(poolWeakThreshold(params, 1), 0.0) << "off by default";
  params.pool_weak_violation = 0.1;
  EXPECT_EQ(poolWeakThreshold(params, 0), 0.0);
  EXPECT_EQ(poolWeakThreshold(params, 1), 0.1);
  EXPECT_EQ(poolWeakThreshold(params, 7), 0.1);
  const Reduction reduction(rattledGridProblem(7, 3));  // a 7 × 7 grid that branches (5 nodes)
  const std::vector<int> start = cut_test_support::identityTour(reduction.graph());
  BranchCutParams base = pooledScheduleParamsForTests(3);
  base.pool_min_depth = 0;  // the pool is searched at the root too: the rule must still leave the root alone
  base.pool_take_filtered = true;
  BranchCutParams weak = base;
  weak.pool_weak_violation = 1e9;
  const BranchCutOutcome a = branchAndCut(reduction.graph(), start, base);
  weak.deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  const BranchCutOutcome b = branchAndCut(reduction.graph(), start, weak);
  ASSERT_TRUE(a.optimal);
  ASSERT_TRUE(b.optimal);
  ASSERT_GT(a.nodes, 1) << "the instance no longer branches: the rule goes untested";
  EXPECT_EQ(a.weak_pool_branches, 0) << "off, the rule never acts";
  EXPECT_GT(b.weak_pool_branches, 0);
  EXPECT_LT(b.weak_pool_branches, b.nodes);
  EXPECT_DOUBLE_EQ(a.cost, b.cost);
  EXPECT_DOUBLE_EQ(b.cost, reduction.graph().tourCost(b.tour));
  EXPECT_DOUBLE_EQ(a.root_bound, b.root_bound);
}

}  // namespace hnav::tsp::detail
