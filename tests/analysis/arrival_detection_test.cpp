// Arrival of a synthetic front at the wall is found within one sample.
#include "analysis/arrival_detection.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace crater::analysis;

TEST(ArrivalDetection, FindsAStepFrontWithinOneSample) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0, 0.3);
  const double dt = 1e-4, impact = 0.01, weight = 1700;
  for (double front : {0.0123, 0.02071, 0.035}) {
    std::vector<double> t, f;
    for (int i = 0; i < 600; ++i) {
      t.push_back(i * dt);
      // rises as 1 - exp(-(t - front)/tau) with amplitude 50 N: > 5 sigma within a sample
      const double rise = t.back() > front ? 50 * (1 - std::exp(-(t.back() - front) / 2e-4)) : 0.0;
      f.push_back(weight + noise(rng) + rise);
    }
    const Arrival a = detect_arrival(t, f, impact);
    ASSERT_TRUE(a.time.has_value()) << front;
    EXPECT_GE(*a.time, front) << front;
    EXPECT_LE(*a.time, front + dt * (1 + 1e-9)) << front;
    EXPECT_NEAR(a.baseline, weight, 0.3);
    EXPECT_NEAR(a.baseline_sigma, 0.3, 0.06);
    EXPECT_EQ(a.baseline_samples, 100u);
  }
}

TEST(ArrivalDetection, DropsCountAsWellAsRises) {
  std::vector<double> t, f;
  for (int i = 0; i < 100; ++i) {
    t.push_back(i);
    f.push_back(i < 60 ? 10.0 : 9.0);
  }
  const Arrival a = detect_arrival(t, f, 20.5);
  ASSERT_TRUE(a.time.has_value());
  EXPECT_EQ(*a.index, 60u);  // noise-free: the relative floor (1e-6 |baseline|) sets the threshold
}

TEST(ArrivalDetection, NoFrontNoArrivalAndNoBaselineThrows) {
  std::vector<double> t = {0, 1, 2, 3}, f = {5, 5, 5, 5};
  EXPECT_FALSE(detect_arrival(t, f, 1.5).time.has_value());
  EXPECT_THROW(detect_arrival(t, f, -1.0), std::invalid_argument);
}
