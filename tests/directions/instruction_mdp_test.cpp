// The instruction MDP: hand-checked counters and landmark visibility on a street grid, sizes and speed on a real
// Monaco route, and context-dependent features.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <random>
#include <functional>
#include <set>

#include "hnav/core/progress.hpp"
#include "hnav/directions/follower.hpp"
#include "hnav/directions/instruction_mdp.hpp"
#include "hnav/directions/route.hpp"
#include "hnav/directions/street_grid.hpp"
#include "test_support.hpp"

namespace hnav::directions {
namespace {

// A full 6 × 4 grid (90 m blocks) with one church at the corner (4, 0), `beyond_m` past it (walking east).
WalkingMap churchGrid(double beyond_m = -8.0) {
  StreetGridOptions o;
  o.columns = 6;
  o.rows = 4;
  o.missing_fraction = 0.0;
  o.landmarks = 0;
  WalkingMap grid = makeStreetGrid(o);
  std::vector<Landmark> landmarks(1);
  landmarks[0].name = "St. Mary's Church";
  landmarks[0].category = "amenity=place_of_worship";
  landmarks[0].position = Eigen::Vector2d(4 * 90.0 + beyond_m, -12.0);
  landmarks[0].saliency = 0.6;
  return WalkingMap::fromParts(grid.nodes(), grid.edges(), grid.streets(), landmarks, grid.projection());
}

bool hasAction(const InstructionMdp& mdp, const std::function<bool(const Instruction&)>& match) {
  return std::any_of(mdp.actions().begin(), mdp.actions().end(),
                     [&](const MdpAction& a) { return match(a.instruction); });
}

TEST(InstructionMdp, CountersAndLandmarksOnAHandCheckedRoute) {
  const WalkingMap map = churchGrid();
  // Along Oak Street (y = 0) from just east of (0,0) east to (4,0), then left (north) to just below (4,1).
  const Route route = planRoute(map, Eigen::Vector2d(5.0, 0.0), Eigen::Vector2d(360.0, 60.0));
  // Decision points: start, (1,0), (2,0), (3,0), (4,0), goal.
  ASSERT_EQ(route.points.size(), 6u);
  const InstructionMdp mdp = InstructionMdp::build(map, route);
  EXPECT_EQ(mdp.numStates(), 6);
  // The left turn at (4,0) is at the 4th intersection from the start and the first street on the left (the
  // intersections on the way are T-junctions with streets to the left only… Oak Street is the grid's south edge).
  // A stranger counts up to three: "the third intersection" from (1,0), nothing counted from the start.
  EXPECT_TRUE(hasAction(mdp, [](const Instruction& in) {
    return in.from == 1 && in.to == 4 && in.anchor == Anchor::kCounter && in.counter == 3;
  }));
  EXPECT_FALSE(hasAction(mdp, [](const Instruction& in) {
    return (in.anchor == Anchor::kCounter || in.anchor == Anchor::kSideCounter) && in.counter > 3;
  }));
  EXPECT_FALSE(hasAction(mdp, [](const Instruction& in) {
    return in.to == 4 && in.anchor == Anchor::kCounter && in.counter != 4 - in.from;
  }));
  // Side streets to the left at (1,0), (2,0), (3,0): from (1,0) the turn is onto the 3rd street on the left.
  EXPECT_TRUE(hasAction(mdp, [](const Instruction& in) {
    return in.from == 1 && in.to == 4 && in.anchor == Anchor::kSideCounter && in.counter == 3;
  }));
  EXPECT_TRUE(hasAction(mdp, [](const Instruction& in) {
    return in.from == 2 && in.to == 4 && in.anchor == Anchor::kSideCounter && in.counter == 2;
  }));
  // The church stands 14 m from (4,0), before it: a turn anchor for every instruction ending there.
  for (int from = 0; from < 4; ++from) {
    EXPECT_TRUE(hasAction(mdp, [&](const Instruction& in) {
      return in.from == from && in.to == 4 && in.anchor == Anchor::kLandmark && in.anchor_landmark == 0;
    })) << from;
  }
  // …but it cues no other intersection (more than 25 m away).
  EXPECT_FALSE(hasAction(mdp, [](const Instruction& in) { return in.to == 1 && in.anchor == Anchor::kLandmark; }));
  // Turning left onto 5th Avenue can be said with the cross street name, which no earlier intersection has.
  EXPECT_TRUE(hasAction(mdp, [&](const Instruction& in) {
    return in.from == 0 && in.to == 4 && in.anchor == Anchor::kCrossStreet &&
           map.streets()[in.anchor_street].name == "5th Avenue";
  }));
  // Every action ends with the left turn at (4,0) or at the goal; no chunk skips the turn.
  for (const MdpAction& a : mdp.actions()) {
    if (a.instruction.to == 4) {
      EXPECT_EQ(a.instruction.turn, TurnDirection::kLeft);
    }
    if (a.instruction.to == 5 && a.instruction.anchor != Anchor::kDestination) {
      EXPECT_EQ(a.instruction.from, 4) << "instruction skipping the turn";
    }
  }
  EXPECT_EQ(mdp.summary().fallback_actions, 0);
}

// A landmark 10 m past the corner (on the far side of the street turned into) cues no turn there: a stranger
// arriving would have to walk past the turn to find it. 4 m past still counts as "at" the corner.
TEST(InstructionMdp, LandmarkCuesOnlyOnOrBeforeTheDecisionPoint) {
  for (const auto& [beyond, cues] : {std::pair{10.0, false}, std::pair{4.0, true}, std::pair{-20.0, true},
                                     std::pair{-30.0, false}}) {
    const WalkingMap map = churchGrid(beyond);
    const InstructionMdp mdp = InstructionMdp::build(map, planRoute(map, Eigen::Vector2d(5.0, 0.0), Eigen::Vector2d(360.0, 60.0)));
    EXPECT_EQ(hasAction(mdp, [](const Instruction& in) { return in.to == 4 && in.anchor == Anchor::kLandmark; }), cues)
        << beyond;
  }
}

TEST(InstructionMdp, FeatureSpaceExpandsContextDependentFeatures) {
  const WalkingMap map = churchGrid();
  const Route route = planRoute(map, Eigen::Vector2d(5.0, 0.0), Eigen::Vector2d(360.0, 60.0));
  const InstructionMdp mdp = InstructionMdp::build(map, route);
  FeatureSpace space;
  space.pairs = {{feature::kStreetNameRefs, static_cast<int>(Context::kTurnAngle)}};
  const FeatureMdp fm = space.featureMdp(mdp);
  ASSERT_TRUE(fm.isValid(nullptr));
  EXPECT_EQ(fm.num_features, feature::kCount + 4);
  EXPECT_EQ(space.names()[feature::kCount + 2], "street_name_refs|turn_angle=90deg");
  for (int a = 0; a < mdp.numActions(); ++a) {
    const std::vector<double> f = fm.trajectoryFeatures(std::vector<int>{a});
    const std::vector<double> base = mdp.denseBaseFeatures(a);
    for (int k = 0; k < feature::kCount; ++k) ASSERT_DOUBLE_EQ(f[k], base[k]);
    const int angle = mdp.actions()[a].context[static_cast<int>(Context::kTurnAngle)];
    for (int v = 0; v < 4; ++v) {
      ASSERT_DOUBLE_EQ(f[feature::kCount + v], v == angle ? base[feature::kStreetNameRefs] : 0.0);
    }
  }
  const FeatureSpace back = FeatureSpace::fromJson(space.toJson(), "test");
  EXPECT_EQ(back.pairs, space.pairs);
}

TEST(InstructionMdp, MonacoRouteIsLargeAndFast) {
  HNAV_REQUIRE_DATA(path, "osm/monaco.osm.gz");
  const WalkingMap map = WalkingMap::load(path);
  // Larvotto beach to Fontvieille: about 3 km across the whole principality.
  const Route route = planRoute(map, GeoPoint{43.7448, 7.4345}, GeoPoint{43.7285, 7.4155});
  EXPECT_GT(route.length_m, 2500.0);
  Stopwatch watch;
  const InstructionMdp mdp = InstructionMdp::build(map, route);
  const double seconds = watch.wallSeconds();
  RecordProperty("route_m", std::to_string(route.length_m));
  RecordProperty("states", std::to_string(mdp.numStates()));
  RecordProperty("actions", std::to_string(mdp.numActions()));
  std::printf("Monaco route %.0f m, %d decision points, %d actions, %d fallbacks, built in %.3f s\n", route.length_m,
              mdp.numStates(), mdp.numActions(), mdp.summary().fallback_actions, seconds);
  EXPECT_LT(seconds, 1.0);
  EXPECT_GT(mdp.numActions(), 1000);
  const FeatureMdp fm = FeatureSpace{}.featureMdp(mdp);
  std::string why;
  EXPECT_TRUE(fm.isValid(&why)) << why;
  const Visitation v = computeVisitation(fm, std::vector<double>(fm.num_features, 0.0));
  EXPECT_NEAR(v.state_frequency.back(), 1.0, 1e-9);
}

}  // namespace
}  // namespace hnav::directions

namespace hnav::directions {
namespace {

// Every action of the MDP, followed by the simulated recipient from its decision point, ends where it claims.
void expectEveryActionValid(const WalkingMap& map, const InstructionMdp& mdp) {
  int failures = 0;
  for (const MdpAction& a : mdp.actions()) {
    const FollowResult r = followInstruction(map, mdp.route(), a.instruction);
    if (!r.ok && ++failures <= 12) ADD_FAILURE() << r.reason << ": " << a.instruction.toJson().dump();
  }
  EXPECT_EQ(failures, 0) << "of " << mdp.numActions();
}

TEST(Follower, EveryGridActionIsValid) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    StreetGridOptions o;
    o.seed = seed;
    const WalkingMap map = makeStreetGrid(o);
    const Route route = planRoute(map, Eigen::Vector2d(5.0, 3.0), Eigen::Vector2d(600.0, 620.0));
    expectEveryActionValid(map, InstructionMdp::build(map, route));
  }
}

TEST(Follower, EveryMonacoActionIsValid) {
  HNAV_REQUIRE_DATA(path, "osm/monaco.osm.gz");
  const WalkingMap map = WalkingMap::load(path);
  const Route route = planRoute(map, GeoPoint{43.7448, 7.4345}, GeoPoint{43.7285, 7.4155});
  expectEveryActionValid(map, InstructionMdp::build(map, route));
}

TEST(Follower, RejectsWrongInstructions) {
  const WalkingMap map = churchGrid();
  const Route route = planRoute(map, Eigen::Vector2d(5.0, 0.0), Eigen::Vector2d(360.0, 60.0));
  Instruction in;
  in.from = 0, in.to = 4, in.anchor = Anchor::kCounter, in.counter = 3;  // miscounted
  in.turn_frame = TurnFrame::kEgocentric, in.turn = TurnDirection::kLeft;
  in.start_frame = StartFrame::kCardinal, in.start_cardinal = 2;  // east
  EXPECT_FALSE(followInstruction(map, route, in).ok);
  in.counter = 4;
  EXPECT_TRUE(followInstruction(map, route, in).ok);
  in.turn = TurnDirection::kRight;  // left-right confusion
  EXPECT_FALSE(followInstruction(map, route, in).ok);
  in.turn = TurnDirection::kLeft;
  in.start_cardinal = 6;  // west: the wrong way
  EXPECT_FALSE(followInstruction(map, route, in).ok);
}

}  // namespace
}  // namespace hnav::directions

namespace hnav::directions {
namespace {

// Demonstrations whose street naming depends on whether the instruction ends in a turn: mutual information
// (eq. 2.9) must rank that (feature, context) pair among the top ones.
TEST(FeatureSpace, MutualInformationFindsTheContextThatMatters) {
  StreetGridOptions o;
  o.seed = 5;
  const WalkingMap map = makeStreetGrid(o);
  std::vector<InstructionMdp> mdps;
  mdps.push_back(InstructionMdp::build(map, planRoute(map, Eigen::Vector2d(5.0, 3.0), Eigen::Vector2d(600.0, 620.0))));
  mdps.push_back(InstructionMdp::build(map, planRoute(map, Eigen::Vector2d(620.0, 3.0), Eigen::Vector2d(3.0, 450.0))));
  FeatureSpace teacher_space;
  teacher_space.pairs = {{feature::kStreetNameRefs, static_cast<int>(Context::kIsTurn)}};
  std::vector<double> theta(teacher_space.size(), 0.0);
  theta[feature::kCount + 0] = -4.0;  // no street names when going straight on
  theta[feature::kCount + 1] = 4.0;   // street names at turns
  std::mt19937_64 rng(3);
  std::vector<Demonstration> demos;
  const FeatureMdp fm[2] = {teacher_space.featureMdp(mdps[0]), teacher_space.featureMdp(mdps[1])};
  const Visitation v[2] = {computeVisitation(fm[0], theta), computeVisitation(fm[1], theta)};
  for (int k = 0; k < 40; ++k) demos.push_back({k % 2, sampleTrajectory(fm[k % 2], v[k % 2], rng)});
  const FeatureSpace selected = FeatureSpace::select(mdps, demos, 6);
  ASSERT_FALSE(selected.pairs.empty());
  const auto wanted = std::make_pair(static_cast<int>(feature::kStreetNameRefs), static_cast<int>(Context::kIsTurn));
  EXPECT_NE(std::find(selected.pairs.begin(), selected.pairs.end(), wanted), selected.pairs.end())
      << "selected: " << selected.toJson().dump();
}

}  // namespace
}  // namespace hnav::directions
