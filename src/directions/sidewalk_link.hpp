#pragma once
// Which named street an unnamed footway runs beside (StreetEdge::beside_street), from the map's geometry.

#include <vector>

#include "hnav/directions/walking_map.hpp"

namespace hnav::directions {

/// Sets beside_street / beside_category / beside_offset_m of every unnamed footway edge: the named street (not
/// itself a footway) whose centre line lies within kBesideMaxM of, and within kBesideAngleDeg of parallel to, the
/// most of the edge's sample points (every 2 m), if at least kBesideShare of them; the offset is the median
/// distance of those points. Other edges get −1. Linear in the map's size (a grid of street segments).
void linkFootwaysBesideStreets(std::vector<StreetEdge>& edges);

}  // namespace hnav::directions
