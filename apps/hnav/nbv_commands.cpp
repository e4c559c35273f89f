// `hnav nbv bench`: Table 6.2 of thesis ch. 6 — each GPU kernel's time beside its CPU reference.

#include <filesystem>
#include <iostream>

#include "command.hpp"
#include "hnav/core/error.hpp"
#include "hnav/core/io.hpp"
#include "hnav/nbv/bench.hpp"

namespace hnav::cli {
namespace {

struct BenchArgs {
  std::vector<int> sizes{256};
  int repetitions = 10;
  int warmup = 1;
  int device = -1;
  std::vector<std::string> only;
  CommonOptions common;
};

int runBench(const BenchArgs& a) {
  nbv::BenchOptions options;
  options.sizes = a.sizes;
  options.repetitions = a.repetitions;
  options.warmup = a.warmup;
  options.seed = a.common.seed;
  options.only = a.only;
  requireValid(options, "bench options");
  gl::ContextOptions context_options;
  context_options.device = a.device;
  const gl::Context context = gl::Context::create(context_options);
  const std::unique_ptr<Progress> progress = makeProgress(a.common);
  const nbv::BenchReport report = nbv::runBench(options, context, nbv::benchKernels(), progress.get());
  const std::string markdown = report.toMarkdown();
  if (!a.common.out.empty()) {
    std::filesystem::create_directories(a.common.out);
    writeJsonAtomic(std::filesystem::path(a.common.out) / "bench.json", report.toJson());
    writeFileAtomic(std::filesystem::path(a.common.out) / "bench.md", markdown);
  }
  if (a.common.json) {
    printJson(report.toJson());
  } else if (!a.common.quiet) {
    std::cout << markdown;
  }
  return 0;
}

}  // namespace

void registerNbvCommands(CLI::App& app, CommandRegistry& registry) {
  CLI::App* nbv = app.add_subcommand("nbv", std::string(systemSummary("nbv")));
  nbv->require_subcommand(1);
  auto bench = std::make_shared<BenchArgs>();
  CLI::App* b = registry.addVerb(
      *nbv, "bench", "Table 6.2: each GPU kernel (mean ± sd) beside its CPU reference, markdown + JSON",
      "hnav nbv bench --sizes 64,256 --repetitions 10 --out bench-nbv", [bench] {
        try {
          return runBench(*bench);
        } catch (const gl::GlUnavailable& e) {
          std::cerr << "hnav: error: gl: " << e.what() << "\n";
          return 1;
        }
      });
  b->add_option("--sizes", bench->sizes, "Grid sizes n (n x n cells), comma-separated (default 256)")
      ->delimiter(',')
      ->check(numberIn(8, 4096));
  b->add_option("--repetitions", bench->repetitions, "Timed runs per kernel and size (default 10)")
      ->check(numberIn(2, 10000));
  b->add_option("--warmup", bench->warmup, "Untimed runs before them (default 1)")->check(numberIn(0, 1000));
  b->add_option("--only", bench->only, "Run only kernels whose name contains this text (repeatable)");
  b->add_option("--device", bench->device, "EGL device index (-1: first that works)")->check(numberIn(-1, 1024));
  CommandRegistry::addCommonOptions(b, bench->common, true, true);
}

}  // namespace hnav::cli
