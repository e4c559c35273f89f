#pragma once
/// @file
/// The simulator's robot and world, usable on their own: the ground truth, the robot's log-odds map from its
/// 360° laser, its planner (known walls inflated by the robot radius, incrementally) and the drive along a grid
/// path (string-pulled over known free cells, scans while driving, bumper stops where the ground truth is closer
/// than the radius). simulateExploration() drives it with a DecisionCycle; the ROS integration test's fake world
/// drives it from move_base goals.

#include <functional>
#include <vector>

#include <Eigen/Core>

#include "hnav/core/grid.hpp"
#include "hnav/core/occupancy_grid.hpp"
#include "hnav/explore/laser.hpp"
#include "hnav/explore/robot_planner.hpp"

namespace hnav::explore {

struct SimulatorOptions;

/// A round robot with a known pose on a ground-truth map; positions in metres, cells of the truth's grid.
class SimulatedRobot {
 public:
  /// Scans once at `start`. `truth` and `options` must outlive the robot (options: laser, robot radius, speed,
  /// scan rate, field resolution, smoothing lookahead).
  SimulatedRobot(const OccupancyGrid& truth, Cell start, const SimulatorOptions& options);

  /// Drives along the grid `path` (from the robot's cell) for at most budget_m metres; returns the metres
  /// driven. Stops early before a cell the robot's map blocks, or that the ground truth forbids (a bumper stop,
  /// after which that cell stays blocked).
  double drive(const std::vector<Cell>& grid_path, double budget_m);

  /// Called after every scan from now on (a ROS world publishes the map at the laser's rate, so a wall seen
  /// for one scan only reaches the node as it reaches the simulator's planner).
  void setScanListener(std::function<void()> listener) { scan_listener_ = std::move(listener); }

  Cell cell() const noexcept { return cell_; }
  Eigen::Vector2d position() const { return truth_.cellToWorld(cell_); }
  /// Direction of the last motion, radians.
  double heading() const noexcept { return heading_; }
  const OccupancyGrid& truth() const noexcept { return truth_; }
  /// The robot's map, built from its scans only.
  const LogOddsMap& map() const noexcept { return map_; }
  /// The robot's planner: traversable = not within its radius of a known wall (unknown is traversable).
  RobotPlanner& planner() noexcept { return planner_; }
  /// Executed positions (metres), start first.
  const std::vector<Eigen::Vector2d>& trajectory() const noexcept { return trajectory_; }
  /// Length of the executed path, metres.
  double travelledM() const noexcept { return travelled_m_; }
  /// Cells the last scan turned occupied (the planner blocked the robot's disc around each), even those that
  /// later beams of the same scan turned back.
  const std::vector<Cell>& lastScanOccupied() const noexcept { return new_occupied_; }
  /// Steps refused because the ground truth was closer than the robot radius.
  int bumperStops() const noexcept { return bumper_stops_; }

 private:
  void scan();

  const OccupancyGrid& truth_;
  const SimulatorOptions& options_;
  GridMask walls_, truth_inflated_;
  LogOddsMap map_;
  RobotPlanner planner_;
  std::vector<Cell> disc_, new_occupied_;
  Cell cell_;
  double heading_ = 0.0, since_scan_ = 0.0, travelled_m_ = 0.0;
  int bumper_stops_ = 0;
  std::vector<Eigen::Vector2d> trajectory_;
  std::function<void()> scan_listener_;
};

}  // namespace hnav::explore
