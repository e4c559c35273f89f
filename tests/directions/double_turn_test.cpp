// Double turns (RecipientOptions::double_turn_max_m, Instruction::then_turn): where the route turns right at one
// junction and left at the very next, a few metres on, one sentence tells both ("turn right and then immediately
// left") — in the MDP's valid actions, the shared-rule follower and the strict follower alike. Without the rule
// (double_turn_max_m = 0) every jog costs two sentences: no instruction spans both turns.

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "hnav/directions/describe.hpp"
#include "hnav/directions/follower.hpp"
#include "hnav/directions/instruction_mdp.hpp"
#include "hnav/directions/strict_follower.hpp"
#include "junction_maps.hpp"

namespace hnav::directions {
namespace {

// Main Street runs east to junction A (the origin); Cross Street runs north–south through A and on to junction B,
// `gap_m` south of A, where Lane runs east–west. The route: east on Main Street, right at A, left at B into Lane.
WalkingMap jog(double gap_m) { return test::jogMap(gap_m); }

Route jogRoute(const WalkingMap& map, double gap_m) {
  return planRoute(map, Eigen::Vector2d(-100.0, 0.0), Eigen::Vector2d(100.0, -gap_m));
}

// "Head east; at the next junction turn right and then immediately left." and the goal.
std::vector<Instruction> toldJog(TurnDirection second = TurnDirection::kLeft) {
  Instruction in;
  in.from = 0, in.to = 2;
  in.anchor = Anchor::kNext;
  in.turn_frame = TurnFrame::kEgocentric;
  in.turn = TurnDirection::kRight;
  in.then_turn = second;
  in.start_frame = StartFrame::kCardinal, in.start_cardinal = 2;  // east
  return {in, test::toGoal(2)};
}

// The MDP's instructions from the start that end at B, the second turn.
std::vector<Instruction> spanningBoth(const InstructionMdp& mdp) {
  std::vector<Instruction> out;
  const auto [begin, end] = mdp.actionsFrom(0);
  for (int a = begin; a < end; ++a) {
    if (mdp.actions()[a].instruction.to == 2) out.push_back(mdp.actions()[a].instruction);
  }
  return out;
}

TEST(DoubleTurn, OneInstructionSpansTwoTurnsTenMetresApart) {
  const WalkingMap map = jog(10.0);
  const Route route = jogRoute(map, 10.0);
  ASSERT_EQ(route.points.size(), 4u);  // start, A, B, goal
  const InstructionMdp mdp = InstructionMdp::build(map, route);
  // Without the rule the two turns need an instruction each, and this is empty.
  const std::vector<Instruction> both = spanningBoth(mdp);
  ASSERT_FALSE(both.empty());
  for (const Instruction& in : both) {
    EXPECT_EQ(in.turn, TurnDirection::kRight);
    EXPECT_EQ(in.then_turn, TurnDirection::kLeft);
    EXPECT_EQ(in.anchorPoint(), 1);
    const std::vector<Instruction> told = {in, test::toGoal(2)};
    const StrictFollowResult strict = followStrictly(map, route, told);
    EXPECT_TRUE(strict.reached) << strict.reason << " " << in.toJson().dump();
    EXPECT_TRUE(followDescription(map, route, told).ok) << in.toJson().dump();
  }
  // Off, or the second junction farther than double_turn_max_m: not offered.
  InstructionMdpOptions off;
  off.recipient.double_turn_max_m = 0.0;
  EXPECT_TRUE(spanningBoth(InstructionMdp::build(map, route, off)).empty());
  const WalkingMap far = jog(30.0);
  EXPECT_TRUE(spanningBoth(InstructionMdp::build(far, jogRoute(far, 30.0))).empty());

  // A model that likes few instructions says it in one sentence, and the text tells both turns.
  DirectionsModel model = DirectionsModel::landmarkTeacher();
  model.weights[feature::kInstructions] = -20.0;
  const Description d = describeRoute(map, mdp, model, DescribeMode::kMostLikely, 1);
  ASSERT_EQ(d.instructions.size(), 2u) << d.text();
  ASSERT_TRUE(d.instructions[0].isDoubleTurn()) << d.text();
  const std::string& first = d.sentences[0];
  EXPECT_NE(first.find("right"), std::string::npos) << first;
  EXPECT_NE(first.find("left"), std::string::npos) << first;
  EXPECT_LT(first.find("right"), first.find("left")) << first;
  EXPECT_TRUE(followStrictly(map, route, d.instructions).reached) << d.text();
}

TEST(DoubleTurn, StrictFollowerTakesTheSecondTurnAtTheVeryNextJunction) {
  const WalkingMap map = jog(10.0);
  const Route route = jogRoute(map, 10.0);
  const StrictFollowResult ok = followStrictly(map, route, toldJog());
  EXPECT_TRUE(ok.reached) << ok.reason;
  // The wrong second turn leaves the route at B; with the rule off the stranger does not take double turns.
  const StrictFollowResult wrong = followStrictly(map, route, toldJog(TurnDirection::kRight));
  EXPECT_FALSE(wrong.reached);
  EXPECT_EQ(wrong.left_route_at, 4);
  RecipientOptions off;
  off.double_turn_max_m = 0.0;
  EXPECT_FALSE(followStrictly(map, route, toldJog(), off).reached);
  EXPECT_TRUE(followDescription(map, route, toldJog()).ok);
  EXPECT_FALSE(followDescription(map, route, toldJog(), off).ok);  // both followers: off means off
  // 30 m on is not "immediately": the stranger gives up rather than turn at a junction farther off.
  const WalkingMap far = jog(30.0);
  const StrictFollowResult late = followStrictly(far, jogRoute(far, 30.0), toldJog());
  EXPECT_EQ(late.reason, "no junction close after the first turn");
  RecipientOptions wide;
  wide.double_turn_max_m = 40.0;
  EXPECT_TRUE(followStrictly(far, jogRoute(far, 30.0), toldJog(), wide).reached);
}

// At B a second street, Mill Road, leaves to the left 15° from Lane: "left" alone picks neither, so the second turn
// must name Lane — and is still one sentence ("… turn right and then immediately left into Lane").
TEST(DoubleTurn, ASecondTurnThatNeedsTheStreetNameIsNamed) {
  WalkingMap plain = jog(10.0);
  std::vector<Eigen::Vector2d> nodes = plain.nodes();
  std::vector<StreetEdge> edges = plain.edges();
  std::vector<Street> streets = plain.streets();
  nodes.push_back({150.0, -10.0 - 40.0});
  edges.push_back(test::edge(4, 8, 3));
  streets.push_back({"Mill Road", 150.0, StreetCategory::kResidential, 0.5});
  const WalkingMap map = WalkingMap::fromParts(nodes, edges, streets, {});
  const Route route = jogRoute(map, 10.0);
  ASSERT_EQ(route.points.size(), 4u);
  const std::vector<Instruction> both = spanningBoth(InstructionMdp::build(map, route));
  ASSERT_FALSE(both.empty());  // the second turn is offered by its street's name, its direction alone picks none
  for (const Instruction& in : both) {
    EXPECT_EQ(in.then_turn, TurnDirection::kLeft);
    ASSERT_TRUE(in.name_out) << in.toJson().dump();
    EXPECT_EQ(map.streets()[in.out_street].name, "Lane");
    const std::vector<Instruction> told = {in, test::toGoal(2)};
    const StrictFollowResult strict = followStrictly(map, route, told);
    EXPECT_TRUE(strict.reached) << strict.reason << " " << in.toJson().dump();
    EXPECT_TRUE(followDescription(map, route, told).ok) << in.toJson().dump();
  }
  // Without the name the stranger cannot tell Lane from Mill Road.
  std::vector<Instruction> unnamed = toldJog();
  EXPECT_FALSE(followStrictly(map, route, unnamed).reached);
}

// The two turns sampled as two sentences, the second found by its cross street or a category rather than as "the
// next junction" ("Turn right at the next junction. At Lane, turn left."): still the MDP's double turn, one sentence,
// and the one naming Lane where the second sentence named it.
TEST(DoubleTurn, ASecondTurnByAnyAnchorIsMergedIntoTheDoubleTurn) {
  const WalkingMap map = jog(10.0);
  const Route route = jogRoute(map, 10.0);
  const InstructionMdp mdp = InstructionMdp::build(map, route);
  const int right = test::findAction(mdp, 0, [](const Instruction& in) {
    return in.to == 1 && in.anchor == Anchor::kNext && in.turn == TurnDirection::kRight && !in.isDoubleTurn() &&
           in.start_frame == StartFrame::kCardinal && !in.name_along && !in.name_out && in.passing_landmark < 0;
  });
  const int goal = test::findAction(mdp, 2, [](const Instruction& in) { return in.to == 3 && in.anchor == Anchor::kGoal; });
  ASSERT_GE(right, 0);
  ASSERT_GE(goal, 0);
  int merged_pairs = 0;
  for (const bool named : {false, true}) {
    const int left = test::findAction(mdp, 1, [&](const Instruction& in) {
      return in.to == 2 && in.anchor != Anchor::kNext && in.turn == TurnDirection::kLeft && !in.isDoubleTurn() &&
             in.turn_frame == TurnFrame::kEgocentric && in.name_out == named && !in.name_along && in.side_pick == 0 &&
             in.ordinal == 0 && in.passing_landmark < 0 && in.heading_landmark < 0;
    });
    ASSERT_GE(left, 0) << named;
    const std::vector<int> merged = mergeJogs(mdp, {right, left, goal});
    ASSERT_EQ(merged.size(), 2u) << mdp.actions()[left].instruction.toJson().dump();
    const Instruction& both = mdp.actions()[merged[0]].instruction;
    EXPECT_TRUE(both.isDoubleTurn());
    EXPECT_EQ(both.then_turn, TurnDirection::kLeft);
    EXPECT_EQ(both.name_out, named);
    EXPECT_TRUE(followStrictly(map, route, std::vector<Instruction>{both, mdp.actions()[goal].instruction}).reached);
    ++merged_pairs;
  }
  EXPECT_EQ(merged_pairs, 2);
}

TEST(DoubleTurn, OptionIsValidated) {
  RecipientOptions o;
  EXPECT_TRUE(o.isValid(nullptr));
  EXPECT_DOUBLE_EQ(o.double_turn_max_m, 20.0);
  o.double_turn_max_m = -1.0;
  EXPECT_FALSE(o.isValid(nullptr));
  o.double_turn_max_m = std::nan("");
  EXPECT_FALSE(o.isValid(nullptr));
  o.double_turn_max_m = 0.0;
  EXPECT_TRUE(o.isValid(nullptr));
}

}  // namespace
}  // namespace hnav::directions
