#pragma once
// Shared by the GL benchmarks (bench_scene, bench_nbv): one headless GLES 3.2 context per process.

#include <memory>

#include "hnav/gl/context.hpp"

namespace hnav::bench {

/// The process's GL context, made on first use; null where no GLES 3.2 context can be made (the benchmark then
/// skips with that message).
inline gl::Context* sharedGlContext() {
  static std::unique_ptr<gl::Context> shared = [] {
    try {
      return std::make_unique<gl::Context>(gl::Context::create());
    } catch (const gl::GlUnavailable&) {
      return std::unique_ptr<gl::Context>();
    }
  }();
  return shared.get();
}

}  // namespace hnav::bench
