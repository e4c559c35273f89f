#include "hnav/core/graph.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <queue>
#include <stdexcept>
#include <string>

#include "hnav/core/error.hpp"

namespace hnav {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// A Dijkstra heap entry with lazy deletion: `key` is the distance when pushed; stale entries are skipped.
struct QueueEntry {
  double key;
  int node;
};
struct EntryGreater {
  bool operator()(const QueueEntry& a, const QueueEntry& b) const noexcept {
    return a.key > b.key || (a.key == b.key && a.node > b.node);
  }
};

/// Dijkstra over `graph` (all weights ≥ 0) from `sources`, writing into distance/predecessor/source, which must
/// have numNodes() entries and are overwritten. `heap` is scratch space kept between runs (Johnson runs one per node).
void runDijkstra(const Graph& graph, std::span<const int> sources, std::vector<double>& distance,
                 std::vector<int>& predecessor, std::vector<int>& source, std::vector<QueueEntry>& heap) {
  std::fill(distance.begin(), distance.end(), kInf);
  std::fill(predecessor.begin(), predecessor.end(), -1);
  std::fill(source.begin(), source.end(), -1);
  heap.clear();
  const EntryGreater greater;
  for (int s : sources) {
    if (distance[static_cast<std::size_t>(s)] == 0.0) continue;  // duplicate source
    distance[static_cast<std::size_t>(s)] = 0.0;
    source[static_cast<std::size_t>(s)] = s;
    heap.push_back({0.0, s});
  }
  std::make_heap(heap.begin(), heap.end(), greater);
  while (!heap.empty()) {
    std::pop_heap(heap.begin(), heap.end(), greater);
    const QueueEntry top = heap.back();
    heap.pop_back();
    const auto u = static_cast<std::size_t>(top.node);
    if (top.key > distance[u]) continue;  // stale entry
    for (const Edge& e : graph.neighbors(top.node)) {
      const double candidate = top.key + e.weight;
      const auto v = static_cast<std::size_t>(e.to);
      if (candidate < distance[v]) {
        distance[v] = candidate;
        predecessor[v] = top.node;
        source[v] = source[u];
        heap.push_back({candidate, e.to});
        std::push_heap(heap.begin(), heap.end(), greater);
      }
    }
  }
}

void checkNodeId(const Graph& graph, int v, const char* what) {
  if (!graph.isNode(v)) {
    throw std::logic_error(std::string(what) + ": node " + std::to_string(v) + " is not in the graph (" +
                                std::to_string(graph.numNodes()) + " nodes)");
  }
}

void requireNonNegative(const Graph& graph, const char* what) {
  if (graph.hasNegativeWeights()) {
    throw InputError("graph", std::string(what) + ": the graph has a negative edge weight");
  }
}

/// Relaxes every edge out of a node with finite distance once; true when some distance decreased.
bool relaxAllEdges(const Graph& graph, std::vector<double>& distance, std::vector<int>* predecessor) {
  bool changed = false;
  for (int u = 0; u < graph.numNodes(); ++u) {
    const double du = distance[static_cast<std::size_t>(u)];
    if (du == kInf) continue;
    for (const Edge& e : graph.neighbors(u)) {
      const double candidate = du + e.weight;
      if (candidate < distance[static_cast<std::size_t>(e.to)]) {
        distance[static_cast<std::size_t>(e.to)] = candidate;
        if (predecessor != nullptr) (*predecessor)[static_cast<std::size_t>(e.to)] = u;
        changed = true;
      }
    }
  }
  return changed;
}

/// Runs Bellman–Ford passes from the given initial distances until nothing changes. With n nodes, n − 1 passes
/// settle every shortest path (the all-zero start of Johnson already counts as the virtual source's pass), so a
/// change in pass n proves a negative cycle.
void bellmanFordPasses(const Graph& graph, std::vector<double>& distance, std::vector<int>* predecessor) {
  const int n = graph.numNodes();
  for (int pass = 1; pass <= n; ++pass) {
    if (!relaxAllEdges(graph, distance, predecessor)) return;
    if (pass == n) {
      throw InputError("graph", "negative cycle: edge weights around some cycle sum to less than zero, so "
                                "shortest paths are undefined");
    }
  }
}

}  // namespace

// ---------------------------------------------------------------------------------------------------- Graph

Graph::Graph(int num_nodes) {
  if (num_nodes < 0) throw std::logic_error("Graph: negative node count " + std::to_string(num_nodes));
  adjacency_.resize(static_cast<std::size_t>(num_nodes));
}

int Graph::addNode() {
  adjacency_.emplace_back();
  return numNodes() - 1;
}

void Graph::checkNode(int u, const char* what) const { checkNodeId(*this, u, what); }

void Graph::addEdge(int u, int v, double w) {
  checkNode(u, "Graph::addEdge");
  checkNode(v, "Graph::addEdge");
  if (!std::isfinite(w)) {
    throw InputError("graph", "Graph::addEdge: weight of edge " + std::to_string(u) + " -> " +
                                std::to_string(v) + " is not finite");
  }
  adjacency_[static_cast<std::size_t>(u)].push_back(Edge{v, w});
  ++num_edges_;
  min_weight_ = std::min(min_weight_, w);
}

void Graph::addUndirectedEdge(int u, int v, double w) {
  // Validate both before adding either, so a failed call leaves the graph unchanged.
  checkNode(u, "Graph::addUndirectedEdge");
  checkNode(v, "Graph::addUndirectedEdge");
  if (!std::isfinite(w)) throw InputError("graph", "Graph::addUndirectedEdge: weight is not finite");
  addEdge(u, v, w);
  addEdge(v, u, w);
}

std::span<const Edge> Graph::neighbors(int u) const {
  checkNode(u, "Graph::neighbors");
  return adjacency_[static_cast<std::size_t>(u)];
}

// -------------------------------------------------------------------------------------------- ShortestPaths

bool ShortestPaths::reachable(int v) const {
  if (v < 0 || static_cast<std::size_t>(v) >= distance.size()) {
    throw std::logic_error("ShortestPaths: node " + std::to_string(v) + " out of range");
  }
  return distance[static_cast<std::size_t>(v)] < kInf;
}

std::vector<int> ShortestPaths::pathTo(int v) const {
  if (!reachable(v)) return {};
  std::vector<int> path;
  for (int u = v; u != -1; u = predecessor[static_cast<std::size_t>(u)]) {
    path.push_back(u);
    if (path.size() > distance.size()) throw std::logic_error("ShortestPaths::pathTo: predecessor cycle");
  }
  std::reverse(path.begin(), path.end());
  return path;
}

// ------------------------------------------------------------------------------------------ Single/multi

ShortestPaths dijkstra(const Graph& graph, int source) {
  const int sources[] = {source};
  return dijkstra(graph, std::span<const int>(sources));
}

ShortestPaths dijkstra(const Graph& graph, std::span<const int> sources) {
  for (int s : sources) checkNodeId(graph, s, "dijkstra");
  requireNonNegative(graph, "dijkstra");
  const auto n = static_cast<std::size_t>(graph.numNodes());
  ShortestPaths result{std::vector<double>(n), std::vector<int>(n), std::vector<int>(n)};
  std::vector<QueueEntry> heap;
  runDijkstra(graph, sources, result.distance, result.predecessor, result.source, heap);
  return result;
}

ShortestPaths bellmanFord(const Graph& graph, int source) {
  checkNodeId(graph, source, "bellmanFord");
  const auto n = static_cast<std::size_t>(graph.numNodes());
  ShortestPaths result{std::vector<double>(n, kInf), std::vector<int>(n, -1), std::vector<int>(n, -1)};
  result.distance[static_cast<std::size_t>(source)] = 0.0;
  bellmanFordPasses(graph, result.distance, &result.predecessor);
  for (std::size_t v = 0; v < n; ++v) {
    if (result.distance[v] < kInf) result.source[v] = source;
  }
  return result;
}

// --------------------------------------------------------------------------------------------------- A*

std::optional<GraphPath> aStar(const Graph& graph, int s, int t, const std::function<double(int)>& heuristic) {
  checkNodeId(graph, s, "aStar");
  checkNodeId(graph, t, "aStar");
  requireNonNegative(graph, "aStar");
  const auto n = static_cast<std::size_t>(graph.numNodes());
  std::vector<double> g(n, kInf);
  std::vector<double> h(n, -1.0);  // cached heuristic, -1 = not evaluated yet
  std::vector<int> parent(n, -1);
  auto estimate = [&](int v) {
    double& hv = h[static_cast<std::size_t>(v)];
    if (hv < 0.0) {
      hv = heuristic ? heuristic(v) : 0.0;
      if (!(hv >= 0.0)) {
        throw std::logic_error("aStar: heuristic of node " + std::to_string(v) + " is negative or NaN");
      }
    }
    return hv;
  };
  // Entries carry f = g + h; an entry is stale when its g no longer matches (re-opening keeps the search exact for
  // admissible but inconsistent heuristics).
  struct AStarEntry {
    double f;
    double g;
    int node;
  };
  auto greater = [](const AStarEntry& a, const AStarEntry& b) {
    if (a.f != b.f) return a.f > b.f;
    if (a.g != b.g) return a.g < b.g;  // prefer deeper nodes among equal f
    return a.node > b.node;
  };
  std::priority_queue<AStarEntry, std::vector<AStarEntry>, decltype(greater)> open(greater);
  g[static_cast<std::size_t>(s)] = 0.0;
  open.push({estimate(s), 0.0, s});
  while (!open.empty()) {
    const AStarEntry top = open.top();
    open.pop();
    if (top.g > g[static_cast<std::size_t>(top.node)]) continue;
    if (top.node == t) {
      GraphPath path;
      path.length = top.g;
      for (int v = t; v != -1; v = parent[static_cast<std::size_t>(v)]) path.nodes.push_back(v);
      std::reverse(path.nodes.begin(), path.nodes.end());
      return path;
    }
    for (const Edge& e : graph.neighbors(top.node)) {
      const double candidate = top.g + e.weight;
      if (candidate < g[static_cast<std::size_t>(e.to)]) {
        g[static_cast<std::size_t>(e.to)] = candidate;
        parent[static_cast<std::size_t>(e.to)] = top.node;
        open.push({candidate + estimate(e.to), candidate, e.to});
      }
    }
  }
  return std::nullopt;
}

// ------------------------------------------------------------------------------------------------ Johnson

std::vector<int> AllPairsShortestPaths::path(int u, int v) const {
  const auto n = static_cast<int>(distance.rows());
  if (u < 0 || v < 0 || u >= n || v >= n) {
    throw std::logic_error("AllPairsShortestPaths::path: node out of range");
  }
  if (!reachable(u, v)) return {};
  std::vector<int> nodes;
  for (int w = v; w != -1; w = predecessor(u, w)) {
    nodes.push_back(w);
    if (w == u) break;
    if (nodes.size() > static_cast<std::size_t>(n)) throw std::logic_error("AllPairsShortestPaths: cycle");
  }
  std::reverse(nodes.begin(), nodes.end());
  return nodes;
}

AllPairsShortestPaths johnsonAllPairs(const Graph& graph) {
  const int n = graph.numNodes();
  const auto un = static_cast<std::size_t>(n);

  // Potentials h: shortest distance from a virtual source joined to every node by a 0-weight edge.
  std::vector<double> potential(un, 0.0);
  const Graph* search_graph = &graph;
  Graph reweighted;
  if (graph.hasNegativeWeights()) {
    bellmanFordPasses(graph, potential, nullptr);
    reweighted = Graph(n);
    for (int u = 0; u < n; ++u) {
      for (const Edge& e : graph.neighbors(u)) {
        // Non-negative in exact arithmetic; clamp the rounding error.
        const double w = e.weight + potential[static_cast<std::size_t>(u)] - potential[static_cast<std::size_t>(e.to)];
        reweighted.addEdge(u, e.to, std::max(0.0, w));
      }
    }
    search_graph = &reweighted;
  }

  AllPairsShortestPaths result{Eigen::MatrixXd::Constant(n, n, kInf), Eigen::MatrixXi::Constant(n, n, -1)};
  std::vector<double> distance(un);
  std::vector<int> predecessor(un);
  std::vector<int> source(un);
  std::vector<QueueEntry> heap;
  for (int u = 0; u < n; ++u) {
    const int sources[] = {u};
    runDijkstra(*search_graph, sources, distance, predecessor, source, heap);
    const double hu = potential[static_cast<std::size_t>(u)];
    for (int v = 0; v < n; ++v) {
      const double d = distance[static_cast<std::size_t>(v)];
      if (d == kInf) continue;
      result.distance(u, v) = v == u ? 0.0 : d - hu + potential[static_cast<std::size_t>(v)];
      result.predecessor(u, v) = predecessor[static_cast<std::size_t>(v)];
    }
  }
  return result;
}

// ------------------------------------------------------------------------------------------- Components

std::vector<int> connectedComponents(const Graph& graph) {
  const auto n = static_cast<std::size_t>(graph.numNodes());
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<int> size(n, 1);
  auto find = [&](int v) {
    while (parent[static_cast<std::size_t>(v)] != v) {
      int& p = parent[static_cast<std::size_t>(v)];
      p = parent[static_cast<std::size_t>(p)];  // path halving
      v = p;
    }
    return v;
  };
  for (int u = 0; u < graph.numNodes(); ++u) {
    for (const Edge& e : graph.neighbors(u)) {
      int a = find(u);
      int b = find(e.to);
      if (a == b) continue;
      if (size[static_cast<std::size_t>(a)] < size[static_cast<std::size_t>(b)]) std::swap(a, b);
      parent[static_cast<std::size_t>(b)] = a;
      size[static_cast<std::size_t>(a)] += size[static_cast<std::size_t>(b)];
    }
  }
  std::vector<int> root_label(n, -1);
  std::vector<int> label(n);
  int next = 0;
  for (int v = 0; v < graph.numNodes(); ++v) {
    int& rl = root_label[static_cast<std::size_t>(find(v))];
    if (rl == -1) rl = next++;
    label[static_cast<std::size_t>(v)] = rl;
  }
  return label;
}

int countComponents(const Graph& graph) {
  const std::vector<int> label = connectedComponents(graph);
  return label.empty() ? 0 : *std::max_element(label.begin(), label.end()) + 1;
}

}  // namespace hnav
