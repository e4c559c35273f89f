// Two turns a few metres apart that the MDP's double turn cannot say (issue 16, session 17, second pass: on park
// paths 37–44 % of instructions cover under 20 m) read as one sentence: "Turn right at the next junction, then at
// Lane, turn left." (foldShortTurns, render_fold.hpp). The instructions stay as they were.

#include <gtest/gtest.h>

#include <cctype>
#include <string>
#include <utility>
#include <vector>

#include "hnav/directions/annotate.hpp"
#include "hnav/directions/describe.hpp"
#include "hnav/directions/instruction_mdp.hpp"
#include "hnav/directions/strict_follower.hpp"
#include "hnav/directions/text_rules.hpp"
#include "junction_maps.hpp"

namespace hnav::directions {
namespace {

// North Street comes down from (−50, 100) to Main Street at C (−50, 0); Main Street runs east to A (the origin),
// where Cross Street runs north–south on to B, `gap_m` south of A, where Lane runs east–west. The route: south on
// North Street, left at C, right at A, left at B into Lane, to the goal 100 m east (with `side_street_on_lane`,
// straight on past South Street at E, 50 m east of B).
WalkingMap shortTurnFoldMap(double gap_m, bool side_street_on_lane = false) {
  std::vector<Eigen::Vector2d> nodes = {{-150.0, 0.0}, {0.0, 0.0},  {150.0, 0.0},   {0.0, 100.0},   {0.0, -gap_m},
                                        {0.0, -gap_m - 150.0}, {150.0, -gap_m}, {-150.0, -gap_m}, {-50.0, 0.0},
                                        {-50.0, 100.0}};
  std::vector<StreetEdge> edges = {test::edge(0, 8, 0), test::edge(8, 1, 0), test::edge(1, 2, 0),
                                   test::edge(1, 3, 1), test::edge(1, 4, 1), test::edge(4, 5, 1),
                                   test::edge(4, 6, 2), test::edge(4, 7, 2), test::edge(8, 9, 3)};
  std::vector<Street> streets = {{"Main Street", 300.0, StreetCategory::kResidential, 0.5},
                                 {"Cross Street", 250.0, StreetCategory::kResidential, 0.5},
                                 {"Lane", 300.0, StreetCategory::kResidential, 0.5},
                                 {"North Street", 100.0, StreetCategory::kResidential, 0.5}};
  if (side_street_on_lane) {  // South Street leaves Lane at E (50, −gap_m), southwards
    nodes.insert(nodes.end(), {{50.0, -gap_m}, {50.0, -gap_m - 100.0}});
    edges[6] = test::edge(4, 10, 2);
    edges.insert(edges.end(), {test::edge(10, 6, 2), test::edge(10, 11, 4)});
    streets.push_back({"South Street", 100.0, StreetCategory::kResidential, 0.5});
  }
  return WalkingMap::fromParts(nodes, edges, streets, {});
}

// "Head south. Turn left at the next junction." / "<right at A>" / "At Lane, turn left." / the goal.
std::vector<Instruction> shortTurnFoldWalk() {
  std::vector<Instruction> ins = {test::atNextJunction(0, TurnDirection::kLeft),
                                  test::atNextJunction(1, TurnDirection::kRight),
                                  test::atNextJunction(2, TurnDirection::kLeft), test::toGoal(3)};
  ins[0].start_frame = StartFrame::kCardinal;
  ins[0].start_cardinal = 4;  // south
  ins[2].anchor = Anchor::kCrossStreet;
  ins[2].anchor_street = 2;  // Lane
  return ins;
}

TEST(ShortTurnFold, TwoTurnsAFewMetresApartReadAsOneSentence) {
  const WalkingMap map = shortTurnFoldMap(10.0);
  const Route route = planRoute(map, Eigen::Vector2d(-50.0, 80.0), Eigen::Vector2d(100.0, -10.0));
  ASSERT_EQ(route.points.size(), 5u);  // start, C, A, B, goal
  const std::vector<Instruction> ins = shortTurnFoldWalk();
  ASSERT_TRUE(followStrictly(map, route, ins).reached);
  const InstructionMdp mdp = InstructionMdp::build(map, route);
  int folded = 0, read_back = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    Description d;
    d.instructions = ins;
    renderDescription(map, route, d, seed);
    ASSERT_EQ(d.sentences.size(), 4u);
    EXPECT_EQ(d.instructions.size(), 4u);  // the steps stay: the follower walks the same instructions
    const bool joined = d.sentences[1].ends_with(", then") && std::islower(static_cast<unsigned char>(d.sentences[2][0]));
    folded += joined;
    if (joined) {
      EXPECT_NE(d.sentences[2].find("Lane"), std::string::npos) << d.text();  // its words kept
    }
    // Read back as the same turns at the same junctions (a double turn for the two is the same walk).
    const Grounding g = groundText(map, mdp, d.text());
    std::vector<std::pair<int, TurnDirection>> turns;
    for (const int a : g.actions) {
      const Instruction& got = mdp.actions()[a].instruction;
      if (got.turn != TurnDirection::kStraight) turns.emplace_back(got.anchorPoint(), got.turn);
      if (got.isDoubleTurn()) turns.emplace_back(got.to, got.then_turn);
    }
    const std::vector<std::pair<int, TurnDirection>> told = {
        {1, TurnDirection::kLeft}, {2, TurnDirection::kRight}, {3, TurnDirection::kLeft}};
    const bool same = turns == told;
    read_back += same;
  }
  // Every draw whose sentences can join (one sentence each, no second "then") is joined; most can.
  EXPECT_GE(folded, 15);
  EXPECT_EQ(read_back, 30);  // the grounder reads the joined sentence as the two turns
  // The second turn at the next junction ("Then go left.", one of its templates), with a straight-on at E after
  // it ("Go straight on at the next intersection."), joins as "…, then go left." only where no two openings in a
  // row become one word ("…, then go left. Go straight on …"): the text rule on openings stays clean on every draw
  // (the test's compass start breaks another rule).
  const WalkingMap with_e = shortTurnFoldMap(10.0, true);
  const Route route_e = planRoute(with_e, Eigen::Vector2d(-50.0, 80.0), Eigen::Vector2d(100.0, -10.0));
  ASSERT_EQ(route_e.points.size(), 6u);  // start, C, A, B, E, goal
  const InstructionMdp mdp_e = InstructionMdp::build(with_e, route_e);
  std::vector<Instruction> plain = {ins[0], ins[1], test::atNextJunction(2, TurnDirection::kLeft),
                                    test::atNextJunction(3, TurnDirection::kStraight), test::toGoal(4)};
  ASSERT_TRUE(followStrictly(with_e, route_e, plain).reached);
  int plain_folded = 0;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    Description d;
    d.instructions = plain;
    renderDescription(with_e, route_e, d, seed);
    plain_folded += d.sentences[1].ends_with(", then");
    EXPECT_EQ(checkTextRules(with_e, mdp_e, d).counts.count("two sentences in a row open with the same word"), 0u)
        << d.text();
  }
  EXPECT_GT(plain_folded, 0);
  // 30 m apart the turns are two sentences, as two steps a stranger takes one after the other.
  const WalkingMap far = shortTurnFoldMap(30.0);
  const Route far_route = planRoute(far, Eigen::Vector2d(-50.0, 80.0), Eigen::Vector2d(100.0, -30.0));
  ASSERT_EQ(far_route.points.size(), 5u);
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    Description d;
    d.instructions = ins;
    renderDescription(far, far_route, d, seed);
    EXPECT_FALSE(d.sentences[1].ends_with(", then") && !d.sentences[2].empty() &&
                 std::islower(static_cast<unsigned char>(d.sentences[2][0])))
        << d.text();
  }
}

}  // namespace
}  // namespace hnav::directions
