#pragma once
/// @file
/// TUM trajectory files (`timestamp tx ty tz qx qy qz qw` per line, world ← camera, metres and a unit quaternion):
/// reading, in the strict form the scene renderer needs or the lenient form of the TUM benchmark's own tools, and
/// writing. Shared by hnav::scene (rendering along a trajectory) and hnav::slam (estimates, ground truth).

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>

namespace hnav {

/// One timestamped camera pose (world ← camera, OpenCV axes), as in TUM's groundtruth.txt.
struct StampedPose {
  double time = 0.0;  ///< seconds
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
};

/// How a TUM trajectory file is read.
enum class TumReadMode {
  /// Whitespace-separated fields, '#' comments, timestamps strictly increasing (a file hnav renders along).
  kStrict,
  /// As the benchmark's evaluate_ate.py / associate.py read it: ',' and tabs also separate fields, lines starting
  /// with '#' are comments, lines may come in any order, and a repeated timestamp keeps the last line. The result
  /// is sorted by time.
  kBenchmark,
};

/// Parses trajectory text; `source` names it in errors. Every non-comment, non-blank line needs exactly 8 finite
/// numbers (|time| ≤ 1e12 s, the others ≤ 1e9) and a non-zero quaternion (normalised here). Throws InputError
/// naming source and line for a malformed line, a non-increasing timestamp (kStrict), or a text without poses.
std::vector<StampedPose> parseTumTrajectory(std::string_view text, const std::string& source,
                                            TumReadMode mode = TumReadMode::kStrict);

/// Reads a trajectory file (parseTumTrajectory on its bytes).
std::vector<StampedPose> readTumTrajectory(const std::filesystem::path& path, TumReadMode mode = TumReadMode::kStrict);

/// The TUM text of a trajectory: a '#' header, then one line per pose (time with 6 decimals, translation and
/// quaternion with 9 significant digits, qw ≥ 0).
std::string formatTumTrajectory(const std::vector<StampedPose>& poses, const std::string& header = {});

/// Writes formatTumTrajectory atomically (core io).
void writeTumTrajectory(const std::filesystem::path& path, const std::vector<StampedPose>& poses,
                        const std::string& header = {});

}  // namespace hnav
