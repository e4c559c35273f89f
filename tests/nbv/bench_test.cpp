// Table 6.2's harness: every registered kernel gets a row, timings are sane, the GL results pass their checks.

#include <gtest/gtest.h>

#include "gl_fixture.hpp"
#include "hnav/core/error.hpp"
#include "hnav/nbv/bench.hpp"
#include "hnav/nbv/shortest_paths.hpp"
#include "options_check.hpp"

namespace hnav::nbv {
namespace {

class BenchGl : public testing::GlSuite {};

TEST_F(BenchGl, EveryKernelGetsARowWithItsCheck) {
  BenchOptions options;
  options.sizes = {24};
  options.repetitions = 2;
  options.warmup = 0;
  const BenchReport report = runBench(options, context());
  const std::vector<BenchKernel> kernels = benchKernels();
  ASSERT_EQ(report.rows.size(), kernels.size());
  for (std::size_t i = 0; i < kernels.size(); ++i) {
    const BenchRow& row = report.rows[i];
    EXPECT_EQ(row.kernel, kernels[i].name);
    EXPECT_EQ(row.size, 24);
    EXPECT_EQ(row.cpu.runs, 2);
    EXPECT_GE(row.cpu.mean_ms, 0.0);
    if (!row.gl.unavailable.empty()) continue;  // a missing driver feature is named, not a failure
    EXPECT_EQ(row.gl.runs, 2);
    EXPECT_GT(row.gl.mean_ms, 0.0);
    ASSERT_TRUE(row.check.is_object()) << row.kernel;
    if (row.check.contains("max_relative_error")) {
      EXPECT_LE(row.check["max_relative_error"].get<double>(), kShortestPathRelativeTolerance) << row.kernel;
      EXPECT_TRUE(row.check["converged"].get<bool>());
    } else if (row.check.contains("gl_texels")) {  // Alg. 6.4: the stated bound, 1 % + 5 texels
      const double gl = row.check["gl_texels"].get<double>(), cpu = row.check["cpu_texels"].get<double>();
      EXPECT_LE(std::abs(gl - cpu), 0.01 * cpu + 5.0) << row.kernel;
    } else if (row.check.contains("label_differences")) {  // Alg. 6.5: ≤ 0.5 % of the pixels
      EXPECT_LE(row.check["label_differences"].get<double>(), 0.005 * row.check["pixels"].get<double>());
    } else if (row.check.contains("gain_differences")) {  // Alg. 6.6: the CPU's integer gains everywhere
      EXPECT_EQ(row.check["gain_differences"].get<int>(), 0);
      EXPECT_GT(row.check["gaining_cells"].get<int>(), 0) << "the check compares gains that are not all zero";
    } else {
      EXPECT_LE(row.check["wrong_fraction"].get<double>(), 0.05) << row.kernel;
    }
  }
  EXPECT_EQ(report.rows[0].gl.unavailable, "");  // Alg. 6.1 needs nothing beyond GLES 3.2
  const std::string markdown = report.toMarkdown();
  EXPECT_NE(markdown.find("| Algorithm 6.1: cost map | 24² |"), std::string::npos) << markdown;
  EXPECT_EQ(report.toJson()["rows"].size(), kernels.size());
}

TEST_F(BenchGl, OnlyFiltersRows) {
  BenchOptions options;
  options.sizes = {16};
  options.repetitions = 2;
  options.only = {"6.1"};
  const BenchReport report = runBench(options, context());
  ASSERT_EQ(report.rows.size(), 1u);
  EXPECT_EQ(report.rows[0].kernel, "Algorithm 6.1: cost map");
}

TEST(BenchOptions, RejectsBadValues) {
  hnav::testing::expectRejected<BenchOptions>([](auto& o) { o.sizes = {4}; }, "size");
  hnav::testing::expectRejected<BenchOptions>([](auto& o) { o.sizes.clear(); }, "sizes");
  hnav::testing::expectRejected<BenchOptions>([](auto& o) { o.repetitions = 1; }, "repetitions");
  hnav::testing::expectRejected<BenchOptions>([](auto& o) { o.warmup = -1; }, "warmup");
}

TEST(BenchTiming, TextShowsMeanSdOrWhy) {
  BenchTiming t;
  t.mean_ms = 12.345;
  t.sd_ms = 0.5;
  t.cpu_ms = 250.04;
  t.runs = 3;
  EXPECT_EQ(t.text(), "12.35 ± 0.50 ms (CPU 250.0 ms)");
  t.unavailable = "image access in geometry shaders";
  EXPECT_EQ(t.text(), "N/A (image access in geometry shaders)");
}

}  // namespace
}  // namespace hnav::nbv
