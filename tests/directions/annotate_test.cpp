// Grounding raw text in the instruction MDP: what the text analysis finds (fuzzy street names, counters,
// distances, turns), hand-written descriptions with a known grounding, and descriptions rendered by our own
// templates from known trajectories, which annotate must recover exactly.

#include <gtest/gtest.h>

#include <algorithm>

#include "hnav/core/error.hpp"
#include "hnav/directions/annotate.hpp"
#include "hnav/directions/describe.hpp"
#include "hnav/core/io.hpp"
#include "hnav/directions/follower.hpp"
#include "hnav/directions/route_picture.hpp"
#include "hnav/directions/street_grid.hpp"
#include "test_support.hpp"

namespace hnav::directions {
namespace {

const Eigen::Vector2d kGridStart(5.0, 3.0), kGridGoal(600.0, 620.0);

// A grid whose streets along and across the test route carry real-world names (French, German, English).
WalkingMap renamedGrid() {
  StreetGridOptions o;
  o.seed = 3;
  const WalkingMap grid = makeStreetGrid(o);
  const Route route = planRoute(grid, kGridStart, kGridGoal);
  std::vector<int> ids;
  for (const DecisionPoint& p : route.points) {
    for (const int s : {p.street_out, p.street_in}) {
      if (s >= 0 && std::find(ids.begin(), ids.end(), s) == ids.end()) ids.push_back(s);
    }
    for (const Branch& b : p.branches) {
      if (b.street >= 0 && std::find(ids.begin(), ids.end(), b.street) == ids.end()) ids.push_back(b.street);
    }
  }
  std::vector<Street> streets = grid.streets();
  const char* const names[] = {"Rue Grimaldi", "Altonaer Straße", "Boulevard des Moulins", "Avenue de la Costa",
                               "Bachstraße", "Straße des 17. Juni", "Quai Antoine 1er", "Rue Princesse Caroline"};
  EXPECT_GE(ids.size(), std::size(names));
  for (std::size_t k = 0; k < std::size(names) && k < ids.size(); ++k) streets[ids[k]].name = names[k];
  return WalkingMap::fromParts(grid.nodes(), grid.edges(), streets, grid.landmarks(), grid.projection());
}

int streetId(const WalkingMap& map, const std::string& name) {
  for (std::size_t k = 0; k < map.streets().size(); ++k) {
    if (map.streets()[k].name == name) return static_cast<int>(k);
  }
  return -1;
}

// The street candidates of the first name mention of `text`.
std::vector<int> streetsNamed(const WalkingMap& map, const InstructionMdp& mdp, const std::string& text) {
  std::vector<int> out;
  for (const Mention& m : analyseText(map, mdp, text).mentions) {
    if (m.kind != MentionKind::kName) continue;
    for (const NameCandidate& c : m.candidates) {
      if (!c.landmark) out.push_back(c.id);
    }
    break;
  }
  return out;
}

class AnnotateGrid : public ::testing::Test {
 protected:
  AnnotateGrid()
      : map_(renamedGrid()),
        mdp_(InstructionMdp::build(map_, planRoute(map_, kGridStart, kGridGoal))) {}
  WalkingMap map_;
  InstructionMdp mdp_;
};

TEST_F(AnnotateGrid, FindsStreetNamesFuzzily) {
  const int grimaldi = streetId(map_, "Rue Grimaldi"), altonaer = streetId(map_, "Altonaer Straße");
  const int bach = streetId(map_, "Bachstraße"), juni = streetId(map_, "Straße des 17. Juni");
  const int moulins = streetId(map_, "Boulevard des Moulins");
  for (const char* t : {"Turn left onto Rue Grimaldi.", "turn left onto rue grimaldi", "Take Grimaldi street.",
                        "Follow the Rue Grimaldy."}) {
    const auto c = streetsNamed(map_, mdp_, t);
    EXPECT_NE(std::find(c.begin(), c.end(), grimaldi), c.end()) << t;
  }
  for (const char* t : {"Walk along Altonaer Str. for a while.", "Follow Altonaer Strasse.", "Take the Altonaerstraße."}) {
    const auto c = streetsNamed(map_, mdp_, t);
    EXPECT_NE(std::find(c.begin(), c.end(), altonaer), c.end()) << t;
  }
  EXPECT_EQ(streetsNamed(map_, mdp_, "Go down Bachstr. to the end."), std::vector<int>{bach});
  EXPECT_EQ(streetsNamed(map_, mdp_, "Cross the Strasse des 17. Juni and go on."), std::vector<int>{juni});
  EXPECT_EQ(streetsNamed(map_, mdp_, "Then take the Bd des Moulins."), std::vector<int>{moulins});
  EXPECT_TRUE(streetsNamed(map_, mdp_, "Turn left at the bakery.").empty());
}

TEST_F(AnnotateGrid, FindsTurnsCountersDistancesAndClauses) {
  const std::string text =
      "Walk about 200 m north, then take the second street on the left. Go straight on past two blocks; turn "
      "right at the 3rd intersection and you're there! After a few hundred metres bear left. Turn right twice.";
  const TextAnalysis a = analyseText(map_, mdp_, text);
  EXPECT_EQ(a.segments.size(), 7u);
  auto find = [&](MentionKind kind) {
    std::vector<Mention> out;
    for (const Mention& m : a.mentions) {
      if (m.kind == kind) out.push_back(m);
    }
    return out;
  };
  const auto distances = find(MentionKind::kDistance);
  ASSERT_EQ(distances.size(), 2u);
  EXPECT_EQ(distances[0].metres, 200.0);
  EXPECT_EQ(distances[1].metres, 300.0);
  EXPECT_GT(distances[1].tolerance, distances[0].tolerance);
  const auto counters = find(MentionKind::kCounter);
  ASSERT_EQ(counters.size(), 3u);
  EXPECT_EQ(counters[0].count, 2);
  EXPECT_EQ(counters[0].count_kind, 2);  // streets on a side
  EXPECT_EQ(counters[1].count, 2);       // "two blocks"
  EXPECT_EQ(counters[2].count, 3);
  EXPECT_EQ(counters[2].count_kind, 1);  // intersections
  const auto turns = find(MentionKind::kTurn);
  ASSERT_EQ(turns.size(), 4u);
  EXPECT_EQ(turns[0].side, 1);  // "the second street on the left" is the turn side
  EXPECT_EQ(turns[1].side, -1);
  EXPECT_EQ(turns[2].degree, 1);  // bear left
  EXPECT_EQ(find(MentionKind::kCardinal).size(), 1u);
  EXPECT_EQ(find(MentionKind::kGoal).size(), 1u);
  ASSERT_EQ(find(MentionKind::kTimes).size(), 1u);
  EXPECT_EQ(find(MentionKind::kTimes)[0].count, 2);
  // "right there" and "on your left" are no turns.
  const TextAnalysis b = analyseText(map_, mdp_, "The cafe is right there, with the bank on your left.");
  for (const Mention& m : b.mentions) EXPECT_NE(m.kind, MentionKind::kTurn) << m.toJson().dump();
}

// Samples descriptions of `mdp` from several models, renders them with our templates and grounds the text:
// the grounding must be exactly the sampled trajectory.
// At least `min_exact` of the descriptions must be recovered exactly and `min_found` of their instructions found.
void expectRecovery(const char* name, const WalkingMap& map, const InstructionMdp& mdp, int seeds, double min_exact,
                    double min_found) {
  int total = 0, recovered = 0, instructions = 0, found = 0;
  DirectionsModel uniform;
  uniform.weights.assign(uniform.space.size(), 0.0);
  const DirectionsModel models[] = {DirectionsModel::turnByTurnBaseline(), DirectionsModel::landmarkTeacher(),
                                    DirectionsModel::streetTeacher(), uniform};
  for (const DirectionsModel& model : models) {
    for (int s = 0; s < seeds; ++s) {
      const Description d = describeRoute(map, mdp, model, DescribeMode::kSample, 100 + s, false);
      const Grounding g = groundText(map, mdp, d.text());
      ++total;
      instructions += static_cast<int>(d.actions.size());
      for (const int a : d.actions) found += std::count(g.actions.begin(), g.actions.end(), a) > 0 ? 1 : 0;
      if (g.actions == d.actions) {
        ++recovered;
        EXPECT_GT(g.confidence, 0.9) << d.text();
        continue;
      }
      std::string diff;
      for (std::size_t k = 0; k < std::max(g.actions.size(), d.actions.size()); ++k) {
        const std::string want = k < d.actions.size() ? mdp.actions()[d.actions[k]].instruction.toJson().dump() : "-";
        const std::string got = k < g.actions.size() ? mdp.actions()[g.actions[k]].instruction.toJson().dump() : "-";
        if (want != got) diff += "\n  #" + std::to_string(k) + " want " + want + "\n     got  " + got;
      }
      std::string mentions;
      for (const Mention& m : analyseText(map, mdp, d.text()).mentions) {
        mentions += "\n    '" + d.text().substr(m.begin, m.end - m.begin) + "' " + m.toJson().dump();
      }
      if (getenv("HNAV_DEBUG") != nullptr) ADD_FAILURE() << model.name << " seed " << s << ": " << d.text() << diff << mentions;
    }
  }
  std::printf("%s: %d / %d rendered descriptions recovered exactly, %d / %d instructions\n", name, recovered, total,
              found, instructions);
  EXPECT_GE(recovered, min_exact * total);
  EXPECT_GE(found, min_found * instructions);
}

// Distances said in 50 m steps (100 m above 300 m) make several distance anchors read alike ("about 200 m"),
// so a few rendered descriptions ground on a neighbouring, equally valid trajectory.
TEST_F(AnnotateGrid, RecoversTrajectoriesRenderedByTemplates) {
  expectRecovery("grid", map_, mdp_, 12, 0.85, 0.95);
}

TEST(Annotate, MonacoRecoversRenderedTrajectories) {
  HNAV_REQUIRE_DATA(path, "osm/monaco.osm.gz");
  const WalkingMap map = WalkingMap::load(path);
  const InstructionMdp mdp = InstructionMdp::build(map, planRoute(map, GeoPoint{43.7396, 7.4277}, GeoPoint{43.7314, 7.4198}));
  expectRecovery("Monaco", map, mdp, 5, 0.7, 0.93);
}

// A hand-written description and the grounding a person checked on the route's picture: where each instruction
// ends, its turn, and the street or anchor it names.
struct Expected {
  int to;
  TurnDirection turn;
  const char* street;  // name_out street, "" for none
  Anchor anchor;
};

void expectGrounding(const std::filesystem::path& osm, GeoPoint from, GeoPoint to, const std::string& text,
                     const std::vector<Expected>& expected, double min_confidence) {
  const WalkingMap map = WalkingMap::load(osm);
  const InstructionMdp mdp = InstructionMdp::build(map, planRoute(map, from, to));
  const Grounding g = groundText(map, mdp, text);
  if (getenv("HNAV_DEBUG") != nullptr) std::printf("%s\n", g.toJson(mdp).dump(1).c_str());
  ASSERT_EQ(g.actions.size(), expected.size()) << g.toJson(mdp).dump(1);
  for (std::size_t k = 0; k < expected.size(); ++k) {
    const Instruction& in = mdp.actions()[g.actions[k]].instruction;
    EXPECT_EQ(in.to, expected[k].to) << "instruction " << k;
    EXPECT_EQ(in.turn, expected[k].turn) << "instruction " << k;
    EXPECT_EQ(in.anchor, expected[k].anchor) << "instruction " << k;
    EXPECT_EQ(in.name_out ? map.streets()[in.out_street].name : std::string(), expected[k].street) << "instruction " << k;
  }
  EXPECT_GE(g.confidence, min_confidence);
}

TEST(Annotate, HandWrittenBerlinDescription) {
  HNAV_REQUIRE_DATA(path, "osm/berlin-siegessaeule.osm.gz");
  using T = TurnDirection;
  expectGrounding(path, GeoPoint{52.5138, 13.3420}, GeoPoint{52.5168, 13.3542},
                  "Head east on Straße des 17. Juni for about 450 m. Turn left onto the footpath, then right, and right "
                  "again onto Altonaer Straße. Turn left onto Großer Stern and follow it for about 200 m. Bear left onto "
                  "Spreeweg; your destination is about 270 m ahead.",
                  // Where each instruction ends and its turn are as a person checked them on the route's picture.
                  // The stranger recipient has no distance anchor ending at 2 ("450 m" is said as 500 m, and the
                  // junctions around 2 are too close together to be told apart by distance), so the first
                  // instruction grounds on the landmark anchor there; "turn left onto Großer Stern" grounds on
                  // the cross street, equally valid. The footway walked into 5 and the ones round the Großer Stern
                  // include sidewalks a stranger takes for the street beside (RecipientOptions::sidewalk_offset_m):
                  // "right again onto Altonaer Straße" grounds on that street as the anchor, and the stretch to 9
                  // counts three junctions (a sidewalk of the Großer Stern meets the way there).
                  {{2, T::kLeft, "", Anchor::kLandmark}, {3, T::kRight, "", Anchor::kNext},
                   {4, T::kStraight, "", Anchor::kNext},  // a crossing the text skips
                   {5, T::kRight, "Altonaer Straße", Anchor::kCrossStreet},
                   {6, T::kLeft, "Großer Stern", Anchor::kCrossStreet},
                   {9, T::kSlightLeft, "Spreeweg", Anchor::kCounter}, {12, T::kStraight, "", Anchor::kMetric}},
                  0.75);
}

TEST(Annotate, HandWrittenMonacoDescription) {
  HNAV_REQUIRE_DATA(path, "osm/monaco.osm.gz");
  using T = TurnDirection;
  expectGrounding(path, GeoPoint{43.7396, 7.4277}, GeoPoint{43.7314, 7.4198},
                  "Head south and turn left onto Place du Casino. Follow Place du Casino, keep right twice, then fork "
                  "left into Avenue de Monte-Carlo. Avenue de Monte-Carlo becomes Avenue d'Ostende; stay on it for "
                  "about 400 m. Carry straight on onto Boulevard Albert 1er and follow it for roughly 500 m. At the end "
                  "of Boulevard Albert 1er go straight on, and after about 300 m you reach your destination.",
                  // Under the stranger recipient: the second "keep right" (at 3) is at a service road, a junction
                  // a stranger on Place du Casino does not notice, so "keep right twice" grounds on the one fork
                  // at 2 and the way on through 3 needs no instruction. Boulevard Albert 1er ends at 25, a fork
                  // where straight on is not obvious to a stranger: the text says nothing there, so the grounding
                  // inserts "keep right" (no clause) and the goal is the last "after about 300 m". The route
                  // starts on a crossing over the street it turns into at 1: the middle of a crossed street is no
                  // junction to a stranger (RecipientOptions::crossings_not_junctions), so "turn left onto Place du
                  // Casino" grounds on the street as the anchor; "keep right …, then fork left" is one double turn
                  // (right at 2, left at 4: the junction at 3 is a service road the stranger does not notice), and
                  // "becomes Avenue d'Ostende" is straight on at that cross street (its sidewalk meets the way).
                  {{1, T::kLeft, "Place du Casino", Anchor::kCrossStreet},
                   {4, T::kSlightRight, "Avenue de Monte-Carlo", Anchor::kCrossCategory},
                   {9, T::kStraight, "", Anchor::kCrossStreet},
                   // "about 400 m" is matched by the clause before it; the stretch to 14 counts two junctions.
                   {14, T::kStraight, "Boulevard Albert 1er", Anchor::kCounter},
                   {24, T::kStraight, "", Anchor::kCrossStreet}, {25, T::kSlightRight, "", Anchor::kNext},
                   {27, T::kStraight, "", Anchor::kGoal}},
                  0.75);
}

TEST_F(AnnotateGrid, PicturesShowNumberedInstructionsAndTheirText) {
  hnav::testing::TempDir dir;
  const Description d = describeRoute(map_, mdp_, DirectionsModel::landmarkTeacher(), DescribeMode::kSample, 3);
  std::vector<NumberedInstruction> numbered = numberedInstructions(d);
  numbered.front().text = "Walk past <Café & Bar>";
  saveRoutePictures(map_, mdp_.route(), numbered, dir / "r.png", dir / "r.svg", 600, "title");
  EXPECT_TRUE(std::filesystem::exists(dir / "r.png"));
  const std::string svg = readFile(dir / "r.svg");
  EXPECT_TRUE(svg.starts_with("<svg ")) << svg.substr(0, 80);
  EXPECT_TRUE(svg.ends_with("</svg>\n"));
  EXPECT_NE(svg.find("1. Walk past &lt;Café &amp; Bar&gt;"), std::string::npos);
  // One marker per instruction end and one dot per decision point on the way.
  std::size_t circles = 0;
  for (std::size_t p = svg.find("<circle"); p != std::string::npos; p = svg.find("<circle", p + 1)) ++circles;
  EXPECT_GE(circles, numbered.size() + mdp_.route().points.size() - 2);
  EXPECT_NE(svg.find(">" + std::to_string(numbered.size()) + "</text>"), std::string::npos);
}

TEST_F(AnnotateGrid, RejectsBadOptions) {
  GroundingOptions o;
  o.max_group = 0;
  EXPECT_THROW(groundText(map_, mdp_, "Turn left.", o), InputError);
  o = {};
  o.unmatched_penalty = -1.0;
  EXPECT_THROW(groundText(map_, mdp_, "Turn left.", o), InputError);
  // No mentions at all: some valid trajectory, confidence 0.
  const Grounding g = groundText(map_, mdp_, "");
  EXPECT_EQ(g.confidence, 0.0);
  EXPECT_TRUE(followDescription(map_, mdp_.route(), [&] {
                std::vector<Instruction> out;
                for (const int a : g.actions) out.push_back(mdp_.actions()[a].instruction);
                return out;
              }()).ok);
}

}  // namespace
}  // namespace hnav::directions
