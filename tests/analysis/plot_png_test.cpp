// Plots drawn off-screen (no X): size as asked, curves in their colours, log axes, heat map.
#include "analysis/plot_png.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "png_check.hpp"

using namespace crater::analysis;

namespace {
std::string out_path(const char* name) { return (std::filesystem::path(CRATER_TEST_OUTPUT_DIR) / name).string(); }
}  // namespace

TEST(PlotPng, LinePlotWithRightAxisHasBothCurveColours) {
  unsetenv("DISPLAY");
  LinePlot p = line_plot("two_axes.png", "two axes", "time (s)", "force (N)");
  p.y_right_label = "a_n (-)";
  p.width = 640;
  p.height = 480;
  PlotSeries a{"force", {}, {}, palette_colour(0), false, false};
  PlotSeries b{"a_n", {}, {}, palette_colour(1), false, true};
  for (int i = 0; i < 100; ++i) {
    a.x.push_back(i * 1e-3);
    a.y.push_back(1e4 * std::sin(i * 0.1));
    b.x.push_back(i * 1e-3);
    b.y.push_back(0.2 + 0.1 * std::cos(i * 0.1));
  }
  p.series = {a, b};
  write_line_plot_png(p, out_path("two_axes.png"));
  const auto img = crater::test::read_png(out_path("two_axes.png"));
  ASSERT_TRUE(img.valid);
  EXPECT_EQ(img.width, 640);
  EXPECT_EQ(img.height, 480);
  EXPECT_GT(img.count(palette_colour(0)), 300u);
  EXPECT_GT(img.count(palette_colour(1)), 300u);
}

TEST(PlotPng, LogLogPointsAreDrawn) {
  LinePlot p = line_plot("log_log.png", "log-log", "V0/V_a (-)", "F (-)");
  p.log_x = p.log_y = true;
  p.series.push_back(
      {"points", {0.01, 0.02, 0.05, 0.1, -1.0}, {1e-3, 3e-3, 1e-2, 4e-2, 1.0}, palette_colour(2), true, false});
  write_line_plot_png(p, out_path("log_log.png"));
  const auto img = crater::test::read_png(out_path("log_log.png"));
  ASSERT_TRUE(img.valid);
  EXPECT_EQ(img.width, 900);
  EXPECT_GT(img.count(palette_colour(2)), 4u * 30u);  // four markers (the non-positive point is left out)
}

TEST(PlotPng, HeatMapShowsItsHotCell) {
  HeatMap h;
  h.title = "map";
  h.x_label = "x (m)";
  h.y_label = "y (m)";
  h.value_label = "energy (J)";
  h.nx = 20;
  h.ny = 10;
  h.x_lo = 0;
  h.x_hi = 2;
  h.y_lo = 0;
  h.y_hi = 1;
  h.values.assign(200, 0.0);
  h.values[5 * 20 + 10] = 3.0;
  write_heat_map_png(h, out_path("heat.png"));
  const auto img = crater::test::read_png(out_path("heat.png"));
  ASSERT_TRUE(img.valid);
  EXPECT_EQ(img.width, 900);
  EXPECT_EQ(img.height, 700);
  EXPECT_GT(img.count({102, 0, 13}, 20), 300u);  // the hottest colour of the ramp
}
