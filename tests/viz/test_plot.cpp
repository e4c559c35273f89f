// Plots: 1-2-5 and log ticks, data ranges that skip non-finite values, SVG content, PNG pixels, legend placement
// and atomic saving.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "hnav/core/image.hpp"
#include "hnav/core/io.hpp"
#include "hnav/viz/plot.hpp"
#include "test_support.hpp"

namespace hnav {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

/// Pixels within `tolerance` (per channel, 0..255) of colour c.
int countColour(const Image8& image, const Color& c, int tolerance = 10) {
  int n = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const bool close = std::abs(image.at(x, y, 0) - c.r * 255) <= tolerance &&
                         std::abs(image.at(x, y, 1) - c.g * 255) <= tolerance &&
                         std::abs(image.at(x, y, 2) - c.b * 255) <= tolerance;
      n += close ? 1 : 0;
    }
  }
  return n;
}

bool isOneTwoFive(double step) {
  const double mantissa = step / std::pow(10.0, std::floor(std::log10(step) + 1e-9));
  return std::abs(mantissa - 1) < 1e-6 || std::abs(mantissa - 2) < 1e-6 || std::abs(mantissa - 5) < 1e-6;
}

TEST(PlotTicks, NiceTicksUseOneTwoFiveSteps) {
  EXPECT_EQ(niceTicks(0.0, 10.0, 7), (std::vector<double>{0, 2, 4, 6, 8, 10}));
  const auto fractional = niceTicks(0.13, 0.87, 5);
  ASSERT_EQ(fractional.size(), 4U);
  EXPECT_NEAR(fractional.front(), 0.2, 1e-12);
  EXPECT_NEAR(fractional.back(), 0.8, 1e-12);
  EXPECT_EQ(niceTicks(-1.0, 1.0, 5), (std::vector<double>{-1, -0.5, 0, 0.5, 1}));
  EXPECT_TRUE(niceTicks(1.0, 1.0).empty());
  EXPECT_TRUE(niceTicks(0.0, kNaN).empty());

  std::mt19937 rng(7);
  std::uniform_real_distribution<double> exponent(-6.0, 6.0), unit(0.0, 1.0);
  for (int trial = 0; trial < 500; ++trial) {
    const double scale = std::pow(10.0, exponent(rng));
    const double lo = (unit(rng) - 0.5) * scale * 10, hi = lo + scale * (0.01 + unit(rng));
    const int max_ticks = 2 + trial % 8;
    const auto ticks = niceTicks(lo, hi, max_ticks);
    ASSERT_GE(ticks.size(), 1U) << lo << " " << hi;
    ASSERT_LE(static_cast<int>(ticks.size()), max_ticks);
    EXPECT_GE(ticks.front(), lo - (hi - lo) * 1e-6);
    EXPECT_LE(ticks.back(), hi + (hi - lo) * 1e-6);
    if (ticks.size() >= 2) {
      const double step = ticks[1] - ticks[0];
      EXPECT_TRUE(isOneTwoFive(step)) << step;
      EXPECT_GE(static_cast<int>(ticks.size()), max_ticks / 5);  // not absurdly sparse
      EXPECT_NEAR(std::remainder(ticks.front(), step), 0.0, step * 1e-6);
    }
  }
}

TEST(PlotTicks, LogTicksAndLabels) {
  EXPECT_EQ(logTicks(1.0, 1e6, 8), (std::vector<double>{1, 10, 100, 1e3, 1e4, 1e5, 1e6}));
  const auto sparse = logTicks(1e-9, 1e9, 5);  // 19 decades: every 4th
  EXPECT_EQ(sparse, (std::vector<double>{1e-9, 1e-5, 1e-1, 1e3, 1e7}));
  const auto sub = logTicks(1.0, 50.0);
  ASSERT_EQ(sub.size(), 6U);
  EXPECT_NEAR(sub[1], 2.0, 1e-12);
  EXPECT_NEAR(sub[5], 50.0, 1e-9);
  EXPECT_GE(logTicks(2.0, 3.0).size(), 2U);  // under a decade: linear ticks
  EXPECT_TRUE(logTicks(0.0, 10.0).empty());

  EXPECT_EQ(formatTick(0.5, 0.5), "0.5");
  EXPECT_EQ(formatTick(10.0, 2.0), "10");
  EXPECT_EQ(formatTick(0.05, 0.05), "0.05");
  EXPECT_EQ(formatTick(1.2, 0.2), "1.2");
  EXPECT_EQ(formatTick(3e-17, 0.1), "0");
  EXPECT_EQ(formatTick(-250.0, 50.0), "-250");
  EXPECT_EQ(formatTick(1e7, 1e6), "1e+07");
}

TEST(PlotRanges, SkipNonFiniteAndIncludeErrors) {
  Plot plot;
  EXPECT_FALSE(plot.hasData());
  const std::vector<double> xs{0, 1, 2, 3, kInf}, ys{1, kNaN, kInf, 3, 100};
  plot.addLine("a", xs, ys);
  EXPECT_TRUE(plot.hasData());
  AxisRange y = plot.yRange(), x = plot.xRange();
  EXPECT_LT(y.lo, 1.0);
  EXPECT_GT(y.hi, 3.0);
  EXPECT_LT(y.hi, 3.5) << "the point with x = inf must be skipped";
  EXPECT_LT(x.lo, 0.0);
  EXPECT_GT(x.hi, 3.0);
  EXPECT_LT(x.hi, 3.5);

  Plot errors;
  const std::vector<double> ex{0, 1}, ey{1, 2}, ee{0.5, 0.5};
  errors.addLine("b", ex, ey, ee);
  EXPECT_LE(errors.yRange().lo, 0.5);
  EXPECT_GE(errors.yRange().hi, 2.5);

  Plot bars;
  const std::vector<double> v{3, 4};
  bars.addBars({"p", "q"}, "s", v);
  EXPECT_EQ(bars.yRange().lo, 0.0);  // bars grow from zero
  EXPECT_GT(bars.yRange().hi, 4.0);
  EXPECT_EQ(bars.xRange().lo, -0.5);
  EXPECT_EQ(bars.xRange().hi, 1.5);

  Plot log;
  log.setLogY(true);
  const std::vector<double> lx{1, 2, 3}, ly{-1, 0.01, 1000};
  log.addLine("c", lx, ly);
  EXPECT_GT(log.yRange().lo, 0.001);
  EXPECT_LT(log.yRange().lo, 0.01);
  EXPECT_GT(log.xRange().lo, 1.0) << "x = 1 has a non-positive y and is skipped on a log axis";

  Plot fixed;
  fixed.setYRange(-2, 2);
  EXPECT_EQ(fixed.yRange().lo, -2.0);
  EXPECT_THROW(fixed.setYRange(1, 1), std::logic_error);
}

TEST(PlotRanges, RejectsMismatchedSizes) {
  Plot plot;
  const std::vector<double> two{1, 2}, three{1, 2, 3};
  EXPECT_THROW(plot.addLine("a", two, three), std::logic_error);
  EXPECT_THROW(plot.addLine("a", two, two, three), std::logic_error);
  EXPECT_THROW(plot.addBars({"x"}, "s", two), std::logic_error);
  EXPECT_THROW(Plot("tiny", 10, 10), std::logic_error);
  Plot log;
  log.setLogY(true);
  log.setYRange(-1.0, 1.0);
  EXPECT_THROW(log.encodePng(), std::logic_error);
}

TEST(PlotSvg, IsSvgWithTitleAndLabels) {
  Plot plot("Coverage & time <s>");
  plot.setXLabel("robots");
  plot.setYLabel("time [s]");
  const std::vector<double> xs{1, 2, 3}, ys{3, 2, 1}, es{0.1, 0.2, 0.1};
  plot.addLine("tour-guided", xs, ys, es);
  const std::string svg = plot.encodeSvg();
  EXPECT_TRUE(svg.rfind("<?xml", 0) == 0 || svg.rfind("<svg", 0) == 0);
  EXPECT_NE(svg.find("<title>Coverage &amp; time &lt;s&gt;</title>"), std::string::npos);
  EXPECT_NE(svg.find("robots"), std::string::npos);
  EXPECT_NE(svg.find("time [s]"), std::string::npos);
  EXPECT_NE(svg.find("tour-guided"), std::string::npos);
  EXPECT_NE(svg.find("width=\"720\""), std::string::npos);
  EXPECT_NE(svg.find("height=\"440\""), std::string::npos);
  EXPECT_NE(svg.find("<path"), std::string::npos);
  EXPECT_NE(svg.rfind("</svg>"), std::string::npos);
  EXPECT_EQ(svg.find("<svg"), svg.rfind("<svg"));
}

TEST(PlotPng, BarsFillTheirAreaAndNanBarsAreNotDrawn) {
  const Color red{1.0, 0.0, 0.0};
  Plot plot;
  const std::vector<double> one{1.0};
  plot.addBars({"only"}, "", one, {}, red);
  const Image8 image = decodePng(plot.encodePng(), "plot");
  ASSERT_EQ(image.width, 720);
  ASSERT_EQ(image.height, 440);
  EXPECT_EQ(image.at(360, 220, 0), 255);  // the single bar covers the middle of the axes
  EXPECT_EQ(image.at(360, 220, 1), 0);
  EXPECT_GT(countColour(image, red), 720 * 440 / 3);

  Plot empty;
  const std::vector<double> nan{kNaN};
  empty.addBars({"only"}, "", nan, {}, red);
  EXPECT_FALSE(empty.hasData());
  EXPECT_EQ(countColour(decodePng(empty.encodePng(), "plot"), red), 0);
}

TEST(PlotPng, LinesAreDrawnNonFinitePointsSkippedAndEmptyPlotSaysNoData) {
  const Color blue{0.0, 0.0, 1.0};
  Plot plot;
  const std::vector<double> xs{0, 1, 2, 3}, ys{1, 2, kNaN, 4};
  plot.addLine("", xs, ys, {}, blue, Marker::kNone);
  const std::string png = plot.encodePng();
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  const Image8 image = decodePng(png, "plot");
  EXPECT_GT(countColour(image, blue), 100);

  Plot all_nan("nothing");
  const std::vector<double> nans{kNaN, kInf};
  all_nan.addLine("a", std::vector<double>{0, 1}, nans, {}, blue);
  const Image8 none = decodePng(all_nan.encodePng(), "plot");
  EXPECT_LE(countColour(none, blue), 80) << "only the legend swatch may be blue";
  // "no data" in grey near the middle
  int grey = 0;
  for (int y = 180; y < 260; ++y) {
    for (int x = 300; x < 420; ++x) grey += std::abs(none.at(x, y, 0) - 128) < 30 ? 1 : 0;
  }
  EXPECT_GT(grey, 20);
}

TEST(PlotPng, LegendAvoidsTheData) {
  // A diagonal from bottom-left to top-right leaves the top-left and bottom-right corners free.
  std::vector<double> xs, ys;
  for (int i = 0; i <= 50; ++i) {
    xs.push_back(i);
    ys.push_back(i);
  }
  const Color line{0.0, 0.6, 0.0};
  Plot unnamed, named;
  unnamed.addLine("", xs, ys, {}, line, Marker::kNone);
  named.addLine("a rather long series name", xs, ys, {}, line, Marker::kNone);
  const int without = countColour(decodePng(unnamed.encodePng(), "plot"), line);
  const int with = countColour(decodePng(named.encodePng(), "plot"), line);
  EXPECT_GE(with, without) << "the legend hides part of the line";
}

TEST(PlotPng, GroupedBarsAndLogAxisRender) {
  Plot plot("grouped");
  plot.setLogY(true);
  const std::vector<double> a{1, 10, 100}, b{2, 20, kNaN}, e{0.5, 5, 50};
  plot.addBars({"x", "y", "z"}, "A", a, e);
  plot.addBars({"y", "z", "w"}, "B", b);  // merged categories: x, y, z, w
  EXPECT_EQ(plot.xRange().hi, 3.5);
  const Image8 image = decodePng(plot.encodePng(), "plot");
  EXPECT_GT(countColour(image, paletteColor(0)), 1000);
  EXPECT_GT(countColour(image, paletteColor(1)), 1000);
}

TEST(PlotSave, WritesAtomically) {
  testing::TempDir dir;
  Plot plot("saved");
  const std::vector<double> xs{0, 1}, ys{0, 1};
  plot.addLine("l", xs, ys);
  plot.saveSvg(dir / "out/plot.svg");
  plot.savePng(dir / "out/plot.png");
  EXPECT_NE(readFile(dir / "out/plot.svg").find("<title>saved</title>"), std::string::npos);
  EXPECT_EQ(readFile(dir / "out/plot.png"), plot.encodePng());
  int entries = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir / "out")) ++entries;
  EXPECT_EQ(entries, 2) << "a temporary file was left behind";
}

}  // namespace
}  // namespace hnav
