#pragma once
/// @file
/// Table 6.2 of the thesis: time per run of each GPU kernel, mean ± sd over repetitions, beside its CPU reference
/// at the same size. Kernels are rows of a registry (benchKernels()): a name and two factories that prepare the
/// GL and the CPU version on one input, so a new kernel is one more row.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hnav/core/grid.hpp"
#include "hnav/core/progress.hpp"
#include "hnav/gl/context.hpp"
#include "hnav/nbv/cost_map.hpp"
#include "hnav/nbv/obstacle_map.hpp"
#include "hnav/scene/scene.hpp"

namespace hnav::nbv {

/// What `hnav nbv bench` measures.
struct BenchOptions {
  std::vector<int> sizes{256};  ///< grid sizes n (n × n cells)
  int repetitions = 10;         ///< timed runs per kernel, implementation and size
  int warmup = 1;               ///< untimed runs before them
  std::uint64_t seed = 1;       ///< the generated kitchen the grids come from
  std::vector<std::string> only;  ///< run only kernels whose name contains one of these (empty: all)

  /// False (with the reason) for no sizes, a size outside [8, 4096], repetitions outside [2, 10000] or
  /// warm-up runs outside [0, 1000].
  bool isValid(std::string* why) const;
};

/// The input of every kernel at one size: a seeded kitchen, its obstacle map padded to n × n with obstacles,
/// the exact cost map (default CostMapOptions) and the robot's start (the enterable cell nearest the centre).
struct BenchInput {
  int size = 0;
  scene::Scene scene;
  FloorGrid floor;               ///< obstacles padded to size × size
  CostMap cost_map;              ///< costMapCpu of floor.obstacles
  Cell start;
  const gl::Context* context = nullptr;
};

/// A kernel ready to run: `run` is timed (GL versions finish the pipeline, glFinish, inside it); `check`, where
/// given, compares the last run's result with the CPU reference (JSON with the error measures).
struct PreparedKernel {
  std::function<void()> run;
  std::function<nlohmann::json()> check;
};

/// Prepares one implementation on an input (compiles, uploads: untimed). Throws gl::GlUnavailable naming a
/// missing driver feature; the row then shows "N/A" with that reason.
using KernelFactory = std::function<PreparedKernel(BenchInput&)>;

/// One row of Table 6.2.
struct BenchKernel {
  std::string name;  ///< e.g. "Algorithm 6.1: cost map"
  KernelFactory gl;
  KernelFactory cpu;
};

/// Every kernel of hnav::nbv, in the thesis's order.
std::vector<BenchKernel> benchKernels();

/// Timing of one implementation of one row.
struct BenchTiming {
  double mean_ms = 0.0;
  double sd_ms = 0.0;         ///< sample standard deviation
  double cpu_ms = 0.0;        ///< mean process CPU time per run (all threads: llvmpipe's too), for shared machines
  int runs = 0;
  std::string unavailable;    ///< why it could not run (empty when it ran)
  nlohmann::json toJson() const;
  /// "12.35 ± 0.40 ms (CPU 20.1 ms)" or "N/A (reason)".
  std::string text() const;
};

/// One measured row.
struct BenchRow {
  std::string kernel;
  int size = 0;
  BenchTiming gl, cpu;
  nlohmann::json check;  ///< the GL result against the CPU reference (null when not checked)
};

/// The whole table.
struct BenchReport {
  std::string renderer;  ///< GL_RENDERER of the context
  std::string platform;  ///< EGL platform
  int repetitions = 0;
  std::vector<BenchRow> rows;
  nlohmann::json toJson() const;
  std::string toMarkdown() const;
};

/// The input at size n (see BenchInput); `context` may be null.
BenchInput makeBenchInput(int size, std::uint64_t seed, const gl::Context* context);

/// Runs every kernel of `kernels` at every size on `context`. Throws InputError for invalid options.
BenchReport runBench(const BenchOptions& options, const gl::Context& context,
                     const std::vector<BenchKernel>& kernels = benchKernels(), Progress* progress = nullptr);

}  // namespace hnav::nbv
