#pragma once
/// @file
/// `hnav_explore`: a drop-in for explore_lite (m-explore) that explores with hnav's strategies. It reads the
/// costmap (nav_msgs/OccupancyGrid + map_msgs/OccupancyGridUpdate), takes the robot pose from tf, decides at
/// planner_frequency (Explorer: the simulator's DecisionCycle and ExplorationStrategy) and sends each new goal
/// to move_base. It stops only when no reachable frontier is left, and then says so on `~status` and in the log.
/// ROS glue only (C++17, see explorer.hpp): every decision is the library's.

#include <optional>
#include <string>

#include <actionlib/client/simple_action_client.h>
#include <map_msgs/OccupancyGridUpdate.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include "explorer.hpp"

namespace hnav::ros_node {

/// Reads the private parameters (explore_lite's names plus strategy, graph_file, robot_radius, tour_scale,
/// return_to_start, seed); throws hnav::InputError("~<param>", …) for a value of the wrong type.
ExplorerSettings readSettings(const ros::NodeHandle& private_nh);

/// The node: subscriptions, the decision timer, move_base goals and what it publishes.
class ExploreNode {
 public:
  /// Validates the settings and loads the graph (hnav::InputError when bad), then starts listening.
  ExploreNode(ros::NodeHandle nh, ros::NodeHandle private_nh, const ExplorerSettings& settings);

 private:
  struct Pose {
    Point2 position;
    double yaw_rad = 0.0;
  };
  void onMap(const nav_msgs::OccupancyGrid::ConstPtr& msg);
  void onMapUpdate(const map_msgs::OccupancyGridUpdate::ConstPtr& msg);
  void onTimer(const ros::TimerEvent& event);
  void onGoalDone(const actionlib::SimpleClientGoalState& state);
  std::optional<Pose> robotPose();
  void sendGoal(const Point2& goal);
  void finish(const Pose& pose);
  void publishStatus(const std::string& json);

  ros::NodeHandle nh_, private_nh_;
  ExplorerSettings settings_;
  Explorer explorer_;
  std::string global_frame_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  actionlib::SimpleActionClient<move_base_msgs::MoveBaseAction> move_base_;
  ros::Subscriber map_sub_, update_sub_;
  ros::Publisher status_pub_, frontiers_pub_, graph_pub_, tour_pub_;
  ros::Timer timer_;
  ros::Time start_time_;
  Point2 start_position_;
  std::optional<Point2> goal_;   // the goal move_base is working on
  int goals_sent_ = 0, cycles_ = 0, aborted_ = 0, published_tour_ = -1;
  long maps_received_ = 0;       // costmaps and updates applied (in ~status: what a decision saw)
  double cycle_ms_sum_ = 0.0, cycle_ms_max_ = 0.0;
  double map_ms_ = 0.0;          // time spent applying costmaps since the last ~status, milliseconds
  bool started_ = false, finished_ = false;
};

}  // namespace hnav::ros_node
