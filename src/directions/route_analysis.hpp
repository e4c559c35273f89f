#pragma once
// What the instruction MDP needs to know about each decision point of a route: turn classes, whether "straight
// on" is unambiguous, side streets for counting, cardinal directions, visible landmarks, the intersection's
// complexity; and the landmarks along the route with their side.

#include <vector>

#include "hnav/directions/instruction.hpp"
#include "hnav/directions/instruction_mdp.hpp"
#include "hnav/directions/route.hpp"

namespace hnav::directions {

/// The egocentric class of a relative angle (radians, positive = left): straight < 25°, slight < 60°, turn
/// < 135°, sharp beyond.
TurnDirection classifyTurn(double angle);
/// Compass bearing in degrees [0, 360) of a heading (radians, east = 0, counter-clockwise).
double compassBearing(double heading);

struct PointAnalysis {
  TurnDirection turn = TurnDirection::kStraight;
  bool continues = false;      ///< the route goes on "straight" here without an instruction
  /// … or, on a footway, along the path for someone told "follow the path" (pathContinuation); true where
  /// `continues` is
  bool path_continues = false;
  bool path_only = false;      ///< no straight default here, but the path leads on (pathContinuation)
  bool perceived = false;      ///< a stranger notices (and counts) a junction here (perceivedJunction, taken = −1)
  bool egocentric_ok = false;  ///< "turn <direction>" picks the route's branch alone
  /// At a fork where "turn <direction>" does not pick it: kSlightLeft / kSlightRight when "keep left / right"
  /// takes the route's branch (the outermost ahead on that side), else kStraight.
  TurnDirection fork_turn = TurnDirection::kStraight;
  /// Where other branches fit the route's turn class on its side (with the follower's 10° slack): +1 when the
  /// route's branch is the sharpest of them, −1 the least sharp, clear by fork_margin_deg (15 m out, or with the
  /// same order at fork_view_m); 0 otherwise.
  int side_pick = 0;
  /// Where neither the turn, a fork nor a side pick singles the route's way out: +k when it is the k-th way
  /// counted from the left, −k from the right (every way but the arrival, k ≤ max_count, the smaller count;
  /// RecipientOptions::ordinal_margin_deg); 0 when the order does not single it out.
  int ordinal = 0;
  /// Where not even that singles it out: the same count for ways side by side (the same order in both views,
  /// however close), said only by the fallback ("the second of the ways side by side"); 0 otherwise.
  int ordinal_close = 0;
  bool egocentric_with_name = false;  ///< … or does so once the outgoing street is named
  bool egocentric_with_category = false;  ///< … or once its category is ("make a hard right onto the main road")
  int cardinal = -1;           ///< 0 … 7 when "turn/head <cardinal>" is unambiguous, else −1
  int left_branches = 0, right_branches = 0;  ///< noticed side streets (non-route branches) on each side
  bool route_alone_on_side = false;           ///< no other branch on the side the route turns to
  std::vector<int> visible_landmarks;         ///< within their visibility radius, most salient first
  double best_saliency = 0.0;
  int complexity = 1;                         ///< 1 (simple) … 4 (difficult)
  std::vector<int> cross_streets;             ///< names of branches other than the arrival street
  std::vector<StreetCategory> cross_categories;
  std::vector<int> heading_landmarks;         ///< "head towards" candidates in sight when leaving here
  bool street_ends = false;                   ///< no way on without an instruction (the current street ends)
  bool has_next_straight = false;             ///< going on straight here reaches another intersection …
  Eigen::Vector2d next_straight{0.0, 0.0};    ///< … at this position
  double next_straight_m = 0.0;               ///< … this far away
};

struct RouteLandmark {
  int landmark = -1;
  double along_m = 0.0;    ///< where the route passes closest
  double lateral_m = 0.0;  ///< how close
  int side = 0;            ///< +1 left, −1 right
};

struct RouteAnalysis {
  std::vector<PointAnalysis> points;
  std::vector<RouteLandmark> along;  ///< visible from the route, by along_m
  bool start_dead_end = false;       ///< the start edge ends in a dead end
};

/// Whether landmark position `l` cues decision point `d` for `r`: within landmark_cue_m of it and at most
/// landmark_beyond_m beyond it in the direction of arrival (the start: of departure).
bool landmarkCues(const DecisionPoint& d, const Eigen::Vector2d& l, const RecipientOptions& r);

RouteAnalysis analyseRoute(const WalkingMap& map, const Route& route, const InstructionMdpOptions& options);

/// Rounds a distance the way people say it: to 10 m below 100 m, 50 m below 500 m, 100 m beyond.
double roundedDistance(double metres);

/// The heading (radians) from node v towards the point `view_m` metres along edge e and the ways it runs on
/// through bends (degree-2 nodes); towards the next junction or dead end when that is nearer.
double viewHeading(const WalkingMap& map, int v, int e, double view_m);

/// Landmark direction seen from a point with a heading: 0 ahead (< 60°), 1 side, 2 behind (> 120°).
int landmarkDirection(const Eigen::Vector2d& from, double heading, const Eigen::Vector2d& landmark);

}  // namespace hnav::directions
