// The building suite: the person's sketch of a generated building (a node in every room, connected, lengths
// Euclidean), the sketch errors (seeded, never disconnecting), and runSuite giving the same numbers for any
// thread count.

#include <gtest/gtest.h>

#include "hnav/core/building_family.hpp"
#include "hnav/core/error.hpp"
#include "hnav/explore/sketch.hpp"
#include "hnav/explore/suite.hpp"
#include "options_check.hpp"

namespace hnav::explore {
namespace {

FloorPlan building(std::uint64_t seed) {
  BuildingOptions o;
  o.seed = seed;
  o.kind = buildingKindOfSeed(seed);
  return generateBuilding(o);
}

TEST(Sketch, IdealSketchHasANodePerRoomAndCorridorNodes) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const FloorPlan plan = building(seed);
    const TopoMetricGraph g = idealSketch(plan);
    int rooms = 0;
    for (const FloorPlanRoom& r : plan.rooms) {
      if (r.corridor) continue;
      ++rooms;
      int inside = 0;
      for (const GraphNode& n : g.nodes()) inside += r.bounds.contains(n.position) ? 1 : 0;
      EXPECT_EQ(inside, 1) << r.name << " of building " << seed;
    }
    EXPECT_GT(g.numNodes(), rooms) << "corridor nodes in front of doors";
    EXPECT_TRUE(g.exploreNodesConnected());
    for (const GraphEdge& e : g.edges()) {
      EXPECT_NEAR(e.length_m, (g.nodes()[e.a].position - g.nodes()[e.b].position).norm(), 1e-9);
    }
  }
}

TEST(Sketch, ErrorsAreSeededAndKeepTheGraphConnected) {
  const FloorPlan plan = building(2);
  const TopoMetricGraph ideal = idealSketch(plan);
  SketchOptions exact;
  exact.position_sigma_m = 0.0, exact.missing_edge_probability = 0.0, exact.extra_edge_probability = 0.0;
  const TopoMetricGraph same = sketchGraph(ideal, plan.map, exact, 3);
  ASSERT_EQ(same.numNodes(), ideal.numNodes());
  EXPECT_EQ(same.edges().size(), ideal.edges().size());
  for (int v = 0; v < ideal.numNodes(); ++v) EXPECT_EQ(same.nodes()[v].position, ideal.nodes()[v].position);

  SketchOptions careless;
  careless.position_sigma_m = 1.0, careless.missing_edge_probability = 0.5, careless.extra_edge_probability = 0.5;
  const TopoMetricGraph a = sketchGraph(ideal, plan.map, careless, 3), b = sketchGraph(ideal, plan.map, careless, 3);
  const TopoMetricGraph c = sketchGraph(ideal, plan.map, careless, 4);
  EXPECT_TRUE(a.exploreNodesConnected());
  EXPECT_TRUE(c.exploreNodesConnected());
  double moved = 0.0;
  for (int v = 0; v < ideal.numNodes(); ++v) {
    EXPECT_EQ(a.nodes()[v].position, b.nodes()[v].position);
    moved += (a.nodes()[v].position - ideal.nodes()[v].position).norm() / ideal.numNodes();
  }
  EXPECT_GT(moved, 0.8);  // mean displacement of 2D noise of σ = 1 m is 1.25 m
  EXPECT_LT(moved, 1.8);
  EXPECT_EQ(a.edges().size(), b.edges().size());
  EXPECT_NE(a.edgePairs(), c.edgePairs());
  using hnav::testing::expectRejected;
  expectRejected<SketchOptions>([](auto& o) { o.position_sigma_m = -1; }, "position_sigma_m");
  expectRejected<SketchOptions>([](auto& o) { o.missing_edge_probability = 1.5; }, "missing_edge_probability");
  expectRejected<SketchOptions>([](auto& o) { o.merge_m = 0; }, "merge_m");
}

// Every (building, start) pair is independent: two threads give exactly the numbers of one.
TEST(Suite, SameResultsForAnyThreadCount) {
  const std::vector<SuiteCase> cases = {makeBuildingCase(3, SketchOptions{}, 0.1)};
  SuiteOptions o;
  o.bench.starts = 2;
  o.bench.seed = 1;
  o.threads = 1;
  const SuiteSummary one = runSuite(cases, o);
  o.threads = 2;
  const SuiteSummary two = runSuite(cases, o);
  ASSERT_EQ(one.maps.size(), 1u);
  ASSERT_EQ(one.maps[0].runs.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(one.maps[0].runs[k].greedy.travelled_m, two.maps[0].runs[k].greedy.travelled_m);
    EXPECT_EQ(one.maps[0].runs[k].tsp.travelled_m, two.maps[0].runs[k].tsp.travelled_m);
    EXPECT_GE(one.maps[0].runs[k].tsp.explored_fraction, 0.99);
  }
  EXPECT_EQ(one.toMarkdown(), two.toMarkdown());  // every number but the measured TSP times
  EXPECT_EQ(one.pooled.runs, 2);
  EXPECT_NE(one.toMarkdown().find("building 3 | hall"), std::string::npos);
  o.threads = 0;
  EXPECT_THROW(runSuite(cases, o), InputError);
}

// The pooled statistics: gains per run and per map, the counts of better maps and the worst one.
TEST(Suite, PooledStatistics) {
  auto map = [](std::vector<std::pair<double, double>> greedy_tsp) {
    std::vector<BenchmarkRun> runs;
    for (const auto& [g, t] : greedy_tsp) {
      BenchmarkRun r;
      r.greedy.travelled_m = g, r.tsp.travelled_m = t;
      r.greedy.explored_fraction = r.tsp.explored_fraction = 1.0;
      r.greedy.success = r.tsp.success = true;
      runs.push_back(r);
    }
    return summarizeBenchmark(runs);
  };
  const std::vector<BenchmarkSummary> maps = {map({{100, 90}, {100, 80}}), map({{200, 210}, {200, 190}}),
                                              map({{50, 45}, {50, 40}})};
  const SuitePooled p = poolSuite(maps);
  EXPECT_EQ(p.maps, 3);
  EXPECT_EQ(p.runs, 6);
  EXPECT_NEAR(p.mean_run_gain_percent, (10 + 20 - 5 + 5 + 10 + 20) / 6.0, 1e-9);
  EXPECT_NEAR(p.mean_map_gain_percent, (15 + 0 + 15) / 3.0, 1e-9);
  EXPECT_NEAR(p.worst_map_gain_percent, 0.0, 1e-9);
  EXPECT_EQ(p.maps_better, 2);
  EXPECT_EQ(p.failures, 0);
}

// A run that hit the time limit is counted and named in the markdown, not only folded into the means.
TEST(Suite, FailedRunsAreNamed) {
  BenchmarkRun r;
  r.greedy.strategy = "greedy", r.tsp.strategy = "tsp";
  r.greedy.travelled_m = 100, r.tsp.travelled_m = 5000;
  r.greedy.success = true, r.greedy.explored_fraction = 1.0, r.greedy.termination = "no_frontiers";
  r.tsp.success = false, r.tsp.explored_fraction = 0.9, r.tsp.termination = "time_limit", r.tsp.simulated_s = 20000;
  SuiteSummary s;
  s.names = {"building 9"}, s.kinds = {"ring"}, s.nodes = {5}, s.edges = {4};
  s.maps = {summarizeBenchmark({r})};
  s.pooled = poolSuite(s.maps);
  EXPECT_EQ(s.pooled.failures, 1);
  const std::string md = s.toMarkdown();
  EXPECT_NE(md.find("Failed: building 9, start 0, tsp: time_limit after 20000 s, 5000.0 m, 90.00 % explored."),
            std::string::npos) << md;
  EXPECT_EQ(md.find("greedy: "), std::string::npos);
}

}  // namespace
}  // namespace hnav::explore
