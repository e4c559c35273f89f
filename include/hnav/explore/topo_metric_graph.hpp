#pragma once
/// @file
/// The user's background knowledge of ch. 3.3.1: a topo-metric graph G(V, E) of a building. Nodes are rooms,
/// corridor junctions and places in front of doors (positions in metres in the map frame, labelled explore or
/// skip); undirected edges are passages with a rough length in metres. Read from and written to the graph YAML
/// format of docs/formats.md.

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "hnav/core/graph.hpp"

namespace hnav {
class OccupancyGrid;
struct FloorPlan;
}  // namespace hnav

namespace hnav::explore {

/// The label A(v) of ch. 3.3.1: whether the region around a node is to be explored.
enum class NodeLabel { kExplore, kSkip };

/// "explore" or "skip".
std::string toString(NodeLabel label);

/// One node of the user's graph.
struct GraphNode {
  int id = 0;                 ///< the user's id (unique, any integer)
  Eigen::Vector2d position;   ///< metres, map frame
  NodeLabel label = NodeLabel::kExplore;
  std::string name;           ///< optional, for people
};

/// One undirected edge between nodes given by their indices (not ids) into nodes().
struct GraphEdge {
  int a = 0;
  int b = 0;
  double length_m = 0.0;  ///< user-given or the Euclidean distance between the nodes
};

/// A topo-metric graph: nodes with positions and labels, undirected edges with lengths (metres).
class TopoMetricGraph {
 public:
  /// Adds a node and returns its index. Throws InputError for a duplicate id or non-finite position.
  int addNode(const GraphNode& node);
  /// Adds the undirected edge between node indices a and b; a negative length means the Euclidean distance.
  /// Throws std::logic_error for unknown indices, InputError for a NaN length.
  void addEdge(int a, int b, double length_m = -1.0);
  /// Removes every edge between a and b (both directions); returns how many were removed.
  int removeEdge(int a, int b);
  /// Moves node `index` to `position` (metres), keeping its edges and their lengths (a sketched node re-anchored
  /// on the map). Throws std::logic_error for an unknown index, InputError for a non-finite position.
  void setPosition(int index, const Eigen::Vector2d& position);

  const std::vector<GraphNode>& nodes() const noexcept { return nodes_; }
  const std::vector<GraphEdge>& edges() const noexcept { return edges_; }
  int numNodes() const noexcept { return static_cast<int>(nodes_.size()); }
  /// Index of the node with this id, or -1.
  int indexOfId(int id) const;
  /// Indices of the explore-labelled nodes, ascending.
  std::vector<int> exploreNodes() const;
  /// Node positions in index order (for pictures).
  std::vector<Eigen::Vector2d> positions() const;
  /// Edges as index pairs (for pictures).
  std::vector<std::pair<int, int>> edgePairs() const;

  /// The graph as a core Graph (each edge in both directions, weight = length).
  Graph toGraph() const;
  /// Clique completion of ch. 3.3.2: all-pairs shortest paths by Johnson's algorithm.
  AllPairsShortestPaths completeToClique() const;
  /// True when all explore-nodes lie in one connected component (an empty set counts as connected).
  bool exploreNodesConnected() const;

 private:
  std::vector<GraphNode> nodes_;
  std::vector<GraphEdge> edges_;
};

/// Reads a graph YAML file (`nodes: [{id, x, y, label, name}]`, `edges: [{a, b, length}]`). When `map` is given,
/// every node must lie inside it. Throws InputError naming the file and line for: a missing or empty node list,
/// a missing or non-numeric field, duplicate ids, NaN/infinite coordinates, negative/NaN lengths, an unknown
/// label, an edge naming an unknown node, a node outside the map, and explore-nodes that are disconnected.
TopoMetricGraph loadTopoMetricGraph(const std::filesystem::path& path, const OccupancyGrid* map = nullptr);

/// Writes a graph in the same YAML format (atomically), with explicit edge lengths.
void saveTopoMetricGraph(const TopoMetricGraph& graph, const std::filesystem::path& path);

/// The graph a person would sketch for a generated floor plan: one explore-node per room (at its centre), and an
/// edge between rooms that share a door, as long as the way through the (shortest) door. With `door_nodes`, a
/// node in each door opening instead, joined to its two rooms.
TopoMetricGraph graphFromFloorPlan(const FloorPlan& plan, bool door_nodes = false);

}  // namespace hnav::explore
