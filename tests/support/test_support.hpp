#pragma once
// Helpers for hnav's GoogleTest suites.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <unistd.h>

#include "hnav/core/io.hpp"

namespace hnav::testing {

/// A fresh, empty directory for one test, removed on destruction.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = info != nullptr ? std::string(info->test_suite_name()) + "." + info->name() : "hnav";
    path_ = std::filesystem::temp_directory_path() / ("hnav-test-" + name + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

}  // namespace hnav::testing

/// Looks up a file under $HNAV_DATA_DIR; skips the test with "skipped: <file> not found" when it is absent.
#define HNAV_REQUIRE_DATA(var, relative)                                                             \
  const auto var##_found = ::hnav::findDataFile(relative);                                           \
  if (!var##_found) {                                                                                \
    GTEST_SKIP() << "skipped: " << (::hnav::dataDirectory() / (relative)).string() << " not found"; \
  }                                                                                                  \
  const std::filesystem::path var = *var##_found
