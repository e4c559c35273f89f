// Seeded mutation of the topo-metric graph YAML reader: each mutant loads into a valid graph (finite positions
// and lengths, known node indices) or throws InputError (tests/support/mutation.hpp).

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "hnav/core/floor_plan.hpp"
#include "hnav/explore/topo_metric_graph.hpp"
#include "mutation.hpp"
#include "test_support.hpp"

namespace hnav::explore {
namespace {

const char* kGraph =
    "# a corridor and two rooms\n"
    "nodes:\n"
    "  - {id: 0, x: 1.5, y: 1.25, label: explore, name: lab}\n"
    "  - {id: 5, x: 4.0, y: 1.0, label: explore}\n"
    "  - {id: 7, x: 4.0, y: 5.5, label: skip, name: \"store room\"}\n"
    "  - id: 9\n"
    "    x: 2.5e0\n"
    "    y: 3\n"
    "edges:\n"
    "  - {a: 0, b: 5}\n"
    "  - {a: 5, b: 7, length: 10}\n"
    "  - {a: 9, b: 0, length: 4.75}\n";

std::string graphProblem(const TopoMetricGraph& g) {
  if (g.numNodes() < 1) return "no nodes";
  for (const GraphNode& n : g.nodes()) {
    if (!n.position.allFinite()) return "non-finite node position";
  }
  for (const GraphEdge& e : g.edges()) {
    if (e.a < 0 || e.b < 0 || e.a >= g.numNodes() || e.b >= g.numNodes()) return "edge with an unknown node";
    if (!std::isfinite(e.length_m) || e.length_m < 0) return "edge length " + std::to_string(e.length_m);
  }
  return "";
}

TEST(GraphMutation, YamlReaderRejectsOrLoadsValidGraphs) {
  hnav::testing::TempDir dir;
  const auto path = dir / "g.graph.yaml";
  const int rejected = hnav::testing::expectInputErrorOrValid(kGraph, 500, 41, [&path](const std::string& bytes) {
    std::ofstream(path, std::ios::binary) << bytes;
    return graphProblem(loadTopoMetricGraph(path));
  });
  EXPECT_GT(rejected, 100);
}

TEST(GraphMutation, NodesCheckedAgainstTheirMap) {
  hnav::testing::TempDir dir;
  FloorPlanOptions o;
  o.width_m = 10, o.height_m = 8, o.min_room_m = 3, o.max_room_m = 6;
  const FloorPlan plan = generateFloorPlan(o);
  const auto path = dir / "g.graph.yaml";
  hnav::testing::expectInputErrorOrValid(kGraph, 200, 42, [&](const std::string& bytes) {
    std::ofstream(path, std::ios::binary) << bytes;
    const TopoMetricGraph g = loadTopoMetricGraph(path, &plan.map);
    for (const GraphNode& n : g.nodes()) {
      if (!plan.map.worldToCell(n.position)) return std::string("node outside its map");
    }
    return graphProblem(g);
  });
}

}  // namespace
}  // namespace hnav::explore
