// The closing sentence of a description (render_goal.hpp): the goal's side and distance, its template pool and
// the landmark that names it; spoken distances.

#include "directions/render_goal.hpp"

#include <algorithm>
#include <cmath>

#include "directions/route_analysis.hpp"
#include "hnav/directions/describe.hpp"

namespace hnav::directions {

std::string spokenDistance(double metres) {
  const long m = std::lround(metres);
  if (m < 1000) return std::to_string(m) + " m";
  const long tenths = std::lround(static_cast<double>(m) / 100.0);
  std::string km = std::to_string(tenths / 10);
  if (tenths % 10 != 0) km += "." + std::to_string(tenths % 10);
  return km + " km";
}

int goalSideOfStreet(const WalkingMap& map, const Route& route) {
  if (route.goal_snap_m < 3.0) return 0;
  const Eigen::Vector2d to = map.projection().toLocal(route.to);
  const double h = route.points.back().heading_in;
  const Eigen::Vector2d ahead(std::cos(h), std::sin(h)), off = to - route.goal;
  return ahead.x() * off.y() - ahead.y() * off.x() > 0.0 ? 1 : -1;
}

double metresToGoal(const Route& route, const Instruction& in) { return route.length_m - route.points[in.from].along_m; }

std::string goalClosingPool(const WalkingMap& map, const Route& route, const Instruction& in, double distance_from_m) {
  const bool near = metresToGoal(route, in) < std::min(distance_from_m, 100.0);
  if (goalSideOfStreet(map, route) == 0) return near ? "goal_ahead_near" : "goal_ahead";
  return near ? "goal_near" : "goal";
}

Instruction goalClosingSlots(const WalkingMap& map, const Route& route, const Instruction& in) {
  Instruction g = in;
  g.metric_m = roundedDistance(metresToGoal(route, in));
  g.turn = goalSideOfStreet(map, route) > 0 ? TurnDirection::kLeft : TurnDirection::kRight;
  return g;
}

int goalNamingLandmark(const WalkingMap& map, const Route& route, const Instruction& last, const Instruction* before,
                       double radius_m) {
  if (last.anchor_landmark >= 0 && (last.anchor == Anchor::kLandmark || last.anchor == Anchor::kDestination)) return -1;
  // Not a name this or the previous sentence says already, as a landmark or a street ("Carry on along Place
  // d'Armes. The destination is right by Place d'Armes."): the nearest other landmark places the goal, else the
  // sentence's own side and distance do.
  std::vector<std::string> said = namesSaid(map, last);
  if (before != nullptr) {
    const std::vector<std::string> b = namesSaid(map, *before);
    said.insert(said.end(), b.begin(), b.end());
  }
  int best = -1;
  for (int l = 0; l < static_cast<int>(map.landmarks().size()); ++l) {
    const double d = (map.landmarks()[l].position - route.goal).norm();
    if (d > radius_m || std::find(said.begin(), said.end(), map.landmarks()[l].name) != said.end()) continue;
    if (best < 0 || d < (map.landmarks()[best].position - route.goal).norm()) best = l;
  }
  return best;
}

}  // namespace hnav::directions
