#pragma once
/// @file
/// A PNG of a route over the cities of an instance with coordinates (via hnav::MapPicture).

#include <filesystem>
#include <vector>

#include "hnav/tsp/problem.hpp"

namespace hnav::tsp {

/// Draws `route` over problem.coordinates() (closed tours are drawn closed; the start city is marked) and
/// writes the PNG atomically. Throws InputError when the problem has no coordinates.
void writeTourPicture(const TspProblem& problem, const std::vector<int>& route, const std::filesystem::path& png,
                      int size_px = 800);

}  // namespace hnav::tsp
