// Lin–Kernighan quality and determinism, minimum cuts, time-limited exact solves, and the JSON summary.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "hnav/core/error.hpp"
#include "hnav/tsp/held_karp.hpp"
#include "hnav/tsp/lin_kernighan.hpp"
#include "hnav/tsp/min_cut.hpp"
#include "hnav/tsp/solver.hpp"
#include "hnav/tsp/tsplib.hpp"
#include "test_support.hpp"

namespace hnav::tsp {
namespace {

std::vector<Eigen::Vector2d> randomPoints(int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Eigen::Vector2d> pts(n);
  for (auto& q : pts) q = Eigen::Vector2d(u(rng), u(rng));
  return pts;
}

TEST(LinKernighan, DeterministicForASeed) {
  const TspProblem p = TspProblem::fromPoints(randomPoints(200, 3));
  LinKernighanOptions o;
  o.max_kicks = 300;
  o.time_limit_s = 30;
  const auto a = linKernighan(p, o);
  const auto b = linKernighan(p, o);
  EXPECT_EQ(a.route, b.route);
  EXPECT_DOUBLE_EQ(a.length, b.length);
}

TEST(LinKernighan, ParallelRestartsAreDeterministicAndNoWorseThanOne) {
  const TspProblem p = TspProblem::fromPoints(randomPoints(150, 5));
  LinKernighanOptions o;
  o.max_kicks = 100;  // kick-bounded: every run is the same whatever the scheduling
  o.time_limit_s = 30;
  const auto single = linKernighan(p, o);
  o.threads = 3;
  const auto a = linKernighan(p, o);
  const auto b = linKernighan(p, o);
  EXPECT_EQ(a.route, b.route);
  EXPECT_LE(a.length, single.length + 1e-9);  // run 0 is the single run
  EXPECT_GT(a.kicks, single.kicks);           // the kicks of all runs add up
  o.threads = 0;
  EXPECT_THROW(linKernighan(p, o), InputError);
}

TEST(LinKernighan, NearOptimalOnA280) {
  HNAV_REQUIRE_DATA(path, "tsplib/a280.tsp");
  const TspProblem p = readTsplib(path);
  LinKernighanOptions o;
  o.time_limit_s = 20;  // bounded by kicks, so slow (sanitizer) builds give the same tour; bench_tsp times it
  o.max_kicks = 10L * p.size();
  const auto r = linKernighan(p, o);
  std::string why;
  EXPECT_TRUE(p.isValidRoute(r.route, &why)) << why;
  EXPECT_LE(r.length, 2579 * 1.005);  // issue 3: within 0.5 % of optimal
}

TEST(LinKernighan, MatchesHeldKarpOnSmallInstances) {
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const TspProblem p = TspProblem::fromPoints(randomPoints(12, seed));
    EXPECT_NEAR(linKernighan(p).length, heldKarp(p).length, 1e-9) << seed;
  }
}

TEST(MinCut, StoerWagnerFindsTheBridge) {
  // Two triangles joined by a light edge.
  const std::vector<WeightedEdge> e{{0, 1, 1}, {1, 2, 1}, {0, 2, 1}, {3, 4, 1}, {4, 5, 1}, {3, 5, 1}, {2, 3, 0.5}};
  std::vector<Cut> phases;
  const Cut c = stoerWagner(6, e, 1.0, &phases);
  EXPECT_DOUBLE_EQ(c.value, 0.5);
  EXPECT_EQ(c.side.size(), 3u);
  EXPECT_FALSE(phases.empty());
  EXPECT_EQ(connectedComponents(6, e, 0.6).size(), 2u);
}

TEST(MinCut, GomoryHuTreeGivesPairwiseCuts) {
  const std::vector<WeightedEdge> e{{0, 1, 1}, {1, 2, 1}, {0, 2, 1}, {3, 4, 1}, {4, 5, 1}, {3, 5, 1}, {2, 3, 0.5}};
  const CutTree t = gomoryHuTree(6, e);
  // The minimum 0–5 cut is the bridge: the smallest value on the tree path between them.
  double path_min = 1e9;
  for (int v = 5; v != 0; v = t.parent[v]) path_min = std::min(path_min, t.value[v]);
  EXPECT_DOUBLE_EQ(path_min, 0.5);
}

TEST(MinCut, BadGraphsThrowInputError) {
  EXPECT_THROW(stoerWagner(1, {}), InputError);
  EXPECT_THROW(stoerWagner(3, {{0, 3, 1.0}}), InputError);
  EXPECT_THROW(stoerWagner(3, {{0, 1, -1.0}}), InputError);
  EXPECT_THROW(gomoryHuTree(0, {}), InputError);
  EXPECT_THROW(gomoryHuTree(2, {{0, 1, std::nan("")}}), InputError);
  EXPECT_THROW(connectedComponents(2, {{-1, 1, 1.0}}), InputError);
  EXPECT_EQ(connectedComponents(0, {}).size(), 0u);
}

TEST(TspSolver, TimeLimitReturnsTourBoundAndGap) {
  const TspProblem p = TspProblem::fromPoints(randomPoints(150, 11), "uniform150");
  TspSolverOptions o;
  o.method = SolveMethod::kExact;
  o.time_limit_s = 0.05;
  const TspSummary s = TspSolver::solve(p, o);
  std::string why;
  EXPECT_TRUE(p.isValidRoute(s.tour, &why)) << why;
  if (!s.optimal) {
    EXPECT_EQ(s.termination, Termination::kTimeLimit);
    EXPECT_GT(s.gap, 0.0);
  }
  EXPECT_LE(s.lower_bound, s.length);
  EXPECT_GE(s.gap, 0.0);
}

TEST(TspSolver, RealValuedMidSizeCertified) {
  const TspProblem p = TspProblem::fromPoints(randomPoints(60, 5), "uniform60");
  TspSolverOptions o;
  o.method = SolveMethod::kExact;
  o.time_limit_s = 60;
  const TspSummary s = TspSolver::solve(p, o);
  EXPECT_TRUE(s.optimal);
  EXPECT_LE(s.gap, 1e-9);
  EXPECT_NEAR(s.length, p.routeLength(s.tour), 1e-12);
}

TEST(TspSolver, JsonHasTheCliFields) {
  const TspProblem p = TspProblem::fromPoints(randomPoints(8, 2), "eight");
  const nlohmann::json j = TspSolver::solve(p).toJson();
  for (const char* key : {"name", "n", "length", "lower_bound", "optimal", "gap", "tour", "seconds", "nodes", "cuts"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_TRUE(j["optimal"].is_boolean());
  EXPECT_EQ(j["tour"].size(), 8u);
  EXPECT_EQ(j["tour"][0], 0);
}

TEST(TspSolver, HeuristicMethodNeverClaimsOptimal) {
  const TspProblem p = TspProblem::fromPoints(randomPoints(30, 9));
  TspSolverOptions o;
  o.method = SolveMethod::kHeuristic;
  const TspSummary s = TspSolver::solve(p, o);
  EXPECT_FALSE(s.optimal);
  EXPECT_EQ(s.termination, Termination::kHeuristic);
  EXPECT_LE(s.lower_bound, s.length);
}

}  // namespace
}  // namespace hnav::tsp
