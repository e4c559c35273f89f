#pragma once
// What the strict follower's stranger (strict_follower.cpp) sees at a junction: headings 15 m out (short ways: towards the junction they reach), bends, the
// branches it notices, how far along it can see them, and which branch "keep left / right" or "the sharpest /
// gentlest turning" picks. Its own geometry, shared with nothing of the instruction MDP.

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "hnav/directions/recipient.hpp"
#include "hnav/directions/walking_map.hpp"

namespace hnav::directions::strict {

constexpr double kHalfTurn = 3.14159265358979323846;
constexpr double kPerDegree = kHalfTurn / 180.0;

// An angle folded into (−π, π].
inline double wrap(double a) {
  while (a > kHalfTurn) a -= 2.0 * kHalfTurn;
  while (a <= -kHalfTurn) a += 2.0 * kHalfTurn;
  return a;
}

inline double headingOf(const Eigen::Vector2d& v) { return std::atan2(v.y(), v.x()); }

// The point `s` metres along a polyline (clamped to its ends).
inline Eigen::Vector2d pointAlong(const std::vector<Eigen::Vector2d>& line, double s) {
  if (s <= 0.0) return line.front();
  for (std::size_t k = 1; k < line.size(); ++k) {
    const double len = (line[k] - line[k - 1]).norm();
    if (s <= len && len > 0.0) return line[k - 1] + (line[k] - line[k - 1]) * (s / len);
    s -= len;
  }
  return line.back();
}

/// The stranger's view of the map under its rules (a base of the strict follower's walker).
class StrangerSight {
 public:
  StrangerSight(const WalkingMap& map, const RecipientOptions& o) : map_(map), o_(o) {}

 protected:
  // The street the walker on edge e takes itself to be on: its name; for an unnamed way drawn beside a named
  // street, that street when it is mapped as a sidewalk or crossing or runs within sidewalk_offset_m of its centre
  // line (one walks a street on its sidewalk).
  int streetOf(int e) const {
    const StreetEdge& s = map_.edges()[e];
    if (s.street >= 0 || s.beside_street < 0 || !(o_.sidewalk_offset_m > 0.0)) return s.street;
    const bool tagged = s.footway == FootwayKind::kSidewalk || s.footway == FootwayKind::kCrossing;
    return tagged || s.beside_offset_m <= o_.sidewalk_offset_m ? s.beside_street : -1;
  }
  // The kind of way it takes edge e for: the street's for a way it walks as that street, else the edge's own.
  StreetCategory kindOf(int e) const {
    const StreetEdge& s = map_.edges()[e];
    return s.street < 0 && streetOf(e) >= 0 ? s.beside_category : s.category;
  }
  // A crossing drawn across a street (not beside one).
  bool acrossStreet(int e) const { return map_.edges()[e].footway == FootwayKind::kCrossing && streetOf(e) < 0; }

  // Heading leaving `node` along `edge`: 15 m out along the edge, except where the walk along the way, round its
  // bends, meets a junction (or dead end) within short_way_m lying more than 90° off that: towards that junction
  // (a short way that hooks back points where it leads).
  double leaving(int node, int edge) const {
    const auto [end, in] = junctionAhead(node, edge);
    const Eigen::Vector2d to_end = map_.nodes()[end] - map_.nodes()[node];
    const double own = edgeLeaving(node, edge);
    if (walkLength(node, edge) > o_.short_way_m || to_end.norm() == 0.0) return own;
    const double towards = headingOf(to_end);
    return std::abs(wrap(towards - own)) > kHalfTurn / 2.0 ? towards : own;
  }
  // Heading of the edge alone, 15 m along it (or at its far end).
  double edgeLeaving(int node, int edge) const {
    const StreetEdge& e = map_.edges()[edge];
    std::vector<Eigen::Vector2d> line = e.polyline;
    if (line.size() < 2) line = {map_.nodes()[e.from], map_.nodes()[e.to]};
    if (e.to == node && e.from != node) std::reverse(line.begin(), line.end());
    return headingOf(pointAlong(line, 15.0) - line.front());
  }
  // Metres walked from `node` along `edge`, round bends, to the junction or dead end reached first.
  double walkLength(int node, int edge) const {
    double metres = 0.0;
    int v = node, e = edge;
    for (std::size_t guard = 0; guard <= map_.edges().size(); ++guard) {
      metres += map_.edges()[e].length_m;
      const int w = map_.edges()[e].from == v ? map_.edges()[e].to : map_.edges()[e].from;
      if (map_.degree(w) != 2 || metres > o_.short_way_m) break;
      const auto& inc = map_.incident(w);
      e = inc[0] == e ? inc[1] : inc[0];
      v = w;
    }
    return metres;
  }
  double arriving(int node, int edge) const { return wrap(leaving(node, edge) + kHalfTurn); }
  // Relative angle of branch b at node for someone who arrived on a (positive = left).
  double bend(int node, int a, int b) const { return wrap(leaving(node, b) - arriving(node, a)); }

  // The ways the walker can choose at `node`: every edge but the arrival; where two of one kind lead to the same
  // next junction, leaving and arriving within 10° of each other (round a small island, drawn twice), only the
  // first — they are one way to it — and none that is such a twin of the arrival; none that leads back here
  // within short_way_m (a tiny loop, a stub drawn there and back: it goes nowhere).
  std::vector<int> branches(int node, int arrival) const {
    std::vector<int> out;
    bool skipped = false;
    for (const int b : map_.incident(node)) {
      if (b == arrival && !skipped) {
        skipped = true;
        continue;
      }
      if (junctionAhead(node, b).first == node && walkLength(node, b) <= o_.short_way_m) continue;
      bool one_way = b != arrival && sameWay(node, b, arrival);
      for (const int o : out) one_way = one_way || sameWay(node, b, o);
      if (!one_way) out.push_back(b);
    }
    return out;
  }
  // The junction (or dead end) the way along `edge` from `node` reaches first, through bends, and the edge it
  // arrives there on.
  std::pair<int, int> junctionAhead(int node, int edge) const {
    int v = node, e = edge;
    for (std::size_t guard = 0; guard <= map_.edges().size(); ++guard) {
      const StreetEdge& se = map_.edges()[e];
      const int w = se.from == v ? se.to : se.from;
      if (map_.degree(w) != 2) return {w, e};
      const auto& inc = map_.incident(w);
      e = inc[0] == e ? inc[1] : inc[0];
      v = w;
    }
    return {v, e};
  }
  bool sameWay(int node, int a, int b) const {
    if (a == b || map_.edges()[a].category != map_.edges()[b].category) return false;
    const auto [end_a, in_a] = junctionAhead(node, a);
    const auto [end_b, in_b] = junctionAhead(node, b);
    const double twin = 10.0 * kPerDegree;
    const auto back = [&](int v, int e) { return wrap(edgeLeaving(v, e) + kHalfTurn); };
    return end_a != node && end_a == end_b && std::abs(wrap(edgeLeaving(node, a) - edgeLeaving(node, b))) < twin &&
           std::abs(wrap(back(end_a, in_a) - back(end_a, in_b))) < twin;
  }
  bool notices(int arrival, int b) const {
    const auto minor = [](StreetCategory c) { return c == StreetCategory::kFootway || c == StreetCategory::kService; };
    return !o_.ignore_minor_branches || !minor(kindOf(b)) || minor(kindOf(arrival));
  }

  // The direction in which the way along `edge` lies `view_m` ahead of `node`, seen from the node: the walker
  // looks along the branch, round its bends, as far as the next junction.
  double lookingAlong(int node, int edge, double view_m) const {
    const Eigen::Vector2d eye = map_.nodes()[node];
    double rest = view_m;
    int v = node, e = edge, reached = node;
    for (std::size_t guard = 0; guard <= map_.edges().size(); ++guard) {
      const StreetEdge& se = map_.edges()[e];
      std::vector<Eigen::Vector2d> line = se.polyline;
      if (line.size() < 2) line = {map_.nodes()[se.from], map_.nodes()[se.to]};
      if (se.to == v && se.from != v) std::reverse(line.begin(), line.end());
      double len = 0.0;
      for (std::size_t k = 1; k < line.size(); ++k) len += (line[k] - line[k - 1]).norm();
      if (rest <= len) return headingOf(pointAlong(line, rest) - eye);
      rest -= len;
      const int w = se.from == v ? se.to : se.from;
      reached = w;
      if (map_.degree(w) != 2) break;
      const auto& inc = map_.incident(w);
      e = inc[0] == e ? inc[1] : inc[0];
      v = w;
    }
    const Eigen::Vector2d end = map_.nodes()[reached];
    return (end - eye).norm() > 0.0 ? headingOf(end - eye) : edgeLeaving(node, edge);
  }

  // At a fork, "keep left/right": the noticed branch ahead (bending < 60°) farthest to that side, when another
  // one is ahead and it is outermost both 15 m out and fork_view_m along the branches, clear of every other one
  // by fork_margin_deg in one of the two views; −1 otherwise.
  int forkBranch(int node, int arrival, bool left) const {
    std::vector<Seen> ahead;
    const double sign = left ? 1.0 : -1.0;
    for (const int b : branches(node, arrival)) {
      if (!notices(arrival, b)) continue;
      const double t = sign * bend(node, arrival, b);
      if (std::abs(t) >= 60.0 * kPerDegree) continue;
      ahead.push_back({b, t, sign * wrap(lookingAlong(node, b, o_.fork_view_m) - arriving(node, arrival))});
    }
    if (ahead.size() < 2) return -1;
    return clearlyFirst(ahead, o_.fork_margin_deg * kPerDegree);
  }

  // "Take the sharpest (gentlest) turning to the left/right": of the noticed branches bending to that side by 15°
  // or more (a turning, allowing a stranger's 10° slack below 25°), the one bending most (least), when it is clear
  // of the next by fork_margin_deg where they leave, or in the same order and clear by it fork_view_m along; −1
  // otherwise (none, or too close to tell).
  int turningPicked(int node, int arrival, bool left, bool sharpest) const {
    const double sign = left ? 1.0 : -1.0, order = sharpest ? 1.0 : -1.0;
    std::vector<Seen> side;
    for (const int b : branches(node, arrival)) {
      if (!notices(arrival, b)) continue;
      const double t = sign * bend(node, arrival, b);
      if (t < 15.0 * kPerDegree) continue;
      const double far = sign * wrap(lookingAlong(node, b, o_.fork_view_m) - arriving(node, arrival));
      side.push_back({b, order * t, order * far});
    }
    if (side.empty()) return -1;
    return clearlyFirst(side, o_.fork_margin_deg * kPerDegree);
  }

  // "Take the k-th way from the left (k > 0) / right (k < 0)": every way but the arrival, counted in the order the
  // walker sees them where they leave; the way must keep its place when it looks fork_view_m along them and
  // stand clear of the ways beside it by ordinal_margin_deg in one of the two views (told the ways are side by
  // side: on its side of each neighbour in both views, however close). −1 when it cannot tell.
  int countedWay(int node, int arrival, int k, bool side_by_side) const {
    std::vector<Seen> ways;
    const double back = arriving(node, arrival);
    for (const int b : branches(node, arrival)) {
      ways.push_back({b, bend(node, arrival, b), wrap(lookingAlong(node, b, o_.fork_view_m) - back)});
    }
    const int n = static_cast<int>(ways.size());
    const int at = k > 0 ? k - 1 : n + k;  // index from the left
    if (k == 0 || at < 0 || at >= n) return -1;
    // Ordered from the left: larger angles first.
    std::sort(ways.begin(), ways.end(), [](const Seen& x, const Seen& y) { return x.near > y.near; });
    const Seen chosen = ways[at];
    int far_rank = 0;
    for (const Seen& s : ways) far_rank += s.branch != chosen.branch && s.far > chosen.far ? 1 : 0;
    if (far_rank != at) return -1;
    const double margin = o_.ordinal_margin_deg * kPerDegree;
    for (const int j : {at - 1, at + 1}) {
      if (j < 0 || j >= n) continue;
      const double dir = j < at ? 1.0 : -1.0;
      const double near_gap = dir * (ways[j].near - chosen.near), far_gap = dir * (ways[j].far - chosen.far);
      const bool told_apart = side_by_side ? near_gap > 0.0 && far_gap > 0.0 : apart(near_gap, far_gap, margin);
      if (!told_apart) return -1;
    }
    return chosen.branch;
  }

  // A branch as the walker sees it: its angle where it leaves (near) and fork_view_m along it (far), radians.
  struct Seen {
    int branch;
    double near, far;
  };

  // Two ways are told apart when they leave at least `margin` apart, or in the same order and that far apart
  // fork_view_m along (gaps in radians, positive when in the expected order).
  static bool apart(double near_gap, double far_gap, double margin) {
    return near_gap >= margin || (near_gap > 0.0 && far_gap >= margin);
  }

  // The branch with the largest `near` when it is told apart from every other one (apart()); −1 otherwise.
  static int clearlyFirst(const std::vector<Seen>& seen, double margin) {
    const auto first = std::max_element(seen.begin(), seen.end(),
                                        [](const Seen& x, const Seen& y) { return x.near < y.near; });
    double near_gap = 1e9, far_gap = 1e9;
    for (const Seen& s : seen) {
      if (&s == &*first) continue;
      near_gap = std::min(near_gap, first->near - s.near);
      far_gap = std::min(far_gap, first->far - s.far);
    }
    return apart(near_gap, far_gap, margin) ? first->branch : -1;
  }

  const WalkingMap& map_;
  const RecipientOptions& o_;
};

}  // namespace hnav::directions::strict
