#pragma once
/// @file
/// The exploration benchmark's figures (ch. 3.4): Fig. 3.6, the TSP-guided travelled distance relative to the
/// greedy baseline (mean and 95 % CI); Fig. 3.7, the same against the noise on the graph's node positions;
/// Fig. 3.8, explored area against travelled distance for both strategies from one start.

#include <filesystem>
#include <string>
#include <vector>

#include "hnav/viz/plot.hpp"
#include "hnav/explore/benchmark.hpp"

namespace hnav::explore {

/// One strategy's exploration progress: explored area (m²) after each travelled distance (m).
struct ProgressCurve {
  std::string label;  ///< "TSP-guided" or "greedy"
  std::vector<double> travelled_m, explored_m2;
};

/// The progress samples of one run, labelled by its strategy.
ProgressCurve progressCurve(const SimulationSummary& run);

/// Fig. 3.6: bars of the greedy (100 %) and the TSP-guided mean travelled distance with its 95 % CI.
Plot travelledDistanceFigure(const BenchmarkSummary& summary);
/// Fig. 3.7: the TSP-guided relative distance (with 95 % CI) per noise sigma against the greedy 100 % line.
Plot noiseFigure(const std::vector<NoiseRun>& noise);
/// Fig. 3.8: explored area against travelled distance, greedy then TSP-guided, for one start.
Plot progressFigure(const BenchmarkRun& run);

/// Writes fig3_6 and fig3_8 (the first start) and, when `noise` is not empty, fig3_7 into `dir` as .svg and .png;
/// returns the files written. Throws InputError when `summary` has no runs.
std::vector<std::filesystem::path> writeBenchmarkFigures(const BenchmarkSummary& summary,
                                                         const std::vector<NoiseRun>& noise,
                                                         const std::filesystem::path& dir);

}  // namespace hnav::explore
