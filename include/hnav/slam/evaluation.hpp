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

/// How loop candidates are judged against the ground truth (Table 4.1's "correct").
struct LoopEvalOptions {
  double max_distance_m = 1.5;     ///< a candidate is the same place when the true camera centres are this close
  double max_angle_deg = 30.0;     ///< … and the true optical axes this close
  double max_error_m = 0.1;        ///< an accepted loop is false when its transform is off the truth by more
  double max_error_deg = 5.0;      ///< … or rotated by more, degrees
  double max_difference_s = 0.02;  ///< ground truth this near in time to a candidate's timestamps
  bool isValid(std::string* why) const;
};

/// Judges every candidate of a loops.json (slam run) with the ground truth: {candidates, candidates_correct,
/// accepted, accepted_correct, false_loops (accepted whose transform is off the truth), max_error_m}. Throws
/// InputError naming a file that is malformed or a timestamp without ground truth.
nlohmann::json evaluateLoops(const std::filesystem::path& groundtruth, const std::filesystem::path& loops,
                             const LoopEvalOptions& options = {});

/// One polyline of a top-view picture (x, y of each point; z is ignored), metres.
struct TopViewLine {
  std::string name;
  std::vector<Eigen::Vector3d> points;
};

/// A top view (coordinate 0 right, coordinate `up_axis` up, equal scale on both axes) of the lines and of
/// `segments` (pairs of points, drawn as thin red lines named `segments_name` in the legend, e.g. the error of
/// each associated pair or a loop's two frames), written as PNG and SVG beside `png_path`. up_axis 1 (y) suits
/// the benchmark's ground-truth frame, 2 (z) a camera-aligned world (x right, z forward).
void writeTopView(const std::filesystem::path& png_path, const std::string& title, const std::vector<TopViewLine>& lines,
                  const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>>& segments = {}, int up_axis = 1,
                  const std::string& segments_name = "difference");

}  // namespace hnav::slam
