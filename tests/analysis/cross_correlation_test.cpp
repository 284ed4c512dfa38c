// Cross-correlation: a signal and its shifted copy give back the shift and r = 1.
#include "analysis/cross_correlation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace crater::analysis;

TEST(CrossCorrelation, FindsTheShiftOfADelayedCopy) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> noise(0, 1);
  std::vector<double> base(600);
  for (double& x : base) x = noise(rng);
  for (long shift : {7L, -4L, 0L}) {
    std::vector<double> a(500), b(500);
    for (long i = 0; i < 500; ++i) {
      a[i] = base[i + 50];
      b[i] = 3.0 * base[i + 50 - shift] + 10;  // b follows a by `shift` samples, scaled and offset
    }
    const LaggedCorrelation c = best_lag(a, b, 2e-3, -20, 20, 250);
    EXPECT_EQ(c.lag, shift);
    EXPECT_NEAR(c.lag_time, shift * 2e-3, 1e-15);
    EXPECT_NEAR(c.correlation, 1.0, 1e-12);
    EXPECT_FALSE(c.at_range_edge);
    if (shift != 0) {
      EXPECT_LT(std::fabs(c.zero_lag_correlation), 0.2);
    }
  }
}

TEST(CrossCorrelation, PearsonAndItsUndefinedCases) {
  const std::vector<double> a = {1, 2, 3, 4}, b = {2, 4, 6, 8}, c = {4, 3, 2, 1}, flat = {5, 5, 5, 5};
  EXPECT_NEAR(pearson_correlation(a, b), 1.0, 1e-15);
  EXPECT_NEAR(pearson_correlation(a, c), -1.0, 1e-15);
  EXPECT_TRUE(std::isnan(pearson_correlation(a, flat)));
  EXPECT_TRUE(std::isnan(pearson_correlation(a, {1, 2})));
  EXPECT_THROW(best_lag(flat, flat, 1.0, 0, 1), std::invalid_argument);
}

TEST(CrossCorrelation, EdgeOfTheLagRangeIsFlagged) {
  std::vector<double> a(200), b(200);
  for (int i = 0; i < 200; ++i) {
    // one broad bump, and its copy 30 samples behind: r grows with the lag up to 30,
    // beyond the range searched
    a[i] = std::exp(-std::pow((i - 80) / 15.0, 2));
    b[i] = std::exp(-std::pow((i - 110) / 15.0, 2));
  }
  const LaggedCorrelation c = best_lag(a, b, 1.0, 0, 10, 100);
  EXPECT_EQ(c.lag, 10);
  EXPECT_TRUE(c.at_range_edge);
  EXPECT_EQ(best_lag(a, b, 1.0, 0, 60, 100).lag, 30);
}

TEST(CrossCorrelation, ResampleAndMedianSpacing) {
  const std::vector<double> t = {0, 1, 2, 3, 10}, y = {0, 2, 4, 6, 20};
  EXPECT_DOUBLE_EQ(median_spacing(t), 1.0);
  const auto r = resample(t, y, 0.5, 0.5, 4);
  ASSERT_EQ(r.size(), 4u);
  EXPECT_DOUBLE_EQ(r[0], 1.0);
  EXPECT_DOUBLE_EQ(r[3], 4.0);
  EXPECT_THROW(median_spacing({1.0}), std::invalid_argument);
}
