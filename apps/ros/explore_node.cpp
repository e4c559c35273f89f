#include "explore_node.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <type_traits>

#include <geometry_msgs/TransformStamped.h>
#include <nlohmann/json.hpp>
#include <std_msgs/String.h>

#include "hnav/core/error.hpp"
#include "markers.hpp"

namespace hnav::ros_node {
namespace {

// Reads an optional parameter into `value`; a parameter of the wrong type is an InputError naming it.
template <class T>
void readParam(const ros::NodeHandle& nh, const std::string& name, T& value) {
  if (nh.hasParam(name) && !nh.getParam(name, value)) {
    const char* expected = std::is_same<T, std::string>::value ? "a string"
                           : std::is_same<T, bool>::value      ? "true or false"
                                                               : "a number";
    throw InputError("~" + name, std::string("has the wrong type (expected ") + expected + ")");
  }
}

// nav_msgs stores the resolution as float32; its shortest 7-digit decimal is the value the map was made with
// (0.05, not 0.0500000007), which keeps cell sizes and the robot's disc exact.
double resolutionOf(float stored) {
  char text[32];
  std::snprintf(text, sizeof text, "%.7g", static_cast<double>(stored));
  return std::strtod(text, nullptr);
}

// CPU seconds of the calling thread (the decision's own work, whatever else the machine runs).
double threadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double yawOf(const geometry_msgs::Quaternion& q) {
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

}  // namespace

ExplorerSettings readSettings(const ros::NodeHandle& nh) {
  ExplorerSettings s;
  readParam(nh, "robot_base_frame", s.robot_base_frame);
  readParam(nh, "costmap_topic", s.costmap_topic);
  readParam(nh, "costmap_updates_topic", s.costmap_updates_topic);
  readParam(nh, "visualize", s.visualize);
  readParam(nh, "planner_frequency", s.planner_frequency_hz);
  readParam(nh, "transform_tolerance", s.transform_tolerance_s);
  readParam(nh, "progress_timeout", s.progress_timeout_s);
  readParam(nh, "potential_scale", s.potential_scale);
  readParam(nh, "orientation_scale", s.orientation_scale);
  readParam(nh, "gain_scale", s.gain_scale);
  readParam(nh, "tour_scale", s.tour_scale);
  readParam(nh, "min_frontier_size", s.min_frontier_size_m);
  readParam(nh, "robot_radius", s.robot_radius_m);
  readParam(nh, "strategy", s.strategy);
  readParam(nh, "graph_file", s.graph_file);
  readParam(nh, "return_to_start", s.return_to_start);
  int seed = static_cast<int>(s.seed);
  readParam(nh, "seed", seed);
  s.seed = seed;
  return s;
}

ExploreNode::ExploreNode(ros::NodeHandle nh, ros::NodeHandle private_nh, const ExplorerSettings& settings)
    : nh_(std::move(nh)), private_nh_(std::move(private_nh)), settings_(settings), explorer_(settings),
      tf_listener_(tf_buffer_), move_base_("move_base", true) {
  status_pub_ = private_nh_.advertise<std_msgs::String>("status", 10, true);
  frontiers_pub_ = private_nh_.advertise<visualization_msgs::MarkerArray>("frontiers", 2);
  graph_pub_ = private_nh_.advertise<visualization_msgs::MarkerArray>("graph", 1, true);
  tour_pub_ = private_nh_.advertise<nav_msgs::Path>("tour", 1, true);
  map_sub_ = nh_.subscribe(settings_.costmap_topic, 1, &ExploreNode::onMap, this);
  if (!settings_.costmap_updates_topic.empty()) {
    update_sub_ = nh_.subscribe(settings_.costmap_updates_topic, 100, &ExploreNode::onMapUpdate, this);
  }
  timer_ = nh_.createTimer(ros::Duration(1.0 / settings_.planner_frequency_hz), &ExploreNode::onTimer, this);
  publishStatus(R"({"state": "waiting", "reason": "no costmap, robot pose or move_base yet"})");
  ROS_INFO("hnav_explore: strategy %s, costmap %s, robot frame %s", settings_.strategy.c_str(),
           settings_.costmap_topic.c_str(), settings_.robot_base_frame.c_str());
}

void ExploreNode::onMap(const nav_msgs::OccupancyGrid::ConstPtr& msg) {
  const auto t0 = std::chrono::steady_clock::now();
  global_frame_ = msg->header.frame_id;
  const auto& info = msg->info;
  const GridGeometry g{static_cast<int>(info.width), static_cast<int>(info.height), resolutionOf(info.resolution),
                       info.origin.position.x, info.origin.position.y};
  if (explorer_.applyGrid(g, msg->data)) {
    ++maps_received_;
  } else {
    ROS_WARN_THROTTLE(5.0, "hnav_explore: ignoring an empty or inconsistent costmap");
  }
  map_ms_ += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

void ExploreNode::onMapUpdate(const map_msgs::OccupancyGridUpdate::ConstPtr& msg) {
  const auto t0 = std::chrono::steady_clock::now();
  if (explorer_.applyUpdate(msg->x, msg->y, static_cast<int>(msg->width), static_cast<int>(msg->height),
                            msg->data)) {
    ++maps_received_;
  } else {
    ROS_WARN_THROTTLE(5.0, "hnav_explore: ignoring a costmap update outside the costmap (or before it)");
  }
  map_ms_ += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

std::optional<ExploreNode::Pose> ExploreNode::robotPose() {
  geometry_msgs::TransformStamped t;
  try {
    t = tf_buffer_.lookupTransform(global_frame_, settings_.robot_base_frame, ros::Time(0));
  } catch (const tf2::TransformException& e) {
    ROS_WARN_THROTTLE(5.0, "hnav_explore: no robot pose: %s", e.what());
    return std::nullopt;
  }
  const double age = (ros::Time::now() - t.header.stamp).toSec();
  if (age > settings_.transform_tolerance_s) {
    ROS_WARN_THROTTLE(5.0, "hnav_explore: the robot pose is %.2f s old (transform_tolerance %.2f s)", age,
                      settings_.transform_tolerance_s);
    return std::nullopt;
  }
  return Pose{{t.transform.translation.x, t.transform.translation.y}, yawOf(t.transform.rotation)};
}

void ExploreNode::onTimer(const ros::TimerEvent&) {
  if (finished_) return;
  if (!explorer_.ready()) {
    ROS_WARN_THROTTLE(5.0, "hnav_explore: waiting for the costmap on %s", settings_.costmap_topic.c_str());
    return;
  }
  if (!move_base_.isServerConnected()) {
    ROS_WARN_THROTTLE(5.0, "hnav_explore: waiting for the move_base action server");
    return;
  }
  const std::optional<Pose> pose = robotPose();
  if (!pose) return;
  if (!explorer_.onMap(pose->position)) {
    ROS_WARN_THROTTLE(5.0, "hnav_explore: the robot (%.2f, %.2f) is outside the costmap", pose->position.x,
                      pose->position.y);
    return;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const double cpu0 = threadCpuSeconds();
  if (!started_) {
    started_ = true;
    start_time_ = ros::Time::now();
    start_position_ = pose->position;
  }
  const CycleResult r = explorer_.decide(pose->position, pose->yaw_rad, (ros::Time::now() - start_time_).toSec());
  ++cycles_;
  if (r.outcome == CycleResult::Outcome::kFinished) {
    finish(*pose);
    return;
  }
  if (r.outcome == CycleResult::Outcome::kGoal &&
      (!goal_ || std::hypot(goal_->x - r.goal.x, goal_->y - r.goal.y) > 1e-9)) {
    goal_ = r.goal;
    sendGoal(r.goal);
  }
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const double cpu_ms = 1000.0 * (threadCpuSeconds() - cpu0);
  if (cycles_ > 1) {  // the first cycle also begins the strategy (the first tour's TSP)
    cycle_ms_sum_ += ms;
    cycle_ms_max_ = std::max(cycle_ms_max_, ms);
  }
  const ros::Time now = ros::Time::now();
  if (settings_.visualize) frontiers_pub_.publish(frontierMarkers(r, global_frame_, now));
  if (explorer_.tourVersion() != published_tour_) {
    published_tour_ = explorer_.tourVersion();
    tour_pub_.publish(tourPath(explorer_.tourWalk(), global_frame_, now));
    graph_pub_.publish(graphMarkers(explorer_.graph(), global_frame_, now));
  }
  nlohmann::json status = {{"state", "exploring"},         {"cycle", cycles_},
                           {"decisions", explorer_.decisions()}, {"frontiers", r.frontiers.size()},
                           {"goals_sent", goals_sent_},          {"cycle_ms", ms},
                           {"cycle_cpu_ms", cpu_ms},            {"maps_received", maps_received_},
                           {"map_ms", map_ms_}};
  map_ms_ = 0.0;
  if (goal_) status["goal"] = {goal_->x, goal_->y};
  publishStatus(status.dump());
}

void ExploreNode::sendGoal(const Point2& goal) {
  move_base_msgs::MoveBaseGoal g;
  g.target_pose.header.frame_id = global_frame_;
  g.target_pose.header.stamp = ros::Time::now();
  g.target_pose.pose.position.x = goal.x;
  g.target_pose.pose.position.y = goal.y;
  g.target_pose.pose.orientation.w = 1.0;
  ++goals_sent_;
  move_base_.sendGoal(g, [this](const actionlib::SimpleClientGoalState& state,
                                const move_base_msgs::MoveBaseResultConstPtr&) { onGoalDone(state); });
}

void ExploreNode::onGoalDone(const actionlib::SimpleClientGoalState& state) {
  if (finished_) return;
  if (state == actionlib::SimpleClientGoalState::ABORTED) {
    // move_base found no way there: the frontier is left out from now on (as explore_lite blacklists it).
    explorer_.blacklistLastGoal();
    ++aborted_;
    ROS_INFO("hnav_explore: move_base aborted the goal; its frontier (%zu cells) is blacklisted",
             explorer_.lastGoalFrontierCells());
  }
  goal_.reset();
}

void ExploreNode::finish(const Pose& pose) {
  finished_ = true;
  timer_.stop();
  move_base_.cancelAllGoals();
  goal_.reset();
  const char* reason = "no reachable frontier left";
  ROS_INFO("hnav_explore: exploration finished: %s (%d decisions, %d goals, %d aborted by move_base)", reason,
           explorer_.decisions(), goals_sent_, aborted_);
  nlohmann::json status = nlohmann::json::parse(explorer_.summaryJson());
  status.update({{"state", "finished"}, {"reason", reason}, {"cycle", cycles_}, {"goals_sent", goals_sent_},
                 {"aborted", aborted_}, {"cycle_ms_mean", cycles_ > 2 ? cycle_ms_sum_ / (cycles_ - 2) : 0.0},
                 {"cycle_ms_max", cycle_ms_max_}});
  if (settings_.return_to_start &&
      std::hypot(pose.position.x - start_position_.x, pose.position.y - start_position_.y) > 1e-6) {
    sendGoal(start_position_);
    status["returning_to"] = {start_position_.x, start_position_.y};
  }
  publishStatus(status.dump());
}

void ExploreNode::publishStatus(const std::string& json) {
  std_msgs::String msg;
  msg.data = json;
  status_pub_.publish(msg);
}

}  // namespace hnav::ros_node
