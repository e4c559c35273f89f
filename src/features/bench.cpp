#include "hnav/features/bench.hpp"

#include <algorithm>
#include <ctime>
#include <random>
#include <set>
#include <stdexcept>

#include "hnav/core/error.hpp"
#include "hnav/features/matching.hpp"

namespace hnav::features {
namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// CPU time of this thread, milliseconds: robust against other processes on a shared machine.
double nowMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

// Restores OpenCV's thread count on scope exit.
class SingleThread {
 public:
  SingleThread() : previous_(cv::getNumThreads()) { cv::setNumThreads(1); }
  ~SingleThread() { cv::setNumThreads(previous_); }
  SingleThread(const SingleThread&) = delete;
  SingleThread& operator=(const SingleThread&) = delete;

 private:
  int previous_;
};

// The detected keypoints (class_id = detection index) that every descriptor describes, in detection order.
std::vector<cv::KeyPoint> describedByAll(const RgbdFrame& frame, const std::vector<const Descriptor*>& descriptors,
                                         const std::vector<cv::KeyPoint>& detected) {
  std::vector<bool> usable(detected.size(), true);
  for (const Descriptor* d : descriptors) {
    std::vector<cv::KeyPoint> k = detected;
    d->compute(frame, k);
    std::vector<bool> kept(detected.size(), false);
    for (const cv::KeyPoint& p : k) kept[static_cast<std::size_t>(p.class_id)] = true;
    for (std::size_t i = 0; i < usable.size(); ++i) usable[i] = usable[i] && kept[i];
  }
  std::vector<cv::KeyPoint> all;
  for (std::size_t i = 0; i < detected.size(); ++i) {
    if (usable[i]) all.push_back(detected[i]);
  }
  return all;
}

// Matching cost, milliseconds: 500 × 500 random binary rows, both directions, median of 5.
double matchingMs() {
  std::mt19937_64 rng(1);
  cv::Mat a(500, 32, CV_8U), b(500, 32, CV_8U);
  for (int i = 0; i < a.rows * 32; ++i) a.data[i] = static_cast<std::uint8_t>(rng()), b.data[i] = static_cast<std::uint8_t>(rng());
  std::vector<double> match_ms;
  for (int r = 0; r < 5; ++r) {
    const double start = nowMs();
    const auto m = matchDescriptors(a, b);
    match_ms.push_back(nowMs() - start + 0.0 * static_cast<double>(m.size()));
  }
  return median(match_ms);
}

}  // namespace

bool DescriptorBenchOptions::isValid(std::string* why) const {
  auto fail = [&](const std::string& text) {
    if (why != nullptr) *why = text;
    return false;
  };
  if (keypoints < 1 || keypoints > 10000) return fail("keypoints must be 1..10000");
  if (repeats < 1 || repeats > 100000) return fail("repeats must be 1..100000");
  if (warmup < 0 || warmup > 1000) return fail("warmup must be 0..1000");
  if (runs_per_round < 1 || runs_per_round > 100000) return fail("runs_per_round must be 1..100000");
  std::string inner;
  if (!detector.isValid(&inner)) return fail("detector: " + inner);
  return true;
}

nlohmann::json DescriptorBenchSummary::toJson() const {
  nlohmann::json list = nlohmann::json::array();
  double orb = 0.0, orb_all = 0.0;
  for (const DescriptorTiming& t : timings) {
    if (t.name == "orb") orb = t.median_ms_per_100, orb_all = t.median_ms_per_100_all;
  }
  for (const DescriptorTiming& t : timings) {
    nlohmann::json entry = {{"name", t.name},
                            {"keypoints", t.keypoints},
                            {"median_ms_per_100", t.median_ms_per_100},
                            {"min_ms_per_100", t.min_ms_per_100},
                            {"keypoints_all", t.keypoints_all},
                            {"median_ms_per_100_all", t.median_ms_per_100_all},
                            {"runs_ms", t.runs_ms}};
    if (orb > 0) entry["ratio_to_orb"] = t.median_ms_per_100 / orb;
    if (orb_all > 0 && t.median_ms_per_100_all > 0) entry["ratio_to_orb_all"] = t.median_ms_per_100_all / orb_all;
    list.push_back(entry);
  }
  return {{"descriptors", list}, {"ours_breakdown_ms_per_descriptor", ours_breakdown_ms},
          {"ours_breakdown_all_ms_per_descriptor", ours_breakdown_all_ms},
          {"hamming_kernel", hamming_kernel}, {"match_500x500_ms", match_500_ms}, {"threads", 1}};
}

DescriptorBenchSummary benchmarkDescriptors(const RgbdFrame& frame, const std::vector<const Descriptor*>& descriptors,
                                            const DescriptorBenchOptions& options) {
  std::string why;
  requireValid(options, "DescriptorBenchOptions");
  const SingleThread single;
  DescriptorBenchOptions o = options;
  o.detector.features = std::max(o.detector.features, o.keypoints * 5);
  const std::vector<cv::KeyPoint> all = describedByAll(frame, descriptors, detectKeypoints(frame, o.detector));
  const std::vector<cv::KeyPoint> chosen(all.begin(), all.begin() + std::min<std::ptrdiff_t>(o.keypoints, static_cast<std::ptrdiff_t>(all.size())));
  if (static_cast<int>(chosen.size()) < o.keypoints) {
    throw InputError(frame.name, "only " + std::to_string(chosen.size()) + " keypoints can be described by every "
                                 "descriptor; " + std::to_string(o.keypoints) + " are needed");
  }
  DescriptorBenchSummary summary;
  summary.hamming_kernel = hammingKernel();
  // Timed runs of one descriptor on one keypoint set, with our step times per descriptor.
  struct Series {
    std::vector<double> runs, lab, integral, orientation, tests;
    nlohmann::json flags = nlohmann::json::object();
  };
  const bool with_all = o.all_keypoints && all.size() > chosen.size();
  std::vector<Series> series(descriptors.size()), series_all(descriptors.size());
  auto timeOnce = [&](const Descriptor* d, const std::vector<cv::KeyPoint>& keys, Series* out) {
    const auto* ours = dynamic_cast<const RgbdDescriptor*>(d);
    std::vector<cv::KeyPoint> k = keys;
    RgbdDescriptorTimings steps;
    const double start = nowMs();
    const cv::Mat rows = ours != nullptr ? ours->computeTimed(frame, k, &steps) : d->compute(frame, k);
    const double ms = nowMs() - start;
    if (rows.rows != static_cast<int>(keys.size())) throw std::logic_error("benchmark: descriptor dropped a chosen keypoint");
    if (out == nullptr) return;
    out->runs.push_back(ms);
    if (ours == nullptr) return;
    const double n = static_cast<double>(rows.rows);
    out->lab.push_back(1000.0 * steps.lab_s / n);
    out->integral.push_back(1000.0 * steps.integral_s / n);
    out->orientation.push_back(1000.0 * steps.orientation_s / n);
    out->tests.push_back(1000.0 * steps.tests_s / n);
    out->flags = {{"tiled", steps.tiled_calls > 0}, {"marked_tile_fraction", steps.marked_tile_fraction}};
  };
  // Rounds: each times every descriptor for a block of runs_per_round runs after `warmup` untimed ones, so the
  // caches are warm for each block and a shared machine's load changes hit all descriptors alike.
  for (int done = 0; done < o.repeats; done += o.runs_per_round) {
    const int block = std::min(o.runs_per_round, o.repeats - done);
    for (std::size_t i = 0; i < descriptors.size(); ++i) {
      for (int r = 0; r < o.warmup + block; ++r) timeOnce(descriptors[i], chosen, r < o.warmup ? nullptr : &series[i]);
      if (!with_all) continue;
      for (int r = 0; r < o.warmup + block; ++r) timeOnce(descriptors[i], all, r < o.warmup ? nullptr : &series_all[i]);
    }
  }
  auto breakdown = [](const Series& x) {
    nlohmann::json j = x.flags;
    j["lab"] = median(x.lab), j["integral"] = median(x.integral);
    j["orientation"] = median(x.orientation), j["tests"] = median(x.tests);
    j["total"] = median(x.lab) + median(x.integral) + median(x.orientation) + median(x.tests);
    return j;
  };
  for (std::size_t i = 0; i < descriptors.size(); ++i) {
    DescriptorTiming t;
    t.name = descriptors[i]->name();
    t.keypoints = o.keypoints;
    t.runs_ms = series[i].runs;
    const double scale = 100.0 / static_cast<double>(chosen.size());
    t.median_ms_per_100 = median(t.runs_ms) * scale;
    t.min_ms_per_100 = *std::min_element(t.runs_ms.begin(), t.runs_ms.end()) * scale;
    if (with_all) {
      t.keypoints_all = static_cast<int>(all.size());
      t.median_ms_per_100_all = median(series_all[i].runs) * 100.0 / static_cast<double>(all.size());
    }
    if (dynamic_cast<const RgbdDescriptor*>(descriptors[i]) != nullptr) {
      summary.ours_breakdown_ms = breakdown(series[i]);
      if (with_all) summary.ours_breakdown_all_ms = breakdown(series_all[i]);
    }
    summary.timings.push_back(std::move(t));
  }
  summary.match_500_ms = matchingMs();
  return summary;
}

}  // namespace hnav::features
