#include "hnav/viz/progress_bar.hpp"

#include <algorithm>
#include <cmath>

namespace hnav {

TerminalProgressBar::TerminalProgressBar(std::FILE* stream, int width)
    : stream_(stream), width_(std::max(5, width)), start_(std::chrono::steady_clock::now()), last_draw_() {}

TerminalProgressBar::~TerminalProgressBar() {
  if (!finished_ && dirty_) finish();
}

void TerminalProgressBar::update(double fraction, std::string_view stage) {
  if (!std::isfinite(fraction)) fraction = 0.0;
  fraction_ = std::clamp(fraction, 0.0, 1.0);
  const bool new_stage = stage != stage_;
  if (new_stage) stage_.assign(stage);
  dirty_ = true;
  const auto now = std::chrono::steady_clock::now();
  if (new_stage || now - last_draw_ >= std::chrono::milliseconds(100)) {
    last_draw_ = now;
    draw();
  }
}

void TerminalProgressBar::finish() {
  if (finished_) return;
  draw();
  std::fputc('\n', stream_);
  std::fflush(stream_);
  finished_ = true;
}

void TerminalProgressBar::draw() {
  const int filled = static_cast<int>(std::lround(fraction_ * width_));
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.append(static_cast<std::size_t>(width_ - filled), '.');
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::fprintf(stream_, "\r\033[K[%s] %3d%% %6.1fs %.50s", bar.c_str(), static_cast<int>(fraction_ * 100.0),
               elapsed, stage_.c_str());
  std::fflush(stream_);
}

}  // namespace hnav
