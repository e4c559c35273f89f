// The voxel grid: DDA traversal and line of sight against brute-force sampling, the free-space flood fill.
#include "hnav/coverage/voxel_map.hpp"

#include <gtest/gtest.h>

#include <random>
#include <set>

namespace hnav::coverage {
namespace {

VoxelMap randomMap(std::uint64_t seed, double density) {
  VoxelMap map(Eigen::Vector3d(-0.3, 0.2, 0.0), 0.1, Eigen::Vector3i(10, 9, 8));
  std::mt19937_64 rng(seed);
  std::bernoulli_distribution occupied(density);
  for (std::size_t i = 0; i < map.voxelCount(); ++i) {
    map.setState(i, occupied(rng) ? VoxelState::kOccupied : VoxelState::kFree);
  }
  return map;
}

Eigen::Vector3d randomPoint(const VoxelMap& map, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Eigen::Vector3d extent = map.size().cast<double>() * map.resolution();
  return map.origin() + Eigen::Vector3d(u(rng), u(rng), u(rng)).cwiseProduct(extent);
}

/// The voxels that fine samples of the segment fall in (every voxel the segment crosses for more than `step`).
std::set<std::size_t> sampledVoxels(const VoxelMap& map, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                    double step) {
  std::set<std::size_t> out;
  const int n = static_cast<int>((b - a).norm() / step) + 1;
  for (int k = 0; k <= n; ++k) {
    const Eigen::Vector3i v = map.worldToVoxel(a + (b - a) * (static_cast<double>(k) / n));
    if (map.inside(v)) out.insert(map.index(v));
  }
  return out;
}

TEST(VoxelMap, IndexAndCentreRoundTrip) {
  const VoxelMap map = randomMap(1, 0.0);
  for (std::size_t i = 0; i < map.voxelCount(); i += 7) {
    EXPECT_EQ(map.index(map.voxelOf(i)), i);
    EXPECT_EQ(map.worldToVoxel(map.centreOf(i)), map.voxelOf(i));
  }
  EXPECT_NEAR(map.floorZ(), 0.05, 1e-12);
}

TEST(VoxelMap, TraversalVisitsExactlyTheCrossedVoxelsFaceToFace) {
  const VoxelMap map = randomMap(2, 0.0);
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 300; ++trial) {
    const Eigen::Vector3d a = randomPoint(map, rng), b = randomPoint(map, rng);
    std::vector<std::size_t> walked;
    map.traverse(a, b, [&](std::size_t i) {
      walked.push_back(i);
      return true;
    });
    ASSERT_FALSE(walked.empty());
    EXPECT_EQ(walked.front(), map.index(map.worldToVoxel(a)));
    EXPECT_EQ(walked.back(), map.index(map.worldToVoxel(b)));
    for (std::size_t k = 1; k < walked.size(); ++k) {  // each step moves to a face neighbour
      EXPECT_EQ((map.voxelOf(walked[k]) - map.voxelOf(walked[k - 1])).cwiseAbs().sum(), 1);
    }
    const std::set<std::size_t> walked_set(walked.begin(), walked.end());
    EXPECT_EQ(walked_set.size(), walked.size()) << "a voxel visited twice";
    for (std::size_t i : sampledVoxels(map, a, b, 1e-4)) EXPECT_TRUE(walked_set.count(i)) << "missed voxel " << i;
  }
}

TEST(VoxelMap, TraversalClipsSegmentsThatStartOutside) {
  const VoxelMap map = randomMap(4, 0.0);
  const Eigen::Vector3d a = map.origin() + Eigen::Vector3d(-0.55, 0.35, 0.35);
  const Eigen::Vector3d b = map.origin() + Eigen::Vector3d(0.45, 0.35, 0.35);
  std::vector<Eigen::Vector3i> walked;
  map.traverse(a, b, [&](std::size_t i) {
    walked.push_back(map.voxelOf(i));
    return true;
  });
  ASSERT_EQ(walked.size(), 5U);
  EXPECT_EQ(walked.front(), Eigen::Vector3i(0, 3, 3));
  EXPECT_EQ(walked.back(), Eigen::Vector3i(4, 3, 3));
}

TEST(VoxelMap, LineOfSightAgreesWithBruteForceRayCasting) {
  const VoxelMap map = randomMap(5, 0.12);
  std::mt19937_64 rng(6);
  int blocked = 0, clear = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Eigen::Vector3d a = randomPoint(map, rng);
    const std::size_t target = static_cast<std::size_t>(rng() % map.voxelCount());
    const Eigen::Vector3d b = map.centreOf(target);
    bool brute = true;
    const std::size_t start = map.index(map.worldToVoxel(a));
    for (std::size_t i : sampledVoxels(map, a, b, 2e-5)) {
      if (i != target && i != start && map.occupied(i)) brute = false;
    }
    const bool dda = map.lineOfSight(a, b, target);
    EXPECT_EQ(dda, brute) << "trial " << trial;
    (dda ? clear : blocked) += 1;
  }
  EXPECT_GT(blocked, 200);  // both outcomes are exercised
  EXPECT_GT(clear, 200);
}

TEST(VoxelMap, FloodFillStopsAtAClosedShell) {
  VoxelMap map(Eigen::Vector3d::Zero(), 0.1, Eigen::Vector3i(9, 9, 9));
  for (int z = 2; z <= 6; ++z) {
    for (int y = 2; y <= 6; ++y) {
      for (int x = 2; x <= 6; ++x) {
        const bool shell = x == 2 || x == 6 || y == 2 || y == 6 || z == 2 || z == 6;
        if (shell) map.setState(map.index({x, y, z}), VoxelState::kOccupied);
      }
    }
  }
  const std::size_t filled = map.floodFillFree(map.index({0, 0, 0}));
  EXPECT_EQ(filled, 9U * 9 * 9 - 5 * 5 * 5);
  EXPECT_EQ(map.state(map.index({4, 4, 4})), VoxelState::kUnknown);
  EXPECT_TRUE(map.free(map.index({8, 8, 8})));
  // An opening lets the fill in.
  map.setState(map.index({2, 4, 4}), VoxelState::kUnknown);
  map.floodFillFree(map.index({0, 0, 0}));
  EXPECT_TRUE(map.free(map.index({4, 4, 4})));
  map.setRoi(map.index({4, 4, 4}), true);  // only occupied voxels can be ROI
  EXPECT_FALSE(map.isRoi(map.index({4, 4, 4})));
}

}  // namespace
}  // namespace hnav::coverage
