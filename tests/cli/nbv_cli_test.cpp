// `hnav nbv bench`: markdown and JSON of Table 6.2, clean errors for bad flags and a missing GL.

#include <gtest/gtest.h>

#include <cstdlib>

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

}  // namespace
}  // namespace hnav
