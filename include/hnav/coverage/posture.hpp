#pragma once
/// @file
/// Whole-body postures of a humanoid standing on both feet (ch. 5.4) and their cost (eq. 5.2–5.4).
///
/// Both feet flat on the floor close a kinematic loop, so a posture is not sampled joint by joint: it is made from
/// a torso pose relative to the feet (height, forward offset, hip lean) by solving each leg's inverse kinematics
/// (KDL's Levenberg–Marquardt solver, from the link below the shared hip yaw-pitch joint down to the sole), plus
/// the head's yaw and pitch. The thesis used the vendor's whole-body controller as its posture generator instead.
/// The base frame is the point on the floor midway between the soles, x forward, z up.

#include "hnav/coverage/robot_model.hpp"

#include <optional>
#include <string>

namespace hnav::coverage {

/// Which links and joints of the URDF play which role, and the foot geometry (defaults: the Nao).
struct HumanoidSpec {
  std::string torso_link = "torso";
  std::string left_sole = "l_sole", right_sole = "r_sole";
  /// First link of each leg's IK chain (below the hip yaw-pitch joint, which the IK does not move).
  std::string left_leg_base = "LPelvis", right_leg_base = "RPelvis";
  std::string head_yaw_joint = "HeadYaw", head_pitch_joint = "HeadPitch";
  std::string camera_link = "CameraTop_optical_frame";
  double foot_separation = 0.1;  ///< lateral distance between the sole frames (m)
  /// Sole rectangle in the sole frame (m): x from -heel to +toe, y ±half_width (Nao: its FSR corner positions).
  double toe = 0.07025, heel = 0.03025, half_width = 0.0299;
  bool isValid(std::string* why = nullptr) const;
};

/// The sampled parameters of a posture (ch. 5.7.1: head orientations, torso heights 24–32 cm, hip lean).
struct PostureParams {
  double head_yaw = 0, head_pitch = 0;  ///< rad
  double torso_height = 0.31;           ///< torso frame above the floor (m)
  double torso_x = 0;                   ///< torso frame ahead of the feet's midpoint (m)
  double lean = 0;                      ///< torso pitch (rad, positive bends forward)
};

/// A whole-body posture standing on both feet, expressed in the base frame.
struct Posture {
  Eigen::VectorXd q;                       ///< one value per RobotModel::joints()
  Eigen::Isometry3d torso;                 ///< torso link pose
  Eigen::Isometry3d camera;                ///< camera link pose
  Eigen::Vector3d com;                     ///< centre of mass (m)
  double left_weight = 0.5;                ///< share of the weight on the left foot, in [0, 1]
  double support_margin = 0;               ///< distance (m) of the CoM's floor projection inside the support polygon (< 0: outside)
  double ik_error = 0;                     ///< the larger of the two soles' position errors (m)
};

/// Cost terms of a posture (eq. 5.4: c = k_w·c_w + k_t·Δt + k_p·P).
struct PostureCost {
  double weight_ratio = 1;  ///< r of eq. 5.2
  double c_w = 0;           ///< stability cost, eq. 5.3, in [0, 1]
  double dt = 0;            ///< time (s) from the walking posture: max over joints of |Δq| / velocity limit
  double power = 0;         ///< static-load term P: Σ_j (τ_j / effort_j)² over actuated joints
  double total = 0;         ///< c
};

/// Weights of the cost and the acceptance limits of postures.
struct PostureOptions {
  double m = 3;     ///< weight-ratio clamp of eq. 5.2 (the thesis: 3)
  double k_w = 1;   ///< weight of the stability cost
  double k_t = 1;   ///< weight (1/s) of the time to reach the posture
  double k_p = 1;   ///< weight of the static-load term
  double ik_tolerance = 1e-3;    ///< largest accepted sole position error (m)
  double min_support_margin = 0; ///< the CoM's projection must lie at least this far inside the polygon (m)
  bool isValid(std::string* why = nullptr) const;
};

/// Makes the posture for `params`, seeding the leg IK from `seed` (arms and other joints are kept from seed).
/// Returns nothing, with the reason in *why, when the IK misses the sole by more than options.ik_tolerance, a
/// joint leaves its limits, the CoM projection is outside the support polygon (by min_support_margin), or the
/// body collides with itself.
std::optional<Posture> makePosture(const RobotModel& model, const HumanoidSpec& spec, const PostureParams& params,
                                   const Eigen::VectorXd& seed, const PostureOptions& options,
                                   std::string* why = nullptr);

/// The default walking posture (knees slightly bent, upright, head straight), the reference for Δt.
std::optional<Posture> walkingPosture(const RobotModel& model, const HumanoidSpec& spec,
                                      const PostureOptions& options, std::string* why = nullptr);

/// Signed distance (m) from point p (x, y) to the boundary of the convex hull of both soles at `poses`:
/// positive inside. Static stability means the CoM's floor projection has a non-negative margin.
double supportMargin(const RobotModel& model, const HumanoidSpec& spec, const std::vector<Eigen::Isometry3d>& poses,
                     const Eigen::Vector2d& p);

/// Cost of `posture` relative to `walking` (eq. 5.2–5.4). The thesis measured the feet's pressure sensors and the
/// motor currents on the real robot; here both are modelled statically: the weight splits between the feet by the
/// lever rule along the line joining the soles, and each joint's torque τ_j is the gravity moment of the links it
/// carries plus the floor's reaction at the soles it carries (P ∝ Σ (τ/τ_max)², copper loss with current ∝ torque).
PostureCost postureCost(const RobotModel& model, const HumanoidSpec& spec, const Posture& posture,
                        const Posture& walking, const PostureOptions& options);

}  // namespace hnav::coverage
