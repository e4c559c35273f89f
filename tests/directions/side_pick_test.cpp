// Decision points where the turn class alone does not pick the route's branch, on small hand-built maps that
// reproduce the follower's failures on the tuning routes: two turnings of one street on the same side ("take the
// sharpest turning to the right") and a fork whose branches leave within a few degrees of each other but part a
// few metres on ("keep left"). The MDP must offer an instruction the strict follower executes, with no fallback.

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

using test::edge;

// Arriving northwards at (0, 0) on Main Street: Main Street goes on north, Jengerstraße leaves twice on the right,
// 72° (node 3) and 100° (node 4) off the way ahead.
WalkingMap twoTurningsRight() {
  std::vector<Eigen::Vector2d> nodes = {{0.0, -150.0}, {0.0, 0.0}, {0.0, 150.0}, towards(90.0 - 72.0, 150.0),
                                        towards(90.0 - 100.0, 150.0)};
  std::vector<Street> streets(2);
  streets[0].name = "Main Street";
  streets[1].name = "Jengerstraße";
  std::vector<StreetEdge> edges = {edge(0, 1, 0), edge(1, 2, 0), edge(1, 3, 1), edge(1, 4, 1)};
  return WalkingMap::fromParts(nodes, edges, streets, {});
}

// Arriving northwards at (0, 0) on an unnamed lane: two unnamed lanes leave 4° left and 4° right of straight on;
// the left one bends 20 m on to 40° left, the right one runs straight.
WalkingMap narrowFork() {
  const Eigen::Vector2d bend = towards(94.0, 20.0);
  std::vector<Eigen::Vector2d> nodes = {{0.0, -150.0}, {0.0, 0.0}, bend + towards(130.0, 80.0), towards(86.0, 100.0)};
  std::vector<StreetEdge> edges = {edge(0, 1, -1), edge(1, 2, -1, {nodes[1], bend, nodes[2]}), edge(1, 3, -1)};
  return WalkingMap::fromParts(nodes, edges, {}, {});
}

// The instruction of `mdp` that ends at decision point `to` with a side pick or a fork turn, or nullptr.
const Instruction* pickingInstruction(const InstructionMdp& mdp, int to) {
  for (const MdpAction& a : mdp.actions()) {
    const Instruction& in = a.instruction;
    if (in.to == to && (in.side_pick != 0 || in.turn == TurnDirection::kSlightLeft)) return &in;
  }
  return nullptr;
}

TEST(SidePick, SharpestAndGentlestTurningOfOneStreet) {
  const WalkingMap map = twoTurningsRight();
  for (const double turning : {100.0, 72.0}) {
    const Route route = planRoute(map, Eigen::Vector2d(0.0, -100.0), towards(90.0 - turning, 100.0));
    ASSERT_EQ(route.points.size(), 3u);
    const InstructionMdp mdp = InstructionMdp::build(map, route);
    EXPECT_EQ(mdp.summary().fallback_actions, 0) << turning;
    const Instruction* pick = pickingInstruction(mdp, 1);
    ASSERT_NE(pick, nullptr) << turning;
    EXPECT_EQ(pick->side_pick, turning > 90.0 ? 1 : -1);
    // The stranger executes it, and the opposite pick (or none) takes it wrong or leaves it lost.
    Instruction told = *pick;
    told.start_frame = StartFrame::kCardinal, told.start_cardinal = 0;
    EXPECT_TRUE(followStrictly(map, route, std::vector<Instruction>{told, toGoal(1)}).reached) << turning;
    Instruction opposite = told;
    opposite.side_pick = -told.side_pick;
    EXPECT_FALSE(followStrictly(map, route, std::vector<Instruction>{opposite, toGoal(1)}).reached);
    Instruction plain = told;
    plain.side_pick = 0, plain.turn = TurnDirection::kRight, plain.name_out = true, plain.out_street = 1;
    const StrictFollowResult lost = followStrictly(map, route, std::vector<Instruction>{plain, toGoal(1)});
    EXPECT_EQ(lost.reason, "several streets in the direction told");
    // Every description of the baseline reaches the goal and says which turning.
    const Description d = describeRoute(map, mdp, DirectionsModel::turnByTurnBaseline(), DescribeMode::kSample, 1);
    EXPECT_TRUE(followStrictly(map, route, d.instructions).reached) << d.text();
    EXPECT_NE(d.text().find(turning > 90.0 ? "sharpest" : "gentlest"), std::string::npos) << d.text();
  }
}

TEST(SidePick, TurningsTooCloseToTellApartAreNotPicked) {
  // 6° apart where they leave and the same 6° 50 m on: below the 10° a stranger can tell.
  std::vector<Eigen::Vector2d> nodes = {{0.0, -150.0}, {0.0, 0.0}, towards(90.0 - 94.0, 150.0),
                                        towards(90.0 - 100.0, 150.0)};
  const WalkingMap map = WalkingMap::fromParts(nodes, {edge(0, 1, -1), edge(1, 2, -1), edge(1, 3, -1)}, {}, {});
  const Route route = planRoute(map, Eigen::Vector2d(0.0, -100.0), towards(-10.0, 100.0));
  const InstructionMdp mdp = InstructionMdp::build(map, route);
  EXPECT_EQ(pickingInstruction(mdp, 1), nullptr);
  Instruction told;
  told.to = 1, told.turn_frame = TurnFrame::kEgocentric, told.turn = TurnDirection::kRight, told.side_pick = 1;
  told.start_frame = StartFrame::kCardinal, told.start_cardinal = 0;
  EXPECT_FALSE(followStrictly(map, route, std::vector<Instruction>{told, toGoal(1)}).reached);
}

TEST(SidePick, ForkOrderedByHowTheBranchesRunOn) {
  const WalkingMap map = narrowFork();
  const Route route = planRoute(map, Eigen::Vector2d(0.0, -100.0), towards(94.0, 20.0) + towards(130.0, 40.0));
  ASSERT_EQ(route.points.size(), 3u);
  const InstructionMdp mdp = InstructionMdp::build(map, route);
  EXPECT_EQ(mdp.summary().fallback_actions, 0);
  const Instruction* keep = pickingInstruction(mdp, 1);
  ASSERT_NE(keep, nullptr);
  EXPECT_EQ(keep->turn, TurnDirection::kSlightLeft);
  Instruction told = *keep;
  told.start_frame = StartFrame::kCardinal, told.start_cardinal = 0;
  EXPECT_TRUE(followStrictly(map, route, std::vector<Instruction>{told, toGoal(1)}).reached);
  // Judged 15 m out only (8° apart) the fork is too narrow for "keep left": the follower is lost with it, and the
  // MDP counts the ways instead ("the first way from the left", 8° is clear of the 5° a count needs).
  RecipientOptions near_only;
  near_only.fork_view_m = 15.0;
  InstructionMdpOptions o;
  o.recipient = near_only;
  const InstructionMdp near_mdp = InstructionMdp::build(map, route, o);
  EXPECT_EQ(near_mdp.summary().fallback_actions, 0);
  EXPECT_EQ(pickingInstruction(near_mdp, 1), nullptr);
  EXPECT_FALSE(followStrictly(map, route, std::vector<Instruction>{told, toGoal(1)}, near_only).reached);
  bool counted = false;
  for (const MdpAction& a : near_mdp.actions()) {
    if (a.instruction.to != 1 || a.instruction.ordinal == 0) continue;
    counted = true;
    EXPECT_EQ(a.instruction.ordinal, 1);
    Instruction count = a.instruction;
    count.start_frame = StartFrame::kCardinal, count.start_cardinal = 0;
    EXPECT_TRUE(followStrictly(map, route, std::vector<Instruction>{count, toGoal(1)}, near_only).reached);
  }
  EXPECT_TRUE(counted);
}

}  // namespace
}  // namespace hnav::directions
