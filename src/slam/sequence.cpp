// `hnav slam run`: the tracker over a TUM sequence, its trajectory, log, speed and top view.

#include "hnav/slam/sequence.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <future>
#include <map>
#include <optional>

#include "hnav/core/error.hpp"
#include "hnav/core/io.hpp"
#include "hnav/slam/evaluation.hpp"
#include "hnav/slam/vocabulary.hpp"

namespace hnav::slam {
namespace {

// The keypoints with depth of a tracked frame, in world coordinates, coloured from the frame: "x y z r g b".
void appendCloud(const FrameFeatures& f, const features::RgbdFrame& frame, std::string& cloud) {
  char line[96];
  for (std::size_t i = 0; i < f.points.size(); ++i) {
    if (!f.has_depth[i]) continue;
    const Eigen::Vector3d w = f.pose * f.points[i];
    const int x = std::clamp(static_cast<int>(std::lround(f.keypoints[i].pt.x)), 0, frame.width() - 1);
    const int y = std::clamp(static_cast<int>(std::lround(f.keypoints[i].pt.y)), 0, frame.height() - 1);
    const cv::Vec3b bgr = frame.bgr.at<cv::Vec3b>(y, x);
    std::snprintf(line, sizeof line, "%.4f %.4f %.4f %d %d %d\n", w.x(), w.y(), w.z(), bgr[2], bgr[1], bgr[0]);
    cloud += line;
  }
}

// An ASCII PLY of the points appendCloud collected.
void writeCloud(const std::filesystem::path& path, const std::string& cloud) {
  const auto vertices = std::count(cloud.begin(), cloud.end(), '\n');
  writeFileAtomic(path, "ply\nformat ascii 1.0\ncomment hnav slam run: keypoints of the tracked frames, world frame, "
                        "metres\nelement vertex " + std::to_string(vertices) +
                            "\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\n"
                            "property uchar green\nproperty uchar blue\nend_header\n" + cloud);
}

// The run's vocabulary (nullptr without one); it must have been trained on the run's descriptor.
std::shared_ptr<const BinaryVocabulary> loadVocabulary(const SequenceOptions& options) {
  if (options.vocabulary.empty()) return nullptr;
  auto vocabulary = std::make_shared<const BinaryVocabulary>(BinaryVocabulary::load(options.vocabulary));
  if (vocabulary->descriptorName() != options.descriptor) {
    throw InputError(options.vocabulary.string(), "vocabulary of '" + vocabulary->descriptorName() +
                                                      "' descriptors, the run uses '" + options.descriptor + "'");
  }
  return vocabulary;
}

// A fresh recogniser of the run's kind over `vocabulary` (the FAB-MAP model must belong to it).
std::unique_ptr<PlaceRecognizer> makeRecognizer(const SequenceOptions& options, const BinaryVocabulary& vocabulary) {
  if (options.recognizer != "fabmap") return std::make_unique<BowRecognizer>();
  FabMapModel model = FabMapModel::load(options.fabmap_model);
  if (model.vocabulary_words != vocabulary.words() || model.descriptor != options.descriptor) {
    throw InputError(options.fabmap_model.string(), "FAB-MAP model of another vocabulary or descriptor");
  }
  return std::make_unique<FabMapRecognizer>(std::move(model), options.fabmap);
}

// The loop detector of a run with a vocabulary (nullptr without one).
std::unique_ptr<LoopDetector> makeLoopDetector(const SequenceOptions& options,
                                               const std::shared_ptr<const BinaryVocabulary>& vocabulary) {
  if (!vocabulary) return nullptr;
  return std::make_unique<LoopDetector>(vocabulary, makeRecognizer(options, *vocabulary), options.loops);
}

// The map to relocalise in: loaded, and of the run's descriptor.
SlamMap loadMapFor(const SequenceOptions& options, const features::Descriptor& descriptor) {
  SlamMap map = SlamMap::load(options.load_map);
  if (map.descriptor != options.descriptor || map.descriptor_bytes != static_cast<int>(descriptor.maxDistance() / 8)) {
    throw InputError(options.load_map.string(), "a map of '" + map.descriptor + "' descriptors, the run uses '" +
                                                    options.descriptor + "'");
  }
  if (map.keyframes.empty()) throw InputError(options.load_map.string(), "the map has no keyframes");
  return map;
}

// The map the run saves: the loaded map's keyframes (if any), then the run's, every keyframe's words from the
// run's vocabulary (none without one), and a map point per keypoint with depth.
void saveRunMap(const SequenceOptions& options, const std::shared_ptr<const BinaryVocabulary>& vocabulary,
                const features::Descriptor& descriptor, std::vector<MapKeyframe> keyframes, SequenceSummary& summary) {
  SlamMap map;
  map.descriptor = options.descriptor;
  map.descriptor_bytes = static_cast<int>(descriptor.maxDistance() / 8);
  if (vocabulary) {
    map.vocabulary_fingerprint = vocabulary->fingerprint();
    map.vocabulary_words = vocabulary->words();
  }
  for (MapKeyframe& k : keyframes) {
    k.words.clear();
    if (vocabulary && !k.features.descriptors.empty()) k.words = vocabulary->wordsOf(k.features.descriptors);
  }
  map.keyframes = std::move(keyframes);
  map.buildPoints();
  map.save(options.save_map);
  summary.map_keyframes = map.keyframes.size();
}

// The pose graph of the run: odometry between consecutive tracked frames plus the accepted loops; the
// optimised poses replace the trajectory. Loops to a loaded map's keyframes tie the trajectory to those
// keyframes, which are nodes held fixed (the map is not changed), as is the first tracked pose.
void closeLoops(const LoopDetector& loops, const std::vector<FrameFeatures>& map_keyframes,
                const PoseGraphOptions& graph_options, SequenceSummary& summary) {
  std::map<int, std::size_t> map_node;  // map keyframe → node, for those with an accepted loop
  for (const LoopCandidate& c : loops.candidates()) {
    if (c.accepted && c.match_frame < 0) map_node.emplace(-1 - c.match_frame, 0);
  }
  std::vector<Eigen::Isometry3d> poses;
  for (auto& [keyframe, node] : map_node) {
    node = poses.size();
    poses.push_back(map_keyframes[static_cast<std::size_t>(keyframe)].pose);
  }
  const std::size_t first = poses.size();
  std::vector<Eigen::Isometry3d> run;
  for (const StampedPose& p : summary.trajectory) run.push_back(p.pose);
  poses.insert(poses.end(), run.begin(), run.end());
  std::vector<PoseGraphEdge> edges = odometryEdges(run);
  for (PoseGraphEdge& e : edges) {
    e.from += static_cast<int>(first);
    e.to += static_cast<int>(first);
  }
  for (const LoopCandidate& c : loops.candidates()) {
    ++summary.loop_candidates;
    if (!c.accepted) continue;
    ++summary.loops_accepted;
    summary.map_loops_accepted += c.match_frame < 0 ? 1 : 0;
    const int from = c.match_frame < 0 ? static_cast<int>(map_node.at(-1 - c.match_frame))
                                       : c.match_frame + static_cast<int>(first);
    edges.push_back({from, c.query_frame + static_cast<int>(first), c.match_from_query, true});
  }
  summary.loops = loops.toJson();
  if (summary.loops_accepted == 0) return;
  const std::vector<Eigen::Isometry3d> optimised =
      optimizePoseGraph(poses, edges, graph_options, &summary.pose_graph, first + 1);
  for (std::size_t i = 0; i < run.size(); ++i) summary.trajectory[i].pose = optimised[first + i];
}

// One local bundle adjustment: the window's new poses replace the trajectory's (the window is the last
// tracked frames) and the tracker's kept frames'; the run's totals add it.
void adjustLocally(LocalMapper& mapper, RgbdTracker& tracker, const features::CameraIntrinsics& camera,
                   SequenceSummary& summary) {
  const LocalAdjustment a = mapper.adjust(camera);
  std::map<double, Eigen::Isometry3d> adjusted;
  const std::size_t n = mapper.window().size();
  for (std::size_t f = 0; f < n; ++f) {
    const FrameFeatures& frame = mapper.window()[f].frame;
    StampedPose& pose = summary.trajectory[summary.trajectory.size() - n + f];
    if (pose.time != frame.time) throw std::logic_error("local mapping: window and trajectory disagree");
    pose.pose = frame.pose;
    adjusted[frame.time] = frame.pose;
  }
  tracker.correctPoses([&adjusted](double time) -> std::optional<Eigen::Isometry3d> {
    const auto it = adjusted.find(time);
    if (it == adjusted.end()) return std::nullopt;
    return it->second;
  });
  nlohmann::json& totals = summary.local_mapping;
  if (totals.is_null()) {
    totals = {{"adjustments", 0}, {"points", 0}, {"observations", 0}, {"merged", 0}, {"culled", 0},
              {"initial_cost", 0.0}, {"final_cost", 0.0}};
  }
  totals["adjustments"] = totals["adjustments"].get<int>() + 1;
  totals["points"] = totals["points"].get<long>() + a.points;
  totals["observations"] = totals["observations"].get<long>() + a.observations;
  totals["merged"] = totals["merged"].get<long>() + a.merged;
  totals["culled"] = totals["culled"].get<long>() + a.culled;
  totals["initial_cost"] = totals["initial_cost"].get<double>() + a.initial_cost;
  totals["final_cost"] = totals["final_cost"].get<double>() + a.final_cost;
}

}  // namespace

bool SequenceOptions::isValid(std::string* why) const {
  if (!tracker.isValid(why)) return false;
  if (descriptor != "ours" && descriptor != "orb") {
    if (why != nullptr) *why = "descriptor must be 'ours' or 'orb'";
    return false;
  }
  if (recognizer != "fabmap" && recognizer != "bow") {
    if (why != nullptr) *why = "recognizer must be 'fabmap' or 'bow'";
    return false;
  }
  if (!vocabulary.empty() && recognizer == "fabmap" && fabmap_model.empty()) {
    if (why != nullptr) *why = "the fabmap recognizer needs a FAB-MAP model (--fabmap)";
    return false;
  }
  return local_mapping.isValid(why) && checkRange(association_s, 0.0, 1.0, "association_s", why, true) &&
         checkRange(map_every, 1, 1e6, "map_every", why) &&
         checkRange(relocalisation_candidates, 1, 1000, "relocalisation_candidates", why) && loops.isValid(why) &&
         fabmap.isValid(why) && pose_graph.isValid(why);
}

nlohmann::json SequenceSummary::toJson() const {
  nlohmann::json skipped_frames = nlohmann::json::array();
  for (const nlohmann::json& entry : log) {
    if (!entry["tracked"].get<bool>()) skipped_frames.push_back({{"time", entry["time"]}, {"reason", entry["reason"]}});
  }
  return {{"frames", frames},   {"tracked", tracked}, {"skipped", skipped},
          {"seconds", seconds}, {"fps", fps},         {"image_size", {width, height}},
          {"skipped_frames", skipped_frames}, {"loops_accepted", loops_accepted},
          {"loop_candidates", loop_candidates}, {"pose_graph", pose_graph.toJson()},
          {"relocalisation", relocalisation}, {"relocalisations", relocalisations},
          {"map_loops_accepted", map_loops_accepted}, {"map_keyframes", map_keyframes}, {"local_mapping", local_mapping}};
}

namespace {

// trajectory.txt, summary.json, frames.json, loops.json, points.ply and the top view of a finished run.
void writeRunOutputs(const std::filesystem::path& sequence, const SequenceOptions& options, const SequenceSummary& summary,
                     const std::string& cloud, const std::filesystem::path& out_dir) {
  ensureDirectory(out_dir);
  writeTumTrajectory(out_dir / "trajectory.txt", summary.trajectory,
                     "hnav slam run " + sequence.filename().string() + " (" + options.descriptor + ", motion model " +
                         motionModelName(options.tracker.motion_model) + ")");
  nlohmann::json document = summary.toJson();
  document["sequence"] = sequence.string();
  document["descriptor"] = options.descriptor;
  document["motion_model"] = motionModelName(options.tracker.motion_model);
  document["max_depth_m"] = options.tracker.max_depth_m;
  document["recognizer"] = options.vocabulary.empty() ? "" : options.recognizer;
  writeJsonAtomic(out_dir / "summary.json", document);
  writeJsonAtomic(out_dir / "frames.json", summary.log);
  if (!summary.loops.is_null()) {
    writeJsonAtomic(out_dir / "loops.json", summary.loops);
    writeTumTrajectory(out_dir / "trajectory_odometry.txt", summary.odometry, "hnav slam run: before loop closing");
  }
  writeCloud(out_dir / "points.ply", cloud);
  TopViewLine line{"estimate", {}};
  for (const StampedPose& pose : summary.trajectory) line.points.push_back(pose.pose.translation());
  char title[112];
  std::snprintf(title, sizeof title, "Estimated trajectory (x-z, %s frame), %zu of %zu frames tracked",
                options.load_map.empty() ? "first camera's" : "the loaded map's", summary.tracked, summary.frames);
  writeTopView(out_dir / "trajectory_top_view.png", title, {line}, {}, 2);
}

// Tracks one frame. Until the loaded map has placed the run, the frame is only looked up in it; a frame the
// tracker cannot place is looked up among the keyframes (options.relocalise_lost) and tracking restarts there,
// `relocalised` then saying where.
TrackResult placeAndTrack(const features::RgbdFrame& frame, double time, const features::Descriptor& descriptor,
                          const SequenceOptions& options, RgbdTracker& tracker, MapRelocaliser* relocaliser,
                          bool& placed, int& attempts, SequenceSummary& summary, nlohmann::json& relocalised) {
  TrackResult result;
  if (!placed) {
    // Until a place of the loaded map is recognised, frames are only looked up in it.
    ++attempts;
    const Relocalisation found = relocaliser->relocalise(extractFeatures(frame, time, descriptor, options.tracker));
    if (found.success) {
      tracker.setStartPose(found.pose);
      summary.relocalisation = found.toJson();
      summary.relocalisation["time"] = time;
      summary.relocalisation["attempts"] = attempts;
      placed = true;
    } else {
      result.reason = "not relocalised in the loaded map: " + found.reason;
    }
  }
  if (placed) result = tracker.track(frame, time);
  if (placed && !result.tracked && options.relocalise_lost && relocaliser->size() > 0) {
    // Lost: none of the kept frames fits; look the frame up among the keyframes and start again there.
    const Relocalisation found = relocaliser->relocalise(extractFeatures(frame, time, descriptor, options.tracker));
    if (found.success) {
      tracker.restart(found.pose);
      result = tracker.track(frame, time);
      relocalised = found.toJson();
      relocalised["time"] = time;
      summary.relocalisations.push_back(relocalised);
    } else {
      result.reason += "; not relocalised: " + found.reason;
    }
  }
  return result;
}

}  // namespace

SequenceSummary runSequence(const std::filesystem::path& dir, const features::CameraIntrinsics& camera,
                            const SequenceOptions& options, const std::filesystem::path& out_dir,
                            Progress* progress) {
  requireValid(options, "slam options");
  const TumDirectorySource source(dir, camera, options.association_s, options.first_frame, options.max_frames);
  return runSequence(source, options, out_dir, progress);
}

std::unique_ptr<FrameSource> openSequenceDirectory(const std::filesystem::path& sequence,
                                                   const std::filesystem::path& camera_file,
                                                   const SequenceOptions& options) {
  requireValid(options, "slam options");
  if (!std::filesystem::exists(sequence)) throw InputError(sequence.string(), "no such file or directory");
  if (std::filesystem::is_regular_file(sequence)) {
    throw InputError(sequence.string(), "a file, not a TUM sequence directory (reading rosbags needs hnav built "
                                        "with ROS 1's rosbag)");
  }
  if (camera_file.empty()) throw InputError("--camera", "a sequence directory needs the camera YAML");
  return std::make_unique<TumDirectorySource>(sequence, features::loadCameraIntrinsics(camera_file),
                                              options.association_s, options.first_frame, options.max_frames);
}

namespace {

// One run of runSequence: the tracker, the loop detector, local mapping, the relocaliser and the keyframes of
// the saved map, fed one decoded frame at a time; `keep_cloud`: collect the points of points.ply.
class SequenceRun {
 public:
  SequenceRun(const FrameSource& source, const SequenceOptions& options, bool keep_cloud)
      : source_(source), options_(options), keep_cloud_(keep_cloud),
        descriptor_(features::makeDescriptor(options.descriptor, "--descriptor")),
        tracker_(descriptor_, options.tracker), vocabulary_(loadVocabulary(options)),
        loops_(makeLoopDetector(options, vocabulary_)) {
    if (options.local_mapping.enabled) mapper_ = std::make_unique<LocalMapper>(options.local_mapping);
    SlamMap loaded;
    if (!options.load_map.empty()) {
      loaded = loadMapFor(options, *descriptor_);
      if (!options.save_map.empty()) keyframes_ = loaded.keyframes;
    }
    for (const MapKeyframe& k : loaded.keyframes) map_keyframes_.push_back(k.features);
    if (loops_ && options.map_loops) loops_->addMapPlaces(map_keyframes_);
    // The keyframes a frame is looked up in: the loaded map's, then (to be placed again after tracking was
    // lost) every map_every-th tracked frame of this run.
    if (!options.load_map.empty() || options.relocalise_lost) {
      relocaliser_ = std::make_unique<MapRelocaliser>(loaded, vocabulary_,
                                                      vocabulary_ ? makeRecognizer(options, *vocabulary_) : nullptr,
                                                      options.loops, options.relocalisation_candidates);
    }
    placed_ = options.load_map.empty();  // tracking runs in the world frame (the loaded map's once relocalised)
    loaded_keyframes_ = keyframes_.size();
  }

  // Frame i of the source: placed and tracked, logged, and when tracked handed to the loop detector, local
  // mapping and the keyframe lists.
  void process(std::size_t i, const features::RgbdFrame& frame) {
    const double time = source_.timestamp(i);
    if (i == 0) {
      summary_.width = frame.width();
      summary_.height = frame.height();
    } else if (frame.width() != summary_.width || frame.height() != summary_.height) {
      source_.fail(i, "image size differs from the first frame's");
    }
    nlohmann::json relocalised;
    const TrackResult result = placeAndTrack(frame, time, *descriptor_, options_, tracker_, relocaliser_.get(),
                                             placed_, attempts_, summary_, relocalised);
    nlohmann::json entry = result.toJson();
    entry["time"] = time;
    if (!relocalised.is_null()) entry["relocalised"] = relocalised;
    summary_.log.push_back(entry);
    if (result.tracked) {
      addTracked(frame, time, result);
    } else {
      ++summary_.skipped;
    }
  }

  // After the last frame: the pose graph over the accepted loops.
  void closeRunLoops(std::size_t frames) {
    summary_.frames = frames;
    summary_.odometry = summary_.trajectory;
    if (loops_) closeLoops(*loops_, map_keyframes_, options_.pose_graph, summary_);
    if (!options_.load_map.empty() && summary_.relocalisation.is_null()) {
      summary_.relocalisation = {{"success", false}, {"attempts", attempts_}};
    }
  }

  // The saved map (with save_map) and the output files (with an out_dir); returns the summary.
  SequenceSummary finish(double seconds, const std::filesystem::path& out_dir) {
    summary_.seconds = seconds;
    summary_.fps = seconds > 0.0 ? static_cast<double>(summary_.frames) / seconds : 0.0;
    if (!options_.save_map.empty()) saveMap();
    if (!out_dir.empty()) writeRunOutputs(source_.path(), options_, summary_, cloud_, out_dir);
    return std::move(summary_);
  }

 private:
  void addTracked(const features::RgbdFrame& frame, double time, const TrackResult& result) {
    summary_.trajectory.push_back({time, result.pose});
    ++summary_.tracked;
    const FrameFeatures& newest = tracker_.history().front();
    if (keep_cloud_) appendCloud(newest, frame, cloud_);
    if (loops_) loops_->process(newest, static_cast<int>(summary_.trajectory.size()) - 1);
    if (mapper_) {
      mapper_->add(newest, result);
      if (mapper_->due()) adjustLocally(*mapper_, tracker_, frame.camera, summary_);
    }
    if ((summary_.tracked - 1) % static_cast<std::size_t>(options_.map_every) != 0) return;
    if (options_.relocalise_lost) relocaliser_->add(tracker_.history().front());
    if (!options_.save_map.empty()) {
      keyframes_.push_back({tracker_.history().front(), {}});
      keyframe_of_.push_back(summary_.trajectory.size() - 1);
    }
  }

  // The run's keyframes take their poses after loop closing; those local mapping culled stay out.
  void saveMap() {
    for (std::size_t k = 0; k < keyframe_of_.size(); ++k) {
      keyframes_[loaded_keyframes_ + k].features.pose = summary_.trajectory[keyframe_of_[k]].pose;
    }
    if (mapper_) {
      const std::vector<double>& culled = mapper_->culledTimes();
      const MapKeyframe* first_own = keyframes_.data() + loaded_keyframes_;
      std::erase_if(keyframes_, [&](const MapKeyframe& k) {
        return &k >= first_own && std::find(culled.begin(), culled.end(), k.features.time) != culled.end();
      });
    }
    saveRunMap(options_, vocabulary_, *descriptor_, std::move(keyframes_), summary_);
  }

  const FrameSource& source_;
  const SequenceOptions& options_;
  bool keep_cloud_;
  std::shared_ptr<const features::Descriptor> descriptor_;
  RgbdTracker tracker_;
  std::shared_ptr<const BinaryVocabulary> vocabulary_;
  std::unique_ptr<LoopDetector> loops_;
  std::unique_ptr<LocalMapper> mapper_;
  std::unique_ptr<MapRelocaliser> relocaliser_;
  std::vector<MapKeyframe> keyframes_;     // of the saved map: the loaded map's, then this run's
  std::vector<std::size_t> keyframe_of_;   // trajectory index of each of this run's keyframes
  std::vector<FrameFeatures> map_keyframes_;  // the loaded map's, for loops to it
  std::size_t loaded_keyframes_ = 0;
  bool placed_ = true;
  int attempts_ = 0;
  SequenceSummary summary_;
  std::string cloud_;
};

}  // namespace

SequenceSummary runSequence(const FrameSource& source, const SequenceOptions& options,
                            const std::filesystem::path& out_dir, Progress* progress) {
  requireValid(options, "slam options");
  SequenceRun run(source, options, !out_dir.empty());
  const auto start = std::chrono::steady_clock::now();
  // The next frame is decoded on a second thread while this one is tracked (PNG decoding costs about as much
  // as tracking); the results do not depend on it.
  const auto load = [&source](std::size_t i) {
    return std::async(std::launch::async, [&source, i] { return source.load(i); });
  };
  const std::size_t frames = source.size();
  if (frames == 0) throw InputError(source.path().string(), "the sequence has no frames");
  std::future<features::RgbdFrame> next = load(0);
  for (std::size_t i = 0; i < frames; ++i) {
    const features::RgbdFrame frame = next.get();
    if (i + 1 < frames) next = load(i + 1);
    run.process(i, frame);
    if (progress != nullptr) progress->update(static_cast<double>(i + 1) / static_cast<double>(frames), "tracking");
  }
  run.closeRunLoops(frames);
  return run.finish(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), out_dir);
}

bool VocabularyTrainingData::isValid(std::string* why) const {
  if (descriptor != "ours" && descriptor != "orb") {
    if (why != nullptr) *why = "descriptor must be 'ours' or 'orb'";
    return false;
  }
  return checkRange(every, 1, 1e6, "every", why) && checkRange(features, 10, 100000, "features", why) &&
         checkRange(max_depth_m, 0.0, 1e3, "max_depth_m", why, true);
}

std::vector<cv::Mat> collectTrainingFrames(const std::vector<std::filesystem::path>& sequences,
                                           const VocabularyTrainingData& data) {
  requireValid(data, "vocabulary training");
  if (sequences.empty()) throw InputError("sequences", "give at least one sequence directory");
  const auto descriptor = features::makeDescriptor(data.descriptor, "--descriptor");
  TrackerOptions options;
  options.detector.features = data.features;
  options.max_depth_m = data.max_depth_m;
  std::vector<cv::Mat> frames;
  for (const std::filesystem::path& dir : sequences) {
    const features::CameraIntrinsics camera = features::loadCameraIntrinsics(dir / "camera.yaml");
    const TumDirectorySource source(dir, camera, 0.02, 0, 0);
    for (std::size_t i = 0; i < source.size(); i += static_cast<std::size_t>(data.every)) {
      const features::RgbdFrame frame = source.load(i);
      const FrameFeatures f = extractFeatures(frame, source.timestamp(i), *descriptor, options);
      if (!f.descriptors.empty()) frames.push_back(f.descriptors);
    }
  }
  return frames;
}

cv::Mat collectTrainingDescriptors(const std::vector<std::filesystem::path>& sequences,
                                   const VocabularyTrainingData& data) {
  cv::Mat all;
  for (const cv::Mat& frame : collectTrainingFrames(sequences, data)) all.push_back(frame);
  return all;
}

}  // namespace hnav::slam
