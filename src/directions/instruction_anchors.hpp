#pragma once
// Internal: the anchors an instruction from decision point i to j may use to say where it ends (ch. 2.3.1) —
// the goal, counted intersections, landmarks, distances, cross streets, "turn right twice" and destinations —
// each kept only where it picks j alone.

#include <unordered_map>
#include <vector>

#include "directions/route_analysis.hpp"
#include "hnav/directions/instruction.hpp"
#include "hnav/directions/instruction_mdp.hpp"

namespace hnav::directions {

/// One way of marking the end of an instruction, with the slot values it names.
struct AnchorChoice {
  Anchor anchor;
  Abstraction abstraction;
  int counter = 0;
  double metric = 0.0;
  int landmark = -1, street = -1;
  StreetCategory category = StreetCategory::kFootway;
};

/// Finds the valid anchors of instructions on one route; the map, route, options and analysis must outlive it.
class AnchorFinder {
 public:
  AnchorFinder(const WalkingMap& map, const Route& route, const InstructionMdpOptions& options,
               const RouteAnalysis& analysis)
      : map_(map), route_(route), options_(options), analysis_(analysis) {}

  /// Every anchor of an instruction from i to j. `chunk_ok`: the route goes straight on through (i, j) without
  /// an instruction; `far_destinations`: landmark destinations beyond destination_max_m are allowed.
  std::vector<AnchorChoice> find(int i, int j, bool chunk_ok, bool far_destinations);

 private:
  bool isGoal(int j) const { return j + 1 == static_cast<int>(route_.points.size()); }
  int nearestIntersection(int l);
  bool nearestIsEnd(int i, int j, const Eigen::Vector2d& p) const;
  void positionAnchors(int i, int j, Abstraction level, std::vector<AnchorChoice>& out) const;
  void landmarkAnchors(int i, int j, Abstraction level, std::vector<AnchorChoice>& out) const;
  void metricAnchor(int i, int j, Abstraction level, std::vector<AnchorChoice>& out) const;
  void crossStreetAnchors(int i, int j, Abstraction level, std::vector<AnchorChoice>& out) const;
  void timesAnchor(int i, int j, std::vector<AnchorChoice>& out) const;
  void destinationAnchors(int i, int j, bool far_destinations, std::vector<AnchorChoice>& out);

  const WalkingMap& map_;
  const Route& route_;
  const InstructionMdpOptions& options_;
  const RouteAnalysis& analysis_;
  std::unordered_map<int, int> nearest_;  // landmark → nearest intersection of the map
};

}  // namespace hnav::directions
