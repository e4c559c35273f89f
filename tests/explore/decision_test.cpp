// DecisionCycle and SimulatedRobot, the parts the ROS node shares with the simulator: a map copied cell by cell
// into a fresh LogOddsMap (as the node copies a costmap) gives the same decisions as the robot's own map, a
// blacklisted frontier is not chosen again, and the cycle ends only without reachable frontiers.

#include <gtest/gtest.h>

#include <limits>

#include "hnav/core/error.hpp"
#include "hnav/core/floor_plan.hpp"
#include "hnav/explore/decision.hpp"
#include "hnav/explore/simulated_robot.hpp"
#include "hnav/explore/simulator.hpp"
#include "hnav/explore/strategy.hpp"

namespace hnav::explore {
namespace {

FloorPlan smallPlan() {
  FloorPlanOptions o;
  o.width_m = 12.0;
  o.height_m = 8.0;
  o.resolution = 0.1;
  o.seed = 4;
  return generateFloorPlan(o);
}

// The robot's map as the node would rebuild it from an OccupancyGrid: states copied, walls inflated by the disc
// around every cell shown occupied (the cells scans saw occupied, `scan_hits`, as the ROS test's world shows them).
struct Mirror {
  LogOddsMap map;
  RobotPlanner planner;
  Mirror(const SimulatedRobot& robot, const SimulatorOptions& options, const std::vector<Cell>& scan_hits)
      : map(robot.truth()), planner(robot.truth().width(), robot.truth().height(), robot.truth().resolution(),
                                    plannerFactor(options, robot.truth().resolution())) {
    const std::vector<Cell> disc = discOffsets(options.robot_radius_m / robot.truth().resolution());
    const OccupancyGrid grid = robot.map().toOccupancyGrid();
    std::vector<Cell> occupied;
    for (int y = 0; y < grid.height(); ++y) {
      for (int x = 0; x < grid.width(); ++x) map.assignState({x, y}, grid.at({x, y}), &occupied);
    }
    for (const Cell& c : occupied) planner.blockAround(c, disc);
    for (const Cell& c : scan_hits) planner.blockAround(c, disc);
  }
};

TEST(DecisionCycle, CopiedMapGivesTheRobotsDecisions) {
  const FloorPlan plan = smallPlan();
  SimulatorOptions options;
  options.laser.beams = 180;
  const Cell start = *plan.map.worldToCell(plan.rooms.front().anchor());
  SimulatedRobot robot(plan.map, start, options);
  std::vector<Cell> scan_hits = robot.lastScanOccupied();
  robot.setScanListener([&] {
    for (const Cell& c : robot.lastScanOccupied()) scan_hits.push_back(c);
  });
  GreedyFrontier own_strategy, copy_strategy;
  const DecisionRules rules = decisionRules(options, plan.map.resolution());
  DecisionCycle own(plan.map.width(), plan.map.height(), rules), copy(plan.map.width(), plan.map.height(), rules);
  own_strategy.begin({robot.map(), robot.position(), robot.cell(), robot.heading(), 0.0, nullptr});
  int goals = 0;
  for (int step = 0; step < 40; ++step) {
    Mirror mirror(robot, options, scan_hits);
    EXPECT_EQ(mirror.map.knownCells(), robot.map().knownCells());
    const Decision a = own.decide(own_strategy, robot.map(), robot.planner(), robot.position(), robot.cell(),
                                  robot.heading(), step);
    const Decision b = copy.decide(copy_strategy, mirror.map, mirror.planner, robot.position(), robot.cell(),
                                   robot.heading(), step);
    ASSERT_EQ(a.outcome, b.outcome) << "step " << step;
    ASSERT_EQ(a.frontiers.size(), b.frontiers.size()) << "step " << step;
    if (a.outcome == Decision::Outcome::kFinished) break;
    if (a.outcome != Decision::Outcome::kGoal) continue;
    ++goals;
    EXPECT_EQ(a.goal, b.goal) << "step " << step;
    EXPECT_EQ(a.path.cells.size(), b.path.cells.size()) << "step " << step;
    robot.drive(a.path.cells, options.speed_mps * options.decision_period_s);
  }
  EXPECT_GT(goals, 10);
  EXPECT_GT(robot.travelledM(), 5.0);
}

TEST(DecisionCycle, BlacklistedFrontierIsNotChosenAgain) {
  const FloorPlan plan = smallPlan();
  SimulatorOptions options;
  const Cell start = *plan.map.worldToCell(plan.rooms.front().anchor());
  SimulatedRobot robot(plan.map, start, options);
  GreedyFrontier strategy;
  DecisionCycle cycle(plan.map.width(), plan.map.height(), decisionRules(options, plan.map.resolution()));
  const Decision first = cycle.decide(strategy, robot.map(), robot.planner(), robot.position(), robot.cell(),
                                      robot.heading(), 0.0);
  ASSERT_EQ(first.outcome, Decision::Outcome::kGoal);
  const std::vector<Cell>& cells = first.frontiers[first.chosen].cells;
  cycle.blacklist(cells);
  EXPECT_EQ(cycle.blacklisted(), static_cast<int>(cells.size()));
  const Decision second = cycle.decide(strategy, robot.map(), robot.planner(), robot.position(), robot.cell(),
                                       robot.heading(), 1.0);
  if (second.outcome == Decision::Outcome::kGoal) {
    EXPECT_NE(second.goal, first.goal);
  }
  EXPECT_EQ(cycle.decisions(), 2);
}

TEST(DecisionCycle, AssignStateReportsChanges) {
  const FloorPlan plan = smallPlan();
  LogOddsMap map(plan.map);
  std::vector<Cell> occupied;
  EXPECT_EQ(map.assignState({3, 3}, OccupancyGrid::kOccupied, &occupied), 1);
  EXPECT_TRUE(map.isOccupied({3, 3}));
  ASSERT_EQ(occupied.size(), 1u);
  EXPECT_EQ(map.assignState({3, 3}, OccupancyGrid::kOccupied, &occupied), 0);
  EXPECT_EQ(map.assignState({3, 3}, OccupancyGrid::kFree), 1);
  EXPECT_TRUE(map.isFree({3, 3}));
  EXPECT_EQ(map.assignState({3, 3}, OccupancyGrid::kUnknown), 1);
  EXPECT_TRUE(map.isUnknown({3, 3}));
  EXPECT_EQ(map.knownCells(), 0u);
}

TEST(DecisionCycle, RejectsBadRules) {
  DecisionRules rules;
  rules.min_frontier_cells = 0;
  EXPECT_THROW(DecisionCycle(10, 10, rules), InputError);
  rules.min_frontier_cells = 1;
  rules.progress_timeout_s = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(DecisionCycle(10, 10, rules), InputError);
}

}  // namespace
}  // namespace hnav::explore
