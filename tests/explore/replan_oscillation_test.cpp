// Periodic re-planning on the map as it becomes known must not turn the robot round without end: on a building
// of the seeded family where re-plans from the region the robot stands in flip between two near-equal tours
// (the robot drives towards one node, crosses into another's region, the re-plan from there sends it back), the
// tour that keeps its committed target ends, and the run that does not is reported as hitting the time limit.

#include <gtest/gtest.h>

#include "hnav/explore/simulator.hpp"
#include "hnav/explore/strategy.hpp"
#include "hnav/explore/suite.hpp"
#include "ladder_fixture.hpp"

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
  o.replan_margin = 0.0;  // with a margin the near-equal tours do not flip at all (the default since session 15)
  o.replan_margin_per_noise = 0.0;
  o.greedy_fallback_ratio = 0.0;  // the greedy fallback (default since session 17) also ends the flipping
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

// Two edges corrected at successive checks, 5 s apart: a ladder of nodes 0 (1, 1.5), 1 (5, 1.5), 2 (9, 1.5)
// below and 3, 4, 5 above them at y = 4.5 on a 12 × 6 m map, joined by 3 m rungs 0–3, 1–4, 2–5. A wall along
// y = 3 from x = 1.5 comes into view in two pieces: to x = 10 (rung 1–4 now ≈ 8.1 m round the wall's left end,
// over the 7 m limit) and then to the map's edge (rung 2–5 ≈ 15.8 m). Each check corrects one rung; without
// correction_batch_s each re-plans, with it the second waits for the end of the interval.
std::vector<int> replansOfTwoCorrections(double batch_s, int* lengthened_after_second) {
  const OccupancyGrid truth = fixture::ladderTruth();
  LogOddsMap map(truth);
  const TopoMetricGraph g = fixture::ladderGraph();
  TourGuidedOptions o;
  o.map_metric = false;  // the sketch's edges, re-planned at once
  o.correction_batch_s = batch_s;
  TourGuided guided(g, o);
  DecisionInput input{map, {1.0, 1.5}, {10, 15}, 0.0, 0.0, nullptr};
  guided.begin(input);
  std::vector<int> replans;
  for (int step = 1; step <= 7; ++step) {  // a check every 5 s
    if (step == 1) fixture::ladderWall(map, 15, 100);
    if (step == 2) fixture::ladderWall(map, 100, 120);
    input.time_s = 5.0 * step;
    guided.prepare(input);
    if (step == 2) *lengthened_after_second = static_cast<int>(guided.lengthenedEdges().size());
    replans.push_back(guided.toJson().at("replans").get<int>());
  }
  return replans;
}

TEST(ReplanOscillation, CorrectionBatchTakesTheCorrectionsOfAnIntervalInOneReplan) {
  int lengthened = 0;
  EXPECT_EQ(replansOfTwoCorrections(0.0, &lengthened), (std::vector<int>{1, 2, 2, 2, 2, 2, 2}));
  EXPECT_EQ(lengthened, 2);
  // The first correction re-plans at once (t = 5 s), the second (t = 10 s) waits until t = 5 + 30 s.
  EXPECT_EQ(replansOfTwoCorrections(30.0, &lengthened), (std::vector<int>{1, 1, 1, 1, 1, 1, 2}));
  EXPECT_EQ(lengthened, 2);  // the graph is corrected at once all the same
}

}  // namespace
}  // namespace hnav::explore
