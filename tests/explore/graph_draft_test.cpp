// Drafting graphs from maps, and the shipped Intel lab graph against its map.

#include <gtest/gtest.h>

#include <filesystem>

#include "hnav/core/error.hpp"
#include "hnav/core/floor_plan.hpp"
#include "hnav/core/io.hpp"
#include "hnav/explore/graph_draft.hpp"
#include "test_support.hpp"

namespace hnav::explore {
namespace {

TEST(GraphDraft, CoversAFloorPlanWithAConnectedGraph) {
  FloorPlanOptions fo;
  fo.resolution = 0.1;
  fo.seed = 3;
  const FloorPlan plan = generateFloorPlan(fo);
  GraphDraftOptions o;
  const TopoMetricGraph g = draftGraph(plan.map, o);
  EXPECT_TRUE(g.exploreNodesConnected());
  EXPECT_GE(g.numNodes(), static_cast<int>(plan.rooms.size()) / 2);
  for (const GraphNode& n : g.nodes()) {
    const auto c = plan.map.worldToCell(n.position);
    ASSERT_TRUE(c);
    EXPECT_TRUE(plan.map.isFree(*c));
  }
  // Most rooms hold a node.
  int rooms_with_node = 0;
  for (const FloorPlanRoom& r : plan.rooms) {
    for (const GraphNode& n : g.nodes()) {
      if (r.bounds.contains(n.position)) {
        ++rooms_with_node;
        break;
      }
    }
  }
  EXPECT_GE(rooms_with_node, static_cast<int>(plan.rooms.size() * 3 / 4));
  o.spacing_m = -1.0;
  EXPECT_THROW(draftGraph(plan.map, o), InputError);
}

TEST(GraphDraft, ShippedIntelGraphFitsItsMap) {
  const auto map_file = findDataFile("maps/intel.yaml");
  if (!map_file) GTEST_SKIP() << "skipped: maps/intel.yaml not found";
  const auto graph_file =
      std::filesystem::path(__FILE__).parent_path().parent_path().parent_path() / "data/graphs/intel.graph.yaml";
  const OccupancyGrid map = loadMap(*map_file);
  const TopoMetricGraph g = loadTopoMetricGraph(graph_file, &map);
  EXPECT_GE(g.numNodes(), 60);
  EXPECT_LE(g.numNodes(), 70);
  for (const GraphNode& n : g.nodes()) EXPECT_TRUE(map.isFree(*map.worldToCell(n.position))) << n.id;
}

}  // namespace
}  // namespace hnav::explore
