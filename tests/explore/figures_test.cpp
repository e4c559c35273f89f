// The exploration benchmark's figures (Figs. 3.6–3.8) and the noise sweep behind Fig. 3.7.

#include <gtest/gtest.h>

#include <fstream>

#include "hnav/core/error.hpp"
#include "hnav/core/io.hpp"
#include "hnav/explore/figures.hpp"
#include "test_support.hpp"

namespace hnav::explore {
namespace {

// A run of one strategy whose progress samples are (10 k, 3 k²) for k = 0 … n − 1.
SimulationSummary fakeRun(const std::string& strategy, int n) {
  SimulationSummary s;
  s.strategy = strategy;
  for (int k = 0; k < n; ++k) s.progress.push_back({10.0 * k, 3.0 * k * k});
  s.travelled_m = 10.0 * (n - 1);
  return s;
}

BenchmarkSummary fakeSummary() {
  BenchmarkSummary s;
  BenchmarkRun run;
  run.greedy = fakeRun("greedy", 6);
  run.tsp = fakeRun("tsp", 4);
  s.runs.push_back(run);
  s.tsp_relative_mean = 72.5;
  s.tsp_relative_ci95 = 4.0;
  return s;
}

TEST(ExploreFigures, ProgressCurveIsTheRunsSamplesLabelledByStrategy) {
  const ProgressCurve tsp = progressCurve(fakeRun("tsp", 4));
  EXPECT_EQ(tsp.label, "TSP-guided");
  EXPECT_EQ(tsp.travelled_m, (std::vector<double>{0.0, 10.0, 20.0, 30.0}));
  EXPECT_EQ(tsp.explored_m2, (std::vector<double>{0.0, 3.0, 12.0, 27.0}));
  EXPECT_EQ(progressCurve(fakeRun("greedy", 2)).label, "greedy");
  // The figures hold data (the plots fit their axes to it: Fig. 3.8 spans the longer run's 50 m).
  const BenchmarkSummary s = fakeSummary();
  const Plot progress = progressFigure(s.runs.front());
  ASSERT_TRUE(progress.hasData());
  EXPECT_LE(progress.xRange().lo, 0.0);
  EXPECT_GE(progress.xRange().hi, 50.0);
  EXPECT_GE(progress.yRange().hi, 75.0);
  const Plot bars = travelledDistanceFigure(s);
  EXPECT_TRUE(bars.hasData());
  EXPECT_DOUBLE_EQ(bars.yRange().hi, 130.0);
}

TEST(ExploreFigures, WritesFigures36And38AndWithNoise37) {
  testing::TempDir dir;
  const BenchmarkSummary s = fakeSummary();
  const auto files = writeBenchmarkFigures(s, {}, dir.path());
  ASSERT_EQ(files.size(), 4u);
  EXPECT_EQ(files[0], dir / "fig3_6.svg");
  EXPECT_EQ(files[3], dir / "fig3_8.png");
  for (const auto& f : files) {
    const std::string bytes = readFile(f);
    if (f.extension() == ".png") {
      EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << f;
    } else {
      EXPECT_NE(bytes.find("<svg"), std::string::npos) << f;
      EXPECT_NE(bytes.find("TSP-guided"), std::string::npos) << f;  // the series' names are in <desc>
    }
  }
  EXPECT_NE(readFile(dir / "fig3_6.svg").find("greedy = 100 %"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir / "fig3_7.svg"));
  std::vector<NoiseRun> noise(3);
  for (int k = 0; k < 3; ++k) {
    noise[k].sigma_m = 0.5 * k;
    noise[k].summary.tsp_relative_mean = 70.0 + 5.0 * k;
    noise[k].summary.tsp_relative_ci95 = 3.0;
  }
  const auto with_noise = writeBenchmarkFigures(s, noise, dir.path());
  ASSERT_EQ(with_noise.size(), 6u);
  EXPECT_EQ(with_noise[4], dir / "fig3_7.svg");
  EXPECT_TRUE(std::filesystem::exists(dir / "fig3_7.png"));
  const Plot fig37 = noiseFigure(noise);
  EXPECT_LE(fig37.xRange().lo, 0.0);
  EXPECT_GE(fig37.xRange().hi, 1.0);
  EXPECT_GE(fig37.yRange().hi, 100.0);  // the greedy line at 100 % is drawn
  EXPECT_THROW(writeBenchmarkFigures(BenchmarkSummary{}, {}, dir.path()), InputError);
}

TEST(NoiseSweep, OneBenchmarkPerSigmaAndSigmaZeroIsTheBenchmark) {
  const ArtificialMap m = makeArtificialMap(1, 2, 0.1);
  BenchmarkOptions o;
  o.starts = 1;
  o.simulator.speed_mps = 1.0;
  o.simulator.laser.beams = 180;
  o.simulator.return_to_start = false;
  const std::vector<NoiseRun> sweep = runNoiseSweep(m.plan.map, m.graph, o, {0.0, 1.0});
  ASSERT_EQ(sweep.size(), 2u);
  EXPECT_EQ(sweep[0].sigma_m, 0.0);
  EXPECT_EQ(sweep[1].sigma_m, 1.0);
  const BenchmarkSummary plain = runBenchmark(m.plan.map, m.graph, o);
  ASSERT_EQ(sweep[0].summary.runs.size(), 1u);
  EXPECT_EQ(sweep[0].summary.runs[0].tsp.travelled_m, plain.runs[0].tsp.travelled_m);
  EXPECT_EQ(sweep[0].summary.mean_greedy_m, plain.mean_greedy_m);
  // The greedy strategy never reads the graph: noise on it leaves the greedy runs unchanged.
  EXPECT_EQ(sweep[1].summary.runs[0].greedy.travelled_m, plain.runs[0].greedy.travelled_m);
  const nlohmann::json j = sweep[1].toJson();
  EXPECT_EQ(j["sigma_m"], 1.0);
  EXPECT_EQ(j["tsp_relative_percent"], sweep[1].summary.tsp_relative_mean);
  EXPECT_EQ(j["runs"].size(), 1u);
}

}  // namespace
}  // namespace hnav::explore
