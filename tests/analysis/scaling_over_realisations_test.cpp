// A power law over bed realisations: per-bed fits recover each bed's exponent, the
// interval over beds is the Student t one, local slopes follow a curved law.
#include "analysis/scaling_over_realisations.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace crater::analysis;

namespace {

const std::vector<double> kSpeeds = {0.01, 0.02, 0.04, 0.08, 0.16};

}  // namespace

TEST(ScalingOverRealisations, PerBedExponentsAndTheirTInterval) {
  // three beds, each an exact power law with its own prefactor and exponent
  const std::vector<double> exponent = {1.30, 1.40, 1.56}, prefactor = {0.5, 0.55, 0.45};
  std::vector<RealisationPoint> points;
  for (std::size_t b = 0; b < 3; ++b)
    for (double x : kSpeeds)
      points.push_back({"seed " + std::to_string(b + 1), x, prefactor[b] * std::pow(x, exponent[b])});
  const ScalingOverRealisations s = scaling_over_realisations(points, 0.95);
  ASSERT_EQ(s.fits.size(), 3u);
  for (std::size_t b = 0; b < 3; ++b) {
    EXPECT_EQ(s.fits[b].realisation, "seed " + std::to_string(b + 1));
    EXPECT_NEAR(s.fits[b].fit.exponent, exponent[b], 1e-12);
    EXPECT_NEAR(s.fits[b].fit.prefactor, prefactor[b], 1e-12);
  }
  ASSERT_TRUE(s.exponent.has_value());
  const double mean = (1.30 + 1.40 + 1.56) / 3;
  const double sd = std::sqrt((std::pow(1.30 - mean, 2) + std::pow(1.40 - mean, 2) + std::pow(1.56 - mean, 2)) / 2);
  EXPECT_NEAR(s.exponent->mean, mean, 1e-12);
  EXPECT_NEAR(s.exponent->sd, sd, 1e-12);
  EXPECT_NEAR(s.exponent->high - s.exponent->mean, 4.302653 * sd / std::sqrt(3.0), 1e-6);  // t_{0.975, 2}
  ASSERT_TRUE(s.pooled.has_value());
  EXPECT_EQ(s.pooled->n, 15u);
  // per-bed local slopes are the bed's exponent: their mean is the mean exponent
  ASSERT_EQ(s.local_slopes.size(), kSpeeds.size() - 1);
  for (const auto& l : s.local_slopes) {
    EXPECT_EQ(l.slope.n, 3u);
    EXPECT_NEAR(l.slope.mean, mean, 1e-12);
    EXPECT_NEAR(l.x_mid, std::sqrt(l.x_low * l.x_high), 1e-15);
  }
  // per-speed means over the three beds
  ASSERT_EQ(s.means.size(), kSpeeds.size());
  for (std::size_t k = 0; k < kSpeeds.size(); ++k) {
    double m = 0;
    for (std::size_t b = 0; b < 3; ++b) m += prefactor[b] * std::pow(kSpeeds[k], exponent[b]) / 3;
    EXPECT_NEAR(s.means[k].y.mean, m, 1e-15);
    EXPECT_EQ(s.means[k].y.n, 3u);
  }
}

TEST(ScalingOverRealisations, LocalSlopesShowCurvature) {
  // ln y = a ln x + c (ln x)^2: the slope between x1 and x2 is a + c (ln x1 + ln x2), exactly
  const double a = 1.8, c = 0.1;
  std::vector<RealisationPoint> points;
  for (double x : kSpeeds) points.push_back({"seed 1", x, std::exp(a * std::log(x) + c * std::pow(std::log(x), 2))});
  const ScalingOverRealisations s = scaling_over_realisations(points);
  ASSERT_EQ(s.local_slopes.size(), 4u);
  for (const auto& l : s.local_slopes) {
    EXPECT_NEAR(l.slope_of_means, a + c * (std::log(l.x_low) + std::log(l.x_high)), 1e-12);
    EXPECT_EQ(l.slope.n, 1u);
    EXPECT_TRUE(std::isnan(l.slope.low));  // one bed: no spread to measure
  }
  EXPECT_LT(s.local_slopes.front().slope_of_means, s.local_slopes.back().slope_of_means);  // c > 0, ln x < 0
  EXPECT_FALSE(s.exponent.has_value());                                                    // one bed
}

TEST(ScalingOverRealisations, FitRangeAndSameSpeedsAcrossBeds) {
  std::vector<RealisationPoint> points;
  for (double x : kSpeeds) {
    points.push_back({"seed 1", x, 2 * x});
    points.push_back({"seed 2", x * (1 + 1e-9), 2.2 * x});  // the same speed, to round-off
  }
  points.push_back({"seed 3", 0.04, 0.1});  // one speed only: no fit of its own
  const ScalingOverRealisations s = scaling_over_realisations(points, 0.95, 0.015, 0.1);
  ASSERT_EQ(s.fits.size(), 2u);
  EXPECT_EQ(s.fits[0].fit.n, 3u);  // 0.02, 0.04, 0.08
  EXPECT_DOUBLE_EQ(s.fits[0].fit.x_min, 0.02);
  EXPECT_DOUBLE_EQ(s.fits[0].fit.x_max, 0.08);
  ASSERT_EQ(s.too_few_points.size(), 1u);
  EXPECT_EQ(s.too_few_points[0], "seed 3");
  ASSERT_EQ(s.means.size(), kSpeeds.size());  // seed 2's speeds merge with seed 1's
  EXPECT_EQ(s.means[2].y.n, 3u);              // 0.04: all three beds
  EXPECT_EQ(s.local_slopes[1].slope.n, 2u);   // 0.02 -> 0.04: seed 3 has no 0.02
  EXPECT_NEAR(s.local_slopes[1].slope.mean, 1.0, 1e-6);
  EXPECT_THROW(scaling_over_realisations(points, 1.5), std::invalid_argument);
}
