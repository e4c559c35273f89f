// `hnav slam eval` (the TUM benchmark's ATE/RPE of two trajectory files) and `hnav slam run` (RGB-D tracking of
// ch. 4.4.1 on a TUM sequence). Flags map onto hnav::slam options; the library does the work.

#include <cstdio>
#include <iostream>

#include "command.hpp"
#include "hnav/core/error.hpp"
#include "hnav/features/rgbd_frame.hpp"
#include "hnav/slam/evaluation.hpp"
#include "hnav/slam/sequence.hpp"
#include "hnav/core/io.hpp"
#include "hnav/slam/fabmap.hpp"
#include "hnav/slam/vocabulary.hpp"
#if HNAV_HAVE_ROSBAG
#include "hnav/slam/rosbag_source.hpp"
#endif

namespace hnav::cli {
namespace {

using namespace hnav::slam;

struct EvalArgs {
  CommonOptions common;
  std::string groundtruth, estimate, loops;
  TrajectoryEvalOptions options;
};

int runEval(EvalArgs& a) {
  nlohmann::json result = evaluateTrajectoryFiles(a.groundtruth, a.estimate, a.options, a.common.out);
  if (!a.loops.empty()) {
    result["loops"] = evaluateLoops(a.groundtruth, a.loops);
    if (!a.common.out.empty()) writeJsonAtomic(std::filesystem::path(a.common.out) / "loops_eval.json", result["loops"]);
    if (!a.common.json && !a.common.quiet) {
      const auto& l = result["loops"];
      std::printf("loop candidates %zu (%zu at the same place), accepted %zu (%zu correct, %zu false)\n",
                  l["candidates"].get<std::size_t>(), l["candidates_correct"].get<std::size_t>(),
                  l["accepted"].get<std::size_t>(), l["accepted_correct"].get<std::size_t>(),
                  l["false_loops"].get<std::size_t>());
    }
  }
  if (a.common.json) {
    printJson(result);
  } else if (!a.common.quiet) {
    const auto& ate = result["ate"];
    const auto& t = ate["translation_m"];
    std::printf("compared_pose_pairs %d pairs\n", ate["compared_pose_pairs"].get<int>());
    for (const char* key : {"rmse", "mean", "median", "std", "min", "max"}) {
      std::printf("absolute_translational_error.%s %f m\n", key, t[key].get<double>());
    }
    for (const char* rpe : {"rpe_per_frame", "rpe_per_second"}) {
      if (!result.contains(rpe) || result[rpe]["compared_pose_pairs"].get<int>() == 0) continue;
      const auto& r = result[rpe];
      std::printf("%s: %d pairs, translation rmse %f m mean %f m, rotation rmse %f deg mean %f deg\n", rpe,
                  r["compared_pose_pairs"].get<int>(), r["translation_m"]["rmse"].get<double>(),
                  r["translation_m"]["mean"].get<double>(), r["rotation_deg"]["rmse"].get<double>(),
                  r["rotation_deg"]["mean"].get<double>());
    }
  }
  return 0;
}

struct RunArgs {
  CommonOptions common;
  std::string sequence, camera, motion_model = "none", vocabulary, fabmap, load_map, save_map;
  SequenceOptions options;
  int frames = 0, start = 0;
  bool no_refine = false, no_merge = false, no_cull = false, no_local_ba = false, local_ba = false;
};

int runRun(RunArgs& a) {
  a.options.tracker.motion_model = parseMotionModel(a.motion_model);
  a.options.max_frames = static_cast<std::size_t>(a.frames);
  a.options.first_frame = static_cast<std::size_t>(a.start);
  a.options.tracker.refine = !a.no_refine;
  if (a.local_ba && a.no_local_ba) throw InputError("--local-ba", "contradicts --no-local-ba");
  a.options.local_mapping.enabled = !a.no_local_ba;
  a.options.local_mapping.merge = !a.no_merge;
  a.options.local_mapping.cull = !a.no_cull;
  a.options.tracker.ransac.seed = a.common.seed;
  a.options.loops.ransac.seed = a.common.seed;
  a.options.vocabulary = a.vocabulary;
  a.options.fabmap_model = a.fabmap;
  a.options.load_map = a.load_map;
  a.options.save_map = a.save_map;
  requireValid(a.options, "options");
#if HNAV_HAVE_ROSBAG
  const std::unique_ptr<FrameSource> source = openSequenceOrBag(a.sequence, a.camera, a.options);
#else
  const std::unique_ptr<FrameSource> source = openSequenceDirectory(a.sequence, a.camera, a.options);
#endif
  auto progress = makeProgress(a.common);
  const SequenceSummary summary = runSequence(*source, a.options, a.common.out, progress.get());
  progress->finish();
  if (a.common.json) {
    printJson(summary.toJson());
  } else if (!a.common.quiet) {
    std::printf("%zu frames: %zu tracked, %zu skipped, %.1f frames/s (%dx%d), %zu loops accepted of %zu candidates\n",
                summary.frames, summary.tracked, summary.skipped, summary.fps, summary.width, summary.height,
                summary.loops_accepted, summary.loop_candidates);
    if (!summary.relocalisation.is_null()) {
      const nlohmann::json& r = summary.relocalisation;
      if (r["success"].get<bool>()) {
        std::printf("relocalised in %s at frame %d (keyframe %d, %d inliers)\n", a.load_map.c_str(),
                    r["attempts"].get<int>(), r["keyframe"].get<int>(), r["inliers"].get<int>());
      } else {
        std::printf("not relocalised in %s (%d frames tried)\n", a.load_map.c_str(), r["attempts"].get<int>());
      }
    }
    if (!a.save_map.empty()) std::printf("map of %zu keyframes -> %s\n", summary.map_keyframes, a.save_map.c_str());
  }
  return 0;
}

struct VocabTrainArgs {
  CommonOptions common;
  std::vector<std::string> sequences;
  std::string out_file;
  VocabularyOptions options;
  VocabularyTrainingData data;
};

int runVocabTrain(VocabTrainArgs& a) {
  a.options.seed = a.common.seed;
  requireValid(a.options, "options");
  requireValid(a.data, "options");
  std::vector<std::filesystem::path> dirs(a.sequences.begin(), a.sequences.end());
  const cv::Mat descriptors = collectTrainingDescriptors(dirs, a.data);
  const BinaryVocabulary vocabulary = BinaryVocabulary::train(descriptors, a.options, a.data.descriptor);
  vocabulary.save(a.out_file);
  if (a.common.json) {
    printJson(vocabulary.info());
  } else if (!a.common.quiet) {
    std::printf("%d words (%zu nodes) from %d descriptors -> %s\n", vocabulary.words(), vocabulary.nodes().size(),
                descriptors.rows, a.out_file.c_str());
  }
  return 0;
}

struct FabMapTrainArgs {
  CommonOptions common;
  std::vector<std::string> sequences;
  std::string vocabulary, out_file;
  VocabularyTrainingData data;
  int samples = 500;
};

int runFabMapTrain(FabMapTrainArgs& a) {
  requireValid(a.data, "options");
  const BinaryVocabulary vocabulary = BinaryVocabulary::load(a.vocabulary);
  a.data.descriptor = vocabulary.descriptorName();
  std::vector<std::filesystem::path> dirs(a.sequences.begin(), a.sequences.end());
  std::vector<std::vector<int>> words;
  for (const cv::Mat& frame : collectTrainingFrames(dirs, a.data)) words.push_back(vocabulary.wordsOf(frame));
  const FabMapModel model = FabMapModel::learn(words, vocabulary.words(), vocabulary.descriptorName(),
                                               static_cast<std::size_t>(a.samples));
  model.save(a.out_file);
  if (!a.common.quiet) {
    std::printf("Chow-Liu tree over %d words from %zu frames, %zu new-place samples -> %s\n", vocabulary.words(),
                words.size(), model.samples.size(), a.out_file.c_str());
  }
  return 0;
}

struct VocabInfoArgs {
  CommonOptions common;
  std::string file;
};

int runVocabInfo(VocabInfoArgs& a) {
  const nlohmann::json info = BinaryVocabulary::load(a.file).info();
  if (a.common.json) {
    printJson(info);
  } else {
    std::cout << info.dump(2) << "\n";
  }
  return 0;
}

}  // namespace

void registerSlamCommands(CLI::App& app, CommandRegistry& registry) {
  CLI::App* slam = app.add_subcommand("slam", std::string(systemSummary("slam")));
  slam->require_subcommand(1);

  auto eval = std::make_shared<EvalArgs>();
  CLI::App* v = registry.addVerb(
      *slam, "eval",
      "ATE (and RPE) of an estimated trajectory against ground truth, as the TUM benchmark's evaluate_ate.py / "
      "evaluate_rpe.py compute them",
      "hnav slam eval --groundtruth groundtruth.txt --estimate trajectory.txt --rpe --out out/eval",
      [eval] { return runEval(*eval); });
  v->add_option("--groundtruth", eval->groundtruth, "Ground-truth trajectory (TUM format)")->required();
  v->add_option("--estimate", eval->estimate, "Estimated trajectory (TUM format)")->required();
  v->add_flag("--rpe", eval->options.rpe, "Also the relative pose error per frame and per second");
  v->add_option("--loops", eval->loops, "loops.json of slam run: judge its candidates with the ground truth");
  v->add_option("--max-difference", eval->options.ate.max_difference,
                "Largest time difference of associated poses, seconds (strictly below)")
      ->check(numberIn(0.0, 1.0, true))->capture_default_str();
  v->add_option("--offset", eval->options.ate.offset, "Seconds added to the estimate's timestamps")
      ->check(numberIn(-1e6, 1e6))->capture_default_str();
  v->add_option("--scale", eval->options.ate.scale, "Factor on the estimate's positions")
      ->check(positiveUpTo(1e6))->capture_default_str();
  CommandRegistry::addCommonOptions(v, eval->common, true, false);

  auto run = std::make_shared<RunArgs>();
  v = registry.addVerb(*slam, "run", "Track an RGB-D sequence frame to frame (4.4.1) and write its trajectory",
                       "hnav slam run rgbd-seq/freiburg1_rpy --camera camera.yaml --descriptor ours --out out/rpy",
                       [run] { return runRun(*run); });
  v->add_option("sequence", run->sequence,
                "TUM RGB-D sequence directory (rgb.txt, depth.txt) or TUM rosbag (.bag, when built with ROS)")
      ->required();
  v->add_option("--camera", run->camera,
                "Camera YAML: fx fy cx cy depth_scale [width height] [k1 k2 p1 p2 k3] (a bag: its camera_info "
                "unless given)");
  v->add_option("--descriptor", run->options.descriptor, "Binary descriptor: ours or orb")->capture_default_str();
  v->add_option("--motion-model", run->motion_model, "none (match every pair) or constant (velocity prediction)")
      ->capture_default_str();
  v->add_option("--motion-gate", run->options.tracker.motion_gate_m,
                "constant: keep the window-matched step only within this of the predicted step, metres")
      ->check(positiveUpTo(1e3))->capture_default_str();
  v->add_option("--motion-gate-deg", run->options.tracker.motion_gate_deg,
                "constant: … and within this rotation of it, degrees")
      ->check(positiveUpTo(180))->capture_default_str();
  v->add_option("--motion-min-inliers", run->options.tracker.motion_min_inlier_share,
                "constant: … and with at least this share of the last frame's inliers (0: no check)")
      ->check(numberIn(0, 1))->capture_default_str();
  v->add_option("--max-depth", run->options.tracker.max_depth_m, "Depth readings beyond this are invalid, metres")
      ->check(positiveUpTo(1e3))->capture_default_str();
  v->add_option("--features", run->options.tracker.detector.features, "Keypoints per frame")
      ->check(numberIn(10, 100000))->capture_default_str();
  v->add_option("--start", run->start, "Skip the first N frames of the sequence")->check(numberIn(0, 1e7));
  v->add_option("--frames", run->frames, "Then use at most N frames (0: all)")->check(numberIn(0, 1e7));
  v->add_option("--ransac-threshold", run->options.tracker.ransac.inlier_threshold_m,
                "RANSAC inlier distance, metres")->check(positiveUpTo(1.0))->capture_default_str();
  v->add_option("--min-inliers", run->options.tracker.min_inliers, "Fewer RANSAC inliers: no transform")
      ->check(numberIn(3, 100000))->capture_default_str();
  v->add_option("--ratio", run->options.tracker.matching.ratio, "Distance ratio r of eq. 4.5")
      ->check(positiveUpTo(1.0))->capture_default_str();
  v->add_option("--huber", run->options.tracker.huber_px, "Huber loss scale of the refinement, pixels")
      ->check(positiveUpTo(1000.0))->capture_default_str();
  v->add_option("--baseline", run->options.tracker.baseline_m,
                "Virtual stereo baseline of the refinement's depth residual, metres (larger: depth weighs more)")
      ->check(positiveUpTo(10.0))->capture_default_str();
  v->add_flag("--no-refine", run->no_refine, "Keep the RANSAC transform (no Ceres refinement)");
  v->add_option("--local-map", run->options.tracker.local_map_frames,
                "Refine each pose on the points of this many kept frames (1: the reference frame only)")
      ->check(numberIn(1, 100))->capture_default_str();
  v->add_option("--keyframe-inliers", run->options.tracker.keyframe_min_inliers,
                "Match to the reference keyframe first and keep it while it has this many inliers (0: frame to "
                "frame only)")
      ->check(numberIn(0, 1e6))->capture_default_str();
  CommandRegistry::addCommonOptions(v, run->common, true, true);

  v->add_option("--vocab", run->vocabulary, "Binary vocabulary (slam vocab train): detect and close loops");
  v->add_option("--recognizer", run->options.recognizer, "Place recogniser: fabmap or bow")->capture_default_str();
  v->add_option("--fabmap", run->fabmap, "FAB-MAP model (slam fabmap train) for --recognizer fabmap");
  v->add_option("--min-probability", run->options.loops.min_probability, "FAB-MAP: candidate posterior at least")
      ->check(numberIn(0.0, 1.0))->capture_default_str();
  v->add_option("--min-bow-score", run->options.loops.min_bow_score, "Bag of words: candidate score at least")
      ->check(numberIn(0.0, 1.0))->capture_default_str();
  v->add_option("--loop-inliers", run->options.loops.min_inliers, "Loop verification: RANSAC inliers at least")
      ->check(numberIn(3, 1e6))->capture_default_str();
  v->add_option("--place-every", run->options.loops.place_every, "A place enters the database >= N frames after the last")
      ->check(numberIn(1, 1e6))->capture_default_str();
  v->add_option("--loop-min-age", run->options.loops.min_age_frames, "Places are queried once N frames old")
      ->check(numberIn(0, 1e9))->capture_default_str();
  v->add_flag("--no-local-ba", run->no_local_ba,
              "Tracking alone: no local bundle adjustment of the last keyframes (4.4.2; on by default)");
  v->add_flag("--local-ba", run->local_ba, "The default: local mapping on (kept so older command lines still run)");
  v->add_option("--ba-every", run->options.local_mapping.every, "Adjust after every N new keyframes")
      ->check(numberIn(1, 1000))->capture_default_str();
  v->add_option("--ba-window", run->options.local_mapping.window,
                "Keyframes in an adjustment (the newest --ba-every free, the older ones fixed)")
      ->check(numberIn(2, 1000))->capture_default_str();
  v->add_option("--ba-iterations", run->options.local_mapping.iterations, "Levenberg-Marquardt iterations at most")
      ->check(numberIn(1, 1000))->capture_default_str();
  v->add_flag("--no-merge", run->no_merge, "Local BA: do not merge duplicate points of non-consecutive keyframes");
  v->add_flag("--no-cull", run->no_cull, "Local BA: keep redundant keyframes");
  v->add_option("--cull-fraction", run->options.local_mapping.cull_fraction,
                "Local BA: a keyframe is redundant when this share of its points has enough other observers")
      ->check(numberIn(0.0, 1.0, true))->capture_default_str();
  v->add_option("--cull-observers", run->options.local_mapping.cull_observers,
                "Local BA: other kept keyframes a point needs to count for --cull-fraction")
      ->check(numberIn(1, 1000))->capture_default_str();
  v->add_option("--save-map", run->save_map, "Save the map (keyframes, map points, place words) to this file");
  v->add_option("--map-every", run->options.map_every, "A keyframe of the saved map every N tracked frames")
      ->check(numberIn(1, 1e6))->capture_default_str();
  v->add_option("--load-map", run->load_map,
                "Start by relocalising in this saved map and track on in its frame (frames before are skipped)");
  v->add_option("--relocalisation-candidates", run->options.relocalisation_candidates,
                "Relocalisation verifies the recogniser's best N keyframes (without --vocab: every keyframe)")
      ->check(numberIn(1, 1000))->capture_default_str();

  CLI::App* fabmap = slam->add_subcommand("fabmap", "FAB-MAP's Chow-Liu tree of word co-occurrence (4.4.3)");
  fabmap->require_subcommand(1);
  auto fabmap_train = std::make_shared<FabMapTrainArgs>();
  v = registry.addVerb(*fabmap, "train", "Learn the Chow-Liu tree and new-place samples from RGB-D sequences",
                       "hnav slam fabmap train seq1 seq2 --vocab vocabulary.bin --out fabmap.json",
                       [fabmap_train] { return runFabMapTrain(*fabmap_train); });
  v->add_option("sequences", fabmap_train->sequences, "TUM RGB-D sequence directories (with camera.yaml)")->required();
  v->add_option("--vocab", fabmap_train->vocabulary, "Binary vocabulary")->required();
  v->add_option("--out", fabmap_train->out_file, "FAB-MAP model file to write (JSON)")->required();
  v->add_option("--every", fabmap_train->data.every, "Use every N-th frame")->check(numberIn(1, 1e6))->capture_default_str();
  v->add_option("--features", fabmap_train->data.features, "Keypoints per frame")
      ->check(numberIn(10, 100000))->capture_default_str();
  v->add_option("--samples", fabmap_train->samples, "Training frames kept as new-place samples")
      ->check(numberIn(1, 100000))->capture_default_str();
  CommandRegistry::addCommonOptions(v, fabmap_train->common, false, true);

  CLI::App* vocab = slam->add_subcommand("vocab", "The binary vocabulary of place recognition (4.4.3)");
  vocab->require_subcommand(1);
  auto train = std::make_shared<VocabTrainArgs>();
  v = registry.addVerb(*vocab, "train",
                       "Hierarchical k-majority clustering (Hamming) of the descriptors of RGB-D sequences",
                       "hnav slam vocab train seq1 seq2 --descriptor ours --out vocabulary.bin",
                       [train] { return runVocabTrain(*train); });
  v->add_option("sequences", train->sequences, "TUM RGB-D sequence directories (with camera.yaml)")->required();
  v->add_option("--out", train->out_file, "Vocabulary file to write")->required();
  v->add_option("--descriptor", train->data.descriptor, "Binary descriptor: ours or orb")->capture_default_str();
  v->add_option("--every", train->data.every, "Use every N-th frame")->check(numberIn(1, 1e6))->capture_default_str();
  v->add_option("--features", train->data.features, "Keypoints per frame")
      ->check(numberIn(10, 100000))->capture_default_str();
  v->add_option("--branching", train->options.branching, "Children per node (k)")
      ->check(numberIn(2, 1000))->capture_default_str();
  v->add_option("--depth", train->options.depth, "Levels of the tree")->check(numberIn(1, 20))->capture_default_str();
  v->add_option("--iterations", train->options.iterations, "k-majority iterations per node at most")
      ->check(numberIn(1, 1000))->capture_default_str();
  CommandRegistry::addCommonOptions(v, train->common, false, true);
  auto info = std::make_shared<VocabInfoArgs>();
  v = registry.addVerb(*vocab, "info", "Size and shape of a vocabulary file", "hnav slam vocab info vocabulary.bin",
                       [info] { return runVocabInfo(*info); });
  v->add_option("file", info->file, "Vocabulary file")->required();
  CommandRegistry::addCommonOptions(v, info->common, false, false);
}

}  // namespace hnav::cli
