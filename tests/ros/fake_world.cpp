// The ROS integration test's world: hnav's simulated robot on a ground-truth map behind the interfaces a real
// robot offers explore_lite — the growing map (/map full, /map_updates partial), the robot pose on /tf, a
// move_base action server that drives the robot along the planned path — and /clock. Time advances in lockstep
// with the exploration node: after each step the world waits for the node's decision (its ~status) and the goal
// it announced, then drives speed × period along the goal's path, as the simulator does per decision.
// Usage: hnav_fake_world MAP.yaml X Y RESULT.json [MAX_STEPS]   (C++17, as ROS 1 needs; see world_sim.hpp)

#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <vector>
#include <string>
#include <thread>

#include <actionlib/server/simple_action_server.h>
#include <map_msgs/OccupancyGridUpdate.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nlohmann/json.hpp>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <std_msgs/String.h>
#include <tf2_ros/transform_broadcaster.h>

#include "hnav/core/error.hpp"
#include "world_sim.hpp"

namespace {

using hnav::ros_test::WorldSim;
using Server = actionlib::SimpleActionServer<move_base_msgs::MoveBaseAction>;

class FakeWorld {
 public:
  explicit FakeWorld(WorldSim& sim)
      : sim_(sim), server_(nh_, "move_base", false),
        published_(static_cast<std::size_t>(sim.width()) * sim.height(), -2) {
    map_pub_ = nh_.advertise<nav_msgs::OccupancyGrid>("map", 1, true);
    update_pub_ = nh_.advertise<map_msgs::OccupancyGridUpdate>("map_updates", 100);
    clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>("clock", 10);
    status_sub_ = nh_.subscribe("explore/status", 100, &FakeWorld::onStatus, this);
    server_.registerGoalCallback([this] { onGoal(); });
    server_.start();
    // Every cell a scan turned occupied is shown to the node, even where later beams cleared it again: the
    // simulator's planner keeps those walls, so the node's must see them too.
    sim_.setScanListener([this] {
      for (const auto& cell : sim_.lastScanOccupied()) scan_hits_.push_back(cell);
    });
  }

  // Runs until the node reports that it finished, or max_steps; returns the result document.
  nlohmann::json run(int max_steps) {
    const double period = sim_.periodS();
    int last_cycle = 0, steps = 0, missed = 0, stale = 0;
    long lost = 0;
    for (; steps < max_steps && ros::ok() && state_ != "finished"; ++steps) {
      if (!scan_hits_.empty()) publishMap(false, true);  // the walls seen while driving, then the map as it is
      publishMap(steps % 10 == 0);
      scan_hits_.clear();
      publishPose();
      pause(0.05);
      rosgraph_msgs::Clock clock;
      clock.clock = now();
      clock_pub_.publish(clock);
      const long maps_out = maps_published_;
      // Wait for the node's decision at this time (until it is up: shorter waits), then for the goal it sent.
      const bool decided = waitFor([&] { return state_ == "finished" || cycle_ > last_cycle; },
                                   last_cycle == 0 ? 0.5 : 10.0);
      if (decided && !waitFor([&] { return state_ == "finished" || goals_received_ >= goals_sent_; }, 10.0)) {
        ++missed;
      }
      if (!decided && last_cycle > 0) ++missed;
      // Maps published before the node subscribed never reach it: the gap at its first decision is the baseline;
      // a wider gap later means it decided before the last map came.
      if (decided && last_cycle == 0) lost = maps_out - maps_received_;
      if (decided && state_ != "finished" && maps_out - maps_received_ > lost) ++stale;
      last_cycle = cycle_;
      if (state_ != "finished") driveOnePeriod();
      time_s_ += period;
    }
    nlohmann::json out = {{"travelled_m", sim_.travelledM()}, {"explored_fraction", sim_.exploredFraction()},
                          {"steps", steps}, {"missed_waits", missed}, {"stale_decisions", stale},
                          {"goals_received", goals_received_}, {"aborted", aborted_},
                          {"bumper_stops", sim_.bumperStops()}};
    out["node_status"] = last_status_;
    out["node_cycle_ms"] = cycle_ms_;  // the node's own measure of each decision cycle, wall milliseconds
    out["node_cycle_cpu_ms"] = cpu_ms_;  // CPU milliseconds of the node's decision thread per cycle
    out["node_map_ms"] = map_ms_;      // and of applying the costmaps that came before it
    return out;
  }

 private:
  ros::Time now() const { return ros::Time(1.0 + time_s_); }

  void pause(double s) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(s);
    while (std::chrono::steady_clock::now() < until) {
      ros::spinOnce();
      std::this_thread::sleep_for(std::chrono::microseconds(500));
    }
  }

  template <class Done>
  bool waitFor(Done done, double limit_s) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(limit_s);
    while (ros::ok() && std::chrono::steady_clock::now() < until) {
      ros::spinOnce();
      if (done()) return true;
      std::this_thread::sleep_for(std::chrono::microseconds(500));
    }
    return done();
  }

  void onStatus(const std_msgs::String::ConstPtr& msg) {
    last_status_ = nlohmann::json::parse(msg->data);
    state_ = last_status_.value("state", "");
    const int cycle = last_status_.value("cycle", cycle_);
    if (cycle > cycle_ && last_status_.contains("cycle_ms")) {
      cycle_ms_.push_back(last_status_["cycle_ms"]);
      map_ms_.push_back(last_status_.value("map_ms", 0.0));
      cpu_ms_.push_back(last_status_.value("cycle_cpu_ms", 0.0));
    }
    cycle_ = cycle;
    goals_sent_ = last_status_.value("goals_sent", goals_sent_);
    maps_received_ = last_status_.value("maps_received", maps_received_);
  }

  void onGoal() {
    const auto goal = server_.acceptNewGoal();
    ++goals_received_;
    const auto& p = goal->target_pose.pose.position;
    if (!sim_.setGoal(p.x, p.y)) server_.setAborted();
  }

  void driveOnePeriod() {
    if (!server_.isActive()) return;
    const WorldSim::Drive result = sim_.driveOnePeriod();
    if (result == WorldSim::Drive::kNoPath) {
      ++aborted_;
      server_.setAborted();
    } else if (result == WorldSim::Drive::kReached) {
      server_.setSucceeded();
    }
  }

  // The map at the current time: in full (latched), or the box of cells changed since the last one.
  void publishMap(bool full, bool scan_hits = false) {
    std::vector<std::int8_t> map = sim_.robotMap();
    if (scan_hits) {
      for (const auto& [x, y] : scan_hits_) map[static_cast<std::size_t>(y) * sim_.width() + x] = 100;
    }
    const int w = sim_.width(), h = sim_.height();
    int x0 = w, y0 = h, x1 = -1, y1 = -1;
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        const std::size_t i = static_cast<std::size_t>(y) * w + x;
        if (map[i] == published_[i]) continue;
        x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
      }
    }
    if (full) {
      nav_msgs::OccupancyGrid msg;
      msg.header.frame_id = "map";
      msg.header.stamp = now();
      msg.info.resolution = static_cast<float>(sim_.resolution());
      msg.info.width = w;
      msg.info.height = h;
      msg.info.origin.position.x = sim_.originX();
      msg.info.origin.position.y = sim_.originY();
      msg.info.origin.orientation.w = 1.0;
      msg.data = map;
      map_pub_.publish(msg);
      ++maps_published_;
    } else if (x1 >= 0) {
      map_msgs::OccupancyGridUpdate msg;
      msg.header.frame_id = "map";
      msg.header.stamp = now();
      msg.x = x0, msg.y = y0, msg.width = x1 - x0 + 1, msg.height = y1 - y0 + 1;
      for (int y = y0; y <= y1; ++y) {
        for (int x = x0; x <= x1; ++x) msg.data.push_back(map[static_cast<std::size_t>(y) * w + x]);
      }
      update_pub_.publish(msg);
      ++maps_published_;
    }
    published_ = map;
  }

  // The robot's pose on /tf at the current time.
  void publishPose() {
    geometry_msgs::TransformStamped t;
    t.header.frame_id = "map";
    t.header.stamp = now();
    t.child_frame_id = "base_link";
    t.transform.translation.x = sim_.x();
    t.transform.translation.y = sim_.y();
    t.transform.rotation.z = std::sin(sim_.heading() / 2);
    t.transform.rotation.w = std::cos(sim_.heading() / 2);
    tf_.sendTransform(t);
  }

  WorldSim& sim_;
  ros::NodeHandle nh_;
  Server server_;
  std::vector<std::int8_t> published_;
  ros::Publisher map_pub_, update_pub_, clock_pub_;
  ros::Subscriber status_sub_;
  tf2_ros::TransformBroadcaster tf_;
  std::string state_;
  nlohmann::json last_status_;
  std::vector<double> cycle_ms_, cpu_ms_, map_ms_;
  std::vector<std::pair<int, int>> scan_hits_;  // cells the scans of this step turned occupied
  int cycle_ = 0, goals_sent_ = 0, goals_received_ = 0, aborted_ = 0;
  long maps_published_ = 0, maps_received_ = 0;
  double time_s_ = 0.0;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "hnav_fake_world");
  if (argc < 5) {
    std::cerr << "usage: hnav_fake_world MAP.yaml X Y RESULT.json [MAX_STEPS]\n";
    return 2;
  }
  try {
    WorldSim sim(argv[1], std::stod(argv[2]), std::stod(argv[3]));
    const int max_steps = argc > 5 ? std::stoi(argv[5]) : 5000;
    FakeWorld world(sim);
    // The node and the rest run on the world's clock; the world itself keeps wall time (read at its start).
    ros::param::set("/use_sim_time", true);
    std::ofstream(std::string(argv[4]) + ".ready") << "ready\n";
    const nlohmann::json result = world.run(max_steps);
    std::ofstream(argv[4]) << result.dump(2) << "\n";
    std::cout << result.dump() << "\n";
  } catch (const hnav::InputError& e) {
    std::cerr << "hnav: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
