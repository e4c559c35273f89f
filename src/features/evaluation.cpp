#include "hnav/features/evaluation.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>

#include <Eigen/LU>

#include "hnav/core/error.hpp"

namespace hnav::features {
namespace {

Eigen::Vector2d apply(const Eigen::Matrix<double, 2, 3>& a, const cv::Point2f& p) {
  return a.leftCols<2>() * Eigen::Vector2d(p.x, p.y) + a.col(2);
}

// Candidate matches of one descriptor pooled over frames: distance and correctness.
struct Candidate {
  float distance;
  bool correct;
};

}  // namespace

ImageTransform ImageTransform::parse(const std::string& text, const std::string& source) {
  const auto colon = text.find(':');
  const std::string kind = text.substr(0, colon);
  if (colon == std::string::npos || (kind != "translate" && kind != "rotate")) {
    throw InputError(source, "'" + text + "' is not translate:PIXELS or rotate:DEGREES");
  }
  const std::string number = text.substr(colon + 1);
  double value = 0.0;
  const auto [end, ec] = std::from_chars(number.data(), number.data() + number.size(), value);
  if (ec != std::errc{} || end != number.data() + number.size() || number.empty() || !std::isfinite(value)) {
    throw InputError(source, "'" + number + "' in '" + text + "' is not a number");
  }
  if (std::abs(value) > (kind == "translate" ? 10000.0 : 360.0)) throw InputError(source, "'" + text + "' is out of range");
  ImageTransform t;
  t.kind = kind == "translate" ? Kind::kTranslate : Kind::kRotate;
  t.amount = value;
  return t;
}

std::string ImageTransform::toString() const {
  std::string number = std::to_string(amount);
  number.erase(number.find_last_not_of('0') + 1);
  if (!number.empty() && number.back() == '.') number.pop_back();
  return (kind == Kind::kTranslate ? "translate:" : "rotate:") + number;
}

Eigen::Matrix<double, 2, 3> ImageTransform::forward(int width, int height) const {
  Eigen::Matrix<double, 2, 3> a;
  if (kind == Kind::kTranslate) {
    a << 1, 0, amount, 0, 1, 0;
    return a;
  }
  // Counter-clockwise as displayed (y down): a point right of the centre moves up.
  const double t = amount * M_PI / 180.0, c = std::cos(t), s = std::sin(t);
  const Eigen::Vector2d centre((width - 1) / 2.0, (height - 1) / 2.0);
  Eigen::Matrix2d r;
  r << c, s, -s, c;
  a.leftCols<2>() = r;
  a.col(2) = centre - r * centre;
  return a;
}

RgbdFrame transformFrame(const RgbdFrame& frame, const ImageTransform& transform) {
  const int w = frame.width(), h = frame.height();
  const Eigen::Matrix<double, 2, 3> a = transform.forward(w, h);
  const Eigen::Matrix2d inv = Eigen::Matrix2d(a.leftCols<2>()).inverse();
  const Eigen::Vector2d offset = -inv * a.col(2);
  RgbdFrame out;
  out.camera = frame.camera;
  out.name = frame.name + " (" + transform.toString() + ")";
  out.bgr = cv::Mat::zeros(frame.bgr.size(), CV_8UC3);
  out.depth_m = cv::Mat::zeros(frame.depth_m.size(), CV_32F);
  for (int y = 0; y < h; ++y) {
    auto* colour = out.bgr.ptr<std::uint8_t>(y);
    auto* depth = out.depth_m.ptr<float>(y);
    for (int x = 0; x < w; ++x) {
      const Eigen::Vector2d p = inv * Eigen::Vector2d(x, y) + offset;
      // Depth: nearest neighbour.
      const long nx = std::lround(p.x()), ny = std::lround(p.y());
      if (nx >= 0 && ny >= 0 && nx < w && ny < h) depth[x] = frame.depth_m.at<float>(static_cast<int>(ny), static_cast<int>(nx));
      // Colour: bilinear over the image extended by zeros.
      const double fx = std::floor(p.x()), fy = std::floor(p.y());
      const int x0 = static_cast<int>(fx), y0 = static_cast<int>(fy);
      if (x0 < -1 || y0 < -1 || x0 >= w || y0 >= h) continue;
      const double ax = p.x() - fx, ay = p.y() - fy;
      double sum[3] = {0, 0, 0};
      for (int dy = 0; dy < 2; ++dy) {
        const int yy = y0 + dy;
        if (yy < 0 || yy >= h) continue;
        const auto* src = frame.bgr.ptr<std::uint8_t>(yy);
        for (int dx = 0; dx < 2; ++dx) {
          const int xx = x0 + dx;
          if (xx < 0 || xx >= w) continue;
          const double weight = (dx ? ax : 1 - ax) * (dy ? ay : 1 - ay);
          for (int c = 0; c < 3; ++c) sum[c] += weight * src[3 * xx + c];
        }
      }
      for (int c = 0; c < 3; ++c) colour[3 * x + c] = static_cast<std::uint8_t>(std::clamp(std::lround(sum[c]), 0L, 255L));
    }
  }
  return out;
}

bool EvaluationOptions::isValid(std::string* why) const {
  auto fail = [&](const std::string& text) {
    if (why != nullptr) *why = text;
    return false;
  };
  std::string inner;
  if (!detector.isValid(&inner)) return fail("detector: " + inner);
  if (!(ratio > 0)) return fail("ratio must be positive");
  if (!(correct_px > 0) || !std::isfinite(correct_px)) return fail("correct_px must be positive");
  if (threshold_steps < 1 || threshold_steps > 100000) return fail("threshold_steps must be 1..100000");
  return true;
}

PrPoint DescriptorEvaluation::bestRecallAtPrecision(double min_precision) const {
  PrPoint best;
  best.possible = possible;
  for (const PrPoint& p : curve) {
    if (p.returned > 0 && p.precision >= min_precision && p.recall > best.recall) best = p;
  }
  return best;
}

double DescriptorEvaluation::precisionAtRecall(double recall) const {
  for (const PrPoint& p : curve) {
    if (p.returned > 0 && p.recall >= recall) return p.precision;
  }
  return std::nan("");
}

nlohmann::json DescriptorEvaluation::toJson() const {
  nlohmann::json points = nlohmann::json::array();
  for (const PrPoint& p : curve) {
    points.push_back({{"threshold", p.threshold}, {"precision", p.precision}, {"recall", p.recall},
                      {"returned", p.returned}, {"correct", p.correct}, {"possible", p.possible}});
  }
  return points;
}

nlohmann::json EvaluationSummary::toJson() const {
  nlohmann::json out = {{"transform", transform}, {"frames", frames}};
  nlohmann::json summary = nlohmann::json::object();
  for (const DescriptorEvaluation& d : descriptors) {
    out[d.name] = d.toJson();
    const PrPoint at95 = d.bestRecallAtPrecision(0.95);
    const PrPoint& last = d.curve.back();
    summary[d.name] = {{"recall_at_precision_0.95", at95.recall},
                       {"precision_there", at95.precision},
                       {"threshold_there", at95.threshold},
                       {"final_recall", last.recall},
                       {"final_precision", last.precision},
                       {"possible", d.possible},
                       {"detected", d.detected},
                       {"described", d.described},
                       {"describe_seconds", d.seconds}};
  }
  out["summary"] = summary;
  return out;
}

EvaluationSummary evaluateDescriptors(int frame_count, const std::function<RgbdFrame(int)>& load,
                                      const std::vector<const Descriptor*>& descriptors,
                                      const EvaluationOptions& options, Progress* progress) {
  std::string why;
  requireValid(options, "EvaluationOptions");
  EvaluationSummary summary;
  summary.transform = options.transform.toString();
  summary.frames = frame_count;
  std::vector<std::vector<Candidate>> candidates(descriptors.size());
  summary.descriptors.resize(descriptors.size());
  for (std::size_t d = 0; d < descriptors.size(); ++d) summary.descriptors[d].name = descriptors[d]->name();
  const double correct2 = options.correct_px * options.correct_px;
  MatchFilterOptions filter;
  filter.mutual = options.mutual;
  filter.ratio = options.ratio;
  long possible = 0;
  for (int f = 0; f < frame_count; ++f) {
    if (progress != nullptr) progress->update(static_cast<double>(f) / frame_count, "features: frame " + std::to_string(f + 1));
    const RgbdFrame frame1 = load(f);
    const RgbdFrame frame2 = transformFrame(frame1, options.transform);
    const Eigen::Matrix<double, 2, 3> a = options.transform.forward(frame1.width(), frame1.height());
    const std::vector<cv::KeyPoint> kp1 = detectKeypoints(frame1, options.detector);
    const std::vector<cv::KeyPoint> kp2 = detectKeypoints(frame2, options.detector);
    for (const cv::KeyPoint& k : kp1) {
      const Eigen::Vector2d q = apply(a, k.pt);
      if (q.x() < 0 || q.y() < 0 || q.x() >= frame2.width() || q.y() >= frame2.height()) continue;
      for (const cv::KeyPoint& k2 : kp2) {
        if ((Eigen::Vector2d(k2.pt.x, k2.pt.y) - q).squaredNorm() <= correct2) {
          ++possible;
          break;
        }
      }
    }
    for (std::size_t d = 0; d < descriptors.size(); ++d) {
      DescriptorEvaluation& result = summary.descriptors[d];
      std::vector<cv::KeyPoint> k1 = kp1, k2 = kp2;
      Stopwatch watch;
      const cv::Mat d1 = descriptors[d]->compute(frame1, k1);
      const cv::Mat d2 = descriptors[d]->compute(frame2, k2);
      result.seconds += watch.wallSeconds();
      result.detected += static_cast<long>(kp1.size());
      result.described += static_cast<long>(k1.size());
      const std::vector<cv::DMatch> matches = matchDescriptors(d1, d2, filter);
      FrameMatches picture;
      for (const cv::DMatch& m : matches) {
        const Eigen::Vector2d q = apply(a, k1[static_cast<std::size_t>(m.queryIdx)].pt);
        const cv::Point2f& p2 = k2[static_cast<std::size_t>(m.trainIdx)].pt;
        const bool ok = (Eigen::Vector2d(p2.x, p2.y) - q).squaredNorm() <= correct2;
        candidates[d].push_back({m.distance, ok});
        if (f == 0) picture.correct.push_back(ok);
      }
      if (f == 0) {
        picture.keypoints1 = std::move(k1);
        picture.keypoints2 = std::move(k2);
        picture.matches = matches;
        result.first_frame = std::move(picture);
      }
    }
  }
  for (std::size_t d = 0; d < descriptors.size(); ++d) {
    DescriptorEvaluation& result = summary.descriptors[d];
    result.possible = possible;
    std::vector<Candidate>& c = candidates[d];
    std::sort(c.begin(), c.end(), [](const Candidate& x, const Candidate& y) { return x.distance < y.distance; });
    const double max_t = descriptors[d]->maxDistance();
    std::size_t next = 0;
    long returned = 0, correct = 0;
    for (int i = 0; i <= options.threshold_steps; ++i) {
      const double t = max_t * i / options.threshold_steps;
      while (next < c.size() && c[next].distance <= t) {
        ++returned;
        correct += c[next].correct ? 1 : 0;
        ++next;
      }
      PrPoint p;
      p.threshold = t;
      p.returned = returned;
      p.correct = correct;
      p.possible = possible;
      p.precision = returned > 0 ? static_cast<double>(correct) / static_cast<double>(returned) : 1.0;
      p.recall = possible > 0 ? static_cast<double>(correct) / static_cast<double>(possible) : 0.0;
      result.curve.push_back(p);
    }
  }
  if (progress != nullptr) progress->update(1.0, "features: done");
  return summary;
}

EvaluationSummary evaluateDescriptors(const std::vector<RgbdFrame>& frames,
                                      const std::vector<const Descriptor*>& descriptors,
                                      const EvaluationOptions& options, Progress* progress) {
  return evaluateDescriptors(
      static_cast<int>(frames.size()), [&frames](int i) { return frames[static_cast<std::size_t>(i)]; }, descriptors,
      options, progress);
}

}  // namespace hnav::features
