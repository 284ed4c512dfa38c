// The power-law fit recovers a known exponent, and its 95% interval covers the truth at
// the stated rate over many noisy data sets.
#include "analysis/power_law_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

using namespace crater::analysis;

namespace {
struct Sample {
  std::vector<double> x, y;
};
Sample noisy_power_law(std::size_t n, double prefactor, double exponent, double log_sigma, std::mt19937_64& rng) {
  std::normal_distribution<double> noise(0, log_sigma);
  Sample s;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = 0.008 * std::pow(0.25 / 0.008, static_cast<double>(i) / (n - 1));
    s.x.push_back(x);
    s.y.push_back(prefactor * std::pow(x, exponent) * std::exp(noise(rng)));
  }
  return s;
}
}  // namespace

TEST(PowerLawFit, ExactDataGiveTheExponentWithZeroWidth) {
  std::mt19937_64 rng(1);
  const Sample s = noisy_power_law(8, 0.7, 1.33, 0.0, rng);
  const auto f = fit_power_law(s.x, s.y);
  EXPECT_NEAR(f.exponent, 1.33, 1e-12);
  EXPECT_NEAR(f.prefactor, 0.7, 1e-12);
  EXPECT_LT(f.exponent_high - f.exponent_low, 1e-10);
  EXPECT_EQ(f.n, 8u);
}

TEST(PowerLawFit, ConfidenceIntervalCoversTheTruthAtNinetyFivePercent) {
  // 4000 data sets of 6 points: the t quantile with 4 dof (2.776) is needed; the normal
  // quantile 1.96 would cover only ~88%. Binomial sd of the rate: 0.0034.
  std::mt19937_64 rng(20261213);
  int covered = 0;
  const int trials = 4000;
  double mean_exponent = 0;
  for (int t = 0; t < trials; ++t) {
    const Sample s = noisy_power_law(6, 0.5, 1.5, 0.2, rng);
    const auto f = fit_power_law(s.x, s.y, 0.95);
    covered += f.exponent_low <= 1.5 && 1.5 <= f.exponent_high;
    mean_exponent += f.exponent / trials;
  }
  const double rate = static_cast<double>(covered) / trials;
  RecordProperty("coverage", std::to_string(rate));
  EXPECT_NEAR(rate, 0.95, 0.012);
  EXPECT_NEAR(mean_exponent, 1.5, 0.01);  // unbiased
}

TEST(PowerLawFit, FitRangeLeavesPointsOut) {
  std::mt19937_64 rng(2);
  Sample s = noisy_power_law(10, 1.0, 2.0, 0.0, rng);
  s.y.back() *= 100;  // an outlier beyond the range
  const auto f = fit_power_law(s.x, s.y, 0.95, 0.0, 0.2);
  EXPECT_EQ(f.n, 9u);
  EXPECT_NEAR(f.exponent, 2.0, 1e-12);
  EXPECT_LE(f.x_max, 0.2);
  EXPECT_THROW(fit_power_law({1, 2}, {1, 2}), std::invalid_argument);
}
