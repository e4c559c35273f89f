#pragma once
/// @file
/// The fake world's simulation behind plain types (the ROS part, fake_world.cpp, is C++17 like every ROS 1
/// translation unit; world_sim.cpp is C++20 on hnav's SimulatedRobot with the simulator's default options).

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace hnav::ros_test {

/// hnav's simulated robot on a ground-truth map, driven one decision period at a time towards a goal.
class WorldSim {
 public:
  /// Loads the map (map_server YAML) and scans once at the start (metres). Throws hnav::InputError when the map
  /// is bad or the start is not on it.
  WorldSim(const std::string& map_yaml, double start_x, double start_y);
  ~WorldSim();
  WorldSim(const WorldSim&) = delete;
  WorldSim& operator=(const WorldSim&) = delete;

  int width() const;
  int height() const;
  double resolution() const;
  double originX() const;
  double originY() const;
  /// The robot's map in ROS values (-1 unknown, 0 free, 100 occupied), row-major, row 0 at the bottom.
  std::vector<std::int8_t> robotMap() const;
  /// Cells (x, y) the last scan turned occupied, even where later beams of the same scan turned them back: the
  /// simulator's planner blocks around each, so the world shows them to the node as well.
  std::vector<std::pair<int, int>> lastScanOccupied() const;
  /// The robot's position (metres) and heading (radians).
  double x() const;
  double y() const;
  double heading() const;
  /// Sets the goal; false when it lies outside the map.
  bool setGoal(double x, double y);
  /// kDriving: drove (up to speed × period) and the goal is still ahead; kReached: it stands on the goal;
  /// kNoPath: the robot's planner has no path there.
  enum class Drive { kDriving, kReached, kNoPath };
  /// Drives one decision period towards the goal, as the simulator does after each decision.
  Drive driveOnePeriod();
  /// Called after every scan of the robot's laser (while driving).
  void setScanListener(std::function<void()> listener);
  /// The simulator's decision period, seconds.
  double periodS() const;
  double travelledM() const;
  int bumperStops() const;
  /// Observed share of the free space reachable from the start (as the simulator's summary).
  double exploredFraction() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace hnav::ros_test
