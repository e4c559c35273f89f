#pragma once
/// @file
/// Progress reporting and timing for long computations. Library code takes a `Progress*` (nullptr = silent) and
/// reports a fraction in [0, 1] with a short stage name; the CLI decides how to show it (hnav/viz/progress_bar.hpp
/// draws a terminal bar).

#include <chrono>
#include <cstdio>
#include <string>
#include <string_view>

namespace hnav {

/// Receives progress of a long computation. Implementations must be cheap to call often.
class Progress {
 public:
  virtual ~Progress() = default;
  /// Reports that `fraction` (clamped to [0, 1]) of the work is done, in the named stage.
  virtual void update(double fraction, std::string_view stage) = 0;
  /// Marks the end of the computation (a bar prints its final state and a newline).
  virtual void finish() {}
};

/// Ignores all reports.
class SilentProgress final : public Progress {
 public:
  void update(double, std::string_view) override {}
};

/// Reports a sub-range [begin, end] of a parent's progress, so nested computations compose.
class ScopedProgress final : public Progress {
 public:
  ScopedProgress(Progress* parent, double begin, double end) : parent_(parent), begin_(begin), end_(end) {}
  void update(double fraction, std::string_view stage) override;

 private:
  Progress* parent_;
  double begin_;
  double end_;
};

/// Wall-clock and process CPU time since construction (or the last restart()), in seconds.
class Stopwatch {
 public:
  Stopwatch() { restart(); }
  void restart();
  double wallSeconds() const;
  /// CPU time of the whole process (all threads) — what benchmarks compare on shared machines.
  double cpuSeconds() const;

 private:
  std::chrono::steady_clock::time_point wall_start_;
  double cpu_start_ = 0.0;
};

/// Process CPU time in seconds (CLOCK_PROCESS_CPUTIME_ID).
double processCpuSeconds();

/// True when `stream` is an interactive terminal.
bool isTerminal(std::FILE* stream);

}  // namespace hnav
