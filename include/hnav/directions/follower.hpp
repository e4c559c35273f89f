#pragma once
/// @file
/// A simulated recipient who checks that descriptions are valid (executing them reaches the goal): it knows the
/// map's streets and landmarks and the slots of each instruction, but not the route, and walks the instruction
/// from where it stands — going straight on where nothing is said, counting intersections and side streets,
/// watching for the landmark, street, category or distance named, then turning the way it is told. It shares the
/// MDP's continuation and junction rules (route.hpp); the strict follower (strict_follower.hpp) does not.

#include <span>
#include <string>

#include "hnav/directions/instruction.hpp"
#include "hnav/directions/route.hpp"

namespace hnav::directions {

/// Whether following worked and, if not, why.
struct FollowResult {
  bool ok = false;
  int failed_instruction = -1;  ///< index into the description, −1 when ok
  std::string reason;
};

/// Follows one instruction starting at decision point `from` of the route (for `from` > 0 the recipient leaves
/// it on the route's edge). ok when it ends at decision point `to` leaving on the route's edge, or at the goal.
FollowResult followInstruction(const WalkingMap& map, const Route& route, const Instruction& instruction,
                               const RecipientOptions& recipient = {});

/// Follows a whole description from the start: ok when the instructions chain from the start to the goal and
/// each one, followed, gets there.
FollowResult followDescription(const WalkingMap& map, const Route& route, std::span<const Instruction> description,
                               const RecipientOptions& recipient = {});

}  // namespace hnav::directions
