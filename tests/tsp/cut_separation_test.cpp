// The cut separators of the exact solver (src/tsp/cuts.hpp): every row they return is violated by the LP point it
// was separated from and valid for every tour of small instances (all tours enumerated, the Held–Karp optimum among
// them); the blossom and comb separators find the violated rows of hand-made fractional points; the Gomory–Hu tree
// behind them is a cut tree (each fundamental cut is a minimum cut), which Padberg–Rao and Letchford–Reinelt–Theis
// need to be exact; every separation schedule of the search proves the same optimum; the row limit below the root
// drops only slack combs, and purged rows come back from the pool below the root only.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <random>

#include "hnav/tsp/held_karp.hpp"
#include "hnav/tsp/min_cut.hpp"
#include "hnav/tsp/problem.hpp"
#include "tsp/branch_and_cut.hpp"
#include "tsp/core_graph.hpp"
#include "tsp/cuts.hpp"

namespace hnav::tsp::detail {
namespace {

using Edges = std::vector<std::pair<int, int>>;

/// Σ_e a_e x_e of a row at the LP point x over edges.
double rowLhs(const CutRow& row, const Edges& edges, const std::vector<double>& x) {
  double lhs = 0.0;
  for (std::size_t j = 0; j < edges.size(); ++j) lhs += x[j] * coefficient(row, edges[j].first, edges[j].second);
  return lhs;
}

/// Σ_e a_e over the edges of a tour.
double tourLhs(const CutRow& row, const std::vector<int>& tour) {
  double lhs = 0.0;
  for (std::size_t i = 0; i < tour.size(); ++i) lhs += coefficient(row, tour[i], tour[(i + 1) % tour.size()]);
  return lhs;
}

/// Every tour of n cities (city 0 first, each undirected tour once).
std::vector<std::vector<int>> allTours(int n) {
  std::vector<std::vector<int>> tours;
  std::vector<int> p(n);
  std::iota(p.begin(), p.end(), 0);
  do {
    if (p[1] < p[n - 1]) tours.push_back(p);
  } while (std::next_permutation(p.begin() + 1, p.end()));
  return tours;
}

/// The complete graph's edges and a point with every degree 2 that violates blossoms and combs: two odd cycles
/// of x = 1/2 (3 or 5 nodes each, the second only when n allows) joined node by node by 1-paths through the
/// remaining nodes, the cities randomly relabelled, mixed as λ · that + (1 − λ) · a random tour (λ in [0.6, 1]).
std::pair<Edges, std::vector<double>> randomFractionalPoint(int n, std::mt19937_64& rng) {
  Edges edges;
  std::vector<int> col(static_cast<std::size_t>(n) * n, -1);
  for (int u = 0; u < n; ++u)
    for (int v = u + 1; v < n; ++v) {
      col[u * n + v] = col[v * n + u] = static_cast<int>(edges.size());
      edges.emplace_back(u, v);
    }
  std::vector<int> label(n);
  std::iota(label.begin(), label.end(), 0);
  std::shuffle(label.begin(), label.end(), rng);
  const double lambda = std::uniform_real_distribution<double>(0.6, 1.0)(rng);
  std::vector<double> x(edges.size(), 0.0);
  auto add = [&](int a, int b, double w) { x[col[label[a] * n + label[b]]] += w; };
  const int h = n >= 10 && std::bernoulli_distribution(0.5)(rng) ? 5 : 3;
  for (int i = 0; i < h; ++i) {
    add(i, (i + 1) % h, 0.5 * lambda);          // cycle 0..h-1
    add(h + i, h + (i + 1) % h, 0.5 * lambda);  // cycle h..2h-1
  }
  // Spokes i – (extra nodes) – h + i; the extra nodes 2h..n-1 are dealt to random spokes.
  std::vector<std::vector<int>> spoke(h);
  for (int v = 2 * h; v < n; ++v) spoke[std::uniform_int_distribution<int>(0, h - 1)(rng)].push_back(v);
  for (int i = 0; i < h; ++i) {
    int prev = i;
    for (int v : spoke[i]) {
      add(prev, v, lambda);
      prev = v;
    }
    add(prev, h + i, lambda);
  }
  std::vector<int> tour(n);
  std::iota(tour.begin(), tour.end(), 0);
  std::shuffle(tour.begin(), tour.end(), rng);
  for (int i = 0; i < n; ++i) add(tour[i], tour[(i + 1) % n], 1.0 - lambda);
  return {edges, x};
}

std::vector<CutRow> everySeparator(int n, const Edges& edges, const std::vector<double>& x) {
  std::vector<CutRow> out = separateSubtourCuts(n, edges, x.data());
  separateBlossomsExact(n, edges, x.data(), out);
  separateBlossomsGomoryHu(n, edges, x.data(), out);
  separateCombsShrunk(n, edges, x.data(), out);
  separateBlossomsHeuristic(n, edges, x.data(), out);
  std::vector<const CutRow*> candidates;
  for (const CutRow& r : out) candidates.push_back(&r);
  std::vector<CutRow> tightened;
  tightenCombs(n, edges, x.data(), candidates, tightened);
  for (CutRow& r : tightened) out.push_back(std::move(r));
  return out;
}

TEST(CutSeparation, EveryRowIsViolatedAtItsPointAndValidForEveryTour) {
  std::mt19937_64 rng(20);
  for (const int n : {8, 9, 10}) {
    const auto tours = allTours(n);
    std::vector<Eigen::Vector2d> points(n);
    std::uniform_real_distribution<double> u(0.0, 100.0);
    for (auto& q : points) q = Eigen::Vector2d(u(rng), u(rng));
    const std::vector<int> optimum = heldKarp(TspProblem::fromPoints(points)).route;
    long rows = 0;
    for (int trial = 0; trial < (n == 10 ? 6 : 40); ++trial) {
      const auto [edges, x] = randomFractionalPoint(n, rng);
      for (const CutRow& row : everySeparator(n, edges, x)) {
        ++rows;
        EXPECT_LT(rowLhs(row, edges, x), row.rhs - kViolation / 2) << "n " << n << " trial " << trial;
        EXPECT_GE(tourLhs(row, optimum), row.rhs) << "cuts off the Held–Karp optimum";
        for (const auto& t : tours) {
          if (tourLhs(row, t) < row.rhs) {
            ADD_FAILURE() << "a row with " << row.sets.size() << " sets cuts off a tour (n " << n << ")";
            break;
          }
        }
      }
    }
    EXPECT_GT(rows, 12) << "the random points should violate many rows";
  }
}

/// Two triangles {0,1,2}, {3,4,5} of x = 1/2 joined by the 1-edges 0–3, 1–4 and a 1-path 2–6–7–5.
std::pair<Edges, std::vector<double>> twoTriangles() {
  const Edges edges{{0, 1}, {1, 2}, {0, 2}, {3, 4}, {4, 5}, {3, 5}, {0, 3}, {1, 4}, {2, 6}, {6, 7}, {5, 7}};
  const std::vector<double> x{0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 1, 1, 1, 1, 1};
  return {edges, x};
}

TEST(CutSeparation, BlossomsOfTwoTrianglesAreFound) {
  const auto [edges, x] = twoTriangles();
  EXPECT_TRUE(separateSubtourCuts(8, edges, x.data()).empty());
  for (int which = 0; which < 2; ++which) {
    std::vector<CutRow> out;
    if (which == 0) separateBlossomsGomoryHu(8, edges, x.data(), out);
    if (which == 1) separateBlossomsExact(8, edges, x.data(), out);
    ASSERT_FALSE(out.empty()) << "separator " << which;
    for (const CutRow& r : out) {
      EXPECT_EQ(r.sets.size(), 4u);
      EXPECT_NEAR(rowLhs(r, edges, x), r.rhs - 1.0, 1e-12);  // x(δ(H)) + Σ x(δ(T)) = 9 < 10
    }
  }
}

TEST(CutSeparation, TighteningTurnsASlackCombIntoAViolatedOne) {
  const auto [edges, x] = twoTriangles();
  // Handle {0,1,2}, teeth {0,3}, {1,4,5}, {2,6}: 3 + 2 + 3 + 2 = 10, tight, not violated; dropping 5 from the
  // second tooth gives 9 < 10.
  CutRow comb;
  comb.rhs = 10.0;
  for (const std::vector<int>& s : std::vector<std::vector<int>>{{0, 1, 2}, {0, 3}, {1, 4, 5}, {2, 6}})
    comb.sets.push_back(makeCutSet(8, s));
  ASSERT_NEAR(rowLhs(comb, edges, x), 10.0, 1e-12);
  std::vector<CutRow> out;
  tightenCombs(8, edges, x.data(), {&comb}, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_LT(rowLhs(out[0], edges, x), out[0].rhs - 0.5);
  // Not a comb (teeth overlap): skipped.
  CutRow overlapping = comb;
  overlapping.sets[3] = makeCutSet(8, {2, 3});
  out.clear();
  tightenCombs(8, edges, x.data(), {&overlapping}, out);
  EXPECT_TRUE(out.empty());
}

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

TEST(CutSeparation, PoolKeepsTheCombsTheRoundsFilterRejects) {
  // With pool_take_filtered, below the root the pool hands out only the combs the round keeps (violated by
  // deep_comb_min_violation, at most deep_comb_limit of them); pooled combs it would reject stay in the pool (taken
  // and then filtered out they were lost, and the round branched without separating).
  const auto [edges, x] = twoTriangles();
  std::vector<CutRow> blossoms;
  separateBlossomsExact(8, edges, x.data(), blossoms);
  ASSERT_FALSE(blossoms.empty());
  ASSERT_NEAR(blossoms[0].rhs - rowLhs(blossoms[0], edges, x), 1.0, 1e-12);  // violated by 1
  CutRow subtour;  // a single-set row violated by 1 (rhs raised for the test): never filtered as a comb
  subtour.sets.push_back(makeCutSet(8, {6, 7}));
  subtour.rhs = 3.0;
  CutPool pool(10, 5);
  pool.add(blossoms[0]);
  pool.add(blossoms[0]);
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
  pool.add(blossoms[0]);
  pool.add(blossoms[0]);
  out.clear();
  take(1);
  EXPECT_EQ(out.size(), 2u);
  EXPECT_EQ(pool.size(), 0u);
}

TEST(CutSeparation, GomoryHuTreeIsACutTreeOnGraphsWithTies) {
  std::mt19937_64 rng(5);
  const int n = 11;
  for (int trial = 0; trial < 60; ++trial) {
    std::vector<WeightedEdge> g;
    for (int u = 0; u < n; ++u) {
      g.push_back({u, (u + 1) % n, 0.5});  // a ring keeps the graph connected
      for (int v = u + 2; v < n; ++v)
        if (std::bernoulli_distribution(0.3)(rng)) g.push_back({u, v, std::bernoulli_distribution(0.5)(rng) ? 0.5 : 1.0});
    }
    const CutTree tree = gomoryHuTree(n, g);
    auto cutOf = [&](unsigned mask) {
      double c = 0.0;
      for (const auto& e : g) c += ((mask >> e.u) & 1U) != ((mask >> e.v) & 1U) ? e.weight : 0.0;
      return c;
    };
    for (int s = 1; s < n; ++s) {
      unsigned subtree = 0;
      for (int v = 0; v < n; ++v) {
        int w = v;
        for (int steps = 0; w != 0 && w != s && steps < n; ++steps) w = tree.parent[w];
        if (w == s) subtree |= 1U << v;
      }
      const int p = tree.parent[s];
      ASSERT_NE((subtree >> p) & 1U, 1U);
      // The fundamental cut of (s, parent) has the tree's value, and no s–parent cut is smaller.
      EXPECT_NEAR(cutOf(subtree), tree.value[s], 1e-9) << "trial " << trial << " node " << s;
      double best = 1e18;
      for (unsigned mask = 0; mask < (1U << n); ++mask)
        if (((mask >> s) & 1U) != 0 && ((mask >> p) & 1U) == 0) best = std::min(best, cutOf(mask));
      EXPECT_NEAR(best, tree.value[s], 1e-9);
    }
  }
}

/// TSPLIB EUC_2D costs (nint of the distance) between integer points.
TspProblem euclideanProblem(const std::vector<std::pair<int, int>>& pts, const char* name) {
  const int n = static_cast<int>(pts.size());
  std::vector<double> costs(static_cast<std::size_t>(n) * n, 0.0);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (i != j)
        costs[static_cast<std::size_t>(i) * n + j] =
            std::floor(std::hypot(pts[i].first - pts[j].first, pts[i].second - pts[j].second) + 0.5);
  return TspProblem::fromMatrix(n, std::move(costs), name);
}

/// A side × side lattice of spacing 10, each point moved by up to ±4 per coordinate (many equal costs).
TspProblem rattledGridProblem(int side, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> jitter(-4, 4);
  std::vector<std::pair<int, int>> pts;
  for (int i = 0; i < side * side; ++i)
    pts.emplace_back(10 * (i % side) + jitter(rng), 10 * (i / side) + jitter(rng));
  return euclideanProblem(pts, "rattled_grid");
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

}  // namespace
// Every separation schedule proves the same optimum: Padberg–Rao at the root only, the one with
// Letchford–Reinelt–Theis blossoms, comb tightening, the cut pool and the tailing rule at every depth, and
// Padberg–Rao at every depth with strong branching, depth or best first, on a rattled
// 7 × 7 grid with integer costs (many ties, so the search branches), started from the identity tour.
TEST(CutSeparation, EverySeparationScheduleProvesTheSameOptimum) {
  const Reduction reduction(rattledGridProblem(7, 7));
  std::vector<int> start(static_cast<std::size_t>(reduction.graph().n));
  std::iota(start.begin(), start.end(), 0);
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
  std::vector<int> start(static_cast<std::size_t>(reduction.graph().n));
  std::iota(start.begin(), start.end(), 0);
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

// limitCombRows keeps every subtour row and, of the combs, the most violated ones above the threshold.
TEST(CutSeparation, LimitCombRowsKeepsSubtourRowsAndTheMostViolatedCombs) {
  // Six nodes, columns: the two triangles 0-1-2 and 3-4-5 at x = 1/2 and the matching 0-3, 1-4, 2-5 at x = 1.
  const int n = 6;
  const std::vector<std::pair<int, int>> edges = {{0, 1}, {1, 2}, {0, 2}, {3, 4}, {4, 5}, {3, 5},
                                                  {0, 3}, {1, 4}, {2, 5}};
  const std::vector<double> x = {0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 1.0, 1.0, 1.0};
  auto comb = [&](std::vector<int> handle, const std::vector<std::vector<int>>& teeth) {
    CutRow row;
    row.sets.push_back(makeCutSet(n, std::move(handle)));
    for (const auto& t : teeth) row.sets.push_back(makeCutSet(n, t));
    row.rhs = 3.0 * static_cast<double>(teeth.size()) + 1.0;
    return row;
  };
  CutRow subtour;
  subtour.sets.push_back(makeCutSet(n, {0, 1, 2}));  // x(δ) = 3: not violated, kept all the same
  // The blossom of handle {0, 1, 2} and the three matching edges: lhs 3 + 3 · 2 = 9 < 10, violation 1.
  const CutRow strong = comb({0, 1, 2}, {{0, 3}, {1, 4}, {2, 5}});
  // The same sets with a right-hand side half a unit lower: violated by 0.5 only (the limiter reads rows as given).
  CutRow weak = strong;
  weak.rhs -= 0.5;
  auto violation = [&](const CutRow& row) { return row.rhs - rowLhs(row, edges, x); };
  ASSERT_NEAR(violation(strong), 1.0, 1e-12);
  const double weak_violation = violation(weak);
  ASSERT_NEAR(weak_violation, 0.5, 1e-12);
  std::vector<CutRow> rows = {weak, subtour, strong};
  limitCombRows(edges, x.data(), 0.0, 1, rows);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].sets.size(), 1u);  // the subtour row, first as it came
  EXPECT_EQ(rows[1].sets.size(), 4u);
  EXPECT_NEAR(violation(rows[1]), 1.0, 1e-12);
  rows = {weak, subtour, strong};
  limitCombRows(edges, x.data(), 0.7, 0, rows);  // the threshold drops the weaker comb
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_NEAR(violation(rows[1]), 1.0, 1e-12);
  rows = {weak, subtour, strong};
  limitCombRows(edges, x.data(), 0.0, 0, rows);  // no limit: both combs, the stronger first
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_NEAR(violation(rows[1]), 1.0, 1e-12);
  EXPECT_NEAR(violation(rows[2]), weak_violation, 1e-12);
  rows = {weak, subtour, strong};
  limitCombRows(edges, x.data(), 2.0, 0, rows);  // above every violation: the subtour row alone
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].sets.size(), 1u);
}

// The row limit below the root drops only unpinned comb rows that are slack with a zero dual, the longest slack
// first and then the most slack, and only as many as bring the combs (with the incoming ones) down to the limit.
TEST(CutSeparation, SlackCombRowsToDropTakesTheLongestSlackCombsOnly) {
  const int n = 6;
  auto comb = [&](int age, bool pinned) {
    CutRow row;
    row.sets.push_back(makeCutSet(n, {0, 1, 2}));
    for (int t = 0; t < 3; ++t) row.sets.push_back(makeCutSet(n, {t, t + 3}));
    row.rhs = 10.0;
    row.age = age;
    row.branch = pinned;
    return row;
  };
  CutRow subtour;
  subtour.sets.push_back(makeCutSet(n, {0, 1, 2}));
  subtour.age = 50;
  // Rows: 0 subtour (slack, oldest: never a comb), 1 comb tight, 2 comb slack age 5, 3 comb slack age 5 with more
  // slack, 4 comb slack age 9, 5 comb slack but with a dual, 6 pinned comb slack age 99.
  const std::vector<CutRow> rows = {subtour, comb(0, false), comb(5, false), comb(5, false),
                                    comb(9, false), comb(7, false), comb(99, true)};
  const std::vector<double> activity = {3.0, 10.0, 10.5, 11.0, 10.2, 12.0, 13.0};
  const std::vector<double> dual = {0.0, 0.3, 0.0, 0.0, 0.0, 0.2, 0.0};
  // Five unpinned combs; limit 4 with 1 incoming: two leave, the oldest (4) then the slacker of the age-5 pair (3).
  EXPECT_EQ(slackCombRowsToDrop(rows, activity.data(), dual.data(), 4, 1), (std::vector<std::size_t>{3, 4}));
  // Within the limit: nothing leaves.
  EXPECT_TRUE(slackCombRowsToDrop(rows, activity.data(), dual.data(), 6, 1).empty());
  // Far over it: only the three slack zero-dual combs can leave, the tight one, the dual one and the pinned one stay.
  EXPECT_EQ(slackCombRowsToDrop(rows, activity.data(), dual.data(), 0, 10), (std::vector<std::size_t>{2, 3, 4}));
}

namespace {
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

// Rows that slack-row purges and the row limit take out below the root go to the pool and come back from it when
// violated again, but only at depths from pool_min_depth on: searched from depth 1 the pool returns rows, searched
// from no reachable depth it returns none, and both searches prove the same optimum.
TEST(CutSeparation, PurgedRowsComeBackFromThePoolBelowTheRootOnly) {
  const Reduction reduction(rattledGridProblem(9, 3));  // a 9 × 9 grid that branches (20 nodes)
  std::vector<int> start(static_cast<std::size_t>(reduction.graph().n));
  std::iota(start.begin(), start.end(), 0);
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
  std::vector<int> start(static_cast<std::size_t>(reduction.graph().n));
  std::iota(start.begin(), start.end(), 0);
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

}  // namespace hnav::tsp::detail
