#pragma once
/// @file
/// The strict follower: a stranger who walks a description on the map and reports where it would go wrong. It is
/// an implementation of its own of the RecipientOptions rules — its own headings, turn classes, continuation,
/// junction perception and counting — that shares no action-validity code with the instruction MDP or the
/// shared-rule follower (follower.hpp), so a rule the MDP gets wrong shows up here. It reads only the slots of
/// each instruction and the map, never the route, except to say where it left it and whether it arrived.

#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "hnav/directions/instruction.hpp"
#include "hnav/directions/recipient.hpp"
#include "hnav/directions/route.hpp"

namespace hnav::directions {

/// What the strict follower did with one description.
struct StrictFollowResult {
  bool reached = false;           ///< it stopped at the goal
  int failed_instruction = -1;    ///< the instruction it could not execute or went wrong in, −1 when reached
  std::string reason;             ///< why, in words ("no natural way on at a fork", …); empty when reached
  int left_route_at = -1;         ///< the node where it first left the route, −1 when it never did
  Eigen::Vector2d stopped_at{0.0, 0.0};  ///< where it stopped (metres)
  int turn_onto_current = 0;      ///< instructions whose "onto <street>" is the street the follower is already on
                                  ///< (rendered "to stay on <street>"; the report counts the text separately)
  nlohmann::json toJson() const;
};

/// Walks `description` (its instructions in order; the last one describes the goal) from the route's start.
/// Throws InputError("recipient options", …) for invalid options.
StrictFollowResult followStrictly(const WalkingMap& map, const Route& route, std::span<const Instruction> description,
                                  const RecipientOptions& options = {});

}  // namespace hnav::directions
