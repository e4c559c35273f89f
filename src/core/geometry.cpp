#include "hnav/core/geometry.hpp"

#include <algorithm>

namespace hnav {

double normalizeAngle(double radians) {
  if (!std::isfinite(radians)) return radians;
  double a = std::fmod(radians, 2.0 * kPi);
  if (a <= -kPi) a += 2.0 * kPi;
  if (a > kPi) a -= 2.0 * kPi;
  return a;
}

double angleDifference(double from, double to) { return normalizeAngle(to - from); }

Pose2 Pose2::compose(const Pose2& other) const {
  const double c = std::cos(theta), s = std::sin(theta);
  return {x + c * other.x - s * other.y, y + s * other.x + c * other.y, normalizeAngle(theta + other.theta)};
}

Pose2 Pose2::inverse() const {
  const double c = std::cos(theta), s = std::sin(theta);
  return {-(c * x + s * y), -(-s * x + c * y), normalizeAngle(-theta)};
}

Eigen::Vector2d Pose2::transformPoint(const Eigen::Vector2d& local) const {
  const double c = std::cos(theta), s = std::sin(theta);
  return {x + c * local.x() - s * local.y(), y + s * local.x() + c * local.y()};
}

Eigen::Isometry2d Pose2::toIsometry() const {
  Eigen::Isometry2d iso = Eigen::Isometry2d::Identity();
  iso.linear() = Eigen::Rotation2Dd(theta).toRotationMatrix();
  iso.translation() = Eigen::Vector2d(x, y);
  return iso;
}

Pose2 Pose2::fromIsometry(const Eigen::Isometry2d& iso) {
  const Eigen::Matrix2d r = iso.linear();
  return {iso.translation().x(), iso.translation().y(), std::atan2(r(1, 0), r(0, 0))};
}

Eigen::Isometry3d poseToMatrix(const Eigen::Vector3d& translation, const Eigen::Quaterniond& rotation) {
  Eigen::Isometry3d iso = Eigen::Isometry3d::Identity();
  iso.linear() = rotation.normalized().toRotationMatrix();
  iso.translation() = translation;
  return iso;
}

double rotationAngle(const Eigen::Matrix3d& rotation) {
  const double c = std::clamp((rotation.trace() - 1.0) / 2.0, -1.0, 1.0);
  return std::acos(c);
}

}  // namespace hnav
