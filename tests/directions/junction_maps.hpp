#pragma once
// Helpers of the tests on small hand-built junctions (side_pick_test.cpp, ordinal_way_test.cpp, text_rules_test.cpp,
// the start cue tests).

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

/// "Head north. <turn> at the next junction." and the goal right after it: a compass start for the start cue tests.
inline std::vector<Instruction> northThenTurn(TurnDirection turn) {
  Instruction first;
  first.from = 0, first.to = 1;
  first.anchor = Anchor::kNext;
  first.turn_frame = TurnFrame::kEgocentric;
  first.turn = turn;
  first.start_frame = StartFrame::kCardinal;
  first.start_cardinal = 0;  // north
  return {first, toGoal(1)};
}

}  // namespace hnav::directions::test
