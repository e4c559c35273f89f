#pragma once
/// @file
/// Loop detection of ch. 4.4.3: every tracked frame is a keyframe; a keyframe becomes a place of the
/// recogniser's database when at least `place_every` frames have passed since the last place, and places are
/// queryable only once `min_age_frames` frames old (younger ones show the present place). Each keyframe's words
/// query the database; the best place is a candidate when its FAB-MAP posterior is ≥ 0.98 (or its bag-of-words
/// score reaches min_bow_score); a candidate is accepted when RANSAC finds a rigid transform between the two
/// frames' matched 3D points with at least `min_inliers` inliers, that transform lies within the drift the
/// tracking can have accumulated since the place, and a second verified candidate of the last few frames agrees
/// with it (consistency). Accepted loops become pose-graph edges. A run in a loaded map also queries the map's
/// keyframes (places from the start, any age; the drift gate then counts the path since the run began).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "hnav/slam/place_recognition.hpp"
#include "hnav/slam/tracker.hpp"
#include "hnav/slam/vocabulary.hpp"

namespace hnav::slam {

/// Settings of loop detection.
struct LoopOptions {
  int place_every = 10;            ///< a place enters the database ≥ this many frames after the last one
  int min_age_frames = 50;         ///< places younger than this many frames are not queried
  double min_probability = 0.98;   ///< FAB-MAP: candidate when the place's posterior is at least this
  double min_bow_score = 0.3;      ///< bag of words: candidate when the L1 score is at least this
  int min_inliers = 40;            ///< geometric verification: RANSAC inliers at least
  /// Consistency: a verified candidate is accepted only when another one verified within the last
  /// `consistency_frames` frames implies the same map correction C = T_match · M · T_query⁻¹ (M the verified
  /// transform, T the tracked poses) within these tolerances; repeated textures can fool one verification, but
  /// not two in a row into the same correction (ORB-SLAM's consistency check, on corrections).
  int consistency_frames = 5;
  double consistency_m = 0.1;        ///< metres
  double consistency_deg = 5.0;      ///< degrees
  /// Drift gate: the verified transform may differ from the tracked relative pose of the two frames by at most
  /// drift_base_m + drift_per_m · d (translation) and drift_base_deg + drift_deg_per_m · d (rotation), d the
  /// path length tracked between them — tracking drifts far less (under 1 % of the path on the tuning walks), while a
  /// symmetric or repeated object seen from elsewhere gives a transform that is off by metres or a half turn.
  double drift_base_m = 0.3;
  double drift_per_m = 0.1;
  double drift_base_deg = 10.0;
  double drift_deg_per_m = 5.0;
  features::RansacOptions ransac;  ///< 3-point SVD hypotheses, 3 cm
  features::MatchFilterOptions matching;  ///< mutual + ratio 0.8
  bool isValid(std::string* why) const;
};

/// One candidate the recogniser returned and what verification made of it.
struct LoopCandidate {
  double query_time = 0.0;          ///< seconds
  double match_time = 0.0;          ///< seconds
  int query_frame = -1;             ///< index of the query keyframe (tracked frames, in order)
  int match_frame = -1;             ///< index of the matched place's keyframe; −1 − k: keyframe k of a loaded map
  double probability = 0.0;         ///< FAB-MAP posterior (bag of words: the score)
  int matches = 0;                  ///< descriptor pairs with depth at both ends
  int inliers = 0;                  ///< RANSAC inliers
  bool accepted = false;
  std::string reason;               ///< why rejected
  Eigen::Isometry3d match_from_query = Eigen::Isometry3d::Identity();  ///< T_match⁻¹ T_query (camera frames)
  bool verified = false;            ///< RANSAC found the transform (accepted once consistent)
  Eigen::Isometry3d correction = Eigen::Isometry3d::Identity();  ///< T_match · M · T_query⁻¹ (tracked poses)
  nlohmann::json toJson() const;
};

/// Loop detection over the keyframes of a run.
class LoopDetector {
 public:
  /// Throws InputError for invalid options or a recogniser / vocabulary that does not fit the descriptor.
  LoopDetector(std::shared_ptr<const BinaryVocabulary> vocabulary, std::unique_ptr<PlaceRecognizer> recognizer,
               const LoopOptions& options);
  /// Handles tracked keyframe number `frame` (0, 1, … in order): queries, verifies, then files it as a place
  /// when due. Returns the candidate when the recogniser gave one (accepted or rejected; a verified candidate
  /// confirmed by a later one is accepted retroactively, so read candidates() at the end).
  std::optional<LoopCandidate> process(const FrameFeatures& keyframe, int frame);
  /// Makes the keyframes of a loaded map places (match_frame −1 − k for keyframe k), queryable at once; their
  /// poses must be in the run's world frame. Call before the first process().
  void addMapPlaces(const std::vector<FrameFeatures>& keyframes);
  const std::vector<LoopCandidate>& candidates() const { return candidates_; }
  /// {"accepted": […], "rejected": […]} (loops.json).
  nlohmann::json toJson() const;
  const PlaceRecognizer& recognizer() const { return *recognizer_; }

 private:
  struct Place {
    int frame;
    std::vector<int> words;
    FrameFeatures features;
    double path_m;  ///< path length tracked up to the place's frame, metres
  };
  LoopCandidate verify(const FrameFeatures& query, int frame, const Place& place, double probability) const;
  /// Accepts a verified candidate that agrees with one of the last consistency_frames frames (and that one).
  void confirm(LoopCandidate& current);
  std::shared_ptr<const BinaryVocabulary> vocabulary_;
  std::unique_ptr<PlaceRecognizer> recognizer_;
  LoopOptions options_;
  std::vector<Place> places_;       ///< every place, in order (index = place id)
  std::size_t queryable_ = 0;       ///< places_[0, queryable_) are in the recogniser
  int last_place_frame_ = -1000000;
  double path_m_ = 0.0;             ///< path length tracked so far, metres
  std::optional<Eigen::Vector3d> last_position_;
  std::vector<LoopCandidate> candidates_;
};

/// Geometric verification of two frames: mutual + ratio matching, RANSAC on the 3D points; the transform maps
/// `query` camera points into `match` camera points.
LoopCandidate verifyFramePair(const FrameFeatures& query, const FrameFeatures& match, const LoopOptions& options);

}  // namespace hnav::slam
