// The pictures of `hnav features eval`: the precision–recall plot and one match picture per descriptor.

#include <gtest/gtest.h>

#include "hnav/core/image.hpp"
#include "hnav/core/io.hpp"
#include "hnav/features/opencv_descriptors.hpp"
#include "hnav/features/report.hpp"
#include "hnav/features/rgbd_descriptor.hpp"
#include "hnav/features/synthetic.hpp"
#include "test_support.hpp"

namespace hnav::features {
namespace {

TEST(EvaluationPictures, PrPlotAndOneSideBySideMatchPicturePerDescriptor) {
  const std::vector<RgbdFrame> frames = {makeSyntheticFrame(240, 180, 3)};
  const RgbdDescriptor ours;
  const OrbDescriptor orb;
  EvaluationOptions o;
  o.transform = ImageTransform::parse("rotate:20");
  const EvaluationSummary summary = evaluateDescriptors(frames, {&ours, &orb}, o);
  testing::TempDir dir;
  const auto files = writeEvaluationPictures(summary, frames.front(), o.transform, dir.path());
  ASSERT_EQ(files.size(), 4u);
  EXPECT_EQ(files[0], dir / "pr.svg");
  EXPECT_EQ(files[1], dir / "pr.png");
  EXPECT_EQ(files[2], dir / ("matches-" + summary.descriptors[0].name + ".png"));
  EXPECT_EQ(files[3], dir / ("matches-" + summary.descriptors[1].name + ".png"));
  const std::string svg = readFile(files[0]);
  EXPECT_NE(svg.find("rotate"), std::string::npos);  // the title names the transform
  for (const auto& d : summary.descriptors) EXPECT_NE(svg.find(d.name), std::string::npos) << d.name;
  EXPECT_GT(decodePng(readFile(files[1]), "pr.png").width, 100);
  // Match pictures: both frames side by side, a caption band of 28 pixels below.
  for (std::size_t k = 2; k < files.size(); ++k) {
    const Image8 picture = decodePng(readFile(files[k]), files[k].string());
    EXPECT_EQ(picture.width, 2 * frames.front().width()) << files[k];
    EXPECT_EQ(picture.height, frames.front().height() + 28) << files[k];
  }
}

}  // namespace
}  // namespace hnav::features
