// Robot model: FK against hand-computed positions, mimic joints, centre of mass, bad input, Nao at zero posture.
#include "hnav/coverage/robot_model.hpp"

#include "hnav/core/error.hpp"
#include "hnav/core/io.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace hnav::coverage {
namespace {

// Two revolute links (z then y), a fixed tip and a third link whose joint mimics the first (×2, +0.1).
constexpr const char* kTwoLinks = R"(<robot name="arm">
  <link name="base"/>
  <link name="link1"><inertial><mass value="1"/><origin xyz="0.1 0 0"/>
    <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <link name="link2"><inertial><mass value="3"/><origin xyz="0.15 0 0"/>
    <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <link name="tip"/>
  <link name="follower"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="link1"/><origin xyz="0 0 0.1"/>
    <axis xyz="0 0 1"/><limit lower="-3" upper="3" velocity="2" effort="5"/></joint>
  <joint name="j2" type="revolute"><parent link="link1"/><child link="link2"/><origin xyz="0.2 0 0"/>
    <axis xyz="0 1 0"/><limit lower="-2" upper="2" velocity="1" effort="4"/></joint>
  <joint name="fix" type="fixed"><parent link="link2"/><child link="tip"/><origin xyz="0.3 0 0"/></joint>
  <joint name="j3" type="revolute"><parent link="link2"/><child link="follower"/><origin xyz="0 0 0"/>
    <axis xyz="1 0 0"/><limit lower="-9" upper="9" velocity="1" effort="1"/>
    <mimic joint="j1" multiplier="2" offset="0.1"/></joint>
</robot>)";

Eigen::Vector3d position(const RobotModel& model, const std::vector<Eigen::Isometry3d>& poses,
                         const std::string& link) {
  const int index = model.linkIndex(link);
  EXPECT_GE(index, 0) << link;
  return poses[static_cast<std::size_t>(index)].translation();
}

TEST(RobotModel, ForwardKinematicsMatchesHandComputedPositions) {
  const RobotModel model = RobotModel::fromString(kTwoLinks, "two links");
  ASSERT_EQ(model.joints().size(), 3U);
  Eigen::VectorXd q = model.zeroPosture();
  q[model.jointIndex("j1")] = M_PI / 2;
  q[model.jointIndex("j2")] = M_PI / 2;
  model.applyMimic(q);
  const auto poses = model.linkPoses(q);
  // link2 sits 0.2 m along link1's x, which j1 turned onto world y; j2 turns the 0.3 m tip offset onto -z.
  EXPECT_LT((position(model, poses, "link2") - Eigen::Vector3d(0, 0.2, 0.1)).norm(), 1e-12);
  EXPECT_LT((position(model, poses, "tip") - Eigen::Vector3d(0, 0.2, -0.2)).norm(), 1e-12);
  EXPECT_DOUBLE_EQ(model.joints()[1].velocity, 1.0);
  EXPECT_DOUBLE_EQ(model.joints()[0].effort, 5.0);
}

TEST(RobotModel, MimicJointFollowsItsSource) {
  const RobotModel model = RobotModel::fromString(kTwoLinks, "two links");
  Eigen::VectorXd q = model.zeroPosture();
  EXPECT_NEAR(q[model.jointIndex("j3")], 0.1, 1e-12);  // 2·0 + 0.1
  q[model.jointIndex("j1")] = 0.7;
  model.applyMimic(q);
  EXPECT_NEAR(q[model.jointIndex("j3")], 1.5, 1e-12);
  EXPECT_EQ(model.joints()[static_cast<std::size_t>(model.jointIndex("j3"))].mimic_of, model.jointIndex("j1"));
}

TEST(RobotModel, CentreOfMassOfTwoLinksByHand) {
  const RobotModel model = RobotModel::fromString(kTwoLinks, "two links");
  EXPECT_DOUBLE_EQ(model.totalMass(), 4.0);
  Eigen::VectorXd q = model.zeroPosture();
  q[model.jointIndex("j1")] = M_PI / 2;
  model.applyMimic(q);
  // link1's CoM at (0, 0.1, 0.1) with 1 kg, link2's at (0, 0.35, 0.1) with 3 kg.
  const Eigen::Vector3d com = model.centerOfMass(model.linkPoses(q));
  EXPECT_LT((com - Eigen::Vector3d(0, (0.1 + 3 * 0.35) / 4, 0.1)).norm(), 1e-12);
}

TEST(RobotModel, ChainIkReachesTarget) {
  const RobotModel model = RobotModel::fromString(kTwoLinks, "two links");
  Eigen::VectorXd q = model.zeroPosture();
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  // Reachable by j1 = 0.4, j2 = -0.6: compute it by FK, then solve from zero.
  Eigen::VectorXd truth = q;
  truth[model.jointIndex("j1")] = 0.4;
  truth[model.jointIndex("j2")] = -0.6;
  model.applyMimic(truth);
  target = model.linkPoses(truth)[static_cast<std::size_t>(model.linkIndex("tip"))];
  EXPECT_LT(model.solveChainIk("base", "tip", target, q), 1e-6);
  EXPECT_NEAR(q[model.jointIndex("j1")], 0.4, 1e-4);
  EXPECT_NEAR(q[model.jointIndex("j3")], 0.9, 1e-4);  // the mimic joint follows the solved j1
  EXPECT_TRUE(std::isinf(model.solveChainIk("tip", "nowhere", target, q)));
}

TEST(RobotModel, MalformedUrdfNamesTheFile) {
  hnav::testing::TempDir dir;
  const auto path = dir / "broken.urdf";
  writeFileAtomic(path, std::string(kTwoLinks).substr(0, 300));
  try {
    (void)RobotModel::load(path.string());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)RobotModel::load((dir / "missing.urdf").string()), InputError);
  std::string bad_mass = kTwoLinks;
  bad_mass.replace(bad_mass.find("mass value=\"3\""), 14, "mass value=\"nan\"");
  EXPECT_THROW((void)RobotModel::fromString(bad_mass, "nan mass"), InputError);  // urdfdom would read 0
  std::string negative = kTwoLinks;
  negative.replace(negative.find("mass value=\"3\""), 14, "mass value=\"-3\"");
  EXPECT_THROW((void)RobotModel::fromString(negative, "negative mass"), InputError);
  RobotModelOptions options;
  options.fitted_radius = -1;
  EXPECT_FALSE(options.isValid());
  EXPECT_THROW((void)RobotModel::fromString(kTwoLinks, "two links", options), InputError);
}

TEST(RobotModel, NaoAtZeroPostureMatchesUrdfOrigins) {
  HNAV_REQUIRE_DATA(urdf, "robots/nao/nao.urdf");
  const RobotModel model = RobotModel::load(urdf.string());
  const Eigen::VectorXd q = model.zeroPosture();
  const auto poses = model.linkPoses(q);
  // Sums of the joint origins from the torso: hip (0, ±0.05, -0.085), thigh 0.1, tibia 0.1029, sole 0.04511.
  const double sole_z = -0.085 - 0.1 - 0.1029 - 0.04511;
  EXPECT_LT((position(model, poses, "l_sole") - Eigen::Vector3d(0, 0.05, sole_z)).norm(), 1e-9);
  EXPECT_LT((position(model, poses, "r_sole") - Eigen::Vector3d(0, -0.05, sole_z)).norm(), 1e-9);
  // Neck 0.1265 above the torso, camera (0.05871, 0, 0.06364) from the head; its optical z axis looks forward,
  // pitched down by the mount's 0.0209435 rad.
  const Eigen::Isometry3d& camera = poses[static_cast<std::size_t>(model.linkIndex("CameraTop_optical_frame"))];
  EXPECT_LT((camera.translation() - Eigen::Vector3d(0.05871, 0, 0.1265 + 0.06364)).norm(), 1e-9);
  const double pitch = 0.0209435;
  EXPECT_LT((camera.linear().col(2) - Eigen::Vector3d(std::cos(pitch), 0, -std::sin(pitch))).norm(), 1e-6);
  EXPECT_NEAR(model.totalMass(), 5.305402, 1e-6);
  EXPECT_FALSE(model.selfCollides(q));
}

TEST(RobotModel, NaoHipYawPitchMimicMirrorsTheLegs) {
  HNAV_REQUIRE_DATA(urdf, "robots/nao/nao.urdf");
  const RobotModel model = RobotModel::load(urdf.string());
  Eigen::VectorXd q = model.zeroPosture();
  q[model.jointIndex("LHipYawPitch")] = -0.5;
  model.applyMimic(q);
  EXPECT_DOUBLE_EQ(q[model.jointIndex("RHipYawPitch")], -0.5);
  const auto poses = model.linkPoses(q);
  const Eigen::Vector3d left = position(model, poses, "l_sole"), right = position(model, poses, "r_sole");
  EXPECT_GT((left - Eigen::Vector3d(0, 0.05, -0.33301)).norm(), 0.01);  // the legs moved
  EXPECT_LT((right - Eigen::Vector3d(left.x(), -left.y(), left.z())).norm(), 1e-9);  // mirror images
}

TEST(RobotModel, NaoSelfCollisionDetectsCrossedLegs) {
  HNAV_REQUIRE_DATA(urdf, "robots/nao/nao.urdf");
  const RobotModel model = RobotModel::load(urdf.string());
  ASSERT_FALSE(model.selfCollisionPairs().empty());
  Eigen::VectorXd q = model.zeroPosture();
  // Both hips rolled inwards as far as they go swing the shanks through each other.
  q[model.jointIndex("LHipRoll")] = model.joints()[static_cast<std::size_t>(model.jointIndex("LHipRoll"))].lower;
  q[model.jointIndex("RHipRoll")] = model.joints()[static_cast<std::size_t>(model.jointIndex("RHipRoll"))].upper;
  std::pair<int, int> hit{-1, -1};
  EXPECT_TRUE(model.selfCollides(q, &hit));
  EXPECT_GE(hit.first, 0);
}

}  // namespace
}  // namespace hnav::coverage
