#pragma once
// Helpers of the tests on small hand-built junctions (side_pick_test.cpp, ordinal_way_test.cpp, text_rules_test.cpp,
// the start cue tests, the straight-on run, fold, category phrase, double turn and landmark use tests).

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "hnav/directions/instruction.hpp"
#include "hnav/directions/instruction_mdp.hpp"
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

/// Main Street runs north from (0, −150) to (0, 450) through four junctions at y = 0, 100, 200, 300, each with a
/// named side street 150 m east and west ("First Street" … "Fourth Street"); `landmarks`: the map's.
inline WalkingMap mainStreetWithSideStreets(std::vector<Landmark> landmarks = {}) {
  std::vector<Eigen::Vector2d> nodes = {{0.0, -150.0}, {0.0, 450.0}};
  std::vector<StreetEdge> edges;
  std::vector<Street> streets = {{"Main Street", 600.0, StreetCategory::kResidential, 0.6}};
  static const char* const kSideNames[] = {"First", "Second", "Third", "Fourth"};
  int previous = 0;
  for (int j = 0; j < 4; ++j) {
    const double y = 100.0 * j;
    const int centre = static_cast<int>(nodes.size());
    nodes.insert(nodes.end(), {{0.0, y}, {-150.0, y}, {150.0, y}});
    streets.push_back({std::string(kSideNames[j]) + " Street", 300.0, StreetCategory::kResidential, 0.4});
    const int side = static_cast<int>(streets.size()) - 1;
    edges.insert(edges.end(), {edge(previous, centre, 0), edge(centre, centre + 1, side), edge(centre, centre + 2, side)});
    previous = centre;
  }
  edges.push_back(edge(previous, 1, 0));
  return WalkingMap::fromParts(nodes, edges, streets, std::move(landmarks));
}

/// A jog: Main Street runs east to junction A (the origin); Cross Street runs north–south through A and on to
/// junction B, `gap_m` south of A, where Lane runs east–west (double_turn_test.cpp, landmark_use_test.cpp);
/// `landmarks`: the map's.
inline WalkingMap jogMap(double gap_m, std::vector<Landmark> landmarks = {}) {
  std::vector<Eigen::Vector2d> nodes = {{-150.0, 0.0}, {0.0, 0.0},        {150.0, 0.0},      {0.0, 100.0},
                                        {0.0, -gap_m}, {0.0, -gap_m - 150.0}, {150.0, -gap_m}, {-150.0, -gap_m}};
  std::vector<StreetEdge> edges = {edge(0, 1, 0), edge(1, 2, 0), edge(1, 3, 1), edge(1, 4, 1),
                                   edge(4, 5, 1), edge(4, 6, 2), edge(4, 7, 2)};
  std::vector<Street> streets = {{"Main Street", 300.0, StreetCategory::kResidential, 0.5},
                                 {"Cross Street", 250.0, StreetCategory::kResidential, 0.5},
                                 {"Lane", 300.0, StreetCategory::kResidential, 0.5}};
  return WalkingMap::fromParts(nodes, edges, streets, std::move(landmarks));
}

/// The first action of `mdp` from decision point `from` whose instruction satisfies `fits`; −1 when none does.
template <class Fits>
int findAction(const InstructionMdp& mdp, int from, Fits fits) {
  const auto [begin, end] = mdp.actionsFrom(from);
  for (int a = begin; a < end; ++a) {
    if (fits(mdp.actions()[a].instruction)) return a;
  }
  return -1;
}

/// A turn (or straight-on) at the next junction, from decision point `from` to the one after it.
inline Instruction atNextJunction(int from, TurnDirection turn) {
  Instruction in;
  in.from = from, in.to = from + 1;
  in.anchor = Anchor::kNext;
  in.turn_frame = TurnFrame::kEgocentric;
  in.turn = turn;
  return in;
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
