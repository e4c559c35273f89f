// What a judge stumbled over on the tuning texts (issue 16, session 16, third pass): distances of 1 km and more
// said in metres ("Keep going for about 1200 m" — people say "about 1.2 km"); "Stay on X" for a street the text
// never put the walker on; two "at once" phrases in one sentence ("Just after that, keep right, and just after that
// left.").

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "hnav/directions/annotate.hpp"
#include "hnav/directions/describe.hpp"
#include "hnav/directions/instruction_mdp.hpp"
#include "hnav/directions/text_rules.hpp"
#include "junction_maps.hpp"

namespace hnav::directions {
namespace {

// East along First Street, left into Main Street, right at y = 100 "after" a long distance: the renderer says a
// distance of 1 km or more in kilometres, the text rule counts one said in metres, and the grounder reads it back.
TEST(SpokenDistance, OneKilometreAndMoreIsSaidInKilometres) {
  const WalkingMap map = test::mainStreetWithSideStreets();
  const Route route = planRoute(map, Eigen::Vector2d(-100.0, 0.0), Eigen::Vector2d(100.0, 100.0));
  ASSERT_EQ(route.points.size(), 4u);
  const InstructionMdp mdp = InstructionMdp::build(map, route);
  for (const auto& [metres, said] : std::vector<std::pair<double, std::string>>{
           {1200.0, "1.2 km"}, {1000.0, "1 km"}, {2000.0, "2 km"}, {900.0, "900 m"}}) {
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
      std::vector<Instruction> ins = {test::atNextJunction(0, TurnDirection::kLeft),
                                      test::atNextJunction(1, TurnDirection::kRight), test::toGoal(2)};
      ins[0].start_frame = StartFrame::kCardinal;
      ins[0].start_cardinal = 2;
      ins[1].anchor = Anchor::kMetric;
      ins[1].metric_m = metres;
      Description d;
      d.instructions = ins;
      renderDescription(map, route, d, seed);
      ASSERT_NE(d.sentences[1].find(said), std::string::npos) << d.sentences[1];
      EXPECT_EQ(d.sentences[1].find("00 m"), metres < 1000.0 ? d.sentences[1].find(said) + 1 : std::string::npos)
          << d.sentences[1];
      EXPECT_EQ(checkTextRules(map, mdp, d).counts.count("1,000 m or more said in metres"), 0u) << d.sentences[1];
    }
  }
  Description d;
  d.instructions = {test::atNextJunction(0, TurnDirection::kLeft), test::atNextJunction(1, TurnDirection::kRight),
                    test::toGoal(2)};
  renderDescription(map, route, d, 1);
  d.sentences[1] = "Keep going for about 1200 m, then turn right.";
  EXPECT_EQ(checkTextRules(map, mdp, d).counts["1,000 m or more said in metres"], 1);
  d.sentences[1] = "Keep going for about 1.2 km, then turn right.";
  EXPECT_EQ(checkTextRules(map, mdp, d).counts.count("1,000 m or more said in metres"), 0u);
  EXPECT_EQ(checkTextRules(map, mdp, d).counts.count("distance not rounded"), 0u);

  // The grounder reads "1.2 km" as 1200 m (not as the range "1–2 km"), "1 km" as 1000 m.
  for (const auto& [text, metres] : std::vector<std::pair<std::string, double>>{
           {"Keep going for about 1.2 km, then turn right.", 1200.0},
           {"Keep going for about 1 km, then turn right.", 1000.0},
           {"Keep going for 100-200 m, then turn right.", 150.0},
           // more digits after the point are a finer decimal, never the range "1–2345 km"
           {"Keep going for about 1.25 km, then turn right.", 1250.0},
           {"Keep going for about 1.2345 km, then turn right.", 1234.5}}) {
    int found = 0;
    for (const Mention& m : analyseText(map, mdp, text).mentions) {
      if (m.kind != MentionKind::kDistance) continue;
      ++found;
      EXPECT_DOUBLE_EQ(m.metres, metres) << text;
    }
    EXPECT_EQ(found, 1) << text;
  }
  // A second number too long for an int is no range (it used to reach std::stoi and throw).
  EXPECT_NO_THROW(analyseText(map, mdp, "Keep going for 100-1234567890123 m, then turn right."));
}

// East along First Street, left into Main Street (not named), then "follow Main Street" to the right turn at
// y = 100: Main Street is new to the reader, so not "Stay on / Keep to / Stick to / Carry on along Main Street";
// after "turn left onto Main Street" those are fine.
TEST(SpokenAlong, AStreetNotYetWalkedOnIsNamedAsNew) {
  const WalkingMap map = test::mainStreetWithSideStreets();
  const Route route = planRoute(map, Eigen::Vector2d(-100.0, 0.0), Eigen::Vector2d(100.0, 100.0));
  ASSERT_EQ(route.points.size(), 4u);
  int main_street = -1;
  for (int s = 0; s < static_cast<int>(map.streets().size()); ++s) {
    if (map.streets()[s].name == "Main Street") main_street = s;
  }
  ASSERT_GE(main_street, 0);
  auto staying = [](const std::string& s) {
    for (const char* p : {"Stay on Main", "Keep to Main", "Stick to Main", "Carry on along Main"}) {
      if (s.find(p) != std::string::npos) return true;
    }
    return false;
  };
  int stays_after_onto = 0;
  for (const bool onto : {false, true}) {
    for (std::uint64_t seed = 1; seed <= 30; ++seed) {
      std::vector<Instruction> ins = {test::atNextJunction(0, TurnDirection::kLeft),
                                      test::atNextJunction(1, TurnDirection::kRight), test::toGoal(2)};
      ins[0].start_frame = StartFrame::kCardinal;
      ins[0].start_cardinal = 2;
      ins[0].name_out = onto;
      ins[0].out_street = main_street;
      ins[1].name_along = true;
      ins[1].along_street = main_street;
      Description d;
      d.instructions = ins;
      renderDescription(map, route, d, seed);
      ASSERT_NE(d.sentences[1].find("Main Street"), std::string::npos) << d.sentences[1];
      if (!onto) {
        EXPECT_FALSE(staying(d.sentences[1])) << d.text();
      }
      stays_after_onto += onto && staying(d.sentences[1]);
    }
  }
  EXPECT_GT(stays_after_onto, 0);  // the walker is on it: "Stay on Main Street." is one of the phrasings
}

// Bend Road runs east to J (the origin) and bends north there; Side Street goes on east. A left turn at J stays on
// Bend Road, which the text has not named yet: "turn left to follow Bend Road", not "… to stay on Bend Road".
TEST(SpokenAlong, ATurnStayingOnAStreetNotYetNamedFollowsIt) {
  const std::vector<Eigen::Vector2d> nodes = {{-100.0, 0.0}, {0.0, 0.0}, {0.0, 100.0}, {100.0, 0.0}};
  const std::vector<StreetEdge> edges = {test::edge(0, 1, 0), test::edge(1, 2, 0), test::edge(1, 3, 1)};
  const std::vector<Street> streets = {{"Bend Road", 200.0, StreetCategory::kResidential, 0.5},
                                       {"Side Street", 100.0, StreetCategory::kResidential, 0.5}};
  const WalkingMap map = WalkingMap::fromParts(nodes, edges, streets, {});
  const Route route = planRoute(map, Eigen::Vector2d(-100.0, 0.0), Eigen::Vector2d(0.0, 100.0));
  ASSERT_EQ(route.points.size(), 3u);
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    Instruction turn = test::atNextJunction(0, TurnDirection::kLeft);
    turn.start_frame = StartFrame::kCardinal, turn.start_cardinal = 2;
    turn.name_out = true, turn.out_street = 0;
    Description d;
    d.instructions = {turn, test::toGoal(1)};
    renderDescription(map, route, d, seed);
    const std::string& s = d.sentences[0];
    ASSERT_NE(s.find("Bend Road"), std::string::npos) << s;
    for (const char* p : {"stay on Bend", "keep to Bend", "staying on Bend"}) EXPECT_EQ(s.find(p), std::string::npos) << s;
  }
}

// North to J1 (the origin), right to J2 10 m east, left to J3 10 m north, right and east to the goal; each junction
// has one more branch. Said as "turn right" and then, a few metres on, the double turn at J2 and J3.
TEST(SpokenAtOnce, OneAtOncePhrasePerSentence) {
  const std::vector<Eigen::Vector2d> nodes = {{0.0, -100.0}, {0.0, 0.0},    {10.0, 0.0},   {10.0, 10.0},
                                              {100.0, 10.0}, {-100.0, 0.0}, {10.0, -100.0}, {10.0, 100.0}};
  const std::vector<StreetEdge> edges = {test::edge(0, 1, 0), test::edge(1, 2, 1), test::edge(2, 3, 2), test::edge(3, 4, 3),
                                         test::edge(1, 5, 1), test::edge(2, 6, 2), test::edge(3, 7, 2)};
  const std::vector<Street> streets = {{"North Lane", 100.0, StreetCategory::kResidential, 0.5},
                                       {"Short Row", 110.0, StreetCategory::kResidential, 0.5},
                                       {"Cross Lane", 210.0, StreetCategory::kResidential, 0.5},
                                       {"East Lane", 90.0, StreetCategory::kResidential, 0.5}};
  const WalkingMap map = WalkingMap::fromParts(nodes, edges, streets, {});
  const Route route = planRoute(map, Eigen::Vector2d(0.0, -100.0), Eigen::Vector2d(100.0, 10.0));
  ASSERT_EQ(route.points.size(), 5u);
  auto atOnce = [](const std::string& s) {
    int n = 0;
    for (const char* p : {"Shortly after", "Just after that", "immediately", "straight away", "just after that",
                          "straight after that"}) {
      for (std::size_t k = s.find(p); k != std::string::npos; k = s.find(p, k + 1)) ++n;
    }
    return n;
  };
  int short_opening = 0;
  for (std::uint64_t seed = 0; seed < 30; ++seed) {
    Instruction first = test::atNextJunction(0, TurnDirection::kRight);
    first.start_frame = StartFrame::kCardinal, first.start_cardinal = 0;
    Instruction jog;
    jog.from = 1, jog.to = 3;
    jog.anchor = Anchor::kNext;
    jog.turn_frame = TurnFrame::kEgocentric, jog.turn = TurnDirection::kLeft, jog.then_turn = TurnDirection::kRight;
    Description d;
    d.instructions = {first, jog, test::toGoal(3)};
    renderDescription(map, route, d, seed);
    const std::string& s = d.sentences[1];
    EXPECT_LE(atOnce(s), 1) << s;
    EXPECT_NE(s.find("right"), std::string::npos) << s;  // the second turn is still said
    short_opening += s.starts_with("Shortly after") || s.starts_with("Just after that");
  }
  EXPECT_GT(short_opening, 0);
}

}  // namespace
}  // namespace hnav::directions
