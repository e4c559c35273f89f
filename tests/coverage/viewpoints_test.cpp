// Candidate views: equal-area ray directions, visibility against brute-force ray casting, the utility map.
#include "hnav/coverage/viewpoints.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace hnav::coverage {
namespace {

TEST(EqualAreaDirections, UnitDirectionsEachInItsOwnCell) {
  for (int n : {512, 200, 18}) {
    const std::vector<Eigen::Vector3d> dirs = equalAreaDirections(n);
    ASSERT_EQ(dirs.size(), static_cast<std::size_t>(n));
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int i = 0; i < n; ++i) {
      EXPECT_NEAR(dirs[static_cast<std::size_t>(i)].norm(), 1.0, 1e-12);
      EXPECT_EQ(equalAreaCell(dirs[static_cast<std::size_t>(i)], n), i);
      sum += dirs[static_cast<std::size_t>(i)];
    }
    EXPECT_LT(sum.norm() / n, 1e-9) << "directions are balanced";
  }
}

TEST(EqualAreaDirections, CellsHoldEqualShareOfUniformDirections) {
  // Uniform directions on the sphere land in each of the 512 cells equally often (χ² test).
  constexpr int kCells = 512, kSamples = 512 * 200;
  std::vector<int> hits(kCells, 0);
  std::mt19937_64 rng(11);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int s = 0; s < kSamples; ++s) {
    const Eigen::Vector3d d = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    ++hits[static_cast<std::size_t>(equalAreaCell(d, kCells))];
  }
  const double expected = static_cast<double>(kSamples) / kCells;
  double chi2 = 0;
  for (int h : hits) chi2 += (h - expected) * (h - expected) / expected;
  // 511 degrees of freedom: mean 511, sd ≈ 32; unequal areas (e.g. polar cells twice the size) give thousands.
  EXPECT_LT(chi2, 511 + 5 * 32);
  // Nearest-direction neighbours are spread: no two directions closer than a third of the mean spacing.
  const std::vector<Eigen::Vector3d> dirs = equalAreaDirections(kCells);
  const double spacing = std::sqrt(4 * M_PI / kCells);
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    for (std::size_t j = i + 1; j < dirs.size(); ++j) EXPECT_GT((dirs[i] - dirs[j]).norm(), spacing / 3);
  }
}

/// A 2 m room: a wall of ROI voxels at x = 1.6–1.7 m, an occluding pillar in front of part of it.
VoxelMap wallMap() {
  VoxelMap map(Eigen::Vector3d(0, 0, 0), 0.1, Eigen::Vector3i(20, 20, 12));
  for (std::size_t i = 0; i < map.voxelCount(); ++i) map.setState(i, VoxelState::kFree);
  for (int y = 0; y < 20; ++y) {
    for (int z = 1; z < 12; ++z) {
      const std::size_t i = map.index({16, y, z});
      map.setState(i, VoxelState::kOccupied);
      map.setRoi(i, true);
    }
  }
  for (int z = 0; z < 12; ++z) map.setState(map.index({12, 9, z}), VoxelState::kOccupied);
  for (int y = 0; y < 20; ++y) {
    for (int x = 0; x < 20; ++x) map.setState(map.index({x, y, 0}), VoxelState::kOccupied);  // floor
  }
  return map;
}

TEST(Visibility, VisibleRoiEqualsBruteForceRayCasting) {
  const VoxelMap map = wallMap();
  const std::vector<std::size_t> roi = map.roiVoxels();
  CameraModel camera;
  camera.max_range = 1.8;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::size_t total = 0;
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    // Optical frame looking roughly along +x: z forward = world x.
    const double yaw = (u(rng) - 0.5) * 1.2, pitch = (u(rng) - 0.5) * 0.6;
    pose.linear() = cameraRotation(-M_PI / 2 + pitch, 0.0, -M_PI / 2 + yaw);
    pose.translation() = Eigen::Vector3d(0.2 + 0.8 * u(rng), 0.3 + 1.4 * u(rng), 0.3 + 0.5 * u(rng));
    const std::vector<std::uint32_t> seen = visibleRoi(map, roi, pose, camera);
    std::vector<std::uint32_t> brute;
    const Eigen::Vector3d eye = pose.translation();
    for (std::size_t r : roi) {
      const Eigen::Vector3d c = map.centreOf(r);
      if (!camera.sees(pose.inverse() * c)) continue;
      bool clear = true;
      for (int k = 0; k <= 20000 && clear; ++k) {  // march in 0.1 mm steps
        const Eigen::Vector3i v = map.worldToVoxel(eye + (c - eye) * (k / 20000.0));
        const std::size_t i = map.index(v);
        clear = !map.occupied(i) || i == r;
      }
      if (clear) brute.push_back(static_cast<std::uint32_t>(r));
    }
    EXPECT_EQ(seen, brute) << "trial " << trial;
    total += seen.size();
  }
  EXPECT_GT(total, 100U);
}

TEST(Visibility, FrustumAndRangeLimitWhatIsSeen) {
  CameraModel camera;
  EXPECT_TRUE(camera.sees({0, 0, 1}));
  EXPECT_FALSE(camera.sees({0, 0, -1}));
  EXPECT_FALSE(camera.sees({0, 0, 2}));  // beyond 1.5 m
  EXPECT_FALSE(camera.sees({0, 0, 0.05}));
  EXPECT_TRUE(camera.sees({std::tan(0.5) * 0.99, 0, 1}));   // horizontal half-angle 0.532 rad
  EXPECT_FALSE(camera.sees({std::tan(0.55), 0, 1}));
  EXPECT_FALSE(camera.sees({0, std::tan(0.45), 1}));       // vertical half-angle 0.416 rad
}

TEST(UtilityMap, RaysCountInFreeSpaceInFrontOfTheWall) {
  VoxelMap map = wallMap();
  for (std::size_t i = 0; i < map.voxelCount(); ++i) {  // behind the wall: outside the room
    if (map.voxelOf(i).x() > 16) map.setState(i, VoxelState::kUnknown);
  }
  CameraModel camera;
  ViewpointOptions options;
  const std::vector<std::uint32_t> counts = rayCounts(map, camera, options, 0.0, 10.0);
  const std::uint32_t front = counts[map.index({14, 15, 5})];
  EXPECT_GT(front, 10U);
  const std::size_t roi = map.roiVoxels().size();
  for (std::uint32_t c : counts) EXPECT_LE(c, roi) << "each ROI voxel counts once per free voxel";
  EXPECT_EQ(counts[map.index({17, 5, 5})], 0U) << "only free voxels count";
  EXPECT_EQ(counts[map.index({12, 9, 5})], 0U) << "occupied voxels count nothing";
  // Farther back more of the wall is in sight (close up, grazing rays end on the wall's neighbours); out of range
  // none.
  EXPECT_GT(counts[map.index({8, 15, 5})], 3 * front);
  EXPECT_EQ(counts[map.index({0, 15, 5})], 0U);
  // Random rays (Dornhege's baseline) find the same open region, with different counts.
  options.sampling = RaySampling::kRandom;
  const std::vector<std::uint32_t> random = rayCounts(map, camera, options, 0.0, 10.0);
  EXPECT_GT(random[map.index({8, 15, 5})], 10U);
  EXPECT_EQ(random[map.index({17, 5, 5})], 0U);
  EXPECT_NE(random, counts);
  // Height limits drop voxels outside the band.
  const std::vector<std::uint32_t> low = rayCounts(map, camera, ViewpointOptions{}, 0.0, 0.3);
  EXPECT_EQ(low[map.index({14, 15, 5})], 0U);
  EXPECT_GT(low[map.index({14, 15, 2})], 0U);
}

}  // namespace
}  // namespace hnav::coverage
