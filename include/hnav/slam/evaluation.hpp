#pragma once
/// @file
/// `hnav slam eval`: the benchmark measures of two trajectory files written as JSON and the two pictures the TUM
/// tools draw — a top view (x–y plane, as evaluate_ate.py plots) of the ground truth and the aligned estimate
/// with a segment per associated pair, and the error over time.

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "hnav/slam/tum_benchmark.hpp"

namespace hnav::slam {

/// Options of evaluateTrajectoryFiles.
struct TrajectoryEvalOptions {
  AteOptions ate;      ///< association and alignment (evaluate_ate.py defaults)
  bool rpe = false;    ///< also the RPE per frame (delta 1 f) and per second (delta 1 s)
  bool isValid(std::string* why) const { return ate.isValid(why); }
};

/// Reads both files (TumReadMode::kBenchmark), computes ATE (and RPE), and when `out_dir` is not empty writes
/// eval.json, ate_top_view.{png,svg} and error_over_time.{png,svg} there. Returns the JSON written. Throws
/// InputError naming the file and line of a malformed trajectory, or the estimate when too few poses associate.
nlohmann::json evaluateTrajectoryFiles(const std::filesystem::path& groundtruth, const std::filesystem::path& estimate,
                                       const TrajectoryEvalOptions& options, const std::filesystem::path& out_dir);

/// One polyline of a top-view picture (x, y of each point; z is ignored), metres.
struct TopViewLine {
  std::string name;
  std::vector<Eigen::Vector3d> points;
};

/// A top view (coordinate 0 right, coordinate `up_axis` up, equal scale on both axes) of the lines and of
/// `segments` (pairs of points, drawn as thin red lines, e.g. the error of each associated pair), written as PNG
/// and SVG beside `png_path`. up_axis 1 (y) suits the benchmark's ground-truth frame, 2 (z) a camera-aligned
/// world (x right, z forward).
void writeTopView(const std::filesystem::path& png_path, const std::string& title, const std::vector<TopViewLine>& lines,
                  const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>>& segments = {}, int up_axis = 1);

}  // namespace hnav::slam
