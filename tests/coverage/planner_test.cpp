// Whole-body checks and the coverage planner on the test room with the Nao and a small seeded IRM.
#include "hnav/coverage/planner.hpp"

#include "coverage_fixtures.hpp"
#include "hnav/core/error.hpp"
#include "hnav/core/io.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

namespace hnav::coverage {
namespace {

class NaoRoom : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const auto path = findDataFile("robots/nao/nao.urdf");
    if (!path) return;
    model_ = new RobotModel(RobotModel::load(path->string()));
    IrmOptions options;
    options.samples = 1500;
    options.seed = 3;
    irm_ = new InverseReachabilityMap(InverseReachabilityMap::build(*model_, options));
    const scene::Scene s = testing::testRoom();
    map_ = new SceneMap(voxeliseScene(s, scene::ArticulationState::uniform(s), {}, {}, Eigen::Vector2d(0.0, -1.0)));
  }
  static void TearDownTestSuite() {
    delete map_;
    delete irm_;
    delete model_;
  }
  void SetUp() override {
    if (model_ == nullptr) GTEST_SKIP() << "skipped: " << (dataDirectory() / "robots/nao/nao.urdf").string() << " not found";
  }
  /// The camera pose that puts `entry`'s feet at (x, y) with yaw 0.
  static Eigen::Isometry3d cameraFor(const IrmEntry& entry, double x, double y) {
    Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
    base.translation() = Eigen::Vector3d(x, y, map_->voxels.floorZ());
    return base * entry.base_in_camera.inverse();
  }
  static RobotModel* model_;
  static InverseReachabilityMap* irm_;
  static SceneMap* map_;
};
RobotModel* NaoRoom::model_ = nullptr;
InverseReachabilityMap* NaoRoom::irm_ = nullptr;
SceneMap* NaoRoom::map_ = nullptr;

TEST_F(NaoRoom, WholeBodyChecksAcceptOpenFloorAndRejectEachKindOfClash) {
  const WholeBodyChecker checker(*map_, *model_, *irm_, BodyCheckOptions{});
  const auto& [bin, entries] = *irm_->bins().begin();
  const IrmEntry& entry = entries.front();
  BodyCheckStats stats;
  const auto ok = checker.check(cameraFor(entry, 0.0, -0.8), bin, &stats);
  ASSERT_TRUE(ok.has_value());
  EXPECT_EQ(ok->entry, &entry) << "the cheapest entry passes";
  EXPECT_LT((ok->base.translation() - Eigen::Vector3d(0.0, -0.8, 0.0)).norm(), 1e-6);
  EXPECT_LT((ok->camera.translation() - cameraFor(entry, 0.0, -0.8).translation()).norm(), 1e-6);
  // (1) standing inside the block: not reachable.
  EXPECT_FALSE(checker.check(cameraFor(entry, 0.8, 0.0), bin, &stats).has_value());
  EXPECT_GT(stats.unreachable, 0U);
  // (2) a foot over the block's edge while the base cell is still reachable.
  Eigen::Isometry3d near_block = Eigen::Isometry3d::Identity();
  near_block.translation() = Eigen::Vector3d(0.8, -0.36, 0.0);
  EXPECT_TRUE(checker.feetOnFreeFloor(Eigen::Isometry3d(Eigen::Translation3d(0.0, -0.8, 0.0))));
  EXPECT_FALSE(checker.feetOnFreeFloor(near_block));
  // (3) the body under the plate at torso height collides; in the open it does not.
  const Eigen::Isometry3d under_plate(Eigen::Translation3d(0.0, 0.9, 0.0));
  EXPECT_TRUE(checker.bodyCollides(checker.linkPoses(entry, under_plate)));
  EXPECT_FALSE(checker.bodyCollides(checker.linkPoses(entry, Eigen::Isometry3d(Eigen::Translation3d(0.0, -0.8, 0.0)))));
  // The reachable region is the start's component of the configuration space.
  EXPECT_EQ(checker.reachable()[*map_->floor.worldToCell({0.0, -1.0})], 1);
  EXPECT_EQ(checker.reachable()[*map_->floor.worldToCell({0.8, 0.0})], 0);
}

TEST_F(NaoRoom, PlanCoversTheObservableShelfWithAValidOpenTour) {
  CoveragePlannerOptions options;
  options.viewpoints.max_voxels = 120;
  const CoveragePlan plan = planCoverage(*map_, *model_, *irm_, options);
  ASSERT_FALSE(plan.poses.empty());
  const std::vector<std::size_t> roi = map_->voxels.roiVoxels();
  const std::set<std::size_t> roi_set(roi.begin(), roi.end());
  std::set<std::uint32_t> seen;
  std::set<int> ranks;
  const WholeBodyChecker checker(*map_, *model_, *irm_, options.body);
  for (const PlannedPose& p : plan.poses) {
    for (std::uint32_t v : p.visible) EXPECT_TRUE(roi_set.count(v)) << "only ROI voxels count";
    EXPECT_EQ(p.visible, visibleRoi(map_->voxels, roi, p.camera, options.camera)) << "what the real camera sees";
    seen.insert(p.visible.begin(), p.visible.end());
    ranks.insert(p.rank);
    // The stance is reachable, the feet on free floor, the body clear of the scene.
    EXPECT_EQ(checker.reachable()[*map_->floor.worldToCell(p.base.translation().head<2>())], 1);
    EXPECT_TRUE(checker.feetOnFreeFloor(p.base));
    EXPECT_GT(p.newly_covered, 0U);
  }
  EXPECT_EQ(ranks.size(), plan.poses.size()) << "each pose visited once";
  EXPECT_EQ(seen.size(), plan.covered);
  ASSERT_EQ(plan.coverage_curve.size(), plan.poses.size());
  for (std::size_t k = 1; k < plan.coverage_curve.size(); ++k) EXPECT_GT(plan.coverage_curve[k], plan.coverage_curve[k - 1]);
  EXPECT_EQ(plan.coverage_curve.back(), plan.covered);
  // The open tour: legs from the start through every pose, each at least the straight line.
  ASSERT_EQ(plan.legs_m.size(), plan.poses.size());
  Eigen::Vector2d from = map_->start;
  double total = 0;
  for (std::size_t k = 0; k < plan.poses.size(); ++k) {
    const Eigen::Vector2d to = plan.poses[k].base.translation().head<2>();
    EXPECT_GE(plan.legs_m[k] + 2 * map_->voxels.resolution(), (to - from).norm());
    total += plan.legs_m[k];
    from = to;
  }
  EXPECT_NEAR(total, plan.tour_length_m, 1e-9);
  // Against the exhaustive check: what the plan covers is observable, and it covers nearly all of that.
  const std::vector<std::uint8_t> observable = observableRoi(*map_, *model_, *irm_, options);
  std::size_t n = 0, both = 0;
  for (std::size_t i : roi) {
    n += observable[i];
    both += observable[i] != 0 && plan.covered_flags[i] != 0 ? 1 : 0;
  }
  EXPECT_GT(n, roi.size() / 5);
  EXPECT_GE(static_cast<double>(both), 0.9 * static_cast<double>(n)) << both << " of " << n << " observable";
  // Same seed, same plan.
  const CoveragePlan again = planCoverage(*map_, *model_, *irm_, options);
  nlohmann::json a = plan.toJson(*model_, *map_), b = again.toJson(*model_, *map_);
  a.erase("seconds");
  b.erase("seconds");
  EXPECT_EQ(a, b);
  EXPECT_EQ(a["poses"].size(), plan.poses.size());
  EXPECT_TRUE(a["poses"][0]["joints_rad"].contains("HeadPitch"));
}

/// Share of the observable ROI voxels that `plan` covers.
double coverageOfObservable(const CoveragePlan& plan, const std::vector<std::uint8_t>& observable) {
  std::size_t n = 0, both = 0;
  for (std::size_t i = 0; i < observable.size(); ++i) {
    n += observable[i];
    both += observable[i] != 0 && plan.covered_flags[i] != 0 ? 1 : 0;
  }
  return n > 0 ? static_cast<double>(both) / static_cast<double>(n) : 0.0;
}

// The plate at the bottom of a drawer is seen only from close by, looking down over its walls: a single round of
// few count-ranked candidates misses most of it; candidates aimed at the voxels left unseen find them.
TEST_F(NaoRoom, AimedCandidatesFindWhatTheCountRankedRoundsMiss) {
  const scene::Scene s = testing::drawerRoom();
  const SceneMap map = voxeliseScene(s, scene::ArticulationState::uniform(s), {}, {}, Eigen::Vector2d(0.0, -1.0));
  CoveragePlannerOptions options;
  options.rounds = 1;
  options.viewpoints.max_voxels = 20;
  options.viewpoints.orientations = 6;
  const std::vector<std::uint8_t> observable = observableRoi(map, *model_, *irm_, options);
  ASSERT_GT(std::count(observable.begin(), observable.end(), 1), 10);
  options.aim.enabled = false;
  const CoveragePlan plain = planCoverage(map, *model_, *irm_, options);
  options.aim.enabled = true;
  const CoveragePlan aimed = planCoverage(map, *model_, *irm_, options);
  EXPECT_EQ(plain.aimed_candidates, 0U);
  EXPECT_GT(aimed.aimed_valid, 0U);
  EXPECT_LT(coverageOfObservable(plain, observable), 0.95);
  EXPECT_GE(coverageOfObservable(aimed, observable), 0.95);
  EXPECT_GT(aimed.covered, plain.covered);
  options.aim.positions = 0;
  EXPECT_THROW(planCoverage(map, *model_, *irm_, options), InputError);
}

// A panel 2 cm in front of the target's face shares its voxels: the face is hidden from in front (not from
// behind the panel's plane), and fewer ROI voxels are observable than without the panel.
TEST_F(NaoRoom, APanelSharingTheTargetsVoxelsHidesItsFace) {
  const scene::Scene closed = testing::panelRoom(true), open = testing::panelRoom(false);
  const SceneMap with = voxeliseScene(closed, scene::ArticulationState::uniform(closed), {}, {}, Eigen::Vector2d(0, -1));
  const SceneMap without = voxeliseScene(open, scene::ArticulationState::uniform(open), {}, {}, Eigen::Vector2d(0, -1));
  EXPECT_GT(with.voxels.occluderCount(), 0U);
  EXPECT_EQ(without.voxels.occluderCount(), 0U);
  ASSERT_EQ(with.voxels.roiVoxels(), without.voxels.roiVoxels()) << "the panel changes what is hidden, not the ROI";
  // The face's voxels, seen head-on from 0.8 m in front at mid-height.
  Eigen::Isometry3d camera = Eigen::Isometry3d::Identity();
  camera.linear() << 1, 0, 0, 0, 0, 1, 0, -1, 0;  // optical z along +y, x right, y down
  camera.translation() = Eigen::Vector3d(0.0, -0.1, 0.2);
  const CameraModel model;
  const std::vector<std::size_t> roi = with.voxels.roiVoxels();
  const auto front = visibleRoi(without.voxels, roi, camera, model);
  const auto hidden = visibleRoi(with.voxels, roi, camera, model);
  EXPECT_GT(front.size(), 20U);
  EXPECT_TRUE(hidden.empty()) << hidden.size() << " face voxels seen through the panel";
  for (std::uint32_t v : front) {
    EXPECT_TRUE(with.voxels.hiddenFrom(v, camera.translation()));
    EXPECT_FALSE(with.voxels.hiddenFrom(v, with.voxels.centreOf(v) + Eigen::Vector3d(0, 0.2, 0)));
  }
  CoveragePlannerOptions options;
  const auto count = [&](const SceneMap& m) {
    const std::vector<std::uint8_t> o = observableRoi(m, *model_, *irm_, options);
    return std::count(o.begin(), o.end(), 1);
  };
  EXPECT_LT(count(with), count(without));
}

TEST_F(NaoRoom, PlyAndMismatchedInputs) {
  hnav::testing::TempDir dir;
  CoveragePlannerOptions options;
  options.viewpoints.max_voxels = 20;
  options.viewpoints.orientations = 4;
  const CoveragePlan plan = planCoverage(*map_, *model_, *irm_, options);
  writeCoveragePly(*map_, plan, dir / "c.ply");
  const std::string ply = readFile(dir / "c.ply");
  EXPECT_NE(ply.find("element vertex " + std::to_string(plan.roi_voxels + plan.poses.size())), std::string::npos);
  options.camera.max_range = -1;
  EXPECT_THROW(planCoverage(*map_, *model_, *irm_, options), InputError);
}

}  // namespace
}  // namespace hnav::coverage
