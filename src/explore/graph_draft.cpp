#include "hnav/explore/graph_draft.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include "hnav/core/distance_transform.hpp"
#include "hnav/core/error.hpp"
#include "hnav/core/grid_search.hpp"

namespace hnav::explore {

bool GraphDraftOptions::isValid(std::string* error) const {
  // Spacing and coverage below 0.1 m would put a node on nearly every cell: a room-scale graph is wanted.
  return checkRange(robot_radius_m, 0.0, 100.0, "robot_radius_m", error) &&
         checkRange(spacing_m, 0.1, 1e4, "spacing_m", error) && checkRange(coverage_m, 0.1, 1e4, "coverage_m", error) &&
         checkRange(min_clearance_m, 0.0, 100.0, "min_clearance_m", error) &&
         checkRange(min_contact_cells, 1, 1e6, "min_contact_cells", error);
}

TopoMetricGraph draftGraph(const OccupancyGrid& map, const GraphDraftOptions& options) {
  std::string error;
  if (!options.isValid(&error)) throw InputError("graph draft options", error);
  const double res = map.resolution();
  const GridMask obstacles = map.obstacleMask();
  const Grid2D<float> clearance = euclideanDistanceTransform(obstacles);  // cells
  GridMask open(map.width(), map.height(), 0);
  for (std::size_t i = 0; i < open.size(); ++i) open[i] = clearance[i] * res > options.robot_radius_m ? 1 : 0;

  // The largest connected region of the robot's free space.
  Grid2D<int> region(map.width(), map.height(), -1);
  int best_region = -1;
  std::size_t best_size = 0;
  std::vector<Cell> stack;
  for (std::size_t i = 0; i < open.size(); ++i) {
    if (!open[i] || region[i] >= 0) continue;
    // 4-connected flood fill of one region.
    std::size_t size = 0;
    region[i] = static_cast<int>(i);
    stack.assign(1, open.cellOf(i));
    while (!stack.empty()) {
      const Cell c = stack.back();
      stack.pop_back();
      ++size;
      for (const Cell& n : {Cell{c.x + 1, c.y}, Cell{c.x - 1, c.y}, Cell{c.x, c.y + 1}, Cell{c.x, c.y - 1}}) {
        if (open.inBounds(n) && open[n] && region[n] < 0) {
          region[n] = static_cast<int>(i);
          stack.push_back(n);
        }
      }
    }
    if (size > best_size) best_size = size, best_region = static_cast<int>(i);
  }
  if (best_region < 0) throw InputError("map", "no free space a robot of the given radius fits in");
  GridMask reach(map.width(), map.height(), 0);
  for (std::size_t i = 0; i < reach.size(); ++i) reach[i] = region[i] == best_region ? 1 : 0;

  // Clearance maxima, highest first, thinned: a new node keeps max(spacing, 2 · its clearance) from the others.
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < reach.size(); ++i) {
    if (reach[i] && clearance[i] * res >= options.min_clearance_m) order.push_back(i);
  }
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return clearance[a] > clearance[b]; });
  std::vector<Cell> nodes;
  std::vector<double> keep_off;  // metres, per node
  for (const std::size_t i : order) {
    const Cell c = reach.cellOf(i);
    const double r = std::max(options.spacing_m, 2.0 * clearance[i] * res);
    bool far = true;
    for (std::size_t k = 0; k < nodes.size() && far; ++k) {
      const double d = std::hypot(c.x - nodes[k].x, c.y - nodes[k].y) * res;
      far = d >= std::max(r, keep_off[k]);
    }
    if (far) nodes.push_back(c), keep_off.push_back(r);
  }
  // Geodesic k-centre: add the farthest reachable cell until every cell is within coverage_m of a node.
  Grid2D<int> label;
  Grid2D<double> field;
  while (true) {
    field = gridDijkstra(reach, nodes, &label);
    std::size_t farthest = 0;
    double worst = -1.0;
    for (std::size_t i = 0; i < field.size(); ++i) {
      if (reach[i] && std::isfinite(field[i]) && field[i] > worst) worst = field[i], farthest = i;
    }
    if (nodes.empty() && worst < 0) {  // no clearance maximum qualified: start anywhere in the region
      nodes.push_back(reach.cellOf(static_cast<std::size_t>(best_region)));
      continue;
    }
    if (worst * res <= options.coverage_m) break;
    nodes.push_back(reach.cellOf(farthest));
  }
  // Edges where two regions touch along enough cells.
  std::map<std::pair<int, int>, int> contact;
  for (int y = 0; y + 1 < map.height(); ++y) {
    for (int x = 0; x + 1 < map.width(); ++x) {
      const int a = label(x, y);
      if (a < 0) continue;
      for (const Cell& n : {Cell{x + 1, y}, Cell{x, y + 1}}) {
        const int b = label[n];
        if (b >= 0 && b != a) ++contact[{std::min(a, b), std::max(a, b)}];
      }
    }
  }
  TopoMetricGraph graph;
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    graph.addNode({static_cast<int>(k), map.cellToWorld(nodes[k]), NodeLabel::kExplore, ""});
  }
  for (const auto& [pair, cells] : contact) {
    if (cells >= options.min_contact_cells) graph.addEdge(pair.first, pair.second);
  }
  return graph;
}

}  // namespace hnav::explore
