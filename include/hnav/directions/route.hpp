#pragma once
/// @file
/// A walking route through a WalkingMap and its decision points (the states of the instruction MDP, ch. 2.3.1):
/// the start, every intersection of three or more streets the route passes, and the goal. Start and goal are
/// snapped to the nearest walkable edge; the path is the shortest walking path between the snapped points.

#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "hnav/directions/recipient.hpp"
#include "hnav/directions/walking_map.hpp"

namespace hnav::directions {

/// A street leaving a decision point, seen by someone who arrived on the route.
struct Branch {
  int edge = -1;
  double angle = 0.0;  ///< relative to the arrival heading, radians in (-π, π], positive = to the left
  int street = -1;     ///< street index, -1 unnamed
  StreetCategory category = StreetCategory::kFootway;
  bool on_route = false;  ///< the street the route continues on
  /// The same way to a stranger as the arrival, the route's branch or a branch listed before it (twinWays), or a
  /// short loop back to this junction (shortLoop): not a way of its own (not counted, no choice).
  bool twin = false;
};

/// One decision point of a route.
struct DecisionPoint {
  Eigen::Vector2d position;
  int node = -1;            ///< graph node; -1 for the start and goal (points on edges)
  double along_m = 0.0;     ///< distance from the start along the route
  double heading_in = 0.0;  ///< arrival heading (radians, east = 0, counter-clockwise); 0 at the start
  double heading_out = 0.0; ///< departure heading; at the goal the arrival heading
  double turn_angle = 0.0;  ///< angleDifference(heading_in, heading_out), positive = left; 0 at start and goal
  std::vector<Branch> branches;  ///< every street here except the one arrived on (empty at start and goal)
  int street_in = -1, street_out = -1;
  int edge_in = -1, edge_out = -1;  ///< edges arrived and left on (the start/goal: the edge they lie on)
  StreetCategory category_in = StreetCategory::kFootway, category_out = StreetCategory::kFootway;
  int degree = 0;           ///< streets meeting here (the start/goal count the edge they lie on as 2)
};

/// Routing limits.
struct RouteOptions {
  double max_snap_m = 200.0;         ///< start/goal farther than this from any walkable edge are rejected
  /// Street headings are measured this far from an intersection along the edge (edgeHeadingFrom) …
  double heading_lookahead_m = 15.0;
  /// … except for a way that reaches the next junction within this walk (through bends) and hooks back to it
  /// (more than 90° off that heading): it points to that junction (wayHeadingFrom). RecipientOptions::short_way_m is the strict follower's and the straight
  /// continuation's counterpart, with the same default.
  double short_way_m = 20.0;
  /// Decision points and branches name a sidewalk by the street it runs beside (perceivedStreet) within this
  /// offset; RecipientOptions::sidewalk_offset_m is the recipient's counterpart, with the same default.
  double sidewalk_offset_m = 10.0;
  bool isValid(std::string* why) const;
};

/// A shortest walking route and its decision points.
struct Route {
  GeoPoint from, to;                      ///< as requested
  Eigen::Vector2d start, goal;            ///< snapped, metres
  double start_snap_m = 0.0, goal_snap_m = 0.0;
  std::vector<Eigen::Vector2d> polyline;  ///< start … goal
  std::vector<double> polyline_along;     ///< cumulative length at each polyline point
  double length_m = 0.0;
  std::vector<int> nodes;                 ///< graph nodes passed, in order
  std::vector<int> edges;                 ///< edges walked (first and last possibly in part)
  std::vector<DecisionPoint> points;      ///< start, intersections, goal (at least 2)

  /// The route point `along_m` from the start (clamped to the route).
  Eigen::Vector2d pointAt(double along_m) const;
  /// The route as a GeoJSON FeatureCollection: the line, start, goal, decision points and the given landmarks.
  nlohmann::json toGeoJson(const WalkingMap& map, const std::vector<int>& landmarks = {}) const;
};

/// Plans the route between two WGS84 points. Throws InputError("--from"/"--to", …) when a point is farther than
/// max_snap_m from every walkable edge, InputError("route", …) when no walking path connects them.
Route planRoute(const WalkingMap& map, GeoPoint from, GeoPoint to, const RouteOptions& options = {});
/// The same between two local points (metres).
Route planRoute(const WalkingMap& map, const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                const RouteOptions& options = {});

/// The nearest point on any edge: edge id, the point, its distance from the edge's `from` node along the
/// polyline, and the distance to the query. edge = -1 for a map without edges. With `skip_loops_m` > 0 the edges
/// of a short loop (shortLoop from either end within that walk) are skipped: a start or goal there is moved to
/// the junction the loop hangs off, where a stranger can be sent (planRoute uses RouteOptions::short_way_m).
struct EdgeSnap {
  int edge = -1;
  Eigen::Vector2d point{0.0, 0.0};
  double along_m = 0.0;
  double distance_m = 0.0;
};
EdgeSnap snapToEdge(const WalkingMap& map, const Eigen::Vector2d& query, double skip_loops_m = 0.0);
/// The nearest point of edge `edge` to `query` (as snapToEdge, on that edge only); edge = −1 for an edge without
/// polyline points.
EdgeSnap snapOntoEdge(const WalkingMap& map, int edge, const Eigen::Vector2d& query);

/// The street edge `e` is to a stranger (RecipientOptions::sidewalk_offset_m): its own; for an unnamed footway
/// beside a named street (StreetEdge::beside_street) with `sidewalk_offset_m` > 0 — mapped as a sidewalk or a
/// crossing, or its median offset at most `sidewalk_offset_m` — that street. −1 when unnamed.
int perceivedStreet(const WalkingMap& map, int e, double sidewalk_offset_m);
/// The category of edge `e` to a stranger: that of the street it is perceived as (perceivedStreet) for a sidewalk,
/// else its own.
StreetCategory perceivedCategory(const WalkingMap& map, int e, double sidewalk_offset_m);
/// Whether edge `e` is a crossing across a street: mapped as a crossing and not perceived as running beside one.
bool crossingAcross(const WalkingMap& map, int e, double sidewalk_offset_m);

/// Where someone who arrived at `node` on `arrival_edge` goes on without being told (the default of the stranger
/// recipient, shared by the MDP and the instruction follower): among the branches it notices (RecipientOptions::
/// ignore_minor_branches), the one branch carrying the same street name if it bends less than
/// same_name_max_bend_deg; else the branch closest to straight ahead if it bends less than straight_max_bend_deg
/// and every other one at least straight_margin_deg more; else, among the branches bending less than
/// straight_max_bend_deg, the one of the arrival's category if it is the only one. −1 when none of these exists
/// (an instruction is needed).
int straightContinuation(const WalkingMap& map, int node, int arrival_edge, double lookahead_m = 15.0,
                         const RecipientOptions& recipient = {});

/// Where someone told "follow the path" goes on at `node` without another instruction (RecipientOptions::
/// path_max_bend_deg, path_margin_deg): the default of straightContinuation where there is one; else, arriving on
/// a footway, the noticed branch bending least when it is a footway, bends less than path_max_bend_deg and every
/// other noticed branch at least path_margin_deg more. −1 otherwise, and always when recipient.follow_path is off.
int pathContinuation(const WalkingMap& map, int node, int arrival_edge, double lookahead_m = 15.0,
                     const RecipientOptions& recipient = {});

/// Whether ways `a` and `b` leaving `node` are one way to a stranger: both lead to the same next junction (not
/// back to `node`) and leave within 10° of each other 15 m out — a path split round a small island, a way mapped
/// twice. Either one takes the walker to the same place.
bool twinWays(const WalkingMap& map, int node, int a, int b);

/// Whether the way along `edge` from `node` comes back to `node` (through nodes where only two ways meet) within
/// `max_m` of walking — a tiny loop, a stub drawn there and back as two edges. It leads nowhere, so a stranger does
/// not see it as a way (not counted, no choice); the route's and the straight continuation's rules skip it with
/// RouteOptions / RecipientOptions::short_way_m.
bool shortLoop(const WalkingMap& map, int node, int edge, double max_m);

/// Whether a stranger arriving at `node` on `arrival_edge` perceives a junction there (and counts it): it notices
/// at least two branches besides the arrival, or the route takes (`taken_edge`) a branch it would not notice.
/// Arriving on a crossing across a street (crossingAcross) where the crossing goes on within straight_max_bend_deg
/// (RecipientOptions::crossings_not_junctions), it is no junction unless `taken_edge` is another way (the route
/// turns there). `taken_edge` = −1 when unknown.
bool perceivedJunction(const WalkingMap& map, int node, int arrival_edge, int taken_edge = -1,
                       const RecipientOptions& recipient = {});

/// The node of `street` (an end of one of its edges) nearest to `p`, when every other node of it is at least
/// `margin_m` farther: where someone told "walk to <street>" reaches it. Its edges include the sidewalks perceived as
/// it (perceivedStreet with `sidewalk_offset_m`: reaching the sidewalk is reaching the street). −1 when ambiguous or
/// the street has no edge.
int nearestStreetNode(const WalkingMap& map, int street, const Eigen::Vector2d& p, double margin_m = 10.0,
                      double sidewalk_offset_m = 0.0);

/// Walking from `node` along `edge` through nodes where only two streets meet, to the next intersection or dead
/// end: the node reached, the edge arrived on and the length walked (metres). `goal_edge` ≥ 0 stops the walk
/// when that edge is entered (reached_goal_edge = true, node = where it was entered).
struct StreetWalk {
  int node = -1;
  int arrival_edge = -1;
  double length_m = 0.0;
  bool reached_goal_edge = false;
};
StreetWalk walkToIntersection(const WalkingMap& map, int node, int edge, int goal_edge = -1);

}  // namespace hnav::directions
