// Statistics of Table 3.1 and the artificial maps / start sampling of the benchmark.

#include <gtest/gtest.h>

#include <cmath>

#include "hnav/explore/benchmark.hpp"

namespace hnav::explore {
namespace {

TEST(Statistics, IncompleteBetaKnownValues) {
  EXPECT_NEAR(regularizedIncompleteBeta(1.0, 1.0, 0.3), 0.3, 1e-12);          // uniform
  EXPECT_NEAR(regularizedIncompleteBeta(2.0, 3.0, 0.4), 0.5248, 1e-12);       // binomial sum: P(Bin(4, 0.4) ≥ 2)
  EXPECT_NEAR(regularizedIncompleteBeta(0.5, 0.5, 0.5), 0.5, 1e-12);
  EXPECT_NEAR(regularizedIncompleteBeta(5.0, 2.0, 0.9), 1.0 - regularizedIncompleteBeta(2.0, 5.0, 0.1), 1e-12);
}

TEST(Statistics, StudentTMatchesTables) {
  EXPECT_NEAR(studentTCdf(0.0, 5.0), 0.5, 1e-12);
  EXPECT_NEAR(studentTCdf(2.262157, 9.0), 0.975, 1e-6);  // t_{0.975, 9}
  EXPECT_NEAR(studentTCdf(-2.570582, 5.0), 0.025, 1e-6);
  EXPECT_NEAR(studentTCdf(1.0, 1.0), 0.75, 1e-12);        // Cauchy
  EXPECT_NEAR(studentT975(9.0), 2.262157, 1e-5);
  EXPECT_NEAR(studentT975(1.0), 12.706205, 1e-4);
}

TEST(Statistics, PairedTTest) {
  const std::vector<double> a = {10, 12, 14, 11, 13}, b = {9, 10, 13, 9, 12};
  const PairedTTest r = pairedTTest(a, b);  // differences 1 2 1 2 1: mean 1.4, sd 0.5477
  EXPECT_NEAR(r.mean_difference, 1.4, 1e-12);
  EXPECT_NEAR(r.std_difference, std::sqrt(0.3), 1e-12);
  EXPECT_NEAR(r.t, 1.4 / (std::sqrt(0.3) / std::sqrt(5.0)), 1e-12);
  EXPECT_NEAR(r.p_value, 2.0 * (1.0 - studentTCdf(r.t, 4.0)), 1e-12);
  EXPECT_NEAR(r.p_value, 0.0046358394, 1e-8);  // numeric integration of the t density
  EXPECT_EQ(pairedTTest({1, 2}, {1, 2}).p_value, 1.0);
  EXPECT_THROW(pairedTTest({1}, {1, 2}), std::logic_error);
}

TEST(Benchmark, ArtificialMapsAndStarts) {
  for (int i = 1; i <= 4; ++i) {
    const ArtificialMap m = makeArtificialMap(i, 1, 0.1);
    EXPECT_TRUE(m.graph.exploreNodesConnected()) << i;
    const auto starts = randomStarts(m.plan.map, m.graph, 5, 7);
    ASSERT_EQ(starts.size(), 5u);
    for (const auto& s : starts) {
      const auto c = m.plan.map.worldToCell(s);
      ASSERT_TRUE(c);
      EXPECT_TRUE(m.plan.map.isFree(*c));
    }
    EXPECT_EQ(randomStarts(m.plan.map, m.graph, 5, 7), starts);  // seeded
  }
  const ArtificialMap tree = makeArtificialMap(1, 1, 0.1), loops = makeArtificialMap(2, 1, 0.1);
  // Connectedness differs: the tree has one door fewer than rooms, the looped map more.
  EXPECT_EQ(tree.plan.doors.size() + 1, tree.plan.rooms.size());
  EXPECT_GT(loops.plan.doors.size() + 1, loops.plan.rooms.size());
}

TEST(Benchmark, SmallRunReportsStatistics) {
  const ArtificialMap m = makeArtificialMap(1, 2, 0.1);
  BenchmarkOptions o;
#if defined(__SANITIZE_ADDRESS__)
  o.starts = 1;  // one start is enough to exercise the code under the sanitizers
#else
  o.starts = 2;
#endif
  o.simulator.speed_mps = 1.0;
  o.simulator.laser.beams = 180;
  o.simulator.return_to_start = false;
  const BenchmarkSummary s = runBenchmark(m.plan.map, m.graph, o);
  ASSERT_EQ(s.runs.size(), static_cast<std::size_t>(o.starts));
  EXPECT_EQ(s.failures, 0);
  EXPECT_GE(s.explored_fraction_min, 0.99);
  EXPECT_NEAR(s.gain_percent, 100.0 * (s.mean_greedy_m - s.mean_tsp_m) / s.mean_greedy_m, 1e-9);
  const auto j = s.toJson();
  for (const char* key : {"runs", "mean_difference_m", "gain_percent", "p_value", "explored_fraction_min", "tsp_seconds"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
}

}  // namespace
}  // namespace hnav::explore
