// `hnav features eval` / `bench` end to end on a small synthetic frame written to a temporary directory, and the
// malformed inputs of issue 6: each gives exit code 1 and one line naming the problem.

#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "cli_runner.hpp"
#include "hnav/core/io.hpp"
#include "hnav/features/synthetic.hpp"
#include "test_support.hpp"

namespace hnav::features {
namespace {

using hnav::testing::CliResult;
using hnav::testing::runCli;
using hnav::testing::TempDir;

class FeaturesCli : public ::testing::Test {
 protected:
  void SetUp() override {
    const RgbdFrame f = makeSyntheticFrame(240, 180, 4);
    cv::Mat depth;
    f.depth_m.convertTo(depth, CV_16U, 5000.0);
    ASSERT_TRUE(cv::imwrite((dir_ / "rgb.png").string(), f.bgr));
    ASSERT_TRUE(cv::imwrite((dir_ / "depth.png").string(), depth));
    ASSERT_TRUE(cv::imwrite((dir_ / "depth8.png").string(), cv::Mat(180, 240, CV_8U, cv::Scalar(9))));
    ASSERT_TRUE(cv::imwrite((dir_ / "small.png").string(), cv::Mat(100, 240, CV_16U, cv::Scalar(9))));
    const std::string bytes = readFile(dir_ / "depth.png");
    std::ofstream(dir_ / "cut.png", std::ios::binary) << bytes.substr(0, bytes.size() - 100);
    std::ofstream(dir_ / "text.png") << "not a png\n";
    std::ofstream(dir_ / "cam.yaml") << "fx: 200\nfy: 200\ncx: 119.5\ncy: 89.5\ndepth_scale: 5000\n";
    std::ofstream(dir_ / "nofx.yaml") << "fy: 200\ncx: 119.5\ncy: 89.5\ndepth_scale: 5000\n";
    std::ofstream(dir_ / "zerofx.yaml") << "fx: 0\nfy: 200\ncx: 119.5\ncy: 89.5\ndepth_scale: 5000\n";
    std::ofstream(dir_ / "noscale.yaml") << "fx: 200\nfy: 200\ncx: 119.5\ncy: 89.5\ndepth_scale: 0\n";
  }
  std::string q(const std::string& name) const { return "'" + (dir_ / name).string() + "'"; }
  CliResult eval(const std::string& rgb, const std::string& depth, const std::string& camera,
                 const std::string& extra = "") const {
    return runCli("features eval --rgb " + q(rgb) + " --depth " + q(depth) + " --camera " + q(camera) + " " + extra,
                  dir_ / "run");
  }
  TempDir dir_;
};

int lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

TEST_F(FeaturesCli, EvalWritesResultsPlotsAndMatchPictures) {
  const CliResult r = eval("rgb.png", "depth.png", "cam.yaml",
                           "--transform rotate:30 --descriptors ours,orb,sift --quiet --out " + q("out"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json results = readJsonFile(dir_ / "out" / "results.json");
  for (const char* name : {"ours", "orb", "sift"}) {
    ASSERT_TRUE(results.contains(name)) << name;
    const auto& last = results[name].back();
    for (const char* key : {"threshold", "precision", "recall", "returned", "correct", "possible"}) {
      EXPECT_TRUE(last.contains(key)) << name << " " << key;
    }
    EXPECT_GT(last["possible"].get<long>(), 0);
    EXPECT_TRUE(std::filesystem::exists(dir_ / "out" / (std::string("matches-") + name + ".png")));
  }
  EXPECT_EQ(results["ours"].size(), 257u);
  EXPECT_NEAR(results["sift"].back()["threshold"].get<double>(), 725.0, 1e-9);
  EXPECT_TRUE(std::filesystem::exists(dir_ / "out" / "pr.svg"));
  EXPECT_TRUE(std::filesystem::exists(dir_ / "out" / "pr.png"));
}

TEST_F(FeaturesCli, BenchWritesTimesPer100Descriptors) {
  const CliResult r = runCli("features bench --rgb " + q("rgb.png") + " --depth " + q("depth.png") + " --camera " +
                                 q("cam.yaml") + " --descriptors ours,orb --keypoints 20 --repeats 3 --warmup 1 --json",
                             dir_ / "run");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["descriptors"].size(), 2u);
  EXPECT_GT(j["descriptors"][0]["median_ms_per_100"].get<double>(), 0.0);
  EXPECT_EQ(j["descriptors"][0]["runs_ms"].size(), 3u);
  EXPECT_TRUE(j["ours_breakdown_ms_per_descriptor"].contains("orientation"));
  // The second timing, on every keypoint both describe (more than the 20).
  EXPECT_GT(j["descriptors"][0]["keypoints_all"].get<int>(), 20);
  EXPECT_GT(j["descriptors"][0]["median_ms_per_100_all"].get<double>(), 0.0);
  EXPECT_TRUE(j["ours_breakdown_all_ms_per_descriptor"].contains("tests"));
}

TEST_F(FeaturesCli, MalformedInputsExitOneWithOneLine) {
  const struct {
    std::string rgb, depth, camera, extra, message;
  } cases[] = {
      {"rgb.png", "depth.png", "nofx.yaml", "", "missing key 'fx'"},
      {"rgb.png", "depth.png", "zerofx.yaml", "", "fx must be a positive"},
      {"rgb.png", "depth.png", "noscale.yaml", "", "depth_scale must be positive"},
      {"text.png", "depth.png", "cam.yaml", "", "text.png: not a PNG file"},
      {"rgb.png", "cut.png", "cam.yaml", "", "cut.png: truncated PNG"},
      {"rgb.png", "depth8.png", "cam.yaml", "", "must be a 16-bit single-channel PNG"},
      {"rgb.png", "small.png", "cam.yaml", "", "depth is 240x100 but the colour image rgb.png is 240x180"},
      {"rgb.png", "absent.png", "cam.yaml", "", "absent.png: file not found"},
      {"rgb.png", "depth.png", "cam.yaml", "--descriptors ours,surf", "unknown descriptor 'surf'"},
      {"rgb.png", "depth.png", "cam.yaml", "--transform shear:3", "is not translate:PIXELS or rotate:DEGREES"},
  };
  for (const auto& c : cases) {
    const CliResult r = eval(c.rgb, c.depth, c.camera, c.extra + " --out " + q("bad"));
    EXPECT_EQ(r.exit_code, 1) << c.message << ": " << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_EQ(r.err.rfind("hnav: error: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
  }
}

}  // namespace
}  // namespace hnav::features
