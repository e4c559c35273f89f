// A lone straight-on said with the turn after it (issue 16, session 16): "Go straight on at the next junction. At
// the next corner, turn right." is one sentence, "…, then at the next corner, turn right."; the paragraphs stay one
// per instruction, and no fold says two distances or folds the start.

#include <gtest/gtest.h>

#include <cctype>
#include <string>
#include <vector>

#include "hnav/directions/describe.hpp"
#include "hnav/directions/strict_follower.hpp"
#include "junction_maps.hpp"

namespace hnav::directions {
namespace {

using test::atNextJunction;

// Main Street with four side streets (junction_maps.hpp).
WalkingMap foldStreets() { return test::mainStreetWithSideStreets(); }

// East along First Street, left into Main Street, straight on at y = 100, right at y = 200, to the goal.
std::vector<Instruction> foldRoute() {
  std::vector<Instruction> ins = {atNextJunction(0, TurnDirection::kLeft), atNextJunction(1, TurnDirection::kStraight),
                                  atNextJunction(2, TurnDirection::kRight), test::toGoal(3)};
  ins[0].start_frame = StartFrame::kCardinal;
  ins[0].start_cardinal = 2;  // east
  return ins;
}

TEST(StraightFold, ALoneStraightOnIsSaidWithTheTurnAfterIt) {
  const WalkingMap map = foldStreets();
  const Route route = planRoute(map, Eigen::Vector2d(-100.0, 0.0), Eigen::Vector2d(100.0, 200.0));
  ASSERT_EQ(route.points.size(), 5u);
  int folded = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    Description d;
    d.instructions = foldRoute();
    renderDescription(map, route, d, seed);
    ASSERT_EQ(d.sentences.size(), d.instructions.size());  // one paragraph per instruction still
    EXPECT_EQ(d.sentences[0].back(), '.') << d.sentences[0];  // the start is never folded
    const std::string& straight = d.sentences[1];
    if (straight.size() < 6 || straight.substr(straight.size() - 6) != ", then") {
      EXPECT_EQ(straight.back(), '.') << straight;
      continue;
    }
    ++folded;
    const std::string& turn = d.sentences[2];
    EXPECT_TRUE(std::islower(static_cast<unsigned char>(turn[0]))) << d.text();
    EXPECT_EQ(turn.back(), '.') << turn;
    EXPECT_NE(turn.find("right"), std::string::npos) << turn;
    EXPECT_EQ(d.text().find("then then"), std::string::npos) << d.text();
  }
  EXPECT_GE(folded, 10) << "a lone straight-on is folded for most template draws";
  EXPECT_TRUE(followStrictly(map, route, foldRoute()).reached);  // the instructions are those walked
}

TEST(StraightFold, TwoDistancesOrARunOfStraightOnsAreNotFolded) {
  const WalkingMap map = foldStreets();
  const Route route = planRoute(map, Eigen::Vector2d(-100.0, 0.0), Eigen::Vector2d(100.0, 200.0));
  ASSERT_EQ(route.points.size(), 5u);
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    Description d;
    d.instructions = foldRoute();
    for (const int k : {1, 2}) d.instructions[k].anchor = Anchor::kMetric, d.instructions[k].metric_m = 100.0;
    renderDescription(map, route, d, seed);
    EXPECT_EQ(d.sentences[1].back(), '.') << d.text();
  }
  // Straight on from the start: no turn before it, so not a lone straight-on between turns.
  const Route north = planRoute(map, Eigen::Vector2d(0.0, -50.0), Eigen::Vector2d(100.0, 200.0));
  ASSERT_EQ(north.points.size(), 5u);
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    Description d;
    d.instructions = {atNextJunction(0, TurnDirection::kStraight), atNextJunction(1, TurnDirection::kStraight),
                      atNextJunction(2, TurnDirection::kRight), test::toGoal(3)};
    d.instructions[0].start_frame = StartFrame::kCardinal;
    d.instructions[0].start_cardinal = 0;
    renderDescription(map, north, d, seed);
    EXPECT_EQ(d.sentences[1].back(), '.') << d.text();
  }
}

}  // namespace
}  // namespace hnav::directions
