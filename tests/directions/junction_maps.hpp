#pragma once
// Helpers of the tests on small hand-built junctions (side_pick_test.cpp, ordinal_way_test.cpp, text_rules_test.cpp).

#include <cmath>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "hnav/directions/instruction.hpp"
#include "hnav/directions/walking_map.hpp"

namespace hnav::directions::test {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

/// The point `metres` from the origin at compass-free heading `heading_deg` (east = 0, counter-clockwise).
inline Eigen::Vector2d towards(double heading_deg, double metres) {
  return metres * Eigen::Vector2d(std::cos(heading_deg * kDeg), std::sin(heading_deg * kDeg));
}

/// A residential street's edge from node `from` to `to`, along `polyline` (straight when empty).
inline StreetEdge edge(int from, int to, int street, std::vector<Eigen::Vector2d> polyline = {}) {
  StreetEdge e;
  e.from = from, e.to = to, e.street = street;
  e.category = StreetCategory::kResidential;
  e.polyline = std::move(polyline);
  return e;
}

/// The closing instruction from decision point `from` to the goal right after it.
inline Instruction toGoal(int from) {
  Instruction in;
  in.from = from, in.to = from + 1;
  in.anchor = Anchor::kGoal;
  return in;
}

}  // namespace hnav::directions::test
