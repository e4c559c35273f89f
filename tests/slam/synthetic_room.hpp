#pragma once
// A textured room corner rendered by ray casting in the test itself (no scene/GL dependency): a back wall, a
// floor and a side wall covered by seeded random colour blocks, seen by a pinhole camera. Ground truth for the
// tracker tests.

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "hnav/features/rgbd_frame.hpp"

namespace hnav::slam::testing {

inline features::CameraIntrinsics roomCamera(int width = 640, int height = 480) {
  features::CameraIntrinsics c;
  c.fx = c.fy = 0.8 * width;
  c.cx = 0.5 * width - 0.5;
  c.cy = 0.5 * height - 0.5;
  c.depth_scale = 5000.0;
  c.width = width;
  c.height = height;
  return c;
}

// A colour for a 2D cell of a plane: a hash of the cell and the plane.
inline cv::Vec3d blockColour(int plane, double a, double b) {
  const auto i = static_cast<std::int64_t>(std::floor(a / 0.07)), j = static_cast<std::int64_t>(std::floor(b / 0.07));
  std::uint64_t h = static_cast<std::uint64_t>(i * 73856093) ^ static_cast<std::uint64_t>(j * 19349663) ^
                    static_cast<std::uint64_t>(plane * 83492791);
  h ^= h >> 13;
  h *= 0x9E3779B97F4A7C15ull;
  h ^= h >> 29;
  return {static_cast<double>(h & 0xFF), static_cast<double>((h >> 8) & 0xFF), static_cast<double>((h >> 16) & 0xFF)};
}

// The frame seen from `world_camera` (world ← camera, x right, y down, z forward); the first camera looks along +z.
inline features::RgbdFrame renderRoom(const Eigen::Isometry3d& world_camera,
                                      const features::CameraIntrinsics& camera = roomCamera()) {
  cv::Mat bgr(camera.height, camera.width, CV_8UC3, cv::Scalar(0, 0, 0));
  cv::Mat depth(camera.height, camera.width, CV_32FC1, cv::Scalar(0.0f));
  const Eigen::Matrix3d r = world_camera.linear();
  const Eigen::Vector3d o = world_camera.translation();
  // Colour: the mean of 3 × 3 rays per pixel (block edges fall between pixels as in a real camera); depth: the
  // ray through the pixel centre.
  const auto cast = [&](double u, double v, cv::Vec3d& colour) {
    const Eigen::Vector3d ray_cam((u - camera.cx) / camera.fx, (v - camera.cy) / camera.fy, 1.0);
    const Eigen::Vector3d d = r * ray_cam;
    double best = 1e9;
    const auto hit = [&](int plane, int axis, double value) {
      if (std::abs(d[axis]) < 1e-9) return;
      const double t = (value - o[axis]) / d[axis];
      if (t <= 0.0 || t >= best) return;
      const Eigen::Vector3d p = o + t * d;
      best = t;
      colour = blockColour(plane, p[(axis + 1) % 3], p[(axis + 2) % 3]);
    };
    hit(0, 2, 3.0);    // back wall
    hit(1, 1, 1.0);    // floor (y down)
    hit(2, 0, -1.6);   // left wall
    hit(3, 0, 1.6);    // right wall
    return best;       // ray_cam has z = 1: t is the depth
  };
  for (int v = 0; v < camera.height; ++v) {
    for (int u = 0; u < camera.width; ++u) {
      cv::Vec3d sum(0, 0, 0), sample;
      for (int i = -1; i <= 1; ++i) {
        for (int j = -1; j <= 1; ++j) {
          sample = cv::Vec3d(0, 0, 0);
          cast(u + i / 3.0, v + j / 3.0, sample);
          sum += sample;
        }
      }
      bgr.at<cv::Vec3b>(v, u) = cv::Vec3b(static_cast<std::uint8_t>(sum[0] / 9 + 0.5), static_cast<std::uint8_t>(sum[1] / 9 + 0.5),
                                          static_cast<std::uint8_t>(sum[2] / 9 + 0.5));
      const double z = cast(u, v, sample);
      if (z < 1e9) depth.at<float>(v, u) = static_cast<float>(z);
    }
  }
  return features::makeRgbdFrame(bgr, depth, camera, "synthetic room");
}

// A short camera path: a sideways drift with a slow pan, frame k at time k / 30 s.
inline Eigen::Isometry3d roomPose(int k) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = (Eigen::AngleAxisd(0.012 * k, Eigen::Vector3d::UnitY()) *
                   Eigen::AngleAxisd(0.006 * k, Eigen::Vector3d::UnitX())).toRotationMatrix();
  pose.translation() = Eigen::Vector3d(0.015 * k, -0.004 * k, 0.01 * k);
  return pose;
}

// A TUM RGB-D sequence directory of the room seen from `poses` (frame k at t0 + k / 30 s): rgb/, depth/ (16-bit,
// 1/5000 m), rgb.txt, depth.txt and camera.yaml; returns the timestamps.
inline std::vector<double> writeRoomSequence(const std::filesystem::path& dir, const std::vector<Eigen::Isometry3d>& poses,
                                             const features::CameraIntrinsics& camera = roomCamera(), double t0 = 10.0) {
  std::filesystem::create_directories(dir / "rgb");
  std::filesystem::create_directories(dir / "depth");
  std::ofstream rgb(dir / "rgb.txt"), depth(dir / "depth.txt");
  rgb << "# color images\n# timestamp filename\n";
  depth << "# depth images\n# timestamp filename\n";
  std::vector<double> times;
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const features::RgbdFrame frame = renderRoom(poses[k], camera);
    char stamp[32];
    std::snprintf(stamp, sizeof stamp, "%.6f", t0 + static_cast<double>(k) / 30.0);
    cv::imwrite((dir / "rgb" / (std::string(stamp) + ".png")).string(), frame.bgr);
    cv::Mat raw;
    frame.depth_m.convertTo(raw, CV_16UC1, 5000.0);
    cv::imwrite((dir / "depth" / (std::string(stamp) + ".png")).string(), raw);
    rgb << stamp << " rgb/" << stamp << ".png\n";
    depth << stamp << " depth/" << stamp << ".png\n";
    times.push_back(std::stod(stamp));
  }
  std::ofstream(dir / "camera.yaml") << "fx: " << camera.fx << "\nfy: " << camera.fy << "\ncx: " << camera.cx
                                     << "\ncy: " << camera.cy << "\ndepth_scale: 5000\n";
  return times;
}

}  // namespace hnav::slam::testing
