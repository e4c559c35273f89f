// Junctions where neither the turn, a fork nor a side pick singles the route's way out, on small hand-built maps
// that reproduce the strict follower's failures on the tuning routes: the middle one of three ways ahead ("take
// the second way from the left"), two ways side by side that never part far (the fallback counts them, saying
// they are side by side) and a path split round a small island (one way: no instruction needed).

#include <gtest/gtest.h>

#include <cmath>

#include "hnav/directions/describe.hpp"
#include "hnav/directions/instruction_mdp.hpp"
#include "hnav/directions/strict_follower.hpp"
#include "junction_maps.hpp"

namespace hnav::directions {
namespace {

using test::toGoal;
using test::towards;

StreetEdge lane(int from, int to, std::vector<Eigen::Vector2d> polyline = {},
                StreetCategory category = StreetCategory::kResidential) {
  StreetEdge e;
  e.from = from, e.to = to, e.street = -1;
  e.category = category;
  e.polyline = std::move(polyline);
  return e;
}

// Arriving northwards at (0, 0): three unnamed lanes leave `apart_deg` left of, along and right of straight on.
WalkingMap threeAhead(double apart_deg) {
  std::vector<Eigen::Vector2d> nodes = {{0.0, -150.0}, {0.0, 0.0}, towards(90.0 + apart_deg, 150.0),
                                        towards(90.0, 150.0), towards(90.0 - apart_deg, 150.0)};
  return WalkingMap::fromParts(nodes, {lane(0, 1), lane(1, 2), lane(1, 3), lane(1, 4)}, {}, {});
}

const Instruction* countingInstruction(const InstructionMdp& mdp, int to) {
  for (const MdpAction& a : mdp.actions()) {
    if (a.instruction.to == to && a.instruction.ordinal != 0) return &a.instruction;
  }
  return nullptr;
}

TEST(OrdinalWay, MiddleOfThreeWaysAhead) {
  const WalkingMap map = threeAhead(12.0);
  const Route route = planRoute(map, Eigen::Vector2d(0.0, -100.0), Eigen::Vector2d(0.0, 100.0));
  ASSERT_EQ(route.points.size(), 3u);
  const InstructionMdp mdp = InstructionMdp::build(map, route);
  EXPECT_EQ(mdp.summary().fallback_actions, 0);
  const Instruction* counted = countingInstruction(mdp, 1);
  ASSERT_NE(counted, nullptr);
  EXPECT_EQ(counted->ordinal, 2);  // second from the left (and from the right: the left count is said)
  EXPECT_FALSE(counted->ways_side_by_side);
  Instruction told = *counted;
  told.start_frame = StartFrame::kCardinal, told.start_cardinal = 0;
  EXPECT_TRUE(followStrictly(map, route, std::vector<Instruction>{told, toGoal(1)}).reached);
  // Counting wrong takes the stranger down another lane; "straight on" alone leaves it lost.
  for (const int wrong : {1, 3, -1}) {
    Instruction other = told;
    other.ordinal = wrong;
    EXPECT_FALSE(followStrictly(map, route, std::vector<Instruction>{other, toGoal(1)}).reached) << wrong;
  }
  Instruction plain = told;
  plain.ordinal = 0;
  EXPECT_FALSE(followStrictly(map, route, std::vector<Instruction>{plain, toGoal(1)}).reached);
  const Description d = describeRoute(map, mdp, DirectionsModel::turnByTurnBaseline(), DescribeMode::kSample, 1);
  EXPECT_TRUE(followStrictly(map, route, d.instructions).reached) << d.text();
  EXPECT_NE(d.text().find("second way"), std::string::npos) << d.text();
}

TEST(OrdinalWay, WaysTooCloseAreCountedOnlyAsSideBySide) {
  // 3° apart where they leave and 50 m on: below the 5° of a plain count, in one order in both views.
  const WalkingMap map = threeAhead(3.0);
  const Route route = planRoute(map, Eigen::Vector2d(0.0, -100.0), towards(87.0, 100.0));
  ASSERT_EQ(route.points.size(), 3u);
  const InstructionMdp mdp = InstructionMdp::build(map, route);
  EXPECT_EQ(mdp.summary().fallback_actions, 1);
  const Instruction* counted = countingInstruction(mdp, 1);
  ASSERT_NE(counted, nullptr);
  EXPECT_EQ(counted->ordinal, -1);  // the first from the right
  EXPECT_TRUE(counted->ways_side_by_side);
  const Description d = describeRoute(map, mdp, DirectionsModel::turnByTurnBaseline(), DescribeMode::kSample, 1);
  EXPECT_TRUE(followStrictly(map, route, d.instructions).reached) << d.text();
  EXPECT_NE(d.text().find("side by side"), std::string::npos) << d.text();
  // Without being told they are side by side the stranger cannot tell them apart.
  Instruction plain = *counted;
  plain.ways_side_by_side = false;
  plain.start_frame = StartFrame::kCardinal, plain.start_cardinal = 0;
  EXPECT_FALSE(followStrictly(map, route, std::vector<Instruction>{plain, toGoal(1)}).reached);
}

// A footpath north that splits round a small island (two edges from node 1 to node 2, 3 m either side), with a
// path east at node 1; the way goes on north from node 2.
WalkingMap islandSplit(StreetCategory second) {
  const StreetCategory foot = StreetCategory::kFootway;
  std::vector<Eigen::Vector2d> nodes = {{0.0, -150.0}, {0.0, 0.0}, {0.0, 60.0}, {0.0, 210.0}, {150.0, 0.0}, {-150.0, 60.0}};
  std::vector<StreetEdge> edges = {lane(0, 1, {}, foot),
                                   lane(1, 2, {nodes[1], {-1.5, 30.0}, nodes[2]}, foot),
                                   lane(1, 2, {nodes[1], {1.5, 30.0}, nodes[2]}, second),
                                   lane(2, 3, {}, foot),
                                   lane(1, 4, {}, foot),
                                   lane(2, 5, {}, foot)};
  return WalkingMap::fromParts(nodes, edges, {}, {});
}

TEST(OrdinalWay, PathSplitRoundAnIslandIsOneWay) {
  const WalkingMap map = islandSplit(StreetCategory::kFootway);
  EXPECT_TRUE(twinWays(map, 1, 1, 2));
  EXPECT_FALSE(twinWays(map, 1, 1, 4));  // the path east leads elsewhere
  const Route route = planRoute(map, Eigen::Vector2d(0.0, -100.0), Eigen::Vector2d(0.0, 150.0));
  const InstructionMdp mdp = InstructionMdp::build(map, route);
  EXPECT_EQ(mdp.summary().fallback_actions, 0);
  const Description d = describeRoute(map, mdp, DirectionsModel::turnByTurnBaseline(), DescribeMode::kSample, 1);
  EXPECT_TRUE(followStrictly(map, route, d.instructions).reached) << d.text();
  // Of two kinds (a footway beside a lane) they are two ways: a stranger keeps to its own kind.
  const WalkingMap mixed = islandSplit(StreetCategory::kResidential);
  EXPECT_FALSE(twinWays(mixed, 1, 1, 2));
}

}  // namespace
}  // namespace hnav::directions
