// Synthetic TUM RGB-D sequences: trajectories (file or humanoid walk), blur, Kinect-like depth noise.

#include "hnav/scene/synth_rgbd.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>

#include "hnav/core/error.hpp"
#include "hnav/core/io.hpp"

namespace hnav::scene {
namespace {

std::string stamp(double t) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6f", t);
  return buffer;
}

// The trajectory's pose at time t: linear in position, slerp in orientation, clamped at the ends.
Eigen::Isometry3d poseAt(const std::vector<StampedPose>& trajectory, double t) {
  if (t <= trajectory.front().time) return trajectory.front().pose;
  if (t >= trajectory.back().time) return trajectory.back().pose;
  std::size_t i = 0;
  while (trajectory[i + 1].time < t) ++i;
  const double span = trajectory[i + 1].time - trajectory[i].time;
  const double s = span > 0.0 ? (t - trajectory[i].time) / span : 0.0;
  const Eigen::Quaterniond a(trajectory[i].pose.linear());
  const Eigen::Quaterniond b(trajectory[i + 1].pose.linear());
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = a.slerp(s, b).toRotationMatrix();
  out.translation() = (1.0 - s) * trajectory[i].pose.translation() + s * trajectory[i + 1].pose.translation();
  return out;
}

// Each interior corner replaced by a quadratic Bézier arc between the points `radius` before and after it (at
// most half of either leg), so the walking direction turns over ≈ 2 radius of path instead of at once.
std::vector<Eigen::Vector2d> roundCorners(const std::vector<Eigen::Vector2d>& points, double radius) {
  if (radius <= 0.0 || points.size() < 3) return points;
  std::vector<Eigen::Vector2d> out{points.front()};
  for (std::size_t i = 1; i + 1 < points.size(); ++i) {
    const Eigen::Vector2d in = points[i] - points[i - 1];
    const Eigen::Vector2d next = points[i + 1] - points[i];
    const double t_in = std::min(radius, 0.5 * in.norm());
    const double t_out = std::min(radius, 0.5 * next.norm());
    if (t_in < 1e-9 || t_out < 1e-9) {
      out.push_back(points[i]);
      continue;
    }
    const Eigen::Vector2d a = points[i] - t_in * in.normalized();
    const Eigen::Vector2d c = points[i] + t_out * next.normalized();
    const int samples = 24;
    for (int k = 0; k <= samples; ++k) {
      const double s = static_cast<double>(k) / samples;
      out.push_back((1.0 - s) * (1.0 - s) * a + 2.0 * s * (1.0 - s) * points[i] + s * s * c);
    }
  }
  out.push_back(points.back());
  return out;
}

}  // namespace

std::vector<Eigen::Vector2d> repeatWalk(const std::vector<Eigen::Vector2d>& waypoints, int laps) {
  if (laps < 1 || laps > 100) throw InputError("--laps", "must lie in 1..100");
  if (waypoints.size() < 2) throw InputError("--walk", "a walk needs at least two points");
  if (laps == 1) return waypoints;  // one lap: the walk as given, open or closed
  std::vector<Eigen::Vector2d> lap = waypoints;
  if ((lap.back() - lap.front()).norm() > 1e-9) lap.push_back(lap.front());
  std::vector<Eigen::Vector2d> out = lap;
  for (int k = 1; k < laps; ++k) out.insert(out.end(), lap.begin() + 1, lap.end());
  return out;
}

bool GaitOptions::isValid(std::string* why) const {
  std::string reason;
  if (!(speed > 0.0 && speed < 10.0)) reason = "speed must lie in (0, 10) m/s";
  else if (!(step_frequency > 0.0 && step_frequency < 20.0)) reason = "step_frequency must lie in (0, 20) Hz";
  else if (!(camera_height > 0.0 && camera_height <= 100.0)) reason = "camera_height must lie in (0, 100] m";
  else if (!(std::abs(camera_pitch_deg) < 89.0)) reason = "camera_pitch_deg must lie in (-89, 89)";
  else if (!(sway >= 0.0 && sway <= 10.0 && bounce >= 0.0 && bounce <= 10.0 && roll_deg >= 0.0 && roll_deg <= 90.0)) {
    reason = "gait amplitudes must lie in [0, 10] m (roll_deg in [0, 90])";
  } else if (!(corner_radius >= 0.0 && corner_radius <= 10.0)) {
    reason = "corner_radius must lie in [0, 10] m";
  }
  if (why != nullptr) *why = reason;
  return reason.empty();
}

std::vector<Eigen::Vector2d> parseWaypoints(const std::string& text, const std::string& source) {
  std::vector<Eigen::Vector2d> points;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ';')) {
    double x = 0.0;
    double y = 0.0;
    char comma = 0;
    std::istringstream p(item);
    if (!(p >> x >> comma >> y) || comma != ',' || !(std::abs(x) <= 1e6) || !(std::abs(y) <= 1e6)) {
      throw InputError(source, "expected x,y;x,y;… in metres within ±1e6 but got '" + item + "'");
    }
    points.emplace_back(x, y);
  }
  if (points.size() < 2) throw InputError(source, "a walk needs at least two points");
  return points;
}

std::vector<StampedPose> walkTrajectory(const std::vector<Eigen::Vector2d>& corners, const GaitOptions& gait,
                                        double rate, double t0) {
  std::string why;
  if (!gait.isValid(&why)) throw InputError("gait", why);
  const std::vector<Eigen::Vector2d> waypoints = roundCorners(corners, gait.corner_radius);
  if (!(rate > 0.0 && rate <= 1000.0)) throw InputError("--rate", "must be in (0, 1000] frames per second");
  double length = 0.0;
  for (std::size_t i = 1; i < waypoints.size(); ++i) length += (waypoints[i] - waypoints[i - 1]).norm();
  if (length < 1e-6) throw InputError("--walk", "the walk has zero length");
  const double count = std::floor(length / gait.speed * rate) + 1.0;  // compared as a double: length may be huge
  if (!(count <= 100000.0)) throw InputError("--walk", "more than 100000 frames: shorten the walk or lower the rate");
  const auto frames = static_cast<std::size_t>(count);
  const double pitch = gait.camera_pitch_deg * M_PI / 180.0;
  std::vector<StampedPose> out;
  for (std::size_t k = 0; k < frames; ++k) {
    const double t = static_cast<double>(k) / rate;
    double s = std::min(gait.speed * t, length);
    std::size_t segment = 1;
    while (segment + 1 < waypoints.size() && s > (waypoints[segment] - waypoints[segment - 1]).norm()) {
      s -= (waypoints[segment] - waypoints[segment - 1]).norm();
      ++segment;
    }
    const Eigen::Vector2d a = waypoints[segment - 1];
    const Eigen::Vector2d d2 = (waypoints[segment] - a).normalized();
    const Eigen::Vector2d ground = a + std::min(s, (waypoints[segment] - a).norm()) * d2;
    // One step per 2π of phase: the body sways over the stance foot (peak at mid-step, alternating sides) and the
    // head is highest at mid-stance, lowest in double support (phase 0, 2π, …).
    const double phase = 2.0 * M_PI * gait.step_frequency * t;
    const Eigen::Vector3d forward(d2.x(), d2.y(), 0.0);
    const Eigen::Vector3d left(-d2.y(), d2.x(), 0.0);
    const Eigen::Vector3d position = Eigen::Vector3d(ground.x(), ground.y(), gait.camera_height) +
                                     gait.sway * std::sin(0.5 * phase) * left +
                                     -gait.bounce * std::cos(phase) * Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d z = std::cos(pitch) * forward - std::sin(pitch) * Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d x = -left;
    Eigen::Matrix3d base;
    base.col(0) = x;
    base.col(1) = z.cross(x);
    base.col(2) = z;
    const double roll = gait.roll_deg * M_PI / 180.0 * std::sin(0.5 * phase);
    StampedPose pose;
    pose.time = t0 + t;
    pose.pose.linear() = base * Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    pose.pose.translation() = position;
    out.push_back(pose);
  }
  return out;
}

bool SynthRgbdOptions::isValid(std::string* why) const {
  std::string reason;
  if (!camera.isValid(&reason)) {
  } else if (!(depth_scale > 0.0)) {
    reason = "depth_scale must be > 0";
  } else if (blur_samples < 1 || blur_samples > 64) {
    reason = "blur_samples must lie in 1..64";
  } else if (!(exposure >= 0.0 && exposure < 1.0)) {
    reason = "exposure must lie in [0, 1) s";
  } else if (!(min_range >= 0.0 && max_range > min_range)) {
    reason = "need 0 <= min_range < max_range";
  }
  if (why != nullptr) *why = reason;
  return reason.empty();
}

void addKinectNoise(std::vector<float>& depth, double fx, double min_range, double max_range, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  const double fb = fx * 0.075;  // focal length × baseline, pixel·metres
  for (float& d : depth) {
    if (d <= 0.0f) continue;
    const double z = d;
    const double sigma = 0.0012 + 0.0019 * (z - 0.4) * (z - 0.4);
    const double noisy = z + sigma * unit(rng);
    const double disparity = std::round(8.0 * fb / noisy) / 8.0;  // 1/8-pixel disparity steps
    const double quantised = disparity > 0.0 ? fb / disparity : 0.0;
    d = quantised >= min_range && quantised <= max_range ? static_cast<float>(quantised) : 0.0f;
  }
}

nlohmann::json SynthRgbdSummary::toJson() const {
  return {{"frames", frames}, {"renderer", renderer}, {"fallback_reason", fallback_reason},
          {"seconds", seconds}, {"dir", dir.string()}};
}

SynthRgbdSummary synthesizeRgbd(const Scene& scene, const std::vector<StampedPose>& trajectory,
                                const SynthRgbdOptions& options, const std::filesystem::path& dir,
                                Progress* progress) {
  std::string why;
  if (!options.isValid(&why)) throw InputError("synth-rgbd options", why);
  if (trajectory.empty()) throw InputError("trajectory", "no poses");
  const auto start = std::chrono::steady_clock::now();
  ArticulationState state = ArticulationState::uniform(scene, 0.0);
  for (const auto& assignment : options.articulate) state.parseAndSet(scene, assignment);
  AutoRenderer renderer(options.renderer);
  renderer.setGeometry(poseScene(scene, state));
  ensureDirectory(dir / "rgb");
  ensureDirectory(dir / "depth");
  CameraModel camera = options.camera;
  std::string rgb_list = "# color images\n# file: hnav scene synth-rgbd (" + scene.source + ")\n# timestamp filename\n";
  std::string depth_list = "# depth maps\n# file: hnav scene synth-rgbd (" + scene.source + ")\n# timestamp filename\n";
  std::string truth = "# ground truth trajectory\n# file: hnav scene synth-rgbd (" + scene.source +
                      ")\n# timestamp tx ty tz qx qy qz qw\n";
  const RenderSelection colour_only{true, false, false, false};
  const RenderSelection depth_only{false, true, false, false};
  for (std::size_t k = 0; k < trajectory.size(); ++k) {
    const StampedPose& frame = trajectory[k];
    const std::string name = stamp(frame.time) + ".png";
    camera.pose = frame.pose;
    RenderImages images = renderer.render(camera, options.blur_samples > 1 ? depth_only : RenderSelection{});
    if (options.blur_samples > 1) {  // colour averaged over poses spread across the exposure
      std::vector<float> sum(3 * static_cast<std::size_t>(camera.width) * static_cast<std::size_t>(camera.height), 0.0f);
      for (int b = 0; b < options.blur_samples; ++b) {
        const double offset = options.exposure * (static_cast<double>(b) / (options.blur_samples - 1) - 0.5);
        camera.pose = poseAt(trajectory, frame.time + offset);
        const RenderImages sample = renderer.render(camera, colour_only);
        for (std::size_t i = 0; i < sum.size(); ++i) sum[i] += sample.colour[i];
      }
      images.colour.resize(sum.size());
      for (std::size_t i = 0; i < sum.size(); ++i) {
        images.colour[i] = static_cast<std::uint8_t>(std::lround(sum[i] / static_cast<float>(options.blur_samples)));
      }
    }
    if (options.depth_noise) addKinectNoise(images.depth, camera.fx, options.min_range, options.max_range, options.seed + k);
    std::vector<std::uint16_t> depth(images.depth.size(), 0);
    for (std::size_t i = 0; i < depth.size(); ++i) {
      const double v = std::round(images.depth[i] * options.depth_scale);
      depth[i] = v > 0.0 && v <= 65535.0 ? static_cast<std::uint16_t>(v) : 0;
    }
    writeFileAtomic(dir / "rgb" / name, encodeColourPng(images));
    writeFileAtomic(dir / "depth" / name, encodePng16(camera.width, camera.height, depth));
    rgb_list += stamp(frame.time) + " rgb/" + name + "\n";
    depth_list += stamp(frame.time) + " depth/" + name + "\n";
    const Eigen::Quaterniond q(frame.pose.linear());
    const Eigen::Vector3d t = frame.pose.translation();
    char line[160];
    std::snprintf(line, sizeof line, "%s %.6f %.6f %.6f %.6f %.6f %.6f %.6f\n", stamp(frame.time).c_str(), t.x(), t.y(),
                  t.z(), q.x(), q.y(), q.z(), q.w());
    truth += line;
    if (progress != nullptr) progress->update(static_cast<double>(k + 1) / static_cast<double>(trajectory.size()), "synth-rgbd");
  }
  writeFileAtomic(dir / "rgb.txt", rgb_list);
  writeFileAtomic(dir / "depth.txt", depth_list);
  writeFileAtomic(dir / "groundtruth.txt", truth);
  std::ostringstream yaml;
  yaml << "# synthetic pinhole camera (no distortion), written by hnav scene synth-rgbd\nfx: " << camera.fx
       << "\nfy: " << camera.fy << "\ncx: " << camera.cx << "\ncy: " << camera.cy
       << "\ndepth_scale: " << options.depth_scale << "   # depth PNG value / depth_scale = metres (0 = no reading)\n"
       << "width: " << camera.width << "\nheight: " << camera.height << "\n";
  writeFileAtomic(dir / "camera.yaml", yaml.str());
  SynthRgbdSummary summary;
  summary.frames = trajectory.size();
  summary.renderer = renderer.name();
  summary.fallback_reason = renderer.fallbackReason();
  summary.dir = dir;
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace hnav::scene
