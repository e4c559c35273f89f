#pragma once
/// @file
/// 2D and 3D geometry on Eigen: planar poses, angle arithmetic and rigid transforms. Angles are radians,
/// lengths metres unless a name says otherwise.

#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace hnav {

inline constexpr double kPi = 3.14159265358979323846;

/// Wraps an angle into (-π, π].
double normalizeAngle(double radians);

/// The signed smallest rotation from `from` to `to`, in (-π, π].
double angleDifference(double from, double to);

/// A planar pose: position (x, y) in metres and heading theta in radians.
struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;

  Eigen::Vector2d position() const { return {x, y}; }
  /// This pose composed with `other` (other expressed in this pose's frame).
  Pose2 compose(const Pose2& other) const;
  /// The pose that undoes this one: compose(inverse()) is the identity.
  Pose2 inverse() const;
  /// Maps a point from this pose's frame into the parent frame.
  Eigen::Vector2d transformPoint(const Eigen::Vector2d& local) const;
  /// The same pose as a homogeneous 2D isometry.
  Eigen::Isometry2d toIsometry() const;
  static Pose2 fromIsometry(const Eigen::Isometry2d& iso);
};

/// A rigid 3D transform from translation (metres) and unit quaternion (normalised here).
Eigen::Isometry3d poseToMatrix(const Eigen::Vector3d& translation, const Eigen::Quaterniond& rotation);

/// The rotation angle of a 3D rotation in radians, in [0, π].
double rotationAngle(const Eigen::Matrix3d& rotation);

/// Euclidean distance between two points (any dimension).
template <typename Derived1, typename Derived2>
double distance(const Eigen::MatrixBase<Derived1>& a, const Eigen::MatrixBase<Derived2>& b) {
  return (a - b).norm();
}

}  // namespace hnav
