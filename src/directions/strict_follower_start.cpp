// The strict follower's stranger setting off (strict_follower_ways.hpp, StrangerStart): which way along the start
// edge the first instruction sends it — by a cardinal, a landmark in sight, or the start street towards a street
// it can see along it.

#include <algorithm>
#include <cmath>
#include <vector>

#include "directions/strict_follower_ways.hpp"

namespace hnav::directions::strict {
namespace {

// The distance of `p` from the segment a–b.
double strictOffsetFromSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

// Whether every point walked keeps within `offset_m` of the straight line from the first to `to`: a line of sight
// along the street.
bool strictSightAlong(const std::vector<Eigen::Vector2d>& walked, const Eigen::Vector2d& to, double offset_m) {
  if (!(offset_m > 0.0) || walked.empty()) return false;
  for (const Eigen::Vector2d& p : walked) {
    if (strictOffsetFromSegment(p, walked.front(), to) > offset_m) return false;
  }
  return true;
}

// The points of edge `e` in the order walked away from `node`.
std::vector<Eigen::Vector2d> strictLineFrom(const WalkingMap& map, int e, int node) {
  const StreetEdge& se = map.edges()[e];
  std::vector<Eigen::Vector2d> line = se.polyline;
  if (line.size() < 2) line = {map.nodes()[se.from], map.nodes()[se.to]};
  if (se.to == node && se.from != node) return {line.rbegin(), line.rend()};
  return line;
}

}  // namespace

bool StrangerStart::seesStreetAlong(int node, int edge, double walked, int street) const {
  const int own = streetOf(edge);
  const std::string& want = map_.streets()[street].name;
  // The points walked from the start to `node` along the start edge.
  std::vector<Eigen::Vector2d> seen = {route_.start};
  {
    const std::vector<Eigen::Vector2d> back = strictLineFrom(map_, edge, node);  // from `node` towards the start
    std::vector<Eigen::Vector2d> between;
    double d = 0.0;
    for (std::size_t k = 1; k < back.size(); ++k) {
      d += (back[k] - back[k - 1]).norm();
      if (d >= walked) break;
      between.push_back(back[k]);
    }
    seen.insert(seen.end(), between.rbegin(), between.rend());
    seen.push_back(map_.nodes()[node]);
  }
  for (std::size_t guard = 0; guard <= map_.edges().size(); ++guard) {
    const bool straight = strictSightAlong(seen, map_.nodes()[node], o_.street_sight_offset_m);
    if (walked > o_.visible_target_m && !straight) return false;
    for (const int b : branches(node, edge)) {
      if (streetOf(b) >= 0 && map_.streets()[streetOf(b)].name == want) return true;
    }
    // On along the way taken without an instruction while it keeps the start way's name (or, unnamed, no name).
    const int next = natural(node, edge);
    if (next < 0 || (own < 0) != (streetOf(next) < 0) ||
        (own >= 0 && map_.streets()[streetOf(next)].name != map_.streets()[own].name)) {
      return false;
    }
    const std::vector<Eigen::Vector2d> line = strictLineFrom(map_, next, node);
    seen.insert(seen.end(), line.begin() + 1, line.end());
    const StreetEdge& ne = map_.edges()[next];
    node = ne.from == node ? ne.to : ne.from;
    edge = next;
    walked += ne.length_m;
  }
  return false;
}

StrangerStartWay StrangerStart::direction(const Instruction& in) const {
  StrangerStartWay way;
  const int e = route_.points[0].edge_out;
  const StreetEdge& se = map_.edges()[e];
  const EdgeSnap snap = snapOntoEdge(map_, e, route_.start);
  std::vector<Eigen::Vector2d> line = se.polyline;
  if (line.size() < 2) line = {map_.nodes()[se.from], map_.nodes()[se.to]};
  const double s = snap.edge == e ? snap.along_m : 0.0;
  const double towards_to = headingOf(pointAlong(line, s + 15.0) - pointAlong(line, s));
  double target = 0.0;
  if (in.start_frame == StartFrame::kCardinal) {
    target = (90.0 - 45.0 * in.start_cardinal) * kPerDegree;
  } else if (in.start_frame == StartFrame::kStreet && in.start_cue_street >= 0) {
    if (in.start_street >= 0 && streetOf(e) != in.start_street) return {.failure = "the start is not on the street named"};
    // "Along S towards X": the way along the street that sees X, the other way not; "away from X": the other.
    const bool to_ahead = seesStreetAlong(se.to, e, se.length_m - s, in.start_cue_street);
    const bool from_ahead = seesStreetAlong(se.from, e, s, in.start_cue_street);
    if (to_ahead == from_ahead) return {.failure = "the street the start heads for is in sight both ways or neither"};
    const bool away = in.start_side == StartSide::kBehind;
    target = towards_to + (to_ahead != away ? 0.0 : kHalfTurn);
  } else {
    int l = in.start_frame == StartFrame::kLandmark ? in.start_landmark : -1;
    if (in.start_frame == StartFrame::kStreet) {
      if (streetOf(e) != in.start_street) return {.failure = "the start is not on the street named"};
      l = in.anchor_landmark;
    }
    if (l < 0) return {.failure = "the start gives no direction"};
    if (!targetInSight(route_.start, l)) return {.failure = "the start landmark is out of sight"};
    target = headingOf(map_.landmarks()[l].position - route_.start);
    if (in.start_frame == StartFrame::kLandmark && in.start_side != StartSide::kAhead) {
      // Beside: close, the heading a quarter turn from it; ahead or behind to one side: an eighth or three eighths
      // of a turn from it (in sight at any distance); behind: the heading away from it.
      const bool beside = in.start_side == StartSide::kLeft || in.start_side == StartSide::kRight;
      if (beside && (map_.landmarks()[l].position - route_.start).norm() > o_.landmark_cue_m + 0.5) {
        return {.failure = "the landmark said beside the start is not close by"};
      }
      switch (in.start_side) {
        case StartSide::kLeft: target -= kHalfTurn / 2; break;
        case StartSide::kRight: target += kHalfTurn / 2; break;
        case StartSide::kAheadLeft: target -= kHalfTurn / 4; break;
        case StartSide::kAheadRight: target += kHalfTurn / 4; break;
        case StartSide::kBehindLeft: target -= 3 * kHalfTurn / 4; break;
        case StartSide::kBehindRight: target += 3 * kHalfTurn / 4; break;
        default: target += kHalfTurn; break;
      }
    }
  }
  const bool to_end = std::abs(wrap(target - towards_to)) < std::abs(wrap(target - towards_to - kHalfTurn));
  if (std::abs(std::abs(wrap(target - towards_to)) - kHalfTurn / 2) < 10.0 * kPerDegree) {
    return {.failure = "the start direction is across the street"};
  }
  way.edge_end = to_end ? se.from : se.to;  // the walk goes away from this end: towards the other one
  way.first_m = to_end ? se.length_m - s : s;
  const int goal_edge = route_.points.back().edge_in;
  if (e == goal_edge) {
    const EdgeSnap g = snapOntoEdge(map_, e, route_.goal);
    way.goal_ahead = g.edge == e && (to_end ? g.along_m >= s : g.along_m <= s);
  }
  return way;
}

}  // namespace hnav::directions::strict
