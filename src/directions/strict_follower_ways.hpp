#pragma once
// The strict follower's stranger (strict_follower.cpp) on the move: which branch it takes where it is told nothing,
// which junctions it notices, where "follow the path" leads it (strict_follower_ways.cpp), and how it finds its
// start direction (strict_follower_start.cpp). Its own code, shared with nothing of the instruction MDP.

#include <string>

#include "directions/strict_follower_sight.hpp"
#include "hnav/directions/instruction.hpp"
#include "hnav/directions/route.hpp"

namespace hnav::directions::strict {

/// The stranger's choices at a junction under its rules.
class StrangerWays : public StrangerSight {
 public:
  using StrangerSight::StrangerSight;

 protected:
  // Whether it notices a junction at `node`, arrived on `arrival` (two or more branches noticed; not half-way
  // across a street on a crossing).
  bool isJunction(int node, int arrival) const;
  // The branch taken without an instruction: same name, else straightest, else the straight one of the same kind;
  // −1 when none is clear.
  int natural(int node, int arrival) const;
  // Told "follow the path": the natural way on where there is one; else, on a footway, the noticed branch bending
  // least when it is a footway too, bends less than path_max_bend_deg and every other one path_margin_deg more.
  int onPath(int node, int arrival) const;
};

/// Where the first instruction sends the stranger along the start edge.
struct StrangerStartWay {
  int edge_end = -1;              ///< the start edge's end it walks away from
  double first_m = 0.0;           ///< metres from the start to the other end
  bool goal_ahead = true;         ///< on a shared start/goal edge: the goal lies in the direction set off in
  std::string failure;            ///< why it cannot tell the direction ("" when it can)
};

/// The start direction by a cardinal, a landmark in sight (ahead, beside, behind), the start street towards a street
/// in sight along it, or — starting "on" a street — the landmark the instruction walks to.
class StrangerStart : public StrangerWays {
 public:
  StrangerStart(const WalkingMap& map, const Route& route, const RecipientOptions& o) : StrangerWays(map, o), route_(route) {}
  StrangerStartWay direction(const Instruction& in) const;
  // Whether a landmark is in sight from `from` (within visible_target_m, with a line of sight).
  bool targetInSight(const Eigen::Vector2d& from, int landmark) const {
    return (map_.landmarks()[landmark].position - from).norm() <= o_.visible_target_m + o_.line_of_sight_m;
  }

 private:
  // Walking the start street from `node`, arrived on `edge` with `walked` metres behind: whether a way named like
  // `street` meets it where it is in sight (within visible_target_m, or along a stretch straight enough to see).
  bool seesStreetAlong(int node, int edge, double walked, int street) const;
  const Route& route_;
};

}  // namespace hnav::directions::strict
