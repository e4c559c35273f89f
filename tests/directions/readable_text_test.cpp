// Text a stranger reads as a person's (issue 16, read as a blind judge reads): landmarks named with what they are,
// the outermost way said as such, no two sentences in a row opening alike, a straight-on and the turn after it
// said as one counted turn, and a junction a few metres on said as following at once.

#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <utility>

#include "hnav/directions/describe.hpp"
#include "hnav/directions/follower.hpp"
#include "hnav/directions/instruction_mdp.hpp"
#include "hnav/directions/street_grid.hpp"
#include "hnav/directions/strict_follower.hpp"
#include "hnav/directions/text_rules.hpp"
#include "junction_maps.hpp"

namespace hnav::directions {
namespace {

using test::toGoal;
using test::towards;

Landmark landmarkOf(const std::string& name, const std::string& category, bool famous = false) {
  Landmark l;
  l.name = name;
  l.category = category;
  l.famous = famous;
  return l;
}

TEST(ReadableText, LandmarksAreNamedWithWhatTheyAre) {
  EXPECT_EQ(landmarkPhrase(landmarkOf("Büffeljagd", "tourism=artwork")), "the Büffeljagd sculpture");
  EXPECT_EQ(landmarkPhrase(landmarkOf("Albrecht von Roon", "historic=memorial")), "the Albrecht von Roon memorial");
  EXPECT_EQ(landmarkPhrase(landmarkOf("Maison Mullot", "shop=bakery")), "the Maison Mullot bakery");
  EXPECT_EQ(landmarkPhrase(landmarkOf("Spar", "shop=supermarket")), "the Spar supermarket");
  EXPECT_EQ(landmarkPhrase(landmarkOf("Fnac", "shop=electronics")), "the Fnac shop");
  // The name says what it is already, in English or not.
  EXPECT_EQ(landmarkPhrase(landmarkOf("Café Viktoria", "amenity=cafe")), "Café Viktoria");
  EXPECT_EQ(landmarkPhrase(landmarkOf("Pharmacie Marsan", "amenity=pharmacy")), "Pharmacie Marsan");
  EXPECT_EQ(landmarkPhrase(landmarkOf("Église Saint-Charles", "amenity=place_of_worship")), "Église Saint-Charles");
  EXPECT_EQ(landmarkPhrase(landmarkOf("Bäckerei Wagner", "shop=bakery")), "Bäckerei Wagner");
  // Famous landmarks and kinds not listed keep their bare name.
  EXPECT_EQ(landmarkPhrase(landmarkOf("Siegessäule", "tourism=artwork", true)), "Siegessäule");
  EXPECT_EQ(landmarkPhrase(landmarkOf("Grimaldi Forum", "tourism=attraction")), "Grimaldi Forum");
}

TEST(ReadableText, SentenceOpeningsSplitAtSentenceEndsOnly) {
  const std::vector<std::string> o =
      sentenceOpenings("Walk along Straße des 17. Juni. At St. Mary, turn left. Then go right: you are there.");
  ASSERT_EQ(o.size(), 3u);
  EXPECT_EQ(o[0], "walk");
  EXPECT_EQ(o[1], "at");
  EXPECT_EQ(o[2], "then");
  EXPECT_TRUE(sentenceOpenings("").empty());
}

// Straight unnamed residential lanes between the given node pairs.
std::vector<StreetEdge> unnamedLanes(std::initializer_list<std::pair<int, int>> pairs) {
  std::vector<StreetEdge> edges;
  for (const auto& [from, to] : pairs) {
    StreetEdge e;
    e.from = from, e.to = to, e.street = -1;
    e.category = StreetCategory::kResidential;
    edges.push_back(e);
  }
  return edges;
}

// Arriving northwards at (0, 0): three unnamed lanes leave 12° left of, along and 12° right of straight on.
WalkingMap threeLanesAhead() {
  std::vector<Eigen::Vector2d> nodes = {{0.0, -150.0}, {0.0, 0.0}, towards(102.0, 150.0), towards(90.0, 150.0),
                                        towards(78.0, 150.0)};
  return WalkingMap::fromParts(nodes, unnamedLanes({{0, 1}, {1, 2}, {1, 3}, {1, 4}}), {}, {});
}

TEST(ReadableText, TheOutermostWayIsSaidSoAndTheOthersAreCounted) {
  const WalkingMap map = threeLanesAhead();
  const Route route = planRoute(map, Eigen::Vector2d(0.0, -100.0), towards(78.0, 100.0));
  ASSERT_EQ(route.points.size(), 3u);
  for (const int ordinal : {-1, 1, 2}) {
    for (std::uint64_t seed = 0; seed < 8; ++seed) {
      Description d;
      Instruction in;
      in.from = 0, in.to = 1;
      in.turn_frame = TurnFrame::kEgocentric;
      in.turn = TurnDirection::kSlightRight;
      in.ordinal = ordinal;
      in.start_frame = StartFrame::kCardinal, in.start_cardinal = 0;
      d.instructions = {in, toGoal(1)};
      renderDescription(map, route, d, seed);
      const std::string& s = d.sentences[0];
      if (ordinal == 2) {
        EXPECT_NE(s.find("second way"), std::string::npos) << s;
      } else {
        const std::string side = ordinal > 0 ? "left" : "right";
        EXPECT_TRUE(s.find(side + "most") != std::string::npos || s.find("furthest to the " + side) != std::string::npos)
            << s;
      }
      EXPECT_EQ(s.find("first way"), std::string::npos) << s;
      EXPECT_EQ(s.find("counting"), std::string::npos) << s;
      EXPECT_EQ(checkTextRules(map, InstructionMdp::build(map, route), d).counts.count("a way counted as the first from a side"), 0u)
          << s;
    }
  }
}

// θ = 0 but plain "at the next intersection" sentences liked: many straight-ons followed by a turn.
DirectionsModel nextLover() {
  DirectionsModel m;
  m.name = "next-lover";
  m.weights.assign(m.space.size(), 0.0);
  for (const int f : {feature::kStreetNameRefs, feature::kLandmarkRefs, feature::kHeadTowardsRefs,
                      feature::kStreetCategoryRefs, feature::kTurnCardinal}) {
    m.weights[f] = -3.0;
  }
  m.weights[feature::kAnchorNext] = 3.0;
  return m;
}

bool plainStraightOn(const Instruction& in) {
  return in.anchor == Anchor::kNext && in.turn == TurnDirection::kStraight && in.turn_frame == TurnFrame::kEgocentric &&
         in.slots() == 1;
}

TEST(ReadableText, StraightOnThenATurnBecomesOneCountedTurn) {
  const WalkingMap map = makeStreetGrid({});
  const Route route = planRoute(map, Eigen::Vector2d(5.0, 3.0), Eigen::Vector2d(600.0, 620.0));
  const InstructionMdp mdp = InstructionMdp::build(map, route);
  int instructions_raw = 0, instructions = 0;
  for (std::uint64_t s = 0; s < 30; ++s) {
    const Description raw = describeRoute(map, mdp, nextLover(), DescribeMode::kSample, s, false);
    const Description d = describeRoute(map, mdp, nextLover(), DescribeMode::kSample, s);
    instructions_raw += static_cast<int>(raw.instructions.size());
    instructions += static_cast<int>(d.instructions.size());
    EXPECT_TRUE(followDescription(map, route, d.instructions).ok) << d.text();
    EXPECT_TRUE(followStrictly(map, route, d.instructions).reached) << d.text();
    for (std::size_t k = 1; k < d.instructions.size(); ++k) {
      const Instruction& a = d.instructions[k - 1];
      const Instruction& b = d.instructions[k];
      if (!plainStraightOn(a) || b.anchor != Anchor::kNext || b.turn == TurnDirection::kStraight || b.slots() != 1) {
        continue;
      }
      // A plain straight-on followed by a plain turn remains only where the MDP has no counted turn for both.
      const auto [begin, end] = mdp.actionsFrom(a.from);
      for (int x = begin; x < end; ++x) {
        const Instruction& c = mdp.actions()[x].instruction;
        EXPECT_FALSE(c.to == b.to && c.anchor == Anchor::kCounter && c.turn == b.turn && c.slots() == 1 + b.slots() &&
                     c.turn_frame == b.turn_frame && !c.name_along && !c.name_out)
            << d.text();
      }
    }
  }
  // The straight-ons are merged into the turn after them (a counted turn, or one instruction over the run that
  // names the street where it ends: mergeStraightRuns).
  EXPECT_LT(instructions, instructions_raw);
}

TEST(ReadableText, NoTwoSentencesInARowOpenAlike) {
  const WalkingMap map = makeStreetGrid({});
  const Route route = planRoute(map, Eigen::Vector2d(5.0, 3.0), Eigen::Vector2d(600.0, 620.0));
  const InstructionMdp mdp = InstructionMdp::build(map, route);
  int sentences = 0;
  for (const DirectionsModel& model : {DirectionsModel::turnByTurnBaseline(), DirectionsModel::landmarkTeacher(),
                                       DirectionsModel::streetTeacher(), nextLover()}) {
    for (std::uint64_t s = 0; s < 10; ++s) {
      const Description d = describeRoute(map, mdp, model, DescribeMode::kSample, s);
      std::vector<std::string> openings;
      for (const std::string& p : d.sentences) {
        for (const std::string& o : sentenceOpenings(p)) openings.push_back(o);
      }
      sentences += static_cast<int>(openings.size());
      for (std::size_t k = 1; k < openings.size(); ++k) EXPECT_NE(openings[k], openings[k - 1]) << d.text();
      EXPECT_EQ(checkTextRules(map, mdp, d).counts.count("two sentences in a row open with the same word"), 0u)
          << d.text();
    }
  }
  EXPECT_GT(sentences, 200);
}

// North from (0, -150) to (0, 0), right to (10, 0), left up to (10, 150); side arms make both real junctions.
WalkingMap jogLanes() {
  std::vector<Eigen::Vector2d> nodes = {{0.0, -150.0}, {0.0, 0.0}, {10.0, 0.0}, {10.0, 150.0}, {-150.0, 0.0},
                                        {150.0, 0.0}};
  return WalkingMap::fromParts(nodes, unnamedLanes({{0, 1}, {1, 2}, {2, 3}, {1, 4}, {2, 5}}), {}, {});
}

// Two turns 10 m apart, each its own instruction: the second said as following at once ("Shortly after, …"), not
// as one more "at the next intersection".
TEST(ReadableText, ATurnAFewMetresOnFollowsAtOnce) {
  const WalkingMap map = jogLanes();
  const Route route = planRoute(map, Eigen::Vector2d(0.0, -100.0), Eigen::Vector2d(10.0, 100.0));
  ASSERT_EQ(route.points.size(), 4u);
  int short_said = 0;
  for (std::uint64_t seed = 0; seed < 12; ++seed) {
    Description d;
    Instruction first;
    first.from = 0, first.to = 1;
    first.turn_frame = TurnFrame::kEgocentric, first.turn = TurnDirection::kRight;
    first.start_frame = StartFrame::kCardinal, first.start_cardinal = 0;
    Instruction second;
    second.from = 1, second.to = 2;
    second.turn_frame = TurnFrame::kEgocentric, second.turn = TurnDirection::kLeft;
    d.instructions = {first, second, toGoal(2)};
    renderDescription(map, route, d, seed);
    EXPECT_EQ(d.sentences[1].find("next"), std::string::npos) << d.sentences[1];
    short_said += d.sentences[1].find("after") != std::string::npos || d.sentences[1].find("steps") != std::string::npos;
  }
  EXPECT_GT(short_said, 0);
}

// The same two turns sampled as two sentences become the MDP's double turn: one sentence, walked by the stranger.
TEST(ReadableText, TwoTurnsAFewMetresApartBecomeOneDoubleTurn) {
  const WalkingMap map = jogLanes();
  const Route route = planRoute(map, Eigen::Vector2d(0.0, -100.0), Eigen::Vector2d(10.0, 100.0));
  const InstructionMdp mdp = InstructionMdp::build(map, route);
  const int right = test::findAction(mdp, 0, [](const Instruction& in) {
    return in.to == 1 && in.anchor == Anchor::kNext && in.turn == TurnDirection::kRight && !in.isDoubleTurn() &&
           in.start_frame == StartFrame::kCardinal && !in.name_along && in.passing_landmark < 0;
  });
  const int left = test::findAction(mdp, 1, [](const Instruction& in) {
    return in.to == 2 && in.anchor == Anchor::kNext && in.turn == TurnDirection::kLeft && in.slots() == 1;
  });
  const int goal = test::findAction(mdp, 2, [](const Instruction& in) { return in.to == 3 && in.anchor == Anchor::kGoal; });
  ASSERT_GE(right, 0);
  ASSERT_GE(left, 0);
  ASSERT_GE(goal, 0);
  const std::vector<int> merged = mergeJogs(mdp, {right, left, goal});
  ASSERT_EQ(merged.size(), 2u);
  const Instruction& both = mdp.actions()[merged[0]].instruction;
  EXPECT_TRUE(both.isDoubleTurn());
  EXPECT_EQ(both.turn, TurnDirection::kRight);
  EXPECT_EQ(both.then_turn, TurnDirection::kLeft);
  EXPECT_EQ(both.start_frame, StartFrame::kCardinal);
  EXPECT_EQ(merged[1], goal);
  EXPECT_TRUE(followStrictly(map, route, std::vector<Instruction>{both, mdp.actions()[goal].instruction}).reached);
  // A straight-on is no jog: nothing to merge.
  EXPECT_EQ(mergeJogs(mdp, {goal}), std::vector<int>{goal});
}

}  // namespace
}  // namespace hnav::directions
