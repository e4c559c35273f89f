// Local bundle adjustment (4.4.2) on the synthetic room: merged points, lower cost, and a trajectory closer to
// the truth than tracking alone.

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <optional>
#include <random>
#include <set>

#include <gtest/gtest.h>

#include "hnav/core/error.hpp"
#include "hnav/slam/local_mapping.hpp"
#include "hnav/slam/sequence.hpp"
#include "synthetic_room.hpp"
#include "test_support.hpp"

namespace hnav::slam {
namespace {

using hnav::testing::TempDir;

// RMS distance of the camera centres from the truth (both in the first camera's frame; no alignment).
double positionRms(const std::vector<StampedPose>& trajectory, const std::vector<Eigen::Isometry3d>& truth) {
  double sum = 0.0;
  for (std::size_t i = 0; i < trajectory.size(); ++i) {
    sum += ((truth[0].inverse() * truth[i]).translation() - trajectory[i].pose.translation()).squaredNorm();
  }
  return std::sqrt(sum / static_cast<double>(trajectory.size()));
}

// Keyframes that see scene points exactly (no noise): keypoint class_id = the scene point's id, its descriptor a
// per-point random string with `flips` bits changed per observation, ideal pixels and camera-frame points.
struct SyntheticWindow {
  features::CameraIntrinsics camera = testing::roomCamera(320, 240);
  std::vector<Eigen::Vector3d> scene;
  std::vector<cv::Mat> descriptors;  // per scene point, one 32-byte row
  std::mt19937 rng{7};

  explicit SyntheticWindow(int points) {
    std::uniform_real_distribution<double> x(-0.9, 0.9), y(-0.9, 0.9), z(2.0, 3.5);
    std::uniform_int_distribution<int> byte(0, 255);
    for (int p = 0; p < points; ++p) {
      scene.emplace_back(x(rng), y(rng), z(rng));
      cv::Mat d(1, 32, CV_8UC1);
      for (int b = 0; b < 32; ++b) d.at<std::uint8_t>(0, b) = static_cast<std::uint8_t>(byte(rng));
      descriptors.push_back(d);
    }
  }

  // The keyframe at `pose` (world ← camera) observing `ids` (those in view), in a shuffled keypoint order.
  FrameFeatures frame(double time, const Eigen::Isometry3d& pose, std::vector<int> ids, int flips = 3) {
    std::shuffle(ids.begin(), ids.end(), rng);
    FrameFeatures f;
    f.time = time;
    f.pose = pose;
    cv::Mat rows;
    for (const int id : ids) {
      const Eigen::Vector3d p = pose.inverse() * scene[static_cast<std::size_t>(id)];
      const Eigen::Vector2d u(camera.fx * p.x() / p.z() + camera.cx, camera.fy * p.y() / p.z() + camera.cy);
      if (p.z() <= 0.1 || u.x() < 0 || u.y() < 0 || u.x() >= camera.width || u.y() >= camera.height) continue;
      f.keypoints.emplace_back(cv::Point2f(static_cast<float>(u.x()), static_cast<float>(u.y())), 7.0f, -1.0f, 1.0f, 0, id);
      f.pixels.push_back(u);
      f.points.push_back(p);
      f.has_depth.push_back(1);
      cv::Mat d = descriptors[static_cast<std::size_t>(id)].clone();
      for (int k = 0; k < flips; ++k) d.at<std::uint8_t>(0, (id + 5 * k + static_cast<int>(time * 10)) % 32) ^= 1;
      rows.push_back(d);
    }
    f.descriptors = rows;
    return f;
  }
};

// The tracker's result linking `current` to `reference`: a pair per scene point both observe, except `drop`.
TrackResult linkFrames(const FrameFeatures& current, const FrameFeatures& reference, const std::set<int>& drop = {}) {
  TrackResult r;
  r.tracked = true;
  r.reference_time = reference.time;
  std::map<int, int> in_reference;
  for (std::size_t j = 0; j < reference.keypoints.size(); ++j) in_reference[reference.keypoints[j].class_id] = static_cast<int>(j);
  for (std::size_t i = 0; i < current.keypoints.size(); ++i) {
    const int id = current.keypoints[i].class_id;
    const auto it = in_reference.find(id);
    if (it != in_reference.end() && !drop.contains(id)) r.inlier_pairs.emplace_back(static_cast<int>(i), it->second);
  }
  return r;
}

// One adjustment over all `n` keyframes of the window.
LocalMappingOptions wholeWindow(int n, bool merge, bool cull) {
  LocalMappingOptions options;
  options.every = n;
  options.window = n;
  options.merge = merge;
  options.cull = cull;
  return options;
}

Eigen::Isometry3d sideways(double x) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(x, 0.0, 0.0);
  return pose;
}

// Every map point of the last adjustment observes one scene point only (no wrong merge); returns how many
// distinct scene points the map has and how many map points.
std::pair<std::size_t, std::size_t> mapPointsOf(const LocalMapper& mapper) {
  std::map<double, const FrameFeatures*> by_time;
  for (const WindowKeyframe& k : mapper.window()) by_time[k.frame.time] = &k.frame;
  std::set<int> scene;
  for (const LocalPoint& p : mapper.points()) {
    std::set<int> ids;
    for (const auto& [time, i] : p.observations) ids.insert(by_time.at(time)->keypoints[static_cast<std::size_t>(i)].class_id);
    EXPECT_EQ(ids.size(), 1u) << "a map point joins different scene points";
    scene.insert(ids.begin(), ids.end());
  }
  return {scene.size(), mapper.points().size()};
}

TEST(LocalMapping, DuplicatePointsOfNonConsecutiveKeyframesAreMerged) {
  // 12 keyframes 2 cm apart see 150 points; the tracker's chain of 60 of them breaks between keyframes 5 and 6
  // (those pairs are missing), so without merging each of those is two map points.
  SyntheticWindow w(150);
  std::vector<int> all(150);
  std::iota(all.begin(), all.end(), 0);
  std::set<int> broken;
  for (int id = 0; id < 60; ++id) broken.insert(id);
  for (const bool merge : {false, true}) {
    LocalMapper mapper(wholeWindow(12, merge, false));
    std::optional<FrameFeatures> previous;
    for (int k = 0; k < 12; ++k) {
      const FrameFeatures f = w.frame(k * 0.1, sideways(0.02 * k), all);
      mapper.add(f, previous ? linkFrames(f, *previous, k == 6 ? broken : std::set<int>{}) : TrackResult{});
      previous = f;
    }
    ASSERT_TRUE(mapper.due());
    const LocalAdjustment a = mapper.adjust(w.camera);
    const auto [scene, points] = mapPointsOf(mapper);
    EXPECT_EQ(scene, 150u);
    if (merge) {
      EXPECT_EQ(points, 150u) << "every broken chain is joined again";
      EXPECT_GE(a.merged, 60);
      EXPECT_EQ(a.observations, 12 * 150);
    } else {
      EXPECT_EQ(points, 210u);
      EXPECT_EQ(a.merged, 0);
    }
  }
}

TEST(LocalMapping, DescriptorsThatDifferDoNotMerge) {
  // The same geometry, but the second half of the walk sees other descriptors at the same points (another
  // object in the same place): nothing may be merged across the break.
  SyntheticWindow w(100);
  std::vector<int> all(100);
  std::iota(all.begin(), all.end(), 0);
  std::set<int> every_point(all.begin(), all.end());
  LocalMapper mapper(wholeWindow(10, true, false));
  std::optional<FrameFeatures> previous;
  for (int k = 0; k < 10; ++k) {
    FrameFeatures f = w.frame(k * 0.1, sideways(0.02 * k), all);
    if (k >= 5) cv::bitwise_not(f.descriptors, f.descriptors);
    mapper.add(f, previous ? linkFrames(f, *previous, k == 5 ? every_point : std::set<int>{}) : TrackResult{});
    previous = f;
  }
  const LocalAdjustment a = mapper.adjust(w.camera);
  EXPECT_EQ(a.merged, 0);
  EXPECT_EQ(mapPointsOf(mapper).second, 200u);
}

TEST(LocalMapping, RedundantKeyframesAreCulledAndTheOthersKept) {
  // 12 keyframes 1 cm apart all see 200 common points; keyframes 5 and 6 also see 100 points nobody else sees,
  // so under 90 % of their points have 3 other observers and they must stay; the first and the newest stay too.
  SyntheticWindow w(300);
  std::vector<int> common(200), extra(300);
  std::iota(common.begin(), common.end(), 0);
  std::iota(extra.begin(), extra.end(), 0);
  for (const bool cull : {false, true}) {
    LocalMapper mapper(wholeWindow(12, true, cull));
    std::optional<FrameFeatures> previous;
    std::vector<Eigen::Isometry3d> truth;
    for (int k = 0; k < 12; ++k) {
      truth.push_back(sideways(0.01 * k));
      const FrameFeatures f = w.frame(k * 0.1, truth.back(), k == 5 || k == 6 ? extra : common);
      mapper.add(f, previous ? linkFrames(f, *previous) : TrackResult{});
      previous = f;
    }
    const LocalAdjustment a = mapper.adjust(w.camera);
    std::vector<int> culled;
    for (std::size_t k = 0; k < mapper.window().size(); ++k) {
      if (mapper.window()[k].culled) culled.push_back(static_cast<int>(k));
      // A culled keyframe's pose follows its anchor: still the true pose (the data are exact).
      EXPECT_LT((mapper.window()[k].frame.pose.translation() - truth[k].translation()).norm(), 1e-6);
    }
    EXPECT_EQ(a.culled, static_cast<int>(culled.size()));
    EXPECT_EQ(mapper.culledTimes().size(), culled.size());
    if (!cull) {
      EXPECT_TRUE(culled.empty());
      continue;
    }
    // Culling one keyframe lowers the others' observer counts, so they cannot all go: with 12 observers and a
    // need of 3 others, at most 12 − 4 = 8 of the 10 candidates (the first and newest excluded) are culled.
    EXPECT_GE(culled.size(), 4u);
    EXPECT_LE(culled.size(), 8u);
    for (const int k : culled) {
      EXPECT_NE(k, 0);
      EXPECT_NE(k, 11);
      EXPECT_NE(k, 5);
      EXPECT_NE(k, 6);
    }
    // The window counts kept keyframes: after 12 more, 12 are kept and the culled ones older than the oldest
    // kept one are gone.
    for (int k = 12; k < 24; ++k) {
      const FrameFeatures f = w.frame(k * 0.1, sideways(0.01 * k), common);
      mapper.add(f, linkFrames(f, *previous));
      previous = f;
    }
    const auto kept = std::count_if(mapper.window().begin(), mapper.window().end(),
                                    [](const WindowKeyframe& k) { return !k.culled; });
    EXPECT_EQ(kept, 12);
    EXPECT_FALSE(mapper.window().front().culled);
  }
}

TEST(LocalMapping, OptionsAreChecked) {
  LocalMappingOptions options;
  EXPECT_TRUE(options.isValid(nullptr));
  options.window = 5;
  std::string why;
  EXPECT_FALSE(options.isValid(&why));
  EXPECT_NE(why.find("window"), std::string::npos);
  options = {};
  options.huber_px = std::nan("");
  EXPECT_FALSE(options.isValid(nullptr));
  options = {};
  options.cull_fraction = 1.5;
  EXPECT_FALSE(options.isValid(nullptr));
  options = {};
  options.merge_radius_px = -1.0;
  EXPECT_FALSE(options.isValid(nullptr));
  EXPECT_THROW(LocalMapper{options}, InputError);
}

TEST(LocalMapping, BundleAdjustmentMergesPointsAndBringsTheWalkCloserToTheTruth) {
  TempDir dir;
  const features::CameraIntrinsics camera = testing::roomCamera(320, 240);
  std::vector<Eigen::Isometry3d> truth;
  for (int k = 0; k < 20; ++k) truth.push_back(testing::roomPose(k));
  testing::writeRoomSequence(dir / "seq", truth, camera);
  SequenceOptions options;
  options.local_mapping.enabled = false;
  const SequenceSummary tracked = runSequence(dir / "seq", camera, options, {});
  EXPECT_TRUE(tracked.local_mapping.is_null());
  options.local_mapping.enabled = true;
  options.local_mapping.every = 5;
  options.local_mapping.window = 10;
  const SequenceSummary adjusted = runSequence(dir / "seq", camera, options, {});
  ASSERT_EQ(tracked.tracked, 20u);
  ASSERT_EQ(adjusted.tracked, 20u);
  const nlohmann::json& ba = adjusted.local_mapping;
  ASSERT_FALSE(ba.is_null());
  EXPECT_EQ(ba["adjustments"].get<int>(), 4);
  // Points are merged across keyframes: on average each is seen by more than two.
  EXPECT_GT(ba["observations"].get<double>(), 2.0 * ba["points"].get<double>());
  EXPECT_LT(ba["final_cost"].get<double>(), ba["initial_cost"].get<double>());
  // The first camera stays the world frame.
  EXPECT_TRUE(adjusted.trajectory[0].pose.isApprox(Eigen::Isometry3d::Identity(), 1e-12));
  const double before = positionRms(tracked.trajectory, truth), after = positionRms(adjusted.trajectory, truth);
  std::printf("position rms: tracking %.4f m, with local bundle adjustment %.4f m\n", before, after);
  EXPECT_LT(after, before);
}

}  // namespace
}  // namespace hnav::slam
