// Landmarks at the turns (issue 16: "landmark style names a landmark wherever a person would"): a jog whose second
// turn is told at a landmark keeps it (mergeJogs does not fold it into the double turn, which has no anchor
// there), and landmarkUse counts the turns where a landmark is on offer and named.

#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "hnav/directions/describe.hpp"
#include "hnav/directions/follower_report.hpp"
#include "hnav/directions/instruction_mdp.hpp"
#include "hnav/directions/strict_follower.hpp"
#include "junction_maps.hpp"

namespace hnav::directions {
namespace {

// Main Street runs east to junction A (the origin); Cross Street south from A to junction B 10 m on, where Lane
// runs east–west; the Corner Bar stands on the south-west corner of A, 5 m from B. The route: east on Main
// Street, right at A, left at B into Lane.
WalkingMap jogWithBar() {
  std::vector<Landmark> landmarks(1);
  landmarks[0].name = "Corner Bar";
  landmarks[0].category = "amenity=bar";
  landmarks[0].position = Eigen::Vector2d(-5.0, -8.0);
  landmarks[0].saliency = 0.6;
  landmarks[0].visibility_m = 40.0 + 160.0 * 0.6;
  return test::jogMap(10.0, std::move(landmarks));
}

struct BarJog {
  WalkingMap map = jogWithBar();
  Route route = planRoute(map, Eigen::Vector2d(-100.0, 0.0), Eigen::Vector2d(100.0, -10.0));
  InstructionMdp mdp = InstructionMdp::build(map, route);
  int right = -1, left_at_bar = -1, goal = -1;
  BarJog() {
    right = test::findAction(mdp, 0, [](const Instruction& in) {
      return in.to == 1 && in.anchor == Anchor::kNext && in.turn == TurnDirection::kRight && !in.isDoubleTurn() &&
             in.start_frame == StartFrame::kCardinal && !in.name_along && !in.name_out && in.passing_landmark < 0;
    });
    left_at_bar = test::findAction(mdp, 1, [](const Instruction& in) {
      return in.to == 2 && in.anchor == Anchor::kLandmark && in.anchor_landmark == 0 && in.turn == TurnDirection::kLeft &&
             !in.isDoubleTurn() && in.turn_frame == TurnFrame::kEgocentric && !in.name_out && !in.name_along &&
             in.side_pick == 0 && in.ordinal == 0 && in.passing_landmark < 0 && in.heading_landmark < 0;
    });
    goal = test::findAction(mdp, 2, [](const Instruction& in) { return in.to == 3 && in.anchor == Anchor::kGoal; });
  }
};

TEST(LandmarkUse, AJogsSecondTurnAtALandmarkKeepsTheLandmark) {
  const BarJog j;
  ASSERT_EQ(j.route.points.size(), 4u);
  ASSERT_GE(j.right, 0);
  ASSERT_GE(j.left_at_bar, 0) << "the MDP offers 'at the Corner Bar, turn left'";
  ASSERT_GE(j.goal, 0);
  // The MDP has the double turn over both turns, but it cannot say the bar: the two sentences stay.
  const std::vector<int> kept = mergeJogs(j.mdp, {j.right, j.left_at_bar, j.goal});
  ASSERT_EQ(kept.size(), 3u) << "merged into " << j.mdp.actions()[kept[0]].instruction.toJson().dump();
  EXPECT_EQ(kept[1], j.left_at_bar);
  std::vector<Instruction> told;
  for (const int a : kept) told.push_back(j.mdp.actions()[a].instruction);
  EXPECT_TRUE(followStrictly(j.map, j.route, told).reached);
}

TEST(LandmarkUse, CountsTheTurnsWhereALandmarkIsOfferedAndNamed) {
  const BarJog j;
  ASSERT_GE(j.right, 0);
  ASSERT_GE(j.left_at_bar, 0);
  ASSERT_GE(j.goal, 0);
  auto instructions = [&](std::initializer_list<int> actions) {
    std::vector<Instruction> out;
    for (const int a : actions) out.push_back(j.mdp.actions()[a].instruction);
    return out;
  };
  const LandmarkUse with_bar = landmarkUse(j.map, j.mdp, instructions({j.right, j.left_at_bar, j.goal}));
  EXPECT_EQ(with_bar.turns, 2);  // A and B; start and goal are not turns
  EXPECT_GE(with_bar.cued, 1);
  EXPECT_GE(with_bar.offered, 1);
  EXPECT_EQ(with_bar.named, 1);
  EXPECT_EQ(with_bar.named_offered, 1);
  const int next_left = test::findAction(j.mdp, 1, [](const Instruction& in) {
    return in.to == 2 && in.anchor == Anchor::kNext && in.turn == TurnDirection::kLeft && !in.isDoubleTurn();
  });
  ASSERT_GE(next_left, 0);
  const LandmarkUse without = landmarkUse(j.map, j.mdp, instructions({j.right, next_left, j.goal}));
  EXPECT_EQ(without.offered, with_bar.offered);
  EXPECT_EQ(without.named, 0);
  EXPECT_LT(without.namedPercent(), with_bar.namedPercent());
}

}  // namespace
}  // namespace hnav::directions
