// Starts a stranger can set off by without a compass (describe.hpp, giveStartByCue): "Walk along S towards X"
// (the next named street meeting the start street ahead), "Head towards L" (a landmark ahead), "Start with L on
// your left" (one beside the start), "Walk away from L" (one behind); a compass direction only where none exists.

#include <cmath>
#include <numbers>

#include "hnav/core/geometry.hpp"
#include "hnav/directions/describe.hpp"

namespace hnav::directions {

namespace {

constexpr double kCueRadPerDeg = std::numbers::pi / 180.0;

const std::string& cueStreetName(const WalkingMap& map, int street) {
  static const std::string kNoName;
  return street >= 0 ? map.streets()[street].name : kNoName;
}

// Walks the start street from node `v`, arriving on edge `e` with `walked` metres behind, through junctions where
// exactly one way carries its name, to at most `max_m`: the first node where a named street of another name meets
// it, and that street in `cross` (−1: none). `wanted` ≥ 0: only a street of that name counts.
int cueWalkToCrossStreet(const WalkingMap& map, int v, int e, double walked, double max_m, double offset_m,
                         const std::string& own, int wanted, int& cross) {
  cross = -1;
  for (int guard = 0; guard < 64 && walked <= max_m; ++guard) {
    int next = -1, same = 0;
    for (const int b : map.incident(v)) {
      if (b == e) continue;
      const int s = perceivedStreet(map, b, offset_m);
      const std::string& name = cueStreetName(map, s);
      if (name.empty()) continue;
      if (name == own) {
        next = b;
        ++same;
      } else if (wanted < 0 || name == cueStreetName(map, wanted)) {
        cross = s;
        return v;
      }
    }
    if (own.empty() || same != 1) return -1;
    const StreetEdge& se = map.edges()[next];
    v = se.from == v ? se.to : se.from;
    e = next;
    walked += se.length_m;
  }
  return -1;
}

struct CueEnds {
  int ahead = -1, behind = -1;  // the start edge's end the route walks to, and the other
  double to_ahead = 0.0, to_behind = 0.0;
  std::string own;              // the start street's name ("" unnamed)
};

bool cueEnds(const WalkingMap& map, const Route& route, const StartCueOptions& o, CueEnds& c) {
  if (route.nodes.empty() || route.points.empty() || route.points[0].edge_out < 0) return false;
  const int e = route.points[0].edge_out;
  const StreetEdge& se = map.edges()[e];
  const EdgeSnap snap = snapOntoEdge(map, e, route.start);
  const bool to_to = route.nodes.front() == se.to;
  c.ahead = to_to ? se.to : se.from;
  c.behind = to_to ? se.from : se.to;
  c.to_ahead = to_to ? se.length_m - snap.along_m : snap.along_m;
  c.to_behind = se.length_m - c.to_ahead;
  c.own = cueStreetName(map, perceivedStreet(map, e, o.sidewalk_offset_m));
  return true;
}

bool cueNameSaid(const std::vector<std::string>& said, const std::string& name) {
  for (const std::string& s : said) {
    if (!name.empty() && s == name) return true;
  }
  return false;
}

}  // namespace

int startCrossStreetSide(const WalkingMap& map, const Route& route, int street, const StartCueOptions& o) {
  CueEnds c;
  if (street < 0 || !cueEnds(map, route, o, c)) return 0;
  const int e = route.points[0].edge_out;
  int cross = -1;
  const bool ahead = cueWalkToCrossStreet(map, c.ahead, e, c.to_ahead, o.cross_street_max_m, o.sidewalk_offset_m,
                                          c.own, street, cross) >= 0;
  const bool behind = cueWalkToCrossStreet(map, c.behind, e, c.to_behind, 2.0 * o.cross_street_max_m,
                                           o.sidewalk_offset_m, c.own, street, cross) >= 0;
  // Also the far reach ahead: a street met both ways within the far reach is no direction.
  const bool behind_near = cueWalkToCrossStreet(map, c.behind, e, c.to_behind, o.cross_street_max_m,
                                                o.sidewalk_offset_m, c.own, street, cross) >= 0;
  const bool ahead_far = cueWalkToCrossStreet(map, c.ahead, e, c.to_ahead, 2.0 * o.cross_street_max_m,
                                              o.sidewalk_offset_m, c.own, street, cross) >= 0;
  if (ahead && !behind) return 1;
  if (behind_near && !ahead_far) return -1;
  return 0;
}

std::optional<Instruction> startCue(const WalkingMap& map, const Route& route, const std::vector<Instruction>& ins,
                                    const StartCueOptions& o) {
  if (ins.empty() || ins[0].start_frame != StartFrame::kCardinal || route.points.empty()) return std::nullopt;
  std::vector<std::string> said = namesSaid(map, ins[0]);
  if (ins.size() > 1) {
    const std::vector<std::string> next = namesSaid(map, ins[1]);
    said.insert(said.end(), next.begin(), next.end());
  }
  Instruction cue = ins[0];
  cue.start_cardinal = -1;
  // Along the start street towards the next named street ahead.
  CueEnds c;
  if (cueEnds(map, route, o, c)) {
    int cross = -1;
    cueWalkToCrossStreet(map, c.ahead, route.points[0].edge_out, c.to_ahead, o.cross_street_max_m,
                         o.sidewalk_offset_m, c.own, -1, cross);
    if (cross >= 0 && !cueNameSaid(said, cueStreetName(map, cross)) &&
        startCrossStreetSide(map, route, cross, o) == 1) {
      cue.start_frame = StartFrame::kStreet;
      cue.start_street = perceivedStreet(map, route.points[0].edge_out, o.sidewalk_offset_m);
      // The start street is said only where its name is not said by the first two instructions anyway.
      if (cue.start_street >= 0 && (c.own.empty() || cueNameSaid(said, c.own))) cue.start_street = -1;
      cue.start_cue_street = cross;
      return cue;
    }
  }
  // A landmark ahead, beside or behind, the most salient of the most preferred kind.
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
    if (d <= o.landmark_max_m && d >= 30.0 && std::abs(off) <= o.landmark_cone_deg * kCueRadPerDeg) kind = 0;
    if (d <= o.beside_max_m && std::abs(off) >= o.beside_min_deg * kCueRadPerDeg &&
        std::abs(off) <= o.beside_max_deg * kCueRadPerDeg) {
      kind = 1;
    }
    if (d <= o.landmark_max_m && d >= 10.0 && std::numbers::pi - std::abs(off) <= o.landmark_cone_deg * kCueRadPerDeg) {
      kind = 2;
    }
    if (kind < 0 || (best[kind] >= 0 && lms[best[kind]].saliency >= lms[l].saliency)) continue;
    best[kind] = l;
    if (kind == 1) beside_side = off > 0.0 ? StartSide::kLeft : StartSide::kRight;
  }
  for (int kind = 0; kind < 3; ++kind) {
    if (best[kind] < 0) continue;
    cue.start_frame = StartFrame::kLandmark;
    cue.start_landmark = best[kind];
    cue.start_side = kind == 0 ? StartSide::kAhead : kind == 1 ? beside_side : StartSide::kBehind;
    return cue;
  }
  return std::nullopt;
}

bool giveStartByCue(const WalkingMap& map, const Route& route, std::vector<Instruction>& instructions,
                    const StartCueOptions& options) {
  std::optional<Instruction> cue = startCue(map, route, instructions, options);
  if (!cue) return false;
  instructions[0] = *cue;
  return true;
}

}  // namespace hnav::directions
