#include "hnav/explore/simulated_robot.hpp"

#include <cmath>

#include "hnav/core/distance_transform.hpp"
#include "hnav/explore/path_smoothing.hpp"
#include "hnav/explore/simulator.hpp"

namespace hnav::explore {

SimulatedRobot::SimulatedRobot(const OccupancyGrid& truth, Cell start, const SimulatorOptions& options)
    : truth_(truth), options_(options), walls_(truth.obstacleMask()),
      truth_inflated_(inflateObstacles(walls_, options.robot_radius_m / truth.resolution())), map_(truth),
      planner_(truth.width(), truth.height(), truth.resolution(), plannerFactor(options, truth.resolution())),
      disc_(discOffsets(options.robot_radius_m / truth.resolution())), cell_(start) {
  trajectory_.push_back(position());
  scan();
}

void SimulatedRobot::scan() {
  new_occupied_.clear();
  map_.integrateScan(walls_, position(), options_.laser, &new_occupied_);
  for (const Cell& c : new_occupied_) planner_.blockAround(c, disc_);
  if (scan_listener_) scan_listener_();
}

double SimulatedRobot::drive(const std::vector<Cell>& grid_path, double budget_m) {
  const double res = truth_.resolution();
  const double scan_spacing_m = options_.speed_mps / options_.scan_rate_hz;
  const auto lookahead = static_cast<std::size_t>(std::floor(options_.smoothing_lookahead_m / res));
  const DrivePath path =
      lookahead < 2 ? gridDrivePath(grid_path)
                    : smoothPath(grid_path, [&](Cell c) { return planner_.traversable(c) && !map_.isUnknown(c); },
                                 lookahead, budget_m / res + 1.0);
  double driven = 0.0;
  for (std::size_t i = 1; i < path.cells.size() && driven < budget_m; ++i) {
    const Cell next = path.cells[i];
    if (!planner_.traversable(next)) break;
    if (truth_inflated_[next] != 0) {
      planner_.block(next);
      ++bumper_stops_;
      break;
    }
    const int dx = next.x - cell_.x, dy = next.y - cell_.y;
    const double step = path.step_cells[i] * res;
    heading_ = std::atan2(dy, dx);
    cell_ = next;
    driven += step;
    since_scan_ += step;
    trajectory_.push_back(position());
    if (since_scan_ >= scan_spacing_m) {
      scan();
      since_scan_ = 0.0;
    }
  }
  if (since_scan_ > 0.0) {
    scan();
    since_scan_ = 0.0;
  }
  travelled_m_ += driven;
  return driven;
}

}  // namespace hnav::explore
