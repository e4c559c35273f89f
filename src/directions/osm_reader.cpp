// Reading OpenStreetMap extracts with libosmium into the walking graph and landmarks of WalkingMap.

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

#include <osmium/handler.hpp>
#include <osmium/index/map/flex_mem.hpp>
#include <osmium/io/any_input.hpp>
#include <osmium/visitor.hpp>

#include "directions/map_build.hpp"
#include "directions/osm_text.hpp"
#include "hnav/core/error.hpp"
#include "hnav/directions/walking_map.hpp"

namespace hnav::directions {
namespace {

using LocationIndex = osmium::index::map::FlexMem<osmium::unsigned_object_id_type, osmium::Location>;

const char* tag(const osmium::TagList& tags, const char* key) { return tags[key]; }
// The category of a walkable way, or -1 when pedestrians may not use it (motorways never, trunks only with an
// explicit foot tag, nothing tagged foot=no, private access without foot permission).
int walkableCategory(const osmium::TagList& tags) {
  const char* highway = tag(tags, "highway");
  if (highway == nullptr) return -1;
  const char* foot = tag(tags, "foot");
  if (foot != nullptr && (std::strcmp(foot, "no") == 0 || std::strcmp(foot, "private") == 0)) return -1;
  const bool foot_yes = foot != nullptr && (std::strcmp(foot, "yes") == 0 || std::strcmp(foot, "designated") == 0 ||
                                            std::strcmp(foot, "permissive") == 0);
  const char* access = tag(tags, "access");
  if (!foot_yes && access != nullptr && (std::strcmp(access, "no") == 0 || std::strcmp(access, "private") == 0)) {
    return -1;
  }
  const std::string h = highway;
  if (h == "footway" || h == "path" || h == "pedestrian" || h == "steps" || h == "track" || h == "corridor" ||
      h == "bridleway") {
    return static_cast<int>(StreetCategory::kFootway);
  }
  if (h == "cycleway") return foot_yes ? static_cast<int>(StreetCategory::kFootway) : -1;
  if (h == "living_street") return static_cast<int>(StreetCategory::kLivingStreet);
  if (h == "service") return static_cast<int>(StreetCategory::kService);
  if (h == "residential" || h == "unclassified" || h == "road") return static_cast<int>(StreetCategory::kResidential);
  if (h == "tertiary" || h == "tertiary_link") return static_cast<int>(StreetCategory::kTertiary);
  if (h == "secondary" || h == "secondary_link") return static_cast<int>(StreetCategory::kSecondary);
  if (h == "primary" || h == "primary_link") return static_cast<int>(StreetCategory::kPrimary);
  if ((h == "trunk" || h == "trunk_link") && foot_yes) return static_cast<int>(StreetCategory::kPrimary);
  return -1;  // motorways, construction, proposed, platforms, …
}

// "key=value" of the tag that makes a named object a landmark, "" when none does.
std::string landmarkCategory(const osmium::TagList& tags, bool is_way) {
  static const char* const kKeys[] = {"historic", "tourism", "amenity", "leisure", "shop", "religion"};
  for (const char* key : kKeys) {
    if (const char* v = tag(tags, key)) return std::string(key) + "=" + v;
  }
  if (const char* b = tag(tags, "building")) {
    if (is_way || std::strcmp(b, "no") != 0) return std::string("building=") + b;
  }
  return "";
}

struct RawLandmark {
  std::string name, category, brand;
  osmium::Location location;
  std::int64_t id = 0;
  bool famous = false;
};

// Whether a name reads as the name of a place in a sentence: at least three characters (UTF-8 code points) and no
// '!' or '?' ("Go here!" or a two-letter shop sign leave a stranger wondering what to look for).
bool sayableName(const char* name) {
  int chars = 0;
  for (const char* c = name; *c != '\0'; ++c) {
    if (*c == '!' || *c == '?') return false;
    if ((static_cast<unsigned char>(*c) & 0xC0) != 0x80) ++chars;
  }
  return chars >= 3;
}

// Sidewalks (footway=sidewalk) and crossings (footway=crossing, or a footway with a crossing=* tag) among footways.
FootwayKind footwayKind(const osmium::TagList& tags, int category) {
  if (category != static_cast<int>(StreetCategory::kFootway)) return FootwayKind::kPlain;
  const char* footway = tag(tags, "footway");
  if (footway != nullptr && std::strcmp(footway, "sidewalk") == 0) return FootwayKind::kSidewalk;
  const char* crossing = tag(tags, "crossing");
  if ((footway != nullptr && std::strcmp(footway, "crossing") == 0) ||
      (crossing != nullptr && std::strcmp(crossing, "no") != 0)) {
    return FootwayKind::kCrossing;
  }
  return FootwayKind::kPlain;
}

struct RawWay {
  std::vector<std::int64_t> ids;
  std::string name;
  int category = 0;
  std::int64_t id = 0;
  FootwayKind footway = FootwayKind::kPlain;
};

// A named non-street way (building, park …) whose centroid becomes a landmark once node positions are known.
struct RawArea {
  RawLandmark landmark;
  std::vector<std::int64_t> ids;
};

class Collector : public osmium::handler::Handler {
 public:
  std::vector<RawWay> ways;
  std::vector<RawArea> areas;
  std::vector<RawLandmark> landmarks;
  std::int64_t nodes = 0, all_ways = 0;
  LocationIndex index;  // every node's position (extracts from Overpass list ways before nodes)

  void node(const osmium::Node& node) {
    ++nodes;
    if (node.id() >= 0 && node.location().valid()) {
      index.set(static_cast<osmium::unsigned_object_id_type>(node.id()), node.location());
    }
    addLandmark(node.tags(), node.location(), node.id(), false);
  }

  osmium::Location location(std::int64_t id) const {
    if (id < 0) return osmium::Location();
    return index.get_noexcept(static_cast<osmium::unsigned_object_id_type>(id));
  }

  void way(const osmium::Way& way) {
    ++all_ways;
    const osmium::TagList& tags = way.tags();
    const int category = walkableCategory(tags);
    if (category >= 0) {
      RawWay raw;
      raw.category = category;
      raw.id = way.id();
      if (const char* name = tag(tags, "name")) raw.name = name;
      raw.footway = footwayKind(tags, category);
      for (const osmium::NodeRef& ref : way.nodes()) raw.ids.push_back(ref.ref());
      ways.push_back(std::move(raw));
    }
    if (tag(tags, "name") != nullptr && tag(tags, "highway") == nullptr) {
      RawArea area;
      if (makeLandmark(tags, way.id(), true, area.landmark)) {
        for (const osmium::NodeRef& ref : way.nodes()) area.ids.push_back(ref.ref());
        areas.push_back(std::move(area));
      }
    }
  }

 private:
  void addLandmark(const osmium::TagList& tags, const osmium::Location& location, std::int64_t id, bool is_way) {
    if (!location.valid()) return;
    RawLandmark raw;
    if (!makeLandmark(tags, id, is_way, raw)) return;
    raw.location = location;
    landmarks.push_back(std::move(raw));
  }

  static bool makeLandmark(const osmium::TagList& tags, std::int64_t id, bool is_way, RawLandmark& raw) {
    const char* name = tag(tags, "name");
    if (name == nullptr || tag(tags, "highway") != nullptr || !sayableName(name)) return false;
    std::string category = landmarkCategory(tags, is_way);
    if (category.empty()) return false;
    raw.name = name;
    raw.category = std::move(category);
    if (const char* brand = tag(tags, "brand")) raw.brand = brand;
    raw.id = id;
    raw.famous = tag(tags, "wikidata") != nullptr || tag(tags, "wikipedia") != nullptr;
    return true;
  }
};

// One line from a libosmium exception, without its type prefixes.
std::string describe(const std::exception& e) {
  std::string what = e.what();
  if (what.empty()) what = "unreadable";
  return "not a readable OSM file (" + what + ")";
}

// zlib reads non-gzip bytes through unchanged, so a .gz that is not gzip must be caught here.
void checkCompression(const std::filesystem::path& path) {
  const std::string name = path.filename().string();
  auto ends = [&](const std::string& suffix) {
    return name.size() >= suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  std::ifstream in(path, std::ios::binary);
  char magic[3] = {0, 0, 0};
  in.read(magic, 3);
  if (ends(".gz") && !(static_cast<unsigned char>(magic[0]) == 0x1f && static_cast<unsigned char>(magic[1]) == 0x8b)) {
    throw InputError(path.string(), "named .gz but not gzip-compressed (not a readable OSM file)");
  }
  if (ends(".bz2") && !(magic[0] == 'B' && magic[1] == 'Z' && magic[2] == 'h')) {
    throw InputError(path.string(), "named .bz2 but not bzip2-compressed (not a readable OSM file)");
  }
}

}  // namespace

WalkingMap WalkingMap::load(const std::filesystem::path& path, Progress* progress) {
  const std::string source = path.string();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(source, "file not found");
  if (std::filesystem::is_directory(path, ec)) throw InputError(source, "is a directory, not an OSM file");
  if (std::filesystem::file_size(path, ec) == 0) throw InputError(source, "empty file");
  checkCompression(path);
  Stopwatch watch;
  if (progress != nullptr) progress->update(0.0, "reading OSM");

  Collector collector;
  try {
    // Text formats are read and their coordinates checked here first (osm_text.hpp says why).
    const OsmStorage storage = osmStorageOf(path);
    std::string text;
    if (storage != OsmStorage::kBinary) {
      text = readOsmText(path, storage);
      checkOsmTextCoordinates(text, storage == OsmStorage::kOpl, source);
    }
    osmium::io::File file = storage == OsmStorage::kBinary
                                ? osmium::io::File(source)
                                : osmium::io::File(text.data(), text.size(), storage == OsmStorage::kOpl ? "opl" : "osm");
    osmium::io::Reader reader(file, osmium::osm_entity_bits::node | osmium::osm_entity_bits::way);
    osmium::apply(reader, collector);
    reader.close();
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(source, describe(e));
  }
  if (collector.nodes == 0 && collector.all_ways == 0) {
    throw InputError(source, "no OSM nodes or ways (not an OSM file, or truncated)");
  }
  if (collector.ways.empty()) throw InputError(source, "no walkable streets (no usable walking network)");
  if (progress != nullptr) progress->update(0.6, "building walking graph");

  MapBuilder builder;
  std::int64_t missing = 0;
  for (const RawWay& way : collector.ways) {
    std::vector<GeoPoint> points;
    points.reserve(way.ids.size());
    for (const std::int64_t id : way.ids) {
      const osmium::Location l = collector.location(id);
      points.push_back(l.valid() ? GeoPoint{l.lat(), l.lon()} : GeoPoint{NAN, NAN});
      if (!l.valid()) ++missing;
    }
    builder.addWay(way.ids, std::move(points), way.name, static_cast<StreetCategory>(way.category), way.id,
                   way.footway);
  }
  for (RawArea& area : collector.areas) {
    double lat = 0.0, lon = 0.0;
    int count = 0;
    for (const std::int64_t id : area.ids) {
      const osmium::Location l = collector.location(id);
      if (!l.valid()) continue;
      lat += l.lat(), lon += l.lon(), ++count;
    }
    if (count == 0) continue;
    area.landmark.location = osmium::Location(lon / count, lat / count);
    collector.landmarks.push_back(std::move(area.landmark));
  }
  for (const RawLandmark& l : collector.landmarks) {
    builder.addLandmark({l.name, l.category, l.brand, GeoPoint{l.location.lat(), l.location.lon()}, l.id, l.famous});
  }
  WalkingMap map = builder.build(source);
  map.summary_.osm_nodes = collector.nodes;
  map.summary_.osm_ways = collector.all_ways;
  map.summary_.walkable_ways = static_cast<std::int64_t>(collector.ways.size());
  map.summary_.missing_node_refs = missing;
  map.summary_.seconds = watch.wallSeconds();
  map.summary_.cpu_seconds = watch.cpuSeconds();
  if (progress != nullptr) progress->update(1.0, "walking graph");
  return map;
}

}  // namespace hnav::directions
