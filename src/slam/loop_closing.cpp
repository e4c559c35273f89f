// Loop detection: places every ≥ 10 frames, recogniser queries, RANSAC verification.

#include "hnav/slam/loop_closing.hpp"

#include <cstdio>
#include <optional>

#include "hnav/core/error.hpp"

namespace hnav::slam {

bool LoopOptions::isValid(std::string* why) const {
  return checkRange(place_every, 1, 1e6, "place_every", why) && checkRange(min_age_frames, 0, 1e9, "min_age_frames", why) &&
         checkRange(min_probability, 0.0, 1.0, "min_probability", why) &&
         checkRange(min_bow_score, 0.0, 1.0, "min_bow_score", why) && checkRange(min_inliers, 3, 1e6, "min_inliers", why) &&
         checkRange(ransac.inlier_threshold_m, 0.0, 1.0, "ransac.inlier_threshold_m", why, true) &&
         checkRange(ransac.iterations, 1, 1e6, "ransac.iterations", why) &&
         checkRange(consistency_frames, 0, 1e6, "consistency_frames", why) &&
         checkRange(consistency_m, 0.0, 100.0, "consistency_m", why, true) &&
         checkRange(consistency_deg, 0.0, 180.0, "consistency_deg", why, true) &&
         checkRange(drift_base_m, 0.0, 1e3, "drift_base_m", why) && checkRange(drift_per_m, 0.0, 10.0, "drift_per_m", why) &&
         checkRange(drift_base_deg, 0.0, 180.0, "drift_base_deg", why) &&
         checkRange(drift_deg_per_m, 0.0, 180.0, "drift_deg_per_m", why);
}

nlohmann::json LoopCandidate::toJson() const {
  nlohmann::json j{{"query_time", query_time}, {"match_time", match_time}, {"inliers", inliers},
                   {"probability", probability}, {"matches", matches}, {"query_frame", query_frame},
                   {"match_frame", match_frame}};
  if (match_frame < 0) j["map_keyframe"] = -1 - match_frame;
  if (!accepted) j["reason"] = reason;
  if (verified) {
    const Eigen::Quaterniond q(match_from_query.linear());
    const Eigen::Vector3d t = match_from_query.translation();
    j["match_from_query"] = {{"translation", {t.x(), t.y(), t.z()}}, {"quaternion_xyzw", {q.x(), q.y(), q.z(), q.w()}}};
  }
  return j;
}

LoopCandidate verifyFramePair(const FrameFeatures& query, const FrameFeatures& match, const LoopOptions& options) {
  LoopCandidate c;
  c.query_time = query.time;
  c.match_time = match.time;
  std::vector<cv::DMatch> pairs;
  if (!query.descriptors.empty() && !match.descriptors.empty()) {
    pairs = features::matchDescriptors(query.descriptors, match.descriptors, options.matching);
  }
  const MatchedPoints matched = matchedPoints(query, match, pairs);
  const std::vector<Eigen::Vector3d>& from = matched.query;
  const std::vector<Eigen::Vector3d>& to = matched.train;
  c.matches = static_cast<int>(from.size());
  if (c.matches < options.min_inliers) {
    c.reason = std::to_string(c.matches) + " matches with depth, fewer than " + std::to_string(options.min_inliers);
    return c;
  }
  features::RansacOptions ransac = options.ransac;
  ransac.min_inliers = options.min_inliers;
  const features::RansacSummary fit = features::ransacRigid(from, to, ransac);
  c.inliers = static_cast<int>(fit.inliers.size());
  if (!fit.success) {
    c.reason = "RANSAC found " + std::to_string(c.inliers) + " inliers, fewer than " + std::to_string(options.min_inliers);
    return c;
  }
  c.verified = true;
  c.match_from_query = fit.transform;
  return c;
}

LoopDetector::LoopDetector(std::shared_ptr<const BinaryVocabulary> vocabulary,
                           std::unique_ptr<PlaceRecognizer> recognizer, const LoopOptions& options)
    : vocabulary_(std::move(vocabulary)), recognizer_(std::move(recognizer)), options_(options) {
  requireValid(options_, "loop options");
  if (!vocabulary_ || !recognizer_) throw InputError("loop detection", "needs a vocabulary and a recogniser");
}

LoopCandidate LoopDetector::verify(const FrameFeatures& query, int frame, const Place& place, double probability) const {
  LoopCandidate c = verifyFramePair(query, place.features, options_);
  c.query_frame = frame;
  c.match_frame = place.frame;
  c.probability = probability;
  if (!c.verified) return c;
  c.correction = place.features.pose * c.match_from_query * query.pose.inverse();
  const double travelled = path_m_ - place.path_m;
  const Eigen::Isometry3d error = (place.features.pose.inverse() * query.pose).inverse() * c.match_from_query;
  const double error_deg = Eigen::AngleAxisd(error.linear()).angle() * 180.0 / M_PI;
  const double allowed_m = options_.drift_base_m + options_.drift_per_m * travelled;
  const double allowed_deg = options_.drift_base_deg + options_.drift_deg_per_m * travelled;
  if (error.translation().norm() > allowed_m || error_deg > allowed_deg) {
    c.verified = false;
    char why[200];
    std::snprintf(why, sizeof why, "transform %.2f m / %.1f deg off the tracked one, more than %.2f m / %.1f deg of drift "
                  "over %.1f m", error.translation().norm(), error_deg, allowed_m, allowed_deg, travelled);
    c.reason = why;
  }
  return c;
}

void LoopDetector::confirm(LoopCandidate& current) {
  if (!current.verified) return;
  if (options_.consistency_frames == 0) {
    current.accepted = true;
    return;
  }
  for (auto it = candidates_.rbegin(); it != candidates_.rend(); ++it) {
    if (current.query_frame - it->query_frame > options_.consistency_frames) break;
    if (!it->verified) continue;
    const Eigen::Isometry3d change = it->correction.inverse() * current.correction;
    const double angle = Eigen::AngleAxisd(change.linear()).angle() * 180.0 / M_PI;
    if (change.translation().norm() <= options_.consistency_m && angle <= options_.consistency_deg) {
      current.accepted = true;
      if (!it->accepted) {
        it->accepted = true;
        it->reason.clear();
      }
    }
  }
  if (!current.accepted) current.reason = "verified, but no consistent loop in the last frames (yet)";
}

void LoopDetector::addMapPlaces(const std::vector<FrameFeatures>& keyframes) {
  if (!places_.empty() || last_position_) {
    throw std::logic_error("LoopDetector::addMapPlaces after the first frame");
  }
  for (const FrameFeatures& k : keyframes) {
    const int id = static_cast<int>(places_.size());
    places_.push_back({-1 - id, k.descriptors.empty() ? std::vector<int>{} : vocabulary_->wordsOf(k.descriptors), k, 0.0});
    recognizer_->add(id, places_.back().words);
  }
  queryable_ = places_.size();
}

std::optional<LoopCandidate> LoopDetector::process(const FrameFeatures& keyframe, int frame) {
  if (last_position_) path_m_ += (keyframe.pose.translation() - *last_position_).norm();
  last_position_ = keyframe.pose.translation();
  while (queryable_ < places_.size() && frame - places_[queryable_].frame >= options_.min_age_frames) {
    recognizer_->add(static_cast<int>(queryable_), places_[queryable_].words);
    ++queryable_;
  }
  const std::vector<int> words = keyframe.descriptors.empty() ? std::vector<int>{} : vocabulary_->wordsOf(keyframe.descriptors);
  std::optional<LoopCandidate> out;
  if (recognizer_->size() > 0 && !words.empty()) {
    const std::vector<PlaceMatch> best = recognizer_->query(words, 1);
    const double threshold = recognizer_->name() == "fabmap" ? options_.min_probability : options_.min_bow_score;
    if (!best.empty() && best.front().score >= threshold) {
      out = verify(keyframe, frame, places_[static_cast<std::size_t>(best.front().place)], best.front().score);
      confirm(*out);
      candidates_.push_back(*out);
    }
  }
  if (frame - last_place_frame_ >= options_.place_every) {
    places_.push_back({frame, words, keyframe, path_m_});
    last_place_frame_ = frame;
  }
  return out;
}

nlohmann::json LoopDetector::toJson() const {
  nlohmann::json accepted = nlohmann::json::array();
  nlohmann::json rejected = nlohmann::json::array();
  for (const LoopCandidate& c : candidates_) (c.accepted ? accepted : rejected).push_back(c.toJson());
  return {{"recognizer", recognizer_->name()}, {"places", places_.size()}, {"accepted", accepted}, {"rejected", rejected}};
}

}  // namespace hnav::slam
