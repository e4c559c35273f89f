#include "hnav/explore/topo_metric_graph.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "hnav/core/error.hpp"
#include "hnav/core/floor_plan.hpp"
#include "hnav/core/io.hpp"
#include "hnav/core/occupancy_grid.hpp"

namespace hnav::explore {

std::string toString(NodeLabel label) { return label == NodeLabel::kExplore ? "explore" : "skip"; }

int TopoMetricGraph::addNode(const GraphNode& node) {
  if (!std::isfinite(node.position.x()) || !std::isfinite(node.position.y())) {
    throw InputError("graph", "TopoMetricGraph::addNode: non-finite position");
  }
  if (indexOfId(node.id) >= 0) throw InputError("graph", "TopoMetricGraph::addNode: duplicate id");
  nodes_.push_back(node);
  return numNodes() - 1;
}

void TopoMetricGraph::addEdge(int a, int b, double length_m) {
  if (a < 0 || b < 0 || a >= numNodes() || b >= numNodes()) {
    throw std::logic_error("TopoMetricGraph::addEdge: unknown node index");
  }
  if (std::isnan(length_m)) throw InputError("graph", "TopoMetricGraph::addEdge: NaN length");
  const double length = length_m < 0.0 ? (nodes_[a].position - nodes_[b].position).norm() : length_m;
  edges_.push_back({a, b, length});
}

int TopoMetricGraph::removeEdge(int a, int b) {
  const auto before = edges_.size();
  std::erase_if(edges_, [&](const GraphEdge& e) { return (e.a == a && e.b == b) || (e.a == b && e.b == a); });
  return static_cast<int>(before - edges_.size());
}

void TopoMetricGraph::setPosition(int index, const Eigen::Vector2d& position) {
  if (index < 0 || index >= numNodes()) throw std::logic_error("TopoMetricGraph::setPosition: unknown node index");
  if (!std::isfinite(position.x()) || !std::isfinite(position.y())) {
    throw InputError("graph", "TopoMetricGraph::setPosition: non-finite position");
  }
  nodes_[static_cast<std::size_t>(index)].position = position;
}

int TopoMetricGraph::indexOfId(int id) const {
  for (int i = 0; i < numNodes(); ++i) {
    if (nodes_[i].id == id) return i;
  }
  return -1;
}

std::vector<int> TopoMetricGraph::exploreNodes() const {
  std::vector<int> out;
  for (int i = 0; i < numNodes(); ++i) {
    if (nodes_[i].label == NodeLabel::kExplore) out.push_back(i);
  }
  return out;
}

std::vector<Eigen::Vector2d> TopoMetricGraph::positions() const {
  std::vector<Eigen::Vector2d> out;
  for (const GraphNode& n : nodes_) out.push_back(n.position);
  return out;
}

std::vector<std::pair<int, int>> TopoMetricGraph::edgePairs() const {
  std::vector<std::pair<int, int>> out;
  for (const GraphEdge& e : edges_) out.emplace_back(e.a, e.b);
  return out;
}

Graph TopoMetricGraph::toGraph() const {
  Graph g(numNodes());
  for (const GraphEdge& e : edges_) g.addUndirectedEdge(e.a, e.b, e.length_m);
  return g;
}

AllPairsShortestPaths TopoMetricGraph::completeToClique() const { return johnsonAllPairs(toGraph()); }

bool TopoMetricGraph::exploreNodesConnected() const {
  const std::vector<int> explore = exploreNodes();
  if (explore.empty()) return true;
  const std::vector<int> component = connectedComponents(toGraph());
  for (const int v : explore) {
    if (component[v] != component[explore.front()]) return false;
  }
  return true;
}

namespace {

// Largest |x| or |y| of a node (metres): far beyond any building, small enough that lengths stay exact.
constexpr double kMaxCoordinate = 1e7;

// Reads the graph YAML with line numbers (yaml-cpp marks are 0-based).
class GraphReader {
 public:
  explicit GraphReader(std::filesystem::path path) : path_(std::move(path)), source_(path_.string()) {}

  TopoMetricGraph read(const OccupancyGrid* map) {
    const YAML::Node root = readYamlFile(path_);
    if (!root.IsMap()) fail(root, "expected a mapping with 'nodes' and 'edges'");
    const YAML::Node nodes = root["nodes"];
    if (!nodes) fail(root, "missing 'nodes'");
    if (!nodes.IsSequence() || nodes.size() == 0) fail(nodes, "'nodes' must be a non-empty list");
    TopoMetricGraph graph;
    for (const YAML::Node& n : nodes) {
      if (!n.IsMap()) fail(n, "a node must be a mapping {id, x, y, label}");
      GraphNode node;
      node.id = integer(n, "id");
      node.position = {number(n, "x"), number(n, "y")};
      if (!std::isfinite(node.position.x()) || !std::isfinite(node.position.y())) {
        fail(n, "node " + std::to_string(node.id) + " has a non-finite coordinate");
      }
      if (node.position.cwiseAbs().maxCoeff() > kMaxCoordinate) {
        fail(n, "node " + std::to_string(node.id) + " lies more than 1e7 m from the origin");
      }
      if (graph.indexOfId(node.id) >= 0) fail(n, "duplicate node id " + std::to_string(node.id));
      const std::string label = n["label"] ? scalar(n, "label") : "explore";
      if (label == "explore") node.label = NodeLabel::kExplore;
      else if (label == "skip") node.label = NodeLabel::kSkip;
      else fail(n["label"], "unknown label '" + label + "' (expected explore or skip)");
      if (n["name"]) node.name = scalar(n, "name");
      if (map != nullptr && !map->worldToCell(node.position)) {
        std::ostringstream s;
        s << "node " << node.id << " at (" << node.position.x() << ", " << node.position.y()
          << ") lies outside the map";
        fail(n, s.str());
      }
      graph.addNode(node);
    }
    const YAML::Node edges = root["edges"];
    if (edges && !edges.IsNull()) {
      if (!edges.IsSequence()) fail(edges, "'edges' must be a list");
      for (const YAML::Node& e : edges) {
        if (!e.IsMap()) fail(e, "an edge must be a mapping {a, b, length}");
        const int a = graph.indexOfId(integer(e, "a"));
        const int b = graph.indexOfId(integer(e, "b"));
        if (a < 0) fail(e, "edge names unknown node " + scalar(e, "a"));
        if (b < 0) fail(e, "edge names unknown node " + scalar(e, "b"));
        double length = -1.0;
        if (e["length"]) {
          length = number(e, "length");
          if (!(length >= 0.0 && length <= 4.0 * kMaxCoordinate)) {
            fail(e["length"], "edge length must be a finite non-negative number (at most 4e7 m), got " + scalar(e, "length"));
          }
        }
        graph.addEdge(a, b, length);
      }
    }
    if (!graph.exploreNodesConnected()) {
      fail(edges ? edges : root, "the explore-nodes are not connected by the edges");
    }
    return graph;
  }

 private:
  [[noreturn]] void fail(const YAML::Node& at, const std::string& detail) const {
    const int line = at.IsDefined() && at.Mark().line >= 0 ? at.Mark().line + 1 : 0;
    throw InputError(source_, detail, line);
  }
  std::string scalar(const YAML::Node& n, const char* key) const {
    const YAML::Node v = n[key];
    if (!v) fail(n, std::string("missing '") + key + "'");
    if (!v.IsScalar()) fail(v, std::string("'") + key + "' must be a scalar");
    return v.Scalar();
  }
  double number(const YAML::Node& n, const char* key) const {
    const std::string text = scalar(n, key);
    if (text == ".nan" || text == ".NaN" || text == "nan" || text == "NaN") return std::nan("");
    try {
      return n[key].as<double>();
    } catch (const YAML::Exception&) {
      fail(n[key], std::string("'") + key + "' is not a number: '" + text + "'");
    }
  }
  int integer(const YAML::Node& n, const char* key) const {
    const std::string text = scalar(n, key);
    try {
      return n[key].as<int>();
    } catch (const YAML::Exception&) {
      fail(n[key], std::string("'") + key + "' is not an integer: '" + text + "'");
    }
  }

  std::filesystem::path path_;
  std::string source_;
};

}  // namespace

TopoMetricGraph loadTopoMetricGraph(const std::filesystem::path& path, const OccupancyGrid* map) {
  return GraphReader(path).read(map);
}

void saveTopoMetricGraph(const TopoMetricGraph& graph, const std::filesystem::path& path) {
  std::ostringstream out;
  out.precision(10);
  out << "# topo-metric graph (docs/formats.md): positions and lengths in metres, map frame\nnodes:\n";
  for (const GraphNode& n : graph.nodes()) {
    out << "  - {id: " << n.id << ", x: " << n.position.x() << ", y: " << n.position.y()
        << ", label: " << toString(n.label);
    if (!n.name.empty()) out << ", name: \"" << n.name << "\"";
    out << "}\n";
  }
  out << "edges:\n";
  if (graph.edges().empty()) out << "  []\n";
  for (const GraphEdge& e : graph.edges()) {
    out << "  - {a: " << graph.nodes()[e.a].id << ", b: " << graph.nodes()[e.b].id << ", length: " << e.length_m
        << "}\n";
  }
  writeFileAtomic(path, out.str());
}

TopoMetricGraph graphFromFloorPlan(const FloorPlan& plan, bool door_nodes) {
  TopoMetricGraph graph;
  for (const FloorPlanRoom& room : plan.rooms) {
    graph.addNode({room.id, room.center(), NodeLabel::kExplore, room.name});
  }
  int next_id = 0;
  for (const FloorPlanRoom& room : plan.rooms) next_id = std::max(next_id, room.id + 1);
  std::map<std::pair<int, int>, double> room_edges;  // shortest way through any door between two rooms
  for (const FloorPlanDoor& door : plan.doors) {
    const int a = graph.indexOfId(door.room_a), b = graph.indexOfId(door.room_b);
    if (door_nodes) {
      const int d = graph.addNode({next_id, door.position, NodeLabel::kExplore, "door " + std::to_string(next_id)});
      ++next_id;
      graph.addEdge(a, d);
      graph.addEdge(d, b);
      continue;
    }
    const double length = (graph.nodes()[a].position - door.position).norm() +
                          (door.position - graph.nodes()[b].position).norm();
    const auto key = std::make_pair(std::min(a, b), std::max(a, b));
    const auto it = room_edges.find(key);
    if (it == room_edges.end() || length < it->second) room_edges[key] = length;
  }
  for (const auto& [key, length] : room_edges) graph.addEdge(key.first, key.second, length);
  return graph;
}

}  // namespace hnav::explore
