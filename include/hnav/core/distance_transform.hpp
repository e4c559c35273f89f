#pragma once
/// @file
/// Exact Euclidean distance transform of a binary grid (Felzenszwalb & Huttenlocher, "Distance Transforms of
/// Sampled Functions", 2012): a 1D pass along every column, then the lower envelope of parabolas along every row.
/// O(width · height). Distances are in cells, between cell centres; multiply by the resolution for metres.

#include "hnav/core/grid.hpp"

namespace hnav {

/// Squared Euclidean distance (cells²) from each cell centre to the nearest obstacle cell centre (obstacle = any
/// non-zero value): 0 on obstacles, +inf everywhere when there is no obstacle. Values are exact integers.
Grid2D<double> squaredEuclideanDistanceTransform(const GridMask& obstacles);

/// Euclidean distance (cells) from each cell centre to the nearest obstacle cell centre: 0 on obstacles, +inf
/// everywhere when there is no obstacle.
Grid2D<float> euclideanDistanceTransform(const GridMask& obstacles);

/// Obstacles grown by a disc: 1 where the distance to the nearest obstacle cell centre is ≤ radius_cells, else 0
/// (radius 0 gives the obstacles back). Throws InputError for a negative or NaN radius.
GridMask inflateObstacles(const GridMask& obstacles, double radius_cells);

}  // namespace hnav
