// Periodic re-planning on the map as it becomes known must not turn the robot round without end: on a building
// of the seeded family where re-plans from the region the robot stands in flip between two near-equal tours
// (the robot drives towards one node, crosses into another's region, the re-plan from there sends it back), the
// tour that keeps its committed target ends, and the run that does not is reported as hitting the time limit.

#include <gtest/gtest.h>

#include "hnav/explore/simulator.hpp"
#include "hnav/explore/strategy.hpp"
#include "hnav/explore/suite.hpp"

namespace hnav::explore {
namespace {

// Building 126 (a ring) at 0.1 m with its sketched graph, from the start where the flipping was found.
struct Case {
  SuiteCase building = makeBuildingCase(126, SketchOptions{}, 0.1);
  Eigen::Vector2d start{2.65, 1.05};
};

TourGuidedOptions replanning(bool commit) {
  TourGuidedOptions o;
  o.map_metric = false;
  o.map_shortcuts = true;
  o.replan_period_s = 10.0;
  o.commit_to_target = commit;
  return o;
}

TEST(ReplanOscillation, CommittedTargetEndsTheRun) {
  const Case c;
  SimulatorOptions sim;
  sim.max_time_s = 2000.0;
  TourGuided guided(c.building.graph, replanning(true));
  const SimulationSummary s = simulateExploration(c.building.map, c.start, guided, sim);
  EXPECT_EQ(s.termination, "no_frontiers");
  EXPECT_TRUE(s.success);
  EXPECT_GE(s.explored_fraction, 0.99);
  // Greedy drives about 236 m here; a flipping tour drives on until the limit (1000 m by 2000 s).
  EXPECT_LT(s.travelled_m, 400.0);
}

TEST(ReplanOscillation, FlippingTourIsReportedAsHittingTheTimeLimit) {
  const Case c;
  SimulatorOptions sim;
  sim.max_time_s = 600.0;  // the committed run above ends by about 480 s
  TourGuided guided(c.building.graph, replanning(false));
  const SimulationSummary s = simulateExploration(c.building.map, c.start, guided, sim);
  EXPECT_EQ(s.termination, "time_limit");
  EXPECT_FALSE(s.success);
  EXPECT_EQ(s.toJson().at("termination"), "time_limit");
  EXPECT_LT(s.explored_fraction, 0.99);
}

}  // namespace
}  // namespace hnav::explore
