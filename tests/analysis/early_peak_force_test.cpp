// The early-stage peak force: when the front reflected from the wall is back at the
// intruder, against the closed form for an intruder sinking at a constant speed, and the
// largest force before that.
#include "analysis/early_peak_force.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace crater::analysis;

namespace {

// The intruder's bottom at h0 until t0, then sinking at speed V; rows every dt.
void sinking(double h0, double t0, double V, double dt, std::size_t rows, std::vector<double>& t,
             std::vector<double>& h) {
  for (std::size_t i = 0; i < rows; ++i) {
    t.push_back(i * dt);
    h.push_back(t.back() < t0 ? h0 : h0 - V * (t.back() - t0));
  }
}

}  // namespace

TEST(EarlyPeakForce, ReflectedFrontMeetsASinkingIntruderAtTheClosedForm) {
  // c (t - t_a) = h0 - V (t - t0)  =>  t = (h0 + c t_a + V t0) / (c + V)
  const double h0 = 9.0, t0 = 0.01, c = 180.0, V = 25.0, t_a = t0 + h0 / c;
  std::vector<double> t, h;
  sinking(h0, t0, V, 1e-4, 2000, t, h);
  const auto back = reflected_front_return(t, h, t_a, c);
  ASSERT_TRUE(back.has_value());
  EXPECT_NEAR(*back, (h0 + c * t_a + V * t0) / (c + V), 1e-12);
  // earlier than the doubled flight time, by the intruder's own descent
  EXPECT_LT(*back, t0 + 2 * (t_a - t0));
}

TEST(EarlyPeakForce, RestingIntruderGivesTheDoubledFlightTime) {
  const double h0 = 4.0, t0 = 0.002, c = 200.0, t_a = t0 + h0 / c;
  std::vector<double> t, h;
  sinking(h0, t0, 0.0, 1e-4, 1000, t, h);
  const auto back = reflected_front_return(t, h, t_a, c);
  ASSERT_TRUE(back.has_value());
  EXPECT_NEAR(*back, t0 + 2 * (t_a - t0), 1e-12);
}

TEST(EarlyPeakForce, NoReturnWithinTheRecordAndBadSpeed) {
  std::vector<double> t, h;
  sinking(9.0, 0.0, 0.0, 1e-4, 100, t, h);  // 10 ms of record, the round trip takes 100 ms
  EXPECT_FALSE(reflected_front_return(t, h, 0.05, 180.0).has_value());
  EXPECT_THROW(reflected_front_return(t, h, 0.05, 0.0), std::invalid_argument);
}

TEST(EarlyPeakForce, LargestInWindowIgnoresTheLaterLargerPeak) {
  std::vector<double> t, f;
  for (int i = 0; i <= 100; ++i) {
    t.push_back(0.1 * i);
    // an early peak of 100 N at t = 1 s and a later one of 300 N at t = 6 s
    f.push_back(100 * std::exp(-std::pow(t.back() - 1, 2)) + 300 * std::exp(-std::pow(t.back() - 6, 2)));
  }
  const Peak early = largest_in_window(t, f, 0.0, 3.0);
  EXPECT_NEAR(early.time, 1.0, 1e-12);
  EXPECT_NEAR(early.value, 100.0, 0.01);
  const Peak all = largest_in_window(t, f, 0.0, 10.0);
  EXPECT_NEAR(all.time, 6.0, 1e-12);
  EXPECT_THROW(largest_in_window(t, f, 20.0, 30.0), std::invalid_argument);
}
