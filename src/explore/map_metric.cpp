#include "hnav/explore/map_metric.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "hnav/core/distance_transform.hpp"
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

GridMask sketchBand(const TopoMetricGraph& sketch, const OccupancyGrid& geometry, int factor, int coarse_width,
                    int coarse_height, double band_m) {
  if (!(band_m > 0.0) || factor < 1) throw std::logic_error("sketchBand: band or factor");
  GridMask drawn(coarse_width, coarse_height, 0);
  const double res = geometry.resolution();
  const auto mark = [&](const Eigen::Vector2d& p) {
    const Cell fine = geometry.worldToCellUnchecked(p);
    const Cell c{fine.x / factor, fine.y / factor};
    if (fine.x >= 0 && fine.y >= 0 && drawn.inBounds(c)) drawn(c.x, c.y) = 1;
  };
  for (const GraphNode& node : sketch.nodes()) mark(node.position);
  for (const GraphEdge& e : sketch.edges()) {
    const Eigen::Vector2d a = sketch.nodes()[e.a].position, b = sketch.nodes()[e.b].position;
    const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / res)));  // one sample per fine cell
    for (int i = 0; i <= steps; ++i) mark(a + (b - a) * (static_cast<double>(i) / steps));
  }
  return inflateObstacles(drawn, band_m / (res * factor));
}

bool coarseCellObserved(const LogOddsMap& map, int cx, int cy, int factor) {
  for (int y = cy * factor; y < std::min(map.height(), cy * factor + factor); ++y) {
    for (int x = cx * factor; x < std::min(map.width(), cx * factor + factor); ++x) {
      if (!map.isUnknown({x, y})) return true;
    }
  }
  return false;
}

void closeUnknownOutsideBand(GridMask& open, const LogOddsMap& map, const GridMask& band, int factor) {
  if (open.width() != band.width() || open.height() != band.height() || factor < 1) {
    throw std::logic_error("closeUnknownOutsideBand: sizes");
  }
  for (int cy = 0; cy < open.height(); ++cy) {
    for (int cx = 0; cx < open.width(); ++cx) {
      if (band(cx, cy) == 0 && open(cx, cy) != 0 && !coarseCellObserved(map, cx, cy, factor)) open(cx, cy) = 0;
    }
  }
}

}  // namespace hnav::explore
