// Tests for hnav/core/graph.hpp: every algorithm is checked against Floyd–Warshall, written here independently.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "hnav/core/error.hpp"
#include "hnav/core/graph.hpp"

namespace hnav {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
using Matrix = std::vector<std::vector<double>>;

/// Reference all-pairs distances, O(n³).
Matrix floydWarshall(const Graph& graph) {
  const auto n = static_cast<std::size_t>(graph.numNodes());
  Matrix d(n, std::vector<double>(n, kInf));
  for (std::size_t u = 0; u < n; ++u) {
    d[u][u] = 0.0;
    for (const Edge& e : graph.neighbors(static_cast<int>(u))) {
      d[u][static_cast<std::size_t>(e.to)] = std::min(d[u][static_cast<std::size_t>(e.to)], e.weight);
    }
  }
  for (std::size_t k = 0; k < n; ++k) {
    for (std::size_t i = 0; i < n; ++i) {
      if (d[i][k] == kInf) continue;
      for (std::size_t j = 0; j < n; ++j) {
        if (d[k][j] < kInf && d[i][k] + d[k][j] < d[i][j]) d[i][j] = d[i][k] + d[k][j];
      }
    }
  }
  return d;
}

/// A random directed graph with non-negative weights in [0, 10).
Graph randomGraph(std::mt19937& rng, int n, double edge_probability) {
  Graph graph(n);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int u = 0; u < n; ++u) {
    for (int v = 0; v < n; ++v) {
      if (unit(rng) < edge_probability) graph.addEdge(u, v, 10.0 * unit(rng));
    }
  }
  return graph;
}

/// A random graph with many negative edges but no negative cycle: w(u, v) = base ≥ 0 + φ(v) − φ(u), so every
/// cycle weighs the sum of its non-negative bases.
Graph randomGraphWithNegativeEdges(std::mt19937& rng, int n, double edge_probability) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<double> phi(static_cast<std::size_t>(n));
  for (double& p : phi) p = 20.0 * unit(rng);
  Graph graph(n);
  for (int u = 0; u < n; ++u) {
    for (int v = 0; v < n; ++v) {
      if (unit(rng) < edge_probability) {
        graph.addEdge(u, v, 5.0 * unit(rng) + phi[static_cast<std::size_t>(v)] - phi[static_cast<std::size_t>(u)]);
      }
    }
  }
  return graph;
}

/// Weight of the lightest edge u → v, +inf when there is none.
double edgeWeight(const Graph& graph, int u, int v) {
  double best = kInf;
  for (const Edge& e : graph.neighbors(u)) {
    if (e.to == v) best = std::min(best, e.weight);
  }
  return best;
}

/// Checks that `path` is a walk along existing edges from `from` to `to` of total weight `length`.
void expectPathOfLength(const Graph& graph, const std::vector<int>& path, int from, int to, double length) {
  ASSERT_FALSE(path.empty());
  EXPECT_EQ(path.front(), from);
  EXPECT_EQ(path.back(), to);
  double sum = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const double w = edgeWeight(graph, path[i - 1], path[i]);
    ASSERT_LT(w, kInf) << "no edge " << path[i - 1] << " -> " << path[i];
    sum += w;
  }
  EXPECT_NEAR(sum, length, 1e-9 * std::max(1.0, std::abs(length)));
}

TEST(GraphBasics, CountsEdgesAndListsNeighbours) {
  Graph graph(3);
  EXPECT_EQ(graph.numNodes(), 3);
  graph.addEdge(0, 1, 2.5);
  graph.addUndirectedEdge(1, 2, 1.0);
  graph.addEdge(2, 2, 0.0);  // self-loop
  EXPECT_EQ(graph.numEdges(), 4U);
  ASSERT_EQ(graph.neighbors(0).size(), 1U);
  EXPECT_EQ(graph.neighbors(0)[0].to, 1);
  EXPECT_DOUBLE_EQ(graph.neighbors(0)[0].weight, 2.5);
  EXPECT_EQ(graph.neighbors(1).size(), 1U);
  EXPECT_EQ(graph.neighbors(2).size(), 2U);
  EXPECT_FALSE(graph.hasNegativeWeights());
  EXPECT_EQ(graph.addNode(), 3);
  EXPECT_EQ(graph.numNodes(), 4);
  EXPECT_TRUE(graph.neighbors(3).empty());
  graph.addEdge(3, 0, -1.0);
  EXPECT_TRUE(graph.hasNegativeWeights());
}

TEST(GraphBasics, RejectsBadNodesAndWeights) {
  Graph graph(2);
  EXPECT_THROW(graph.addEdge(0, 2, 1.0), std::logic_error);
  EXPECT_THROW(graph.addEdge(-1, 0, 1.0), std::logic_error);
  EXPECT_THROW(graph.addEdge(0, 1, std::nan("")), hnav::InputError);
  EXPECT_THROW(graph.addEdge(0, 1, kInf), hnav::InputError);
  EXPECT_THROW(graph.addUndirectedEdge(0, 5, 1.0), std::logic_error);
  EXPECT_THROW(graph.addUndirectedEdge(0, 1, std::nan("")), hnav::InputError);
  EXPECT_EQ(graph.numEdges(), 0U);  // failed calls add nothing
  EXPECT_THROW(static_cast<void>(graph.neighbors(2)), std::logic_error);
  EXPECT_THROW(Graph(-1), std::logic_error);
}

TEST(GraphDijkstra, SmallGraphByHand) {
  // 0 -1-> 1 -1-> 2, and a direct 0 -5-> 2; node 3 is unreachable.
  Graph graph(4);
  graph.addEdge(0, 1, 1.0);
  graph.addEdge(1, 2, 1.0);
  graph.addEdge(0, 2, 5.0);
  graph.addEdge(3, 0, 1.0);
  const ShortestPaths sp = dijkstra(graph, 0);
  EXPECT_DOUBLE_EQ(sp.distance[2], 2.0);
  EXPECT_EQ(sp.pathTo(2), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(sp.pathTo(0), (std::vector<int>{0}));
  EXPECT_EQ(sp.predecessor[0], -1);
  EXPECT_FALSE(sp.reachable(3));
  EXPECT_EQ(sp.distance[3], kInf);
  EXPECT_TRUE(sp.pathTo(3).empty());
  EXPECT_EQ(sp.source[3], -1);
  EXPECT_EQ(sp.source[2], 0);
  EXPECT_THROW(static_cast<void>(sp.pathTo(4)), std::logic_error);
}

TEST(GraphDijkstra, RejectsNegativeWeightsAndUnknownSources) {
  Graph graph(2);
  graph.addEdge(0, 1, -0.5);
  EXPECT_THROW(dijkstra(graph, 0), hnav::InputError);
  Graph ok(2);
  EXPECT_THROW(dijkstra(ok, 2), std::logic_error);
  const std::vector<int> sources = {0, -1};
  EXPECT_THROW(dijkstra(ok, sources), std::logic_error);
}

TEST(GraphDijkstra, MatchesFloydWarshallOnRandomGraphs) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    const int n = 1 + trial * 3;
    const Graph graph = randomGraph(rng, n, trial % 2 == 0 ? 0.1 : 0.3);
    const Matrix reference = floydWarshall(graph);
    for (int s = 0; s < n; ++s) {
      const ShortestPaths sp = dijkstra(graph, s);
      for (int v = 0; v < n; ++v) {
        const double expected = reference[static_cast<std::size_t>(s)][static_cast<std::size_t>(v)];
        if (expected == kInf) {
          EXPECT_FALSE(sp.reachable(v));
          EXPECT_EQ(sp.source[static_cast<std::size_t>(v)], -1);
        } else {
          EXPECT_NEAR(sp.distance[static_cast<std::size_t>(v)], expected, 1e-9);
          EXPECT_EQ(sp.source[static_cast<std::size_t>(v)], s);
          expectPathOfLength(graph, sp.pathTo(v), s, v, expected);
        }
      }
    }
  }
}

TEST(GraphDijkstra, MultiSourceLabelsTheNearestSource) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 10; ++trial) {
    const int n = 40;
    const Graph graph = randomGraph(rng, n, 0.08);
    const Matrix reference = floydWarshall(graph);
    std::vector<int> sources = {3, 17, 29, 3};  // duplicate on purpose
    if (trial % 3 == 0) sources.push_back(static_cast<int>(rng() % n));
    const ShortestPaths sp = dijkstra(graph, sources);
    for (int v = 0; v < n; ++v) {
      double nearest = kInf;
      const auto uv = static_cast<std::size_t>(v);
      for (int s : sources) nearest = std::min(nearest, reference[static_cast<std::size_t>(s)][uv]);
      if (nearest == kInf) {
        EXPECT_FALSE(sp.reachable(v));
        EXPECT_EQ(sp.source[uv], -1);
        continue;
      }
      EXPECT_NEAR(sp.distance[uv], nearest, 1e-9);
      const int label = sp.source[uv];
      ASSERT_NE(std::find(sources.begin(), sources.end(), label), sources.end());
      // The labelled source really is (one of) the nearest, and the path starts there.
      EXPECT_NEAR(reference[static_cast<std::size_t>(label)][uv], nearest, 1e-9);
      expectPathOfLength(graph, sp.pathTo(v), label, v, nearest);
    }
    for (int s : sources) EXPECT_EQ(sp.source[static_cast<std::size_t>(s)], s);
  }
}

TEST(GraphDijkstra, NoSourcesReachNothing) {
  const Graph graph(3);
  const ShortestPaths sp = dijkstra(graph, std::span<const int>{});
  for (int v = 0; v < 3; ++v) EXPECT_FALSE(sp.reachable(v));
}

TEST(GraphBellmanFord, HandlesNegativeEdgesAndFindsReachableCycles) {
  std::mt19937 rng(3);
  int graphs_with_negative_edges = 0;
  for (int trial = 0; trial < 10; ++trial) {
    const int n = 5 + 3 * trial;
    const Graph graph = randomGraphWithNegativeEdges(rng, n, 0.2);
    graphs_with_negative_edges += graph.hasNegativeWeights() ? 1 : 0;
    const Matrix reference = floydWarshall(graph);
    for (int s = 0; s < n; s += 3) {
      const ShortestPaths sp = bellmanFord(graph, s);
      for (int v = 0; v < n; ++v) {
        const double expected = reference[static_cast<std::size_t>(s)][static_cast<std::size_t>(v)];
        if (expected == kInf) {
          EXPECT_FALSE(sp.reachable(v));
        } else {
          EXPECT_NEAR(sp.distance[static_cast<std::size_t>(v)], expected, 1e-9);
          expectPathOfLength(graph, sp.pathTo(v), s, v, expected);
        }
      }
    }
  }
  EXPECT_GE(graphs_with_negative_edges, 8);
  // A negative cycle 1 -> 2 -> 1 reachable from 0, and not reachable from 3.
  Graph cyclic(4);
  cyclic.addEdge(0, 1, 1.0);
  cyclic.addEdge(1, 2, -2.0);
  cyclic.addEdge(2, 1, 1.0);
  cyclic.addEdge(3, 0, 1.0);
  EXPECT_THROW(bellmanFord(cyclic, 0), InputError);
  Graph side(4);
  side.addEdge(1, 2, -2.0);
  side.addEdge(2, 1, 1.0);
  side.addEdge(0, 3, 1.0);
  EXPECT_NO_THROW(bellmanFord(side, 0));
}

TEST(GraphAStar, EqualsDijkstraWithAdmissibleHeuristics) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 15; ++trial) {
    // Nodes in the unit square; edge weights at least the Euclidean distance, so it is an admissible heuristic.
    const int n = 60;
    std::vector<std::pair<double, double>> xy(static_cast<std::size_t>(n));
    for (auto& p : xy) p = {unit(rng), unit(rng)};
    auto euclid = [&](int a, int b) {
      return std::hypot(xy[static_cast<std::size_t>(a)].first - xy[static_cast<std::size_t>(b)].first,
                        xy[static_cast<std::size_t>(a)].second - xy[static_cast<std::size_t>(b)].second);
    };
    Graph graph(n);
    for (int u = 0; u < n; ++u) {
      for (int v = 0; v < n; ++v) {
        if (u != v && euclid(u, v) < 0.25) graph.addEdge(u, v, euclid(u, v) * (1.0 + unit(rng)));
      }
    }
    const Matrix reference = floydWarshall(graph);
    for (int query = 0; query < 20; ++query) {
      const int s = static_cast<int>(rng() % n);
      const int t = static_cast<int>(rng() % n);
      const double expected = reference[static_cast<std::size_t>(s)][static_cast<std::size_t>(t)];
      // Consistent (Euclidean), none, and admissible-but-inconsistent (random fraction of the true distance).
      std::vector<double> fraction(static_cast<std::size_t>(n));
      for (double& f : fraction) f = unit(rng);
      const std::vector<std::function<double(int)>> heuristics = {
          [&](int v) { return euclid(v, t); },
          {},
          [&](int v) {
            const double d = reference[static_cast<std::size_t>(v)][static_cast<std::size_t>(t)];
            return d == kInf ? 1e6 : d * fraction[static_cast<std::size_t>(v)];
          }};
      for (const auto& h : heuristics) {
        const auto path = aStar(graph, s, t, h);
        if (expected == kInf) {
          EXPECT_FALSE(path.has_value());
          continue;
        }
        ASSERT_TRUE(path.has_value());
        EXPECT_NEAR(path->length, expected, 1e-9);
        expectPathOfLength(graph, path->nodes, s, t, expected);
      }
    }
  }
}

TEST(GraphAStar, RejectsBadInput) {
  Graph graph(3);
  graph.addEdge(0, 1, 1.0);
  EXPECT_THROW(aStar(graph, 0, 3, {}), std::logic_error);
  EXPECT_THROW(aStar(graph, 0, 1, [](int) { return -1.0; }), std::logic_error);
  EXPECT_THROW(aStar(graph, 0, 1, [](int) { return std::nan(""); }), std::logic_error);
  EXPECT_FALSE(aStar(graph, 0, 2, {}).has_value());
  const auto same = aStar(graph, 2, 2, {});
  ASSERT_TRUE(same.has_value());
  EXPECT_EQ(same->nodes, std::vector<int>{2});
  EXPECT_EQ(same->length, 0.0);
  graph.addEdge(1, 2, -1.0);
  EXPECT_THROW(aStar(graph, 0, 2, {}), hnav::InputError);
}

void expectJohnsonMatches(const Graph& graph, const Matrix& reference) {
  const AllPairsShortestPaths all = johnsonAllPairs(graph);
  const int n = graph.numNodes();
  ASSERT_EQ(all.distance.rows(), n);
  ASSERT_EQ(all.distance.cols(), n);
  for (int u = 0; u < n; ++u) {
    for (int v = 0; v < n; ++v) {
      const double expected = reference[static_cast<std::size_t>(u)][static_cast<std::size_t>(v)];
      if (expected == kInf) {
        EXPECT_FALSE(all.reachable(u, v));
        EXPECT_TRUE(all.path(u, v).empty());
      } else {
        EXPECT_NEAR(all.distance(u, v), expected, 1e-9) << u << " -> " << v;
        expectPathOfLength(graph, all.path(u, v), u, v, expected);
      }
    }
  }
}

TEST(GraphJohnson, EqualsDijkstraFromEveryNode) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 12; ++trial) {
    const int n = 2 + trial * 4;
    const Graph graph = randomGraph(rng, n, 0.15);
    const AllPairsShortestPaths all = johnsonAllPairs(graph);
    for (int u = 0; u < n; ++u) {
      const ShortestPaths sp = dijkstra(graph, u);
      for (int v = 0; v < n; ++v) {
        EXPECT_DOUBLE_EQ(all.distance(u, v), sp.distance[static_cast<std::size_t>(v)]);
      }
    }
    expectJohnsonMatches(graph, floydWarshall(graph));
  }
}

TEST(GraphJohnson, HandlesNegativeEdgesLikeBellmanFord) {
  std::mt19937 rng(8);
  int graphs_with_negative_edges = 0;
  for (int trial = 0; trial < 12; ++trial) {
    const int n = 3 + trial * 4;
    const Graph graph = randomGraphWithNegativeEdges(rng, n, trial % 2 == 0 ? 0.1 : 0.4);
    graphs_with_negative_edges += graph.hasNegativeWeights() ? 1 : 0;
    const AllPairsShortestPaths all = johnsonAllPairs(graph);
    for (int u = 0; u < n; ++u) {
      const ShortestPaths sp = bellmanFord(graph, u);
      for (int v = 0; v < n; ++v) {
        if (sp.reachable(v)) {
          EXPECT_NEAR(all.distance(u, v), sp.distance[static_cast<std::size_t>(v)], 1e-9);
        } else {
          EXPECT_FALSE(all.reachable(u, v));
        }
      }
    }
    expectJohnsonMatches(graph, floydWarshall(graph));
  }
  EXPECT_GE(graphs_with_negative_edges, 10);  // the reweighting path really ran
}

TEST(GraphJohnson, DetectsNegativeCycles) {
  Graph graph(5);
  graph.addEdge(0, 1, 2.0);
  graph.addEdge(1, 2, 3.0);
  graph.addEdge(2, 3, -4.0);
  graph.addEdge(3, 1, 0.5);  // 1 -> 2 -> 3 -> 1 weighs -0.5
  graph.addEdge(4, 0, 1.0);
  try {
    johnsonAllPairs(graph);
    FAIL() << "negative cycle not detected";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "graph");
    EXPECT_NE(std::string(e.what()).find("negative cycle"), std::string::npos);
  }
  Graph loop(1);
  loop.addEdge(0, 0, -1e-3);
  EXPECT_THROW(johnsonAllPairs(loop), InputError);
  // Zero-weight cycles are fine.
  Graph zero(2);
  zero.addEdge(0, 1, -1.0);
  zero.addEdge(1, 0, 1.0);
  const AllPairsShortestPaths all = johnsonAllPairs(zero);
  EXPECT_NEAR(all.distance(0, 1), -1.0, 1e-12);
  EXPECT_NEAR(all.distance(1, 0), 1.0, 1e-12);
  EXPECT_EQ(all.distance(0, 0), 0.0);
}

TEST(GraphJohnson, EmptyGraph) {
  const AllPairsShortestPaths all = johnsonAllPairs(Graph{});
  EXPECT_EQ(all.distance.size(), 0);
}

/// Reference components by BFS over the undirected view, as canonical partitions (same label ⇔ same component).
std::vector<int> bfsComponents(const Graph& graph) {
  const auto n = static_cast<std::size_t>(graph.numNodes());
  std::vector<std::vector<int>> undirected(n);
  for (int u = 0; u < graph.numNodes(); ++u) {
    for (const Edge& e : graph.neighbors(u)) {
      undirected[static_cast<std::size_t>(u)].push_back(e.to);
      undirected[static_cast<std::size_t>(e.to)].push_back(u);
    }
  }
  std::vector<int> label(n, -1);
  int next = 0;
  for (std::size_t s = 0; s < n; ++s) {
    if (label[s] != -1) continue;
    std::queue<int> queue;
    queue.push(static_cast<int>(s));
    label[s] = next;
    while (!queue.empty()) {
      const int u = queue.front();
      queue.pop();
      for (int v : undirected[static_cast<std::size_t>(u)]) {
        if (label[static_cast<std::size_t>(v)] == -1) {
          label[static_cast<std::size_t>(v)] = next;
          queue.push(v);
        }
      }
    }
    ++next;
  }
  return label;
}

TEST(GraphComponents, SmallGraphByHand) {
  Graph graph(6);
  graph.addEdge(1, 0, 1.0);  // directed, but components ignore direction
  graph.addEdge(3, 4, 1.0);
  graph.addUndirectedEdge(4, 5, 1.0);
  EXPECT_EQ(connectedComponents(graph), (std::vector<int>{0, 0, 1, 2, 2, 2}));
  EXPECT_EQ(countComponents(graph), 3);
  EXPECT_EQ(countComponents(Graph{}), 0);
  EXPECT_EQ(countComponents(Graph(4)), 4);
}

TEST(GraphComponents, MatchBreadthFirstSearch) {
  std::mt19937 rng(13);
  for (int trial = 0; trial < 20; ++trial) {
    const int n = 1 + trial * 10;
    const Graph graph = randomGraph(rng, n, 1.2 / n);
    // BFS labels components in order of lowest node id, as connectedComponents promises.
    const std::vector<int> expected = bfsComponents(graph);
    EXPECT_EQ(connectedComponents(graph), expected);
    EXPECT_EQ(countComponents(graph), *std::max_element(expected.begin(), expected.end()) + 1);
  }
}

}  // namespace
}  // namespace hnav
