// Table 6.2: the registry of kernels and the timing loop (mean ± sd per kernel, implementation and size).

#include "hnav/nbv/bench.hpp"

#include <cmath>
#include <sstream>

#include <GLES3/gl32.h>

#include "hnav/core/error.hpp"
#include "hnav/core/graph.hpp"
#include "hnav/nbv/shortest_paths.hpp"
#include "hnav/scene/generator.hpp"
#include "hnav/scene/pose.hpp"
#include "bench_views.hpp"

namespace hnav::nbv {
namespace {

PreparedKernel glCostMap(BenchInput& in) {
  auto mapper = std::make_shared<GlCostMapper>(*in.context);
  mapper->upload(in.floor.obstacles, in.floor.resolution);
  return {[mapper] {
            mapper->run(CostMapOptions{});
            glFinish();
          },
          [mapper, &in] {
            const CostMap map = mapper->download();
            return compareDistances(map.distance, in.cost_map.distance, in.floor.resolution).toJson();
          }};
}

PreparedKernel cpuCostMap(BenchInput& in) {
  return {[&in] { (void)costMapCpu(in.floor.obstacles, in.floor.resolution); }, {}};
}

ShortestPathOptions pathOptions(const BenchInput& in) {
  ShortestPathOptions options;
  options.start = in.start;
  options.resolution = in.floor.resolution;
  return options;
}

// Alg. 6.2 or 6.3 on the exact cost map; the check compares with core's Dijkstra.
PreparedKernel glBellmanFord(BenchInput& in, bool transform_feedback) {
  auto paths = std::make_shared<GlShortestPaths>(*in.context);
  if (transform_feedback && !paths->transformFeedbackSupport().empty()) {
    throw gl::GlUnavailable("the GL driver lacks " + paths->transformFeedbackSupport());
  }
  paths->upload(in.cost_map.cost);
  auto last = std::make_shared<DistanceField>();
  const ShortestPathOptions options = pathOptions(in);
  return {[paths, last, options, transform_feedback] {
            *last = transform_feedback ? paths->runTransformFeedback(options) : paths->runPingPong(options);
            glFinish();
          },
          [paths, last, options, &in] {
            paths->download(*last);
            const Grid2D<double> reference = shortestPathsCpu(in.cost_map.cost, options);
            nlohmann::json check = last->toJson();
            check["max_relative_error"] = relativeDistanceError(last->distance, reference, options.resolution);
            return check;
          }};
}

PreparedKernel cpuDijkstra(BenchInput& in) {
  auto graph = std::make_shared<Graph>(costGridGraph(in.cost_map.cost, in.floor.resolution));
  const int source = static_cast<int>(in.cost_map.cost.index(in.start));
  return {[graph, source] { (void)dijkstra(*graph, source); }, {}};
}

BenchTiming timeKernel(const KernelFactory& factory, BenchInput& input, const BenchOptions& options,
                       PreparedKernel* prepared) {
  BenchTiming timing;
  try {
    *prepared = factory(input);
  } catch (const gl::GlUnavailable& e) {
    timing.unavailable = e.what();
    return timing;
  }
  for (int i = 0; i < options.warmup; ++i) prepared->run();
  std::vector<double> ms;
  double cpu_seconds = 0.0;
  for (int i = 0; i < options.repetitions; ++i) {
    Stopwatch watch;
    prepared->run();
    ms.push_back(1e3 * watch.wallSeconds());
    cpu_seconds += watch.cpuSeconds();
  }
  double sum = 0.0;
  for (double t : ms) sum += t;
  timing.runs = static_cast<int>(ms.size());
  timing.mean_ms = sum / timing.runs;
  timing.cpu_ms = 1e3 * cpu_seconds / timing.runs;
  double sq = 0.0;
  for (double t : ms) sq += (t - timing.mean_ms) * (t - timing.mean_ms);
  timing.sd_ms = timing.runs > 1 ? std::sqrt(sq / (timing.runs - 1)) : 0.0;
  return timing;
}

bool selected(const BenchOptions& options, const std::string& name) {
  if (options.only.empty()) return true;
  for (const std::string& part : options.only) {
    if (name.find(part) != std::string::npos) return true;
  }
  return false;
}

}  // namespace

std::vector<BenchKernel> benchKernels() {
  return {
      {"Algorithm 6.1: cost map", glCostMap, cpuCostMap},
      {"Algorithm 6.2: Bellman-Ford", [](BenchInput& in) { return glBellmanFord(in, false); }, cpuDijkstra},
      {"Algorithm 6.3: Bellman-Ford XFB", [](BenchInput& in) { return glBellmanFord(in, true); }, cpuDijkstra},
      {"Algorithm 6.4: information gain", detail::glInformationGainKernel, detail::cpuInformationGainKernel},
      {"Algorithm 6.5: panorama", detail::glPanoramaKernel, detail::cpuPanoramaKernel},
      {"Algorithm 6.6: utility map", detail::glUtilityMapKernel, detail::cpuUtilityMapKernel},
  };
}

bool BenchOptions::isValid(std::string* why) const {
  if (sizes.empty()) {
    if (why) *why = "sizes must name at least one grid size";
    return false;
  }
  for (int size : sizes) {
    if (!checkRange(size, 8, 4096, "size", why)) return false;
  }
  return checkRange(repetitions, 2, 10000, "repetitions", why) && checkRange(warmup, 0, 1000, "warmup", why);
}

nlohmann::json BenchTiming::toJson() const {
  if (!unavailable.empty()) return {{"unavailable", unavailable}};
  return {{"mean_ms", mean_ms}, {"sd_ms", sd_ms}, {"cpu_ms", cpu_ms}, {"runs", runs}};
}

std::string BenchTiming::text() const {
  if (!unavailable.empty()) return "N/A (" + unavailable + ")";
  std::ostringstream out;
  out.setf(std::ios::fixed);
  const int digits = mean_ms < 1.0 ? 3 : mean_ms < 100.0 ? 2 : 1;
  out.precision(digits);
  out << mean_ms << " ± " << sd_ms << " ms (CPU ";
  out.precision(cpu_ms < 1.0 ? 3 : cpu_ms < 100.0 ? 2 : 1);
  out << cpu_ms << " ms)";
  return out.str();
}

nlohmann::json BenchReport::toJson() const {
  nlohmann::json rows_json = nlohmann::json::array();
  for (const BenchRow& row : rows) {
    rows_json.push_back({{"kernel", row.kernel}, {"size", row.size}, {"gl", row.gl.toJson()},
                         {"cpu", row.cpu.toJson()}, {"check", row.check}});
  }
  return {{"renderer", renderer}, {"platform", platform}, {"repetitions", repetitions}, {"rows", rows_json}};
}

std::string BenchReport::toMarkdown() const {
  std::ostringstream out;
  out << "GL: " << renderer << " (" << platform << "), " << repetitions << " runs each\n\n";
  out << "| algorithm | size | GL | CPU reference | GL vs CPU |\n|---|---|---|---|---|\n";
  for (const BenchRow& row : rows) {
    out << "| " << row.kernel << " | " << row.size << "² | " << row.gl.text() << " | " << row.cpu.text() << " | ";
    if (row.check.is_object()) {
      std::ostringstream check;
      check.precision(3);
      bool first = true;
      for (const auto& [key, value] : row.check.items()) {
        check << (first ? "" : ", ") << key << " " << value.dump();
        first = false;
      }
      out << check.str();
    }
    out << " |\n";
  }
  return out.str();
}

BenchInput makeBenchInput(int size, std::uint64_t seed, const gl::Context* context) {
  BenchInput in;
  in.size = size;
  in.context = context;
  scene::GeneratorOptions generator;
  generator.seed = seed;
  generator.textures = false;
  in.scene = scene::generateScene(generator);
  ObstacleMapOptions map_options;
  map_options.cells = size;
  in.floor = obstacleMap(in.scene, scene::ArticulationState::uniform(in.scene), map_options);
  in.floor.obstacles = padGrid(in.floor.obstacles, size, size, 1);
  in.cost_map = costMapCpu(in.floor.obstacles, in.floor.resolution);
  double best = std::numeric_limits<double>::infinity();
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const double d = std::hypot(x - size / 2, y - size / 2);
      if (!std::isinf(in.cost_map.cost(x, y)) && d < best) {
        best = d;
        in.start = Cell{x, y};
      }
    }
  }
  if (std::isinf(best)) throw InputError("bench scene", "no enterable floor cell");
  return in;
}

BenchReport runBench(const BenchOptions& options, const gl::Context& context, const std::vector<BenchKernel>& kernels,
                     Progress* progress) {
  requireValid(options, "bench options");
  context.makeCurrent();
  const gl::Features features = context.features();
  BenchReport report;
  report.renderer = features.renderer;
  report.platform = features.platform;
  report.repetitions = options.repetitions;
  std::size_t done = 0, total = 0;
  for (const BenchKernel& kernel : kernels) total += selected(options, kernel.name) ? options.sizes.size() : 0;
  for (int size : options.sizes) {
    BenchInput input = makeBenchInput(size, options.seed, &context);
    for (const BenchKernel& kernel : kernels) {
      if (!selected(options, kernel.name)) continue;
      if (progress) progress->update(static_cast<double>(done) / std::max<std::size_t>(total, 1), kernel.name);
      BenchRow row;
      row.kernel = kernel.name;
      row.size = size;
      PreparedKernel gl_kernel, cpu_kernel;
      row.gl = timeKernel(kernel.gl, input, options, &gl_kernel);
      row.cpu = timeKernel(kernel.cpu, input, options, &cpu_kernel);
      if (row.gl.unavailable.empty() && gl_kernel.check) row.check = gl_kernel.check();
      report.rows.push_back(std::move(row));
      ++done;
    }
  }
  if (progress) progress->finish();
  return report;
}

}  // namespace hnav::nbv
