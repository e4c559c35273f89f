// dataDirectory(): $HNAV_DATA_DIR first, then ../shared/data beside the working directory, then shared/data
// beside a directory above the test program — with no path compiled into the library.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

#include "hnav/core/io.hpp"
#include "test_support.hpp"

namespace hnav {
namespace {

namespace fs = std::filesystem;

// Sets the working directory and HNAV_DATA_DIR for one test and restores both afterwards.
class Environment {
 public:
  Environment(const fs::path& cwd, const char* data_dir) : cwd_(fs::current_path()) {
    if (const char* old = std::getenv("HNAV_DATA_DIR")) old_data_dir_ = old;
    if (data_dir != nullptr) ::setenv("HNAV_DATA_DIR", data_dir, 1);
    else ::unsetenv("HNAV_DATA_DIR");
    fs::current_path(cwd);
  }
  ~Environment() {
    fs::current_path(cwd_);
    if (old_data_dir_) ::setenv("HNAV_DATA_DIR", old_data_dir_->c_str(), 1);
    else ::unsetenv("HNAV_DATA_DIR");
  }
  Environment(const Environment&) = delete;
  Environment& operator=(const Environment&) = delete;

 private:
  fs::path cwd_;
  std::optional<std::string> old_data_dir_;
};

TEST(DataDirectory, TheEnvironmentVariableComesFirst) {
  testing::TempDir dir;
  fs::create_directories(dir / "shared" / "data");
  fs::create_directories(dir / "work");
  const Environment env(dir / "work", "/some/where/else");
  EXPECT_EQ(dataDirectory(), fs::path("/some/where/else"));
}

TEST(DataDirectory, ThenSharedDataBesideTheWorkingDirectory) {
  testing::TempDir dir;
  fs::create_directories(dir / "shared" / "data");
  fs::create_directories(dir / "work");
  const Environment env(dir / "work", nullptr);
  EXPECT_EQ(dataDirectory(), fs::path("..") / "shared" / "data");
  EXPECT_TRUE(fs::equivalent(dataDirectory(), dir / "shared" / "data"));
}

TEST(DataDirectory, ThenSharedDataBesideADirectoryAboveTheProgram) {
  testing::TempDir dir;  // no shared/data beside it, so the program's own location decides
  fs::create_directories(dir / "work");
  const Environment env(dir / "work", nullptr);
  const fs::path found = dataDirectory();
  const fs::path exe = fs::read_symlink("/proc/self/exe");
  bool beside_an_ancestor = false;
  for (fs::path d = exe.parent_path(); d.has_relative_path(); d = d.parent_path()) {
    beside_an_ancestor = beside_an_ancestor || found == d.parent_path() / "shared" / "data";
  }
  if (fs::is_directory(found)) {
    EXPECT_TRUE(beside_an_ancestor) << found;  // e.g. the checkout's ../shared/data for build/release/tests
  } else {
    EXPECT_EQ(found, fs::path("..") / "shared" / "data");  // nothing found anywhere: the documented default
  }
}

}  // namespace
}  // namespace hnav
