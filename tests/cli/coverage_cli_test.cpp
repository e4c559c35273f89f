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
using hnav::testing::slurp;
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

/// Plans the cupboard (door open) with a small IRM: plan.json with poses, tour and trade-off, the PLY, the OctoMap.
TEST(CoverageCli, PlanCoversTheOpenCupboard) {
  HNAV_REQUIRE_DATA(urdf, "robots/nao/nao.urdf");
  HNAV_REQUIRE_DATA(scene, "scenes/cupboard.dae");
  TempDir dir;
  const std::string irm = (dir / "irm.sqlite").string(), out = (dir / "plan").string();
  CliResult r = runCli("coverage irm build --urdf '" + urdf.string() + "' --samples 1500 --seed 1 --out '" + irm + "'",
                       dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string base = "coverage plan --scene '" + scene.string() + "' --robot '" + urdf.string() + "' --irm '" +
                           irm + "' --max-voxels 100 ";
  r = runCli(base + "--articulate door=1 --out '" + out + "' --quiet", dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  const auto plan = nlohmann::json::parse(slurp(dir / "plan" / "plan.json"));
  ASSERT_GT(plan["poses"].size(), 0U);
  EXPECT_GT(plan["covered_voxels"].get<int>(), 0);
  EXPECT_EQ(plan["coverage_vs_poses"].size(), plan["poses"].size());
  EXPECT_EQ(plan["tour"]["legs_m"].size(), plan["poses"].size());
  EXPECT_TRUE(plan["poses"][0]["joints_rad"].contains("LKneePitch"));
  EXPECT_LE(plan["tradeoff"]["best_3_poses"]["fraction_of_roi"].get<double>(),
            plan["tradeoff"]["all_poses"]["fraction_of_roi"].get<double>());
  EXPECT_TRUE(std::filesystem::exists(dir / "plan" / "coverage.ply"));
  // The pictures: GL or the ray caster, both PNGs named in plan.json.
  ASSERT_TRUE(plan.contains("render"));
  EXPECT_EQ(plan["render"]["files"], nlohmann::json::array({"overview.png", "cutaway.png"}));
  for (const char* png : {"overview.png", "cutaway.png"}) {
    EXPECT_EQ(slurp(dir / "plan" / png).substr(1, 3), "PNG") << png;
  }
  EXPECT_GE(plan["aimed_candidates"]["valid"].get<int>(), 0);
  // The written OctoMap is read back directly.
  r = runCli("coverage plan --scene '" + (dir / "plan" / "scene.bt").string() + "' --roi box:-1,-1,0.05,1,1,1.2 --robot '" +
                 urdf.string() + "' --irm '" + irm + "' --max-voxels 30 --no-render --out '" + (dir / "bt").string() + "' --quiet",
             dir.path());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  // Bad inputs: one line naming the file or flag, exit 1.
  std::ofstream(dir / "bad.dae") << "<COLLADA";
  r = runCli("coverage plan --scene '" + (dir / "bad.dae").string() + "' --robot '" + urdf.string() + "' --irm '" + irm +
                 "' --out '" + out + "'",
             dir.path());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("hnav: error: " + (dir / "bad.dae").string()), std::string::npos) << r.err;
  r = runCli(base + "--roi shelf --out '" + out + "'", dir.path());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("hnav: error: --roi"), std::string::npos) << r.err;
  r = runCli(base + "--articulate lid=1 --out '" + out + "'", dir.path());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--articulate"), std::string::npos) << r.err;
  r = runCli(base + "--resolution nan --out '" + out + "'", dir.path());
  EXPECT_EQ(r.exit_code, 1);
  r = runCli(base + "--start 9,9 --out '" + out + "'", dir.path());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("hnav: error: --start"), std::string::npos) << r.err;
  std::ofstream(dir / "bad.sqlite") << "not sqlite";
  r = runCli("coverage plan --scene '" + scene.string() + "' --robot '" + urdf.string() + "' --irm '" +
                 (dir / "bad.sqlite").string() + "' --out '" + out + "'",
             dir.path());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("hnav: error: " + (dir / "bad.sqlite").string()), std::string::npos) << r.err;
}

}  // namespace
}  // namespace hnav
