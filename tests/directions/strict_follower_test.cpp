// The strict follower (an independent stranger): every description of the shipped models reaches the goal on
// generated street grids; wrong instructions are caught with a reason; the stranger's rules (unnoticed
// footways, counting up to three, landmark cues) hold in the MDP; and, with the shared data, the report over
// random routes in Monaco and Berlin.

#include <gtest/gtest.h>

#include <filesystem>

#include "hnav/core/error.hpp"
#include "hnav/directions/benchmark.hpp"
#include "hnav/directions/describe.hpp"
#include "hnav/directions/follower_report.hpp"
#include "hnav/directions/strict_follower.hpp"
#include "hnav/directions/street_grid.hpp"
#include "test_support.hpp"

namespace hnav::directions {
namespace {

std::vector<DirectionsModel> shippedModels() {
  std::vector<DirectionsModel> models = {DirectionsModel::turnByTurnBaseline(), DirectionsModel::landmarkTeacher(),
                                         DirectionsModel::streetTeacher()};
  const std::filesystem::path dir = std::filesystem::path(HNAV_SOURCE_DIR) / "data" / "models";
  for (const char* name : {"style-landmark", "style-street", "written-all", "written-train"}) {
    if (std::filesystem::exists(dir / (std::string(name) + ".json"))) {
      models.push_back(DirectionsModel::load(dir / (std::string(name) + ".json")));
    }
  }
  return models;
}

TEST(StrictFollower, EveryModelReachesTheGoalOnGrids) {
  int described = 0;
  for (const std::uint64_t seed : {1u, 2u, 3u}) {
    StreetGridOptions o;
    o.columns = o.rows = 10;
    o.landmarks = 40;
    o.seed = seed;
    const WalkingMap map = makeStreetGrid(o);
    const std::vector<Route> routes = randomRoutes(map, 8, 300.0, 2000.0, seed);
    for (const Route& route : routes) {
      const InstructionMdp mdp = InstructionMdp::build(map, route);
      for (const DirectionsModel& model : shippedModels()) {
        const Description d = describeRoute(map, mdp, model, DescribeMode::kSample, seed);
        const StrictFollowResult r = followStrictly(map, mdp.route(), d.instructions);
        ASSERT_TRUE(r.reached) << model.name << ": " << r.reason << " at instruction " << r.failed_instruction << ": "
                               << d.text();
        EXPECT_EQ(r.left_route_at, -1);
        EXPECT_EQ(countTurnsOntoCurrentStreet(map, mdp.route(), d), 0) << d.text();
        ++described;
      }
    }
  }
  EXPECT_GE(described, 3 * 8 * 3);
}

// One grid route with a left turn at (4,0) (the 4th intersection), then the goal.
struct TurnRoute {
  WalkingMap map;
  Route route;
  Instruction first, last;
};

TurnRoute turnRoute() {
  StreetGridOptions o;
  o.columns = 6;
  o.rows = 4;
  o.missing_fraction = 0.0;
  o.landmarks = 0;
  TurnRoute t{makeStreetGrid(o), {}, {}, {}};
  t.route = planRoute(t.map, Eigen::Vector2d(5.0, 0.0), Eigen::Vector2d(360.0, 60.0));
  t.first.from = 0, t.first.to = 4;
  t.first.start_frame = StartFrame::kCardinal;
  t.first.start_cardinal = 2;  // east
  t.first.anchor = Anchor::kCounter;
  t.first.counter = 4;
  t.first.turn_frame = TurnFrame::kEgocentric;
  t.first.turn = TurnDirection::kLeft;
  t.last.from = 4, t.last.to = 5;
  t.last.anchor = Anchor::kGoal;
  return t;
}

TEST(StrictFollower, CatchesWrongInstructionsWithAReason) {
  TurnRoute t = turnRoute();
  ASSERT_EQ(t.route.points.size(), 6u);
  // "The fourth intersection" is further than the stranger counts (max_count 3); one who counts to four gets there.
  StrictFollowResult r = followStrictly(t.map, t.route, std::vector<Instruction>{t.first, t.last});
  EXPECT_FALSE(r.reached);
  EXPECT_EQ(r.reason, "counts further than a stranger keeps track of");
  RecipientOptions four;
  four.max_count = 4;
  r = followStrictly(t.map, t.route, std::vector<Instruction>{t.first, t.last}, four);
  EXPECT_TRUE(r.reached) << r.reason;
  // Miscounted: it turns at the 3rd intersection and leaves the route there.
  Instruction wrong = t.first;
  wrong.counter = 3;
  r = followStrictly(t.map, t.route, std::vector<Instruction>{wrong, t.last});
  EXPECT_FALSE(r.reached);
  EXPECT_NE(r.left_route_at, -1);
  // Set off west: it never gets there.
  wrong = t.first;
  wrong.start_cardinal = 6;
  r = followStrictly(t.map, t.route, std::vector<Instruction>{wrong, t.last});
  EXPECT_FALSE(r.reached);
  EXPECT_EQ(r.failed_instruction, 0);
  // No turn said at (4,0): straight on is the default, so it walks on past the goal street.
  wrong = t.first;
  wrong.turn = TurnDirection::kStraight;
  r = followStrictly(t.map, t.route, std::vector<Instruction>{wrong, t.last});
  EXPECT_FALSE(r.reached);
  // A start without any direction, and an empty description.
  wrong = t.first;
  wrong.start_frame = StartFrame::kNone;
  r = followStrictly(t.map, t.route, std::vector<Instruction>{wrong, t.last});
  EXPECT_EQ(r.reason, "the start gives no direction");
  EXPECT_FALSE(followStrictly(t.map, t.route, std::vector<Instruction>{}).reached);
  // The goal described by a distance far off.
  Instruction far = t.last;
  far.anchor = Anchor::kMetric;
  far.metric_m = 400.0;
  r = followStrictly(t.map, t.route, std::vector<Instruction>{t.first, far}, four);
  EXPECT_EQ(r.reason, "the distance to the goal is wrong");
}

// A count of two or more only over max_count_m (default 400 m): "the fourth intersection" 355 m on is followed,
// not when the stranger keeps count over 300 m only; the MDP then offers no count over more than 300 m.
TEST(StrictFollower, CountsOnlyOverAShortStretch) {
  const TurnRoute t = turnRoute();
  RecipientOptions four;
  four.max_count = 4;
  const std::vector<Instruction> told = {t.first, t.last};
  StrictFollowResult r = followStrictly(t.map, t.route, told, four);
  EXPECT_TRUE(r.reached) << r.reason;
  four.max_count_m = 300.0;
  r = followStrictly(t.map, t.route, told, four);
  EXPECT_FALSE(r.reached);
  EXPECT_EQ(r.reason, "counts over a longer stretch than a stranger keeps count");
  EXPECT_EQ(r.failed_instruction, 0);
  // Counts of two or more the MDP offers, all and those over more than `over` metres.
  auto counts = [&](double limit, double over) {
    InstructionMdpOptions mo;
    mo.recipient.max_count_m = limit;
    const InstructionMdp mdp = InstructionMdp::build(t.map, t.route, mo);
    std::pair<int, int> n{0, 0};
    for (const MdpAction& a : mdp.actions()) {
      const Instruction& in = a.instruction;
      if ((in.anchor != Anchor::kCounter && in.anchor != Anchor::kSideCounter) || in.counter < 2) continue;
      ++n.first;
      if (mdp.route().points[in.to].along_m - mdp.route().points[in.from].along_m > over) ++n.second;
    }
    return n;
  };
  // The grid's 90 m blocks: "the second / third intersection" (175 / 265 m from the start) fit in 400 m, the
  // second in 200 m, none in 100 m.
  for (const double limit : {400.0, 200.0, 100.0}) {
    const auto [all, over] = counts(limit, limit);
    EXPECT_EQ(over, 0) << limit;
    EXPECT_EQ(all > 0, limit >= 200.0) << limit;
  }
  EXPECT_GT(counts(10000.0, 200.0).second, 0) << "the route has counts over more than 200 m to refuse";
}

TEST(StrictFollower, LandmarkCueTooFarIsNotFound) {
  TurnRoute t = turnRoute();
  std::vector<Landmark> landmarks(2);
  landmarks[0].name = "Near Kiosk";
  landmarks[0].position = Eigen::Vector2d(350.0, -10.0);  // 14 m before the corner
  landmarks[1].name = "Far Bakery";
  landmarks[1].position = Eigen::Vector2d(360.0, 55.0);  // 55 m up the street turned into
  const WalkingMap map = WalkingMap::fromParts(t.map.nodes(), t.map.edges(), t.map.streets(), landmarks);
  Instruction at = t.first;
  at.anchor = Anchor::kLandmark;
  at.anchor_landmark = 0;
  EXPECT_TRUE(followStrictly(map, t.route, std::vector<Instruction>{at, t.last}).reached);
  at.anchor_landmark = 1;
  const StrictFollowResult r = followStrictly(map, t.route, std::vector<Instruction>{at, t.last});
  EXPECT_FALSE(r.reached);
}

TEST(StrictFollower, RejectsBadOptions) {
  RecipientOptions o;
  EXPECT_TRUE(o.isValid(nullptr));
  std::string why;
  o.landmark_cue_m = std::nan("");
  EXPECT_FALSE(o.isValid(&why));
  EXPECT_NE(why.find("landmark_cue_m"), std::string::npos);
  o = RecipientOptions{};
  o.max_count = 0;
  EXPECT_FALSE(o.isValid(&why));
  o = RecipientOptions{};
  o.straight_max_bend_deg = 500.0;
  EXPECT_FALSE(o.isValid(&why));
  TurnRoute t = turnRoute();
  EXPECT_THROW(followStrictly(t.map, t.route, std::vector<Instruction>{t.first}, o), InputError);
  InstructionMdpOptions mo;
  mo.recipient.visible_target_m = -1.0;
  EXPECT_THROW(InstructionMdp::build(t.map, t.route, mo), InputError);
  FollowerReportOptions fo;
  fo.max_route_m = 10.0;  // below min_route_m
  EXPECT_FALSE(fo.isValid(&why));
}

// Short steps are instructions covering less than short_step_m of walk along the route: on a full grid of 90 m
// blocks the turn-by-turn baseline's one-block steps (90 m) are short under a 91 m threshold, not under 89 m; none
// is short under 0, every one under 10 km, and the counts grow with the threshold.
TEST(StrictFollower, ShortStepsCountWalkBelowTheThreshold) {
  StreetGridOptions g;
  g.missing_fraction = 0.0;
  const WalkingMap grid = makeStreetGrid(g);
  FollowerReportOptions o;
  o.routes_per_map = 8;
  o.min_route_m = 300.0;
  o.max_route_m = 600.0;
  std::vector<int> counts;
  int instructions = 0;
  for (const double threshold : {0.0, 89.0, 91.0, 1e4}) {
    o.short_step_m = threshold;
    const FollowerReport r = runFollowerReport({{"grid", &grid}}, {DirectionsModel::turnByTurnBaseline()}, o);
    ASSERT_EQ(r.models.size(), 1u);
    const ModelFollowStats& s = r.models.front();
    instructions = s.instructions.at("grid");
    counts.push_back(s.short_steps.count("grid") ? s.short_steps.at("grid") : 0);
  }
  EXPECT_EQ(counts[0], 0);
  EXPECT_LT(counts[1], counts[2]);  // the one-block steps
  EXPECT_LE(counts[2], counts[3]);
  EXPECT_EQ(counts[3], instructions);
  EXPECT_GT(instructions, 8);
}

// The report on two shared extracts, a quick slice (the 300-route report on three towns is `hnav directions
// follow`, docs/benchmarks.md).
TEST(StrictFollower, DataReportOnMonacoAndBerlin) {
  HNAV_REQUIRE_DATA(monaco, "osm/monaco.osm.gz");
  HNAV_REQUIRE_DATA(berlin, "osm/berlin-siegessaeule.osm.gz");
  const WalkingMap mc = WalkingMap::load(monaco), be = WalkingMap::load(berlin);
  FollowerReportOptions o;
  o.routes_per_map = 15;
  const FollowerReport report =
      runFollowerReport({{"monaco", &mc}, {"berlin", &be}}, shippedModels(), o);
  EXPECT_EQ(report.routes, 30);
  for (const ModelFollowStats& s : report.models) {
    EXPECT_GE(s.reachedPercent(), 90.0) << s.model;
    EXPECT_EQ(s.turn_onto_current, 0) << s.model;
    EXPECT_GE(s.nearCuePercent(), 95.0) << s.model;
    // Every failure is on a route whose MDP needed an ambiguous fallback.
    EXPECT_LE(s.descriptions - s.reached, s.fallback_routes) << s.model;
  }
  EXPECT_EQ(report.duplicate_pairs, 0);
}

}  // namespace
}  // namespace hnav::directions
