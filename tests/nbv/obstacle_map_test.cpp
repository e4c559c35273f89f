// The floor grid of a scene: what blocks the robot, in which cells.

#include <gtest/gtest.h>

#include "hnav/core/error.hpp"
#include "hnav/nbv/obstacle_map.hpp"
#include "hnav/scene/generator.hpp"
#include "options_check.hpp"
#include "primitives.hpp"

namespace hnav::nbv {
namespace {

// A 2 m × 1 m floor (top at z = 0), a 0.2 m cube standing on it at x ∈ [0.5, 0.7], y ∈ [0.4, 0.6], a shelf
// floating at 1.5 m and a camera surface just above the floor.
scene::Scene testScene() {
  scene::Scene s;
  s.nodes.push_back(scene::Node{"Scene", -1, {}, Eigen::Affine3d::Identity(), {}, 0});
  auto add = [&](const std::string& name, const Eigen::Vector3d& centre, const Eigen::Vector3d& half) {
    scene::Mesh mesh;
    mesh.name = name;
    scene::detail::appendBox(mesh, Eigen::Affine3d(Eigen::Translation3d(centre)), half);
    s.meshes.push_back(mesh);
    s.nodes.push_back(scene::Node{name, 0, {}, Eigen::Affine3d::Identity(), {static_cast<int>(s.meshes.size()) - 1}, 0});
    s.nodes[0].children.push_back(static_cast<int>(s.nodes.size()) - 1);
  };
  add("floor", {1.0, 0.5, -0.05}, {1.0, 0.5, 0.05});
  add("cube", {0.6, 0.5, 0.1}, {0.1, 0.1, 0.1});
  add("shelf", {1.5, 0.5, 1.55}, {0.3, 0.3, 0.05});
  add("FloorProjection", {1.0, 0.5, 0.001}, {1.0, 0.5, 0.0005});
  s.classify();
  return s;
}

TEST(ObstacleMap, BlocksExactlyTheCellsUnderObstaclesInTheBand) {
  const scene::Scene s = testScene();
  ObstacleMapOptions options;
  options.cells = 40;  // 0.05 m cells: 40 × 20
  const FloorGrid grid = obstacleMap(s, scene::ArticulationState::uniform(s), options);
  ASSERT_EQ(grid.obstacles.width(), 40);
  ASSERT_EQ(grid.obstacles.height(), 20);
  EXPECT_NEAR(grid.resolution, 0.05, 1e-9);
  EXPECT_NEAR(grid.floor_z, 0.0, 1e-6);
  EXPECT_NEAR(grid.origin.x(), 0.0, 1e-6);
  int blocked = 0;
  for (int y = 0; y < 20; ++y) {
    for (int x = 0; x < 40; ++x) {
      const Eigen::Vector2d c = grid.cellCentre(Cell{x, y});
      // The cube covers cells 10–13 × 8–11 (its faces lie on cell borders, so the conservative test may also
      // take the neighbours those faces touch).
      const bool inside = c.x() > 0.5 && c.x() < 0.7 && c.y() > 0.4 && c.y() < 0.6;
      const bool near = c.x() > 0.45 && c.x() < 0.75 && c.y() > 0.35 && c.y() < 0.65;
      if (inside) {
        EXPECT_EQ(grid.obstacles(x, y), 1) << x << "," << y;
      }
      if (!near) {
        EXPECT_EQ(grid.obstacles(x, y), 0) << x << "," << y;  // the shelf and the surface never block
      }
      blocked += grid.obstacles(x, y);
    }
  }
  EXPECT_GE(blocked, 16);
  // A taller band takes the shelf in.
  options.max_height = 2.0;
  const FloorGrid tall = obstacleMap(s, scene::ArticulationState::uniform(s), options);
  EXPECT_EQ(tall.obstacles(30, 10), 1);
  EXPECT_EQ(grid.obstacles(30, 10), 0);
}

TEST(ObstacleMap, GeneratedKitchenHasWallsAndFreeFloor) {
  scene::GeneratorOptions generator;
  generator.textures = false;
  const scene::Scene s = scene::generateScene(generator);
  ObstacleMapOptions options;
  options.cells = 64;
  const FloorGrid grid = obstacleMap(s, scene::ArticulationState::uniform(s), options);
  std::size_t blocked = 0;
  for (std::uint8_t v : grid.obstacles.data()) blocked += v;
  EXPECT_GT(blocked, grid.obstacles.size() / 20);  // walls and cupboards
  EXPECT_LT(blocked, grid.obstacles.size() / 2);   // and a free floor in the middle
  // Opening every door blocks at least as much floor as closed ones.
  const FloorGrid open = obstacleMap(s, scene::ArticulationState::uniform(s, 1.0), options);
  std::size_t blocked_open = 0;
  for (std::uint8_t v : open.obstacles.data()) blocked_open += v;
  EXPECT_GE(blocked_open, blocked);
}

TEST(ObstacleMap, RejectsBadInput) {
  scene::Scene s = testScene();
  hnav::testing::expectRejected<ObstacleMapOptions>([](auto& o) { o.cells = 1; }, "cells");
  hnav::testing::expectRejected<ObstacleMapOptions>([](auto& o) { o.max_height = o.min_height; }, "max_height");
  hnav::testing::expectRejected<ObstacleMapOptions>([](auto& o) { o.min_height = std::nan(""); }, "min_height");
  s.nodes[1].name = "ground";
  s.classify();
  EXPECT_THROW(obstacleMap(s, scene::ArticulationState::uniform(s)), InputError);
  EXPECT_THROW(padGrid(GridMask(4, 4, 0), 3, 4, 1), std::logic_error);
  const GridMask padded = padGrid(GridMask(2, 1, 0), 3, 2, 1);
  EXPECT_EQ(padded(1, 0), 0);
  EXPECT_EQ(padded(2, 0), 1);
  EXPECT_EQ(padded(0, 1), 1);
}

}  // namespace
}  // namespace hnav::nbv
