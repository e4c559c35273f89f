// What a judge stumbled over on the tuning texts (issue 16, session 16, second pass): "turn left into the
// footpath", a fold saying one category twice for two different ways ("Cross the footpath and keep going, then at
// the footpath, keep right."), and a fold counting after the straight-on ("Go straight ahead past two
// intersections, then at the second intersection, take a right.").

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "hnav/directions/annotate.hpp"
#include "hnav/directions/describe.hpp"
#include "hnav/directions/instruction_mdp.hpp"
#include "hnav/directions/strict_follower.hpp"
#include "hnav/directions/text_rules.hpp"
#include "junction_maps.hpp"

namespace hnav::directions {
namespace {

using test::atNextJunction;

// The category words are a stranger's, not OSM's ("the residential street", "the service road"), no two alike, and
// the grounder reads each back as its category (so that template recovery holds), in a turn and at an anchor.
TEST(CategoryPhrase, PlainWordsTheGrounderReadsBack) {
  const WalkingMap main_street = test::mainStreetWithSideStreets();
  std::vector<Street> streets = main_street.streets();
  streets[0].name = "Long Street";  // "the main road" is no mention of Main Street here
  const WalkingMap map = WalkingMap::fromParts(main_street.nodes(), main_street.edges(), streets, {});
  const Route route = planRoute(map, Eigen::Vector2d(-100.0, 0.0), Eigen::Vector2d(100.0, 100.0));
  const InstructionMdp mdp = InstructionMdp::build(map, route);
  std::vector<std::string> phrases;
  for (int c = 0; c < kNumStreetCategories; ++c) {
    const std::string phrase(streetCategoryPhrase(static_cast<StreetCategory>(c)));
    for (const char* osm : {"residential", "service", "tertiary", "secondary", "primary"}) {
      EXPECT_EQ(phrase.find(osm), std::string::npos) << phrase;
    }
    EXPECT_EQ(std::count(phrases.begin(), phrases.end(), phrase), 0) << phrase;
    phrases.push_back(phrase);
    for (const std::string& text : {"Turn left onto the " + phrase + ".", "At the " + phrase + ", turn right."}) {
      int found = 0;
      for (const Mention& m : analyseText(map, mdp, text).mentions) {
        if (m.kind != MentionKind::kCategory) continue;
        ++found;
        EXPECT_EQ(static_cast<int>(m.category), c) << text;
      }
      EXPECT_EQ(found, 1) << text;
    }
  }
  // "lane" is a category only as the renderer says it ("the lane"), not in a name or a cycle / bus lane.
  for (const std::string text : {"Walk down Park Lane.", "Keep to the cycle lane.", "Cross the bus lane."}) {
    for (const Mention& m : analyseText(map, mdp, text).mentions) EXPECT_NE(m.kind, MentionKind::kCategory) << text;
  }
}

// East along First Street, left into Main Street, a turn at y = 100 onto a footpath (a category, not a name).
TEST(CategoryPhrase, OneGoesOntoAFootpathNotIntoIt) {
  const WalkingMap map = test::mainStreetWithSideStreets();
  const Route route = planRoute(map, Eigen::Vector2d(-100.0, 0.0), Eigen::Vector2d(100.0, 100.0));
  ASSERT_EQ(route.points.size(), 4u);
  int onto = 0;
  for (const Anchor anchor : {Anchor::kNext, Anchor::kSideCounter}) {
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      std::vector<Instruction> ins = {atNextJunction(0, TurnDirection::kLeft), atNextJunction(1, TurnDirection::kRight),
                                      test::toGoal(2)};
      ins[0].start_frame = StartFrame::kCardinal;
      ins[0].start_cardinal = 2;
      ins[1].anchor = anchor;
      ins[1].counter = 1;
      ins[1].category_out = true;
      ins[1].out_category = StreetCategory::kFootway;
      Description d;
      d.instructions = ins;
      renderDescription(map, route, d, seed);
      EXPECT_EQ(d.sentences[1].find("into the footpath"), std::string::npos) << d.sentences[1];
      onto += d.sentences[1].find("onto the footpath") != std::string::npos ||
              d.sentences[1].find("on to the footpath") != std::string::npos;
    }
  }
  EXPECT_EQ(onto, 40);  // said every time, with "onto"
}

// East along First Street, left into Main Street, straight on at y = 100, right at y = 200, to the goal; the
// straight-on and the turn are both anchored at "the footpath" (two different ones).
TEST(StraightFold, OneCategoryForTwoWaysIsNotFoldedIntoOneSentence) {
  const WalkingMap map = test::mainStreetWithSideStreets();
  const Route route = planRoute(map, Eigen::Vector2d(-100.0, 0.0), Eigen::Vector2d(100.0, 200.0));
  ASSERT_EQ(route.points.size(), 5u);
  std::vector<Instruction> ins = {atNextJunction(0, TurnDirection::kLeft), atNextJunction(1, TurnDirection::kStraight),
                                  atNextJunction(2, TurnDirection::kRight), test::toGoal(3)};
  ins[0].start_frame = StartFrame::kCardinal;
  ins[0].start_cardinal = 2;
  for (const int k : {1, 2}) ins[k].anchor = Anchor::kCrossCategory, ins[k].anchor_category = StreetCategory::kFootway;
  const InstructionMdp mdp = InstructionMdp::build(map, route);
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    Description d;
    d.instructions = ins;
    renderDescription(map, route, d, seed);
    EXPECT_EQ(d.sentences[1].back(), '.') << d.text();
    EXPECT_EQ(checkTextRules(map, mdp, d).counts.count("street category said twice in one sentence"), 0u) << d.text();
  }
  // The rule reads a folded pair of paragraphs as the one sentence it is.
  Description folded;
  folded.instructions = ins;
  renderDescription(map, route, folded, 1);
  folded.sentences[1] = "Cross the footpath and keep going, then";
  folded.sentences[2] = "at the footpath, turn right.";
  EXPECT_EQ(checkTextRules(map, mdp, folded).counts["street category said twice in one sentence"], 1) << folded.text();
}

// The same walk, the turn at y = 200 said by counting ("at the first intersection"): not folded after "go straight
// on at the next junction", which would read as counting from the one just passed.
TEST(StraightFold, ACountAfterTheStraightOnIsNotFoldedIntoOneSentence) {
  const WalkingMap map = test::mainStreetWithSideStreets();
  const Route route = planRoute(map, Eigen::Vector2d(-100.0, 0.0), Eigen::Vector2d(100.0, 200.0));
  ASSERT_EQ(route.points.size(), 5u);
  for (const Anchor anchor : {Anchor::kCounter, Anchor::kSideCounter}) {
    std::vector<Instruction> ins = {atNextJunction(0, TurnDirection::kLeft), atNextJunction(1, TurnDirection::kStraight),
                                    atNextJunction(2, TurnDirection::kRight), test::toGoal(3)};
    ins[0].start_frame = StartFrame::kCardinal;
    ins[0].start_cardinal = 2;
    ins[2].anchor = anchor;
    ins[2].counter = 1;
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      Description d;
      d.instructions = ins;
      renderDescription(map, route, d, seed);
      EXPECT_EQ(d.sentences[1].back(), '.') << d.text();
    }
    EXPECT_TRUE(followStrictly(map, route, ins).reached);
  }
}

}  // namespace
}  // namespace hnav::directions
