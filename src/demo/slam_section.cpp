// The demo's slam section: a synthetic humanoid loop walk tracked with loops closed (with the scene module), the
// TUM benchmark's measures on a generated walk with a drifting estimate, and, when the real data is present,
// frame-to-frame tracking of the 16 fr3 frames and the official pair fr1_xyz.

#include <cmath>
#include <map>

#include "demo/format.hpp"
#include "hnav/core/io.hpp"
#include "hnav/core/trajectory.hpp"
#include "hnav/demo/demo.hpp"
#include "hnav/features/rgbd_frame.hpp"
#include "hnav/slam/evaluation.hpp"
#include "hnav/slam/sequence.hpp"
#include "hnav/slam/vocabulary.hpp"
#ifdef HNAV_HAVE_SCENE
#include "hnav/scene/generator.hpp"
#include "hnav/scene/synth_rgbd.hpp"
#endif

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

#ifdef HNAV_HAVE_SCENE
// The loop walk's apartment: a generated closed apartment (one room, x 0…3.9 m, y 0…3.5 m, a table at its
// centre, cupboards against the walls) and a rectangle round the table that keeps about a metre from the
// cupboards (a humanoid camera that walks close up to a plain cupboard front sees nothing to track). The scene is
// the same for every demo seed (apartment seed 2, whose room is wide enough for this walk); the vocabulary is
// trained on another apartment (seed 3).
struct LoopScene {
  scene::Scene scene;
  std::uint64_t seed = 0;
  std::vector<Eigen::Vector2d> corners;  ///< the rectangle walked, metres on the floor
};

LoopScene loopScene(std::uint64_t seed) {
  scene::GeneratorOptions generator;
  generator.kind = scene::SceneKind::kApartment;
  generator.rooms = 1;
  generator.closed = true;
  generator.seed = seed;
  return {scene::generateScene(generator), seed, {{0.5, 0.5}, {2.2, 0.5}, {2.2, 2.6}, {0.5, 2.6}}};
}

// The loop's corners walked once round and then along the first two sides again (laps = 1: once round, back
// to the start), so the second half revisits the first.
std::vector<Eigen::Vector2d> loopWalk(const std::vector<Eigen::Vector2d>& corners, bool revisit) {
  std::vector<Eigen::Vector2d> walk = corners;
  walk.push_back(corners[0]);
  if (revisit) {
    walk.push_back(corners[1]);
    walk.push_back(corners[2]);
  }
  return walk;
}

// The humanoid camera walking `walk` in the scene, rendered by the ray caster (the same pictures on every
// machine) at 320 × 240 into `dir` in the TUM layout.
void renderWalk(const scene::Scene& s, const std::vector<Eigen::Vector2d>& walk, double rate_hz, std::uint64_t seed,
                const std::filesystem::path& dir) {
  scene::GaitOptions gait;
  gait.speed = 0.3;
  scene::SynthRgbdOptions synth;
  synth.camera = scene::parseCamera("0,0,0,0,0,0,1", "262.5,262.5,159.5,119.5,320,240");
  synth.renderer = scene::RendererKind::kRayCast;
  synth.seed = seed;
  scene::synthesizeRgbd(s, scene::walkTrajectory(walk, gait, rate_hz), synth, dir);
}

// The binary vocabulary (1000 words) and FAB-MAP model trained on the frames of `training`, written into `dir`.
void trainPlaceRecognition(const std::filesystem::path& training, int features, const std::filesystem::path& dir) {
  slam::VocabularyTrainingData data;
  data.every = 1;
  data.features = features;
  const std::vector<cv::Mat> frames = slam::collectTrainingFrames({training}, data);
  cv::Mat all;
  for (const cv::Mat& f : frames) all.push_back(f);
  slam::VocabularyOptions shape;
  shape.depth = 3;
  const slam::BinaryVocabulary vocabulary = slam::BinaryVocabulary::train(all, shape, data.descriptor);
  std::vector<std::vector<int>> words;
  for (const cv::Mat& f : frames) words.push_back(vocabulary.wordsOf(f));
  vocabulary.save(dir / "vocab.bin");
  slam::FabMapModel::learn(words, vocabulary.words(), data.descriptor).save(dir / "fabmap.json");
}

// The top view of the loop run: ground truth, odometry and final estimate (both aligned to the ground truth),
// and a red segment between the two frames of every accepted loop (on the final estimate).
void writeLoopPicture(const std::vector<StampedPose>& truth, const slam::SequenceSummary& run,
                      const slam::AteResult& final_ate, const slam::AteResult& odometry_ate,
                      const std::filesystem::path& png) {
  slam::TopViewLine truth_line{"ground truth", {}}, odometry{"odometry (before the pose graph)", {}},
      estimate{"estimate (loops closed)", {}};
  for (const StampedPose& p : truth) truth_line.points.push_back(p.pose.translation());
  for (const slam::AtePair& p : odometry_ate.pairs) odometry.points.push_back(p.estimate_aligned);
  std::map<double, Eigen::Vector3d> aligned;
  for (const slam::AtePair& p : final_ate.pairs) {
    estimate.points.push_back(p.estimate_aligned);
    aligned[p.time_estimate] = p.estimate_aligned;
  }
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> edges;
  for (const nlohmann::json& loop : run.loops["accepted"]) {
    const auto a = aligned.find(loop["query_time"].get<double>());
    const auto b = aligned.find(loop["match_time"].get<double>());
    if (a != aligned.end() && b != aligned.end()) edges.emplace_back(a->second, b->second);
  }
  slam::writeTopView(png, "The loop walk from above (x-y, aligned)", {truth_line, odometry, estimate}, edges, 1,
                     "accepted loop (its two frames)");
}

// The synthetic loop: a training apartment for the vocabulary and FAB-MAP model, the loop walk in another,
// tracked with local mapping and FAB-MAP loop closing, judged by the ground truth.
nlohmann::json addLoopDemo(ReportSection& section, const std::filesystem::path& dir, Progress& progress) {
  constexpr int kFeatures = 500;  // per 320 × 240 frame
  progress.update(0.0, "slam: rendering the loop walk");
  const LoopScene training = loopScene(3);
  renderWalk(training.scene, loopWalk(training.corners, false), 1.0, training.seed, dir / "training");
  const LoopScene walked = loopScene(2);
  renderWalk(walked.scene, loopWalk(walked.corners, true), 5.0, walked.seed, dir / "sequence");
  progress.update(0.5, "slam: vocabulary and FAB-MAP model");
  trainPlaceRecognition(dir / "training", kFeatures, dir);
  progress.update(0.6, "slam: tracking and loop closing");
  slam::SequenceOptions options;
  options.tracker.detector.features = kFeatures;
  options.vocabulary = dir / "vocab.bin";
  options.fabmap_model = dir / "fabmap.json";
  const slam::SequenceSummary run = slam::runSequence(
      dir / "sequence", features::loadCameraIntrinsics(dir / "sequence" / "camera.yaml"), options, dir / "run");
  const std::vector<StampedPose> truth =
      readTumTrajectory(dir / "sequence" / "groundtruth.txt", TumReadMode::kBenchmark);
  const slam::AteResult final_ate = slam::computeAte(truth, run.trajectory);
  const slam::AteResult odometry_ate = slam::computeAte(truth, run.odometry);
  const nlohmann::json judged =
      slam::evaluateLoops(dir / "sequence" / "groundtruth.txt", dir / "run" / "loops.json");
  writeLoopPicture(truth, run, final_ate, odometry_ate, dir / "loop_top_view.png");
  section.paragraph(
      "A synthetic loop made here: a generated closed apartment (seed " + std::to_string(walked.seed) +
      ", the same for every demo seed) walked by a Nao-like head camera (sway, bounce; 0.3 m/s, 5 frames/s, "
      "320 × 240, ray-cast) once round the table and along two sides again. `hnav slam run` tracks it (our descriptor, local mapping) and closes loops "
      "with FAB-MAP on a 1000-word vocabulary trained on another generated apartment (seed " +
      std::to_string(training.seed) + "); every accepted loop is checked against the ground truth.");
  section.metrics({{"frames tracked", std::to_string(run.tracked) + " / " + std::to_string(run.frames)},
                   {"loops accepted", std::to_string(run.loops_accepted)},
                   {"false loops", std::to_string(judged["false_loops"].get<int>())},
                   {"ATE odometry (m)", fixed(odometry_ate.translation.rmse, 4)},
                   {"ATE loops closed (m)", fixed(final_ate.translation.rmse, 4)}});
  section.pngFigure(readFile(dir / "loop_top_view.png"),
                    "The loop walk from above: ground truth, the odometry and the final estimate after the pose "
                    "graph (both aligned to the ground truth as the ATE is), and each accepted loop as a red "
                    "segment between its two frames.");
  progress.update(1.0, "slam: loop done");
  return {{"apartment_seed", walked.seed},
          {"frames", run.frames},
          {"tracked", run.tracked},
          {"loop_candidates", run.loop_candidates},
          {"loops_accepted", run.loops_accepted},
          {"false_loops", judged["false_loops"]},
          {"max_loop_error_m", judged["max_error_m"]},
          {"ate_odometry_m", odometry_ate.translation.rmse},
          {"ate_m", final_ate.translation.rmse}};
}
#endif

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
      "SE(3) pose graph) runs with `hnav slam run --vocab`, as on the loop walk below; Table 4.1 on longer synthetic "
      "loop walks is in docs/benchmarks.md, as are map save/load and relocalisation.");
  std::vector<std::vector<std::string>> rows;
  nlohmann::json numbers;
#ifdef HNAV_HAVE_SCENE
  {
    ScopedProgress part(p, 0.0, 0.6);
    numbers["loop"] = addLoopDemo(section, dir / "loop", part);
  }
#else
  section.note("The synthetic loop needs the scene module (hnav built without it): not shown.");
#endif
  p->update(0.6, "slam: generated walk");
  ensureDirectory(dir / "generated");
  writeGeneratedPair(dir / "generated");
  numbers["generated"] = evaluateAndShow(section, dir / "generated" / "groundtruth.txt",
                                         dir / "generated" / "estimate.txt", dir / "generated",
                                         "generated walk, heading drift 0.1°/pose", rows);
  const auto fr3 = options.use_data_dir
                       ? findDataFile("rgbd-seq/freiburg3_long_office_household_first16/rgb.txt")
                       : std::nullopt;
  if (fr3) {
    p->update(0.7, "slam: tracking fr3");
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
    p->update(0.9, "slam: fr1_xyz");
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
