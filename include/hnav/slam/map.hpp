#pragma once
/// @file
/// The SLAM map of ch. 4.4.2 as a file, and relocalisation in it: the keyframes of a run (poses in the map's
/// world frame, keypoints, descriptors, 3D points in the camera frame), the map points (world positions with
/// the keyframe keypoints observing them) and the place-recognition database (each keyframe's vocabulary words
/// and the vocabulary they belong to). A later run loads the map, recognises a place in it (the recogniser's best
/// candidates, or every keyframe without a vocabulary), verifies it by RANSAC and tracks on in the map's frame.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "hnav/slam/loop_closing.hpp"
#include "hnav/slam/place_recognition.hpp"
#include "hnav/slam/tracker.hpp"
#include "hnav/slam/vocabulary.hpp"

namespace hnav::slam {

/// A keyframe of the map: the tracked frame (features.pose = world ← camera) and its place words.
struct MapKeyframe {
  FrameFeatures features;
  std::vector<int> words;  ///< vocabulary word of each descriptor row (empty: the map has no vocabulary)
};

/// A 3D point of the map and the keyframe keypoints that observe it.
struct MapPoint {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();                 ///< world frame, metres
  std::vector<std::pair<std::uint32_t, std::uint32_t>> observations;  ///< (keyframe, keypoint) indices
};

/// A saved map (docs/formats.md, "SLAM maps").
struct SlamMap {
  std::string descriptor;                   ///< "ours" or "orb"
  int descriptor_bytes = 32;                ///< bytes per descriptor row
  std::uint64_t vocabulary_fingerprint = 0; ///< BinaryVocabulary::fingerprint of the words (0: no words)
  int vocabulary_words = 0;                 ///< words of that vocabulary (0: no words)
  std::vector<MapKeyframe> keyframes;
  std::vector<MapPoint> points;

  /// One map point per keyframe keypoint with depth, at its world position (points are not merged across
  /// keyframes yet).
  void buildPoints();
  /// Writes the map atomically.
  void save(const std::filesystem::path& path) const;
  /// Reads a file written by save(); throws InputError naming the file for a wrong magic, a truncated file,
  /// trailing bytes, counts or indices out of range, non-finite numbers or a zero quaternion.
  static SlamMap load(const std::filesystem::path& path);
};

/// The result of looking for the current frame in a loaded map.
struct Relocalisation {
  bool success = false;
  int keyframe = -1;          ///< the map keyframe it was verified against
  int inliers = 0;            ///< RANSAC inliers of that verification
  double score = 0.0;         ///< the recogniser's score of the keyframe (0 without a recogniser)
  int candidates = 0;         ///< keyframes verified
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< world ← camera in the map's frame
  std::string reason;         ///< why it failed
  nlohmann::json toJson() const;
};

/// Relocalisation in a map: the recogniser's `candidates` best keyframes (every keyframe without one) are
/// verified against the frame with verifyFramePair (mutual + ratio matching, RANSAC, at least
/// loop_options.min_inliers inliers); the one with the most inliers gives the pose.
class MapRelocaliser {
 public:
  /// `vocabulary` and `recognizer` may both be null (then every keyframe is a candidate); with a vocabulary,
  /// keyframe words are taken from the map when its fingerprint matches, else computed from the descriptors.
  /// The map's keyframes are copied.
  MapRelocaliser(const SlamMap& map, std::shared_ptr<const BinaryVocabulary> vocabulary,
                 std::unique_ptr<PlaceRecognizer> recognizer, const LoopOptions& loop_options, int candidates = 5);
  /// Adds a keyframe (pose in the map's frame) to look frames up in — a running SLAM adds its own, so a frame
  /// after tracking was lost can be placed again; its words are computed with the vocabulary.
  void add(const FrameFeatures& keyframe);
  /// Keyframes to look frames up in.
  std::size_t size() const { return keyframes_.size(); }
  /// Looks `frame` (its features, any pose) up in the map; on success the pose is world ← camera in the map.
  Relocalisation relocalise(const FrameFeatures& frame) const;

 private:
  std::vector<FrameFeatures> keyframes_;
  std::shared_ptr<const BinaryVocabulary> vocabulary_;
  std::unique_ptr<PlaceRecognizer> recognizer_;
  LoopOptions options_;
  int candidates_;
};

}  // namespace hnav::slam
