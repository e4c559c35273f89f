#include "hnav/explore/sketch.hpp"

#include <algorithm>
#include <map>
#include <random>
#include <set>

#include "hnav/core/error.hpp"
#include "hnav/core/occupancy_grid.hpp"

namespace hnav::explore {

bool SketchOptions::isValid(std::string* why) const {
  return checkRange(position_sigma_m, 0.0, 100.0, "position_sigma_m", why) &&
         checkRange(missing_edge_probability, 0.0, 1.0, "missing_edge_probability", why) &&
         checkRange(extra_edge_probability, 0.0, 1.0, "extra_edge_probability", why) &&
         checkRange(extra_edge_max_m, 0.0, 100.0, "extra_edge_max_m", why, true) &&
         checkRange(front_depth_m, 0.0, 100.0, "front_depth_m", why, true) &&
         checkRange(merge_m, 0.0, 100.0, "merge_m", why, true);
}

namespace {

// Builds the careful sketch: nodes per room and per corridor place, edges as a person draws them.
class IdealSketcher {
 public:
  IdealSketcher(const FloorPlan& plan, const SketchOptions& o) : plan_(plan), o_(o) {
    for (std::size_t i = 0; i < plan.rooms.size(); ++i) index_[plan.rooms[i].id] = static_cast<int>(i);
    node_of_room_.assign(plan.rooms.size(), -1);
    corridor_nodes_.resize(plan.rooms.size());
  }

  TopoMetricGraph build() {
    for (std::size_t i = 0; i < plan_.rooms.size(); ++i) {
      const FloorPlanRoom& r = plan_.rooms[i];
      if (!r.corridor) node_of_room_[i] = addNode(r.center(), r.name);
    }
    addJunctions();
    for (const FloorPlanDoor& d : plan_.doors) addDoor(d);
    for (std::size_t i = 0; i < plan_.rooms.size(); ++i) chainCorridor(i);
    for (const auto& [a, b] : edges_) graph_.addEdge(a, b);
    return std::move(graph_);
  }

 private:
  int addNode(const Eigen::Vector2d& p, const std::string& name) {
    return graph_.addNode({graph_.numNodes(), p, NodeLabel::kExplore, name});
  }
  void addEdge(int a, int b) {
    if (a != b) edges_.insert({std::min(a, b), std::max(a, b)});
  }

  // Where corridors overlap (corners of a ring, a wing meeting the spine), one node for all of them.
  void addJunctions() {
    for (std::size_t i = 0; i < plan_.rooms.size(); ++i) {
      for (std::size_t j = i + 1; j < plan_.rooms.size(); ++j) {
        const FloorPlanRoom &a = plan_.rooms[i], &b = plan_.rooms[j];
        if (!a.corridor || !b.corridor || !a.bounds.intersects(b.bounds)) continue;
        const Eigen::AlignedBox2d both = a.bounds.intersection(b.bounds);
        if (both.isEmpty() || both.volume() <= 0.0) continue;
        const int v = nodeInCorridor(i, both.center(), "junction");
        if (std::find(corridor_nodes_[j].begin(), corridor_nodes_[j].end(), v) == corridor_nodes_[j].end()) {
          corridor_nodes_[j].push_back(v);
        }
      }
    }
  }

  // The node of corridor `c` near p: an existing one within merge_m, else a new one.
  int nodeInCorridor(std::size_t c, const Eigen::Vector2d& p, const std::string& what) {
    for (const int v : corridor_nodes_[c]) {
      if ((graph_.nodes()[static_cast<std::size_t>(v)].position - p).norm() < o_.merge_m) return v;
    }
    const int v = addNode(p, what + " in " + plan_.rooms[c].name);
    corridor_nodes_[c].push_back(v);
    return v;
  }

  // The place a person marks in front of a door, inside corridor `c`.
  Eigen::Vector2d frontOf(const FloorPlanDoor& d, std::size_t c) const {
    const Eigen::AlignedBox2d& b = plan_.rooms[c].bounds;
    Eigen::Vector2d p = d.position;
    for (int axis = 0; axis < 2; ++axis) {
      const double depth = std::min(o_.front_depth_m, 0.5 * b.sizes()(axis));
      if (p(axis) < b.min()(axis)) p(axis) = b.min()(axis) + depth;
      else if (p(axis) > b.max()(axis)) p(axis) = b.max()(axis) - depth;
    }
    return p;
  }

  void addDoor(const FloorPlanDoor& d) {
    const auto ia = index_.find(d.room_a), ib = index_.find(d.room_b);
    if (ia == index_.end() || ib == index_.end()) return;
    const std::size_t a = static_cast<std::size_t>(ia->second), b = static_cast<std::size_t>(ib->second);
    const bool ca = plan_.rooms[a].corridor, cb = plan_.rooms[b].corridor;
    if (!ca && !cb) return addEdge(node_of_room_[a], node_of_room_[b]);
    const int va = ca ? nodeInCorridor(a, frontOf(d, a), "door") : node_of_room_[a];
    const int vb = cb ? nodeInCorridor(b, frontOf(d, b), "door") : node_of_room_[b];
    addEdge(va, vb);
  }

  // Consecutive nodes of a corridor along its long axis.
  void chainCorridor(std::size_t c) {
    std::vector<int>& nodes = corridor_nodes_[c];
    const Eigen::Vector2d size = plan_.rooms[c].bounds.sizes();
    const int axis = size.x() >= size.y() ? 0 : 1;
    std::sort(nodes.begin(), nodes.end(), [&](int u, int v) {
      return graph_.nodes()[static_cast<std::size_t>(u)].position(axis) < graph_.nodes()[static_cast<std::size_t>(v)].position(axis);
    });
    for (std::size_t k = 1; k < nodes.size(); ++k) addEdge(nodes[k - 1], nodes[k]);
  }

  const FloorPlan& plan_;
  const SketchOptions& o_;
  std::map<int, int> index_;
  std::vector<int> node_of_room_;
  std::vector<std::vector<int>> corridor_nodes_;
  std::set<std::pair<int, int>> edges_;
  TopoMetricGraph graph_;
};

// True when the explore-nodes stay connected using only the edges not marked removed.
bool connectedWithout(const TopoMetricGraph& graph, const std::vector<std::pair<int, int>>& edges,
                      const std::vector<bool>& removed) {
  TopoMetricGraph g;
  for (const GraphNode& n : graph.nodes()) g.addNode(n);
  for (std::size_t e = 0; e < edges.size(); ++e) {
    if (!removed[e]) g.addEdge(edges[e].first, edges[e].second);
  }
  return g.exploreNodesConnected();
}

}  // namespace

TopoMetricGraph idealSketch(const FloorPlan& plan, const SketchOptions& options) {
  requireValid(options, "sketch options");
  return IdealSketcher(plan, options).build();
}

TopoMetricGraph sketchGraph(const TopoMetricGraph& graph, const OccupancyGrid& map, const SketchOptions& options,
                            std::uint64_t seed) {
  requireValid(options, "sketch options");
  std::mt19937_64 rng(seed * 0xD1B54A32D192ED03ull + 5);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::uniform_real_distribution<double> coin(0.0, 1.0);
  const Eigen::Vector2d lo = map.cellToWorld({0, 0});
  const Eigen::Vector2d hi = map.cellToWorld({map.width() - 1, map.height() - 1});
  TopoMetricGraph out;
  for (GraphNode n : graph.nodes()) {
    const Eigen::Vector2d step(noise(rng), noise(rng));
    n.position = (n.position + options.position_sigma_m * step).cwiseMax(lo).cwiseMin(hi);
    out.addNode(n);
  }
  std::set<std::pair<int, int>> seen;
  std::vector<std::pair<int, int>> edges;
  for (const GraphEdge& e : graph.edges()) {
    const std::pair<int, int> key{std::min(e.a, e.b), std::max(e.a, e.b)};
    if (key.first != key.second && seen.insert(key).second) edges.push_back(key);
  }
  std::vector<bool> removed(edges.size(), false);
  for (std::size_t e = 0; e < edges.size(); ++e) {
    if (coin(rng) >= options.missing_edge_probability) continue;
    removed[e] = true;
    if (!connectedWithout(out, edges, removed)) removed[e] = false;  // a person never cuts the building in two
  }
  for (int v = 0; v < out.numNodes(); ++v) {
    if (coin(rng) >= options.extra_edge_probability) continue;
    std::vector<int> near;
    for (int u = 0; u < out.numNodes(); ++u) {
      const auto& p = out.nodes();
      if (u != v && !seen.count({std::min(u, v), std::max(u, v)}) &&
          (p[static_cast<std::size_t>(u)].position - p[static_cast<std::size_t>(v)].position).norm() <= options.extra_edge_max_m) {
        near.push_back(u);
      }
    }
    if (near.empty()) continue;
    const int u = near[std::uniform_int_distribution<std::size_t>(0, near.size() - 1)(rng)];
    seen.insert({std::min(u, v), std::max(u, v)});
    edges.emplace_back(std::min(u, v), std::max(u, v));
    removed.push_back(false);
  }
  for (std::size_t e = 0; e < edges.size(); ++e) {
    if (!removed[e]) out.addEdge(edges[e].first, edges[e].second);
  }
  return out;
}

}  // namespace hnav::explore
