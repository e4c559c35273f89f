// The planner's map: voxelised meshes, ROI rules, the floor layer and floor map, up-axis, OctoMap round trip.
#include "hnav/coverage/scene_map.hpp"

#include "coverage_fixtures.hpp"
#include "hnav/core/error.hpp"
#include "hnav/scene/generator.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace hnav::coverage {
namespace {

using testing::testRoom;

SceneMap roomMap(const RoiSelection& roi = {}, const SceneMapOptions& options = {}) {
  const scene::Scene s = testRoom();
  return voxeliseScene(s, scene::ArticulationState::uniform(s), roi, options);
}

TEST(SceneMap, VoxelisesTheRoomWithItsRoiAboveTheFloor) {
  const SceneMap map = roomMap();
  const VoxelMap& v = map.voxels;
  EXPECT_NEAR(v.floorZ(), 0.0, 1e-9);
  const VoxelMap::Counts counts = v.counts();
  EXPECT_GT(counts.roi, 100U);
  EXPECT_GT(counts.free, 10000U);
  for (std::size_t i : v.roiVoxels()) {
    const Eigen::Vector3d c = v.centreOf(i);
    EXPECT_GT(v.voxelOf(i).z(), 0) << "the floor is filtered out of the ROI";
    // Inside the shelf's box (grown by a voxel).
    const Eigen::Vector3d d = (c - Eigen::Vector3d(-1.0, 0.9, 0.3)).cwiseAbs();
    EXPECT_TRUE((d.array() <= Eigen::Array3d(0.25, 0.15, 0.35)).all()) << c.transpose();
  }
  // The floor layer is occupied under the room; the block stands on the floor map, open floor is free.
  EXPECT_TRUE(v.occupied(v.index(v.worldToVoxel({0.0, -1.0, 0.0}))));
  EXPECT_TRUE(map.floor.isOccupied(*map.floor.worldToCell({0.8, 0.0})));
  EXPECT_TRUE(map.floor.isFree(*map.floor.worldToCell({0.0, -1.0})));
  EXPECT_TRUE(map.floor.isFree(*map.floor.worldToCell(map.start)));
  // Free space above the floor, none inside the block (its shell encloses it).
  EXPECT_TRUE(v.free(v.index(v.worldToVoxel({0.0, -1.0, 0.4}))));
  EXPECT_FALSE(v.free(v.index(v.worldToVoxel({0.8, 0.0, 0.2}))));
}

TEST(SceneMap, RoiByNodeMaterialAndBox) {
  const std::size_t by_default = roomMap().voxels.counts().roi;
  RoiSelection node;
  node.add("node:target_shelf");
  EXPECT_EQ(roomMap(node).voxels.counts().roi, by_default);
  RoiSelection material;
  material.add("material:red");
  EXPECT_EQ(roomMap(material).voxels.counts().roi, by_default);
  RoiSelection box;
  box.add("box:0.5,-0.5,-1,1.1,0.5,2");  // the block, not the floor under it
  const SceneMap boxed = roomMap(box);
  EXPECT_GT(boxed.voxels.counts().roi, 50U);
  for (std::size_t i : boxed.voxels.roiVoxels()) EXPECT_GT(boxed.voxels.voxelOf(i).z(), 0);
  RoiSelection bad;
  EXPECT_THROW(bad.add("shape:cube"), InputError);
  EXPECT_THROW(bad.add("box:1,2,3"), InputError);
  EXPECT_THROW(bad.add("box:0,0,0,1,nan,1"), InputError);
  RoiSelection missing;
  missing.add("node:sofa");
  EXPECT_THROW(roomMap(missing), InputError);
  RoiSelection empty_box;
  empty_box.add("box:5,5,5,6,6,6");
  EXPECT_THROW(roomMap(empty_box), InputError);
  EXPECT_THROW(voxeliseScene(testRoom(), scene::ArticulationState::uniform(testRoom()), {}, {}, Eigen::Vector2d(0.8, 0.0)),
               InputError)
      << "a start inside the block";
}

TEST(SceneMap, UpAxisTurnsAYUpFileUpright) {
  // The same room stored y-up (z → y): read with --up-axis y it gives the same voxels.
  const Eigen::Matrix3d to_y_up = upAxisRotation("y").transpose();
  const scene::Scene stored = testRoom(to_y_up);
  SceneMapOptions options;
  options.up_axis = "y";
  const SceneMap turned = voxeliseScene(stored, scene::ArticulationState::uniform(stored), {}, options);
  const SceneMap upright = roomMap();
  EXPECT_EQ(turned.voxels.counts().roi, upright.voxels.counts().roi);
  EXPECT_EQ(turned.voxels.counts().occupied, upright.voxels.counts().occupied);
  EXPECT_NEAR(turned.voxels.floorZ(), 0.0, 1e-6);
  // Read as stored (z-up) the floor stands on edge and the shelf falls below it: nothing to observe.
  EXPECT_THROW(voxeliseScene(stored, scene::ArticulationState::uniform(stored), {}, {}), InputError);
  options.up_axis = "w";
  EXPECT_FALSE(options.isValid());
  EXPECT_THROW(upAxisRotation("up"), InputError);
}

TEST(SceneMap, OctomapRoundTripKeepsTheOccupiedVoxels) {
  hnav::testing::TempDir dir;
  const SceneMap map = roomMap();
  const Eigen::Vector3d shift = saveOctomap(map.voxels, dir / "room.bt");
  EXPECT_LE(shift.cwiseAbs().maxCoeff(), 0.025 + 1e-9) << "less than half a voxel onto OctoMap's lattice";
  RoiSelection box;
  box.add("box:-1.3,0.7,-0.1,-0.7,1.1,0.7");  // the floor layer under it is filtered out
  const SceneMap back = loadOctomap(dir / "room.bt", box, {});
  EXPECT_EQ(back.voxels.counts().occupied, map.voxels.counts().occupied);
  EXPECT_NEAR(back.voxels.resolution(), 0.05, 1e-9);
  EXPECT_NEAR(back.voxels.floorZ(), map.voxels.floorZ() - shift.z(), 1e-6);
  EXPECT_EQ(back.voxels.counts().roi, map.voxels.counts().roi) << "the box holds exactly the shelf";
  // Bad files name themselves.
  std::ofstream(dir / "bad.bt") << "# Octomap OcTree binary file\nid OcTree\nsize 12\nres 0.05\ndata\nxx";
  EXPECT_THROW(loadOctomap(dir / "bad.bt", {}, {}), InputError);
  std::ofstream(dir / "text.bt") << "hello";
  try {
    loadOctomap(dir / "text.bt", {}, {});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), (dir / "text.bt").string());
  }
  RoiSelection by_node;
  by_node.add("node:x");
  EXPECT_THROW(loadOctomap(dir / "room.bt", by_node, {}), InputError);
}

TEST(SceneMap, OpenDoorsLetFreeSpaceIntoTheCupboards) {
  scene::GeneratorOptions generator;
  generator.seed = 4;
  generator.textures = false;
  const scene::Scene s = scene::generateScene(generator);
  SceneMapOptions options;
  options.resolution = 0.05;
  const SceneMap closed = voxeliseScene(s, scene::ArticulationState::uniform(s, 0.0), {}, options);
  const SceneMap open = voxeliseScene(s, scene::ArticulationState::uniform(s, 1.0), {}, options);
  // ROI voxels with a free face neighbour: none while the cupboards are shut, many once open.
  auto exposed = [](const VoxelMap& v) {
    std::size_t n = 0;
    for (std::size_t i : v.roiVoxels()) {
      const Eigen::Vector3i c = v.voxelOf(i);
      for (const Eigen::Vector3i& o : {Eigen::Vector3i(1, 0, 0), Eigen::Vector3i(-1, 0, 0), Eigen::Vector3i(0, 1, 0),
                                       Eigen::Vector3i(0, -1, 0), Eigen::Vector3i(0, 0, 1)}) {
        if (v.inside(c + o) && v.free(v.index(c + o))) {
          ++n;
          break;
        }
      }
    }
    return n;
  };
  EXPECT_GT(exposed(open.voxels), 10 * exposed(closed.voxels) + 10);
}

}  // namespace
}  // namespace hnav::coverage
