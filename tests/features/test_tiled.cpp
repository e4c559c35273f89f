// The footprint-restricted per-image work of our descriptor: tiled integral images against brute force, the
// fixed-point L*a*b* channels against the CIE formulas, the tiled path against the whole-image path (same bits,
// same angles), the fast orientation against haarOrientation(), and the depth lookup against a plain median.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include <opencv2/imgproc.hpp>

#include "hnav/features/keypoints.hpp"
#include "hnav/features/rgbd_descriptor.hpp"
#include "hnav/features/synthetic.hpp"
#include "hnav/features/tiled_integral_image.hpp"
#include "test_support.hpp"

namespace hnav::features {
namespace {

TEST(TiledIntegralImage, SumsInsideMarkedTilesEqualBruteForceAndTheWholeImageBandByBand) {
  std::mt19937_64 rng(11);
  const int w = 83, h = 61;  // partial tiles on the right and at the bottom
  cv::Mat values(h, w, CV_32SC4);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 4; ++c) values.ptr<std::int32_t>(y)[4 * x + c] = static_cast<std::int32_t>(rng() % 1000000);
  const int tx = TiledIntegralImage::tilesAcross(w), ty = TiledIntegralImage::tilesDown(h);
  const IntegralImage whole(values);
  TiledIntegralImage tiled;
  for (int round = 0; round < 3; ++round) {  // rebuilds reuse the memory; stale tiles must not matter
    std::vector<std::uint8_t> marked(static_cast<std::size_t>(tx * ty));
    for (auto& m : marked) m = rng() % 3 != 0 ? 1 : 0;
    std::vector<std::int32_t> tile(16 * 16 * 4);
    // After band b: its marked tiles' bottom corners already hold their final values; bands come in order.
    struct Seen {
      int x, y;
      Lanes4 value;
    };
    std::vector<Seen> seen;
    std::vector<int> bands;
    auto band_done = [&](int b) {
      bands.push_back(b);
      const int y = std::min(h, 16 * b + 16);
      for (int t = 0; t < tx; ++t) {
        if (marked[static_cast<std::size_t>(b * tx + t)] != 0) seen.push_back({std::min(w, 16 * t + 16), y, tiled.at(std::min(w, 16 * t + 16), y, y - 1)});
      }
    };
    tiled.build(w, h, marked, [&](int x0, int y0) {
      for (int r = 0; r < 16; ++r)
        for (int c = 0; c < 16; ++c)
          for (int k = 0; k < 4; ++k) {
            const bool inside = x0 + c < w && y0 + r < h;
            tile[static_cast<std::size_t>((r * 16 + c) * 4 + k)] = inside ? values.ptr<std::int32_t>(y0 + r)[4 * (x0 + c) + k] : 0;
          }
      return tile.data();
    }, band_done);
    ASSERT_EQ(static_cast<int>(bands.size()), ty);
    for (int b = 0; b < ty; ++b) EXPECT_EQ(bands[static_cast<std::size_t>(b)], b);
    for (const Seen& q : seen) {
      const Lanes4 now = tiled.at(q.x, q.y, q.y - 1);
      for (int k = 0; k < 4; ++k) ASSERT_EQ(now[k], q.value[k]);
    }
    auto brute = [&](int x0, int y0, int x1, int y1, int c) {
      std::uint64_t sum = 0;
      for (int y = std::max(0, y0); y < std::min(h, y1); ++y)
        for (int x = std::max(0, x0); x < std::min(w, x1); ++x) sum += static_cast<std::uint64_t>(values.ptr<std::int32_t>(y)[4 * x + c]);
      return static_cast<std::uint32_t>(sum);
    };
    int checked = 0;
    for (int trial = 0; trial < 4000; ++trial) {
      const int x0 = static_cast<int>(rng() % (w + 10)) - 5, y0 = static_cast<int>(rng() % (h + 10)) - 5;
      const int x1 = x0 + static_cast<int>(rng() % 24), y1 = y0 + static_cast<int>(rng() % 24);
      if (!tiled.covers(x0, y0, x1, y1)) continue;
      ++checked;
      const int c = static_cast<int>(rng() % 4);
      ASSERT_EQ(tiled.rectSum(x0, y0, x1, y1, c), brute(x0, y0, x1, y1, c)) << x0 << "," << y0 << "–" << x1 << "," << y1;
      ASSERT_EQ(tiled.rectSum(x0, y0, x1, y1, c), whole.rectSum(x0, y0, x1, y1, c));
      const int half = static_cast<int>(rng() % 6);
      const Lanes4 s = tiled.windowSums(x0, y0, half);
      if (tiled.covers(x0 - half, y0 - half, x0 + half + 1, y0 + half + 1)) {
        for (int k = 0; k < 4; ++k) ASSERT_EQ(s[k], brute(x0 - half, y0 - half, x0 + half + 1, y0 + half + 1, k));
      }
    }
    EXPECT_GT(checked, 500);
  }
}

TEST(Lab, DescriptorChannelsFollowTheCieFormulasForAllColours) {
  // Every one of the 2^24 colours through RgbdDescriptor::channels, in 16 frames of 256 × 4096, against the CIE
  // formulas in double precision (and OpenCV's float conversion on every 7th level of each channel).
  double lin[256];
  for (int v = 0; v < 256; ++v) {
    const double c = v / 255.0;
    lin[v] = c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
  }
  auto f = [](double t) { return t > 0.008856 ? std::cbrt(t) : 7.787 * t + 16.0 / 116.0; };
  CameraIntrinsics camera{500, 500, 0, 0, 5000, 0, 0};
  double worst[3] = {0, 0, 0}, worst_opencv = 0;
  cv::Mat bgr(256, 4096, CV_8UC3);
  for (int band = 0; band < 16; ++band) {
    for (int y = 0; y < bgr.rows; ++y) {
      for (int x = 0; x < bgr.cols; ++x) {
        const int i = (band * 256 + y) * 4096 + x;  // colour i: B = bits 0–7, G = 8–15, R = 16–23
        bgr.at<cv::Vec3b>(y, x) = cv::Vec3b(static_cast<std::uint8_t>(i & 255), static_cast<std::uint8_t>((i >> 8) & 255),
                                            static_cast<std::uint8_t>(i >> 16));
      }
    }
    const RgbdFrame frame = makeRgbdFrame(bgr, cv::Mat(bgr.size(), CV_32F, cv::Scalar(1.25)), camera, "colours");
    const cv::Mat channels = RgbdDescriptor::channels(frame);
    cv::Mat unit, opencv;
    bgr.convertTo(unit, CV_32F, 1.0 / 255.0);
    cv::cvtColor(unit, opencv, cv::COLOR_BGR2Lab);
    for (int y = 0; y < bgr.rows; ++y) {
      for (int x = 0; x < bgr.cols; ++x) {
        const cv::Vec3b p = bgr.at<cv::Vec3b>(y, x);
        const double r = lin[p[2]], g = lin[p[1]], b = lin[p[0]];
        const double X = (0.412453 * r + 0.357580 * g + 0.180423 * b) / 0.950456, Y = 0.212671 * r + 0.715160 * g + 0.072169 * b,
                     Z = (0.019334 * r + 0.119193 * g + 0.950227 * b) / 1.088754;
        const double lab[3] = {Y > 0.008856 ? 116.0 * std::cbrt(Y) - 16.0 : 903.3 * Y, 500.0 * (f(X) - f(Y)), 200.0 * (f(Y) - f(Z))};
        const auto* v = channels.ptr<std::int32_t>(y) + 4 * x;
        ASSERT_EQ(v[0], 1250);  // depth in mm
        const double ours[3] = {v[1] * 116.0 / (1 << 20), v[2] * 500.0 / (1 << 20) - 128.0, v[3] * 200.0 / (1 << 20) - 128.0};
        const bool sampled = p[0] % 7 == 0 && p[1] % 7 == 0 && p[2] % 7 == 0;
        for (int c = 0; c < 3; ++c) {
          worst[c] = std::max(worst[c], std::abs(ours[c] - lab[c]));
          if (sampled) worst_opencv = std::max(worst_opencv, std::abs(ours[c] - static_cast<double>(opencv.at<cv::Vec3f>(y, x)[c])));
        }
      }
    }
  }
  EXPECT_LT(worst[0], 0.0027);  // L*  (0.0026 measured)
  EXPECT_LT(worst[1], 0.0115);  // a*  (0.011)
  EXPECT_LT(worst[2], 0.0048);  // b*  (0.0046)
  EXPECT_LT(worst_opencv, 0.6);  // OpenCV 4.6 interpolates its float conversion in a 3D table (errors ≈ 0.4)
  RecordProperty("worst_l", std::to_string(worst[0]));
  RecordProperty("worst_a", std::to_string(worst[1]));
  RecordProperty("worst_b", std::to_string(worst[2]));
}

// Keypoints anywhere (borders included), at ORB's pyramid sizes, each with a descriptor row and an angle.
std::vector<cv::KeyPoint> randomKeypoints(const RgbdFrame& frame, int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<cv::KeyPoint> out;
  for (int i = 0; i < count; ++i) {
    const float x = static_cast<float>((rng() % 100000) * 1e-5 * (frame.width() + 20) - 10);
    const float y = static_cast<float>((rng() % 100000) * 1e-5 * (frame.height() + 20) - 10);
    // Scale 1.2^0 … 1.2^7, and 4 (the largest; wide enough for the 64-bit orientation sums) now and then.
    const int level = static_cast<int>(rng() % 9);
    cv::KeyPoint k(x, y, 31.0f * (level == 8 ? 4.0f : static_cast<float>(std::pow(1.2, level))));
    k.class_id = i;
    out.push_back(k);
  }
  return out;
}

void expectSameDescriptors(const RgbdFrame& frame, const std::vector<cv::KeyPoint>& keypoints) {
  RgbdDescriptorOptions tiles, whole;
  tiles.max_tiled_fraction = 2.0;  // always tiles
  whole.max_tiled_fraction = 0.0;  // always the whole image
  for (const bool subpixel : {true, false}) {
    tiles.subpixel_windows = whole.subpixel_windows = subpixel;
    std::vector<cv::KeyPoint> k1 = keypoints, k2 = keypoints;
    RgbdDescriptorTimings t1, t2;
    const cv::Mat a = RgbdDescriptor(tiles).computeTimed(frame, k1, &t1), b = RgbdDescriptor(whole).computeTimed(frame, k2, &t2);
    ASSERT_EQ(t1.tiled_calls, 1);
    ASSERT_EQ(t2.whole_image_calls, 1);
    ASSERT_EQ(a.rows, b.rows);
    ASSERT_GT(a.rows, static_cast<int>(keypoints.size()) / 2);
    for (int r = 0; r < a.rows; ++r) {
      ASSERT_EQ(k1[static_cast<std::size_t>(r)].angle, k2[static_cast<std::size_t>(r)].angle) << "keypoint " << r;
      ASSERT_EQ(cv::norm(a.row(r), b.row(r), cv::NORM_HAMMING), 0.0) << "keypoint " << r << " subpixel " << subpixel;
    }
  }
}

TEST(RgbdDescriptor, TilesGiveTheSameDescriptorsAsTheWholeImage) {
  const RgbdFrame f = makeSyntheticFrame(250, 170, 3);
  expectSameDescriptors(f, randomKeypoints(f, 150, 1));
  // One keypoint at a time: its own footprint's tiles only, no slack from its neighbours'.
  for (const cv::KeyPoint& k : randomKeypoints(f, 300, 2)) {
    if (k.pt.x < 0 || k.pt.y < 0) continue;
    RgbdDescriptorOptions tiles, whole;
    tiles.max_tiled_fraction = 2.0, whole.max_tiled_fraction = 0.0;
    std::vector<cv::KeyPoint> k1{k}, k2{k};
    const cv::Mat a = RgbdDescriptor(tiles).compute(f, k1), b = RgbdDescriptor(whole).compute(f, k2);
    ASSERT_EQ(a.rows, b.rows);
    if (a.rows == 1) {
      ASSERT_EQ(cv::norm(a, b, cv::NORM_HAMMING), 0.0) << k.pt << " size " << k.size;
    }
  }
  std::vector<cv::KeyPoint> detected = detectKeypoints(f);
  detected.resize(std::min<std::size_t>(detected.size(), 40));  // few keypoints: most tiles unmarked
  expectSameDescriptors(f, detected);
}

TEST(RgbdDescriptorData, TilesGiveTheSameDescriptorsAsTheWholeImageOnTumDesk) {
  HNAV_REQUIRE_DATA(camera, "rgbd/tum-fr2-desk/camera.yaml");
  const auto dir = camera.parent_path();
  const RgbdFrame f = loadRgbdFrame(dir / "1.png", dir / "1_depth.png", loadCameraIntrinsics(camera));
  std::vector<cv::KeyPoint> k = detectKeypoints(f);
  k.resize(100);
  expectSameDescriptors(f, k);
}

TEST(RgbdDescriptor, EverySimdLevelGivesTheSameChannelsAndBits) {
  // The reference is the portable code (no intrinsics: what aarch64 and HNAV_PORTABLE builds run). On a
  // processor without AVX-512 or AVX2, or in such a build, the wider levels fall back and compare trivially.
  // Width 203: rows end in a partial group of lanes; the tiles over the right edge take the per-row kernel.
  const RgbdFrame f = makeSyntheticFrame(203, 150, 5);
  const SimdLevel levels[] = {SimdLevel::kPortable, SimdLevel::kSse2, SimdLevel::kAvx2, SimdLevel::kAvx512};
  const cv::Mat reference = RgbdDescriptor::channels(f, SimdLevel::kPortable);
  std::vector<cv::KeyPoint> k0 = randomKeypoints(f, 300, 6);
  RgbdDescriptorOptions o;
  o.simd = SimdLevel::kPortable;
  std::vector<cv::KeyPoint> kr = k0;
  const cv::Mat bits = RgbdDescriptor(o).compute(f, kr);
  ASSERT_GT(bits.rows, 150);
  for (const SimdLevel level : levels) {
    const cv::Mat c = RgbdDescriptor::channels(f, level);
    EXPECT_EQ(cv::norm(c.reshape(1), reference.reshape(1), cv::NORM_INF), 0.0) << static_cast<int>(level);
    for (const double fraction : {0.0, 2.0}) {  // the whole image and the tiles
      o.simd = level;
      o.max_tiled_fraction = fraction;
      std::vector<cv::KeyPoint> k = k0;
      const cv::Mat d = RgbdDescriptor(o).compute(f, k);
      ASSERT_EQ(d.rows, bits.rows);
      EXPECT_EQ(cv::norm(d, bits, cv::NORM_HAMMING), 0.0) << static_cast<int>(level) << " " << fraction;
    }
  }
}

TEST(RgbdDescriptor, AnglesAreThoseOfHaarOrientation) {
  const RgbdFrame f = makeSyntheticFrame(240, 180, 8);
  const IntegralImage integral(RgbdDescriptor::channels(f));
  for (const double sigma : {0.0, 2.0}) {
    RgbdDescriptorOptions o;
    o.orientation.sigma = sigma;
    const RgbdDescriptor ours(o);
    std::vector<cv::KeyPoint> k = randomKeypoints(f, 60, 4);
    const std::vector<cv::KeyPoint> input = k;
    ours.compute(f, k);
    ASSERT_GT(k.size(), 30u);
    for (const cv::KeyPoint& p : k) {
      const cv::KeyPoint& original = input[static_cast<std::size_t>(p.class_id)];
      double expected = ours.orientation(integral, original.pt.x, original.pt.y, p.size) * 180.0 / M_PI;
      if (expected < 0) expected += 360.0;
      EXPECT_NEAR(p.angle, expected, 1e-3) << "sigma " << sigma;
    }
  }
}

TEST(KeypointDepth, MedianSelectionEqualsNthElementOnWideRangesTiesAndHoles) {
  // The bucketed selection against std::nth_element: depths from 1 mm to 50 m (past both end buckets), long runs
  // of equal readings (a sensor's steps), holes, and radii up to 40.
  std::mt19937_64 rng(17);
  for (int trial = 0; trial < 200; ++trial) {
    cv::Mat depth(90, 90, CV_32F);
    const int style = trial % 3;
    for (int y = 0; y < depth.rows; ++y) {
      for (int x = 0; x < depth.cols; ++x) {
        float z = 0.0f;
        if (rng() % 4 != 0) {
          if (style == 0) z = static_cast<float>(std::exp(std::log(0.001) + (std::log(50.0) - std::log(0.001)) * static_cast<double>(rng() % 100000) * 1e-5));
          if (style == 1) z = 2.0f + static_cast<float>(rng() % 4) * 0.002f;  // four values only
          if (style == 2) z = 0.5f + static_cast<float>(rng() % 5000) * 1e-3f;
        }
        depth.at<float>(y, x) = z;
      }
    }
    const int cx = static_cast<int>(rng() % 90), cy = static_cast<int>(rng() % 90), radius = static_cast<int>(rng() % 41);
    depth.at<float>(cy, cx) = 0.0f;  // no reading at the keypoint: the median decides
    std::vector<float> readings;
    for (int y = std::max(0, cy - radius); y <= std::min(89, cy + radius); ++y)
      for (int x = std::max(0, cx - radius); x <= std::min(89, cx + radius); ++x)
        if (depth.at<float>(y, x) > 0) readings.push_back(depth.at<float>(y, x));
    float expected = 0.0f;
    if (!readings.empty()) {
      std::nth_element(readings.begin(), readings.begin() + static_cast<std::ptrdiff_t>(readings.size() / 2), readings.end());
      expected = readings[readings.size() / 2];
    }
    ASSERT_EQ(keypointDepth(depth, cx, cy, radius), expected) << trial;
  }
}

TEST(KeypointDepth, IsTheReadingOrTheMedianOfTheReadingsNearbyWithAFloorOrNot) {
  std::mt19937_64 rng(5);
  cv::Mat depth(60, 70, CV_32F);
  for (int y = 0; y < depth.rows; ++y)
    for (int x = 0; x < depth.cols; ++x) depth.at<float>(y, x) = rng() % 3 == 0 ? 0.0f : 0.5f + static_cast<float>(rng() % 5000) * 1e-3f;
  for (int trial = 0; trial < 300; ++trial) {
    const int cx = static_cast<int>(rng() % 70), cy = static_cast<int>(rng() % 60), radius = static_cast<int>(rng() % 12);
    std::vector<float> readings;
    for (int y = std::max(0, cy - radius); y <= std::min(59, cy + radius); ++y)
      for (int x = std::max(0, cx - radius); x <= std::min(69, cx + radius); ++x)
        if (depth.at<float>(y, x) > 0) readings.push_back(depth.at<float>(y, x));
    float expected = depth.at<float>(cy, cx);
    if (!(expected > 0) && !readings.empty()) {
      std::nth_element(readings.begin(), readings.begin() + static_cast<std::ptrdiff_t>(readings.size() / 2), readings.end());
      expected = readings[readings.size() / 2];
    }
    ASSERT_EQ(keypointDepth(depth, cx, cy, radius), expected) << cx << "," << cy << " r " << radius;
    // With a floor (the descriptor's shortcut when most readings are below it): max(median, floor), 0 for none.
    const float floor = 0.5f + static_cast<float>(rng() % 5000) * 1e-3f;
    ASSERT_EQ(keypointDepthAtLeast(depth, cx, cy, radius, floor), expected > 0 ? std::max(expected, floor) : 0.0f)
        << "floor " << floor;
  }
}

}  // namespace
}  // namespace hnav::features
