#include "hnav/directions/follower.hpp"

#include <cmath>
#include <limits>
#include <tuple>

#include "directions/route_analysis.hpp"
#include "hnav/core/geometry.hpp"
#include "hnav/directions/describe.hpp"

namespace hnav::directions {
namespace {

constexpr double kDeg = kPi / 180.0;

struct Walker {
  const WalkingMap& map;
  const Route& route;
  const Instruction& in;
  int goal_edge;
  const RecipientOptions& recipient;
  std::string reason;

  // The street and category of edge e as the stranger sees them (a sidewalk is its street's).
  int streetOf(int e) const { return perceivedStreet(map, e, recipient.sidewalk_offset_m); }
  StreetCategory categoryOf(int e) const { return perceivedCategory(map, e, recipient.sidewalk_offset_m); }

  double arrivalHeading(int v, int e) const { return normalizeAngle(edgeHeadingFrom(map, e, v) + kPi); }

  // The branch at v (arrived on e) the instruction's turn picks, or −1 when none or several fit.
  int chooseTurn(int v, int e) {
    const double h = arrivalHeading(v, e);
    if (in.turn == TurnDirection::kStraight && in.turn_frame == TurnFrame::kEgocentric && !in.name_out) {
      const int s = straightContinuation(map, v, e, 15.0, recipient);
      // "Straight on onto the <category>" where straight on alone is unclear: the straight branch of that category.
      if (s >= 0 && (!in.category_out || categoryOf(s) == in.out_category)) return s;
      if (!in.category_out) {
        reason = "no clear way straight on";
        return -1;
      }
    }
    int chosen = -1, count = 0;
    bool skipped = false;
    double best_card = 1e9;
    int card_count = 0;
    for (const int b : map.incident(v)) {
      if (b == e && !skipped) {
        skipped = true;
        continue;
      }
      const double heading = edgeHeadingFrom(map, b, v);
      const double angle = angleDifference(h, heading);
      if (in.turn_frame == TurnFrame::kCardinal) {
        double d = std::fmod(std::abs(compassBearing(heading) - 45.0 * in.cardinal), 360.0);
        d = std::min(d, 360.0 - d);
        if (d < 45.0) ++card_count;
        if (d < best_card) best_card = d, chosen = b;
        continue;
      }
      const TurnDirection c = classifyTurn(angle);
      bool fits = false;
      if (in.turn_frame == TurnFrame::kCounter) {
        fits = c != TurnDirection::kStraight && (angle > 0) == isLeft(in.turn);
      } else {
        fits = c == in.turn && (!in.name_out || streetOf(b) == in.out_street) &&
               (!in.category_out || categoryOf(b) == in.out_category);
      }
      if (fits) ++count, chosen = b;
    }
    if (in.turn_frame == TurnFrame::kCardinal) {
      if (card_count != 1 || best_card > 20.0) {
        reason = "cardinal direction does not pick one street";
        return -1;
      }
      return chosen;
    }
    if (count != 1 && (in.turn == TurnDirection::kSlightLeft || in.turn == TurnDirection::kSlightRight)) {
      const int fork = outermostAhead(v, e);
      if (fork >= 0) return fork;
    }
    if (count != 1) {
      reason = count == 0 ? "no street in the direction told" : "several streets in the direction told";
      return -1;
    }
    return chosen;
  }

  // "Keep left / right" at a fork: the outermost noticed branch within 60° of straight on, clear by 10°.
  int outermostAhead(int v, int e) const {
    const double h = arrivalHeading(v, e);
    const bool left = isLeft(in.turn);
    int best = -1;
    double best_angle = 0.0, next_angle = 0.0;
    int ahead = 0;
    bool skipped = false;
    for (const int b : map.incident(v)) {
      if (b == e && !skipped) {
        skipped = true;
        continue;
      }
      const bool minor_branch = isMinorCategory(categoryOf(b)) && !isMinorCategory(categoryOf(e));
      if (recipient.ignore_minor_branches && minor_branch) continue;
      const double a = (left ? 1.0 : -1.0) * angleDifference(h, edgeHeadingFrom(map, b, v));
      if (std::abs(a) >= 60.0 * kDeg) continue;
      ++ahead;
      if (best < 0 || a > best_angle) {
        next_angle = best < 0 ? -1e9 : best_angle;
        best = b, best_angle = a;
      } else {
        next_angle = std::max(next_angle, a);
      }
    }
    if (ahead < 2 || best_angle < next_angle + 10.0 * kDeg) return -1;
    if (in.name_out && streetOf(best) != in.out_street) return -1;
    if (in.category_out && categoryOf(best) != in.out_category) return -1;
    return best;
  }

  // Branches on the turn side at v other than the arrival and the continuation.
  int sideBranches(int v, int e, int continuation) const {
    const double h = arrivalHeading(v, e);
    int n = 0;
    bool skipped = false;
    for (const int b : map.incident(v)) {
      if (b == e && !skipped) {
        skipped = true;
        continue;
      }
      if (b == continuation) continue;
      if (recipient.ignore_minor_branches && isMinorCategory(categoryOf(b)) &&
          !isMinorCategory(categoryOf(e))) {
        continue;  // not noticed, not counted
      }
      const double angle = angleDifference(h, edgeHeadingFrom(map, b, v));
      if (classifyTurn(angle) != TurnDirection::kStraight && (angle > 0) == isLeft(in.turn)) ++n;
    }
    return n;
  }

  bool hasBranch(int v, int e, bool street) const {
    bool skipped = false;
    for (const int b : map.incident(v)) {
      if (b == e && !skipped) {
        skipped = true;
        continue;
      }
      if (street ? streetOf(b) == in.anchor_street : categoryOf(b) == in.anchor_category) return true;
    }
    return false;
  }

  // Walks from v along edge e until the anchor; returns (node, arrival edge) there, node −1 on failure, or
  // node −2 when the goal was reached.
  std::pair<int, int> walk(int v, int e, double walked) {
    int intersections = 0, side_count = 0, times_done = 0;
    for (std::size_t guard = 0; guard < 4 * map.edges().size() + 8; ++guard) {
      const StreetWalk w = walkToIntersection(map, v, e, goal_edge);
      if (w.reached_goal_edge) {
        if (in.to + 1 == static_cast<int>(route.points.size())) return {-2, -1};
        reason = "walked past the goal";
        return {-1, -1};
      }
      walked += w.length_m;
      v = w.node, e = w.arrival_edge;
      if (map.degree(v) == 1) {
        reason = "reached a dead end";
        return {-1, -1};
      }
      if (perceivedJunction(map, v, e, -1, recipient)) ++intersections;
      const int straight = straightContinuation(map, v, e, 15.0, recipient);
      // Told to follow the path: the path leads on where the straight default is lost.
      const int onward = in.follow_path ? pathContinuation(map, v, e, 15.0, recipient) : straight;
      bool here = false;
      const bool to_goal = in.to + 1 == static_cast<int>(route.points.size());
      switch (to_goal ? Anchor::kGoal : in.anchor) {  // towards the goal the anchor describes the goal itself
        case Anchor::kNext: here = intersections == 1 && perceivedJunction(map, v, e, -1, recipient); break;
        case Anchor::kCounter: here = intersections == in.counter && perceivedJunction(map, v, e, -1, recipient); break;
        case Anchor::kSideCounter: {
          const int m = sideBranches(v, e, straight);
          if (side_count + m >= in.counter) {
            if (side_count + 1 != in.counter || m != 1) {
              reason = "the street counted is ambiguous";
              return {-1, -1};
            }
            here = true;
          }
          side_count += m;
          break;
        }
        case Anchor::kLandmark: {
          // Near the intersection and not beyond it.
          const Eigen::Vector2d d = map.landmarks()[in.anchor_landmark].position - map.nodes()[v];
          const double h = arrivalHeading(v, e);
          here = d.norm() <= recipient.landmark_cue_m &&
                 d.dot(Eigen::Vector2d(std::cos(h), std::sin(h))) <= recipient.landmark_beyond_m;
          break;
        }
        case Anchor::kMetric: {
          here = true;
          if (onward >= 0) {
            const StreetWalk next = walkToIntersection(map, v, onward);
            here = std::abs(walked - in.metric_m) <= std::abs(walked + next.length_m - in.metric_m);
          }
          break;
        }
        case Anchor::kCrossStreet: here = hasBranch(v, e, true); break;
        case Anchor::kCrossCategory: here = hasBranch(v, e, false); break;
        case Anchor::kTimes: here = true; break;
        default: break;
      }
      if (here) {
        if (in.anchor == Anchor::kTimes && ++times_done < in.counter) {
          const int t = chooseTurn(v, e);
          if (t < 0) return {-1, -1};
          e = t;
          continue;
        }
        return {v, e};
      }
      if (onward < 0) {
        reason = in.follow_path ? "lost: the path does not lead on plainly" : "lost: no way straight on and no instruction";
        return {-1, -1};
      }
      e = onward;
    }
    reason = "walked in circles";
    return {-1, -1};
  }
};

// Where walking starts: from node v along edge e, with `walked` metres already behind (negative: the part of the
// edge behind the start).
struct WalkStart {
  int v = -1, e = -1;
  double walked = 0.0;
};

// The start of the first instruction: its start frame (or, naming only the street, where the anchor lies) picks
// one of the two directions. Returns false when that already decides `result`.
bool startWalk(const WalkingMap& map, const Route& route, const Instruction& in, const RecipientOptions& recipient,
               FollowResult& result, WalkStart& start) {
  double target = 0.0;
  if (in.start_frame == StartFrame::kCardinal) {
    target = (90.0 - 45.0 * in.start_cardinal) * kDeg;
  } else if (in.start_frame == StartFrame::kStreet && in.start_cue_street >= 0) {
    // "Along S towards X" ("away from X"): the shared rule says which way along the start street meets X.
    int side = startCrossStreetSide(map, route, in.start_cue_street, recipient);
    if (side == 0) {
      result.reason = "the street the start heads for gives no direction";
      return false;
    }
    if (in.start_side == StartSide::kBehind) side = -side;
    target = side > 0 ? route.points[0].heading_out : normalizeAngle(route.points[0].heading_out + kPi);
  } else {
    if (in.start_frame != StartFrame::kLandmark && in.anchor_landmark < 0) {
      result.reason = "the start gives no direction";
      return false;
    }
    const Eigen::Vector2d p = in.start_frame == StartFrame::kLandmark ? map.landmarks()[in.start_landmark].position
                                                                      : map.landmarks()[in.anchor_landmark].position;
    const Eigen::Vector2d d = p - route.start;
    target = std::atan2(d.y(), d.x());
    if (in.start_frame == StartFrame::kLandmark) {
      // Beside: the heading a quarter turn from the landmark; ahead / behind to one side: an eighth / three
      // eighths; behind: away from it.
      double turn = 0.0;
      if (in.start_side == StartSide::kLeft || in.start_side == StartSide::kRight) turn = kPi / 2;
      if (in.start_side == StartSide::kAheadLeft || in.start_side == StartSide::kAheadRight) turn = kPi / 4;
      if (in.start_side == StartSide::kBehindLeft || in.start_side == StartSide::kBehindRight) turn = 3 * kPi / 4;
      if (in.start_side == StartSide::kLeft || in.start_side == StartSide::kAheadLeft ||
          in.start_side == StartSide::kBehindLeft) {
        turn = -turn;
      }
      if (in.start_side == StartSide::kBehind) turn = kPi;
      target = normalizeAngle(target + turn);
    }
  }
  const double forward = route.points[0].heading_out;
  if (std::abs(angleDifference(target, forward)) >= std::abs(angleDifference(target, normalizeAngle(forward + kPi)))) {
    result.reason = "the start frame points the wrong way";
    return false;
  }
  if (route.nodes.empty()) {
    result.ok = in.to + 1 == static_cast<int>(route.points.size());
    if (!result.ok) result.reason = "the goal is before the first intersection";
    return false;
  }
  const StreetEdge& se = map.edges()[route.points[0].edge_out];
  const EdgeSnap snap = snapOntoEdge(map, route.points[0].edge_out, route.start);
  const bool towards_to = route.nodes.front() == se.to;
  start.v = towards_to ? se.from : se.to;
  start.e = route.points[0].edge_out;
  start.walked = -(towards_to ? snap.along_m : se.length_m - snap.along_m);
  return true;
}

// "Walk to <street>" or "walk to <landmark>": the recipient finds it by other means and stands at its nearest
// point (arriving the way the route does). Returns false when that already decides `result`.
bool destinationEnd(const WalkingMap& map, const Route& route, const Instruction& in,
                    const RecipientOptions& recipient, FollowResult& result, int& end, int& arrival) {
  const bool to_goal = in.to + 1 == static_cast<int>(route.points.size());
  if (in.anchor_street >= 0) {
    const int node = nearestStreetNode(map, in.anchor_street, route.points[in.from].position, 10.0,
                                       recipient.sidewalk_offset_m);
    if (to_goal || node < 0 || node != route.points[in.to].node) {
      result.reason = "the street is reached elsewhere";
      return false;
    }
    end = node;
    arrival = route.points[in.to].edge_in;
    return true;
  }
  // The intersection nearest to the landmark.
  const Eigen::Vector2d lp = map.landmarks()[in.anchor_landmark].position;
  int best = -1;
  for (int u = 0; u < static_cast<int>(map.nodes().size()); ++u) {
    if (map.degree(u) >= 3 && (best < 0 || (map.nodes()[u] - lp).norm() < (map.nodes()[best] - lp).norm())) best = u;
  }
  if (to_goal) {
    result.ok = (map.nodes()[best] - route.goal).norm() <= 2 * map.landmarks()[in.anchor_landmark].visibility_m;
    if (!result.ok) result.reason = "the landmark is not at the goal";
    return false;
  }
  if (best != route.points[in.to].node) {
    result.reason = "the landmark's nearest intersection is elsewhere";
    return false;
  }
  end = best;
  arrival = route.points[in.to].edge_in;
  return true;
}

// A double turn: from the first turn's junction `end` (arrived on `arrival`), takes the first turn (by its direction
// alone) and walks on to the next junction a stranger notices, within double_turn_max_m; `end` and `arrival` then
// describe that junction. Returns false when that already decides `result`.
bool secondTurnJunction(const WalkingMap& map, const Route& route, const Instruction& in,
                        const RecipientOptions& recipient, int& end, int& arrival, FollowResult& result) {
  if (recipient.double_turn_max_m <= 0.0) {
    result.reason = "double turns are off (double_turn_max_m = 0)";
    return false;
  }
  Instruction first = in;
  first.then_turn = TurnDirection::kStraight;
  first.name_out = first.category_out = false;
  Walker walker{map, route, first, route.points.back().edge_in, recipient, {}};
  int e = walker.chooseTurn(end, arrival);
  if (e < 0) {
    result.reason = walker.reason;
    return false;
  }
  int v = end;
  double walked = 0.0;
  for (std::size_t guard = 0; guard < map.edges().size() + 1; ++guard) {
    const StreetWalk w = walkToIntersection(map, v, e, route.points.back().edge_in);
    walked += w.length_m;
    if (w.reached_goal_edge || map.degree(w.node) == 1 || walked > recipient.double_turn_max_m + 0.5) break;
    v = w.node, e = w.arrival_edge;
    if (perceivedJunction(map, v, e, -1, recipient)) {
      end = v, arrival = e;
      return true;
    }
    e = straightContinuation(map, v, e, 15.0, recipient);
    if (e < 0) break;
  }
  result.reason = "no junction for the second turn close after the first";
  return false;
}

}  // namespace

FollowResult followInstruction(const WalkingMap& map, const Route& route, const Instruction& in,
                               const RecipientOptions& recipient) {
  FollowResult result;
  const int n = static_cast<int>(route.points.size());
  if (in.from < 0 || in.to <= in.from || in.to >= n) {
    result.reason = "instruction outside the route";
    return result;
  }
  const bool to_goal = in.to == n - 1;
  Walker walker{map, route, in, route.points.back().edge_in, recipient, {}};
  WalkStart start;
  if (in.from == 0) {
    if (!startWalk(map, route, in, recipient, result, start)) return result;
  } else {
    start.v = route.points[in.from].node;
    start.e = route.points[in.from].edge_out;
  }
  int end = -1, arrival = -1;
  if (in.anchor == Anchor::kDestination) {
    if (!destinationEnd(map, route, in, recipient, result, end, arrival)) return result;
  } else {
    std::tie(end, arrival) = walker.walk(start.v, start.e, start.walked);
    if (end == -2) {
      result.ok = true;
      return result;
    }
    if (end < 0) {
      result.reason = walker.reason;
      return result;
    }
  }
  if (to_goal) {
    result.reason = "stopped before the goal";
    return result;
  }
  if (in.isDoubleTurn() && !secondTurnJunction(map, route, in, recipient, end, arrival, result)) return result;
  Instruction told = in;
  if (in.isDoubleTurn()) told.turn = in.then_turn;
  Walker last{map, route, told, route.points.back().edge_in, recipient, {}};
  const int turn = last.chooseTurn(end, arrival);
  if (turn < 0) {
    result.reason = last.reason;
    return result;
  }
  const DecisionPoint& target = route.points[in.to];
  if (end != target.node) {
    result.reason = "ended at the wrong intersection";
  } else if (turn != target.edge_out) {
    result.reason = "turned onto the wrong street";
  } else {
    result.ok = true;
  }
  return result;
}

FollowResult followDescription(const WalkingMap& map, const Route& route, std::span<const Instruction> description,
                               const RecipientOptions& recipient) {
  FollowResult result;
  int at = 0;
  for (std::size_t k = 0; k < description.size(); ++k) {
    if (description[k].from != at) {
      result.failed_instruction = static_cast<int>(k);
      result.reason = "instructions do not chain";
      return result;
    }
    FollowResult r = followInstruction(map, route, description[k], recipient);
    if (!r.ok) {
      r.failed_instruction = static_cast<int>(k);
      return r;
    }
    at = description[k].to;
  }
  result.ok = at + 1 == static_cast<int>(route.points.size());
  if (!result.ok) result.reason = "the description stops before the goal";
  return result;
}

}  // namespace hnav::directions
