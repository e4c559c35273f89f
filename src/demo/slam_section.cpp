// The demo's slam section: the TUM benchmark's measures on a generated walk with a drifting estimate, and, when
// the real data is present, frame-to-frame tracking of the 16 fr3 frames and the official pair fr1_xyz.

#include <cmath>

#include "demo/format.hpp"
#include "hnav/core/io.hpp"
#include "hnav/core/trajectory.hpp"
#include "hnav/demo/demo.hpp"
#include "hnav/features/rgbd_frame.hpp"
#include "hnav/slam/evaluation.hpp"
#include "hnav/slam/sequence.hpp"

namespace hnav::demo {
namespace {

// A 20 s walk around a room at 10 Hz with a head camera's sway, and an estimate whose heading drifts 0.1° per
// pose (an odometry-like error the alignment cannot remove).
void writeGeneratedPair(const std::filesystem::path& dir) {
  std::vector<StampedPose> truth, estimate;
  Eigen::Isometry3d drift = Eigen::Isometry3d::Identity();
  Eigen::Vector3d previous = Eigen::Vector3d::Zero();
  for (int i = 0; i < 200; ++i) {
    const double t = 0.1 * i, a = 2.0 * M_PI * i / 200.0;
    StampedPose p;
    p.time = 100.0 + t;
    p.pose.translation() = Eigen::Vector3d(2.0 * std::cos(a), 1.2 * std::sin(a), 0.5 + 0.01 * std::sin(4.0 * M_PI * t));
    p.pose.linear() = Eigen::AngleAxisd(a + M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    truth.push_back(p);
    if (i > 0) {
      drift.linear() = Eigen::AngleAxisd(0.1 * M_PI / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix() * drift.linear();
      drift.translation() += drift.linear() * (p.pose.translation() - previous);
    } else {
      drift.translation() = p.pose.translation();
    }
    previous = p.pose.translation();
    StampedPose e = p;
    e.time += 0.004;
    e.pose.translation() = drift.translation();
    estimate.push_back(e);
  }
  writeTumTrajectory(dir / "groundtruth.txt", truth, "generated walk");
  writeTumTrajectory(dir / "estimate.txt", estimate, "generated walk, heading drift 0.1 deg per pose");
}

// Evaluates a pair into `dir`, shows its top view and a row of the table; returns the numbers.
nlohmann::json evaluateAndShow(ReportSection& section, const std::filesystem::path& groundtruth,
                               const std::filesystem::path& estimate, const std::filesystem::path& dir,
                               const std::string& label, std::vector<std::vector<std::string>>& rows) {
  slam::TrajectoryEvalOptions options;
  options.rpe = true;
  const nlohmann::json result = slam::evaluateTrajectoryFiles(groundtruth, estimate, options, dir);
  const auto& ate = result["ate"];
  const auto& frame = result["rpe_per_frame"];
  rows.push_back({label, std::to_string(ate["compared_pose_pairs"].get<int>()),
                  fixed(ate["translation_m"]["rmse"].get<double>(), 4),
                  fixed(frame["translation_m"]["rmse"].get<double>(), 4),
                  fixed(frame["rotation_deg"]["rmse"].get<double>(), 3)});
  section.pngFigure(readFile(dir / "ate_top_view.png"),
                    label + ": ground truth, the aligned estimate and the error of each associated pose (x–y).");
  return {{"ate_rmse_m", ate["translation_m"]["rmse"]},
          {"pairs", ate["compared_pose_pairs"]},
          {"rpe_per_frame_m", frame["translation_m"]["rmse"]}};
}

}  // namespace

nlohmann::json addSlamSection(HtmlReport& report, const DemoOptions& options, Progress* progress) {
  SilentProgress silent;
  Progress* p = progress != nullptr ? progress : &silent;
  ReportSection& section = report.addSection("slam", "slam — RGB-D tracking and the TUM benchmark's measures (ch. 4.4–4.5)");
  const std::filesystem::path dir = options.out / "slam";
  section.paragraph(
      "Absolute trajectory error (ATE: positions after a least-squares rigid alignment, associated one-to-one within "
      "0.02 s as the benchmark's associate.py) and relative pose error per frame (evaluate_rpe.py --fixed_delta), "
      "computed as the TUM RGB-D benchmark's scripts do; they reproduce the official ATE of the shared trajectory "
      "pairs to six decimals. Loop closing (FAB-MAP or bag of words on the binary vocabulary, RANSAC verification, "
      "SE(3) pose graph) runs with `hnav slam run --vocab`; its Table 4.1 on synthetic loop walks is in "
      "docs/benchmarks.md, not in this page, as are local mapping (on by default in `hnav slam run`), map save/load "
      "and relocalisation.");
  std::vector<std::vector<std::string>> rows;
  nlohmann::json numbers;
  p->update(0.0, "slam: generated walk");
  ensureDirectory(dir / "generated");
  writeGeneratedPair(dir / "generated");
  numbers["generated"] = evaluateAndShow(section, dir / "generated" / "groundtruth.txt",
                                         dir / "generated" / "estimate.txt", dir / "generated",
                                         "generated walk, heading drift 0.1°/pose", rows);
  const auto fr3 = options.use_data_dir
                       ? findDataFile("rgbd-seq/freiburg3_long_office_household_first16/rgb.txt")
                       : std::nullopt;
  if (fr3) {
    p->update(0.4, "slam: tracking fr3");
    const auto seq = fr3->parent_path();
    slam::SequenceOptions run;
    const slam::SequenceSummary summary =
        slam::runSequence(seq, features::loadCameraIntrinsics(seq / "camera.yaml"), run, dir / "fr3");
    numbers["fr3_tracking"] = evaluateAndShow(section, seq / "groundtruth.txt", dir / "fr3" / "trajectory.txt",
                                              dir / "fr3" / "eval", "fr3 office, our tracker (16 frames)", rows);
    numbers["fr3_tracking"]["tracked"] = summary.tracked;
    numbers["fr3_tracking"]["fps"] = summary.fps;
  }
  const auto xyz = options.use_data_dir ? findDataFile("tum/freiburg1_xyz-groundtruth.txt") : std::nullopt;
  if (xyz) {
    p->update(0.7, "slam: fr1_xyz");
    numbers["fr1_xyz_rgbdslam"] =
        evaluateAndShow(section, *xyz, xyz->parent_path() / "freiburg1_xyz-rgbdslam.txt", dir / "fr1_xyz",
                        "fr1_xyz, RGBD-SLAM's estimate (official ATE 0.013473 m)", rows);
  }
  if (!fr3 || !xyz) section.note("Real TUM data was not found under $HNAV_DATA_DIR; only the generated walk is shown.");
  section.table({"trajectory", "pairs", "ATE rmse (m)", "RPE/frame rmse (m)", "RPE/frame rmse (°)"}, rows);
  p->update(1.0, "slam: done");
  return numbers;
}

}  // namespace hnav::demo
