#include "hnav/core/progress.hpp"

#include <time.h>
#include <unistd.h>

#include <algorithm>

namespace hnav {

void ScopedProgress::update(double fraction, std::string_view stage) {
  if (parent_ == nullptr) return;
  parent_->update(begin_ + (end_ - begin_) * std::clamp(fraction, 0.0, 1.0), stage);
}

double processCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

void Stopwatch::restart() {
  wall_start_ = std::chrono::steady_clock::now();
  cpu_start_ = processCpuSeconds();
}

double Stopwatch::wallSeconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
}

double Stopwatch::cpuSeconds() const { return processCpuSeconds() - cpu_start_; }

bool isTerminal(std::FILE* stream) { return stream != nullptr && ::isatty(::fileno(stream)) == 1; }

}  // namespace hnav
