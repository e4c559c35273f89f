// "Follow the path" (RecipientOptions::follow_path): where a park footway bends at a junction more than a stranger's
// straight default allows, but bends clearly least of the ways there, one instruction takes the stranger through —
// in the MDP's valid actions, the shared-rule follower and the strict follower alike. Without the rule the MDP
// has no instruction across such a junction and every bend costs a sentence.

#include <cmath>

#include <gtest/gtest.h>

#include "hnav/directions/describe.hpp"
#include "hnav/directions/follower.hpp"
#include "hnav/directions/instruction_mdp.hpp"
#include "hnav/directions/strict_follower.hpp"
#include "junction_maps.hpp"

namespace hnav::directions {
namespace {

using test::towards;

// A footway arriving eastwards at junction A (node 1, the origin); the route's footway leaves it bending
// `path_deg` to the left (node 2, 100 m on), another way bends `other_deg` (node 3). Category of the way on:
// `on_category`.
WalkingMap bend(double path_deg, double other_deg, StreetCategory on_category = StreetCategory::kFootway) {
  std::vector<Eigen::Vector2d> nodes = {{-100.0, 0.0}, {0.0, 0.0}, towards(path_deg, 100.0), towards(other_deg, 100.0)};
  std::vector<StreetEdge> edges = {test::edge(0, 1, -1), test::edge(1, 2, -1), test::edge(1, 3, -1)};
  for (StreetEdge& e : edges) e.category = StreetCategory::kFootway;
  edges[1].category = on_category;
  return WalkingMap::fromParts(nodes, edges, {}, {});
}

Route bendRoute(const WalkingMap& map, double path_deg) {
  return planRoute(map, Eigen::Vector2d(-80.0, 0.0), towards(path_deg, 80.0));
}

// Whether the MDP has an instruction from the start straight to the goal, across A.
bool oneInstructionAcross(const InstructionMdp& mdp) {
  const auto [begin, end] = mdp.actionsFrom(0);
  for (int a = begin; a < end; ++a) {
    if (mdp.actions()[a].instruction.to == 2) return true;
  }
  return false;
}

// "Start heading east, follow the path to the destination."
std::vector<Instruction> followThePath() {
  Instruction in;
  in.from = 0, in.to = 2, in.abstraction = Abstraction::kChunked, in.anchor = Anchor::kGoal;
  in.turn_frame = TurnFrame::kNone;
  in.start_frame = StartFrame::kCardinal, in.start_cardinal = 2;  // east
  in.follow_path = true;
  return {in};
}

TEST(FollowPath, ThePathBendingLeastLeadsOn) {
  const WalkingMap map = bend(45.0, -100.0);
  EXPECT_EQ(straightContinuation(map, 1, 0), -1);  // 45°: not straight enough for the default
  EXPECT_EQ(pathContinuation(map, 1, 0), 1);
  RecipientOptions off;
  off.follow_path = false;
  EXPECT_EQ(pathContinuation(map, 1, 0, 15.0, off), -1);
  // Another way nearly as straight (60° against 45°), a bend beyond path_max_bend_deg, or a road on: no path.
  EXPECT_EQ(pathContinuation(bend(45.0, -60.0), 1, 0), -1);
  EXPECT_EQ(pathContinuation(bend(70.0, -150.0), 1, 0), -1);
  EXPECT_EQ(pathContinuation(bend(45.0, -100.0, StreetCategory::kResidential), 1, 0), -1);
}

TEST(FollowPath, OneInstructionAcrossTheBendThatEveryFollowerWalks) {
  const WalkingMap map = bend(45.0, -100.0);
  const Route route = bendRoute(map, 45.0);
  ASSERT_EQ(route.points.size(), 3u);  // start, A, goal
  const InstructionMdp mdp = InstructionMdp::build(map, route);
  // Without the rule the bend at A needs an instruction of its own, and this is false.
  ASSERT_TRUE(oneInstructionAcross(mdp));
  const auto [begin, end] = mdp.actionsFrom(0);
  for (int a = begin; a < end; ++a) {
    const Instruction& in = mdp.actions()[a].instruction;
    if (in.to != 2) continue;
    EXPECT_TRUE(in.follow_path);
    const std::vector<Instruction> one = {in};
    EXPECT_TRUE(followStrictly(map, route, one).reached);
    EXPECT_TRUE(followDescription(map, route, one).ok);
  }
  InstructionMdpOptions off;
  off.recipient.follow_path = false;
  EXPECT_FALSE(oneInstructionAcross(InstructionMdp::build(map, route, off)));
  // Where another way is nearly as straight, the stranger must be told which: no instruction across.
  const WalkingMap fork = bend(45.0, -60.0);
  EXPECT_FALSE(oneInstructionAcross(InstructionMdp::build(fork, bendRoute(fork, 45.0))));

  // The text says it, and a model that likes naming the way chooses it.
  DirectionsModel model = DirectionsModel::landmarkTeacher();
  model.weights[feature::kStreetCategoryRefs] = 5.0;
  const Description d = describeRoute(map, mdp, model, DescribeMode::kSample, 1);
  ASSERT_EQ(d.instructions.size(), 1u) << d.text();
  EXPECT_NE(d.text().find("path"), std::string::npos) << d.text();
  EXPECT_TRUE(followStrictly(map, route, d.instructions).reached) << d.text();
}

TEST(FollowPath, StrictFollowerKeepsToThePathOnlyWhenTold) {
  const WalkingMap map = bend(45.0, -100.0);
  const Route route = bendRoute(map, 45.0);
  const std::vector<Instruction> told = followThePath();
  const StrictFollowResult ok = followStrictly(map, route, told);
  EXPECT_TRUE(ok.reached) << ok.reason;
  RecipientOptions off;
  off.follow_path = false;
  EXPECT_FALSE(followStrictly(map, route, told, off).reached);
  std::vector<Instruction> untold = told;
  untold[0].follow_path = false;
  EXPECT_EQ(followStrictly(map, route, untold).reason, "no natural way on at a junction and no instruction");
  const WalkingMap fork = bend(45.0, -60.0);
  EXPECT_EQ(followStrictly(fork, bendRoute(fork, 45.0), told).reason, "the path does not lead on plainly at a junction");
  const WalkingMap road = bend(45.0, -100.0, StreetCategory::kResidential);
  EXPECT_FALSE(followStrictly(road, bendRoute(road, 45.0), told).reached);
}

TEST(FollowPath, OptionsAreValidated) {
  RecipientOptions o;
  EXPECT_TRUE(o.isValid(nullptr));
  o.path_max_bend_deg = 0.0;
  EXPECT_FALSE(o.isValid(nullptr));
  o.path_max_bend_deg = 60.0, o.path_margin_deg = -1.0;
  EXPECT_FALSE(o.isValid(nullptr));
  o.path_margin_deg = std::nan("");
  EXPECT_FALSE(o.isValid(nullptr));
}

}  // namespace
}  // namespace hnav::directions
