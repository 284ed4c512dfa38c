// The drag-law test: sampling a + g and V^2 at depths from a trajectory, and the F-test
// of a common slope (parallel lines accepted at the nominal rate, crossing lines rejected).
#include "analysis/drag_law_test.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

using namespace crater::analysis;

namespace {

// Intruder under a + g = c z + h V^2 (z depth, V downward speed), integrated finely and
// sampled every sample_dt. a = dv/dt with v = -V.
Trajectory inertial_drag_trajectory(double v0, double c, double h, double g, double sample_dt) {
  Trajectory t;
  t.label = v0;
  double z = 0, V = v0, time = 0;
  const double dt = sample_dt / 200;
  int step = 0;
  while (V > 0.05 * v0 && time < 2.0) {
    if (step % 200 == 0) {
      t.time.push_back(time);
      t.depth.push_back(z);
      t.velocity.push_back(-V);
    }
    // midpoint rule
    const double acc = g - (c * z + h * V * V);  // dV/dt
    const double zm = z + 0.5 * dt * V, Vm = V + 0.5 * dt * acc;
    z += dt * Vm;
    V += dt * (g - (c * zm + h * Vm * Vm));
    time += dt;
    ++step;
  }
  return t;
}

std::vector<DragLawPoint> lines(const std::vector<double>& slopes, double sigma, std::mt19937_64& rng) {
  std::normal_distribution<double> noise(0, sigma);
  std::vector<DragLawPoint> p;
  for (std::size_t k = 0; k < slopes.size(); ++k)
    for (double v2 : {100.0, 400.0, 900.0, 1600.0, 2500.0, 3600.0})
      p.push_back({0.5 * (k + 1), 0, v2, 10.0 * (k + 1) + slopes[k] * v2 + noise(rng)});
  return p;
}

}  // namespace

TEST(DragLaw, SamplesTheAccelerationOfAKnownTrajectory) {
  const double c = 300, h = 0.4, g = 9.8;
  const Trajectory t = inertial_drag_trajectory(60, c, h, g, 1e-4);
  const std::vector<double> depths = {0.3, 0.8, 1.5};
  const auto p = sample_at_depths(t, depths, g, 2);
  ASSERT_EQ(p.size(), 3u);
  for (const auto& q : p) {
    const double expected = c * q.depth + h * q.speed_squared;  // a + g = F/m
    EXPECT_NEAR(q.a_plus_g, expected, 2e-3 * expected) << q.depth;
  }
}

TEST(DragLaw, InertialDragGivesParallelLinesWithTheDragSlope) {
  const double c = 300, h = 0.4, g = 9.8;
  std::vector<DragLawPoint> points;
  std::vector<Trajectory> runs;
  for (double v0 : {20.0, 35.0, 50.0, 70.0, 100.0}) runs.push_back(inertial_drag_trajectory(v0, c, h, g, 1e-4));
  const auto depths = default_depths(runs, 4);
  ASSERT_EQ(depths.size(), 4u);
  for (const auto& r : runs) {
    auto p = sample_at_depths(r, depths, g, 2);
    points.insert(points.end(), p.begin(), p.end());
  }
  const DragLawTest test = test_drag_law(points);
  ASSERT_EQ(test.lines.size(), 4u);
  for (const auto& l : test.lines) {
    EXPECT_NEAR(l.fit.slope, h, 2e-3 * h);
    EXPECT_NEAR(l.fit.intercept, c * l.depth, 5e-3 * c * l.depth + 0.5);
  }
  EXPECT_NEAR(test.common_slope, h, 2e-3 * h);
}

TEST(DragLaw, FTestRejectsAtTheNominalRateWhenParallel) {
  std::mt19937_64 rng(11);
  int rejected = 0;
  const int trials = 2000;
  for (int t = 0; t < trials; ++t) rejected += !test_drag_law(lines({0.5, 0.5, 0.5}, 20.0, rng)).parallel;
  RecordProperty("rejection_rate", std::to_string(static_cast<double>(rejected) / trials));
  EXPECT_NEAR(static_cast<double>(rejected) / trials, 0.05, 0.015);  // binomial sd 0.005
}

TEST(DragLaw, FTestRejectsDepthDependentSlopes) {
  std::mt19937_64 rng(12);
  const DragLawTest t = test_drag_law(lines({0.2, 0.5, 0.9}, 20.0, rng));
  EXPECT_FALSE(t.parallel);
  EXPECT_LT(t.p_value, 1e-6);
  EXPECT_EQ(t.dof1, 2);
  EXPECT_EQ(t.dof2, 18 - 6);
  EXPECT_NE(t.verdict.find("not parallel"), std::string::npos);
  EXPECT_NEAR(t.lines[2].fit.slope, 0.9, 0.05);
  EXPECT_GT(t.lines[2].fit.slope_se, 0);
}

TEST(DragLaw, NeedsTwoDepthsWithThreeRuns) {
  std::mt19937_64 rng(13);
  auto p = lines({0.5}, 1.0, rng);
  EXPECT_THROW(test_drag_law(p), std::invalid_argument);
}
