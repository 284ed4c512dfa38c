// Stop-and-go spells: the force below the weight while moving down, timed between samples.
#include "analysis/stop_and_go.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace crater::analysis;

TEST(StopAndGo, SpellsWhereAnOscillatingForceDipsBelowTheWeight) {
  // F = W (1 + 0.5 sin(w t)) while sinking at 2 m/s: spells where sin < 0,
  // [(2k+1) pi/w, (2k+2) pi/w], k = 0, 1, 2 over three periods
  const double W = 130.0, w = 2 * M_PI * 50, dt = 1e-5;
  std::vector<double> t, z, v, f;
  for (int i = 0; i <= 6000; ++i) {
    t.push_back(i * dt);
    z.push_back(2.0 * t.back());
    v.push_back(-2.0);
    f.push_back(W * (1 + 0.5 * std::sin(w * t.back())));
  }
  const auto spells = stop_and_go_spells(t, z, v, f, W, 0.04, 0.0);
  ASSERT_EQ(spells.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    const double start = (2 * k + 1) * M_PI / w, end = (2 * k + 2) * M_PI / w;
    // linear interpolation of a sine at its zero: error ~ (w dt)^2 dt, far below 1e-7 s
    EXPECT_NEAR(spells[k].start_time, start, 1e-7) << k;
    EXPECT_NEAR(spells[k].end_time, end, 1e-7) << k;
    EXPECT_NEAR(spells[k].duration, M_PI / w, 2e-7) << k;
    EXPECT_NEAR(spells[k].start_depth, 2 * start, 1e-6) << k;
    EXPECT_NEAR(spells[k].end_depth, 2 * end, 1e-6) << k;
    EXPECT_NEAR(spells[k].lowest_force, 0.5 * W, 1e-3 * W) << k;
    EXPECT_TRUE(spells[k].ends_in_record);
  }
}

TEST(StopAndGo, EndsWhenTheIntruderSlowsBelowTheThresholdAndNotBeforeImpact) {
  // free fall before the impact at 0.1 s (no spell), then F = W/2 while V falls linearly
  // from 5 m/s: the spell ends where V crosses V_min = 1 m/s, at t = 0.1 + 4/5 * 0.2
  const double W = 100.0, dt = 1e-3;
  std::vector<double> t, z, v, f;
  for (int i = 0; i <= 400; ++i) {
    t.push_back(i * dt);
    const double s = t.back() - 0.1;
    const double V = s < 0 ? 5.0 : std::max(0.0, 5.0 - 25.0 * s);
    v.push_back(-V);
    z.push_back(t.back());
    f.push_back(s < 0 ? 0.0 : 0.5 * W);
  }
  const auto spells = stop_and_go_spells(t, z, v, f, W, 1.0, 0.1);
  ASSERT_EQ(spells.size(), 1u);
  EXPECT_NEAR(spells[0].start_time, 0.1, 1e-12);
  EXPECT_NEAR(spells[0].end_time, 0.1 + 0.16, 1e-9);
  EXPECT_TRUE(spells[0].ends_in_record);
  EXPECT_THROW(stop_and_go_spells(t, z, v, f, 0.0, 1.0, 0.1), std::invalid_argument);
}

TEST(StopAndGo, ASpellRunningAtTheEndIsMarked) {
  std::vector<double> t = {0, 1, 2, 3}, z = {0, 1, 2, 3}, v = {-1, -1, -1, -1}, f = {50, 50, 5, 5};
  const auto spells = stop_and_go_spells(t, z, v, f, 10.0, 0.0, 0.0);
  ASSERT_EQ(spells.size(), 1u);
  EXPECT_FALSE(spells[0].ends_in_record);
  EXPECT_DOUBLE_EQ(spells[0].end_time, 3.0);
  // the margin min((W - F)/W, (V - 0)/1) goes from -4 at t = 1 to 0.5 at t = 2: start at 1 + 4/4.5
  EXPECT_NEAR(spells[0].start_time, 1 + 4 / 4.5, 1e-12);
}
