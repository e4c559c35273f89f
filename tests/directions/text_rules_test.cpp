// The automatic text-rule check (text_rules.hpp) on a small named junction: a generated description passes, and
// each rule fires on a sentence that breaks it.

#include <gtest/gtest.h>

#include <algorithm>

#include "hnav/directions/annotate.hpp"
#include "hnav/directions/describe.hpp"
#include "hnav/directions/instruction_mdp.hpp"
#include "hnav/directions/street_grid.hpp"
#include "hnav/directions/text_rules.hpp"
#include "junction_maps.hpp"

namespace hnav::directions {
namespace {

using test::edge;

// Main Street runs north through (0, 0); Oak Street leaves it there to the east. A bakery stands by the goal.
struct OakCorner {
  WalkingMap map;
  InstructionMdp mdp;
  OakCorner() : map(build()), mdp(InstructionMdp::build(map, planRoute(map, Eigen::Vector2d(0.0, -200.0),
                                                                        Eigen::Vector2d(120.0, 0.0)))) {}
  static WalkingMap build() {
    std::vector<Eigen::Vector2d> nodes = {{0.0, -300.0}, {0.0, 0.0}, {0.0, 300.0}, {300.0, 0.0}};
    std::vector<Street> streets(2);
    streets[0].name = "Main Street";
    streets[1].name = "Oak Street";
    Landmark bakery;
    bakery.name = "Corner Bakery";
    bakery.category = "shop=bakery";
    bakery.visibility_m = 120.0;
    bakery.position = {125.0, 8.0};
    bakery.saliency = 0.5;
    return WalkingMap::fromParts(nodes, {edge(0, 1, 0), edge(1, 2, 0), edge(1, 3, 1)}, streets, {bakery});
  }
  // The same corner with a bus stop called "Oak Street" at `position` (a landmark carrying a street's name).
  WalkingMap withOakStreetStop(const Eigen::Vector2d& position) const {
    Landmark stop;
    stop.name = "Oak Street";
    stop.category = "highway=bus_stop";
    stop.visibility_m = 60.0;
    stop.position = position;
    stop.saliency = 0.5;
    return WalkingMap::fromParts(map.nodes(), map.edges(), map.streets(), {map.landmarks()[0], stop});
  }
};

TEST(TextRules, GeneratedDescriptionPassesAndEachRuleFires) {
  const OakCorner c;
  const Description d = describeRoute(c.map, c.mdp, DirectionsModel::turnByTurnBaseline(), DescribeMode::kSample, 1);
  ASSERT_EQ(d.sentences.size(), d.instructions.size());
  ASSERT_GE(d.sentences.size(), 2u);
  const TextRuleViolations ok = checkTextRules(c.map, c.mdp, d);
  EXPECT_EQ(ok.total(), 0) << d.text() << ok.toJson().dump();

  auto broken = [&](std::size_t k, const std::string& sentence) {
    Description b = d;
    b.sentences[k] = sentence;
    return checkTextRules(c.map, c.mdp, b).counts;
  };
  const std::size_t last = d.sentences.size() - 1;
  EXPECT_EQ(broken(0, "Walk 230 m along Main Street and turn right.")["distance not rounded"], 1);
  EXPECT_EQ(broken(0, "Walk 250 m along Main Street and turn right.").count("distance not rounded"), 0u);
  EXPECT_EQ(broken(0, "Walk 350 m along Main Street and turn right.")["distance not rounded"], 1);
  // The first stretch is 200 m long: not "a little".
  EXPECT_EQ(broken(0, "Walk on a little and turn right.")["'a little' for 100 m or more"], 1);
  EXPECT_EQ(broken(last, "Go on until you reach your destination.")["closing sentence neither names nor places the goal"], 1);
  EXPECT_EQ(broken(last, "Your destination is by Corner Bakery.").count("closing sentence neither names nor places the goal"), 0u);
  EXPECT_EQ(broken(last, "Your destination is just ahead. Your destination is by Corner Bakery.")
                ["the destination said twice at the close"],
            1);
  EXPECT_EQ(broken(last, "Your destination is just ahead. It is by Corner Bakery.")
                .count("the destination said twice at the close"),
            0u);
  Description twice = d;
  twice.sentences[0] = "Walk along Main Street and turn right.";
  twice.sentences[1] = "Leave Main Street behind; your destination is 100 m ahead on the left.";
  EXPECT_EQ(checkTextRules(c.map, c.mdp, twice).counts["street named in consecutive sentences"], 1);
}

// The rules read from the hand-read tuning texts (seed 1): a cardinal turn after the start ("After about 400 m, head
// south."), a count beside a way count, a street category said twice ("At the footpath, keep right on to the
// footpath.").
TEST(TextRules, CardinalTurnsDoubleCountsAndCategoriesTwiceFire) {
  const OakCorner c;
  const Description d = describeRoute(c.map, c.mdp, DirectionsModel::turnByTurnBaseline(), DescribeMode::kSample, 1);
  ASSERT_GE(d.instructions.size(), 2u);
  auto rules = [&](std::size_t k, const std::string& sentence, auto change) {
    Description b = d;
    b.sentences[k] = sentence;
    change(b.instructions[k]);
    return checkTextRules(c.map, c.mdp, b).counts;
  };
  auto same = [](Instruction&) {};
  auto cardinal = [](Instruction& in) {
    in.turn_frame = TurnFrame::kCardinal;
    in.cardinal = 4;
  };
  EXPECT_EQ(rules(1, "After about 100 m, head south.", cardinal)["cardinal turn after the start"], 1);
  EXPECT_EQ(rules(0, "Walk along Main Street and head east.", cardinal).count("cardinal turn after the start"), 0u);
  EXPECT_EQ(rules(0, "Count two intersections and take the first way from the right at the last one.",
                  [](Instruction& in) {
                    in.anchor = Anchor::kCounter;
                    in.counter = 2;
                    in.ordinal = -1;
                  })["a count and a way count in one sentence"],
            1);
  EXPECT_EQ(rules(0, "Take the first way from the right.", [](Instruction& in) { in.ordinal = -1; })
                .count("a count and a way count in one sentence"),
            0u);
  EXPECT_EQ(rules(0, "At the footpath, keep right on to the footpath.", same)["street category said twice in one sentence"], 1);
  EXPECT_EQ(rules(0, "At the footpath, keep right onto the main road.", same).count("street category said twice in one sentence"), 0u);
}

// The rules read as a blind judge reads the texts (session 14): two sentences in a row opening alike, the
// outermost way counted as "the first", a double turn that reads as one turn to each side.
TEST(TextRules, RepeatedOpeningsStiffCountsAndLeftAndRightFire) {
  const OakCorner c;
  const Description d = describeRoute(c.map, c.mdp, DirectionsModel::turnByTurnBaseline(), DescribeMode::kSample, 1);
  ASSERT_GE(d.sentences.size(), 2u);
  auto broken = [&](std::size_t k, const std::string& sentence) {
    Description b = d;
    b.sentences[k] = sentence;
    return checkTextRules(c.map, c.mdp, b).counts;
  };
  const char* opening = "two sentences in a row open with the same word";
  EXPECT_EQ(broken(0, "Turn right. Turn left at the next corner.")[opening], 1);
  EXPECT_EQ(broken(0, "Turn right. Then turn left at the next corner.").count(opening), 0u);
  // Across paragraphs: the first sentence of one and the last of the one before.
  Description across = d;
  across.sentences[0] = "Head north. " + std::string(d.sentences[1].substr(0, d.sentences[1].find(' '))) + " on.";
  EXPECT_EQ(checkTextRules(c.map, c.mdp, across).counts[opening], 1) << across.text();
  const char* stiff = "a way counted as the first from a side";
  EXPECT_EQ(broken(0, "Take the first way counting from the right.")[stiff], 1);
  EXPECT_EQ(broken(0, "Take the first way from the left.")[stiff], 1);
  EXPECT_EQ(broken(0, "Take the rightmost way.").count(stiff), 0u);
  const char* twice = "straight on at the next junction twice in a row";
  Description straight = d;
  for (const std::size_t k : {0u, 1u}) {
    straight.instructions[k].anchor = Anchor::kNext;
    straight.instructions[k].turn = TurnDirection::kStraight;
    straight.instructions[k].turn_frame = TurnFrame::kEgocentric;
    straight.instructions[k].name_out = straight.instructions[k].category_out = false;
  }
  straight.sentences[0] = "Go straight on at the next intersection.";
  straight.sentences[1] = "Carry straight on at the next junction.";
  EXPECT_EQ(checkTextRules(c.map, c.mdp, straight).counts[twice], 1);
  straight.sentences[1] = "At the junction after that, go straight on again.";
  EXPECT_EQ(checkTextRules(c.map, c.mdp, straight).counts.count(twice), 0u);
  const char* both = "a double turn reads 'left and right'";
  EXPECT_EQ(broken(0, "Turn to the left and right after that right.")[both], 1);
  EXPECT_EQ(broken(0, "Turn left and then immediately right.").count(both), 0u);
}

// The first action from state 0 that `fits`, then the goal action from where it ends: a two-instruction
// description, rendered with `seed`.
template <class Fits>
Description twoInstructions(const OakCorner& c, Fits fits, std::uint64_t seed) {
  Description d;
  const auto [begin, end] = c.mdp.actionsFrom(0);
  for (int a = begin; a < end && d.actions.empty(); ++a) {
    if (fits(c.mdp.actions()[a].instruction)) d.actions.push_back(a);
  }
  if (d.actions.empty()) return d;
  const auto [b2, e2] = c.mdp.actionsFrom(c.mdp.actions()[d.actions[0]].instruction.to);
  for (int a = b2; a < e2; ++a) {
    const Instruction& in = c.mdp.actions()[a].instruction;
    if (in.to + 1 == c.mdp.numStates() && in.anchor == Anchor::kGoal) {
      d.actions.push_back(a);
      break;
    }
  }
  for (const int a : d.actions) d.instructions.push_back(c.mdp.actions()[a].instruction);
  renderDescription(c.map, c.mdp.route(), d, seed);
  return d;
}

int occurrences(const std::string& s, const std::string& name) {
  int n = 0;
  for (std::size_t p = s.find(name); p != std::string::npos; p = s.find(name, p + name.size())) ++n;
  return n;
}

// A cardinal start on a named street says the street ("Start on Main Street, heading north."), so it is a start by
// the street; the grounder reads it back as the same cardinal start.
TEST(TextRules, CardinalStartNamesTheStreetAndIsRecovered) {
  const OakCorner c;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const Description d = twoInstructions(c, [](const Instruction& in) {
      return in.start_frame == StartFrame::kCardinal && in.anchor == Anchor::kNext && in.name_out && !in.name_along;
    }, seed);
    ASSERT_EQ(d.actions.size(), 2u);
    EXPECT_EQ(occurrences(d.sentences[0], "Main Street"), 1) << d.sentences[0];
    EXPECT_NE(d.sentences[0].find("north"), std::string::npos) << d.sentences[0];
    EXPECT_EQ(checkTextRules(c.map, c.mdp, d).total(), 0) << d.text() << checkTextRules(c.map, c.mdp, d).toJson().dump();
    const Grounding g = groundText(c.map, c.mdp, d.text());  // the first instruction (the goal reads two ways)
    ASSERT_FALSE(g.actions.empty()) << d.text();
    EXPECT_EQ(g.actions.front(), d.actions.front()) << d.text();
  }
  // Where the instruction names the street it follows anyway, the start does not name it a second time.
  const Description along = twoInstructions(c, [](const Instruction& in) {
    return in.start_frame == StartFrame::kCardinal && in.name_along && in.along_street == 0;
  }, 1);
  if (!along.actions.empty()) {
    EXPECT_EQ(occurrences(along.sentences[0], "Main Street"), 1) << along.sentences[0];
  }
}

// Turning onto the street the anchor names: "When you reach Oak Street, turn right onto it." — the name once, and
// the grounder takes "it" for the street turned into.
TEST(TextRules, TurnOntoTheAnchorStreetNamesItOnceAndIsRecovered) {
  const OakCorner c;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const Description d = twoInstructions(c, [](const Instruction& in) {
      return in.anchor == Anchor::kCrossStreet && in.anchor_street == 1 && in.name_out && in.out_street == 1;
    }, seed);
    ASSERT_EQ(d.actions.size(), 2u);
    const std::string& s = d.sentences[0];
    EXPECT_EQ(occurrences(s, "Oak Street"), 1) << s;
    EXPECT_LT(s.find("Oak Street"), s.find(" it")) << s;
    EXPECT_EQ(checkTextRules(c.map, c.mdp, d).counts.count("street named twice in one sentence"), 0u) << s;
    const Grounding g = groundText(c.map, c.mdp, d.text());  // the first instruction (the goal reads two ways)
    ASSERT_FALSE(g.actions.empty()) << d.text();
    EXPECT_EQ(g.actions.front(), d.actions.front()) << d.text();
  }
}

TEST(TextRules, StreetTwiceInOneSentenceAndNamesInsideLongerNames) {
  const OakCorner c;
  const Description d = describeRoute(c.map, c.mdp, DirectionsModel::turnByTurnBaseline(), DescribeMode::kSample, 1);
  Description b = d;
  b.sentences[0] = "Turn right onto Oak Street at Oak Street.";
  EXPECT_EQ(checkTextRules(c.map, c.mdp, b).counts["street named twice in one sentence"], 1);
  // "Main Street" inside the landmark's name is not the street said again.
  Landmark kiosk;
  kiosk.name = "Main Street Kiosk";
  kiosk.category = "shop=kiosk";
  kiosk.position = {5.0, -100.0};
  b.sentences[0] = "Walk along Main Street past Main Street Kiosk and turn right.";
  const WalkingMap with_kiosk = WalkingMap::fromParts(
      {{0.0, -300.0}, {0.0, 0.0}, {0.0, 300.0}, {300.0, 0.0}}, c.map.edges(), c.map.streets(), {c.map.landmarks()[0], kiosk});
  EXPECT_EQ(checkTextRules(with_kiosk, c.mdp, b).counts.count("street named twice in one sentence"), 0u);
  EXPECT_EQ(checkTextRules(c.map, c.mdp, b).counts["street named twice in one sentence"], 1);
}

// Streets mapped as several ways of one name (a street id per edge, alternating): the repeat filter compares names,
// so "Follow X" right after "onto X" is dropped even where the two mentions are different ways of X.
TEST(TextRules, RepeatFilterComparesStreetsByName) {
  StreetGridOptions o;
  o.columns = o.rows = 8;
  o.spacing_m = 80.0;
  o.landmarks = 10;
  o.seed = 3;
  const WalkingMap grid = makeStreetGrid(o);
  std::vector<Street> streets = grid.streets();
  std::vector<StreetEdge> edges = grid.edges();
  const int n = static_cast<int>(streets.size());
  streets.insert(streets.end(), grid.streets().begin(), grid.streets().end());
  for (std::size_t e = 0; e < edges.size(); e += 2) edges[e].street += n;
  const WalkingMap map = WalkingMap::fromParts(grid.nodes(), edges, streets, grid.landmarks());
  const InstructionMdp mdp = InstructionMdp::build(map, planRoute(map, Eigen::Vector2d(5, 3), Eigen::Vector2d(540, 470)));
  int raw = 0, filtered = 0;
  for (const DirectionsModel& model : {DirectionsModel::streetTeacher(), DirectionsModel::turnByTurnBaseline()}) {
    for (std::uint64_t seed = 0; seed < 30; ++seed) {
      auto repeats = [&](bool filter) {
        const Description d = describeRoute(map, mdp, model, DescribeMode::kSample, seed, filter);
        auto counts = checkTextRules(map, mdp, d).counts;
        return counts["street named in consecutive sentences"] + counts["street named twice in one sentence"];
      };
      raw += repeats(false);
      filtered += repeats(true);
    }
  }
  std::printf("street names repeated: %d in the raw samples, %d after the filter\n", raw, filtered);
  EXPECT_GT(raw, 10);  // the filter has work to do
  EXPECT_EQ(filtered, 0);  // two anchors at one street included: the later one anchors otherwise
}

// A landmark that carries the street's name (a stop called "Oak Street") passed in a sentence that also follows
// Oak Street by name: the filter drops "Follow Oak Street".
TEST(TextRules, RepeatFilterDropsTheStreetALandmarkNamesAlready) {
  const OakCorner c;
  const WalkingMap map = c.withOakStreetStop(Eigen::Vector2d(60.0, 6.0));
  const InstructionMdp mdp = InstructionMdp::build(map, c.mdp.route());
  const auto [begin, end] = mdp.actionsFrom(1);  // from the corner, along Oak Street
  int tried = 0;
  for (int a = begin; a < end; ++a) {
    const Instruction& in = mdp.actions()[a].instruction;
    if (in.passing_landmark != 1 || !in.name_along || in.along_street != 1) continue;
    ++tried;
    const std::vector<int> out = avoidRepeatedStreetNames(map, mdp, {a});
    ASSERT_EQ(out.size(), 1u);
    const Instruction& kept = mdp.actions()[out[0]].instruction;
    EXPECT_FALSE(kept.name_along) << in.toJson().dump();
    EXPECT_EQ(kept.passing_landmark, 1);
    EXPECT_EQ(kept.to, in.to);
  }
  EXPECT_GT(tried, 0);
}

// "Turn right at Oak Street. / You pass Oak Street on your left." (a stop of the street's name, tuning seed 102's
// "Fork left when you get to Boulevard des Moulins. / You pass Boulevard des Moulins on your left."): the later
// sentence leaves the stop unsaid and the earlier keeps its anchor (a filter that kept the stop would re-anchor the
// earlier sentence instead).
TEST(TextRules, RepeatFilterDropsAPassingLandmarkNamedJustBefore) {
  const OakCorner c;
  const WalkingMap map = c.withOakStreetStop(Eigen::Vector2d(60.0, 6.0));
  const InstructionMdp mdp = InstructionMdp::build(map, c.mdp.route());
  const int goal = static_cast<int>(mdp.route().points.size()) - 1;
  int tried = 0;
  for (int a = mdp.actionsFrom(0).first; a < mdp.actionsFrom(0).second; ++a) {
    const Instruction& first = mdp.actions()[a].instruction;
    if (first.to != 1 || first.anchor != Anchor::kCrossStreet || first.anchor_street != 1 || first.name_out) continue;
    for (int b = mdp.actionsFrom(1).first; b < mdp.actionsFrom(1).second; ++b) {
      const Instruction& second = mdp.actions()[b].instruction;
      if (second.to != goal || second.passing_landmark != 1 || second.name_along) continue;
      ++tried;
      const std::vector<int> out = avoidRepeatedStreetNames(map, mdp, {a, b});
      ASSERT_EQ(out.size(), 2u);
      EXPECT_EQ(out[0], a);
      EXPECT_EQ(mdp.actions()[out[1]].instruction.passing_landmark, -1) << second.toJson().dump();
      EXPECT_EQ(mdp.actions()[out[1]].instruction.anchor, second.anchor);
    }
  }
  EXPECT_GT(tried, 0);
}

// Main Street runs north to (0, 0) and goes on as Elm Street; Oak Street leaves there to the east. The route goes
// straight on from Main Street into Elm Street.
struct ElmCorner {
  WalkingMap map;
  InstructionMdp mdp;
  ElmCorner() : map(build()), mdp(InstructionMdp::build(map, planRoute(map, Eigen::Vector2d(0.0, -200.0),
                                                                        Eigen::Vector2d(0.0, 150.0)))) {}
  static WalkingMap build() {
    std::vector<Eigen::Vector2d> nodes = {{0.0, -300.0}, {0.0, 0.0}, {0.0, 300.0}, {300.0, 0.0}};
    std::vector<Street> streets(3);
    streets[0].name = "Main Street";
    streets[1].name = "Elm Street";
    streets[2].name = "Oak Street";
    return WalkingMap::fromParts(nodes, {edge(0, 1, 0), edge(1, 2, 1), edge(1, 3, 2)}, streets, {});
  }
};

// Going straight on into the street the anchor names is said as that ("Go straight on into Elm Street."), never as
// crossing it ("Carry straight on over Elm Street, onto it."), which the check flags.
TEST(TextRules, StraightOnIntoTheAnchorStreetDoesNotCrossIt) {
  const ElmCorner c;
  int found = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    Description d;
    const auto [begin, end] = c.mdp.actionsFrom(0);
    for (int a = begin; a < end; ++a) {
      const Instruction& in = c.mdp.actions()[a].instruction;
      if (in.anchor == Anchor::kCrossStreet && in.anchor_street == 1 && in.turn == TurnDirection::kStraight &&
          in.turn_frame == TurnFrame::kEgocentric && in.name_out && in.out_street == 1) {
        d.actions = {a};
        d.instructions = {in};
        break;
      }
    }
    if (d.actions.empty()) continue;
    ++found;
    renderDescription(c.map, c.mdp.route(), d, seed);
    ASSERT_FALSE(d.sentences.empty());
    const std::string& s = d.sentences[0];
    EXPECT_EQ(occurrences(s, "Elm Street"), 1) << s;
    EXPECT_EQ(s.find("cross"), std::string::npos) << s;
    EXPECT_EQ(s.find(" over "), std::string::npos) << s;
    EXPECT_EQ(checkTextRules(c.map, c.mdp, d).counts.count("crosses the street it goes onto"), 0u) << s;
    Description b = d;
    b.sentences[0] = "Carry straight on over Elm Street, onto it.";
    EXPECT_EQ(checkTextRules(c.map, c.mdp, b).counts["crosses the street it goes onto"], 1);
  }
  EXPECT_GT(found, 0) << "the MDP offers no straight-on instruction anchored at Elm Street";
}

// A stop called "Oak Street" 3 m from the goal on Oak Street, the bakery 9 m from it: a closing sentence after
// turning onto Oak Street by name places the goal by the bakery, never "by Oak Street" (the name twice in a row).
TEST(TextRules, GoalIsNotPlacedByTheStreetJustNamed) {
  const OakCorner c;
  const WalkingMap map = c.withOakStreetStop(Eigen::Vector2d(121.0, 3.0));
  const InstructionMdp mdp = InstructionMdp::build(map, c.mdp.route());
  const int goal = static_cast<int>(mdp.route().points.size()) - 1;
  int tried = 0;
  // One sentence turning onto Oak Street and arriving, or two: onto Oak Street, then on to the goal.
  std::vector<std::vector<int>> plans;
  for (int a = mdp.actionsFrom(0).first; a < mdp.actionsFrom(0).second; ++a) {
    const Instruction& in = mdp.actions()[a].instruction;
    if (!in.name_out || in.out_street != 1 || in.anchor_landmark >= 0) continue;
    if (in.to == goal) plans.push_back({a});
    for (int b = mdp.actionsFrom(in.to).first; in.to != goal && b < mdp.actionsFrom(in.to).second; ++b) {
      const Instruction& next = mdp.actions()[b].instruction;
      if (next.to == goal && next.anchor == Anchor::kGoal && !next.name_along && !next.name_out) plans.push_back({a, b});
    }
  }
  for (const std::vector<int>& plan : plans) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      Description d;
      d.actions = plan;
      for (const int a : plan) d.instructions.push_back(mdp.actions()[a].instruction);
      renderDescription(map, mdp.route(), d, seed);
      ++tried;
      const std::string& last = d.sentences.back();
      EXPECT_EQ(last.find("by Oak Street"), std::string::npos) << d.text();
      EXPECT_NE(last.find("Corner Bakery"), std::string::npos) << d.text();
      EXPECT_EQ(checkTextRules(map, mdp, d).counts.count("closing sentence neither names nor places the goal"), 0u)
          << d.text();
    }
  }
  EXPECT_GT(tried, 0);
}

// Main Street runs north through X at (0, 0) and meets X again at (0, 100), X bending round from (100, 0): the
// route crosses X and turns right into it at the next junction, where Lemon Lane also leaves to the right. The later sentence needs X (the turn into it), so
// the earlier one anchors otherwise ("At the next junction, go straight on.").
TEST(TextRules, CrossingAStreetAndTurningIntoItNamesItOnce) {
  // Lemon Lane leaves to the right 3° from Rue des Orangers where the route turns: too close to tell apart by the
  // turn, a side pick or a way count, so the turn must name Rue des Orangers and the later sentence has no twin
  // without the name; the earlier one must anchor otherwise.
  std::vector<Eigen::Vector2d> nodes = {{0.0, -300.0}, {0.0, 0.0}, {0.0, 100.0}, {0.0, 300.0},
                                        {-100.0, 0.0}, {100.0, 0.0}, {100.0, 100.0}, {100.0, 95.0}};
  std::vector<Street> streets(3);
  streets[0].name = "Main Street";
  streets[1].name = "Rue des Orangers";
  streets[2].name = "Lemon Lane";
  const WalkingMap map = WalkingMap::fromParts(nodes,
                                               {edge(0, 1, 0), edge(1, 2, 0), edge(2, 3, 0), edge(4, 1, 1), edge(1, 5, 1),
                                                edge(5, 6, 1), edge(6, 2, 1), edge(2, 7, 2)},
                                               streets, {});
  const InstructionMdp mdp = InstructionMdp::build(map, planRoute(map, Eigen::Vector2d(0.0, -150.0), Eigen::Vector2d(60.0, 100.0)));
  ASSERT_GE(mdp.route().points.size(), 4u);  // start, the crossing, the turn, the goal
  int tried = 0;
  for (int a = mdp.actionsFrom(0).first; a < mdp.actionsFrom(0).second; ++a) {
    const Instruction& first = mdp.actions()[a].instruction;
    if (first.anchor != Anchor::kCrossStreet || first.anchor_street != 1 || first.turn != TurnDirection::kStraight ||
        first.name_along || first.name_out || first.start_frame == StartFrame::kStreet || first.start_landmark >= 0) {
      continue;
    }
    for (int b = mdp.actionsFrom(first.to).first; b < mdp.actionsFrom(first.to).second; ++b) {
      const Instruction& second = mdp.actions()[b].instruction;
      if (second.anchor != Anchor::kCrossStreet || second.anchor_street != 1 || second.turn != TurnDirection::kRight ||
          second.name_along || !second.name_out || second.out_street != 1) {
        continue;
      }
      ++tried;
      const std::vector<int> out = avoidRepeatedStreetNames(map, mdp, {a, b});
      ASSERT_EQ(out.size(), 2u);
      const Instruction& x = mdp.actions()[out[0]].instruction;
      const Instruction& y = mdp.actions()[out[1]].instruction;
      EXPECT_EQ(x.to, first.to);
      EXPECT_EQ(x.turn, first.turn);
      EXPECT_EQ(y.to, second.to);
      // Only the later sentence says the name (its anchor, and "onto it" for the turn).
      std::vector<std::string> xs = namesSaid(map, x), ys = namesSaid(map, y);
      EXPECT_EQ(std::count(xs.begin(), xs.end(), "Rue des Orangers"), 0) << x.toJson().dump() << " / " << y.toJson().dump();
      EXPECT_GE(std::count(ys.begin(), ys.end(), "Rue des Orangers"), 1) << y.toJson().dump();
      Description d;
      d.actions = out;
      d.instructions = {x, y};
      renderDescription(map, mdp.route(), d, 1);
      EXPECT_EQ(checkTextRules(map, mdp, d).counts.count("street named in consecutive sentences"), 0u) << d.text();
    }
  }
  EXPECT_GT(tried, 0) << "the MDP offers no pair of anchors at Rue des Orangers";
}

}  // namespace
}  // namespace hnav::directions
