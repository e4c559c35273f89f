#pragma once
/// @file
/// A robot's kinematic and mass model read from URDF (ch. 5.4): joint limits, velocity and effort limits, mimic
/// joints, link masses and inertial origins, forward kinematics of every link, the centre of mass, collision shapes
/// and self-collision checks. Kinematics run on KDL (via kdl_parser), collision checks on FCL; neither appears here.

#include <Eigen/Geometry>

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace hnav::coverage {

/// A movable joint (revolute, continuous or prismatic). Values are radians (metres for prismatic joints).
struct JointInfo {
  std::string name;
  int parent_link = -1;       ///< index into RobotModel::links()
  int child_link = -1;        ///< index into RobotModel::links()
  Eigen::Vector3d axis{0, 0, 1};  ///< unit axis in the child link's frame (= the joint frame)
  double lower = 0, upper = 0;    ///< position limits (rad); ±inf for continuous joints
  double velocity = 0;            ///< velocity limit (rad/s), 0 when the URDF gives none
  double effort = 0;              ///< effort limit (N·m), 0 when the URDF gives none
  int mimic_of = -1;              ///< joint this one copies (q = multiplier·q_src + offset), -1 when actuated
  double mimic_multiplier = 1, mimic_offset = 0;
};

/// A link: its parent in the tree, mass and centre of mass in its own frame.
struct LinkInfo {
  std::string name;
  int parent = -1;            ///< parent link index, -1 for the root
  int parent_joint = -1;      ///< index into joints() of the joint to the parent, -1 when fixed or the root
  double mass = 0;            ///< kg
  Eigen::Vector3d com = Eigen::Vector3d::Zero();  ///< inertial origin in the link frame (m)
};

/// One collision primitive attached to a link. Capsule: segment a–b with `radius`; Box: centred at `origin`
/// with full edge lengths `size`; Sphere: `radius` at `origin`; Cylinder: `radius`, length size.z() along origin's z.
struct CollisionShape {
  enum class Kind { Capsule, Box, Sphere, Cylinder };
  int link = -1;
  Kind kind = Kind::Sphere;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  ///< in the link frame
  Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();  ///< capsule ends, link frame (m)
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  ///< box edges / cylinder length (m)
  double radius = 0;                               ///< capsule, sphere, cylinder radius (m)
  bool fitted = false;  ///< true when fitted from joint frames because the URDF gave a mesh or nothing
};

/// How the model is built where the URDF lacks usable collision geometry.
struct RobotModelOptions {
  /// Radius (m) of the capsules fitted to links with mesh geometry (meshes are not loaded) or none, and half the
  /// least thickness of fitted boxes.
  double fitted_radius = 0.02;
  bool isValid(std::string* why = nullptr) const;
};

/// A URDF robot for kinematics: FK, centre of mass, chain IK and self-collision. A posture is a vector with one
/// value per entry of joints(); mimic joints are overwritten from their source by applyMimic().
class RobotModel {
 public:
  /// Reads `path`; throws InputError(path, …) when the file is missing, malformed or not a tree KDL can build.
  static RobotModel load(const std::string& path, const RobotModelOptions& options = {});
  /// The same from URDF text; `source` names it in error messages.
  static RobotModel fromString(const std::string& xml, const std::string& source,
                               const RobotModelOptions& options = {});
  RobotModel(RobotModel&&) noexcept;
  RobotModel& operator=(RobotModel&&) noexcept;
  ~RobotModel();

  const std::string& name() const;
  const std::vector<LinkInfo>& links() const;    ///< root first, every parent before its children
  const std::vector<JointInfo>& joints() const;  ///< movable joints, in the order of links()
  int linkIndex(const std::string& name) const;   ///< -1 when there is no such link
  int jointIndex(const std::string& name) const;  ///< -1 when there is no such movable joint
  double totalMass() const;                       ///< kg

  /// All joints at 0 clamped into their limits, mimic joints applied.
  Eigen::VectorXd zeroPosture() const;
  /// Sets every mimic joint from its source joint.
  void applyMimic(Eigen::VectorXd& q) const;
  /// True when every value is finite and within its joint's limits (tolerance `slack` rad).
  bool withinLimits(const Eigen::VectorXd& q, double slack = 1e-9) const;

  /// Pose of every link (indexed like links()) for posture q with the root link at `root`.
  std::vector<Eigen::Isometry3d> linkPoses(const Eigen::VectorXd& q,
                                           const Eigen::Isometry3d& root = Eigen::Isometry3d::Identity()) const;
  /// Centre of mass (m) in the frame of `root`'s parent, given the link poses from linkPoses().
  Eigen::Vector3d centerOfMass(const std::vector<Eigen::Isometry3d>& poses) const;

  /// Inverse kinematics of the chain from link `base` down to link `tip` (KDL's Levenberg–Marquardt solver):
  /// moves only the chain's joints in q (seeded from q) so that tip reaches `target` given in the base frame.
  /// Starts from q, and once more from the middle of the joint ranges when that does not converge (a straight
  /// knee is singular). Returns the remaining position error (m); +inf when the chain does not exist or holds a
  /// mimic joint.
  /// Joint limits are not enforced by the solver; check withinLimits() afterwards.
  double solveChainIk(const std::string& base, const std::string& tip, const Eigen::Isometry3d& target,
                      Eigen::VectorXd& q) const;

  const std::vector<CollisionShape>& collisionShapes() const;
  /// Link pairs checked for self-collision: every pair with shapes, less adjacent links and pairs that already
  /// touch at zeroPosture() (the reference posture's allowed-collision list, as MoveIt's setup assistant makes).
  const std::vector<std::pair<int, int>>& selfCollisionPairs() const;
  /// True when any checked pair collides at posture q; the first such pair goes to *pair.
  bool selfCollides(const Eigen::VectorXd& q, std::pair<int, int>* pair = nullptr) const;

  /// The opaque implementation (KDL tree, FCL objects); defined only in src/coverage.
  struct Impl;

 private:
  explicit RobotModel(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace hnav::coverage
