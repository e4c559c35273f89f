// Pictures of a plan: the geometry holds a cube per seen ROI voxel (green), per unseen one (red), the robot's
// shapes and frusta per pose; the ray-cast pictures show both colours. Runs on the small humanoid (no data needed).
#include "hnav/coverage/plan_render.hpp"

#include "coverage_fixtures.hpp"
#include "hnav/core/error.hpp"
#include "hnav/core/image.hpp"
#include "hnav/core/io.hpp"
#include "hnav/coverage/humanoid_urdf.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <map>

namespace hnav::coverage {
namespace {

TEST(PlanRender, CubesPerRoiVoxelRobotBoxesFrustaAndPicturesWithBothColours) {
  const RobotModel model = RobotModel::fromString(smallHumanoidUrdf(), "small humanoid");
  IrmOptions irm_options;
  irm_options.samples = 800;
  const InverseReachabilityMap irm = InverseReachabilityMap::build(model, irm_options);
  const scene::Scene s = testing::testRoom();
  const SceneMap map = voxeliseScene(s, scene::ArticulationState::uniform(s), {}, {}, Eigen::Vector2d(0.0, -1.0));
  CoveragePlannerOptions planner;
  planner.rounds = 1;
  planner.viewpoints.max_voxels = 30;
  planner.viewpoints.orientations = 8;
  const CoveragePlan plan = planCoverage(map, model, irm, planner);
  ASSERT_FALSE(plan.poses.empty());
  ASSERT_LT(plan.covered, plan.roi_voxels) << "the test needs seen and unseen voxels";
  PlanRenderOptions options;
  options.width = 200;
  options.height = 150;
  options.renderer = scene::RendererKind::kRayCast;
  const scene::PosedGeometry g = planGeometry(map, plan, model, options);
  std::map<std::uint32_t, std::size_t> vertices;  // object id → vertices (24 per box)
  for (std::uint32_t id : g.object_ids) ++vertices[id];
  EXPECT_EQ(vertices[2], 24 * plan.covered);
  EXPECT_EQ(vertices[3], 24 * (plan.roi_voxels - plan.covered));
  EXPECT_EQ(vertices[4], 24 * model.collisionShapes().size() * plan.poses.size());
  EXPECT_EQ(vertices[5], 24 * 8 * plan.poses.size()) << "eight frustum edges per pose";
  EXPECT_EQ(g.triangles.size(), g.positions.size() / 2);
  // Opened towards −x, −y (the overview's side), scene voxels near those outer faces go; every ROI voxel stays.
  const scene::PosedGeometry open = planGeometry(map, plan, model, options, std::numeric_limits<double>::infinity(),
                                                 Eigen::Vector2d(-0.45, -0.8));
  std::map<std::uint32_t, std::size_t> open_vertices;
  for (std::uint32_t id : open.object_ids) ++open_vertices[id];
  EXPECT_LT(open_vertices[1], vertices[1]) << "the block's face towards -y lies in the opened band";
  EXPECT_EQ(open_vertices[2], vertices[2]);
  EXPECT_EQ(open_vertices[3], vertices[3]);
  // A cut at 0.3 m leaves the shelf's upper voxels out.
  const scene::PosedGeometry cut = planGeometry(map, plan, model, options, 0.3);
  EXPECT_LT(cut.positions.size(), g.positions.size());
  for (std::size_t i = 0; i < cut.positions.size(); ++i) {
    if (cut.object_ids[i] <= 3) {
      EXPECT_LE(cut.positions[i].z(), map.voxels.floorZ() + 0.3 + map.voxels.resolution());
    }
  }
  hnav::testing::TempDir dir;
  const PlanRenderSummary summary = renderPlan(map, plan, model, options, dir.path());
  ASSERT_EQ(summary.files.size(), 2U);
  EXPECT_EQ(summary.renderer, "raycast (Embree)");
  const Image8 overview = decodePng(readFile(dir / "overview.png"), "overview.png");
  ASSERT_EQ(overview.width, 200);
  ASSERT_EQ(overview.channels, 3);
  std::size_t green = 0, red = 0;
  for (std::size_t p = 0; p + 2 < overview.pixels.size(); p += 3) {
    const int r = overview.pixels[p], gr = overview.pixels[p + 1], b = overview.pixels[p + 2];
    green += gr > 2 * r && gr > 2 * b ? 1 : 0;
    red += r > 2 * gr && r > 2 * b ? 1 : 0;
  }
  EXPECT_GT(green, 20U);
  EXPECT_GT(red, 20U);
  options.width = 4;
  EXPECT_THROW(renderPlan(map, plan, model, options, dir.path()), InputError);
}

}  // namespace
}  // namespace hnav::coverage
