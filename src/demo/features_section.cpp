// The demo's features section: our RGB-D descriptor (ch. 4.3) against BRAND, ORB and SIFT under the evaluation
// protocol of 4.5.1 on a generated textured RGB-D frame, on the real TUM fr2/desk frames when present, and the
// time per 100 descriptors (4.5.4).

#include <cmath>

#include "demo/format.hpp"
#include "hnav/core/io.hpp"
#include "hnav/demo/demo.hpp"
#include "hnav/features/bench.hpp"
#include "hnav/features/brand.hpp"
#include "hnav/features/opencv_descriptors.hpp"
#include "hnav/features/evaluation.hpp"
#include "hnav/features/report.hpp"
#include "hnav/features/synthetic.hpp"

namespace hnav::demo {
namespace {

using namespace hnav::features;

// One transform on a set of frames: PR plot, a row per descriptor, and the numbers.
nlohmann::json evaluateAndShow(ReportSection& section, const std::vector<RgbdFrame>& frames, const std::string& label,
                               const std::string& file_stem,
                               const std::string& transform, const std::vector<const Descriptor*>& descriptors,
                               const std::filesystem::path& dir, std::vector<std::vector<std::string>>& rows,
                               bool picture) {
  EvaluationOptions options;
  options.transform = ImageTransform::parse(transform);
  const EvaluationSummary s = evaluateDescriptors(frames, descriptors, options);
  const std::string stem = file_stem + "-" + (options.transform.kind == ImageTransform::Kind::kTranslate ? "translate" : "rotate");
  writeJsonAtomic(dir / (stem + ".json"), s.toJson());
  const Plot plot = precisionRecallPlot(s, "Precision–recall, " + label + ", " + transform);
  const std::string svg = plot.encodeSvg();
  writeFileAtomic(dir / (stem + ".svg"), svg);
  section.svgFigure(svg, "Precision–recall on " + label + " (" + std::to_string(frames.size()) + " frame(s)), " +
                             transform + ": x = 1 − precision as in Fig. 4.5/4.6; each point is one threshold T.");
  nlohmann::json numbers = nlohmann::json::object();
  for (const DescriptorEvaluation& d : s.descriptors) {
    const PrPoint at = d.bestRecallAtPrecision(0.95);
    const PrPoint& last = d.curve.back();
    rows.push_back({label, transform, d.name, fixed(at.recall, 3), fixed(at.precision, 3), fixed(last.recall, 3),
                    fixed(last.precision, 3), std::to_string(d.possible)});
    numbers[d.name] = {{"recall_at_p95", at.recall}, {"final_recall", last.recall}, {"final_precision", last.precision}};
    if (picture && d.name == "ours") {
      const RgbdFrame second = transformFrame(frames.front(), options.transform);
      const std::string png = matchPicturePng(frames.front(), second, d.first_frame, "ours, " + transform, at.threshold);
      writeFileAtomic(dir / (stem + "-matches-ours.png"), png);
      section.pngFigure(png, "Our descriptor's matches on " + label + " under " + transform + " at T = " +
                                 fixed(at.threshold, 0) + " (the best recall with precision ≥ 0.95).");
    }
  }
  return numbers;
}

}  // namespace

nlohmann::json addFeaturesSection(HtmlReport& report, const DemoOptions& options, Progress* progress) {
  SilentProgress silent;
  Progress* p = progress != nullptr ? progress : &silent;
  ReportSection& section = report.addSection("features", "features — a binary RGB-D descriptor (ch. 4.3)");
  const std::filesystem::path dir = options.out / "features";
  section.paragraph(
      "Our 256-bit descriptor compares 9×9 window sums of depth, L*, a* and b* (64 bits each) at a seeded "
      "Gaussian pattern, scaled with the keypoint's depth and rotated to its Haar-wavelet orientation. Each frame "
      "is paired with a copy shifted by 10 px and one rotated by 30°; 500 ORB/FAST keypoints per image, mutual + "
      "ratio (0.8) + threshold matching, a match is correct within 3 px (the protocol of issue 6).");
  const RgbdDescriptor ours;
  const BrandDescriptor brand;
  const OrbDescriptor orb;
  const SiftDescriptor sift;
  const std::vector<const Descriptor*> all = {&ours, &brand, &orb, &sift};
  std::vector<std::vector<std::string>> rows;
  nlohmann::json numbers;
  p->update(0.0, "features: synthetic frame");
  const std::vector<RgbdFrame> synthetic = {makeSyntheticFrame(320, 240, options.seed)};
  for (const char* t : {"translate:10", "rotate:30"}) {
    numbers["synthetic"][t] = evaluateAndShow(section, synthetic, "synthetic", "synthetic", t, all, dir, rows, false);
  }
  const auto camera = options.use_data_dir ? findDataFile("rgbd/tum-fr2-desk/camera.yaml") : std::nullopt;
  RgbdFrame timing_frame = makeSyntheticFrame(640, 480, options.seed);
  if (camera) {
    p->update(0.3, "features: TUM fr2/desk");
    const auto d = camera->parent_path();
    const CameraIntrinsics c = loadCameraIntrinsics(*camera);
    const std::vector<RgbdFrame> tum = {loadRgbdFrame(d / "1.png", d / "1_depth.png", c), loadRgbdFrame(d / "2.png", d / "2_depth.png", c)};
    for (const char* t : {"translate:10", "rotate:30"}) {
      numbers["tum"][t] = evaluateAndShow(section, tum, "TUM fr2/desk", "tum", t, all, dir, rows, true);
    }
    timing_frame = tum.front();
  } else {
    section.note("The real TUM fr2/desk frames were not found under $HNAV_DATA_DIR; only the generated frame is shown.");
  }
  section.table({"frames", "transform", "descriptor", "recall at P ≥ 0.95", "precision there", "recall at T max",
                 "precision at T max", "possible"},
                rows);
  p->update(0.8, "features: timing");
  DescriptorBenchOptions bench;
  bench.repeats = 5;
  bench.warmup = 1;
  bench.all_keypoints = false;  // the demo shows the 100-keypoint times only
  const DescriptorBenchSummary times = benchmarkDescriptors(timing_frame, all, bench);
  writeJsonAtomic(dir / "bench.json", times.toJson());
  double orb_ms = 0.0;
  for (const auto& t : times.timings) orb_ms = t.name == "orb" ? t.median_ms_per_100 : orb_ms;
  std::vector<std::vector<std::string>> time_rows;
  for (const auto& t : times.timings) {
    time_rows.push_back({t.name, fixed(t.median_ms_per_100, 2), orb_ms > 0 ? fixed(t.median_ms_per_100 / orb_ms, 1) + "×" : "–"});
    numbers["ms_per_100"][t.name] = t.median_ms_per_100;
  }
  section.paragraph("Time per 100 descriptors on the same keypoints of " + std::string(camera ? "TUM frame 1" : "a generated frame") +
                    " (one thread, median of 5 runs after a warm-up, including each descriptor's per-image work; "
                    "this run's machine may be busy, so read the ratios).");
  section.table({"descriptor", "ms per 100", "× ORB"}, time_rows);
  p->update(1.0, "features: done");
  return numbers;
}

}  // namespace hnav::demo
