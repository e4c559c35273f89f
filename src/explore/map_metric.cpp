#include "hnav/explore/map_metric.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "hnav/core/grid_search.hpp"

namespace hnav::explore {

Eigen::MatrixXd mapNodeDistances(const GridMask& open, const std::vector<Cell>& node_cells,
                                 const std::vector<int>& sources, double cell_m) {
  const int n = static_cast<int>(node_cells.size());
  Eigen::MatrixXd out = Eigen::MatrixXd::Constant(n, n, std::numeric_limits<double>::infinity());
  GridSearcher searcher(open);
  for (const int a : sources) {
    if (a < 0 || a >= n) throw std::logic_error("mapNodeDistances: source index outside the nodes");
    if (!searcher.traversable(node_cells[a])) continue;
    const Cell source[1] = {node_cells[a]};
    searcher.computeField(source);
    for (int b = 0; b < n; ++b) {
      const double d = searcher.fieldDistance(node_cells[b]) * cell_m;
      // Both directions: b's row is searched only when b is a source too, and then gives the same length.
      out(a, b) = std::min(out(a, b), d);
      out(b, a) = std::min(out(b, a), d);
    }
  }
  return out;
}

TopoMetricGraph mapMetricGraph(const TopoMetricGraph& sketch, const Eigen::MatrixXd& map_distance,
                               double sketch_factor) {
  const int n = sketch.numNodes();
  if (map_distance.rows() != n || map_distance.cols() != n) {
    throw std::logic_error("mapMetricGraph: distance matrix does not match the graph");
  }
  if (!(sketch_factor == 0.0 || sketch_factor >= 1.0)) throw std::logic_error("mapMetricGraph: sketch factor");
  TopoMetricGraph out;
  for (const GraphNode& node : sketch.nodes()) out.addNode(node);
  const AllPairsShortestPaths drawn =
      sketch_factor > 0.0 ? sketch.completeToClique() : AllPairsShortestPaths{};
  for (int a = 0; a < n; ++a) {
    for (int b = a + 1; b < n; ++b) {
      const double map_m = map_distance(a, b);
      if (!std::isfinite(map_m)) continue;
      double length = map_m;
      // The person's way, but never shorter than the map allows nor longer than factor times the map's way.
      if (sketch_factor > 0.0 && drawn.reachable(a, b)) {
        length = std::max(map_m, std::min(drawn.distance(a, b), sketch_factor * map_m));
      }
      out.addEdge(a, b, length);
    }
  }
  for (const GraphEdge& e : sketch.edges()) {
    if (!std::isfinite(map_distance(e.a, e.b))) out.addEdge(e.a, e.b, e.length_m);
  }
  return out;
}

}  // namespace hnav::explore
