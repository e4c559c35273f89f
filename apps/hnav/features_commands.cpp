// `hnav features eval` and `hnav features bench`: the RGB-D descriptor evaluation of ch. 4.5.1 and the timing of
// ch. 4.5.4. Flags map onto hnav::features options; the library does the work.

#include <cmath>
#include <iostream>
#include <sstream>

#include "command.hpp"
#include "hnav/core/error.hpp"
#include "hnav/core/io.hpp"
#include "hnav/features/bench.hpp"
#include "hnav/features/evaluation.hpp"
#include "hnav/features/report.hpp"

namespace hnav::cli {
namespace {

using namespace hnav::features;

// Where the frames come from: --rgb/--depth pairs or a TUM sequence directory.
struct FrameFlags {
  std::vector<std::string> rgb, depth;
  std::string camera, sequence;
  int frames = 0;
  std::string descriptors = "ours,brand,orb,sift";
  int features = 500;
};

void addFrameFlags(CLI::App* v, FrameFlags& f) {
  v->add_option("--rgb", f.rgb, "Colour PNG (repeat for several frames)");
  v->add_option("--depth", f.depth, "16-bit depth PNG of the frame given by the --rgb at the same position");
  v->add_option("--sequence", f.sequence, "TUM RGB-D sequence directory (rgb.txt, depth.txt), instead of --rgb/--depth");
  v->add_option("--frames", f.frames, "Use the first N frames of --sequence (0: all)")
      ->check(numberIn(0, 1e7));
  v->add_option("--camera", f.camera, "Camera YAML: fx fy cx cy depth_scale [width height]")->required();
  v->add_option("--descriptors", f.descriptors, "Comma-separated: ours, brand, orb, sift")->capture_default_str();
  v->add_option("--features", f.features, "Keypoints per image (ORB/FAST detector)")
      ->check(numberIn(1, 100000))->capture_default_str();
}

std::vector<FramePaths> framePaths(const FrameFlags& f) {
  std::vector<FramePaths> paths;
  if (!f.sequence.empty()) {
    if (!f.rgb.empty() || !f.depth.empty()) throw InputError("--sequence", "give either --sequence or --rgb/--depth");
    paths = readTumSequence(f.sequence);
    if (f.frames > 0 && static_cast<std::size_t>(f.frames) < paths.size()) paths.resize(static_cast<std::size_t>(f.frames));
    return paths;
  }
  if (f.rgb.empty()) throw InputError("--rgb", "give at least one --rgb/--depth pair or --sequence");
  if (f.rgb.size() != f.depth.size()) {
    throw InputError("--depth", std::to_string(f.rgb.size()) + " --rgb but " + std::to_string(f.depth.size()) +
                                    " --depth files; give one depth image per colour image");
  }
  for (std::size_t i = 0; i < f.rgb.size(); ++i) paths.push_back({f.rgb[i], f.depth[i], 0.0});
  return paths;
}

std::vector<std::unique_ptr<Descriptor>> parseDescriptors(const std::string& list) {
  std::vector<std::unique_ptr<Descriptor>> out;
  std::stringstream in(list);
  std::string name;
  while (std::getline(in, name, ',')) {
    if (name.empty()) continue;
    for (const auto& d : out) {
      if (d->name() == name) throw InputError("--descriptors", "'" + name + "' is listed twice");
    }
    out.push_back(makeDescriptor(name));
  }
  if (out.empty()) throw InputError("--descriptors", "no descriptor given");
  return out;
}

std::vector<const Descriptor*> pointers(const std::vector<std::unique_ptr<Descriptor>>& list) {
  std::vector<const Descriptor*> out;
  for (const auto& d : list) out.push_back(d.get());
  return out;
}

struct EvalArgs {
  CommonOptions common;
  FrameFlags frames;
  std::string transform = "translate:10";
  double ratio = 0.8;
};

int runEval(EvalArgs& a) {
  EvaluationOptions options;
  options.transform = ImageTransform::parse(a.transform);
  options.ratio = a.ratio;
  options.detector.features = a.frames.features;
  std::string why;
  if (!options.isValid(&why)) throw InputError("options", why);
  const CameraIntrinsics camera = loadCameraIntrinsics(a.frames.camera);
  const std::vector<FramePaths> paths = framePaths(a.frames);
  const auto owned = parseDescriptors(a.frames.descriptors);
  // Check every file before the long run, so a bad one fails at once.
  for (const FramePaths& p : paths) {
    readFile(p.rgb, std::uint64_t{1} << 30);
    readFile(p.depth, std::uint64_t{1} << 30);
  }
  auto load = [&](int i) {
    const FramePaths& p = paths[static_cast<std::size_t>(i)];
    return loadRgbdFrame(p.rgb, p.depth, camera);
  };
  auto progress = makeProgress(a.common);
  const EvaluationSummary summary =
      evaluateDescriptors(static_cast<int>(paths.size()), load, pointers(owned), options, progress.get());
  progress->finish();
  nlohmann::json result = summary.toJson();
  if (!a.common.out.empty()) {
    ensureDirectory(a.common.out);
    const std::filesystem::path dir(a.common.out);
    writeJsonAtomic(dir / "results.json", result);
    writeEvaluationPictures(summary, load(0), options.transform, dir);
  }
  if (a.common.json) {
    printJson(result["summary"]);
  } else if (!a.common.quiet) {
    std::cout << summary.transform << " on " << summary.frames << " frames:\n";
    for (const DescriptorEvaluation& d : summary.descriptors) {
      const PrPoint at = d.bestRecallAtPrecision(0.95);
      const PrPoint& last = d.curve.back();
      std::cout << "  " << d.name << ": recall " << at.recall << " at precision " << at.precision
                << " (best with precision >= 0.95); at the largest threshold recall " << last.recall
                << ", precision " << last.precision << "\n";
    }
  }
  return 0;
}

struct BenchArgs {
  CommonOptions common;
  FrameFlags frames;
  DescriptorBenchOptions options;
};

int runBench(BenchArgs& a) {
  a.options.detector.features = a.frames.features;
  std::string why;
  if (!a.options.isValid(&why)) throw InputError("options", why);
  const CameraIntrinsics camera = loadCameraIntrinsics(a.frames.camera);
  const std::vector<FramePaths> paths = framePaths(a.frames);
  const auto owned = parseDescriptors(a.frames.descriptors);
  const RgbdFrame frame = loadRgbdFrame(paths.front().rgb, paths.front().depth, camera);
  const DescriptorBenchSummary summary = benchmarkDescriptors(frame, pointers(owned), a.options);
  nlohmann::json result = summary.toJson();
  result["frame"] = paths.front().rgb.string();
  if (!a.common.out.empty()) {
    ensureDirectory(a.common.out);
    writeJsonAtomic(std::filesystem::path(a.common.out) / "bench.json", result);
  }
  if (a.common.json) {
    printJson(result);
  } else if (!a.common.quiet) {
    for (const DescriptorTiming& t : summary.timings) {
      std::cout << "  " << t.name << ": " << t.median_ms_per_100 << " ms per 100 descriptors (median of "
                << t.runs_ms.size() << " runs, one thread)";
      if (t.keypoints_all > 0) std::cout << "; " << t.median_ms_per_100_all << " per 100 when describing " << t.keypoints_all;
      std::cout << "\n";
    }
  }
  return 0;
}

}  // namespace

void registerFeaturesCommands(CLI::App& app, CommandRegistry& registry) {
  CLI::App* features = app.add_subcommand("features", std::string(systemSummary("features")));
  features->require_subcommand(1);

  auto eval = std::make_shared<EvalArgs>();
  CLI::App* v = registry.addVerb(
      *features, "eval", "Precision and recall of descriptors on frames paired with a transformed copy (4.5.1)",
      "hnav features eval --rgb 1.png --depth 1_depth.png --camera camera.yaml --transform rotate:30 "
      "--descriptors ours,brand,orb,sift --out out/eval",
      [eval] { return runEval(*eval); });
  addFrameFlags(v, eval->frames);
  v->add_option("--transform", eval->transform, "translate:PIXELS or rotate:DEGREES")->capture_default_str();
  v->add_option("--ratio", eval->ratio, "Distance ratio r of eq. 4.5")->check(positiveUpTo(1.0))->capture_default_str();
  CommandRegistry::addCommonOptions(v, eval->common, true, false);

  auto bench = std::make_shared<BenchArgs>();
  v = registry.addVerb(*features, "bench", "Time per 100 descriptors of each type on the same keypoints (4.5.4)",
                       "hnav features bench --rgb 1.png --depth 1_depth.png --camera camera.yaml --out out/bench",
                       [bench] { return runBench(*bench); });
  addFrameFlags(v, bench->frames);
  v->add_option("--keypoints", bench->options.keypoints, "Keypoints described per run")
      ->check(numberIn(1, 100000))->capture_default_str();
  v->add_option("--repeats", bench->options.repeats, "Timed runs (median reported)")
      ->check(numberIn(1, 100000))->capture_default_str();
  v->add_option("--warmup", bench->options.warmup, "Untimed runs before each block of timed runs")
      ->check(numberIn(0, 100000))->capture_default_str();
  v->add_option("--runs-per-round", bench->options.runs_per_round,
                "Timed runs of one descriptor in a row; rounds over all descriptors repeat until --repeats")
      ->check(numberIn(1, 100000))->capture_default_str();
  v->add_flag("!--no-all-keypoints", bench->options.all_keypoints,
              "Skip the second timing on all detected keypoints (per-image work amortised)");
  CommandRegistry::addCommonOptions(v, bench->common, true, false);
}

}  // namespace hnav::cli
