// Postures from a torso pose by leg IK, static stability on the feet's support polygon, and the cost eq. 5.2–5.4.
#include "hnav/coverage/posture.hpp"

#include "hnav/core/error.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace hnav::coverage {

namespace {

constexpr double kGravity = 9.81;        // m/s²
constexpr double kIkAngleTolerance = 0.01;  // rad: the soles must end up flat on the floor

/// Link and joint indices the spec names; throws InputError("humanoid spec", …) when one is missing.
struct Roles {
  int torso, left_sole, right_sole, left_base, right_base, camera, head_yaw, head_pitch;
};

Roles resolve(const RobotModel& model, const HumanoidSpec& spec) {
  requireValid(spec, "humanoid spec");
  auto link = [&](const std::string& name) {
    const int index = model.linkIndex(name);
    if (index < 0) throw InputError("humanoid spec", "the robot has no link '" + name + "'");
    return index;
  };
  auto joint = [&](const std::string& name) {
    const int index = model.jointIndex(name);
    if (index < 0) throw InputError("humanoid spec", "the robot has no movable joint '" + name + "'");
    return index;
  };
  return {link(spec.torso_link),    link(spec.left_sole),     link(spec.right_sole),
          link(spec.left_leg_base), link(spec.right_leg_base), link(spec.camera_link),
          joint(spec.head_yaw_joint), joint(spec.head_pitch_joint)};
}

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
}

/// Convex hull, counter-clockwise (Andrew's monotone chain).
std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> points) {
  std::sort(points.begin(), points.end(),
            [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  std::vector<Eigen::Vector2d> hull(2 * points.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);
  return hull;
}

/// Solves one leg; returns the sole's remaining position error (m), +inf when the sole is not flat.
double solveLeg(const RobotModel& model, const std::string& base, int base_link, int sole_link,
                const Eigen::Isometry3d& root, const Eigen::Isometry3d& sole_target, Eigen::VectorXd& q) {
  const Eigen::Isometry3d pelvis = root * model.linkPoses(q)[static_cast<std::size_t>(base_link)];
  const Eigen::Isometry3d target = pelvis.inverse() * sole_target;
  const std::string& tip = model.links()[static_cast<std::size_t>(sole_link)].name;
  const double error = model.solveChainIk(base, tip, target, q);
  const Eigen::Isometry3d reached = root * model.linkPoses(q)[static_cast<std::size_t>(sole_link)];
  const double angle = Eigen::AngleAxisd(reached.linear().transpose() * sole_target.linear()).angle();
  return angle <= kIkAngleTolerance ? error : std::numeric_limits<double>::infinity();
}

}  // namespace

bool HumanoidSpec::isValid(std::string* why) const {
  return checkRange(foot_separation, 0.0, 2.0, "foot_separation", why, true) &&
         checkRange(toe, -1.0, 1.0, "toe", why) && checkRange(heel, -1.0, 1.0, "heel", why) &&
         checkRange(toe + heel, 0.0, 2.0, "toe + heel", why, true) &&
         checkRange(half_width, 0.0, 1.0, "half_width", why, true);
}

bool PostureOptions::isValid(std::string* why) const {
  return checkRange(m, 1.0, 1e6, "m", why, true) && checkRange(k_w, 0.0, 1e9, "k_w", why) &&
         checkRange(k_t, 0.0, 1e9, "k_t", why) && checkRange(k_p, 0.0, 1e9, "k_p", why) &&
         checkRange(ik_tolerance, 0.0, 0.1, "ik_tolerance", why, true) &&
         checkRange(min_support_margin, -1.0, 1.0, "min_support_margin", why);
}

double supportMargin(const RobotModel& model, const HumanoidSpec& spec, const std::vector<Eigen::Isometry3d>& poses,
                     const Eigen::Vector2d& p) {
  std::vector<Eigen::Vector2d> corners;
  for (const std::string& sole : {spec.left_sole, spec.right_sole}) {
    const Eigen::Isometry3d& pose = poses[static_cast<std::size_t>(model.linkIndex(sole))];
    for (const double x : {spec.toe, -spec.heel}) {
      for (const double y : {spec.half_width, -spec.half_width}) corners.push_back((pose * Eigen::Vector3d(x, y, 0)).head<2>());
    }
  }
  const std::vector<Eigen::Vector2d> hull = convexHull(corners);
  double margin = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d& a = hull[i];
    const Eigen::Vector2d& b = hull[(i + 1) % hull.size()];
    margin = std::min(margin, cross(a, b, p) / (b - a).norm());  // signed distance to the edge's line
  }
  return margin;
}

std::optional<Posture> makePosture(const RobotModel& model, const HumanoidSpec& spec, const PostureParams& params,
                                   const Eigen::VectorXd& seed, const PostureOptions& options, std::string* why) {
  requireValid(options, "posture options");
  const Roles roles = resolve(model, spec);
  auto reject = [&](const std::string& reason) -> std::optional<Posture> {
    if (why != nullptr) *why = reason;
    return std::nullopt;
  };
  if (seed.size() != static_cast<Eigen::Index>(model.joints().size())) return reject("seed has the wrong size");
  Posture posture;
  posture.q = seed;
  posture.q[roles.head_yaw] = params.head_yaw;
  posture.q[roles.head_pitch] = params.head_pitch;
  model.applyMimic(posture.q);
  // Place the root so that the torso gets the requested pose in the base frame.
  posture.torso = Eigen::Isometry3d::Identity();
  posture.torso.translation() = Eigen::Vector3d(params.torso_x, 0, params.torso_height);
  posture.torso.linear() = Eigen::AngleAxisd(params.lean, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Isometry3d root =
      posture.torso * model.linkPoses(posture.q)[static_cast<std::size_t>(roles.torso)].inverse();
  Eigen::Isometry3d left = Eigen::Isometry3d::Identity(), right = Eigen::Isometry3d::Identity();
  left.translation().y() = spec.foot_separation / 2;
  right.translation().y() = -spec.foot_separation / 2;
  posture.ik_error = std::max(solveLeg(model, spec.left_leg_base, roles.left_base, roles.left_sole, root, left, posture.q),
                              solveLeg(model, spec.right_leg_base, roles.right_base, roles.right_sole, root, right, posture.q));
  if (!(posture.ik_error <= options.ik_tolerance)) return reject("leg IK does not reach the soles");
  if (!model.withinLimits(posture.q, 1e-6)) return reject("a joint leaves its limits");
  const std::vector<Eigen::Isometry3d> poses = model.linkPoses(posture.q, root);
  posture.camera = poses[static_cast<std::size_t>(roles.camera)];
  posture.com = model.centerOfMass(poses);
  posture.support_margin = supportMargin(model, spec, poses, posture.com.head<2>());
  if (posture.support_margin < options.min_support_margin) return reject("centre of mass outside the support polygon");
  // Lever rule along the line joining the soles: the share of the weight each foot carries.
  const Eigen::Vector2d pl = poses[static_cast<std::size_t>(roles.left_sole)].translation().head<2>();
  const Eigen::Vector2d pr = poses[static_cast<std::size_t>(roles.right_sole)].translation().head<2>();
  posture.left_weight = std::clamp((posture.com.head<2>() - pr).dot(pl - pr) / (pl - pr).squaredNorm(), 0.0, 1.0);
  if (model.selfCollides(posture.q)) return reject("the body collides with itself");
  return posture;
}

std::optional<Posture> walkingPosture(const RobotModel& model, const HumanoidSpec& spec,
                                      const PostureOptions& options, std::string* why) {
  Eigen::VectorXd seed = model.zeroPosture();
  return makePosture(model, spec, PostureParams{}, seed, options, why);
}

PostureCost postureCost(const RobotModel& model, const HumanoidSpec& spec, const Posture& posture,
                        const Posture& walking, const PostureOptions& options) {
  requireValid(options, "posture options");
  const Roles roles = resolve(model, spec);
  PostureCost cost;
  const double heavy = std::max(posture.left_weight, 1 - posture.left_weight);
  const double light = std::min(posture.left_weight, 1 - posture.left_weight);
  // Eq. 5.2 writes r = 0 when one foot carries nothing; we use r = m there, so single support costs the most, as
  // Fig. 5.3 describes, rather than less than a 3:1 split.
  cost.weight_ratio = light > 0 ? std::min(heavy / light, options.m) : options.m;
  cost.c_w = (cost.weight_ratio - 1) * (cost.weight_ratio - 1) / ((options.m - 1) * (options.m - 1));
  const std::vector<JointInfo>& joints = model.joints();
  for (std::size_t j = 0; j < joints.size(); ++j) {
    if (joints[j].mimic_of >= 0 || joints[j].velocity <= 0) continue;
    const auto i = static_cast<Eigen::Index>(j);
    cost.dt = std::max(cost.dt, std::abs(posture.q[i] - walking.q[i]) / joints[j].velocity);
  }
  // Static torques: each link's weight and the floor's reaction at each sole act on every joint above them.
  const Eigen::Isometry3d root = posture.torso * model.linkPoses(posture.q)[static_cast<std::size_t>(roles.torso)].inverse();
  const std::vector<Eigen::Isometry3d> poses = model.linkPoses(posture.q, root);
  const std::vector<LinkInfo>& links = model.links();
  std::vector<double> torque(joints.size(), 0.0);
  auto addForce = [&](int link, const Eigen::Vector3d& point, const Eigen::Vector3d& force) {
    for (int l = link; l >= 0; l = links[static_cast<std::size_t>(l)].parent) {
      const int j = links[static_cast<std::size_t>(l)].parent_joint;
      if (j < 0) continue;
      const Eigen::Isometry3d& frame = poses[static_cast<std::size_t>(l)];
      const Eigen::Vector3d axis = frame.linear() * joints[static_cast<std::size_t>(j)].axis;
      const double tau = axis.dot((point - frame.translation()).cross(force));
      // A mimic joint's load lands on its source's motor (virtual work: τ_src += multiplier · τ_mimic).
      const JointInfo& info = joints[static_cast<std::size_t>(j)];
      torque[static_cast<std::size_t>(info.mimic_of >= 0 ? info.mimic_of : j)] +=
          info.mimic_of >= 0 ? info.mimic_multiplier * tau : tau;
    }
  };
  for (std::size_t l = 0; l < links.size(); ++l) {
    if (links[l].mass > 0) {
      addForce(static_cast<int>(l), poses[l] * links[l].com, Eigen::Vector3d(0, 0, -links[l].mass * kGravity));
    }
  }
  const double weight = model.totalMass() * kGravity;
  addForce(roles.left_sole, poses[static_cast<std::size_t>(roles.left_sole)].translation(),
           Eigen::Vector3d(0, 0, posture.left_weight * weight));
  addForce(roles.right_sole, poses[static_cast<std::size_t>(roles.right_sole)].translation(),
           Eigen::Vector3d(0, 0, (1 - posture.left_weight) * weight));
  for (std::size_t j = 0; j < joints.size(); ++j) {
    if (joints[j].mimic_of < 0 && joints[j].effort > 0) cost.power += std::pow(torque[j] / joints[j].effort, 2);
  }
  cost.total = options.k_w * cost.c_w + options.k_t * cost.dt + options.k_p * cost.power;
  return cost;
}

}  // namespace hnav::coverage
