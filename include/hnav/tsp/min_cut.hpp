#pragma once
/// @file
/// Minimum cuts of undirected weighted graphs, used to separate subtour-elimination constraints exactly.

#include <vector>

namespace hnav::tsp {

/// An undirected edge with a non-negative weight.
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

/// Stoer–Wagner global minimum cut of a graph on nodes 0..n-1 (n ≥ 2; parallel edges add up). Also appends to
/// *phase_cuts (when given) every "cut of the phase" with value < threshold — many violated subtour cuts from
/// one run. Runs in O(n³) on a dense matrix.
Cut stoerWagner(int n, const std::vector<WeightedEdge>& edges, double threshold = 0.0,
                std::vector<Cut>* phase_cuts = nullptr);

/// Connected components (as sorted node lists) of the graph formed by edges with weight > min_weight.
std::vector<std::vector<int>> connectedComponents(int n, const std::vector<WeightedEdge>& edges,
                                                  double min_weight = 0.0);

}  // namespace hnav::tsp
