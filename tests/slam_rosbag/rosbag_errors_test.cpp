// Bad rosbags for slam run: not a bag, truncated, a topic missing or of another type, encodings it does not read,
// short data — each an InputError naming the bag, and from the CLI one line `hnav: error: <bag>: …` and exit 1.

#include <algorithm>
#include <fstream>

#include <gtest/gtest.h>

#include "cli_runner.hpp"
#include "hnav/core/io.hpp"
#include "room_bag.hpp"
#include "test_support.hpp"

namespace hnav::slam {
namespace {

using hnav::testing::TempDir;
using namespace hnav::slam::testing;

// Opens the bag and decodes every frame (errors of the messages show only when they are read).
void readAll(const std::filesystem::path& bag, const features::CameraIntrinsics* camera = nullptr) {
  const std::unique_ptr<FrameSource> source = openTumBag(bag, camera, SequenceOptions{});
  for (std::size_t i = 0; i < source->size(); ++i) source->load(i);
}

TEST(SlamRosbagErrors, NotABagAndTruncatedBags) {
  TempDir dir;
  writeRoom(dir.path(), 3);
  std::ofstream(dir / "text.bag") << "#ROSBAG V2.0\nthis is no bag\n";
  expectInputError([&] { readAll(dir / "text.bag"); }, dir / "text.bag", "rosbag");
  expectInputError([&] { readAll(dir / "missing.bag"); }, dir / "missing.bag", "not found");
  const std::string bytes = readFile(dir / "room.bag", 1u << 30);
  // Cut anywhere: in the header, in a chunk, in the index at the end.
  for (const double fraction : {0.0001, 0.3, 0.6, 0.9, 0.999}) {
    const auto cut = static_cast<std::size_t>(fraction * static_cast<double>(bytes.size()));
    const std::filesystem::path path = dir / ("cut" + std::to_string(cut) + ".bag");
    std::ofstream(path, std::ios::binary) << bytes.substr(0, cut);
    expectInputError([&] { readAll(path); }, path, "");
  }
}

TEST(SlamRosbagErrors, MissingTopicsAndTopicsOfAnotherType) {
  TempDir dir;
  const auto frame = renderRoom(roomPose(0), smallCamera());
  {
    TestBagWriter bag((dir / "colour_only.bag").string());
    bag.cameraInfo(kTopics.camera_info, infoOf(smallCamera()));
    bag.image(kTopics.colour, colourMessage(frame, 1.0));
  }
  expectInputError([&] { readAll(dir / "colour_only.bag"); }, dir / "colour_only.bag", kTopics.depth);
  {
    TestBagWriter bag((dir / "strings.bag").string());
    bag.image(kTopics.depth, depthMessage(frame, 1.0));
    bag.text(kTopics.colour, 1.0, "not an image");
  }
  expectInputError([&] { readAll(dir / "strings.bag"); }, dir / "strings.bag", "std_msgs/String");
  {
    // Depth 1 s away from the only colour image: nothing pairs within 0.02 s.
    TestBagWriter bag((dir / "apart.bag").string());
    bag.cameraInfo(kTopics.camera_info, infoOf(smallCamera()));
    bag.image(kTopics.colour, colourMessage(frame, 1.0));
    bag.image(kTopics.depth, depthMessage(frame, 2.0));
  }
  expectInputError([&] { readAll(dir / "apart.bag"); }, dir / "apart.bag", "within");
}

TEST(SlamRosbagErrors, EncodingsSizesAndCameraInfo) {
  TempDir dir;
  const auto frame = renderRoom(roomPose(0), smallCamera());
  const auto write = [&](const std::string& name, TestImage colour, TestImage depth,
                         TestCameraInfo info = infoOf(smallCamera())) {
    TestBagWriter bag((dir / name).string());
    bag.cameraInfo(kTopics.camera_info, info);
    bag.image(kTopics.colour, colour);
    bag.image(kTopics.depth, depth);
    return dir / name;
  };
  TestImage yuv = colourMessage(frame, 1.0);
  yuv.encoding = "yuv422";
  auto path = write("yuv.bag", yuv, depthMessage(frame, 1.0));
  expectInputError([&] { readAll(path); }, path, "yuv422");
  TestImage signed_depth = depthMessage(frame, 1.0);
  signed_depth.encoding = "16SC1";
  path = write("16sc1.bag", colourMessage(frame, 1.0), signed_depth);
  expectInputError([&] { readAll(path); }, path, "16SC1");
  TestImage short_data = colourMessage(frame, 1.0);
  short_data.data.resize(short_data.data.size() / 2);
  path = write("short.bag", short_data, depthMessage(frame, 1.0));
  expectInputError([&] { readAll(path); }, path, "bytes");
  TestImage narrow_step = depthMessage(frame, 1.0);
  narrow_step.step = 10;
  path = write("step.bag", colourMessage(frame, 1.0), narrow_step);
  expectInputError([&] { readAll(path); }, path, "step");
  TestImage huge = colourMessage(frame, 1.0);
  huge.width = 1u << 20;
  path = write("huge.bag", huge, depthMessage(frame, 1.0));
  expectInputError([&] { readAll(path); }, path, "pixels");
  // Colour 320 × 240, depth 160 × 240.
  TestImage half = depthMessage(frame, 1.0);
  half.width = 160;
  path = write("sizes.bag", colourMessage(frame, 1.0), half);
  expectInputError([&] { readAll(path); }, path, "depth is 160x240");
  TestCameraInfo fisheye = infoOf(smallCamera());
  fisheye.distortion_model = "equidistant";
  fisheye.d = {0.1, 0.01, 0.0, 0.0};
  path = write("fisheye.bag", colourMessage(frame, 1.0), depthMessage(frame, 1.0), fisheye);
  expectInputError([&] { readAll(path); }, path, "equidistant");
  EXPECT_NO_THROW(readAll(path, &frame.camera));  // --camera replaces the camera_info it cannot read
  TestCameraInfo zero = infoOf(smallCamera());
  zero.k[0] = 0.0;
  path = write("zero_fx.bag", colourMessage(frame, 1.0), depthMessage(frame, 1.0), zero);
  expectInputError([&] { readAll(path); }, path, "camera_info");
}

TEST(SlamRosbagErrors, CliRunsABagAndReportsBadOnesInOneLine) {
  TempDir dir;
  writeRoom(dir.path(), 4);
  auto r = hnav::testing::runCli("slam run '" + (dir / "room.bag").string() + "' --quiet --out '" +
                                     (dir / "out").string() + "'",
                                 dir / "run");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string trajectory = readFile(dir / "out" / "trajectory.txt", 1u << 20);
  EXPECT_EQ(std::count(trajectory.begin(), trajectory.end(), '\n') -
                std::count(trajectory.begin(), trajectory.end(), '#'),
            4);
  std::ofstream(dir / "bad.bag") << "not a bag";
  for (const std::string& args : {"slam run '" + (dir / "bad.bag").string() + "'",
                                  "slam run '" + (dir / "room.bag").string() + "' --camera '" +
                                      (dir / "nope.yaml").string() + "'"}) {
    r = hnav::testing::runCli(args, dir / "run");
    EXPECT_EQ(r.exit_code, 1) << args << r.err;
    EXPECT_EQ(r.err.rfind("hnav: error: ", 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  // A directory still needs its camera.
  r = hnav::testing::runCli("slam run '" + (dir / "seq").string() + "'", dir / "run");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("--camera"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace hnav::slam
