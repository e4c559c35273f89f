#include "hnav/directions/walking_map.hpp"

#include "directions/sidewalk_link.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <unordered_map>

#include "hnav/core/error.hpp"
#include "hnav/core/geometry.hpp"

namespace hnav::directions {

std::string_view streetCategoryName(StreetCategory category) {
  static constexpr std::string_view kNames[] = {"footway",  "living_street", "service",  "residential",
                                                "tertiary", "secondary",     "primary"};
  return kNames[static_cast<int>(category)];
}

std::string_view streetCategoryPhrase(StreetCategory category) {
  // Words a stranger uses, not OSM's ("the residential street", "the service road" read as jargon); one word each,
  // so that no two categories read alike.
  static constexpr std::string_view kPhrases[] = {"footpath",     "living street", "lane",      "side street",
                                                  "through road", "main road",     "major road"};
  return kPhrases[static_cast<int>(category)];
}

GeoPoint parseGeoPoint(std::string_view text, const std::string& source) {
  const std::size_t comma = text.find(',');
  if (comma == std::string_view::npos) throw InputError(source, "expected LAT,LON in degrees, got '" + std::string(text) + "'");
  auto number = [&](std::string_view part, const char* what) {
    while (!part.empty() && part.front() == ' ') part.remove_prefix(1);
    while (!part.empty() && part.back() == ' ') part.remove_suffix(1);
    double value = 0.0;
    const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), value);
    if (ec != std::errc{} || end != part.data() + part.size() || part.empty()) {
      throw InputError(source, std::string("malformed ") + what + " '" + std::string(part) + "'");
    }
    if (!std::isfinite(value)) throw InputError(source, std::string(what) + " is not a finite number");
    return value;
  };
  const GeoPoint p{number(text.substr(0, comma), "latitude"), number(text.substr(comma + 1), "longitude")};
  if (p.lat < -90.0 || p.lat > 90.0) throw InputError(source, "latitude outside [-90, 90]");
  if (p.lon < -180.0 || p.lon > 180.0) throw InputError(source, "longitude outside [-180, 180]");
  return p;
}

LocalProjection::LocalProjection(GeoPoint origin) : origin_(origin) {
  const double phi = origin.lat * kPi / 180.0;
  // Series for the WGS84 ellipsoid's metres per degree at latitude phi.
  metres_per_deg_lat_ = 111'132.954 - 559.822 * std::cos(2 * phi) + 1.175 * std::cos(4 * phi);
  metres_per_deg_lon_ = 111'412.84 * std::cos(phi) - 93.5 * std::cos(3 * phi);
}

Eigen::Vector2d LocalProjection::toLocal(GeoPoint p) const {
  return {(p.lon - origin_.lon) * metres_per_deg_lon_, (p.lat - origin_.lat) * metres_per_deg_lat_};
}

GeoPoint LocalProjection::toGeo(const Eigen::Vector2d& local) const {
  return {origin_.lat + local.y() / metres_per_deg_lat_, origin_.lon + local.x() / metres_per_deg_lon_};
}

nlohmann::json MapLoadSummary::toJson() const {
  return {{"osm_nodes", osm_nodes},   {"osm_ways", osm_ways},       {"walkable_ways", walkable_ways},
          {"missing_node_refs", missing_node_refs}, {"graph_nodes", graph_nodes}, {"graph_edges", graph_edges},
          {"landmarks", landmarks},   {"seconds", seconds}, {"cpu_seconds", cpu_seconds}};
}

WalkingMap WalkingMap::fromParts(std::vector<Eigen::Vector2d> nodes, std::vector<StreetEdge> edges,
                                 std::vector<Street> streets, std::vector<Landmark> landmarks,
                                 LocalProjection projection) {
  WalkingMap map;
  map.nodes_ = std::move(nodes);
  map.edges_ = std::move(edges);
  map.streets_ = std::move(streets);
  map.landmarks_ = std::move(landmarks);
  map.projection_ = projection;
  const int n = static_cast<int>(map.nodes_.size());
  for (StreetEdge& e : map.edges_) {
    if (e.from < 0 || e.from >= n || e.to < 0 || e.to >= n) throw InputError("walking map", "edge with unknown node");
    if (e.street >= static_cast<int>(map.streets_.size())) throw InputError("walking map", "edge with unknown street");
    if (e.polyline.size() < 2) e.polyline = {map.nodes_[e.from], map.nodes_[e.to]};
    if (e.length_m <= 0.0) {
      for (std::size_t k = 1; k < e.polyline.size(); ++k) e.length_m += (e.polyline[k] - e.polyline[k - 1]).norm();
    }
  }
  map.finish();
  return map;
}

void WalkingMap::finish() {
  linkFootwaysBesideStreets(edges_);
  const int n = static_cast<int>(nodes_.size());
  incident_.assign(n, {});
  graph_ = Graph(n);
  for (Street& s : streets_) s.length_m = 0.0;
  for (int e = 0; e < static_cast<int>(edges_.size()); ++e) {
    const StreetEdge& edge = edges_[e];
    incident_[edge.from].push_back(e);
    incident_[edge.to].push_back(e);
    graph_.addUndirectedEdge(edge.from, edge.to, std::max(edge.length_m, 1e-6));
    if (edge.street >= 0) {
      Street& s = streets_[edge.street];
      s.length_m += edge.length_m;
      s.category = std::max(s.category, edge.category);
    }
  }
  for (Street& s : streets_) {
    s.saliency = 0.5 * std::min(1.0, s.length_m / 2000.0) + 0.5 * static_cast<int>(s.category) / 6.0;
  }
  for (Landmark& l : landmarks_) l.visibility_m = 40.0 + 160.0 * l.saliency;
  summary_.graph_nodes = n;
  summary_.graph_edges = static_cast<int>(edges_.size());
  summary_.landmarks = static_cast<int>(landmarks_.size());
}

std::string_view WalkingMap::streetName(int e) const {
  const int s = edges_[e].street;
  return s < 0 ? std::string_view{} : std::string_view(streets_[s].name);
}

double edgeHeadingFrom(const WalkingMap& map, int e, int v, double lookahead_m) {
  const StreetEdge& edge = map.edges()[e];
  if (edge.from != v && edge.to != v) throw std::logic_error("edgeHeadingFrom: node is not an end of the edge");
  const auto& poly = edge.polyline;
  const bool forward = edge.from == v;
  const Eigen::Vector2d origin = forward ? poly.front() : poly.back();
  Eigen::Vector2d target = forward ? poly.back() : poly.front();
  double walked = 0.0;
  for (std::size_t k = 1; k < poly.size(); ++k) {
    const Eigen::Vector2d& a = forward ? poly[k - 1] : poly[poly.size() - k];
    const Eigen::Vector2d& b = forward ? poly[k] : poly[poly.size() - 1 - k];
    const double len = (b - a).norm();
    if (walked + len >= lookahead_m && len > 0.0) {
      target = a + (b - a) * ((lookahead_m - walked) / len);  // the point exactly lookahead_m along the street
      break;
    }
    walked += len;
  }
  const Eigen::Vector2d d = target - origin;
  return std::atan2(d.y(), d.x());
}

double wayHeadingFrom(const WalkingMap& map, int e, int v, double lookahead_m, double short_way_m) {
  const StreetEdge& start = map.edges()[e];
  if (start.from != v && start.to != v) throw std::logic_error("wayHeadingFrom: node is not an end of the edge");
  const double along_edge = edgeHeadingFrom(map, e, v, lookahead_m);
  double walked = 0.0;
  int node = v, edge = e;
  for (std::size_t guard = 0; guard <= map.edges().size(); ++guard) {
    const StreetEdge& se = map.edges()[edge];
    walked += se.length_m;
    const int w = se.from == node ? se.to : se.from;
    if (walked > short_way_m) break;
    if (map.degree(w) != 2) {
      const Eigen::Vector2d p = map.nodes()[w] - map.nodes()[v];
      if (p.norm() == 0.0) break;
      const double towards = std::atan2(p.y(), p.x());
      return std::abs(angleDifference(along_edge, towards)) > kPi / 2.0 ? towards : along_edge;
    }
    edge = map.incident(w)[0] == edge ? map.incident(w)[1] : map.incident(w)[0];
    node = w;
  }
  return along_edge;
}

double landmarkSaliency(bool famous, double prominence, double rarity, int same_name_nearby) {
  const double s = 0.35 * (famous ? 1.0 : 0.0) + 0.25 * std::clamp(prominence, 0.0, 1.0) +
                   0.2 * std::clamp(rarity, 0.0, 1.0) + 0.2 / std::max(1, same_name_nearby);
  return std::clamp(s, 0.0, 1.0);
}

// 1 for categories people navigate by (monuments, attractions, churches …), 0.5 for other tourism and leisure.
double landmarkProminence(const std::string& category) {
  static const char* const kProminent[] = {
      "tourism=attraction", "tourism=museum",     "tourism=artwork",       "tourism=viewpoint",
      "tourism=gallery",    "tourism=zoo",        "tourism=aquarium",      "tourism=theme_park",
      "amenity=place_of_worship", "amenity=townhall", "amenity=theatre",   "amenity=university",
      "amenity=hospital",   "amenity=fountain",   "amenity=library",       "amenity=casino",
      "amenity=arts_centre", "building=church",   "building=cathedral",    "building=chapel",
      "building=palace",    "building=castle",    "building=train_station", "leisure=stadium"};
  if (category.rfind("historic=", 0) == 0) return 1.0;
  for (const char* p : kProminent) {
    if (category == p) return 1.0;
  }
  if (category.rfind("tourism=", 0) == 0 || category.rfind("leisure=", 0) == 0 ||
      category.rfind("religion=", 0) == 0) {
    return 0.5;
  }
  return 0.0;
}

}  // namespace hnav::directions
