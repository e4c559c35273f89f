#pragma once
/// @file
/// `hnav slam run`: tracking (tracker.hpp) over a TUM RGB-D sequence directory, with the trajectory in TUM
/// format (one pose per tracked frame, colour timestamps), a per-frame log, the speed, and a top-view picture.

#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hnav/core/progress.hpp"
#include "hnav/core/trajectory.hpp"
#include "hnav/slam/fabmap.hpp"
#include "hnav/slam/frame_source.hpp"
#include "hnav/slam/local_mapping.hpp"
#include "hnav/slam/loop_closing.hpp"
#include "hnav/slam/map.hpp"
#include "hnav/slam/pose_graph.hpp"
#include "hnav/slam/tracker.hpp"

namespace hnav::slam {

/// Options of runSequence.
struct SequenceOptions {
  TrackerOptions tracker;
  std::string descriptor = "ours";   ///< "ours" or "orb" (features::makeDescriptor)
  std::size_t first_frame = 0;       ///< skip the first N frames of the sequence
  std::size_t max_frames = 0;        ///< then use at most N frames (0: all)
  double association_s = 0.02;       ///< colour–depth pairing by nearest timestamp within this, seconds
  std::filesystem::path vocabulary;  ///< binary vocabulary: set, loops are detected and closed
  std::string recognizer = "fabmap"; ///< "fabmap" (needs fabmap_model) or "bow"
  std::filesystem::path fabmap_model;  ///< FAB-MAP model (hnav slam fabmap train)
  LoopOptions loops;
  FabMapOptions fabmap;
  PoseGraphOptions pose_graph;
  LocalMappingOptions local_mapping;      ///< local bundle adjustment, point merging, keyframe culling (on by default)
  /// Set: the run starts by relocalising in this map (map.hpp) and tracks on in its frame; frames before the
  /// first relocalised one are skipped.
  std::filesystem::path load_map;
  /// Set: the run's keyframes (every map_every-th tracked frame, poses after loop closing), after the loaded
  /// map's keyframes when there is one, are saved as a map here.
  std::filesystem::path save_map;
  int map_every = 5;                      ///< a keyframe of the saved map every N tracked frames
  int relocalisation_candidates = 5;      ///< the recogniser's best N keyframes are verified (no vocabulary: all)
  /// A frame the tracker cannot place (none of its kept frames fits) is looked up among the loaded map's and
  /// this run's keyframes (every map_every-th tracked frame), and tracking starts again from there.
  bool relocalise_lost = true;
  /// With a vocabulary and load_map: the loaded map's keyframes are places of loop detection, and loops to
  /// them tie the trajectory to the (fixed) map in the pose graph.
  bool map_loops = true;
  bool isValid(std::string* why) const;
};

/// What runSequence did.
struct SequenceSummary {
  std::size_t frames = 0;                 ///< frames read
  std::size_t tracked = 0;                ///< frames with a pose (the first included)
  std::size_t skipped = 0;                ///< frames without one
  double seconds = 0.0;                   ///< wall time of decoding (on a second thread, overlapped) and tracking, seconds
  double fps = 0.0;                       ///< frames / seconds
  int width = 0, height = 0;              ///< image size, pixels
  std::vector<StampedPose> trajectory;    ///< world ← camera of each tracked frame (after loop closing)
  std::vector<StampedPose> odometry;      ///< the same before the pose graph (equal without loops)
  nlohmann::json loops;                   ///< loops.json: accepted and rejected candidates (null without vocabulary)
  std::size_t loops_accepted = 0;
  std::size_t loop_candidates = 0;
  PoseGraphSummary pose_graph;
  nlohmann::json relocalisation;          ///< with load_map: Relocalisation::toJson of the first success + "time", "attempts"
  /// Every relocalisation after tracking was lost: Relocalisation::toJson + "time".
  nlohmann::json relocalisations = nlohmann::json::array();
  std::size_t map_loops_accepted = 0;     ///< accepted loops to a loaded map's keyframes
  std::size_t map_keyframes = 0;
  /// Local bundle adjustments run, and their totals: {"adjustments", "points", "observations", "initial_cost",
  /// "final_cost"} (null when local mapping is off).
  nlohmann::json local_mapping;          ///< keyframes in the saved map (0 without save_map)
  std::vector<nlohmann::json> log;        ///< one entry per frame: time, TrackResult
  nlohmann::json toJson() const;          ///< counts, speed, options echo and the skipped frames' reasons
};

/// Tracks every frame of the sequence in `dir` (rgb.txt, depth.txt). Every listed image's existence is checked
/// before the run; a missing image, an undecodable one or a depth image of another size throws InputError naming
/// the list file and line (nothing is written then). With a non-empty `out_dir`, writes trajectory.txt,
/// summary.json, frames.json, loops.json and trajectory_odometry.txt (with a vocabulary), points.ply (every tracked frame's keypoints with depth, world frame, coloured) and
/// trajectory_top_view.{png,svg} there.
SequenceSummary runSequence(const std::filesystem::path& dir, const features::CameraIntrinsics& camera,
                            const SequenceOptions& options, const std::filesystem::path& out_dir,
                            Progress* progress = nullptr);

/// `hnav slam run SEQ`'s source without rosbag support: the TUM sequence directory SEQ with the camera YAML
/// `camera_file` and the options' frame selection. Throws InputError for an empty camera_file ("--camera") or
/// when SEQ is a file (a rosbag needs hnav built with ROS 1's rosbag: hnav/slam/rosbag_source.hpp).
std::unique_ptr<FrameSource> openSequenceDirectory(const std::filesystem::path& sequence,
                                                   const std::filesystem::path& camera_file,
                                                   const SequenceOptions& options);

/// runSequence over any frame source (a TUM directory, a rosbag): the same frames give the same run. The source
/// has already applied first_frame / max_frames; association_s is the source's too. Errors about a frame name
/// where the source stores it.
SequenceSummary runSequence(const FrameSource& source, const SequenceOptions& options,
                            const std::filesystem::path& out_dir, Progress* progress = nullptr);

}  // namespace hnav::slam
