#pragma once
/// @file
/// Minimum cuts of undirected weighted graphs, used to separate subtour-elimination constraints exactly.

#include <vector>

namespace hnav::tsp {

/// An undirected edge with a non-negative weight. The functions below throw InputError for an edge whose ends are
/// not nodes 0..n-1 or whose weight is negative or not finite.
struct WeightedEdge {
  int u = 0;
  int v = 0;
  double weight = 0.0;
};

/// A cut: the nodes on one side and the total weight of edges crossing it.
struct Cut {
  std::vector<int> side;  ///< sorted node ids of one side (never empty, never all nodes)
  double value = 0.0;
};

/// Stoer–Wagner global minimum cut of a graph on nodes 0..n-1 (n ≥ 2, else InputError; parallel edges add up).
/// Also appends to *phase_cuts (when given) every "cut of the phase" with value < threshold — many violated
/// subtour cuts from one run. Runs in O(n³) on a dense matrix.
Cut stoerWagner(int n, const std::vector<WeightedEdge>& edges, double threshold = 0.0,
                std::vector<Cut>* phase_cuts = nullptr);

/// Connected components (as sorted node lists) of the graph formed by edges with weight > min_weight (n ≥ 0).
std::vector<std::vector<int>> connectedComponents(int n, const std::vector<WeightedEdge>& edges,
                                                  double min_weight = 0.0);

/// Throws InputError (source `what`) unless n ≥ min_nodes and every edge joins nodes 0..n-1 with a finite,
/// non-negative weight; the check behind the three functions of this header.
void checkWeightedGraph(const char* what, int n, const std::vector<WeightedEdge>& edges, int min_nodes);

}  // namespace hnav::tsp

namespace hnav::tsp {

/// A Gomory–Hu cut tree rooted at node 0: for every node i ≥ 1, the minimum i–parent[i] cut has weight value[i],
/// and removing tree edge (i, parent[i]) leaves the subtree of i as one side of such a cut.
struct CutTree {
  std::vector<int> parent;   ///< parent[0] = 0
  std::vector<double> value; ///< value[0] = 0
};

/// Gusfield's algorithm: n - 1 maximum flows (Dinic) on the undirected graph; n ≥ 1, else InputError.
CutTree gomoryHuTree(int n, const std::vector<WeightedEdge>& edges);

}  // namespace hnav::tsp
