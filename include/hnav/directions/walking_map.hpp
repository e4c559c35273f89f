#pragma once
/// @file
/// The walking network of an OpenStreetMap extract (thesis ch. 2.3.1, Fig. 2.1): intersections as nodes, street
/// pieces between them as edges with names and categories, and named points of interest as landmarks with an
/// offline saliency. Coordinates are metres in a local east/north plane around the extract's centre.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "hnav/core/graph.hpp"
#include "hnav/core/progress.hpp"

namespace hnav::directions {

/// Street categories from foot paths to primary roads (Table 2.2), ordered by size (the order matters for the
/// "street category difference" context).
enum class StreetCategory : int {
  kFootway = 0,       ///< footway, path, pedestrian, steps, track, cycleway with foot access, corridor
  kLivingStreet = 1,  ///< living_street
  kService = 2,       ///< service roads, alleys
  kResidential = 3,   ///< residential, unclassified, road
  kTertiary = 4,      ///< tertiary (and _link)
  kSecondary = 5,     ///< secondary (and _link)
  kPrimary = 6        ///< primary (and _link), trunk with explicit foot access
};
inline constexpr int kNumStreetCategories = 7;

/// How a footway is mapped (OSM footway=*): sidewalks and crossings are drawn beside or across a street and are,
/// to a pedestrian, part of that street (RecipientOptions::sidewalk_offset_m).
enum class FootwayKind : int {
  kPlain = 0,     ///< any other way
  kSidewalk = 1,  ///< footway=sidewalk
  kCrossing = 2   ///< footway=crossing, or a footway / path with a crossing=* tag
};

/// How near and how parallel an unnamed footway must run to a named street to count as beside it
/// (StreetEdge::beside_street): at least kBesideShare of its points every 2 m lie within kBesideMaxM of that
/// street's centre line, their piece within kBesideAngleDeg of parallel to it.
inline constexpr double kBesideMaxM = 20.0;
inline constexpr double kBesideAngleDeg = 25.0;
inline constexpr double kBesideShare = 0.6;

/// Short identifier of a category ("footway", "residential" …).
std::string_view streetCategoryName(StreetCategory category);
/// The words used in directions ("footpath", "side street", "lane", "main road" …).
std::string_view streetCategoryPhrase(StreetCategory category);

/// A WGS84 position in degrees.
struct GeoPoint {
  double lat = 0.0;
  double lon = 0.0;
};

/// Parses "LAT,LON" (degrees). Throws InputError(source, …) for a malformed pair, NaN/inf, or values outside
/// [-90, 90] × [-180, 180].
GeoPoint parseGeoPoint(std::string_view text, const std::string& source);

/// An equirectangular projection around an origin: x east, y north, metres. Accurate to < 0.1 % over a city.
class LocalProjection {
 public:
  LocalProjection() = default;
  explicit LocalProjection(GeoPoint origin);
  /// Metres east/north of the origin.
  Eigen::Vector2d toLocal(GeoPoint point) const;
  /// The WGS84 position of a local point.
  GeoPoint toGeo(const Eigen::Vector2d& local) const;
  GeoPoint origin() const { return origin_; }

 private:
  GeoPoint origin_{};
  double metres_per_deg_lat_ = 111'132.954;
  double metres_per_deg_lon_ = 111'319.488;
};

/// A named street (all ways sharing one name form one street). Saliency in [0, 1] (docs/architecture.md):
/// 0.5 · min(1, total length / 2 km) + 0.5 · (largest category rank / 6).
struct Street {
  std::string name;
  double length_m = 0.0;
  StreetCategory category = StreetCategory::kFootway;  ///< the largest category among its ways
  double saliency = 0.0;
};

/// A street piece between two intersections (or dead ends), walkable both ways.
struct StreetEdge {
  int from = -1;                          ///< node id
  int to = -1;                            ///< node id
  std::vector<Eigen::Vector2d> polyline;  ///< from … to, metres
  double length_m = 0.0;
  int street = -1;                        ///< index into streets(), -1 when unnamed
  StreetCategory category = StreetCategory::kFootway;
  std::int64_t way_id = 0;                ///< the OSM way it comes from
  FootwayKind footway = FootwayKind::kPlain;
  /// For an unnamed footway: the named street (not a footway) it runs beside (kBesideMaxM …), −1 when none; set
  /// when the map is built, from the geometry. Whether a stranger takes the footway for that street is the
  /// recipient's rule (RecipientOptions::sidewalk_offset_m).
  int beside_street = -1;
  StreetCategory beside_category = StreetCategory::kFootway;  ///< the largest category of that street's pieces beside
  double beside_offset_m = 0.0;  ///< median distance of the agreeing points from that street's centre line (metres)
};

/// A named point of interest that directions may refer to.
struct Landmark {
  std::string name;
  std::string category;          ///< "key=value" of its main tag, e.g. "amenity=cafe", "historic=monument"
  Eigen::Vector2d position;      ///< metres (a building's centroid for ways)
  double saliency = 0.0;         ///< in [0, 1], see landmarkSaliency()
  double visibility_m = 0.0;     ///< radius within which it counts as visible: 40 m + 160 m · saliency
  std::int64_t osm_id = 0;       ///< node id, or way id for buildings
  bool famous = false;           ///< has a wikidata or wikipedia tag
};

/// What loading an extract found.
struct MapLoadSummary {
  std::int64_t osm_nodes = 0;
  std::int64_t osm_ways = 0;
  std::int64_t walkable_ways = 0;
  std::int64_t missing_node_refs = 0;  ///< references to nodes outside the extract (dropped, one warning)
  int graph_nodes = 0;
  int graph_edges = 0;
  int landmarks = 0;
  double seconds = 0.0;      ///< wall-clock time of loading
  double cpu_seconds = 0.0;  ///< process CPU time of loading (libosmium decompresses in a second thread)
  nlohmann::json toJson() const;
};

/// The walking graph and landmarks of one extract.
class WalkingMap {
 public:
  /// Reads OSM XML (.osm), PBF (.pbf / .osm.pbf), gzip (.osm.gz) or bzip2 (.osm.bz2); other names are read as
  /// XML. Throws InputError(path, …) for a missing, empty, truncated or non-OSM file, a compressed file that is
  /// not in its format, or one without any walkable street. Missing nodes at the extract boundary are dropped
  /// and counted (the caller warns once).
  static WalkingMap load(const std::filesystem::path& path, Progress* progress = nullptr);

  /// Builds a map from parts (tests, generated street grids): node positions, edges (polyline optional: empty
  /// means straight), streets, landmarks. Throws InputError for an edge with unknown nodes.
  static WalkingMap fromParts(std::vector<Eigen::Vector2d> nodes, std::vector<StreetEdge> edges,
                              std::vector<Street> streets, std::vector<Landmark> landmarks,
                              LocalProjection projection = LocalProjection{});

  const std::vector<Eigen::Vector2d>& nodes() const { return nodes_; }
  const std::vector<StreetEdge>& edges() const { return edges_; }
  const std::vector<Street>& streets() const { return streets_; }
  const std::vector<Landmark>& landmarks() const { return landmarks_; }
  /// Edge ids at node v.
  const std::vector<int>& incident(int v) const { return incident_[v]; }
  /// Number of streets meeting at v.
  int degree(int v) const { return static_cast<int>(incident_[v].size()); }
  /// The graph for shortest paths: node ids as nodes(), both directions of every edge, weights in metres.
  const Graph& graph() const { return graph_; }
  const LocalProjection& projection() const { return projection_; }
  const MapLoadSummary& summary() const { return summary_; }
  /// The street name of edge e, "" when unnamed.
  std::string_view streetName(int e) const;

 private:
  void finish();  // incident lists, graph, street lengths/saliency, landmark visibility
  std::vector<Eigen::Vector2d> nodes_;
  std::vector<StreetEdge> edges_;
  std::vector<Street> streets_;
  std::vector<Landmark> landmarks_;
  std::vector<std::vector<int>> incident_;
  Graph graph_;
  LocalProjection projection_;
  MapLoadSummary summary_;
};

/// The heading (radians, east = 0, counter-clockwise) in which edge e leaves node v, measured to the polyline
/// point `lookahead_m` along it (or its far end). Throws std::logic_error when v is not an end of e.
double edgeHeadingFrom(const WalkingMap& map, int e, int v, double lookahead_m = 15.0);

/// The heading (radians) in which the way along edge e leaves node v as a walker sees it: edgeHeadingFrom(map, e, v,
/// lookahead_m), except where the walk along it, through bends (nodes where only two ways meet), reaches the next
/// junction or dead end within `short_way_m` metres and that junction lies more than 90° off that heading: a short
/// way that hooks back to a junction beside v points where it leads (the junction's direction), not where its
/// first metres point. Throws std::logic_error when v is not an end of e.
double wayHeadingFrom(const WalkingMap& map, int e, int v, double lookahead_m, double short_way_m);

/// The offline landmark saliency in [0, 1] (docs/architecture.md): 0.35 · famous (wikidata/wikipedia tag)
/// + 0.25 · prominence of the category (1 historic/attraction/museum/worship…, 0.5 other tourism/leisure, 0 else)
/// + 0.2 · rarity (1 − ln(1 + n_category) / ln(1 + n_most_common_category)) + 0.2 / (number of same-named or
/// same-brand landmarks within 500 m, itself included).
double landmarkSaliency(bool famous, double prominence, double rarity, int same_name_nearby);

/// The prominence of a landmark category ("key=value") used by landmarkSaliency: 1 for what people navigate by
/// (historic=*, attractions, museums, places of worship, town halls, fountains …), 0.5 for other tourism, leisure
/// and religion tags, 0 for shops, cafés and the rest.
double landmarkProminence(const std::string& category);

}  // namespace hnav::directions
