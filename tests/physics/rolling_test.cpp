// A grain launched along the wall at v0 with no spin slides, friction brakes it and spins
// it up, and it ends rolling. Friction is the only horizontal force and acts at the contact
// point with the lever arm R (the engine, like LAMMPS, uses the full radius), so
// m v + (I/R) w is conserved; rolling means v = w R; hence
//   v_final = v0 / (1 + I/(m R^2)):  5/7 v0 for a sphere (0.4), 2/3 v0 for a disc (0.5).
// The tolerance asked for is 1%. The integrator conserves m v + I w / R to round-off (the
// same F_t kicks v and w; checked at 1e-12 of m v0), and after 0.6 s the damped tangential
// spring has relaxed, so the residual slip and the final speed are checked at 1e-8
// (measured about 1e-12).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "tests/physics/physics_helpers.hpp"

using namespace crater;
using namespace crater::physics;

namespace {

void roll(int dim, double inertia_factor, double expected_ratio) {
  const double v0 = 1.0;
  const SlidingGrain sg = sliding_grain(dim, inertia_factor, v0);
  const EngineConfig& cfg = sg.cfg;
  const double r = sg.grain.radius, m = sg.grain.mass;
  auto e = build(dim, ContactLaw::hooke, true, cfg, {sg.grain});
  // sliding lasts (v0 - v_f) / (mu g) = 0.06 s; run 0.6 s to let the spring relax
  const auto steps = static_cast<std::int64_t>(0.6 / cfg.dt);
  const double I = inertia_factor * m * r * r;
  // spin about z in 2D; about y in 3D (rolling along +x on a floor below: w_y > 0)
  const int ax = dim == 2 ? 2 : 1;
  const double sign = dim == 2 ? -1.0 : 1.0;  // 2D: rolling along +x has w_z < 0
  auto invariant = [&](const State& s) { return m * s.v[0][0] + sign * I * s.w[0][ax] / r; };
  const double l0 = invariant(read_state(*e));
  double worst_inv = 0;
  for (std::int64_t k = 0; k < steps; k += 100) {
    e->advance(100);
    worst_inv = std::max(worst_inv, std::fabs(invariant(read_state(*e)) - l0) / (m * v0));
  }
  const State s = read_state(*e);
  const double v = s.v[0][0], wr = sign * s.w[0][ax] * r;
  std::printf("  %dD factor %.1f: v/v0 = %.8f (expected %.8f, rel err %+.2e), slip (v - wR)/v0 = %+.2e, "
              "invariant drift %.1e\n",
              dim, inertia_factor, v / v0, expected_ratio, v / v0 / expected_ratio - 1, (v - wr) / v0, worst_inv);
  EXPECT_NEAR(v / v0 / expected_ratio, 1.0, 0.01);
  EXPECT_NEAR(v / v0 / expected_ratio, 1.0, 1e-8);
  EXPECT_LT(std::fabs(v - wr), 1e-8 * v0);
  EXPECT_LT(worst_inv, 1e-12);
}

TEST(PhysicsRolling, SphereIn2DEndsAtFiveSevenths) { roll(2, 0.4, 5.0 / 7.0); }
TEST(PhysicsRolling, DiscIn2DEndsAtTwoThirds) { roll(2, 0.5, 2.0 / 3.0); }
TEST(PhysicsRolling, SphereIn3DEndsAtFiveSevenths) { roll(3, 0.4, 5.0 / 7.0); }

}  // namespace
