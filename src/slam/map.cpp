// The SLAM map file (keyframes, map points, place words) and relocalisation in a loaded map.

#include "hnav/slam/map.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "binary_io.hpp"
#include "hnav/core/error.hpp"
#include "hnav/core/io.hpp"

namespace hnav::slam {
namespace {

constexpr char kMagic[8] = {'H', 'N', 'A', 'V', 'M', 'A', 'P', '1'};
// Bytes of one keypoint record: 5 float32, 2 int32, 5 float64, 1 flag.
constexpr std::size_t kKeypointBytes = 5 * 4 + 2 * 4 + 5 * 8 + 1;

using binary::Reader;

void putPose(std::string& out, const Eigen::Isometry3d& pose) {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) binary::putDouble(out, pose.linear()(r, c));
  }
  for (int k = 0; k < 3; ++k) binary::putDouble(out, pose.translation()[k]);
}

void putKeyframe(std::string& out, const MapKeyframe& k) {
  const FrameFeatures& f = k.features;
  binary::putDouble(out, f.time);
  putPose(out, f.pose);
  binary::put32(out, static_cast<std::uint32_t>(f.keypoints.size()));
  for (std::size_t i = 0; i < f.keypoints.size(); ++i) {
    const cv::KeyPoint& p = f.keypoints[i];
    for (const float v : {p.pt.x, p.pt.y, p.size, p.angle, p.response}) binary::putFloat(out, v);
    binary::put32(out, static_cast<std::uint32_t>(p.octave));
    binary::put32(out, static_cast<std::uint32_t>(p.class_id));
    binary::putDouble(out, f.pixels[i].x());
    binary::putDouble(out, f.pixels[i].y());
    for (int c = 0; c < 3; ++c) binary::putDouble(out, f.points[i][c]);
    out.push_back(f.has_depth[i] ? 1 : 0);
  }
  for (int r = 0; r < f.descriptors.rows; ++r) {
    out.append(reinterpret_cast<const char*>(f.descriptors.ptr<std::uint8_t>(r)), static_cast<std::size_t>(f.descriptors.cols));
  }
  binary::put32(out, static_cast<std::uint32_t>(k.words.size()));
  for (const int w : k.words) binary::put32(out, static_cast<std::uint32_t>(w));
}

double finite(Reader& in, const std::string& what) {
  const double v = in.getDouble();
  if (!std::isfinite(v) || std::abs(v) > 1e12) throw InputError(in.source, what + ": not a finite number");
  return v;
}

Eigen::Isometry3d getPose(Reader& in, const std::string& what) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i) {
    for (int c = 0; c < 3; ++c) r(i, c) = finite(in, what + " rotation");
  }
  for (int k = 0; k < 3; ++k) pose.translation()[k] = finite(in, what + " translation");
  if ((r.transpose() * r - Eigen::Matrix3d::Identity()).norm() > 1e-6 || r.determinant() < 0.0) {
    throw InputError(in.source, what + ": the rotation is not orthonormal");
  }
  pose.linear() = r;
  return pose;
}

MapKeyframe getKeyframe(Reader& in, const SlamMap& map, std::size_t index) {
  const std::string what = "keyframe " + std::to_string(index);
  MapKeyframe k;
  FrameFeatures& f = k.features;
  f.time = finite(in, what + " time");
  f.pose = getPose(in, what);
  const std::uint32_t n = in.get32();
  const std::size_t per_keypoint = kKeypointBytes + static_cast<std::size_t>(map.descriptor_bytes);
  if (n > in.left() / per_keypoint) throw InputError(in.source, what + ": keypoint count beyond the file's end");
  for (std::uint32_t i = 0; i < n; ++i) {
    float v[5];
    for (float& x : v) x = in.getFloat();
    if (!std::all_of(v, v + 5, [](float x) { return std::isfinite(x); })) {
      throw InputError(in.source, what + ": keypoint " + std::to_string(i) + " is not finite");
    }
    const auto octave = static_cast<std::int32_t>(in.get32());
    const auto class_id = static_cast<std::int32_t>(in.get32());
    f.keypoints.emplace_back(cv::Point2f(v[0], v[1]), v[2], v[3], v[4], octave, class_id);
    const double u = finite(in, what + " pixel"), w = finite(in, what + " pixel");
    f.pixels.emplace_back(u, w);
    Eigen::Vector3d p;
    for (int c = 0; c < 3; ++c) p[c] = finite(in, what + " point");
    f.points.push_back(p);
    const auto flag = static_cast<char>(in.get(1));
    if (flag != 0 && flag != 1) throw InputError(in.source, what + ": depth flag neither 0 nor 1");
    if (flag == 1 && !(p.z() > 0.0)) throw InputError(in.source, what + ": a point with depth has z <= 0");
    f.has_depth.push_back(flag);
  }
  f.descriptors = cv::Mat(static_cast<int>(n), map.descriptor_bytes, CV_8UC1);
  for (std::uint32_t i = 0; i < n; ++i) {
    std::memcpy(f.descriptors.ptr<std::uint8_t>(static_cast<int>(i)), in.bytes.data() + in.at,
                static_cast<std::size_t>(map.descriptor_bytes));
    in.at += static_cast<std::size_t>(map.descriptor_bytes);
  }
  if (n == 0) f.descriptors = cv::Mat();
  const std::uint32_t m = in.get32();
  if (m != (map.vocabulary_words > 0 ? n : 0u)) {
    throw InputError(in.source, what + ": " + std::to_string(m) + " words for " + std::to_string(n) +
                                    " descriptors (a word per descriptor with a vocabulary, none without)");
  }
  for (std::uint32_t i = 0; i < m; ++i) {
    const std::uint32_t word = in.get32();
    if (word >= static_cast<std::uint32_t>(map.vocabulary_words)) {
      throw InputError(in.source, what + ": word " + std::to_string(word) + " out of range");
    }
    k.words.push_back(static_cast<int>(word));
  }
  return k;
}

}  // namespace

void SlamMap::buildPoints() {
  points.clear();
  for (std::size_t k = 0; k < keyframes.size(); ++k) {
    const FrameFeatures& f = keyframes[k].features;
    for (std::size_t i = 0; i < f.points.size(); ++i) {
      if (!f.has_depth[i]) continue;
      points.push_back({f.pose * f.points[i], {{static_cast<std::uint32_t>(k), static_cast<std::uint32_t>(i)}}});
    }
  }
}

void SlamMap::save(const std::filesystem::path& path) const {
  std::string out(kMagic, sizeof kMagic);
  binary::put32(out, static_cast<std::uint32_t>(descriptor.size()));
  out += descriptor;
  binary::put32(out, static_cast<std::uint32_t>(descriptor_bytes));
  binary::put(out, vocabulary_fingerprint, 8);
  binary::put32(out, static_cast<std::uint32_t>(vocabulary_words));
  binary::put32(out, static_cast<std::uint32_t>(keyframes.size()));
  for (const MapKeyframe& k : keyframes) putKeyframe(out, k);
  binary::put32(out, static_cast<std::uint32_t>(points.size()));
  for (const MapPoint& p : points) {
    for (int c = 0; c < 3; ++c) binary::putDouble(out, p.position[c]);
    binary::put32(out, static_cast<std::uint32_t>(p.observations.size()));
    for (const auto& [keyframe, keypoint] : p.observations) {
      binary::put32(out, keyframe);
      binary::put32(out, keypoint);
    }
  }
  writeFileAtomic(path, out);
}

SlamMap SlamMap::load(const std::filesystem::path& path) {
  const std::string bytes = readFile(path);
  const std::string source = path.string();
  if (bytes.size() < sizeof kMagic || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0) {
    throw InputError(source, "not an hnav SLAM map (expected the magic 'HNAVMAP1')");
  }
  Reader in{bytes, source, sizeof kMagic, "map file"};
  SlamMap map;
  const std::uint32_t name_length = in.get32();
  if (name_length < 1 || name_length > 64 || name_length > in.left()) throw InputError(source, "descriptor name length out of range");
  map.descriptor = bytes.substr(in.at, name_length);
  in.at += name_length;
  if (map.descriptor != "ours" && map.descriptor != "orb") {
    throw InputError(source, "descriptor '" + map.descriptor + "' (ours, orb)");
  }
  const std::uint32_t descriptor_bytes = in.get32();
  if (descriptor_bytes < 1 || descriptor_bytes > 1024) throw InputError(source, "descriptor bytes out of 1..1024");
  map.descriptor_bytes = static_cast<int>(descriptor_bytes);
  map.vocabulary_fingerprint = in.get(8);
  const std::uint32_t words = in.get32();
  if ((words == 0) != (map.vocabulary_fingerprint == 0) || words > (1u << 30)) {
    throw InputError(source, "vocabulary fingerprint and word count disagree");
  }
  map.vocabulary_words = static_cast<int>(words);
  const std::uint32_t keyframes = in.get32();
  if (keyframes > in.left() / 112) throw InputError(source, "keyframe count beyond the file's end");
  for (std::uint32_t k = 0; k < keyframes; ++k) map.keyframes.push_back(getKeyframe(in, map, k));
  const std::uint32_t points = in.get32();
  if (points > in.left() / 36) throw InputError(source, "map point count beyond the file's end");
  for (std::uint32_t p = 0; p < points; ++p) {
    MapPoint point;
    for (int c = 0; c < 3; ++c) point.position[c] = finite(in, "map point " + std::to_string(p));
    const std::uint32_t observations = in.get32();
    if (observations < 1 || observations > in.left() / 8) {
      throw InputError(source, "map point " + std::to_string(p) + ": observation count out of range");
    }
    for (std::uint32_t o = 0; o < observations; ++o) {
      const std::uint32_t keyframe = in.get32(), keypoint = in.get32();
      if (keyframe >= keyframes || keypoint >= map.keyframes[keyframe].features.keypoints.size() ||
          !map.keyframes[keyframe].features.has_depth[keypoint]) {
        throw InputError(source, "map point " + std::to_string(p) + ": observation of no keypoint with depth");
      }
      point.observations.emplace_back(keyframe, keypoint);
    }
    map.points.push_back(std::move(point));
  }
  if (in.left() != 0) throw InputError(source, std::to_string(in.left()) + " bytes after the map points");
  return map;
}

nlohmann::json Relocalisation::toJson() const {
  nlohmann::json out{{"success", success}, {"candidates", candidates}};
  if (success) {
    const Eigen::Quaterniond q(pose.linear());
    const Eigen::Vector3d t = pose.translation();
    out["keyframe"] = keyframe;
    out["inliers"] = inliers;
    out["score"] = score;
    out["pose"] = {{"translation", {t.x(), t.y(), t.z()}}, {"quaternion_xyzw", {q.x(), q.y(), q.z(), q.w()}}};
  } else {
    out["reason"] = reason;
  }
  return out;
}

MapRelocaliser::MapRelocaliser(const SlamMap& map, std::shared_ptr<const BinaryVocabulary> vocabulary,
                               std::unique_ptr<PlaceRecognizer> recognizer, const LoopOptions& loop_options,
                               int candidates)
    : vocabulary_(std::move(vocabulary)), recognizer_(std::move(recognizer)), options_(loop_options),
      candidates_(candidates) {
  requireValid(options_, "loop options");
  if (candidates_ < 1) throw InputError("relocalisation", "needs at least one candidate");
  if ((vocabulary_ == nullptr) != (recognizer_ == nullptr)) {
    throw std::logic_error("MapRelocaliser: a vocabulary and a recogniser go together");
  }
  const bool stored = recognizer_ && map.vocabulary_fingerprint == vocabulary_->fingerprint();
  for (const MapKeyframe& k : map.keyframes) {
    if (!stored) {
      add(k.features);
      continue;
    }
    recognizer_->add(static_cast<int>(keyframes_.size()), k.words);
    keyframes_.push_back(k.features);
  }
}

void MapRelocaliser::add(const FrameFeatures& keyframe) {
  if (recognizer_) {
    recognizer_->add(static_cast<int>(keyframes_.size()),
                     keyframe.descriptors.empty() ? std::vector<int>{} : vocabulary_->wordsOf(keyframe.descriptors));
  }
  keyframes_.push_back(keyframe);
}

Relocalisation MapRelocaliser::relocalise(const FrameFeatures& frame) const {
  Relocalisation out;
  std::vector<PlaceMatch> candidates;
  if (recognizer_) {
    if (!frame.descriptors.empty()) {
      candidates = recognizer_->query(vocabulary_->wordsOf(frame.descriptors), static_cast<std::size_t>(candidates_));
    }
  } else {
    for (std::size_t k = 0; k < keyframes_.size(); ++k) candidates.push_back({static_cast<int>(k), 0.0});
  }
  int best_inliers = -1;
  for (const PlaceMatch& c : candidates) {
    const FrameFeatures& keyframe = keyframes_[static_cast<std::size_t>(c.place)];
    const LoopCandidate v = verifyFramePair(frame, keyframe, options_);
    ++out.candidates;
    if (v.inliers > best_inliers) {
      best_inliers = v.inliers;
      out.reason = "best candidate, keyframe " + std::to_string(c.place) + ": " + (v.verified ? "" : v.reason);
    }
    if (!v.verified || v.inliers <= out.inliers) continue;
    out.success = true;
    out.keyframe = c.place;
    out.inliers = v.inliers;
    out.score = c.score;
    out.pose = keyframe.pose * v.match_from_query;
  }
  if (out.success) out.reason.clear();
  if (candidates.empty()) out.reason = "the recogniser returned no candidate";
  return out;
}

}  // namespace hnav::slam
