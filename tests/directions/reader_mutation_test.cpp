// Seeded mutation of the directions readers: OSM XML (libosmium), corpus, model and routes JSON. Each mutant
// loads into a valid object or throws InputError (tests/support/mutation.hpp).

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "hnav/core/io.hpp"
#include "hnav/directions/corpus.hpp"
#include "hnav/directions/describe.hpp"
#include "hnav/directions/walking_map.hpp"
#include "mutation.hpp"
#include "test_support.hpp"

namespace hnav::directions {
namespace {

using hnav::testing::expectInputErrorOrValid;

void writeBytes(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

const char* kOsm = R"(<?xml version="1.0" encoding="UTF-8"?>
<osm version="0.6" generator="test">
 <node id="1" lat="48.0000" lon="7.8000"/>
 <node id="2" lat="48.0010" lon="7.8000"/>
 <node id="3" lat="48.0020" lon="7.8000"/>
 <node id="4" lat="48.0010" lon="7.7985"/>
 <node id="5" lat="48.0010" lon="7.8015"/>
 <node id="6" lat="48.0030" lon="7.8000"/>
 <node id="8" lat="48.00105" lon="7.80005"><tag k="amenity" v="cafe"/><tag k="name" v="Café Central"/></node>
 <node id="9" lat="48.0021" lon="7.8012"/>
 <node id="10" lat="48.0021" lon="7.8014"/>
 <node id="11" lat="48.0023" lon="7.8014"/>
 <way id="10"><nd ref="1"/><nd ref="2"/><nd ref="3"/><tag k="highway" v="residential"/><tag k="name" v="Main Street"/></way>
 <way id="11"><nd ref="4"/><nd ref="2"/><nd ref="5"/><tag k="highway" v="footway"/><tag k="name" v="Church Lane"/></way>
 <way id="12"><nd ref="3"/><nd ref="6"/><tag k="highway" v="primary"/><tag k="name" v="Ring"/></way>
 <way id="13"><nd ref="9"/><nd ref="10"/><nd ref="11"/><nd ref="9"/><tag k="building" v="church"/><tag k="name" v="St. Mary"/></way>
</osm>
)";

std::string mapProblem(const WalkingMap& map) {
  const int n = static_cast<int>(map.nodes().size());
  for (const Eigen::Vector2d& p : map.nodes()) {
    if (!p.allFinite()) return "non-finite node";
  }
  for (const StreetEdge& e : map.edges()) {
    if (e.from < 0 || e.from >= n || e.to < 0 || e.to >= n) return "edge with an unknown node";
    if (!std::isfinite(e.length_m) || e.length_m < 0) return "edge length " + std::to_string(e.length_m);
    if (e.street >= static_cast<int>(map.streets().size())) return "edge with an unknown street";
    for (const Eigen::Vector2d& p : e.polyline) {
      if (!p.allFinite()) return "non-finite polyline";
    }
  }
  for (const Landmark& l : map.landmarks()) {
    if (!l.position.allFinite() || !(l.saliency >= 0 && l.saliency <= 1)) return "bad landmark";
  }
  return "";
}

TEST(DirectionsReaderMutation, OsmXml) {
  hnav::testing::TempDir dir;
  const int rejected = expectInputErrorOrValid(kOsm, 300, 61, [&dir](const std::string& bytes) {
    writeBytes(dir / "m.osm", bytes);
    return mapProblem(WalkingMap::load(dir / "m.osm"));
  });
  EXPECT_GT(rejected, 30);
}

bool validPoint(const GeoPoint& p) {
  return std::isfinite(p.lat) && std::isfinite(p.lon) && std::abs(p.lat) <= 90 && std::abs(p.lon) <= 180;
}

TEST(DirectionsReaderMutation, CorpusAndRoutesJson) {
  hnav::testing::TempDir dir;
  // The first two descriptions of the shipped grounded corpus.
  nlohmann::json corpus = readJsonFile(std::filesystem::path(HNAV_SOURCE_DIR) / "data/corpus/grounded.json");
  corpus["descriptions"].erase(corpus["descriptions"].begin() + 2, corpus["descriptions"].end());
  expectInputErrorOrValid(corpus.dump(1), 300, 62, [&dir](const std::string& bytes) {
    writeBytes(dir / "c.json", bytes);
    const Corpus c = Corpus::load(dir / "c.json");
    for (const CorpusEntry& e : c.entries) {
      if (!validPoint(e.route.from) || !validPoint(e.route.to)) return std::string("invalid route end");
    }
    return std::string();
  });
  const std::string routes = R"({"routes": [{"map": "osm/monaco.osm.gz", "from": [43.7384, 7.4246], "to": [43.7311, 7.4197]},
                                         {"map": "m.osm", "from": [48.0, 7.8], "to": [48.002, 7.8001]}]})";
  expectInputErrorOrValid(routes, 300, 63, [&dir](const std::string& bytes) {
    writeBytes(dir / "r.json", bytes);
    for (const RouteRequest& r : loadRoutes(dir / "r.json")) {
      if (!validPoint(r.from) || !validPoint(r.to)) return std::string("invalid route end");
    }
    return std::string();
  });
}

TEST(DirectionsReaderMutation, ModelJson) {
  hnav::testing::TempDir dir;
  const std::string model = readFile(std::filesystem::path(HNAV_SOURCE_DIR) / "data/models/style-street.json");
  const int rejected = expectInputErrorOrValid(model, 300, 64, [&dir](const std::string& bytes) {
    writeBytes(dir / "w.json", bytes);
    const DirectionsModel m = DirectionsModel::load(dir / "w.json");
    if (static_cast<int>(m.weights.size()) != m.space.size()) return std::string("weights do not match");
    for (const double w : m.weights) {
      if (!std::isfinite(w)) return std::string("non-finite weight");
    }
    return std::string();
  });
  EXPECT_GT(rejected, 100);
}

}  // namespace
}  // namespace hnav::directions
