// `hnav nbv bench`, `hnav nbv cost-map` and `hnav nbv plan`: markdown and JSON of Table 6.2, the cupboard's cost
// map, a short plan with its files, clean errors for bad flags, bad scenes and a missing GL.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "test_support.hpp"

namespace hnav {
namespace {

using hnav::testing::CliResult;
using hnav::testing::runCli;
using hnav::testing::slurp;
using hnav::testing::TempDir;

TEST(NbvCli, BenchWritesMarkdownAndJson) {
  TempDir dir;
  const CliResult r = runCli("nbv bench --sizes 16 --repetitions 2 --warmup 0 --only 6.1 --out '" +
                                 (dir / "out").string() + "' --json",
                             dir.path());
  if (r.exit_code == 1 && r.err.find("hnav: error: gl:") == 0) GTEST_SKIP() << "skipped: " << r.err;
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto report = nlohmann::json::parse(r.out);
  ASSERT_EQ(report["rows"].size(), 1u);
  EXPECT_EQ(report["rows"][0]["kernel"], "Algorithm 6.1: cost map");
  EXPECT_EQ(report["rows"][0]["gl"]["runs"], 2);
  EXPECT_EQ(nlohmann::json::parse(slurp(dir / "out" / "bench.json")), report);
  EXPECT_NE(slurp(dir / "out" / "bench.md").find("| Algorithm 6.1: cost map | 16² |"), std::string::npos);
}

TEST(NbvCli, BadFlagsExitOneWithOneLine) {
  TempDir dir;
  for (const std::string flags : {"--sizes 4", "--sizes 16,nan", "--repetitions 1", "--warmup -2"}) {
    const CliResult r = runCli("nbv bench " + flags, dir.path());
    EXPECT_EQ(r.exit_code, 1) << flags << ": " << r.err;
    EXPECT_EQ(r.err.rfind("hnav: error: ", 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  const CliResult usage = runCli("nbv bench --sizes many", dir.path());
  EXPECT_EQ(usage.exit_code, 2) << usage.err;
}

TEST(NbvCli, CostMapOfTheCupboardOnGlAndCpu) {
  HNAV_REQUIRE_DATA(path, "scenes/cupboard.dae");
  TempDir dir;
  const std::string base = "nbv cost-map '" + path.string() + "' --cells 64 --articulate door=1 --json --out ";
  const CliResult cpu = runCli(base + "'" + (dir / "cpu").string() + "' --cpu", dir.path());
  ASSERT_EQ(cpu.exit_code, 0) << cpu.err;
  const auto exact = nlohmann::json::parse(cpu.out);
  EXPECT_EQ(exact["implementation"], "cpu");
  EXPECT_EQ(exact["width"], 64);
  EXPECT_GT(exact["obstacle_cells"].get<int>(), 20);  // the cupboard
  EXPECT_LT(exact["obstacle_cells"].get<int>(), 64 * 64 / 4);
  for (const char* file : {"obstacles.png", "distance.png", "cost.png", "cost_map.json"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / "cpu" / file)) << file;
  }
  const CliResult gl = runCli(base + "'" + (dir / "gl").string() + "'", dir.path());
  if (gl.exit_code == 1 && gl.err.find("hnav: error: gl:") == 0) GTEST_SKIP() << "skipped: " << gl.err;
  ASSERT_EQ(gl.exit_code, 0) << gl.err;
  const auto jfa = nlohmann::json::parse(gl.out);
  EXPECT_EQ(jfa["implementation"], "gl");
  EXPECT_EQ(jfa["obstacle_cells"], exact["obstacle_cells"]);
  EXPECT_LE(jfa["jfa_error"]["wrong_fraction"].get<double>(), 0.005);
}

TEST(NbvCli, CostMapBadInputExitsOneWithOneLine) {
  HNAV_REQUIRE_DATA(path, "scenes/cupboard.dae");
  TempDir dir;
  const std::string out = " --cpu --out '" + (dir / "out").string() + "'";
  for (const std::string& args : {"'" + (dir / "missing.dae").string() + "'" + out,
                                 "'" + path.string() + "' --articulate nodoor=1" + out,
                                 "'" + path.string() + "' --max-height -1" + out,
                                 "'" + path.string() + "' --cells nan" + out,
                                 "'" + path.string() + "' --decay -1" + out}) {
    const CliResult r = runCli("nbv cost-map " + args, dir.path());
    EXPECT_EQ(r.exit_code, 1) << args << ": " << r.err;
    EXPECT_EQ(r.err.rfind("hnav: error: ", 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

// Without an EGL vendor library (glvnd finds none) there is no GL: one line naming it, exit 1, no crash.
TEST(NbvCli, NoGlExitsOne) {
  TempDir dir;
  ::setenv("__EGL_VENDOR_LIBRARY_FILENAMES", (dir / "none.json").c_str(), 1);
  const CliResult r = runCli("nbv bench --sizes 16 --repetitions 2", dir.path());
  ::unsetenv("__EGL_VENDOR_LIBRARY_FILENAMES");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(r.err.rfind("hnav: error: gl: ", 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

// Small sizes so that a few steps take about a second on the CPU references.
const char* const kSmallPlan =
    " --cells 48 --texel-size 0.04 --camera-width 96 --orientations 6 --checked-cells 2 --panorama-width 128"
    " --face-size 64 --observable-stride 4";

TEST(NbvCli, PlanOfTheCupboardWritesJsonPicturesAndUtilityMaps) {
  HNAV_REQUIRE_DATA(path, "scenes/cupboard.dae");
  TempDir dir;
  const CliResult r = runCli("nbv plan '" + path.string() + "'" + kSmallPlan + " --max-steps 3 --cpu --json --out '" +
                                 (dir / "plan").string() + "'",
                             dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto plan = nlohmann::json::parse(r.out);
  EXPECT_EQ(plan, nlohmann::json::parse(slurp(dir / "plan" / "plan.json")));
  EXPECT_EQ(plan["implementation"], "cpu");
  ASSERT_GE(plan["steps"].size(), 1u);
  ASSERT_LE(plan["steps"].size(), 3u);
  double last = 0.0;
  for (const auto& step : plan["steps"]) {
    EXPECT_GT(step["gain_texels"].get<int>(), 0);
    EXPECT_GT(step["coverage_observable"].get<double>(), last);
    last = step["coverage_observable"].get<double>();
    EXPECT_EQ(step["position_m"].size(), 3u);
  }
  std::vector<double> seconds;
  for (const auto& step : plan["steps"]) seconds.push_back(step["seconds"].get<double>());
  std::sort(seconds.begin(), seconds.end());
  EXPECT_DOUBLE_EQ(plan["median_step_seconds"].get<double>(),
                   seconds.size() % 2 == 1 ? seconds[seconds.size() / 2]
                                           : 0.5 * (seconds[seconds.size() / 2 - 1] + seconds[seconds.size() / 2]));
  EXPECT_GT(plan["observable"]["observable_texels"].get<int>(), 0);
  EXPECT_LT(plan["observable"]["observable_texels"].get<int>(), plan["observable"]["texels"].get<int>());
  for (const char* file : {"step_01.png", "utility_01.png"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / "plan" / file)) << file;
  }
}

TEST(NbvCli, PlanBadInputExitsOneWithOneLine) {
  HNAV_REQUIRE_DATA(path, "scenes/cupboard.dae");
  TempDir dir;
  const std::string out = " --cpu --out '" + (dir / "out").string() + "'";
  for (const std::string& args : {"'" + (dir / "missing.dae").string() + "'" + out,
                                 "'" + path.string() + "' --camera-height 0.6:0.5" + out,
                                 "'" + path.string() + "' --camera-height high" + out,
                                 "'" + path.string() + "' --camera-height 0.5:nan" + out,
                                 "'" + path.string() + "' --gain-factor nan" + out,
                                 "'" + path.string() + "' --cost-distance -1" + out,
                                 "'" + path.string() + "' --gain-floor 1.5" + out,
                                 "'" + path.string() + "' --state-margin nan" + out,
                                 "'" + path.string() + "' --new-panoramas -1" + out,
                                 "'" + path.string() + "' --panorama-width 7" + out}) {
    const CliResult r = runCli("nbv plan " + args, dir.path());
    EXPECT_EQ(r.exit_code, 1) << args << ": " << r.err;
    EXPECT_EQ(r.err.rfind("hnav: error: ", 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

// Without GL the plan still runs, on the CPU references, and says so.
TEST(NbvCli, PlanWithoutGlFallsBackToTheCpu) {
  HNAV_REQUIRE_DATA(path, "scenes/cupboard.dae");
  TempDir dir;
  ::setenv("__EGL_VENDOR_LIBRARY_FILENAMES", (dir / "none.json").c_str(), 1);
  const CliResult r = runCli("nbv plan '" + path.string() + "'" + kSmallPlan + " --max-steps 1 --json --out '" +
                                 (dir / "plan").string() + "'",
                             dir.path());
  ::unsetenv("__EGL_VENDOR_LIBRARY_FILENAMES");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["implementation"], "cpu");
  EXPECT_EQ(r.err.rfind("hnav: note: no GL", 0), 0u) << r.err;
}

}  // namespace
}  // namespace hnav
