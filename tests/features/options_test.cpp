// Camera intrinsics validation: focal lengths, principal point and depth scale within sane bounds, so that
// projections and depth conversions stay finite.

#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "hnav/features/rgbd_frame.hpp"

namespace hnav::features {
namespace {

TEST(FeaturesOptions, CameraIntrinsicsBounds) {
  CameraIntrinsics c{525.0, 525.0, 319.5, 239.5, 5000.0, 640, 480};
  std::string why;
  ASSERT_TRUE(c.isValid(&why)) << why;
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  for (const double bad : {0.0, -1.0, nan, inf, 1e308}) {
    CameraIntrinsics f = c;
    f.fx = bad;
    EXPECT_FALSE(f.isValid(&why)) << bad;
    EXPECT_NE(why.find("fx"), std::string::npos) << why;
    CameraIntrinsics d = c;
    d.depth_scale = bad;
    EXPECT_FALSE(d.isValid(&why)) << bad;
    EXPECT_NE(why.find("depth_scale"), std::string::npos) << why;
  }
  for (const double bad : {nan, inf, -1e308}) {
    CameraIntrinsics p = c;
    p.cy = bad;
    EXPECT_FALSE(p.isValid(&why)) << bad;
    EXPECT_NE(why.find("cy"), std::string::npos) << why;
  }
  CameraIntrinsics negative_cx = c;
  negative_cx.cx = -10.0;  // a principal point outside the image is legal
  EXPECT_TRUE(negative_cx.isValid(&why)) << why;
}

}  // namespace
}  // namespace hnav::features
