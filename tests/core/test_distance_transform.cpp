// Tests for hnav/core/distance_transform.hpp against brute force over all obstacle cells.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <stdexcept>
#include <utility>
#include <vector>

#include "hnav/core/distance_transform.hpp"
#include "hnav/core/error.hpp"

namespace hnav {
namespace {

constexpr double kInfDistance = std::numeric_limits<double>::infinity();

GridMask randomObstacles(std::mt19937& rng, int width, int height, double fraction) {
  GridMask mask(width, height, 0);
  std::bernoulli_distribution obstacle(fraction);
  for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = obstacle(rng) ? 1 : 0;
  return mask;
}

/// Squared distance from every cell to the nearest obstacle, by trying every obstacle. O(n²).
Grid2D<double> bruteForceSquared(const GridMask& obstacles) {
  std::vector<Cell> sites;
  for (int y = 0; y < obstacles.height(); ++y) {
    for (int x = 0; x < obstacles.width(); ++x) {
      if (obstacles(x, y) != 0) sites.push_back(Cell{x, y});
    }
  }
  Grid2D<double> out(obstacles.width(), obstacles.height(), kInfDistance);
  for (int y = 0; y < obstacles.height(); ++y) {
    for (int x = 0; x < obstacles.width(); ++x) {
      for (const Cell& s : sites) {
        const double dx = x - s.x;
        const double dy = y - s.y;
        out(x, y) = std::min(out(x, y), dx * dx + dy * dy);
      }
    }
  }
  return out;
}

void expectMatchesBruteForce(const GridMask& obstacles) {
  const Grid2D<double> expected = bruteForceSquared(obstacles);
  const Grid2D<double> squared = squaredEuclideanDistanceTransform(obstacles);
  const Grid2D<float> distance = euclideanDistanceTransform(obstacles);
  ASSERT_EQ(squared.width(), obstacles.width());
  ASSERT_EQ(squared.height(), obstacles.height());
  ASSERT_EQ(distance.width(), obstacles.width());
  ASSERT_EQ(distance.height(), obstacles.height());
  for (int y = 0; y < obstacles.height(); ++y) {
    for (int x = 0; x < obstacles.width(); ++x) {
      // Exact: squared distances are integers and the transform must get every one right.
      ASSERT_EQ(squared(x, y), expected(x, y)) << "cell (" << x << ", " << y << ") of " << obstacles.width()
                                               << " x " << obstacles.height();
      ASSERT_EQ(distance(x, y), static_cast<float>(std::sqrt(expected(x, y))));
    }
  }
}

TEST(DistanceTransform, EqualsBruteForceOnRandomGrids) {
  std::mt19937 rng(2024);
  const std::vector<std::pair<int, int>> sizes = {{1, 1},  {1, 2},   {2, 1},  {1, 40}, {40, 1},
                                                  {7, 5},  {33, 17}, {17, 33}, {64, 64}, {101, 3}};
  for (const auto& [w, h] : sizes) {
    for (double fraction : {0.002, 0.02, 0.1, 0.5, 0.9}) {
      expectMatchesBruteForce(randomObstacles(rng, w, h, fraction));
    }
  }
}

TEST(DistanceTransform, NoObstaclesIsInfiniteAllObstaclesIsZero) {
  for (const auto& [w, h] : std::vector<std::pair<int, int>>{{1, 1}, {1, 9}, {9, 1}, {13, 8}}) {
    const Grid2D<float> none = euclideanDistanceTransform(GridMask(w, h, 0));
    for (std::size_t i = 0; i < none.size(); ++i) EXPECT_EQ(none[i], std::numeric_limits<float>::infinity());
    const Grid2D<float> all = euclideanDistanceTransform(GridMask(w, h, 1));
    for (std::size_t i = 0; i < all.size(); ++i) EXPECT_EQ(all[i], 0.0F);
  }
  EXPECT_EQ(euclideanDistanceTransform(GridMask{}).size(), 0U);
}

TEST(DistanceTransform, SingleObstacleGivesEuclideanDistances) {
  GridMask mask(20, 11, 0);
  mask(4, 7) = 255;  // any non-zero value is an obstacle
  const Grid2D<float> d = euclideanDistanceTransform(mask);
  for (int y = 0; y < 11; ++y) {
    for (int x = 0; x < 20; ++x) {
      EXPECT_FLOAT_EQ(d(x, y), static_cast<float>(std::hypot(x - 4, y - 7)));
    }
  }
}

TEST(DistanceTransform, SparseObstaclesOnALargerGrid) {
  // Few, far-apart sites stress the lower envelope (long parabola chains, wide empty columns).
  std::mt19937 rng(5);
  for (int trial = 0; trial < 4; ++trial) expectMatchesBruteForce(randomObstacles(rng, 150, 120, 0.0008));
}

TEST(DistanceTransform, InflationMatchesBruteForce) {
  std::mt19937 rng(77);
  for (int trial = 0; trial < 6; ++trial) {
    const GridMask obstacles = randomObstacles(rng, 30 + trial * 7, 25, 0.03);
    const Grid2D<double> squared = bruteForceSquared(obstacles);
    for (double radius : {0.0, 0.5, 1.0, std::sqrt(2.0), 2.0, 2.5, 3.7, 10.0}) {
      const GridMask inflated = inflateObstacles(obstacles, radius);
      ASSERT_EQ(inflated.width(), obstacles.width());
      for (std::size_t i = 0; i < obstacles.size(); ++i) {
        const bool expected = std::sqrt(squared[i]) <= radius;
        ASSERT_EQ(inflated[i] != 0, expected) << "radius " << radius << " index " << i;
        if (obstacles[i] != 0) {
          EXPECT_EQ(inflated[i], 1);
        }
      }
    }
  }
  // Radius 0 gives the obstacles back (as 0/1); a radius covering the grid fills it.
  GridMask one(5, 5, 0);
  one(2, 2) = 1;
  EXPECT_EQ(inflateObstacles(one, 0.0).data(), one.data());
  auto count = [](const GridMask& mask) {
    int n = 0;
    for (std::uint8_t v : mask.data()) n += v;
    return n;
  };
  EXPECT_EQ(count(inflateObstacles(one, 1.0)), 5);  // the plus shape
  EXPECT_EQ(count(inflateObstacles(one, std::sqrt(2.0))), 9);
  EXPECT_THROW(inflateObstacles(one, -1.0), hnav::InputError);
  EXPECT_THROW(inflateObstacles(one, std::nan("")), hnav::InputError);
}

}  // namespace
}  // namespace hnav
