#pragma once
// Turning OSM ways (node ids + positions, gaps where nodes are missing) and named objects into a WalkingMap:
// intersections become nodes, the pieces between them edges; landmark saliency is computed over the extract.

#include <cstdint>
#include <string>
#include <vector>

#include "hnav/directions/walking_map.hpp"

namespace hnav::directions {

/// A named object before saliency is known.
struct LandmarkInput {
  std::string name, category, brand;
  GeoPoint position;
  std::int64_t id = 0;
  bool famous = false;
};

/// Collects ways and landmarks, then builds the map.
class MapBuilder {
 public:
  /// One walkable way: its node ids and positions (NaN where the node is missing from the extract), and for a
  /// footway whether it is mapped as a sidewalk or a crossing.
  void addWay(std::vector<std::int64_t> ids, std::vector<GeoPoint> points, std::string name, StreetCategory category,
              std::int64_t way_id, FootwayKind footway = FootwayKind::kPlain);
  void addLandmark(LandmarkInput landmark);
  /// The map; throws InputError(source, …) when no walkable edge remains.
  WalkingMap build(const std::string& source) const;

 private:
  struct Way {
    std::vector<std::int64_t> ids;
    std::vector<GeoPoint> points;
    std::string name;
    StreetCategory category;
    std::int64_t id;
    FootwayKind footway;
  };
  // Runs of consecutive existing nodes of one way: [begin, end) into way->ids.
  struct Run {
    const Way* way;
    std::size_t begin, end;
  };
  // The pieces of a walking network: nodes, the edges between them and the named streets.
  struct Network {
    std::vector<Eigen::Vector2d> nodes;
    std::vector<Street> streets;
    std::vector<StreetEdge> edges;
  };
  // Projection about the centre of the bounding box of every way point that exists.
  LocalProjection projection(const std::string& source) const;
  // Intersections become nodes (two runs share them or a run ends there), the pieces between them edges.
  Network network(const LocalProjection& projection) const;
  // Landmarks with saliency: category counts for rarity, same name or brand within 500 m for chain ambiguity.
  std::vector<Landmark> landmarks(const LocalProjection& projection) const;

  std::vector<Way> ways_;
  std::vector<LandmarkInput> landmarks_;
};

}  // namespace hnav::directions
