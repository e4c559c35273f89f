#pragma once
/// @file
/// The node's exploration state behind plain types. ROS 1's generated message headers do not compile as C++20
/// (they use std::allocator<void>::rebind), so the ROS translation units of the node are C++17 and see only this
/// header; explorer.cpp (C++20) turns its plain arrays into hnav types — the costmap into a LogOddsMap and the
/// robot's planner — and decides with the simulator's DecisionCycle and an ExplorationStrategy.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace hnav::ros_node {

/// A point in the costmap's frame, metres.
struct Point2 {
  double x = 0.0, y = 0.0;
};

/// Size, resolution (metres per cell) and origin (lower-left corner, metres) of a costmap.
struct GridGeometry {
  int width = 0, height = 0;
  double resolution = 0.0, origin_x = 0.0, origin_y = 0.0;
};

/// The node's parameters (explore_lite's names, private namespace) as plain values.
struct ExplorerSettings {
  std::string robot_base_frame = "base_link";
  std::string costmap_topic = "costmap";
  std::string costmap_updates_topic = "costmap_updates";
  bool visualize = false;               ///< publish ~frontiers (MarkerArray)
  double planner_frequency_hz = 1.0;    ///< decisions per second
  double transform_tolerance_s = 0.3;   ///< a robot pose older than this is not used
  double progress_timeout_s = 30.0;     ///< a frontier with no progress for this long is set aside (0: never)
  double potential_scale = 1.0;         ///< α1 of eq. 3.1, per metre of path distance
  double orientation_scale = 0.3;       ///< α2, per radian between heading and frontier
  double gain_scale = 0.0;              ///< α3, per metre of frontier (information gain)
  double tour_scale = 100.0;            ///< α4, per metre of tour distance d (eq. 3.3; tsp only)
  double min_frontier_size_m = 0.25;    ///< smaller frontiers are ignored
  double robot_radius_m = 0.2;          ///< walls are inflated by this for the node's path distances
  std::string strategy = "tsp";         ///< "tsp" (TourGuided, needs graph_file) or "greedy"
  std::string graph_file;               ///< the topo-metric graph YAML of docs/formats.md
  bool return_to_start = false;         ///< closed tour, and a last goal back at the start
  long long seed = 1;                   ///< the TSP solver's seed (as `hnav explore run --seed`)
};

/// One decision cycle's result.
struct CycleResult {
  /// kGoal: send `goal`; kFinished: no reachable frontier is left; kUndecided: every choice was set aside or
  /// blacklisted within the cycle's retry limit (try again next cycle).
  enum class Outcome { kGoal, kFinished, kUndecided };
  Outcome outcome = Outcome::kUndecided;
  Point2 goal;
  std::vector<std::vector<Point2>> frontiers;  ///< the candidates' cells (cell centres)
  std::vector<Point2> frontier_goals;          ///< each candidate's goal
  int chosen = -1;                             ///< index of the chosen candidate, -1 when none
};

/// The topo-metric graph for drawing: node positions, explore (true) or skip labels, edges as index pairs.
struct GraphDrawing {
  std::vector<Point2> nodes;
  std::vector<bool> explore;
  std::vector<std::pair<int, int>> edges;
};

/// Costmap mirror + strategy + decision cycle of the node.
class Explorer {
 public:
  /// Validates the settings and loads the graph; throws hnav::InputError ("hnav_explore parameters", or the
  /// graph file with its line) when they are bad.
  explicit Explorer(const ExplorerSettings& settings);
  ~Explorer();
  Explorer(const Explorer&) = delete;
  Explorer& operator=(const Explorer&) = delete;

  /// A full costmap (row-major, row 0 at the bottom, ROS values). Returns false when it is inconsistent (size
  /// or resolution); a new size or origin restarts the strategy on the next decide().
  bool applyGrid(const GridGeometry& geometry, const std::vector<std::int8_t>& data);
  /// A partial update of the box at (x, y) of width × height cells; false when no map came yet or it lies outside.
  bool applyUpdate(int x, int y, int width, int height, const std::vector<std::int8_t>& data);
  /// True once a costmap arrived.
  bool ready() const;
  /// True when the point lies on the costmap.
  bool onMap(const Point2& p) const;
  /// One decision at `robot` (metres, on the map) with heading `yaw_rad`, `time_s` after the start: begins the
  /// strategy first when needed; a choice set aside or blacklisted is followed by the next one at once.
  CycleResult decide(const Point2& robot, double yaw_rad, double time_s);
  /// Blacklists the frontier of the last goal (move_base aborted it).
  void blacklistLastGoal();
  /// Cells of the last goal's frontier.
  std::size_t lastGoalFrontierCells() const;
  /// Decisions so far (every choice counts, as in the simulator).
  int decisions() const;
  /// The current tour's walk through the graph's nodes (empty for greedy); its version grows on every change.
  std::vector<Point2> tourWalk() const;
  int tourVersion() const;
  /// The (corrected) graph; empty for greedy.
  GraphDrawing graph() const;
  /// Blacklist, set-aside counts and the strategy's summary, as a JSON object text.
  std::string summaryJson() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace hnav::ros_node
