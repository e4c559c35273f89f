// Loading OSM extracts into the walking graph, routing, and every malformed input as one InputError.

#include <gtest/gtest.h>

#include <osmium/io/any_input.hpp>
#include <osmium/io/any_output.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <zlib.h>
#include <string>

#include "hnav/core/error.hpp"
#include "hnav/core/geometry.hpp"
#include "hnav/core/io.hpp"
#include "hnav/core/progress.hpp"
#include "hnav/directions/route.hpp"
#include "hnav/directions/walking_map.hpp"
#include "test_support.hpp"

namespace hnav::directions {
namespace {

// A tiny OSM XML: a cross of two named streets with a café at the centre, a motorway, a foot=no path, a way that
// references a node missing from the extract, and two named shops no sentence can use ("Go here!", "Ni").
std::string crossXml() {
  return R"(<?xml version="1.0" encoding="UTF-8"?>
<osm version="0.6" generator="test">
 <node id="1" lat="48.0000" lon="7.8000"/>
 <node id="2" lat="48.0010" lon="7.8000"/>
 <node id="3" lat="48.0020" lon="7.8000"/>
 <node id="4" lat="48.0010" lon="7.7985"/>
 <node id="5" lat="48.0010" lon="7.8015"/>
 <node id="6" lat="48.0030" lon="7.8000"/>
 <node id="7" lat="48.0030" lon="7.8020"/>
 <node id="8" lat="48.00105" lon="7.80005"><tag k="amenity" v="cafe"/><tag k="name" v="Café Central"/></node>
 <node id="9" lat="48.0001" lon="7.8001"><tag k="amenity" v="cafe"/><tag k="name" v="Go here!"/></node>
 <node id="15" lat="48.0002" lon="7.8001"><tag k="shop" v="bakery"/><tag k="name" v="Ni"/></node>
 <way id="10"><nd ref="1"/><nd ref="2"/><nd ref="3"/><tag k="highway" v="residential"/><tag k="name" v="Main Street"/></way>
 <way id="11"><nd ref="4"/><nd ref="2"/><nd ref="5"/><tag k="highway" v="footway"/><tag k="name" v="Church Lane"/></way>
 <way id="12"><nd ref="3"/><nd ref="6"/><tag k="highway" v="motorway"/></way>
 <way id="13"><nd ref="3"/><nd ref="7"/><tag k="highway" v="path"/><tag k="foot" v="no"/></way>
 <way id="14"><nd ref="5"/><nd ref="99"/><nd ref="7"/><nd ref="6"/><tag k="highway" v="service"/></way>
</osm>
)";
}

std::filesystem::path writeText(const testing::TempDir& dir, const std::string& name, const std::string& text) {
  const auto path = dir / name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

TEST(WalkingMap, BuildsIntersectionGraphFromXml) {
  testing::TempDir dir;
  const WalkingMap map = WalkingMap::load(writeText(dir, "cross.osm", crossXml()));
  // Nodes: 1, 2 (crossing), 3, 4, 5 (end of Church Lane, start of service run), 7, 6: 7 edges and no motorway.
  EXPECT_EQ(map.summary().missing_node_refs, 1);
  EXPECT_EQ(map.summary().walkable_ways, 3);  // 10, 11, 14 (motorway and foot=no dropped)
  ASSERT_EQ(map.streets().size(), 2u);
  EXPECT_EQ(map.edges().size(), 5u);  // Main: 1-2, 2-3; Lane: 4-2, 2-5; service run after the gap: 7-6
  int crossing = -1;
  for (int v = 0; v < static_cast<int>(map.nodes().size()); ++v) {
    if (map.degree(v) == 4) crossing = v;
  }
  ASSERT_GE(crossing, 0);
  ASSERT_EQ(map.landmarks().size(), 1u);
  EXPECT_EQ(map.landmarks()[0].name, "Café Central");
  EXPECT_EQ(map.landmarks()[0].category, "amenity=cafe");
  // Only landmark, not famous, not prominent: 0.2 · rarity (1 − ln 2 / ln 3, the common count floored at 2) + 0.2.
  EXPECT_NEAR(map.landmarks()[0].saliency, 0.2 * (1.0 - std::log(2.0) / std::log(3.0)) + 0.2, 1e-12);
  // Main Street is 222 m long: 0.5 · 0.111 + 0.5 · 3/6.
  const Street& main = map.streets()[0].name == "Main Street" ? map.streets()[0] : map.streets()[1];
  EXPECT_NEAR(main.length_m, 222.4, 1.0);
  EXPECT_NEAR(main.saliency, 0.5 * main.length_m / 2000.0 + 0.25, 1e-9);
}

// A sidewalk (footway=sidewalk) 6 m east of Main Street and a crossing (footway=crossing) over it: the reader keeps
// the kinds, and the map links the sidewalk, not the crossing, to the street it runs beside.
TEST(WalkingMap, KeepsSidewalksAndCrossingsAndLinksThemToTheirStreet) {
  testing::TempDir dir;
  const std::string xml = R"(<?xml version="1.0" encoding="UTF-8"?>
<osm version="0.6" generator="test">
 <node id="1" lat="48.0000" lon="7.8000"/>
 <node id="2" lat="48.0020" lon="7.8000"/>
 <node id="3" lat="48.0000" lon="7.80008"/>
 <node id="4" lat="48.0020" lon="7.80008"/>
 <node id="5" lat="48.0010" lon="7.7998"/>
 <node id="6" lat="48.0010" lon="7.80008"/>
 <way id="10"><nd ref="1"/><nd ref="2"/><tag k="highway" v="residential"/><tag k="name" v="Main Street"/></way>
 <way id="11"><nd ref="3"/><nd ref="6"/><nd ref="4"/><tag k="highway" v="footway"/><tag k="footway" v="sidewalk"/></way>
 <way id="12"><nd ref="5"/><nd ref="6"/><tag k="highway" v="footway"/><tag k="footway" v="crossing"/></way>
</osm>
)";
  const WalkingMap map = WalkingMap::load(writeText(dir, "sidewalk.osm", xml));
  int sidewalks = 0, crossings = 0;
  for (const StreetEdge& e : map.edges()) {
    if (e.footway == FootwayKind::kSidewalk) {
      ++sidewalks;
      EXPECT_EQ(e.beside_street, 0);
      EXPECT_NEAR(e.beside_offset_m, 6.0, 0.5);
    } else if (e.footway == FootwayKind::kCrossing) {
      ++crossings;
      EXPECT_EQ(e.beside_street, -1);
    } else {
      EXPECT_EQ(e.street, 0);
    }
  }
  EXPECT_EQ(sidewalks, 2);  // split at the crossing
  EXPECT_EQ(crossings, 1);
}

TEST(WalkingMap, RoutesAlongShortestPathAndFindsDecisionPoints) {
  testing::TempDir dir;
  const WalkingMap map = WalkingMap::load(writeText(dir, "cross.osm", crossXml()));
  // From the south end of Main Street to the east end of Church Lane: turn right at the crossing.
  const Route r = planRoute(map, GeoPoint{48.00002, 7.80000}, GeoPoint{48.0010, 7.80148});
  ASSERT_EQ(r.points.size(), 3u);
  EXPECT_NEAR(r.length_m, 109.0 + 110.1, 1.0);  // start 2.2 m north of node 1, goal 1.5 m short of node 5
  EXPECT_NEAR(r.points[1].turn_angle, -kPi / 2, 0.05);  // right turn
  EXPECT_EQ(r.points[1].branches.size(), 3u);
  EXPECT_NEAR(r.points[1].along_m, 109.0, 0.5);
  EXPECT_EQ(map.streets()[r.points[1].street_out].name, "Church Lane");
}

TEST(WalkingMap, MalformedInputsAreOneLineInputErrors) {
  testing::TempDir dir;
  auto expectError = [&](const std::filesystem::path& path, const std::string& needle) {
    try {
      (void)WalkingMap::load(path);
      ADD_FAILURE() << path << " loaded";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(needle), std::string::npos) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
  };
  expectError(dir / "missing.osm", "not found");
  expectError(writeText(dir, "empty.osm", ""), "empty");
  expectError(writeText(dir, "text.osm", "hello, this is not XML at all\n"), "OSM");
  expectError(writeText(dir, "html.osm", "<html><body>no</body></html>\n"), "OSM");
  expectError(writeText(dir, "fake.osm.gz", crossXml()), "OSM");
  expectError(writeText(dir, "fake.osm.bz2", crossXml()), "OSM");
  const std::string xml = crossXml();
  expectError(writeText(dir, "truncated.osm", xml.substr(0, xml.size() / 2)), "OSM");
  expectError(writeText(dir, "nodes.osm", "<osm version=\"0.6\"><node id=\"1\" lat=\"1\" lon=\"2\"/></osm>"),
              "walking network");
}

TEST(WalkingMap, BadRouteRequestsAreInputErrors) {
  testing::TempDir dir;
  std::string xml = crossXml();
  // An island: a separate footway 1 km east, unreachable from the cross.
  xml.replace(xml.find("</osm>"),
              6, R"( <node id="20" lat="48.0000" lon="7.8140"/><node id="21" lat="48.0010" lon="7.8140"/>
 <way id="30"><nd ref="20"/><nd ref="21"/><tag k="highway" v="footway"/></way>
</osm>)");
  const WalkingMap map = WalkingMap::load(writeText(dir, "island.osm", xml));
  EXPECT_THROW((void)planRoute(map, GeoPoint{48.0, 7.8}, GeoPoint{48.0005, 7.814}), InputError);       // no path
  EXPECT_THROW((void)planRoute(map, GeoPoint{48.0, 7.8}, GeoPoint{48.02, 7.8}), InputError);           // far goal
  EXPECT_THROW((void)planRoute(map, GeoPoint{NAN, 7.8}, GeoPoint{48.0, 7.8}), InputError);             // NaN
  EXPECT_THROW((void)planRoute(map, GeoPoint{48.0, 7.8}, GeoPoint{48.0, 190.0}), InputError);          // range
  EXPECT_THROW((void)parseGeoPoint("nan,7.8", "--from"), InputError);
  EXPECT_THROW((void)parseGeoPoint("91,7.8", "--from"), InputError);
  EXPECT_THROW((void)parseGeoPoint("48.0;7.8", "--from"), InputError);
  EXPECT_THROW((void)parseGeoPoint("48.0,7.8x", "--from"), InputError);
  const GeoPoint p = parseGeoPoint("48.5, -7.25", "--from");
  EXPECT_DOUBLE_EQ(p.lat, 48.5);
  EXPECT_DOUBLE_EQ(p.lon, -7.25);
}

TEST(WalkingMap, LoadsAllOfMonacoQuickly) {
  HNAV_REQUIRE_DATA(path, "osm/monaco.osm.gz");
  Stopwatch watch;
  const WalkingMap map = WalkingMap::load(path);
  const double seconds = watch.wallSeconds();
  RecordProperty("load_seconds", std::to_string(seconds));
  EXPECT_LT(seconds, 1.0);
  EXPECT_GT(map.edges().size(), 1000u);
  EXPECT_GT(map.landmarks().size(), 100u);
  // Casino de Monte-Carlo to the Prince's Palace: a route of a few kilometres with many decision points.
  const Route r = planRoute(map, GeoPoint{43.7396, 7.4277}, GeoPoint{43.7314, 7.4198});
  EXPECT_GT(r.length_m, 1000.0);
  EXPECT_LT(r.length_m, 4000.0);
  EXPECT_GE(r.points.size(), 8u);
}

TEST(WalkingMap, ReadsPbfAndGzipLikeXml) {
  // The same extract as XML, gzip XML and PBF (written here with libosmium) gives the same walking graph.
  testing::TempDir dir;
  const std::filesystem::path xml = writeText(dir, "cross.osm", crossXml());
  const std::filesystem::path gz = dir / "cross.osm.gz", pbf = dir / "cross.osm.pbf";
  for (const std::filesystem::path& out : {gz, pbf}) {
    osmium::io::Reader reader{xml.string()};
    osmium::io::Writer writer{out.string()};
    while (osmium::memory::Buffer buffer = reader.read()) writer(std::move(buffer));
    writer.close();
    reader.close();
  }
  const WalkingMap a = WalkingMap::load(xml), b = WalkingMap::load(gz), c = WalkingMap::load(pbf);
  for (const WalkingMap* m : {&b, &c}) {
    EXPECT_EQ(m->nodes().size(), a.nodes().size());
    EXPECT_EQ(m->edges().size(), a.edges().size());
    EXPECT_EQ(m->landmarks().size(), a.landmarks().size());
    ASSERT_EQ(m->streets().size(), a.streets().size());
    for (std::size_t k = 0; k < a.streets().size(); ++k) EXPECT_EQ(m->streets()[k].name, a.streets()[k].name);
    double total_a = 0.0, total_m = 0.0;
    for (const StreetEdge& e : a.edges()) total_a += e.length_m;
    for (const StreetEdge& e : m->edges()) total_m += e.length_m;
    EXPECT_NEAR(total_m, total_a, 1e-6 * total_a);
  }
  // A PBF cut in half is one InputError, not a crash.
  const std::string bytes = readFile(pbf);
  const std::filesystem::path cut = writeText(dir, "cut.osm.pbf", bytes.substr(0, bytes.size() / 2));
  EXPECT_THROW((void)WalkingMap::load(cut), InputError);
}

TEST(WalkingMap, ReadsBzip2AndWarnsAboutBoundaryNodes) {
  HNAV_REQUIRE_DATA(path, "osm/freiburg-transit.osm.bz2");
  const WalkingMap map = WalkingMap::load(path);
  EXPECT_GT(map.summary().missing_node_refs, 0);  // route relations' member ways cut at the extract boundary
  EXPECT_GT(map.edges().size(), 100u);
}

TEST(WalkingMap, CoordinatesLibosmiumCannotParseSafelyAreRejectedWithTheirLine) {
  // libosmium's own parser overflows a 64-bit integer on "1e308" (undefined behaviour); the reader checks every
  // coordinate string first, in plain XML and in gzip XML alike, and names the line.
  testing::TempDir dir;
  std::string bad = crossXml();
  const std::size_t at = bad.find("lat=\"48.0010\"");
  ASSERT_NE(at, std::string::npos);
  bad.replace(at, 13, "lat=\"1e308\"");
  const int line = 1 + static_cast<int>(std::count(bad.begin(), bad.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
  const std::filesystem::path xml = writeText(dir, "bad.osm", bad);
  const std::filesystem::path gz = dir / "bad.osm.gz";
  {
    // gzip the same bytes (zlib), so the compressed path is checked too
    gzFile out = gzopen(gz.string().c_str(), "wb");
    ASSERT_NE(out, nullptr);
    ASSERT_EQ(gzwrite(out, bad.data(), static_cast<unsigned>(bad.size())), static_cast<int>(bad.size()));
    gzclose(out);
  }
  for (const std::filesystem::path& path : {xml, gz}) {
    try {
      (void)WalkingMap::load(path);
      ADD_FAILURE() << path << " loaded";
    } catch (const InputError& e) {
      EXPECT_EQ(e.line(), line) << e.what();
      EXPECT_NE(std::string(e.what()).find("1e308"), std::string::npos) << e.what();
    }
  }
  // Tag values that merely contain "lat" or "lon" words are not coordinates.
  std::string fine = crossXml();
  const std::size_t tag = fine.find("<tag k=\"name\" v=\"Café Central\"/>");
  ASSERT_NE(tag, std::string::npos);
  fine.insert(tag, "<tag k=\"note\" v=\"flat lon = 'x'\"/>");
  EXPECT_NO_THROW((void)WalkingMap::load(writeText(dir, "fine.osm", fine)));
}

}  // namespace
}  // namespace hnav::directions
