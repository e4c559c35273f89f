#include "hnav/features/brand.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "hnav/core/error.hpp"
#include "hnav/features/keypoints.hpp"

namespace hnav::features {
bool BrandOptions::isValid(std::string* why) const {
  auto fail = [&](const char* text) {
    if (why != nullptr) *why = text;
    return false;
  };
  if (!(patch_px >= 8 && patch_px <= 64)) return fail("patch_px must be in [8, 64]");
  if (!(smoothing_sigma >= 0 && smoothing_sigma <= 8)) return fail("smoothing_sigma must be in [0, 8]");
  if (!(rho_deg > 0 && rho_deg < 180)) return fail("rho_deg must be in (0, 180)");
  if (normal_radius < 1 || normal_radius > 8) return fail("normal_radius must be 1..8");
  if (depth_search_radius < 0 || depth_search_radius > 32) return fail("depth_search_radius must be 0..32");
  return true;
}

BrandDescriptor::BrandDescriptor(BrandOptions options) : options_(options) {
  std::string why;
  requireValid(options_, "BrandOptions");
  pattern_ = gaussianPattern(256, options_.patch_px, options_.patch_px / 5.0, 1.0, options_.seed);
}

cv::Mat BrandDescriptor::normals(const RgbdFrame& frame) const {
  // Point cloud averaged over a (2r+1)² window of valid readings (integral images of x, y, z and the count),
  // then the cross product of the horizontal and vertical central differences, as PCL's average-3D-gradient
  // normal estimation does for organised clouds.
  const int w = frame.width(), h = frame.height(), r = options_.normal_radius;
  cv::Mat cloud(frame.depth_m.size(), CV_64FC4, cv::Scalar(0, 0, 0, 0));
  for (int v = 0; v < h; ++v) {
    const auto* d = frame.depth_m.ptr<float>(v);
    auto* p = cloud.ptr<cv::Vec4d>(v);
    for (int u = 0; u < w; ++u) {
      if (d[u] > 0.0f) {
        const Eigen::Vector3d q = frame.camera.backProject(u, v, d[u]);
        p[u] = cv::Vec4d(q.x(), q.y(), q.z(), 1.0);
      }
    }
  }
  cv::Mat sum;
  cv::integral(cloud, sum, CV_64F);
  auto mean = [&](int u, int v, cv::Vec3d& out) {
    const int u0 = std::max(0, u - r), v0 = std::max(0, v - r), u1 = std::min(w, u + r + 1), v1 = std::min(h, v + r + 1);
    const cv::Vec4d s = sum.at<cv::Vec4d>(v1, u1) - sum.at<cv::Vec4d>(v0, u1) - sum.at<cv::Vec4d>(v1, u0) +
                        sum.at<cv::Vec4d>(v0, u0);
    if (s[3] < 1.0) return false;
    out = cv::Vec3d(s[0] / s[3], s[1] / s[3], s[2] / s[3]);
    return true;
  };
  cv::Mat n(frame.depth_m.size(), CV_32FC3, cv::Scalar(0, 0, 0));
  for (int v = r; v < h - r; ++v) {
    const auto* d = frame.depth_m.ptr<float>(v);
    auto* out = n.ptr<cv::Vec3f>(v);
    for (int u = r; u < w - r; ++u) {
      if (!(d[u] > 0.0f)) continue;
      cv::Vec3d left, right, up, down;
      if (!mean(u - r, v, left) || !mean(u + r, v, right) || !mean(u, v - r, up) || !mean(u, v + r, down)) continue;
      cv::Vec3d normal = (right - left).cross(down - up);
      const double len = cv::norm(normal);
      if (!(len > 0)) continue;
      normal /= len;
      cv::Vec3d centre;
      mean(u, v, centre);
      if (normal.dot(centre) > 0) normal = -normal;  // face the camera
      out[u] = cv::Vec3f(static_cast<float>(normal[0]), static_cast<float>(normal[1]), static_cast<float>(normal[2]));
    }
  }
  return n;
}

cv::Mat BrandDescriptor::compute(const RgbdFrame& frame, std::vector<cv::KeyPoint>& keypoints) const {
  if (keypoints.empty()) return cv::Mat(0, 32, CV_8U);
  const cv::Mat grey = greyImage(frame);
  cv::Mat smooth;
  if (options_.smoothing_sigma > 0) {
    cv::GaussianBlur(grey, smooth, cv::Size(9, 9), options_.smoothing_sigma, options_.smoothing_sigma,
                     cv::BORDER_REFLECT_101);
  } else {
    smooth = grey;
  }
  cv::Mat grey32;
  grey.convertTo(grey32, CV_32S);
  const IntegralImage integral(grey32);
  const cv::Mat normal = normals(frame);
  const double cos_rho = std::cos(options_.rho_deg * M_PI / 180.0);
  const int w = frame.width(), h = frame.height();

  std::vector<cv::KeyPoint> kept;
  std::vector<std::uint8_t> bits;
  for (const cv::KeyPoint& k : keypoints) {
    const float z = keypointDepth(frame.depth_m, k.pt.x, k.pt.y, options_.depth_search_radius);
    if (!(z > 0.0f)) continue;
    const int cx = static_cast<int>(std::lround(k.pt.x)), cy = static_cast<int>(std::lround(k.pt.y));
    if (cx < 0 || cy < 0 || cx >= w || cy >= h) continue;
    // The paper's scale s = max(0.2, (3.8 − 0.4 max(2, d)) / 3); SURF's orientation at keypoint size 70 s.
    const double scale = std::max(0.2, (3.8 - 0.4 * std::max(2.0, static_cast<double>(z))) / 3.0);
    const double angle = haarOrientation(integral, 0, k.pt.x, k.pt.y, 6.0 * 1.2 * 70.0 * scale / 9.0);
    const double c = std::cos(angle) * scale, s = std::sin(angle) * scale;
    std::uint8_t row[32] = {};
    for (int j = 0; j < 256; ++j) {
      const PointPair& p = pattern_[static_cast<std::size_t>(j)];
      const int x1 = std::clamp(cx + static_cast<int>(std::lround(c * p.x1 - s * p.y1)), 0, w - 1);
      const int y1 = std::clamp(cy + static_cast<int>(std::lround(s * p.x1 + c * p.y1)), 0, h - 1);
      const int x2 = std::clamp(cx + static_cast<int>(std::lround(c * p.x2 - s * p.y2)), 0, w - 1);
      const int y2 = std::clamp(cy + static_cast<int>(std::lround(s * p.x2 + c * p.y2)), 0, h - 1);
      bool bit = smooth.at<std::uint8_t>(y1, x1) < smooth.at<std::uint8_t>(y2, x2);
      if (!bit) {
        const float d1 = frame.depth_m.at<float>(y1, x1), d2 = frame.depth_m.at<float>(y2, x2);
        const cv::Vec3f n1 = normal.at<cv::Vec3f>(y1, x1), n2 = normal.at<cv::Vec3f>(y2, x2);
        if (d1 > 0.0f && d2 > 0.0f && n1.dot(n1) > 0.5f && n2.dot(n2) > 0.5f) {
          const Eigen::Vector3d q1 = frame.camera.backProject(x1, y1, d1), q2 = frame.camera.backProject(x2, y2, d2);
          const cv::Vec3f dq(static_cast<float>(q1.x() - q2.x()), static_cast<float>(q1.y() - q2.y()),
                             static_cast<float>(q1.z() - q2.z()));
          bit = n1.dot(n2) <= cos_rho && dq.dot(n1 - n2) < 0.0f;  // τ of eq. 4.1: angle > ρ and convex
        }
      }
      if (bit) row[j / 8] |= static_cast<std::uint8_t>(1u << (j % 8));
    }
    kept.push_back(k);
    kept.back().angle = static_cast<float>(std::fmod(angle * 180.0 / M_PI + 360.0, 360.0));
    bits.insert(bits.end(), row, row + 32);
  }
  keypoints = std::move(kept);
  cv::Mat descriptors(static_cast<int>(keypoints.size()), 32, CV_8U);
  if (!bits.empty()) std::memcpy(descriptors.data, bits.data(), bits.size());
  return descriptors;
}

}  // namespace hnav::features
