// The cut separators of the exact solver (src/tsp/cuts.hpp): every row they return is violated by the LP point it
// was separated from and valid for every tour of small instances (all tours enumerated, the Held–Karp optimum among
// them); the blossom and comb separators find the violated rows of hand-made fractional points; the Gomory–Hu tree
// behind them is a cut tree (each fundamental cut is a minimum cut), which Padberg–Rao and Letchford–Reinelt–Theis
// need to be exact; the comb filter and the row limit below the root keep the right rows. The cut pool and the
// search's separation schedules: cut_schedule_test.cpp.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "cut_test_support.hpp"
#include "hnav/tsp/held_karp.hpp"
#include "hnav/tsp/min_cut.hpp"
#include "hnav/tsp/problem.hpp"
#include "tsp/cuts.hpp"

namespace hnav::tsp::detail {
namespace {

using cut_test_support::Edges;
using cut_test_support::rowLhs;
using cut_test_support::twoTriangles;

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

}  // namespace
}  // namespace hnav::tsp::detail
