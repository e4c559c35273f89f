#include "directions/route_analysis.hpp"

#include <algorithm>
#include <cmath>

#include "hnav/core/geometry.hpp"

namespace hnav::directions {
namespace {

constexpr double kRadPerDeg = kPi / 180.0;
constexpr double kForkDeg = 60.0;        // branches this close to straight on are "ahead" at a fork

bool sameClass(TurnDirection a, TurnDirection b) { return a == b; }

double bearingDifference(double a, double b) {
  const double d = std::fmod(std::abs(a - b), 360.0);
  return std::min(d, 360.0 - d);
}

// The cardinal direction (0 … 7) of a heading if it lies within 20° of it and no other heading within 45°.
int unambiguousCardinal(double heading, const std::vector<double>& others) {
  const double bearing = compassBearing(heading);
  const int c = static_cast<int>(std::lround(bearing / 45.0)) % 8;
  if (bearingDifference(bearing, 45.0 * c) > 20.0) return -1;
  for (const double o : others) {
    if (bearingDifference(compassBearing(o), 45.0 * c) < 45.0) return -1;
  }
  return c;
}

}  // namespace

TurnDirection classifyTurn(double angle) {
  const double a = std::abs(angle) / kRadPerDeg;
  const bool left = angle > 0;
  if (a < 25.0) return TurnDirection::kStraight;
  if (a < 60.0) return left ? TurnDirection::kSlightLeft : TurnDirection::kSlightRight;
  if (a < 135.0) return left ? TurnDirection::kLeft : TurnDirection::kRight;
  return left ? TurnDirection::kSharpLeft : TurnDirection::kSharpRight;
}

double compassBearing(double heading) {
  double b = 90.0 - heading / kRadPerDeg;
  b = std::fmod(b, 360.0);
  return b < 0 ? b + 360.0 : b;
}

double roundedDistance(double metres) {
  if (metres < 275.0) return std::max(50.0, 50.0 * std::round(metres / 50.0));
  return 100.0 * std::round(metres / 100.0);
}

int landmarkDirection(const Eigen::Vector2d& from, double heading, const Eigen::Vector2d& landmark) {
  const Eigen::Vector2d d = landmark - from;
  if (d.norm() < 1e-9) return 0;
  const double a = std::abs(angleDifference(heading, std::atan2(d.y(), d.x()))) / kRadPerDeg;
  return a < 60.0 ? 0 : a <= 120.0 ? 1 : 2;
}

// The heading from node v towards the point `view_m` along edge e and the ways it runs on through bends
// (degree-2 nodes); the next junction or dead end when that is nearer.
double viewHeading(const WalkingMap& map, int v, int e, double view_m) {
  const Eigen::Vector2d origin = map.nodes()[v];
  double left = view_m;
  for (std::size_t guard = 0; guard <= map.edges().size(); ++guard) {
    const StreetEdge& se = map.edges()[e];
    std::vector<Eigen::Vector2d> line = se.polyline;
    if (line.size() < 2) line = {map.nodes()[se.from], map.nodes()[se.to]};
    if (se.from != v) std::reverse(line.begin(), line.end());
    for (std::size_t k = 1; k < line.size(); ++k) {
      const double len = (line[k] - line[k - 1]).norm();
      if (left <= len && len > 0.0) {
        const Eigen::Vector2d p = line[k - 1] + (line[k] - line[k - 1]) * (left / len) - origin;
        return std::atan2(p.y(), p.x());
      }
      left -= len;
    }
    const int w = se.from == v ? se.to : se.from;
    if (map.degree(w) != 2) {
      const Eigen::Vector2d p = map.nodes()[w] - origin;
      return p.norm() > 0.0 ? std::atan2(p.y(), p.x()) : edgeHeadingFrom(map, e, v);
    }
    e = map.incident(w)[0] == e ? map.incident(w)[1] : map.incident(w)[0];
    v = w;
  }
  return edgeHeadingFrom(map, e, v);
}

namespace {

// Landmarks seen from decision point d: every visible one and the "head towards" candidates, most salient first.
void findLandmarks(const std::vector<Landmark>& landmarks, const DecisionPoint& d, const InstructionMdpOptions& options,
                   PointAnalysis& p) {
  for (int l = 0; l < static_cast<int>(landmarks.size()); ++l) {
    if ((landmarks[l].position - d.position).norm() <= landmarks[l].visibility_m) p.visible_landmarks.push_back(l);
  }
  std::stable_sort(p.visible_landmarks.begin(), p.visible_landmarks.end(),
                   [&](int a, int b) { return landmarks[a].saliency > landmarks[b].saliency; });
  if (!p.visible_landmarks.empty()) p.best_saliency = landmarks[p.visible_landmarks.front()].saliency;
  // "Head towards" candidates: salient landmarks close to the departure heading, not too far.
  for (int l = 0; l < static_cast<int>(landmarks.size()); ++l) {
    const Eigen::Vector2d v = landmarks[l].position - d.position;
    const double dist = v.norm();
    if (dist < 30.0 || dist > options.head_towards_max_m) continue;
    if (landmarks[l].saliency < options.head_towards_min_saliency) continue;
    if (std::abs(angleDifference(d.heading_out, std::atan2(v.y(), v.x()))) > options.head_towards_cone_deg * kRadPerDeg) {
      continue;
    }
    p.heading_landmarks.push_back(l);
  }
  std::stable_sort(p.heading_landmarks.begin(), p.heading_landmarks.end(),
                   [&](int a, int b) { return landmarks[a].saliency > landmarks[b].saliency; });
  if (p.heading_landmarks.size() > static_cast<std::size_t>(options.max_heading_landmarks)) {
    p.heading_landmarks.resize(options.max_heading_landmarks);
  }
}

// +1 (−1) when the route's branch is the leftmost (rightmost) of the noticed branches ahead (within kForkDeg of
// straight on), with another one ahead: outermost both 15 m out and fork_view_m along the branches, and clear of
// the next one by fork_margin_deg in one of the two views; 0 when it is not a fork or not clearly outermost.
int forkSide(const WalkingMap& map, const DecisionPoint& d, const RecipientOptions& recipient) {
  struct Ahead {
    double near, far;
  };
  Ahead route{0.0, 0.0};
  std::vector<Ahead> others;
  for (const Branch& b : d.branches) {
    if (b.twin) continue;
    const bool noticed = !recipient.ignore_minor_branches || !isMinorCategory(b.category) ||
                         isMinorCategory(d.category_in);
    if (std::abs(b.angle) >= kForkDeg * kRadPerDeg || (!noticed && !b.on_route)) continue;
    const Ahead a{b.angle, angleDifference(d.heading_in, viewHeading(map, d.node, b.edge, recipient.fork_view_m))};
    if (b.on_route) {
      route = a;
    } else {
      others.push_back(a);
    }
  }
  if (others.empty() || std::abs(d.turn_angle) >= kForkDeg * kRadPerDeg) return 0;
  for (const int side : {1, -1}) {
    double near_gap = 1e9, far_gap = 1e9;
    for (const Ahead& o : others) {
      near_gap = std::min(near_gap, side * (route.near - o.near));
      far_gap = std::min(far_gap, side * (route.far - o.far));
    }
    const double margin = recipient.fork_margin_deg * kRadPerDeg;
    if (near_gap >= margin || (near_gap > 0.0 && far_gap >= margin)) return side;
  }
  return 0;
}

// "Take the sharpest / gentlest turning to the <side>": +1 (−1) when the route's branch bends more (less) than every
// other noticed branch on its side bending at least kSideTurnDeg (a stranger's slack below the 25° of a turn),
// clear by fork_margin_deg 15 m out, or in the same order and clear by it fork_view_m along the branches.
constexpr double kSideTurnDeg = 15.0;
int sidePick(const WalkingMap& map, const DecisionPoint& d, const RecipientOptions& recipient) {
  const double side = d.turn_angle > 0 ? 1.0 : -1.0;
  const double route_near = side * d.turn_angle;
  const double route_far = side * angleDifference(d.heading_in, viewHeading(map, d.node, d.edge_out, recipient.fork_view_m));
  double out_near = 1e9, out_far = 1e9, in_near = 1e9, in_far = 1e9;
  int others = 0;
  for (const Branch& b : d.branches) {
    if (b.twin) continue;
    const bool noticed = !recipient.ignore_minor_branches || !isMinorCategory(b.category) ||
                         isMinorCategory(d.category_in);
    if (b.on_route || !noticed || side * b.angle < kSideTurnDeg * kRadPerDeg) continue;
    const double near = side * b.angle;
    const double far = side * angleDifference(d.heading_in, viewHeading(map, d.node, b.edge, recipient.fork_view_m));
    out_near = std::min(out_near, route_near - near), out_far = std::min(out_far, route_far - far);
    in_near = std::min(in_near, near - route_near), in_far = std::min(in_far, far - route_far);
    ++others;
  }
  const double margin = recipient.fork_margin_deg * kRadPerDeg;
  auto clear = [&](double near_gap, double far_gap) { return near_gap >= margin || (near_gap > 0.0 && far_gap >= margin); };
  if (others == 0) return 0;
  if (clear(out_near, out_far)) return 1;
  if (clear(in_near, in_far)) return -1;
  return 0;
}

// "The k-th way from the left / right" (PointAnalysis::ordinal): the ways ordered from left to right 15 m out and
// fork_view_m along them; the route's way must have the same place in both orders and be clear of each neighbour
// by margin_deg 15 m out, or on the same side of it and clear by that fork_view_m along (margin 0: on the same
// side of each neighbour in both views, for ways side by side).
int ordinalPlace(const WalkingMap& map, const DecisionPoint& d, const RecipientOptions& recipient, double margin_deg) {
  struct Way {
    double near, far;
    bool route;
  };
  std::vector<Way> ways;
  for (const Branch& b : d.branches) {
    if (b.twin) continue;
    ways.push_back({b.angle, angleDifference(d.heading_in, viewHeading(map, d.node, b.edge, recipient.fork_view_m)),
                    b.on_route});
  }
  const int n = static_cast<int>(ways.size());
  if (n < 2) return 0;
  std::vector<Way> by_far = ways;
  std::sort(ways.begin(), ways.end(), [](const Way& a, const Way& b) { return a.near > b.near; });
  std::sort(by_far.begin(), by_far.end(), [](const Way& a, const Way& b) { return a.far > b.far; });
  const int place = static_cast<int>(std::find_if(ways.begin(), ways.end(), [](const Way& w) { return w.route; }) - ways.begin());
  const int place_far = static_cast<int>(std::find_if(by_far.begin(), by_far.end(), [](const Way& w) { return w.route; }) - by_far.begin());
  if (place >= n || place != place_far) return 0;
  const double margin = margin_deg * kRadPerDeg;
  const Way& r = ways[place];
  for (const int k : {place - 1, place + 1}) {
    if (k < 0 || k >= n) continue;
    const double sign = k < place ? 1.0 : -1.0;  // the neighbour on the left lies at larger angles
    const double near_gap = sign * (ways[k].near - r.near), far_gap = sign * (ways[k].far - r.far);
    const bool clear = margin > 0.0 ? near_gap >= margin || (near_gap > 0.0 && far_gap >= margin)
                                    : near_gap > 0.0 && far_gap > 0.0;
    if (!clear) return 0;
  }
  const int from_left = place + 1, from_right = n - place;
  if (from_left <= from_right && from_left <= recipient.max_count) return from_left;
  if (from_right <= recipient.max_count) return -from_right;
  return 0;
}

// An intersection on the way: turn class, which instructions pick the route's branch alone, side streets, cross
// streets, the straight continuation, cardinal direction and complexity.
void analyseIntersection(const WalkingMap& map, const DecisionPoint& d, const RecipientOptions& recipient,
                         PointAnalysis& p) {
  p.turn = classifyTurn(d.turn_angle);
  const bool left = d.turn_angle > 0;
  bool class_clash = false, name_clash = false, category_clash = false;
  bool close_branch = false;
  std::vector<double> other_headings;
  for (const Branch& b : d.branches) {
    if (b.twin) continue;
    if (b.on_route) continue;
    other_headings.push_back(d.heading_in + b.angle);
    if (sameClass(classifyTurn(b.angle), p.turn)) {
      class_clash = true;
      if (b.street == d.street_out && d.street_out >= 0) name_clash = true;
      if (b.category == d.category_out) category_clash = true;
    }
    if (std::abs(angleDifference(d.turn_angle, b.angle)) < 40.0 * kRadPerDeg) close_branch = true;
    const TurnDirection bc = classifyTurn(b.angle);
    const bool noticed = !recipient.ignore_minor_branches || !isMinorCategory(b.category) ||
                         isMinorCategory(d.category_in);
    if (bc != TurnDirection::kStraight && noticed) (b.angle > 0 ? p.left_branches : p.right_branches) += 1;
    if (b.street >= 0 && b.street != d.street_in &&
        std::find(p.cross_streets.begin(), p.cross_streets.end(), b.street) == p.cross_streets.end()) {
      p.cross_streets.push_back(b.street);
    }
    if (std::find(p.cross_categories.begin(), p.cross_categories.end(), b.category) == p.cross_categories.end()) {
      p.cross_categories.push_back(b.category);
    }
  }
  if (d.street_out >= 0 && d.street_out != d.street_in &&
      std::find(p.cross_streets.begin(), p.cross_streets.end(), d.street_out) == p.cross_streets.end()) {
    p.cross_streets.push_back(d.street_out);
  }
  const bool straight_route = p.turn == TurnDirection::kStraight;
  const int straight = straightContinuation(map, d.node, d.edge_in, 15.0, recipient);
  p.continues = straight == d.edge_out || (straight >= 0 && twinWays(map, d.node, straight, d.edge_out));
  p.street_ends = straight < 0;
  const int path = p.continues ? straight : pathContinuation(map, d.node, d.edge_in, 15.0, recipient);
  p.path_continues = p.continues || (path >= 0 && (path == d.edge_out || twinWays(map, d.node, path, d.edge_out)));
  p.path_only = straight < 0 && path >= 0;
  p.perceived = perceivedJunction(map, d.node, d.edge_in, -1, recipient);
  if (straight >= 0) {
    const StreetWalk w = walkToIntersection(map, d.node, straight);
    if (map.degree(w.node) >= 3) {
      p.has_next_straight = true;
      p.next_straight = map.nodes()[w.node];
      p.next_straight_m = w.length_m;
    }
  }
  // A branch the stranger does not notice (a footway off a road) must be named to be taken.
  const bool out_noticed = !recipient.ignore_minor_branches || !isMinorCategory(d.category_out) ||
                           isMinorCategory(d.category_in);
  p.egocentric_ok = out_noticed && (straight_route ? p.continues : !class_clash);
  // A fork: "keep left / right" takes the outermost of the branches ahead on that side.
  if (!p.egocentric_ok && out_noticed && p.turn != TurnDirection::kLeft && p.turn != TurnDirection::kRight &&
      p.turn != TurnDirection::kSharpLeft && p.turn != TurnDirection::kSharpRight) {
    const int side = forkSide(map, d, recipient);
    if (side != 0) p.fork_turn = side > 0 ? TurnDirection::kSlightLeft : TurnDirection::kSlightRight;
  }
  if (!p.egocentric_ok && out_noticed && p.turn != TurnDirection::kStraight && p.fork_turn == TurnDirection::kStraight) {
    p.side_pick = sidePick(map, d, recipient);
  }
  if (!p.egocentric_ok && p.fork_turn == TurnDirection::kStraight && p.side_pick == 0) {
    p.ordinal = ordinalPlace(map, d, recipient, recipient.ordinal_margin_deg);
    if (p.ordinal == 0 && !p.egocentric_with_name) p.ordinal_close = ordinalPlace(map, d, recipient, 0.0);
  }
  p.egocentric_with_name = !p.egocentric_ok && d.street_out >= 0 && !name_clash;
  p.egocentric_with_category = !p.egocentric_ok && !category_clash;
  const int same_side = left ? p.left_branches : p.right_branches;
  p.route_alone_on_side = !straight_route && same_side == 0;
  p.cardinal = out_noticed ? unambiguousCardinal(d.heading_out, other_headings) : -1;
  p.complexity = std::clamp(1 + (d.degree >= 4 ? 1 : 0) + ((d.degree >= 5 || close_branch) ? 1 : 0) +
                                ((d.street_in != d.street_out || d.street_in < 0) ? 1 : 0),
                            1, 4);
}

// Landmarks visible from the route: closest route point, lateral distance and side, by along_m.
std::vector<RouteLandmark> landmarksAlong(const std::vector<Landmark>& landmarks, const Route& route) {
  std::vector<RouteLandmark> along;
  for (int l = 0; l < static_cast<int>(landmarks.size()); ++l) {
    const Landmark& lm = landmarks[l];
    double best = lm.visibility_m, best_along = 0.0;
    int side = 0;
    for (std::size_t k = 1; k < route.polyline.size(); ++k) {
      const Eigen::Vector2d a = route.polyline[k - 1], b = route.polyline[k];
      const Eigen::Vector2d ab = b - a;
      const double len2 = ab.squaredNorm();
      if (len2 <= 0.0) continue;
      const double t = std::clamp((lm.position - a).dot(ab) / len2, 0.0, 1.0);
      const Eigen::Vector2d q = a + t * ab;
      const double dist = (lm.position - q).norm();
      if (dist < best) {
        best = dist;
        best_along = route.polyline_along[k - 1] + t * std::sqrt(len2);
        const Eigen::Vector2d r = lm.position - a;
        side = ab.x() * r.y() - ab.y() * r.x() > 0 ? 1 : -1;
      }
    }
    if (side != 0) along.push_back({l, best_along, best, side});
  }
  std::sort(along.begin(), along.end(),
            [](const RouteLandmark& a, const RouteLandmark& b) { return a.along_m < b.along_m; });
  return along;
}

// "Head towards" targets stay only when in sight along the current street: within visible_target_m, with the
// route passing within line_of_sight_m of them before it next turns.
void keepTargetsInSight(const Route& route, RouteAnalysis& a, const RecipientOptions& r) {
  const int n = static_cast<int>(route.points.size());
  for (int k = 0; k + 1 < n; ++k) {
    int turn = k + 1;
    while (turn + 1 < n && a.points[turn].continues) ++turn;
    const double lo = route.points[k].along_m, hi = route.points[turn].along_m;
    auto& targets = a.points[k].heading_landmarks;
    std::erase_if(targets, [&](int l) {
      const RouteLandmark* pass = nullptr;
      for (const RouteLandmark& rl : a.along) {
        if (rl.landmark == l) pass = &rl;
      }
      return pass == nullptr || pass->lateral_m > r.line_of_sight_m || pass->along_m < lo || pass->along_m > hi ||
             pass->along_m - lo > r.visible_target_m;
    });
  }
}

}  // namespace

bool landmarkCues(const DecisionPoint& d, const Eigen::Vector2d& l, const RecipientOptions& r) {
  const Eigen::Vector2d v = l - d.position;
  if (v.norm() > r.landmark_cue_m) return false;
  const double h = d.node < 0 && d.along_m == 0.0 ? d.heading_out : d.heading_in;
  return v.dot(Eigen::Vector2d(std::cos(h), std::sin(h))) <= r.landmark_beyond_m;
}

RouteAnalysis analyseRoute(const WalkingMap& map, const Route& route, const InstructionMdpOptions& options) {
  RouteAnalysis out;
  const int n = static_cast<int>(route.points.size());
  out.points.resize(n);
  for (int k = 0; k < n; ++k) {
    const DecisionPoint& d = route.points[k];
    PointAnalysis& p = out.points[k];
    findLandmarks(map.landmarks(), d, options, p);
    if (k == 0) {
      // At the start only the opposite direction competes: the nearest of the eight directions is always clear.
      p.cardinal = static_cast<int>(std::lround(compassBearing(d.heading_out) / 45.0)) % 8;
    } else if (k < n - 1) {
      analyseIntersection(map, d, options.recipient, p);
    }
  }
  out.along = landmarksAlong(map.landmarks(), route);
  keepTargetsInSight(route, out, options.recipient);
  if (!route.edges.empty()) {
    const StreetEdge& e = map.edges()[route.edges.front()];
    out.start_dead_end = map.degree(e.from) == 1 || map.degree(e.to) == 1;
  }
  return out;
}

}  // namespace hnav::directions
