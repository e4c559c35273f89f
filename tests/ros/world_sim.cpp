#include "world_sim.hpp"

#include <optional>

#include "hnav/core/error.hpp"
#include "hnav/core/occupancy_grid.hpp"
#include "hnav/explore/simulated_robot.hpp"
#include "hnav/explore/simulator.hpp"

namespace hnav::ros_test {

struct WorldSim::State {
  explore::SimulatorOptions options;  // the defaults, as `hnav explore run`
  OccupancyGrid truth;
  Cell start;
  std::optional<explore::SimulatedRobot> robot;
  std::optional<Cell> goal;
};

WorldSim::WorldSim(const std::string& map_yaml, double start_x, double start_y) : state_(std::make_unique<State>()) {
  State& s = *state_;
  s.truth = loadMap(map_yaml);
  const std::optional<Cell> start = s.truth.worldToCell({start_x, start_y});
  if (!start) throw InputError("start", "outside the map");
  s.start = *start;
  s.robot.emplace(s.truth, s.start, s.options);
}

WorldSim::~WorldSim() = default;

int WorldSim::width() const { return state_->truth.width(); }
int WorldSim::height() const { return state_->truth.height(); }
double WorldSim::resolution() const { return state_->truth.resolution(); }
double WorldSim::originX() const { return state_->truth.metadata().origin.x; }
double WorldSim::originY() const { return state_->truth.metadata().origin.y; }

std::vector<std::int8_t> WorldSim::robotMap() const {
  const OccupancyGrid map = state_->robot->map().toOccupancyGrid();
  std::vector<std::int8_t> out(static_cast<std::size_t>(map.width()) * map.height());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = map.cells()[i];
  return out;
}

std::vector<std::pair<int, int>> WorldSim::lastScanOccupied() const {
  std::vector<std::pair<int, int>> out;
  for (const Cell& c : state_->robot->lastScanOccupied()) out.emplace_back(c.x, c.y);
  return out;
}

double WorldSim::x() const { return state_->robot->position().x(); }
double WorldSim::y() const { return state_->robot->position().y(); }
double WorldSim::heading() const { return state_->robot->heading(); }

bool WorldSim::setGoal(double x, double y) {
  state_->goal = state_->truth.worldToCell({x, y});
  return state_->goal.has_value();
}

WorldSim::Drive WorldSim::driveOnePeriod() {
  State& s = *state_;
  if (!s.goal) return Drive::kNoPath;
  const auto path = s.robot->planner().path(s.robot->cell(), *s.goal);
  if (!path) return Drive::kNoPath;
  s.robot->drive(path->cells, s.options.speed_mps * s.options.decision_period_s);
  return s.robot->cell() == *s.goal ? Drive::kReached : Drive::kDriving;
}

void WorldSim::setScanListener(std::function<void()> listener) { state_->robot->setScanListener(std::move(listener)); }

double WorldSim::periodS() const { return state_->options.decision_period_s; }
double WorldSim::travelledM() const { return state_->robot->travelledM(); }
int WorldSim::bumperStops() const { return state_->robot->bumperStops(); }

double WorldSim::exploredFraction() const {
  const State& s = *state_;
  const GridMask target = explore::reachableFreeSpace(s.truth, s.start, s.options.robot_radius_m);
  std::size_t known = 0, total = 0;
  for (std::size_t i = 0; i < target.size(); ++i) {
    if (!target[i]) continue;
    ++total;
    known += s.robot->map().isUnknown(target.cellOf(i)) ? 0 : 1;
  }
  return total > 0 ? static_cast<double>(known) / static_cast<double>(total) : 1.0;
}

}  // namespace hnav::ros_test
