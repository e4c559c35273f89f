#pragma once
/// @file
/// What the node shows in rviz: frontiers (the chosen one green, the rest blue, each goal a sphere), the user's
/// graph (explore-nodes orange, skip-nodes grey, edges as lines) and the tour as a nav_msgs/Path through the
/// nodes in walk order.

#include <string>

#include <nav_msgs/Path.h>
#include <ros/time.h>
#include <visualization_msgs/MarkerArray.h>

#include "explorer.hpp"

namespace hnav::ros_node {

/// One decision's candidates as markers (a DELETEALL first, so old frontiers vanish), in `frame`.
visualization_msgs::MarkerArray frontierMarkers(const CycleResult& cycle, const std::string& frame,
                                                const ros::Time& stamp);
/// The graph's nodes and edges as markers in `frame`.
visualization_msgs::MarkerArray graphMarkers(const GraphDrawing& graph, const std::string& frame,
                                             const ros::Time& stamp);
/// The tour's walk (node positions in order, revisits included) as a path in `frame`.
nav_msgs::Path tourPath(const std::vector<Point2>& walk, const std::string& frame, const ros::Time& stamp);

}  // namespace hnav::ros_node
