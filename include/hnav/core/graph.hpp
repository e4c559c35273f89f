#pragma once
/// @file
/// Weighted directed graphs and shortest paths on them: Dijkstra (single and multi-source), A*, Bellman–Ford,
/// Johnson's all-pairs shortest paths and connected components. Node ids are 0 … numNodes()-1; weights are in
/// whatever unit the caller uses (metres for the topo-metric graphs of ch. 3), and path lengths come back in it.

#include <cstddef>
#include <functional>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include <Eigen/Core>

namespace hnav {

/// One outgoing edge of a node: the head node and the edge's weight.
struct Edge {
  int to = 0;
  double weight = 0.0;
};

/// A weighted directed graph stored as adjacency lists. Parallel edges and self-loops are allowed.
class Graph {
 public:
  Graph() = default;
  /// A graph of `num_nodes` nodes and no edges. Throws std::logic_error for a negative count.
  explicit Graph(int num_nodes);

  /// Adds one node without edges and returns its id.
  int addNode();
  /// Adds the directed edge u → v of weight w. Throws std::logic_error for an unknown node, InputError for a
  /// non-finite weight (NaN, ±inf); negative weights are allowed (Dijkstra and A* reject them, Johnson does not).
  void addEdge(int u, int v, double w);
  /// Adds u → v and v → u, both of weight w (one call, two directed edges).
  void addUndirectedEdge(int u, int v, double w);

  int numNodes() const noexcept { return static_cast<int>(adjacency_.size()); }
  /// Number of directed edges (an undirected edge counts twice).
  std::size_t numEdges() const noexcept { return num_edges_; }
  /// The outgoing edges of u. Throws std::logic_error for an unknown node.
  std::span<const Edge> neighbors(int u) const;
  /// True when some edge has a negative weight.
  bool hasNegativeWeights() const noexcept { return min_weight_ < 0.0; }
  /// True when u is a node id of this graph.
  bool isNode(int u) const noexcept { return u >= 0 && u < numNodes(); }

 private:
  void checkNode(int u, const char* what) const;

  std::vector<std::vector<Edge>> adjacency_;
  std::size_t num_edges_ = 0;
  double min_weight_ = std::numeric_limits<double>::infinity();
};

/// The result of a single- or multi-source shortest-path search, one entry per node.
struct ShortestPaths {
  /// Length of the shortest path from the nearest source (graph weight units); +inf when unreachable.
  std::vector<double> distance;
  /// The node before v on its shortest path; -1 for sources and unreachable nodes.
  std::vector<int> predecessor;
  /// Which source's path reaches v (the source's node id, not its position in the list); -1 when unreachable.
  std::vector<int> source;

  /// The nodes of the shortest path from source[v] to v, both included; empty when v is unreachable.
  /// Throws std::logic_error for an out-of-range v.
  std::vector<int> pathTo(int v) const;
  /// True when some source reaches v. Throws std::logic_error for an out-of-range v.
  bool reachable(int v) const;
};

/// Dijkstra's algorithm from one source. Throws std::logic_error for an unknown source, InputError("graph", …) when
/// the graph has a negative edge weight.
ShortestPaths dijkstra(const Graph& graph, int source);
/// Multi-source Dijkstra: every node gets its distance to the nearest of `sources` and, in `source`, which one
/// (equal distances go to the source whose search reaches the node first, deterministically). Duplicate sources
/// are fine; no sources leaves every node unreachable. Throws like the single-source version.
ShortestPaths dijkstra(const Graph& graph, std::span<const int> sources);

/// Bellman–Ford from one source; handles negative weights. Throws hnav::InputError("graph", "negative cycle …")
/// when a negative cycle is reachable from the source, std::logic_error for an unknown source. O(V·E).
ShortestPaths bellmanFord(const Graph& graph, int source);

/// A path through a graph: its nodes in order, first to last, and its length (graph weight units).
struct GraphPath {
  std::vector<int> nodes;
  double length = 0.0;
};

/// A* from s to t. `heuristic(v)` must not overestimate the remaining distance from v to t (admissible) and must
/// not be negative or NaN; the result is then a shortest path. An empty std::function means h ≡ 0 (Dijkstra).
/// Returns nullopt when t cannot be reached. Throws std::logic_error for unknown nodes or a negative/NaN heuristic
/// value, InputError("graph", …) for negative edge weights.
std::optional<GraphPath> aStar(const Graph& graph, int s, int t, const std::function<double(int)>& heuristic = {});

/// All-pairs shortest paths: distance(u, v) from u to v (+inf when unreachable, 0 on the diagonal) and
/// predecessor(u, v), the node before v on the shortest path from u (-1 when v == u or unreachable).
struct AllPairsShortestPaths {
  Eigen::MatrixXd distance;
  Eigen::MatrixXi predecessor;

  /// Nodes of the shortest path from u to v, both included; {u} when u == v; empty when unreachable.
  /// Throws std::logic_error for out-of-range nodes.
  std::vector<int> path(int u, int v) const;
  /// True when v can be reached from u.
  bool reachable(int u, int v) const { return distance(u, v) < std::numeric_limits<double>::infinity(); }
};

/// Johnson's algorithm: Bellman–Ford from a virtual source gives potentials h, edges are reweighted to
/// w + h(u) − h(v) ≥ 0, then Dijkstra runs from every node (skipping Bellman–Ford when no weight is negative).
/// O(V·E·log V). Throws hnav::InputError("graph", "negative cycle …") when the graph has a negative cycle.
AllPairsShortestPaths johnsonAllPairs(const Graph& graph);

/// Connected components with edges taken as undirected: label[v] in 0 … count-1, numbered in the order of each
/// component's lowest node id.
std::vector<int> connectedComponents(const Graph& graph);
/// Number of connected components (edges taken as undirected); 0 for an empty graph.
int countComponents(const Graph& graph);

}  // namespace hnav
