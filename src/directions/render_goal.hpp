#pragma once
// Internal: the closing sentence of a description (render.cpp) — where the goal lies (its side of the street,
// its distance), the template pool that says so, the landmark that names it — and distances as they are spoken.

#include <string>

#include "hnav/directions/instruction.hpp"
#include "hnav/directions/route.hpp"
#include "hnav/directions/walking_map.hpp"

namespace hnav::directions {

/// A distance as people say it: metres below 1 km, from there on kilometres to one decimal ("1 km", "1.2 km").
std::string spokenDistance(double metres);

/// The requested goal's side of the street at the route's end, seen walking in: +1 left, −1 right, 0 on the
/// street itself (snapped less than 3 m).
int goalSideOfStreet(const WalkingMap& map, const Route& route);

/// Metres from where instruction `in` starts to the goal.
double metresToGoal(const Route& route, const Instruction& in);

/// The template pool of the closing sentence of `in` (Anchor::kGoal): with the side where the goal has one, and
/// the distance from where `in` starts once that is `distance_from_m` or more (RecipientOptions::goal_distance_m;
/// "a little" / "just ahead" below, and never from 100 m on).
std::string goalClosingPool(const WalkingMap& map, const Route& route, const Instruction& in, double distance_from_m);

/// `in` with the slots the closing templates fill: the goal's rounded distance ({d}) and side ({side}).
Instruction goalClosingSlots(const WalkingMap& map, const Route& route, const Instruction& in);

/// The landmark or named building that names the goal after the closing of `last` (`before`: the instruction
/// before it, or null): the nearest within `radius_m` of the goal whose name neither sentence says already; −1
/// when none, or when the closing's own anchor (a landmark, a destination) marks the goal.
int goalNamingLandmark(const WalkingMap& map, const Route& route, const Instruction& last, const Instruction* before,
                       double radius_m);

}  // namespace hnav::directions
