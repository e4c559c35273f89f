// Start-up of the command line (issue 20): wall time of whole processes, spawned and waited for.
// `hnav tsp solve` on a 14-city file (written by the benchmark) runs in the front-end, which links core, tsp and viz only; the baseline is a
// process that maps every module's libraries (hnav-demo, as the single hnav executable did before the split).
// Run: build/release/bin/bench_tsp --benchmark_filter=Startup (real time; results in docs/benchmarks.md).

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

extern char** environ;

namespace {

const std::filesystem::path kBin = HNAV_BENCH_BIN_DIR;

/// Runs `program args…` with stdout and stderr on /dev/null and adds the child's user + system CPU seconds to
/// `cpu_s`; false when it cannot start or exits non-zero.
bool runQuietly(const std::filesystem::path& program, std::vector<std::string> args, double& cpu_s) {
  args.insert(args.begin(), "hnav");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) return false;
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  cpu_s += static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
           1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

void runProcess(benchmark::State& state, const std::filesystem::path& program, const std::vector<std::string>& args) {
  if (!std::filesystem::exists(program)) {
    state.SkipWithError(("not built: " + program.string()).c_str());
    return;
  }
  double cpu_s = 0.0;
  for (auto _ : state) {
    if (!runQuietly(program, args, cpu_s)) {
      state.SkipWithError(("failed: " + program.string()).c_str());
      return;
    }
  }
  // The child's own CPU time per run, which other load on the machine does not inflate as it does wall time.
  state.counters["child_cpu_ms"] = 1e3 * cpu_s / static_cast<double>(state.iterations());
}

/// A 14-city EUC_2D instance (cities on a seeded pseudo-random layout) written once to the temp directory.
std::filesystem::path fourteenCities() {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "hnav_startup_bench14.tsp";
  std::ofstream out(path);
  out << "NAME: startup14\nTYPE: TSP\nDIMENSION: 14\nEDGE_WEIGHT_TYPE: EUC_2D\nNODE_COORD_SECTION\n";
  std::uint32_t state = 14;
  for (int i = 1; i <= 14; ++i) {
    state = state * 1664525u + 1013904223u;
    const int x = static_cast<int>(state >> 22);
    state = state * 1664525u + 1013904223u;
    out << i << " " << x << " " << static_cast<int>(state >> 22) << "\n";
  }
  out << "EOF\n";
  return path;
}

void BM_StartupTspSolve14Cities(benchmark::State& state) {
  static const std::filesystem::path instance = fourteenCities();
  runProcess(state, kBin / "hnav", {"tsp", "solve", instance.string(), "--quiet"});
}
BENCHMARK(BM_StartupTspSolve14Cities)->UseRealTime()->Unit(benchmark::kMillisecond);

void BM_StartupFrontEndVersion(benchmark::State& state) { runProcess(state, kBin / "hnav", {"--version"}); }
BENCHMARK(BM_StartupFrontEndVersion)->UseRealTime()->Unit(benchmark::kMillisecond);

void BM_StartupExploreHelp(benchmark::State& state) { runProcess(state, kBin / "hnav", {"explore", "--help"}); }
BENCHMARK(BM_StartupExploreHelp)->UseRealTime()->Unit(benchmark::kMillisecond);

void BM_StartupEveryModuleVersion(benchmark::State& state) {
  runProcess(state, kBin / "hnav-demo", {"--version"});
}
BENCHMARK(BM_StartupEveryModuleVersion)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace
