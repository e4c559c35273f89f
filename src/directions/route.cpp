#include "hnav/directions/route.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "hnav/core/error.hpp"
#include "hnav/core/geometry.hpp"

namespace hnav::directions {
namespace {

// The part of edge e between distances a and b from its `from` node (a > b walks it backwards).
std::vector<Eigen::Vector2d> subPolyline(const StreetEdge& e, double a, double b) {
  const bool reverse = a > b;
  const double lo = std::min(a, b), hi = std::max(a, b);
  std::vector<Eigen::Vector2d> out;
  double walked = 0.0;
  for (std::size_t k = 1; k < e.polyline.size(); ++k) {
    const Eigen::Vector2d& p = e.polyline[k - 1];
    const Eigen::Vector2d& q = e.polyline[k];
    const double len = (q - p).norm();
    const double s0 = walked, s1 = walked + len;
    walked = s1;
    if (s1 < lo || s0 > hi || len <= 0.0) continue;
    const Eigen::Vector2d first = p + (q - p) * std::clamp((lo - s0) / len, 0.0, 1.0);
    const Eigen::Vector2d last = p + (q - p) * std::clamp((hi - s0) / len, 0.0, 1.0);
    if (out.empty() || (out.back() - first).norm() > 1e-9) out.push_back(first);
    if ((out.back() - last).norm() > 1e-9) out.push_back(last);
  }
  if (out.empty()) out.push_back(e.polyline.front());
  if (reverse) std::reverse(out.begin(), out.end());
  return out;
}

void append(std::vector<Eigen::Vector2d>& line, const std::vector<Eigen::Vector2d>& piece) {
  for (const Eigen::Vector2d& p : piece) {
    if (line.empty() || (line.back() - p).norm() > 1e-9) line.push_back(p);
  }
}

// Heading of the polyline from arclength s looking `ahead` metres forward (negative: backward).
double polylineHeading(const Route& r, double s, double ahead) {
  const Eigen::Vector2d a = r.pointAt(s), b = r.pointAt(s + ahead);
  const Eigen::Vector2d d = ahead >= 0 ? Eigen::Vector2d(b - a) : Eigen::Vector2d(a - b);
  return std::atan2(d.y(), d.x());
}

// The shortest edge joining u and v (parallel edges exist).
int edgeBetween(const WalkingMap& map, int u, int v) {
  int best = -1;
  for (const int e : map.incident(u)) {
    const StreetEdge& edge = map.edges()[e];
    if ((edge.from == u && edge.to == v) || (edge.from == v && edge.to == u)) {
      if (best < 0 || edge.length_m < map.edges()[best].length_m) best = e;
    }
  }
  return best;
}

// Distance along the route from the start to its first graph node.
double alongOfFirstNode(const Route& r, const WalkingMap& map) {
  const Eigen::Vector2d& n = map.nodes()[r.nodes.front()];
  for (std::size_t k = 0; k < r.polyline.size(); ++k) {
    if ((r.polyline[k] - n).norm() < 1e-6) return r.polyline_along[k];
  }
  return (n - r.start).norm();
}

}  // namespace

bool RouteOptions::isValid(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why != nullptr) *why = m;
    return false;
  };
  if (!(max_snap_m > 0.0) || !std::isfinite(max_snap_m)) return fail("max_snap_m must be a positive number of metres");
  if (!(short_way_m >= 0.0 && short_way_m <= 100.0)) return fail("short_way_m must be in [0, 100]");
  if (!(sidewalk_offset_m >= 0.0 && sidewalk_offset_m <= kBesideMaxM)) {
    return fail("sidewalk_offset_m must be in [0, 20]");
  }
  if (!(heading_lookahead_m > 0.0) || !std::isfinite(heading_lookahead_m)) {
    return fail("heading_lookahead_m must be positive");
  }
  return true;
}

EdgeSnap snapOntoEdge(const WalkingMap& map, int edge, const Eigen::Vector2d& query) {
  EdgeSnap best;
  best.distance_m = std::numeric_limits<double>::infinity();
  const auto& poly = map.edges()[edge].polyline;
  double walked = 0.0;
  for (std::size_t k = 1; k < poly.size(); ++k) {
    const Eigen::Vector2d d = poly[k] - poly[k - 1];
    const double len2 = d.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((query - poly[k - 1]).dot(d) / len2, 0.0, 1.0) : 0.0;
    const Eigen::Vector2d p = poly[k - 1] + t * d;
    const double dist = (p - query).norm();
    if (dist < best.distance_m) best = {edge, p, walked + t * std::sqrt(len2), dist};
    walked += std::sqrt(len2);
  }
  return best;
}

EdgeSnap snapToEdge(const WalkingMap& map, const Eigen::Vector2d& query, double skip_loops_m) {
  EdgeSnap best;
  best.distance_m = std::numeric_limits<double>::infinity();
  for (int e = 0; e < static_cast<int>(map.edges().size()); ++e) {
    const EdgeSnap here = snapOntoEdge(map, e, query);
    if (here.edge < 0 || !(here.distance_m < best.distance_m)) continue;
    const StreetEdge& se = map.edges()[e];
    if (skip_loops_m > 0.0 && (shortLoop(map, se.from, e, skip_loops_m) || shortLoop(map, se.to, e, skip_loops_m))) {
      continue;
    }
    best = here;
  }
  return best;
}

namespace {

// Whether a stranger arriving on `arrival_edge` notices branch `b` at all: minor branches (footways, driveways)
// off a bigger street are not noticed; a sidewalk is of the street it runs beside.
bool noticed(const WalkingMap& map, int arrival_edge, int b, const RecipientOptions& r) {
  return !r.ignore_minor_branches || !isMinorCategory(perceivedCategory(map, b, r.sidewalk_offset_m)) ||
         isMinorCategory(perceivedCategory(map, arrival_edge, r.sidewalk_offset_m));
}

// The ways at `node` other than the arrival (a loop edge appears twice; the arrival is skipped once), one of each
// group of twin ways (twinWays), none that is the arrival's twin, no short loop back to `node` (shortLoop).
std::vector<int> otherBranches(const WalkingMap& map, int node, int arrival_edge, double short_way_m) {
  std::vector<int> out;
  bool skipped = false;
  for (const int e : map.incident(node)) {
    if (e == arrival_edge && !skipped) {
      skipped = true;
      continue;
    }
    const bool twin = (e != arrival_edge && twinWays(map, node, e, arrival_edge)) ||
                      std::any_of(out.begin(), out.end(), [&](int o) { return twinWays(map, node, e, o); });
    if (!twin && !shortLoop(map, node, e, short_way_m)) out.push_back(e);
  }
  return out;
}

}  // namespace

bool shortLoop(const WalkingMap& map, int node, int edge, double max_m) {
  const StreetWalk w = walkToIntersection(map, node, edge);
  return w.node == node && w.length_m <= max_m;
}

bool twinWays(const WalkingMap& map, int node, int a, int b) {
  if (a == b) return false;
  const StreetWalk wa = walkToIntersection(map, node, a), wb = walkToIntersection(map, node, b);
  if (wa.node != wb.node || wa.node == node || map.edges()[a].category != map.edges()[b].category) return false;
  constexpr double kTwin = 10.0 * kPi / 180.0;
  const auto close = [&](int ea, int va, int eb, int vb) {
    return std::abs(angleDifference(edgeHeadingFrom(map, ea, va, 15.0), edgeHeadingFrom(map, eb, vb, 15.0))) < kTwin;
  };
  return close(a, node, b, node) && close(wa.arrival_edge, wa.node, wb.arrival_edge, wb.node);
}

namespace {

// The branches a stranger arriving on `arrival_edge` notices at `node` (all of them where it notices none), each
// with its bend from straight ahead (absolute, radians), and the least and second-least bend.
struct BendRanking {
  std::vector<int> ways;
  std::vector<double> bend;
  int best = -1;
  double best_abs = 1e9, second_abs = 1e9;
};

BendRanking rankBends(const WalkingMap& map, int node, int arrival_edge, double lookahead_m, const RecipientOptions& r) {
  BendRanking out;
  for (const int e : otherBranches(map, node, arrival_edge, r.short_way_m)) {
    if (noticed(map, arrival_edge, e, r)) out.ways.push_back(e);
  }
  if (out.ways.empty()) out.ways = otherBranches(map, node, arrival_edge, r.short_way_m);
  const double heading_in = normalizeAngle(wayHeadingFrom(map, arrival_edge, node, lookahead_m, r.short_way_m) + kPi);
  for (const int e : out.ways) {
    const double a = std::abs(angleDifference(heading_in, wayHeadingFrom(map, e, node, lookahead_m, r.short_way_m)));
    out.bend.push_back(a);
    if (a < out.best_abs) {
      out.second_abs = out.best_abs;
      out.best_abs = a, out.best = e;
    } else {
      out.second_abs = std::min(out.second_abs, a);
    }
  }
  return out;
}

constexpr double kRadiansPerDegree = kPi / 180.0;

}  // namespace

int straightContinuation(const WalkingMap& map, int node, int arrival_edge, double lookahead_m,
                         const RecipientOptions& recipient) {
  const BendRanking r = rankBends(map, node, arrival_edge, lookahead_m, recipient);
  const double offset = recipient.sidewalk_offset_m;
  const int street = perceivedStreet(map, arrival_edge, offset);
  int same_name = -1, same_name_count = 0;
  double same_name_abs = 1e9;
  for (std::size_t k = 0; k < r.ways.size(); ++k) {
    if (street >= 0 && perceivedStreet(map, r.ways[k], offset) == street) {
      ++same_name_count, same_name = r.ways[k], same_name_abs = r.bend[k];
    }
  }
  if (same_name_count == 1 && same_name_abs < recipient.same_name_max_bend_deg * kRadiansPerDegree) return same_name;
  if (r.best >= 0 && r.best_abs < recipient.straight_max_bend_deg * kRadiansPerDegree &&
      r.second_abs >= r.best_abs + recipient.straight_margin_deg * kRadiansPerDegree) {
    return r.best;
  }
  // Two ways almost equally straight: the one of the same kind (the footpath, not the driveway beside it).
  int same_kind = -1, same_kind_count = 0;
  for (std::size_t k = 0; k < r.ways.size(); ++k) {
    if (r.bend[k] < recipient.straight_max_bend_deg * kRadiansPerDegree &&
        perceivedCategory(map, r.ways[k], offset) == perceivedCategory(map, arrival_edge, offset)) {
      ++same_kind_count, same_kind = r.ways[k];
    }
  }
  return same_kind_count == 1 ? same_kind : -1;
}

int pathContinuation(const WalkingMap& map, int node, int arrival_edge, double lookahead_m,
                     const RecipientOptions& recipient) {
  if (!recipient.follow_path) return -1;
  const int straight = straightContinuation(map, node, arrival_edge, lookahead_m, recipient);
  const double offset = recipient.sidewalk_offset_m;
  if (straight >= 0 || perceivedCategory(map, arrival_edge, offset) != StreetCategory::kFootway) return straight;
  const BendRanking r = rankBends(map, node, arrival_edge, lookahead_m, recipient);
  const bool clear = r.best >= 0 && perceivedCategory(map, r.best, offset) == StreetCategory::kFootway &&
                     r.best_abs < recipient.path_max_bend_deg * kRadiansPerDegree &&
                     r.second_abs >= r.best_abs + recipient.path_margin_deg * kRadiansPerDegree;
  return clear ? r.best : -1;
}

bool perceivedJunction(const WalkingMap& map, int node, int arrival_edge, int taken_edge,
                       const RecipientOptions& recipient) {
  if (recipient.crossings_not_junctions && crossingAcross(map, arrival_edge, recipient.sidewalk_offset_m)) {
    const int across = straightContinuation(map, node, arrival_edge, 15.0, recipient);
    if (across >= 0 && crossingAcross(map, across, recipient.sidewalk_offset_m) &&
        (taken_edge < 0 || taken_edge == across)) {
      return false;  // the middle of a street crossed on foot: no junction to a pedestrian
    }
  }
  int seen = 0;
  for (const int e : otherBranches(map, node, arrival_edge, recipient.short_way_m)) {
    if (noticed(map, arrival_edge, e, recipient)) {
      ++seen;
    } else if (e == taken_edge) {
      return true;  // the route takes a minor branch here: the instruction makes it a junction
    }
  }
  return seen >= 2;
}

int nearestStreetNode(const WalkingMap& map, int street, const Eigen::Vector2d& p, double margin_m,
                      double sidewalk_offset_m) {
  int best = -1;
  double d1 = std::numeric_limits<double>::infinity(), d2 = d1;  // nearest and second-nearest distinct node
  for (int k = 0; k < static_cast<int>(map.edges().size()); ++k) {
    const StreetEdge& e = map.edges()[k];
    if (perceivedStreet(map, k, sidewalk_offset_m) != street) continue;
    for (const int u : {e.from, e.to}) {
      const double d = (map.nodes()[u] - p).norm();
      if (u == best) continue;
      if (d < d1) {
        d2 = d1, d1 = d, best = u;
      } else if (d < d2) {
        d2 = d;
      }
    }
  }
  return best >= 0 && d2 >= d1 + margin_m ? best : -1;
}

StreetWalk walkToIntersection(const WalkingMap& map, int node, int edge, int goal_edge) {
  StreetWalk w;
  int v = node, e = edge;
  for (std::size_t guard = 0; guard <= map.edges().size(); ++guard) {
    if (e == goal_edge) {
      w.node = v, w.arrival_edge = e, w.reached_goal_edge = true;
      return w;
    }
    const StreetEdge& se = map.edges()[e];
    const int next = se.from == v ? se.to : se.from;
    w.length_m += se.length_m;
    if (map.degree(next) != 2) {
      w.node = next, w.arrival_edge = e;
      return w;
    }
    const auto& inc = map.incident(next);
    e = inc[0] == e ? inc[1] : inc[0];
    v = next;
  }
  w.node = v, w.arrival_edge = e;  // a loop of degree-2 nodes: stop where it closes
  return w;
}

Eigen::Vector2d Route::pointAt(double along_m) const {
  if (polyline.empty()) return {0.0, 0.0};
  if (along_m <= 0.0) return polyline.front();
  const auto it = std::lower_bound(polyline_along.begin(), polyline_along.end(), along_m);
  if (it == polyline_along.end()) return polyline.back();
  const std::size_t k = static_cast<std::size_t>(it - polyline_along.begin());
  if (k == 0) return polyline.front();
  const double len = polyline_along[k] - polyline_along[k - 1];
  const double t = len > 0.0 ? (along_m - polyline_along[k - 1]) / len : 0.0;
  return polyline[k - 1] + t * (polyline[k] - polyline[k - 1]);
}

Route planRoute(const WalkingMap& map, GeoPoint from, GeoPoint to, const RouteOptions& options) {
  for (const auto& [p, name] : {std::pair{from, "--from"}, std::pair{to, "--to"}}) {
    if (!std::isfinite(p.lat) || !std::isfinite(p.lon) || std::abs(p.lat) > 90.0 || std::abs(p.lon) > 180.0) {
      throw InputError(name, "coordinates must be finite, latitude in [-90, 90], longitude in [-180, 180]");
    }
  }
  Route r = planRoute(map, map.projection().toLocal(from), map.projection().toLocal(to), options);
  r.from = from;
  r.to = to;
  return r;
}

namespace {

// Throws InputError(name, …) when no street lies within max_snap_m of the point.
void requireNearStreet(const EdgeSnap& snap, const char* name, const RouteOptions& options) {
  if (snap.edge < 0 || snap.distance_m > options.max_snap_m) {
    throw InputError(name, "no walkable street within " + std::to_string(static_cast<int>(options.max_snap_m)) +
                               " m (nearest is " +
                               (snap.edge < 0 ? std::string("none") : std::to_string(static_cast<int>(snap.distance_m)) + " m") +
                               " away)");
  }
}

// The street nodes of the shortest walk from snap point s to snap point g (either may lie mid-edge).
std::vector<int> shortestNodes(const WalkingMap& map, const EdgeSnap& s, const EdgeSnap& g) {
  const StreetEdge& se = map.edges()[s.edge];
  const StreetEdge& ge = map.edges()[g.edge];
  Graph graph = map.graph();
  const int S = graph.addNode(), G = graph.addNode();
  graph.addUndirectedEdge(S, se.from, std::max(s.along_m, 1e-9));
  graph.addUndirectedEdge(S, se.to, std::max(se.length_m - s.along_m, 1e-9));
  graph.addUndirectedEdge(G, ge.from, std::max(g.along_m, 1e-9));
  graph.addUndirectedEdge(G, ge.to, std::max(ge.length_m - g.along_m, 1e-9));
  if (s.edge == g.edge) graph.addUndirectedEdge(S, G, std::max(std::abs(s.along_m - g.along_m), 1e-9));
  const ShortestPaths sp = dijkstra(graph, S);
  if (!sp.reachable(G)) throw InputError("route", "no walking path connects the start and the goal");
  const std::vector<int> path = sp.pathTo(G);  // S, nodes…, G
  return {path.begin() + 1, path.end() - 1};
}

// Fills the route's edges, polyline and arclengths from its snaps and nodes.
void traceRoute(const WalkingMap& map, const EdgeSnap& s, const EdgeSnap& g, Route& r) {
  const StreetEdge& se = map.edges()[s.edge];
  const StreetEdge& ge = map.edges()[g.edge];
  if (r.nodes.empty()) {
    r.edges = {s.edge};
    append(r.polyline, subPolyline(se, s.along_m, g.along_m));
  } else {
    const int first = r.nodes.front(), last = r.nodes.back();
    r.edges.push_back(s.edge);
    append(r.polyline, subPolyline(se, s.along_m, first == se.from ? 0.0 : se.length_m));
    for (std::size_t k = 1; k < r.nodes.size(); ++k) {
      const int e = edgeBetween(map, r.nodes[k - 1], r.nodes[k]);
      const StreetEdge& edge = map.edges()[e];
      r.edges.push_back(e);
      append(r.polyline, edge.from == r.nodes[k - 1] ? edge.polyline
                                                     : std::vector<Eigen::Vector2d>(edge.polyline.rbegin(),
                                                                                    edge.polyline.rend()));
    }
    r.edges.push_back(g.edge);
    append(r.polyline, subPolyline(ge, last == ge.from ? 0.0 : ge.length_m, g.along_m));
  }
  if (r.polyline.size() == 1) r.polyline.push_back(r.polyline.front());
  r.polyline_along.assign(r.polyline.size(), 0.0);
  for (std::size_t k = 1; k < r.polyline.size(); ++k) {
    r.polyline_along[k] = r.polyline_along[k - 1] + (r.polyline[k] - r.polyline[k - 1]).norm();
  }
  r.length_m = r.polyline_along.back();
}

// The start or goal: on edge `edge` heading `heading`, a degree-2 point without branches.
DecisionPoint endPoint(const WalkingMap& map, const Eigen::Vector2d& position, double along_m, double heading,
                       int edge, double sidewalk_m) {
  DecisionPoint d;
  d.position = position;
  d.along_m = along_m;
  d.heading_in = d.heading_out = heading;
  d.street_in = d.street_out = perceivedStreet(map, edge, sidewalk_m);
  d.edge_in = d.edge_out = edge;
  d.category_in = d.category_out = perceivedCategory(map, edge, sidewalk_m);
  d.degree = 2;
  return d;
}

// The decision point at intersection v, reached by edge `in` and left by edge `out`, with every other branch.
DecisionPoint intersectionPoint(const WalkingMap& map, int v, int in, int out, double along_m, double look,
                                double short_way_m, double sidewalk_m) {
  DecisionPoint d;
  d.position = map.nodes()[v];
  d.node = v;
  d.along_m = along_m;
  d.heading_in = normalizeAngle(wayHeadingFrom(map, in, v, look, short_way_m) + kPi);
  d.heading_out = wayHeadingFrom(map, out, v, look, short_way_m);
  d.turn_angle = angleDifference(d.heading_in, d.heading_out);
  d.edge_in = in;
  d.edge_out = out;
  d.street_in = perceivedStreet(map, in, sidewalk_m);
  d.street_out = perceivedStreet(map, out, sidewalk_m);
  d.category_in = perceivedCategory(map, in, sidewalk_m);
  d.category_out = perceivedCategory(map, out, sidewalk_m);
  d.degree = map.degree(v);
  bool skipped_in = false;
  for (const int e : map.incident(v)) {
    if (e == in && !skipped_in) {
      skipped_in = true;
      continue;
    }
    Branch b;
    b.edge = e;
    b.angle = angleDifference(d.heading_in, wayHeadingFrom(map, e, v, look, short_way_m));
    b.street = perceivedStreet(map, e, sidewalk_m);
    b.category = perceivedCategory(map, e, sidewalk_m);
    b.on_route = e == out;
    b.twin = !b.on_route && (twinWays(map, v, e, in) || twinWays(map, v, e, out) || shortLoop(map, v, e, short_way_m) ||
                             std::any_of(d.branches.begin(), d.branches.end(), [&](const Branch& o) {
                               return !o.twin && twinWays(map, v, e, o.edge);
                             }));
    d.branches.push_back(b);
  }
  return d;
}

}  // namespace

Route planRoute(const WalkingMap& map, const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                const RouteOptions& options) {
  std::string why;
  if (!options.isValid(&why)) throw InputError("route options", why);
  if (!from.allFinite() || !to.allFinite()) throw InputError("route", "start and goal must be finite");
  const EdgeSnap s = snapToEdge(map, from, options.short_way_m), g = snapToEdge(map, to, options.short_way_m);
  requireNearStreet(s, "--from", options);
  requireNearStreet(g, "--to", options);
  Route r;
  r.nodes = shortestNodes(map, s, g);
  r.start = s.point;
  r.goal = g.point;
  r.start_snap_m = s.distance_m;
  r.goal_snap_m = g.distance_m;
  traceRoute(map, s, g, r);

  // Decision points: start, intersections of ≥ 3 streets, goal.
  const double look = options.heading_lookahead_m;
  // The start heading is that of the start edge itself: looking past a junction just ahead would take in the
  // street turned into there.
  const double first_node_m = r.nodes.empty() ? look : std::max(1.0, std::min(look, alongOfFirstNode(r, map)));
  r.points.push_back(
      endPoint(map, r.start, 0.0, polylineHeading(r, 0.0, first_node_m), s.edge, options.sidewalk_offset_m));
  std::size_t cursor = 0;  // nodes are polyline points, in order
  for (std::size_t k = 0; k < r.nodes.size(); ++k) {
    const int v = r.nodes[k];
    while (cursor + 1 < r.polyline.size() && (r.polyline[cursor] - map.nodes()[v]).norm() > 1e-6) ++cursor;
    if (map.degree(v) < 3) continue;
    r.points.push_back(intersectionPoint(map, v, r.edges[k], r.edges[k + 1], r.polyline_along[cursor], look,
                                           options.short_way_m, options.sidewalk_offset_m));
  }
  r.points.push_back(endPoint(map, r.goal, r.length_m, polylineHeading(r, r.length_m, -look), g.edge,
                              options.sidewalk_offset_m));
  return r;
}

nlohmann::json Route::toGeoJson(const WalkingMap& map, const std::vector<int>& landmarks) const {
  auto lonlat = [&](const Eigen::Vector2d& p) {
    const GeoPoint g = map.projection().toGeo(p);
    return nlohmann::json::array({g.lon, g.lat});
  };
  nlohmann::json line = nlohmann::json::array();
  for (const Eigen::Vector2d& p : polyline) line.push_back(lonlat(p));
  nlohmann::json features = nlohmann::json::array();
  features.push_back({{"type", "Feature"},
                      {"geometry", {{"type", "LineString"}, {"coordinates", line}}},
                      {"properties", {{"kind", "route"}, {"length_m", length_m}}}});
  for (std::size_t i = 0; i < points.size(); ++i) {
    const char* kind = i == 0 ? "start" : i + 1 == points.size() ? "goal" : "decision_point";
    nlohmann::json props = {{"kind", kind}, {"index", i}, {"along_m", points[i].along_m}};
    if (points[i].node >= 0) props["turn_deg"] = points[i].turn_angle * 180.0 / kPi;
    if (points[i].street_in >= 0) props["street_in"] = map.streets()[points[i].street_in].name;
    if (points[i].street_out >= 0) props["street_out"] = map.streets()[points[i].street_out].name;
    props["category_out"] = streetCategoryName(points[i].category_out);
    props["degree"] = points[i].degree;
    features.push_back({{"type", "Feature"},
                        {"geometry", {{"type", "Point"}, {"coordinates", lonlat(points[i].position)}}},
                        {"properties", props}});
  }
  for (const int l : landmarks) {
    const Landmark& lm = map.landmarks()[l];
    features.push_back({{"type", "Feature"},
                        {"geometry", {{"type", "Point"}, {"coordinates", lonlat(lm.position)}}},
                        {"properties", {{"kind", "landmark"}, {"name", lm.name}, {"category", lm.category},
                                        {"saliency", lm.saliency}}}});
  }
  return {{"type", "FeatureCollection"}, {"features", features}};
}

}  // namespace hnav::directions
