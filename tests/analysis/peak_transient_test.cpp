// The peak transient of a run and the depths past it, on a trajectory with a known
// transient: a + g = S sin^2(pi t/(2 tau)) for t < 2 tau, then c z + h V^2.
#include "analysis/peak_transient.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace crater::analysis;

namespace {

Trajectory with_transient(double v0, double S, double tau, double c, double h, double g, double sample_dt) {
  Trajectory t;
  t.label = v0;
  double z = 0, V = v0, time = 0;
  const int sub = 100;
  const double dt = sample_dt / sub;
  auto a_plus_g = [&](double tt, double zz, double VV) {
    const double bump = tt < 2 * tau ? S * std::pow(std::sin(M_PI * tt / (2 * tau)), 2) : 0.0;
    return bump + c * zz + h * VV * VV;
  };
  for (int step = 0; V > 0.05 * v0 && time < 2.0; ++step) {
    if (step % sub == 0) {
      t.time.push_back(time);
      t.depth.push_back(z);
      t.velocity.push_back(-V);
    }
    const double acc = g - a_plus_g(time, z, V);  // dV/dt
    const double zm = z + 0.5 * dt * V, Vm = V + 0.5 * dt * acc;
    z += dt * Vm;
    V += dt * (g - a_plus_g(time + 0.5 * dt, zm, Vm));
    time += dt;
  }
  return t;
}

}  // namespace

TEST(PeakTransient, EndsOnTheFallingSideOfTheSpike) {
  // the spike dominates (S = 2e4 against c z + h V^2 < 2e3): a + g peaks at t = tau and is
  // below half the peak from t = tau + tau/2 on (sin^2 = 1/2 at 3 tau/2); the falling
  // h V^2 moves both by about 2% of tau
  const double tau = 2e-3, S = 2e4, g = 9.8;
  const Trajectory run = with_transient(60, S, tau, 300, 0.4, g, 1e-5);
  const PeakTransient t = peak_transient(run, g, 0, 0.5);
  EXPECT_NEAR(t.peak_time, tau, 0.05 * tau);
  EXPECT_NEAR(t.peak_a_plus_g, S + 300 * 60 * tau + 0.4 * 3000, 0.05 * S);
  EXPECT_TRUE(t.ended);
  EXPECT_NEAR(t.end_time, 1.5 * tau, 0.05 * tau);
  EXPECT_NEAR(t.end_depth, run.depth[static_cast<std::size_t>(std::lround(t.end_time / 1e-5))], 1e-9);
  EXPECT_DOUBLE_EQ(t.final_depth, run.depth.back());
  EXPECT_THROW(peak_transient(run, g, 0, 1.5), std::invalid_argument);
}

TEST(PeakTransient, DepthsPastEveryTransient) {
  PeakTransient a, b, never;
  a.ended = b.ended = true;
  a.end_depth = 0.1;
  a.final_depth = 2.0;
  b.end_depth = 0.3;
  b.final_depth = 1.3;
  never.end_depth = 5.0;  // its transient never ended: it sets no bound
  never.final_depth = 0.2;
  const auto d = depths_past_transients({a, b, never}, 4);
  ASSERT_EQ(d.size(), 4u);
  EXPECT_NEAR(d.front(), 0.3 + 0.2 * 1.0, 1e-12);  // z_t = 0.3, z_f = 1.3
  EXPECT_NEAR(d.back(), 0.3 + 0.8 * 1.0, 1e-12);
  b.final_depth = 0.25;  // shallower than a transient depth: nothing qualifies
  EXPECT_TRUE(depths_past_transients({a, b}, 4).empty());
}
