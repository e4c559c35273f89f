#pragma once
// One GLES context for a test suite; tests skip, naming why, when the machine has none or it lacks what the
// nbv kernels need (float colour buffers for Alg. 6.1, atomic counters for 6.2; 6.3's tests name their own).

#include <gtest/gtest.h>

#include <memory>
#include <random>
#include <string>

#include "hnav/core/grid.hpp"
#include "hnav/gl/context.hpp"

namespace hnav::nbv::testing {

class GlSuite : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    try {
      context_ = std::make_unique<gl::Context>(gl::Context::create());
    } catch (const gl::GlUnavailable& e) {
      reason_ = e.what();
    }
  }
  static void TearDownTestSuite() { context_.reset(); }
  void SetUp() override {
    if (!context_) GTEST_SKIP() << "skipped: no GLES 3.2 context: " << reason_;
    context_->makeCurrent();
    const gl::Features features = context_->features();
    if (!features.float_colour_buffers) GTEST_SKIP() << "skipped: the GL driver lacks 32-bit float colour buffers";
    if (!features.atomic_counters) GTEST_SKIP() << "skipped: the GL driver lacks atomic counters";
  }
  static const gl::Context& context() { return *context_; }

 private:
  static inline std::unique_ptr<gl::Context> context_;
  static inline std::string reason_;
};

/// A seeded grid with `discs` obstacle blobs (discs of radius 0–3 cells at random places).
inline GridMask randomObstacles(int width, int height, int discs, std::uint64_t seed) {
  GridMask grid(width, height, 0);
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> x(0, width - 1), y(0, height - 1), r(0, 3);
  for (int i = 0; i < discs; ++i) {
    const int cx = x(rng), cy = y(rng), radius = r(rng);
    for (int dy = -radius; dy <= radius; ++dy) {
      for (int dx = -radius; dx <= radius; ++dx) {
        if (dx * dx + dy * dy <= radius * radius && grid.inBounds(cx + dx, cy + dy)) grid(cx + dx, cy + dy) = 1;
      }
    }
  }
  return grid;
}

}  // namespace hnav::nbv::testing
