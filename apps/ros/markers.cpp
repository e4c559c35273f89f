#include "markers.hpp"

namespace hnav::ros_node {
namespace {

visualization_msgs::Marker marker(const std::string& frame, const ros::Time& stamp, const std::string& ns, int id,
                                  int type) {
  visualization_msgs::Marker m;
  m.header.frame_id = frame;
  m.header.stamp = stamp;
  m.ns = ns;
  m.id = id;
  m.type = type;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.0;
  m.color.a = 1.0f;
  return m;
}

geometry_msgs::Point point(const Point2& p) {
  geometry_msgs::Point out;
  out.x = p.x;
  out.y = p.y;
  return out;
}

void setColor(visualization_msgs::Marker& m, float r, float g, float b) {
  m.color.r = r;
  m.color.g = g;
  m.color.b = b;
}

}  // namespace

visualization_msgs::MarkerArray frontierMarkers(const CycleResult& cycle, const std::string& frame,
                                                const ros::Time& stamp) {
  visualization_msgs::MarkerArray out;
  visualization_msgs::Marker clear = marker(frame, stamp, "frontiers", 0, visualization_msgs::Marker::CUBE);
  clear.action = visualization_msgs::Marker::DELETEALL;
  out.markers.push_back(clear);
  int id = 0;
  for (std::size_t i = 0; i < cycle.frontiers.size(); ++i) {
    const bool chosen = static_cast<int>(i) == cycle.chosen;
    const float green = chosen ? 0.8f : 0.2f, blue = chosen ? 0.0f : 1.0f;
    visualization_msgs::Marker cells = marker(frame, stamp, "frontiers", ++id, visualization_msgs::Marker::POINTS);
    cells.scale.x = cells.scale.y = 0.05;
    setColor(cells, 0.0f, green, blue);
    for (const Point2& c : cycle.frontiers[i]) cells.points.push_back(point(c));
    out.markers.push_back(cells);
    visualization_msgs::Marker goal = marker(frame, stamp, "frontier_goals", ++id, visualization_msgs::Marker::SPHERE);
    goal.pose.position = point(cycle.frontier_goals[i]);
    goal.scale.x = goal.scale.y = goal.scale.z = chosen ? 0.3 : 0.15;
    setColor(goal, 0.0f, green, blue);
    out.markers.push_back(goal);
  }
  return out;
}

visualization_msgs::MarkerArray graphMarkers(const GraphDrawing& graph, const std::string& frame,
                                             const ros::Time& stamp) {
  visualization_msgs::MarkerArray out;
  for (const bool explore_nodes : {true, false}) {
    visualization_msgs::Marker nodes =
        marker(frame, stamp, "graph_nodes", explore_nodes ? 0 : 1, visualization_msgs::Marker::SPHERE_LIST);
    nodes.scale.x = nodes.scale.y = nodes.scale.z = 0.35;
    if (explore_nodes) {
      setColor(nodes, 1.0f, 0.55f, 0.0f);
    } else {
      setColor(nodes, 0.5f, 0.5f, 0.5f);
    }
    for (std::size_t v = 0; v < graph.nodes.size(); ++v) {
      if (graph.explore[v] == explore_nodes) nodes.points.push_back(point(graph.nodes[v]));
    }
    out.markers.push_back(nodes);
  }
  visualization_msgs::Marker edges = marker(frame, stamp, "graph_edges", 0, visualization_msgs::Marker::LINE_LIST);
  edges.scale.x = 0.05;
  setColor(edges, 1.0f, 0.55f, 0.0f);
  for (const auto& [a, b] : graph.edges) {
    edges.points.push_back(point(graph.nodes[a]));
    edges.points.push_back(point(graph.nodes[b]));
  }
  out.markers.push_back(edges);
  return out;
}

nav_msgs::Path tourPath(const std::vector<Point2>& walk, const std::string& frame, const ros::Time& stamp) {
  nav_msgs::Path path;
  path.header.frame_id = frame;
  path.header.stamp = stamp;
  for (const Point2& p : walk) {
    geometry_msgs::PoseStamped pose;
    pose.header = path.header;
    pose.pose.position = point(p);
    pose.pose.orientation.w = 1.0;
    path.poses.push_back(pose);
  }
  return path;
}

}  // namespace hnav::ros_node
