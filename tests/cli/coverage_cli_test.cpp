// `hnav coverage irm build|info`: a seeded map of the Nao written and read back, clean errors for bad input.

#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "test_support.hpp"

namespace hnav {
namespace {

using hnav::testing::CliResult;
using hnav::testing::runCli;
using hnav::testing::TempDir;

TEST(CoverageCli, IrmBuildThenInfoAgree) {
  HNAV_REQUIRE_DATA(urdf, "robots/nao/nao.urdf");
  TempDir dir;
  const std::string out = (dir / "irm.sqlite").string();
  CliResult r = runCli("coverage irm build --urdf '" + urdf.string() + "' --samples 100 --seed 2 --out '" + out +
                           "' --json",
                       dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto built = nlohmann::json::parse(r.out);
  EXPECT_EQ(built["summary"]["samples"], 100);
  EXPECT_GT(built["summary"]["accepted"].get<int>(), 0);
  r = runCli("coverage irm info '" + out + "' --json", dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto info = nlohmann::json::parse(r.out);
  EXPECT_EQ(info["entries"], built["summary"]["accepted"]);
  EXPECT_EQ(info["camera_link"], "CameraTop_optical_frame");
}

TEST(CoverageCli, BadInputExitsOneNamingIt) {
  TempDir dir;
  const std::string bad = (dir / "bad.urdf").string();
  {
    std::ofstream(bad) << "<robot name=\"x\"><link name=\"a\"";
  }
  CliResult r = runCli("coverage irm build --urdf '" + bad + "' --out '" + (dir / "o.sqlite").string() + "'",
                       dir.path());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("hnav: error: " + bad), std::string::npos) << r.err;
  r = runCli("coverage irm info '" + bad + "'", dir.path());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("hnav: error: " + bad), std::string::npos) << r.err;
}

}  // namespace
}  // namespace hnav
