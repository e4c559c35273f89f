// Starts a stranger can set off by without a compass (describe.hpp, giveStartByCue, StartCueOptions): along the
// start street towards a named street in sight ahead, a landmark ahead, beside or behind, a landmark at the first
// turn, the street where the start street ends or a cross street further along it, seen along a straight street,
// a street in sight behind (walk away from it), a landmark ahead or behind to one side; a compass direction only
// where none exists. Every distance is the recipient's (RecipientOptions).

#include <algorithm>
#include <cmath>
#include <numbers>

#include "hnav/core/error.hpp"
#include "hnav/core/geometry.hpp"
#include "hnav/directions/describe.hpp"

namespace hnav::directions {

bool StartCueOptions::isValid(std::string* why) const {
  if (!checkRange(landmark_cone_deg, 0.0, 90.0, "landmark_cone_deg", why)) return false;
  if (!checkRange(landmark_min_m, 0.0, 1000.0, "landmark_min_m", why)) return false;
  if (!checkRange(beside_min_deg, 0.0, 180.0, "beside_min_deg", why)) return false;
  if (!checkRange(beside_max_deg, 0.0, 180.0, "beside_max_deg", why)) return false;
  if (beside_min_deg > beside_max_deg) {
    if (why != nullptr) *why = "beside_min_deg must not exceed beside_max_deg";
    return false;
  }
  if (!checkRange(turn_landmark_cone_deg, 0.0, 80.0, "turn_landmark_cone_deg", why)) return false;
  if (!checkRange(ahead_side_max_deg, 0.0, 75.0, "ahead_side_max_deg", why)) return false;
  if (!checkRange(min_saliency, 0.0, 1.0, "min_saliency", why)) return false;
  return checkRange(sight_margin_m, 0.0, 100.0, "sight_margin_m", why);
}

void StartCueOptions::requireValid(const std::string& source) const { hnav::requireValid(*this, source); }

namespace {

constexpr double kCueRadPerDeg = std::numbers::pi / 180.0;

const std::string& cueStreetName(const WalkingMap& map, int street) {
  static const std::string kNoName;
  return street >= 0 ? map.streets()[street].name : kNoName;
}

// The distance of `p` from the segment a–b.
double cueOffsetFromSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

// The points of edge `e` in the order walked from `node`.
std::vector<Eigen::Vector2d> cueEdgeLineFrom(const WalkingMap& map, int e, int node) {
  const StreetEdge& se = map.edges()[e];
  std::vector<Eigen::Vector2d> line = se.polyline;
  if (line.size() < 2) line = {map.nodes()[se.from], map.nodes()[se.to]};
  if (se.to == node && se.from != node) std::reverse(line.begin(), line.end());
  return line;
}

// A node met walking the start street: how far on, how far the street strays from the straight line to it, and the
// named streets of other names meeting it there.
struct CueStop {
  int node = -1;
  double walked = 0.0;
  double deviation = 0.0;
  bool street_ends = false;  // no way carries the start street's name on
  std::vector<int> streets;
};

// Walks the start street from `v`, arrived on the start edge `e` with `walked` metres behind, through its
// same-name continuation, as far as the walk is in sight: within `max_m`, or beyond along a stretch that keeps
// within `sight_m` of the straight line from the start. `ahead`: continues only where exactly one way carries the
// name and the recipient's default continuation takes it (the walk the stranger surely makes); else also where the
// default or a sole way of that name goes on (the walk it might make). An unnamed start way is walked along the
// default continuation while that is unnamed too (a path or footway followed without an instruction).
std::vector<CueStop> cueWalkAlong(const WalkingMap& map, const Eigen::Vector2d& start, int v, int e, double walked,
                                  const std::string& own, const RecipientOptions& r, bool ahead, double max_m,
                                  double sight_m) {
  std::vector<CueStop> stops;
  std::vector<Eigen::Vector2d> points = {start};
  {
    // The start edge between the start and `v`.
    std::vector<Eigen::Vector2d> back = cueEdgeLineFrom(map, e, v);
    double d = 0.0;
    std::vector<Eigen::Vector2d> between;
    for (std::size_t k = 1; k < back.size(); ++k) {
      d += (back[k] - back[k - 1]).norm();
      if (d >= walked) break;
      between.push_back(back[k]);
    }
    points.insert(points.end(), between.rbegin(), between.rend());
  }
  for (std::size_t guard = 0; guard <= map.edges().size(); ++guard) {
    points.push_back(map.nodes()[v]);
    CueStop stop;
    stop.node = v;
    stop.walked = walked;
    for (const Eigen::Vector2d& p : points) {
      stop.deviation = std::max(stop.deviation, cueOffsetFromSegment(p, start, map.nodes()[v]));
    }
    if (walked > max_m && !(stop.deviation <= sight_m)) break;
    int same = 0, same_edge = -1;
    for (const int b : map.incident(v)) {
      if (b == e) continue;
      const int s = perceivedStreet(map, b, r.sidewalk_offset_m);
      const std::string& name = cueStreetName(map, s);
      if (name.empty()) continue;
      if (name == own) {
        ++same, same_edge = b;
      } else if (std::find(stop.streets.begin(), stop.streets.end(), s) == stop.streets.end()) {
        stop.streets.push_back(s);
      }
    }
    const int natural = straightContinuation(map, v, e, 15.0, r);
    const bool natural_same = natural >= 0 && cueStreetName(map, perceivedStreet(map, natural, r.sidewalk_offset_m)) == own;
    stop.street_ends = !own.empty() && same == 0;
    stops.push_back(std::move(stop));
    int next = -1;
    if (own.empty()) {
      next = natural_same ? natural : -1;  // an unnamed way: on along the way taken without an instruction
    } else if (ahead) {
      next = same == 1 && natural == same_edge ? same_edge : -1;
    } else {
      next = natural_same ? natural : same == 1 ? same_edge : -1;
    }
    if (next < 0) break;
    const std::vector<Eigen::Vector2d> line = cueEdgeLineFrom(map, next, v);
    points.insert(points.end(), line.begin() + 1, line.end() - 1);
    const StreetEdge& se = map.edges()[next];
    v = se.from == v ? se.to : se.from;
    e = next;
    walked += se.length_m;
  }
  return stops;
}

bool cueWalkMeets(const std::vector<CueStop>& stops, int street, const WalkingMap& map) {
  for (const CueStop& s : stops) {
    for (const int x : s.streets) {
      if (cueStreetName(map, x) == cueStreetName(map, street)) return true;
    }
  }
  return false;
}

struct CueEnds {
  int ahead = -1, behind = -1;  // the start edge's end the route walks to, and the other
  double to_ahead = 0.0, to_behind = 0.0;
  std::string own;              // the start street's name ("" unnamed)
};

bool cueEnds(const WalkingMap& map, const Route& route, const RecipientOptions& r, CueEnds& c) {
  if (route.nodes.empty() || route.points.empty() || route.points[0].edge_out < 0) return false;
  const int e = route.points[0].edge_out;
  const StreetEdge& se = map.edges()[e];
  const EdgeSnap snap = snapOntoEdge(map, e, route.start);
  const bool to_to = route.nodes.front() == se.to;
  c.ahead = to_to ? se.to : se.from;
  c.behind = to_to ? se.from : se.to;
  c.to_ahead = to_to ? se.length_m - snap.along_m : snap.along_m;
  c.to_behind = se.length_m - c.to_ahead;
  c.own = cueStreetName(map, perceivedStreet(map, e, r.sidewalk_offset_m));
  return true;
}

// The walks along the start street the way the route goes (sure, in sight) and the other way (possible, seen
// generously): what a cue may name and what rules it out.
struct CueWalks {
  std::vector<CueStop> ahead, behind;
};

CueWalks cueWalks(const WalkingMap& map, const Route& route, const RecipientOptions& r, const CueEnds& c,
                  double margin_m, bool reversed) {
  const int e = route.points[0].edge_out;
  const double sight = r.street_sight_offset_m;
  const int fore = reversed ? c.behind : c.ahead, aft = reversed ? c.ahead : c.behind;
  const double to_fore = reversed ? c.to_behind : c.to_ahead, to_aft = reversed ? c.to_ahead : c.to_behind;
  CueWalks w;
  w.ahead = cueWalkAlong(map, route.start, fore, e, to_fore, c.own, r, true, r.visible_target_m,
                         sight > 0.0 ? sight - margin_m : -1.0);
  w.behind = cueWalkAlong(map, route.start, aft, e, to_aft, c.own, r, false, 2.0 * r.visible_target_m,
                          sight > 0.0 ? sight + margin_m : -1.0);
  return w;
}

bool cueNameSaid(const std::vector<std::string>& said, const std::string& name) {
  for (const std::string& s : said) {
    if (!name.empty() && s == name) return true;
  }
  return false;
}

// Whether the route walks the start street (by name) from the start as far as `node`.
bool routeFollowsStartStreetTo(const WalkingMap& map, const Route& route, const std::string& own, int node,
                               double sidewalk_offset_m) {
  for (std::size_t k = 0; k < route.edges.size() && k < route.nodes.size(); ++k) {
    if (own.empty() || cueStreetName(map, perceivedStreet(map, route.edges[k], sidewalk_offset_m)) != own) return false;
    if (route.nodes[k] == node) return true;
  }
  return false;
}

}  // namespace

int startCrossStreetSide(const WalkingMap& map, const Route& route, int street, const RecipientOptions& recipient,
                         double margin_m) {
  CueEnds c;
  if (street < 0 || !cueEnds(map, route, recipient, c)) return 0;
  const CueWalks fore = cueWalks(map, route, recipient, c, margin_m, false);
  if (cueWalkMeets(fore.ahead, street, map) && !cueWalkMeets(fore.behind, street, map)) return 1;
  const CueWalks aft = cueWalks(map, route, recipient, c, margin_m, true);
  if (cueWalkMeets(aft.ahead, street, map) && !cueWalkMeets(aft.behind, street, map)) return -1;
  return 0;
}

std::optional<Instruction> startCue(const WalkingMap& map, const Route& route, const std::vector<Instruction>& ins,
                                    const RecipientOptions& r, const StartCueOptions& o) {
  r.requireValid("recipient options");
  o.requireValid("start cue options");
  if (ins.empty() || ins[0].start_frame != StartFrame::kCardinal || route.points.empty()) return std::nullopt;
  std::vector<std::string> said = namesSaid(map, ins[0]);
  if (ins.size() > 1) {
    const std::vector<std::string> next = namesSaid(map, ins[1]);
    said.insert(said.end(), next.begin(), next.end());
  }
  Instruction cue = ins[0];
  cue.start_cardinal = -1;
  CueEnds c;
  CueWalks walks;
  const bool on_edge = cueEnds(map, route, r, c);
  if (on_edge) walks = cueWalks(map, route, r, c, o.sight_margin_m, false);
  auto streetCue = [&](int x, StartCue kind) {
    cue.start_frame = StartFrame::kStreet;
    cue.start_cue = kind;
    cue.start_street = perceivedStreet(map, route.points[0].edge_out, r.sidewalk_offset_m);
    // The start street is said only where its name is not said by the first two instructions anyway.
    if (cue.start_street >= 0 && (c.own.empty() || cueNameSaid(said, c.own))) cue.start_street = -1;
    cue.start_cue_street = x;
    return cue;
  };
  // A street the cue may name: not said by the first two sentences, in sight only the way the route goes.
  auto usable = [&](int x) {
    return !cueNameSaid(said, cueStreetName(map, x)) && startCrossStreetSide(map, route, x, r, o.sight_margin_m) == 1;
  };
  // (1) Along the start street towards a named street in sight ahead, the nearest first.
  for (const CueStop& s : walks.ahead) {
    if (s.walked > r.visible_target_m) break;
    for (const int x : s.streets) {
      if (usable(x)) return streetCue(x, StartCue::kStreetAhead);
    }
  }
  // (2)–(4) A landmark ahead, beside or behind, the most salient of the most preferred kind.
  const double h = route.points[0].heading_out;
  int best[3] = {-1, -1, -1};  // ahead, beside, behind
  StartSide beside_side = StartSide::kLeft;
  const auto& lms = map.landmarks();
  for (int l = 0; l < static_cast<int>(lms.size()); ++l) {
    if (lms[l].saliency < o.min_saliency || cueNameSaid(said, lms[l].name)) continue;
    const Eigen::Vector2d v = lms[l].position - route.start;
    const double d = v.norm();
    if (d < 1.0) continue;
    const double off = angleDifference(h, std::atan2(v.y(), v.x()));  // positive: to the left
    int kind = -1;
    if (d <= r.visible_target_m && d >= o.landmark_min_m && std::abs(off) <= o.landmark_cone_deg * kCueRadPerDeg) {
      kind = 0;
    }
    if (d <= r.landmark_cue_m && std::abs(off) >= o.beside_min_deg * kCueRadPerDeg &&
        std::abs(off) <= o.beside_max_deg * kCueRadPerDeg) {
      kind = 1;
    }
    if (d <= r.visible_target_m && d >= o.landmark_min_m / 3.0 &&
        std::numbers::pi - std::abs(off) <= o.landmark_cone_deg * kCueRadPerDeg) {
      kind = 2;
    }
    if (kind < 0 || (best[kind] >= 0 && lms[best[kind]].saliency >= lms[l].saliency)) continue;
    best[kind] = l;
    if (kind == 1) beside_side = off > 0.0 ? StartSide::kLeft : StartSide::kRight;
  }
  static constexpr StartCue kLandmarkCues[] = {StartCue::kLandmarkAhead, StartCue::kLandmarkBeside,
                                               StartCue::kLandmarkBehind};
  for (int kind = 0; kind < 3; ++kind) {
    if (best[kind] < 0) continue;
    cue.start_frame = StartFrame::kLandmark;
    cue.start_cue = kLandmarkCues[kind];
    cue.start_landmark = best[kind];
    cue.start_side = kind == 0 ? StartSide::kAhead : kind == 1 ? beside_side : StartSide::kBehind;
    return cue;
  }
  // (5) Towards a landmark at the first turn: it cues that turn (near it, on or before it) and is in sight.
  const auto turn = std::find_if(ins.begin(), ins.end(), [](const Instruction& in) { return in.turn != TurnDirection::kStraight; });
  if (turn != ins.end() && turn->anchorPoint() + 1 < static_cast<int>(route.points.size()) &&
      route.points[turn->anchorPoint()].along_m <= r.visible_target_m) {
    const DecisionPoint& p = route.points[turn->anchorPoint()];
    const Eigen::Vector2d arrival(std::cos(p.heading_in), std::sin(p.heading_in));
    int chosen = -1;
    for (int l = 0; l < static_cast<int>(lms.size()); ++l) {
      if (lms[l].saliency < o.min_saliency || cueNameSaid(said, lms[l].name)) continue;
      const Eigen::Vector2d at = lms[l].position - p.position, v = lms[l].position - route.start;
      const double off = angleDifference(h, std::atan2(v.y(), v.x()));
      if (at.norm() > r.landmark_cue_m || at.dot(arrival) > r.landmark_beyond_m || v.norm() > r.visible_target_m ||
          v.norm() < o.landmark_min_m || std::abs(off) > o.turn_landmark_cone_deg * kCueRadPerDeg) {
        continue;
      }
      if (chosen < 0 || lms[l].saliency > lms[chosen].saliency) chosen = l;
    }
    if (chosen >= 0) {
      cue.start_frame = StartFrame::kLandmark;
      cue.start_cue = StartCue::kTurnLandmark;
      cue.start_landmark = chosen;
      cue.start_side = StartSide::kAhead;
      return cue;
    }
  }
  // (6) Towards the street where the start street ends, seen along it; (7) a cross street further on, seen along
  // it, where the route follows the start street to it.
  if (!walks.ahead.empty() && walks.ahead.back().street_ends) {
    for (const int x : walks.ahead.back().streets) {
      if (usable(x)) return streetCue(x, StartCue::kStreetEnd);
    }
  }
  for (const CueStop& s : walks.ahead) {
    if (s.walked <= r.visible_target_m || !routeFollowsStartStreetTo(map, route, c.own, s.node, r.sidewalk_offset_m)) continue;
    for (const int x : s.streets) {
      if (usable(x)) return streetCue(x, StartCue::kStreetFar);
    }
  }
  // (8) Away from a named street in sight the other way along the start way (the stranger's sure walk that way
  // meets it, the route's way does not, even seen generously), the nearest first.
  if (on_edge) {
    const CueWalks back = cueWalks(map, route, r, c, o.sight_margin_m, true);
    for (const CueStop& s : back.ahead) {
      for (const int x : s.streets) {
        if (cueNameSaid(said, cueStreetName(map, x)) || startCrossStreetSide(map, route, x, r, o.sight_margin_m) != -1) {
          continue;
        }
        Instruction away = streetCue(x, StartCue::kStreetBehind);
        away.start_side = StartSide::kBehind;
        return away;
      }
    }
  }
  // (9) A landmark in sight ahead to one side (within its own visibility_m too), else (10) behind to one side (as
  // far off straight behind): the most salient.
  int side_landmark[2] = {-1, -1};
  double side_off[2] = {0.0, 0.0};
  for (int l = 0; l < static_cast<int>(lms.size()); ++l) {
    if (lms[l].saliency < o.min_saliency || cueNameSaid(said, lms[l].name)) continue;
    const Eigen::Vector2d v = lms[l].position - route.start;
    const double d = v.norm(), off = angleDifference(h, std::atan2(v.y(), v.x()));
    // Off to one side it is seen only within its own visibility (a shop is not spotted 150 m off at 50°).
    if (d < o.landmark_min_m || d > std::min(r.visible_target_m, lms[l].visibility_m)) continue;
    const bool behind = std::abs(off) > std::numbers::pi / 2;
    const double from_axis = behind ? std::numbers::pi - std::abs(off) : std::abs(off);
    if (from_axis <= o.landmark_cone_deg * kCueRadPerDeg || from_axis > o.ahead_side_max_deg * kCueRadPerDeg) continue;
    const int k = behind ? 1 : 0;
    if (side_landmark[k] < 0 || lms[l].saliency > lms[side_landmark[k]].saliency) side_landmark[k] = l, side_off[k] = off;
  }
  for (int k = 0; k < 2; ++k) {
    if (side_landmark[k] < 0) continue;
    const bool left = side_off[k] > 0.0;
    cue.start_frame = StartFrame::kLandmark;
    cue.start_cue = k == 0 ? StartCue::kLandmarkAheadSide : StartCue::kLandmarkBehindSide;
    cue.start_landmark = side_landmark[k];
    cue.start_side = k == 0 ? (left ? StartSide::kAheadLeft : StartSide::kAheadRight)
                            : (left ? StartSide::kBehindLeft : StartSide::kBehindRight);
    return cue;
  }
  return std::nullopt;
}

bool giveStartByCue(const WalkingMap& map, const Route& route, std::vector<Instruction>& instructions,
                    const RecipientOptions& recipient, const StartCueOptions& options) {
  std::optional<Instruction> cue = startCue(map, route, instructions, recipient, options);
  if (!cue) return false;
  instructions[0] = *cue;
  return true;
}

}  // namespace hnav::directions
