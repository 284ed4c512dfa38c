#include "analysis/time_series.hpp"

#include <gtest/gtest.h>

using namespace crater::analysis;

TEST(TimeSeries, PeakInterpolationCrossingSmoothingDerivative) {
  const std::vector<double> t = {0, 1, 2, 3, 4}, y = {0, 2, 5, 3, 1};
  const Peak p = find_peak(t, y);
  EXPECT_EQ(p.index, 2u);
  EXPECT_EQ(p.time, 2.0);
  EXPECT_DOUBLE_EQ(interpolate(t, y, 1.5), 3.5);
  EXPECT_DOUBLE_EQ(interpolate(t, y, -1), 0.0);
  EXPECT_DOUBLE_EQ(*first_crossing(y, 4.0), 1.0 + 2.0 / 3.0);
  EXPECT_FALSE(first_crossing(y, 6.0).has_value());
  EXPECT_DOUBLE_EQ(at_position(y, 2.5), 4.0);
  const auto s = moving_average(y, 1);
  EXPECT_DOUBLE_EQ(s[0], 0.0);  // window shrinks at the ends
  EXPECT_DOUBLE_EQ(s[2], 10.0 / 3.0);
  const auto d = derivative(t, std::vector<double>{0, 1, 4, 9, 16});
  EXPECT_DOUBLE_EQ(d[2], 4.0);  // central difference is exact for a parabola
  EXPECT_DOUBLE_EQ(d[0], 1.0);
}
