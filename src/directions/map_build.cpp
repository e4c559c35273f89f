#include "directions/map_build.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

#include "hnav/core/error.hpp"

namespace hnav::directions {
namespace {

bool valid(const GeoPoint& p) { return std::isfinite(p.lat) && std::isfinite(p.lon); }

}  // namespace

void MapBuilder::addWay(std::vector<std::int64_t> ids, std::vector<GeoPoint> points, std::string name,
                        StreetCategory category, std::int64_t way_id, FootwayKind footway) {
  ways_.push_back({std::move(ids), std::move(points), std::move(name), category, way_id, footway});
}

void MapBuilder::addLandmark(LandmarkInput landmark) { landmarks_.push_back(std::move(landmark)); }

LocalProjection MapBuilder::projection(const std::string& source) const {
  double lat_min = std::numeric_limits<double>::infinity(), lat_max = -lat_min, lon_min = lat_min, lon_max = -lat_min;
  for (const Way& w : ways_) {
    for (const GeoPoint& p : w.points) {
      if (!valid(p)) continue;
      lat_min = std::min(lat_min, p.lat), lat_max = std::max(lat_max, p.lat);
      lon_min = std::min(lon_min, p.lon), lon_max = std::max(lon_max, p.lon);
    }
  }
  if (!std::isfinite(lat_min)) throw InputError(source, "no walkable street has nodes in the extract");
  return LocalProjection(GeoPoint{(lat_min + lat_max) / 2, (lon_min + lon_max) / 2});
}

MapBuilder::Network MapBuilder::network(const LocalProjection& projection) const {
  std::vector<Run> runs;
  std::unordered_map<std::int64_t, int> uses;
  for (const Way& w : ways_) {
    std::size_t i = 0;
    while (i < w.ids.size()) {
      while (i < w.ids.size() && !valid(w.points[i])) ++i;
      std::size_t j = i;
      while (j < w.ids.size() && valid(w.points[j])) ++j;
      if (j - i >= 2) {
        runs.push_back({&w, i, j});
        for (std::size_t k = i; k < j; ++k) ++uses[w.ids[k]];
        ++uses[w.ids[i]];
        ++uses[w.ids[j - 1]];
      }
      i = j;
    }
  }
  Network out;
  std::unordered_map<std::int64_t, int> vertex;
  std::unordered_map<std::string, int> street_index;
  for (const Run& run : runs) {
    const Way& w = *run.way;
    int street = -1;
    if (!w.name.empty()) {
      auto [it, inserted] = street_index.emplace(w.name, static_cast<int>(out.streets.size()));
      if (inserted) out.streets.push_back(Street{w.name, 0.0, w.category, 0.0});
      street = it->second;
    }
    auto vertexOf = [&](std::size_t k) {
      auto [it, inserted] = vertex.emplace(w.ids[k], static_cast<int>(out.nodes.size()));
      if (inserted) out.nodes.push_back(projection.toLocal(w.points[k]));
      return it->second;
    };
    StreetEdge edge;
    edge.from = vertexOf(run.begin);
    edge.polyline.push_back(out.nodes[edge.from]);
    for (std::size_t k = run.begin + 1; k < run.end; ++k) {
      const Eigen::Vector2d p = projection.toLocal(w.points[k]);
      edge.length_m += (p - edge.polyline.back()).norm();
      edge.polyline.push_back(p);
      if (uses[w.ids[k]] < 2) continue;
      edge.to = vertexOf(k);
      edge.polyline.back() = out.nodes[edge.to];
      edge.street = street;
      edge.category = w.category;
      edge.way_id = w.id;
      edge.footway = w.footway;
      if (edge.to != edge.from && edge.length_m > 0.0) out.edges.push_back(edge);  // closed loops at one node dropped
      const int next_from = edge.to;
      edge = StreetEdge{};
      edge.from = next_from;
      edge.polyline.push_back(out.nodes[next_from]);
    }
  }
  return out;
}

std::vector<Landmark> MapBuilder::landmarks(const LocalProjection& projection) const {
  std::vector<Landmark> landmarks;
  std::unordered_map<std::string, int> category_count;
  for (const LandmarkInput& l : landmarks_) ++category_count[l.category];
  int most_common = 1;
  for (const auto& [category, count] : category_count) most_common = std::max(most_common, count);
  std::vector<Eigen::Vector2d> positions;
  for (const LandmarkInput& l : landmarks_) positions.push_back(projection.toLocal(l.position));
  for (std::size_t i = 0; i < landmarks_.size(); ++i) {
    const LandmarkInput& l = landmarks_[i];
    int same = 0;
    for (std::size_t j = 0; j < landmarks_.size(); ++j) {
      const LandmarkInput& o = landmarks_[j];
      const bool alike = o.name == l.name || (!l.brand.empty() && o.brand == l.brand);
      if (alike && (positions[i] - positions[j]).norm() <= 500.0) ++same;
    }
    const double rarity =
        1.0 - std::log1p(category_count[l.category]) / std::log1p(static_cast<double>(std::max(most_common, 2)));
    Landmark out;
    out.name = l.name;
    out.category = l.category;
    out.position = positions[i];
    out.osm_id = l.id;
    out.famous = l.famous;
    out.saliency = landmarkSaliency(l.famous, landmarkProminence(l.category), rarity, same);
    landmarks.push_back(std::move(out));
  }
  return landmarks;
}

WalkingMap MapBuilder::build(const std::string& source) const {
  const LocalProjection local = projection(source);
  Network net = network(local);
  if (net.edges.empty()) throw InputError(source, "no walkable streets (no usable walking network)");
  return WalkingMap::fromParts(std::move(net.nodes), std::move(net.edges), std::move(net.streets), landmarks(local),
                               local);
}

}  // namespace hnav::directions
