#pragma once
/// @file
/// A terminal progress bar: the Progress implementation the CLI shows on an interactive stderr.

#include <chrono>
#include <cstdio>
#include <string>
#include <string_view>

#include "hnav/core/progress.hpp"

namespace hnav {

/// A one-line progress bar with elapsed time, redrawn in place at most 10 times a second.
class TerminalProgressBar final : public Progress {
 public:
  explicit TerminalProgressBar(std::FILE* stream = stderr, int width = 30);
  ~TerminalProgressBar() override;
  void update(double fraction, std::string_view stage) override;
  void finish() override;

 private:
  void draw();
  std::FILE* stream_;
  int width_;
  double fraction_ = 0.0;
  std::string stage_;
  bool dirty_ = false;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
};

}  // namespace hnav
