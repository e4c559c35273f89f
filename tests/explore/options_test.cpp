// Options validation in explore: every Options struct says what is out of range, and the entry points
// (TourGuided, GreedyFrontier, planTour, runBenchmark, makeArtificialMap) throw InputError.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "hnav/core/error.hpp"
#include "hnav/explore/benchmark.hpp"
#include "hnav/explore/simulator.hpp"
#include "hnav/explore/strategy.hpp"
#include "hnav/explore/tour.hpp"
#include "options_check.hpp"

namespace hnav::explore {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInfValue = std::numeric_limits<double>::infinity();

using hnav::testing::expectRejected;

TEST(ExploreOptions, ReplanMarginAndSmoothing) {
  for (const double bad : {-0.1, 1.5, kNan, kInfValue}) {
    expectRejected<TourGuidedOptions>([bad](auto& o) { o.replan_margin = bad; }, "replan_margin");
    expectRejected<SimulatorOptions>([bad](auto& o) { o.smoothing_lookahead_m = bad < 0 || std::isnan(bad) ? bad : 1e9; },
                                     "smoothing_lookahead_m");
  }
}

TEST(ExploreOptions, FrontierWeightsAndLaser) {
  for (const double bad : {-1.0, kNan, kInfValue, 1e12}) {
    expectRejected<FrontierCostWeights>([bad](auto& o) { o.alpha1 = bad; }, "alpha1");
    expectRejected<FrontierCostWeights>([bad](auto& o) { o.alpha4 = bad; }, "alpha4");
    expectRejected<LaserOptions>([bad](auto& o) { o.max_range_m = bad; }, "laser.max_range_m");
  }
  expectRejected<LaserOptions>([](auto& o) { o.max_range_m = 0; }, "laser.max_range_m");
  expectRejected<LaserOptions>([](auto& o) { o.beams = 0; }, "laser.beams");
  expectRejected<LaserOptions>([](auto& o) { o.beams = 1000000; }, "laser.beams");
  EXPECT_THROW(GreedyFrontier(FrontierCostWeights{kNan, 0.3, 0.0, 0.0}), InputError);
}

TEST(ExploreOptions, TourAndTourGuided) {
  expectRejected<TourOptions>([](auto& o) { o.disconnected_penalty_m = -1; }, "disconnected_penalty_m");
  expectRejected<TourOptions>([](auto& o) { o.disconnected_penalty_m = kInfValue; }, "disconnected_penalty_m");
  expectRejected<TourOptions>([](auto& o) { o.tsp.time_limit_s = kNan; }, "tsp");
  for (const double bad : {0.0, -0.15, kNan, kInfValue, 1e6}) {
    expectRejected<TourGuidedOptions>([bad](auto& o) { o.assignment_resolution_m = bad; }, "assignment_resolution_m");
  }
  expectRejected<TourGuidedOptions>([](auto& o) { o.assignment_period_s = 0; }, "assignment_period_s");
  expectRejected<TourGuidedOptions>([](auto& o) { o.blocked_check_period_s = kNan; }, "blocked_check_period_s");
  expectRejected<TourGuidedOptions>([](auto& o) { o.blocked_detour_factor = 0.5; }, "blocked_detour_factor");
  expectRejected<TourGuidedOptions>([](auto& o) { o.blocked_detour_slack_m = -1; }, "blocked_detour_slack_m");
  expectRejected<TourGuidedOptions>([](auto& o) { o.visit_radius_m = kInfValue; }, "visit_radius_m");
  expectRejected<TourGuidedOptions>([](auto& o) { o.weights.alpha2 = -0.3; }, "alpha2");
  expectRejected<TourGuidedOptions>([](auto& o) { o.tour.disconnected_penalty_m = kNan; }, "disconnected_penalty_m");

  TopoMetricGraph graph;
  graph.addNode({0, {1.0, 1.0}, NodeLabel::kExplore, ""});
  graph.addNode({1, {3.0, 1.0}, NodeLabel::kExplore, ""});
  graph.addEdge(0, 1);
  TourGuidedOptions bad;
  bad.assignment_resolution_m = 0.0;
  try {
    TourGuided strategy(graph, bad);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "tour-guided options");
    EXPECT_NE(e.detail().find("assignment_resolution_m"), std::string::npos) << e.what();
  }
  TourOptions tour;
  tour.disconnected_penalty_m = -5;
  EXPECT_THROW(planTour(graph, 0, tour), InputError);
}

TEST(ExploreOptions, SimulatorBounds) {
  expectRejected<SimulatorOptions>([](auto& o) { o.robot_radius_m = 1e9; }, "robot_radius_m");
  expectRejected<SimulatorOptions>([](auto& o) { o.speed_mps = 0; }, "speed_mps");
  expectRejected<SimulatorOptions>([](auto& o) { o.scan_rate_hz = kInfValue; }, "scan_rate_hz");
  expectRejected<SimulatorOptions>([](auto& o) { o.field_resolution_m = -1; }, "field_resolution_m");
  expectRejected<SimulatorOptions>([](auto& o) { o.max_time_s = kNan; }, "max_time_s");
  expectRejected<SimulatorOptions>([](auto& o) { o.min_explored_fraction = 1.5; }, "min_explored_fraction");
  expectRejected<SimulatorOptions>([](auto& o) { o.laser.beams = -3; }, "laser.beams");
  expectRejected<SimulatorOptions>([](auto& o) { o.observed_max_unknown_share = kNan; }, "observed_max_unknown_share");
}

TEST(ExploreOptions, BenchmarkAndArtificialMaps) {
  expectRejected<BenchmarkOptions>([](auto& o) { o.starts = 0; }, "starts");
  expectRejected<BenchmarkOptions>([](auto& o) { o.starts = 1000000; }, "starts");
  expectRejected<BenchmarkOptions>([](auto& o) { o.node_noise_sigma_m = kNan; }, "node_noise_sigma_m");
  expectRejected<BenchmarkOptions>([](auto& o) { o.simulator.speed_mps = -1; }, "simulator: speed_mps");
  expectRejected<BenchmarkOptions>([](auto& o) { o.tour_guided.assignment_period_s = 0; },
                                   "tour_guided: assignment_period_s");
  expectRejected<BenchmarkOptions>([](auto& o) { o.greedy_weights.alpha3 = kInfValue; }, "greedy_weights: alpha3");
  // A declared sigma becomes the strategy's declared_noise_m (at most 1 km): refused up front, by its own name.
  expectRejected<BenchmarkOptions>([](auto& o) { o.node_noise_sigma_m = 2000.0; }, "node_noise_sigma_m");
  BenchmarkOptions undeclared;
  undeclared.declare_noise = false;
  undeclared.node_noise_sigma_m = 2000.0;
  EXPECT_TRUE(undeclared.isValid(nullptr));

  const ArtificialMap m = makeArtificialMap(1, 1, 0.15);
  BenchmarkOptions bad;
  bad.tour_guided.assignment_resolution_m = 0.0;
  EXPECT_THROW(runBenchmark(m.plan.map, m.graph, bad), InputError);  // before any run starts
  EXPECT_THROW(makeArtificialMap(0, 1), InputError);
  EXPECT_THROW(makeArtificialMap(5, 1), InputError);
  EXPECT_THROW(makeArtificialMap(1, 1, 0.0), InputError);
  EXPECT_THROW(makeArtificialMap(1, 1, kNan), InputError);
}

}  // namespace
}  // namespace hnav::explore
