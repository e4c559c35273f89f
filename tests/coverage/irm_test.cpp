// Inverse reachability map: seeded builds, bins consistent with the stored poses, SQLite round trip, bad files.
#include "hnav/coverage/irm.hpp"
#include "hnav/coverage/humanoid_urdf.hpp"

#include "hnav/core/error.hpp"
#include "hnav/core/io.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

namespace hnav::coverage {
namespace {

class NaoIrm : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto path = findDataFile("robots/nao/nao.urdf");
    if (!path) GTEST_SKIP() << "skipped: " << (dataDirectory() / "robots/nao/nao.urdf").string() << " not found";
    model_ = std::make_unique<RobotModel>(RobotModel::load(path->string()));
    options_.samples = 200;
    options_.seed = 7;
  }
  std::unique_ptr<RobotModel> model_;
  IrmOptions options_;
};

TEST_F(NaoIrm, EntriesStandOnBothSolesAndSitInTheirCameraBin) {
  IrmBuildSummary summary;
  const InverseReachabilityMap map = InverseReachabilityMap::build(*model_, options_, &summary);
  EXPECT_EQ(summary.samples, 200U);
  EXPECT_GT(summary.accepted, 20U);
  EXPECT_EQ(map.entryCount(), summary.accepted);
  const int torso = model_->linkIndex("torso"), camera = model_->linkIndex("CameraTop_optical_frame");
  const int left = model_->linkIndex("l_sole"), right = model_->linkIndex("r_sole");
  for (const auto& [bin, entries] : map.bins()) {
    for (std::size_t i = 0; i < entries.size(); ++i) {
      const IrmEntry& entry = entries[i];
      if (i > 0) {
        EXPECT_LE(entries[i - 1].cost.total, entry.cost.total);
      }
      const Eigen::Isometry3d camera_in_base = entry.base_in_camera.inverse();
      EXPECT_EQ(map.binOf(camera_in_base), bin);
      // From the stored joints alone: place the camera where the entry says and look at the soles.
      const auto in_root = model_->linkPoses(entry.q);
      const Eigen::Isometry3d root = camera_in_base * in_root[static_cast<std::size_t>(camera)].inverse();
      const auto poses = model_->linkPoses(entry.q, root);
      EXPECT_LT((poses[static_cast<std::size_t>(left)].translation() - Eigen::Vector3d(0, 0.05, 0)).norm(), 1e-3);
      EXPECT_LT((poses[static_cast<std::size_t>(right)].translation() - Eigen::Vector3d(0, -0.05, 0)).norm(), 1e-3);
      const double torso_z = poses[static_cast<std::size_t>(torso)].translation().z();
      EXPECT_GE(torso_z, 0.24 - 1e-9);
      EXPECT_LE(torso_z, 0.32 + 1e-9);
    }
  }
}

TEST_F(NaoIrm, SeededBuildsAgreeAndSurviveSqlite) {
  options_.samples = 60;
  const InverseReachabilityMap a = InverseReachabilityMap::build(*model_, options_);
  const InverseReachabilityMap b = InverseReachabilityMap::build(*model_, options_);
  ASSERT_EQ(a.entryCount(), b.entryCount());
  ASSERT_GT(a.entryCount(), 0U);
  hnav::testing::TempDir dir;
  const std::string path = (dir / "irm.sqlite").string();
  a.save(path);
  const InverseReachabilityMap loaded = InverseReachabilityMap::load(path);
  EXPECT_EQ(loaded.entryCount(), a.entryCount());
  EXPECT_EQ(loaded.info()["bins"], a.info()["bins"]);
  EXPECT_EQ(loaded.jointNames().size(), model_->joints().size());
  for (const auto& [bin, entries] : a.bins()) {
    const std::vector<IrmEntry>& other = loaded.query(bin);
    ASSERT_EQ(other.size(), entries.size());
    for (std::size_t i = 0; i < entries.size(); ++i) {
      EXPECT_LT((other[i].q - entries[i].q).norm(), 1e-12);
      EXPECT_LT((other[i].base_in_camera.matrix() - entries[i].base_in_camera.matrix()).norm(), 1e-9);
      EXPECT_DOUBLE_EQ(other[i].cost.total, entries[i].cost.total);
    }
  }
}

TEST(Irm, BadFilesAndOptionsAreInputErrors) {
  hnav::testing::TempDir dir;
  const std::string garbage = (dir / "garbage.sqlite").string();
  writeFileAtomic(garbage, std::string(4096, 'x'));
  try {
    (void)InverseReachabilityMap::load(garbage);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(garbage), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)InverseReachabilityMap::load((dir / "missing.sqlite").string()), InputError);
  IrmOptions options;
  options.samples = 0;
  EXPECT_FALSE(options.isValid());
  options = {};
  options.max_torso_height = 0.2;  // below the minimum
  EXPECT_FALSE(options.isValid());
}

}  // namespace
}  // namespace hnav::coverage

namespace hnav::coverage {
namespace {

// The small humanoid written in code stands in its walking posture and fills an IRM at the Nao's camera heights,
// so the demo and runs without $HNAV_DATA_DIR have a robot.
TEST(SmallHumanoid, LoadsStandsAndFillsAnIrm) {
  const RobotModel model = RobotModel::fromString(smallHumanoidUrdf(), "small humanoid");
  EXPECT_EQ(model.name(), "small_humanoid");
  const int mimic = model.jointIndex("RHipYawPitch");
  ASSERT_GE(mimic, 0);
  EXPECT_EQ(model.joints()[static_cast<std::size_t>(mimic)].mimic_of, model.jointIndex("LHipYawPitch"));
  std::string why;
  const std::optional<Posture> walking = walkingPosture(model, HumanoidSpec{}, PostureOptions{}, &why);
  ASSERT_TRUE(walking.has_value()) << why;
  EXPECT_GT(walking->support_margin, 0.0);
  IrmOptions options;
  options.samples = 300;
  IrmBuildSummary summary;
  const InverseReachabilityMap irm = InverseReachabilityMap::build(model, options, &summary);
  EXPECT_GT(summary.accepted, 60U);
  const nlohmann::json info = irm.info();
  EXPECT_GT(info["camera_height_m"][0].get<double>(), 0.25);
  EXPECT_LT(info["camera_height_m"][1].get<double>(), 0.6);
}

}  // namespace
}  // namespace hnav::coverage
