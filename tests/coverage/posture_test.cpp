// Postures of the Nao: leg IK reaches the soles, static stability, the cost terms of eq. 5.2–5.4.
#include "hnav/coverage/posture.hpp"

#include "hnav/core/error.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace hnav::coverage {
namespace {

class NaoPosture : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto path = findDataFile("robots/nao/nao.urdf");
    if (!path) GTEST_SKIP() << "skipped: " << (dataDirectory() / "robots/nao/nao.urdf").string() << " not found";
    model_ = std::make_unique<RobotModel>(RobotModel::load(path->string()));
  }
  const RobotModel& model() const { return *model_; }
  Eigen::Vector3d linkPosition(const Posture& posture, const std::string& link) const {
    const Eigen::Isometry3d root =
        posture.torso * model().linkPoses(posture.q)[static_cast<std::size_t>(model().linkIndex("torso"))].inverse();
    return model().linkPoses(posture.q, root)[static_cast<std::size_t>(model().linkIndex(link))].translation();
  }
  std::unique_ptr<RobotModel> model_;
  HumanoidSpec spec_;
  PostureOptions options_;
};

TEST_F(NaoPosture, DefaultPostureIsStaticallyStableAndReachesTheSoles) {
  std::string why;
  const auto walking = walkingPosture(model(), spec_, options_, &why);
  ASSERT_TRUE(walking) << why;
  EXPECT_LT(walking->ik_error, 1e-3);
  EXPECT_LT((linkPosition(*walking, "l_sole") - Eigen::Vector3d(0, 0.05, 0)).norm(), 1e-3);
  EXPECT_LT((linkPosition(*walking, "r_sole") - Eigen::Vector3d(0, -0.05, 0)).norm(), 1e-3);
  EXPECT_GT(walking->support_margin, 0.0);
  EXPECT_NEAR(walking->left_weight, 0.5, 0.02);  // left–right symmetric robot, arms alike
  EXPECT_NEAR(walking->torso.translation().z(), 0.31, 1e-12);
  // The camera sits above the torso: neck 0.1265 plus the head's 0.06364 at zero head angles.
  EXPECT_NEAR(walking->camera.translation().z(), 0.31 + 0.1265 + 0.06364, 1e-6);
  const PostureCost cost = postureCost(model(), spec_, *walking, *walking, options_);
  EXPECT_NEAR(cost.dt, 0.0, 1e-12);
  EXPECT_LT(cost.c_w, 0.01);
  EXPECT_GT(cost.power, 0.0);  // the bent knees carry the body
  std::printf("walking: margin %.4f m, left weight %.4f, com (%.4f, %.4f, %.4f), P %.4f, ik %.2g m\n",
              walking->support_margin, walking->left_weight, walking->com.x(), walking->com.y(), walking->com.z(),
              cost.power, walking->ik_error);
}

TEST_F(NaoPosture, IkReachesSoleTargetsAcrossTorsoHeights) {
  const auto walking = walkingPosture(model(), spec_, options_);
  ASSERT_TRUE(walking);
  for (const double height : {0.26, 0.28, 0.30, 0.32}) {
    PostureParams params;
    params.torso_height = height;
    std::string why;
    const auto posture = makePosture(model(), spec_, params, walking->q, options_, &why);
    ASSERT_TRUE(posture) << height << ": " << why;
    EXPECT_LT((linkPosition(*posture, "l_sole") - Eigen::Vector3d(0, 0.05, 0)).norm(), 1e-3) << height;
    EXPECT_LT((linkPosition(*posture, "r_sole") - Eigen::Vector3d(0, -0.05, 0)).norm(), 1e-3) << height;
  }
  PostureParams too_high;
  too_high.torso_height = 0.40;  // legs are 0.333 m long when straight
  std::string why;
  EXPECT_FALSE(makePosture(model(), spec_, too_high, walking->q, options_, &why));
  EXPECT_NE(why.find("IK"), std::string::npos) << why;
}

TEST_F(NaoPosture, LeaningFarIsRejectedAsUnstable) {
  const auto walking = walkingPosture(model(), spec_, options_);
  ASSERT_TRUE(walking);
  PostureParams lean;
  lean.torso_height = 0.28;
  lean.torso_x = 0.06;  // torso well ahead of the toes' support
  lean.lean = 0.5;
  std::string why;
  EXPECT_FALSE(makePosture(model(), spec_, lean, walking->q, options_, &why));
  EXPECT_NE(why.find("support polygon"), std::string::npos) << why;
}

TEST_F(NaoPosture, CostGrowsWithHeadMotionAndOffCentreWeight) {
  const auto walking = walkingPosture(model(), spec_, options_);
  ASSERT_TRUE(walking);
  PostureParams turn;
  turn.head_yaw = 1.0;
  std::string why;
  const auto turned = makePosture(model(), spec_, turn, walking->q, options_, &why);
  ASSERT_TRUE(turned) << why;
  const PostureCost cost = postureCost(model(), spec_, *turned, *walking, options_);
  // The head yaw is the slowest joint to move here: 1 rad at its 8.26797 rad/s limit.
  EXPECT_NEAR(cost.dt, 1.0 / 8.26797, 1e-3);
  // Weight ratio by hand: a 70 / 30 split gives r = 7/3 and c_w = (4/3)² / 4.
  Posture shifted = *walking;
  shifted.left_weight = 0.7;
  const PostureCost off = postureCost(model(), spec_, shifted, *walking, options_);
  EXPECT_NEAR(off.weight_ratio, 0.7 / 0.3, 1e-9);
  EXPECT_NEAR(off.c_w, std::pow(0.7 / 0.3 - 1, 2) / 4, 1e-9);
  shifted.left_weight = 1.0;  // single support: r clamps to m
  EXPECT_NEAR(postureCost(model(), spec_, shifted, *walking, options_).c_w, 1.0, 1e-12);
  EXPECT_NEAR(cost.total, options_.k_w * cost.c_w + options_.k_t * cost.dt + options_.k_p * cost.power, 1e-12);
}

TEST_F(NaoPosture, BentPosturesLoadTheLegsMore) {
  const auto walking = walkingPosture(model(), spec_, options_);
  ASSERT_TRUE(walking);
  PostureParams low;
  low.torso_height = 0.26;
  const auto crouch = makePosture(model(), spec_, low, walking->q, options_);
  ASSERT_TRUE(crouch);
  EXPECT_GT(postureCost(model(), spec_, *crouch, *walking, options_).power,
            postureCost(model(), spec_, *walking, *walking, options_).power);
}

TEST(PostureOptions, RejectsOutOfRangeValues) {
  PostureOptions options;
  EXPECT_TRUE(options.isValid());
  options.m = 1;
  EXPECT_FALSE(options.isValid());
  options = {};
  options.k_p = std::nan("");
  std::string why;
  EXPECT_FALSE(options.isValid(&why));
  EXPECT_NE(why.find("k_p"), std::string::npos);
  HumanoidSpec spec;
  spec.half_width = 0;
  EXPECT_FALSE(spec.isValid());
}

}  // namespace
}  // namespace hnav::coverage
