#include "hnav/features/report.hpp"

#include <cmath>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "hnav/core/io.hpp"

namespace hnav::features {

Plot precisionRecallPlot(const EvaluationSummary& summary, const std::string& title) {
  Plot plot(title);
  plot.setXLabel("1 − precision");
  plot.setYLabel("recall");
  const Marker markers[] = {Marker::kCircle, Marker::kSquare, Marker::kTriangle, Marker::kDiamond};
  int i = 0;
  for (const DescriptorEvaluation& d : summary.descriptors) {
    std::vector<double> xs, ys;
    // Every 8th threshold keeps the markers readable; the last point is always drawn.
    for (std::size_t k = 0; k < d.curve.size(); ++k) {
      const PrPoint& p = d.curve[k];
      if (p.returned == 0 || (k % 8 != 0 && k + 1 != d.curve.size())) continue;
      xs.push_back(1.0 - p.precision);
      ys.push_back(p.recall);
    }
    plot.addLine(d.name, xs, ys, {}, std::nullopt, markers[i++ % 4]);
  }
  plot.setYRange(0.0, 1.0);
  return plot;
}

std::string matchPicturePng(const RgbdFrame& frame1, const RgbdFrame& frame2, const FrameMatches& matches,
                            const std::string& caption, double max_distance) {
  const int w = frame1.width(), h = frame1.height(), band = 28;
  cv::Mat canvas(h + band, 2 * w, CV_8UC3, cv::Scalar(255, 255, 255));
  frame1.bgr.copyTo(canvas(cv::Rect(0, 0, w, h)));
  frame2.bgr.copyTo(canvas(cv::Rect(w, 0, w, h)));
  int shown = 0, right = 0;
  for (std::size_t i = 0; i < matches.matches.size(); ++i) {
    const cv::DMatch& m = matches.matches[i];
    if (m.distance > max_distance) continue;
    const cv::Point2f a = matches.keypoints1[static_cast<std::size_t>(m.queryIdx)].pt;
    const cv::Point2f b = matches.keypoints2[static_cast<std::size_t>(m.trainIdx)].pt + cv::Point2f(static_cast<float>(w), 0);
    const bool ok = matches.correct[i];
    const cv::Scalar colour = ok ? cv::Scalar(60, 180, 60) : cv::Scalar(40, 40, 230);  // BGR
    cv::line(canvas, a, b, colour, 1, cv::LINE_AA);
    cv::circle(canvas, a, 3, colour, 1, cv::LINE_AA);
    cv::circle(canvas, b, 3, colour, 1, cv::LINE_AA);
    ++shown;
    right += ok ? 1 : 0;
  }
  const std::string text = caption + ": " + std::to_string(shown) + " matches, " + std::to_string(right) +
                           " correct (green), " + std::to_string(shown - right) + " wrong (red)";
  cv::putText(canvas, text, cv::Point(8, h + 19), cv::FONT_HERSHEY_SIMPLEX, 0.55, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  std::vector<unsigned char> png;
  cv::imencode(".png", canvas, png);
  return std::string(png.begin(), png.end());
}

std::vector<std::filesystem::path> writeEvaluationPictures(const EvaluationSummary& summary, const RgbdFrame& first,
                                                           const ImageTransform& transform,
                                                           const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> files = {dir / "pr.svg", dir / "pr.png"};
  const Plot plot = precisionRecallPlot(summary, "Precision–recall, " + summary.transform + " (" +
                                                     std::to_string(summary.frames) + " frames)");
  plot.saveSvg(files[0]);
  plot.savePng(files[1]);
  const RgbdFrame second = transformFrame(first, transform);
  for (const DescriptorEvaluation& d : summary.descriptors) {
    const PrPoint at = d.bestRecallAtPrecision(0.95);
    const double t = at.returned > 0 ? at.threshold : d.curve.back().threshold;
    files.push_back(dir / ("matches-" + d.name + ".png"));
    writeFileAtomic(files.back(),
                    matchPicturePng(first, second, d.first_frame, d.name + ", T = " + std::to_string(std::lround(t)), t));
  }
  return files;
}

}  // namespace hnav::features
