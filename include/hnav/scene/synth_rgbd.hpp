#pragma once
/// @file
/// Synthetic RGB-D sequences in the TUM RGB-D layout (rgb/, depth/, rgb.txt, depth.txt, groundtruth.txt,
/// camera.yaml; depth PNGs at 5000 per metre) rendered from an articulated scene — input for the SLAM system.
/// The camera either follows a TUM trajectory file or walks a polyline with a humanoid's gait: the head camera of
/// a walking Nao sways sideways once per two steps and bounces up and down once per step. Optional motion blur
/// (colour averaged over the exposure) and Kinect-like depth noise (axial σ(z) of Nguyen et al. 2012, disparity
/// quantisation, range limits).

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "hnav/core/progress.hpp"
#include "hnav/core/trajectory.hpp"
#include "hnav/scene/render_job.hpp"

namespace hnav::scene {

// TUM trajectory I/O lives in hnav::core (core/trajectory.hpp), shared with hnav::slam.
using hnav::StampedPose;
using hnav::readTumTrajectory;

/// The walking humanoid's gait (a Nao walks at ≈ 0.1 m/s with ≈ 2 steps/s).
struct GaitOptions {
  double speed = 0.1;               ///< m/s along the walk
  double step_frequency = 2.0;      ///< steps per second
  double camera_height = 0.5;       ///< metres above the floor (Nao's top camera ≈ 0.5 m)
  double camera_pitch_deg = 15.0;   ///< optical axis below the horizontal
  double sway = 0.02;               ///< lateral sway amplitude, metres (period: two steps)
  double bounce = 0.006;            ///< vertical bounce amplitude, metres (period: one step)
  double roll_deg = 2.0;            ///< roll amplitude in phase with the sway, degrees
  double corner_radius = 0.3;       ///< corners of the walk are rounded so the heading turns gradually, metres (0: sharp)

  bool isValid(std::string* why) const;
};

/// Poses of a camera walking the polyline `waypoints` (x, y on the floor) at `rate` Hz with the gait, looking
/// along the walking direction. Starts at time `t0`. Throws InputError for an invalid gait, a rate outside
/// (0, 1000] Hz or a walk of more than 100000 frames.
std::vector<StampedPose> walkTrajectory(const std::vector<Eigen::Vector2d>& waypoints, const GaitOptions& gait,
                                        double rate, double t0 = 1.0);

/// The walk `waypoints` walked `laps` times round: for laps > 1 closed back to its first point (when it does not
/// end there), then repeated, so every lap after the first revisits the places of the first; laps = 1 returns the
/// walk unchanged. Throws InputError for laps
/// outside 1..100.
std::vector<Eigen::Vector2d> repeatWalk(const std::vector<Eigen::Vector2d>& waypoints, int laps);

/// Parses "x,y;x,y;…" (at least two points, metres within ±1e6); throws InputError naming `source`.
std::vector<Eigen::Vector2d> parseWaypoints(const std::string& text, const std::string& source = "--walk");

/// Options of synthesizeRgbd().
struct SynthRgbdOptions {
  CameraModel camera;               ///< intrinsics and image size (its pose is ignored); default 525/319.5/239.5, 640 × 480
  double depth_scale = 5000.0;      ///< depth PNG value per metre (TUM)
  int blur_samples = 1;             ///< > 1: colour averaged over this many poses across the exposure
  double exposure = 1.0 / 60.0;     ///< seconds the shutter is open (for blur, interpolating the trajectory)
  bool depth_noise = false;         ///< Kinect-like noise, quantisation and range limits
  double min_range = 0.5;           ///< metres: nearer readings become 0 (with depth_noise)
  double max_range = 4.5;           ///< metres: farther readings become 0 (with depth_noise)
  std::uint64_t seed = 1;           ///< depth noise
  RendererKind renderer = RendererKind::kAuto;
  std::vector<std::string> articulate;  ///< "NAME=P" for the whole sequence

  bool isValid(std::string* why) const;
};

/// What synthesizeRgbd() wrote.
struct SynthRgbdSummary {
  std::size_t frames = 0;
  std::string renderer;
  std::string fallback_reason;
  double seconds = 0.0;
  std::filesystem::path dir;

  nlohmann::json toJson() const;
};

/// Renders one RGB-D frame per pose into `dir` in the TUM layout.
SynthRgbdSummary synthesizeRgbd(const Scene& scene, const std::vector<StampedPose>& trajectory,
                                const SynthRgbdOptions& options, const std::filesystem::path& dir,
                                Progress* progress = nullptr);

/// Kinect-like depth: axial Gaussian noise σ(z) = 0.0012 + 0.0019 (z − 0.4)² m, quantised in disparity
/// (focal fx, 7.5 cm baseline, 1/8 pixel), 0 outside [min_range, max_range]. In place.
void addKinectNoise(std::vector<float>& depth, double fx, double min_range, double max_range, std::uint64_t seed);

}  // namespace hnav::scene
