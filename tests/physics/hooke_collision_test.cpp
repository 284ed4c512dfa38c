// Hooke (gran/hooke/history, fix wall/gran hooke) head-on collisions against the analytic
// solution of the linear spring-dashpot (DESIGN.md section 1):
//   t_col = pi / sqrt(k_n/m_eff - gamma_n^2/4),  e = exp(-gamma_n t_col / 2),
// m_eff = m_i m_j/(m_i+m_j) for two grains and m for a grain on the wall. Measured: t_col
// between the interpolated sign changes of the overlap, e = separation / approach speed.
//
// Convergence order. Velocity Verlet is second order for the conservative spring (gamma_n =
// 0): the collision time error is -(omega dt)^2/24 (Verlet's frequency shift). With damping,
// fix nve/sphere (and so crater) evaluates the damping force with the half-step velocity
// v(t - dt/2): the scheme solves m d'' = -k d - m gamma d'(t - dt/2), i.e. to first order
// stiffness and damping raised by the factor 1/(1 - gamma dt/2). That is a first-order
// error, so for gamma_n > 0 the error falls as dt, not dt^2 (modified-equation prediction
// for t_col: -(gamma dt/4)(w0^2 - gamma^2/2)/(w0^2 - gamma^2/4) - (w_d dt)^2/24). The
// tests below check both orders and the first-order coefficient; the damped error at
// dt = t_col/50 is about 1.2e-3 for e = 0.9, not below 1e-3.
//
// [contact] dashpot = "full_step" (full_step_dashpot.hpp) gives the dashpots the predicted
// end-of-step velocity v(t + dt/2) + dt F(t)/(2m); its error is O(dt^2) per step and the
// damped collision is second order again, within 1e-3 at dt = t_col/50.
//
// The contact onset is put half-way between two steps (initial gap = v dt (k + 1/2)): the
// damping force jumps from 0 to m gamma v at first touch, and an onset at a random phase
// adds a phase-dependent O(gamma dt) impulse error that would scatter the convergence fit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "sim/derived_parameters.hpp"
#include "sim/two_grain_collision.hpp"
#include "tests/physics/physics_helpers.hpp"

using namespace crater;
using namespace crater::physics;

namespace {

constexpr double kR = 0.1, kKn = 2e5, kSpeed = 1.0;

struct HeadOn {
  double t_col = 0, e = 0;          // measured
  double t_theory = 0, e_theory = 0;
  double gamma_n = 0, dt = 0, omega0 = 0;
  double t_err() const { return t_col / t_theory - 1; }
  double e_err() const { return e / e_theory - 1; }
};

// Head-on Hooke impact, grain-grain (along x) or grain-wall (along the vertical), with the
// restitution e_set and dt = t_col / steps_per_tcol.
HeadOn hooke_head_on(int dim, bool wall, double e_set, double steps_per_tcol, bool full_step = false,
                     bool clip = false) {
  const double m = sphere_mass(kR);
  const double meff = wall ? m : 0.5 * m;
  HeadOn h;
  h.gamma_n = e_set < 1 ? hooke_gamma_from_restitution(kKn, meff, e_set) : 0.0;
  h.t_theory = hooke_collision_time(kKn, meff, h.gamma_n);
  h.e_theory = std::exp(-h.gamma_n * h.t_theory / 2);
  h.omega0 = std::sqrt(kKn / meff);
  h.dt = h.t_theory / steps_per_tcol;
  ImpactSpec s;
  s.dim = dim;
  s.cfg.k_n = kKn;
  s.cfg.gamma_n = h.gamma_n;
  s.cfg.dt = h.dt;
  s.cfg.full_step_dashpot = full_step;
  s.cfg.clip_normal_force = clip;
  s.radius1 = kR; s.mass1 = m;
  s.radius2 = wall ? 0.0 : kR; s.mass2 = m;
  s.speed = kSpeed;
  ImpactResult r = run_impact(s);
  EXPECT_TRUE(r.record.separated);
  h.t_col = r.record.duration();
  h.e = r.restitution;
  return h;
}

const std::vector<double> kResolutions = {25, 50, 100, 200};

struct Sweep {
  std::vector<double> dt, t_err, e_err;
};
Sweep sweep(int dim, bool wall, double e_set, bool full_step = false) {
  Sweep s;
  for (double n : kResolutions) {
    HeadOn h = hooke_head_on(dim, wall, e_set, n, full_step);
    s.dt.push_back(h.dt);
    s.t_err.push_back(std::fabs(h.t_err()));
    s.e_err.push_back(std::fabs(h.e_err()));
    std::printf("  %s e=%.2f dt=t_col/%-4.0f t_col err %+.3e  e err %+.3e\n", wall ? "wall" : "pair", e_set, n,
                h.t_err(), h.e_err());
  }
  return s;
}

// gamma_n = 0: the Verlet error, second order; t_col error -(omega dt)^2/24 = -1.64e-4 at
// dt = t_col/50; the restitution of a conservative spring is 1 to O(dt^4) (the force is
// continuous at touch), so |e - 1| < 1e-5.
TEST(PhysicsHookeCollision, ElasticPairAndWallSecondOrder) {
  for (bool wall : {false, true}) {
    HeadOn h = hooke_head_on(3, wall, 1.0, 50);
    EXPECT_LT(std::fabs(h.t_err()), 1e-3) << (wall ? "wall" : "pair");
    EXPECT_NEAR(h.t_err(), -std::pow(M_PI / 50, 2) / 24, 2e-5);
    EXPECT_LT(std::fabs(h.e - 1), 1e-5);
    Sweep s = sweep(3, wall, 1.0);
    const double slope = log_log_slope(s.dt, s.t_err);
    std::printf("  %s elastic: t_col error slope %.3f\n", wall ? "wall" : "pair", slope);
    EXPECT_NEAR(slope, 2.0, 0.3);
  }
}

// e = 0.9: the first-order error of the half-step damping (see the header). Checked: the
// fitted order is 1 +- 0.3 for both t_col and e, the t_col error at dt = t_col/50 agrees
// with the modified-equation prediction within 2% (measured 0.14%: the O(dt^2) remainder), and both
// errors are below 2e-3 at dt = t_col/50 and below 3e-4 at t_col/200.
TEST(PhysicsHookeCollision, DampedPairAndWallFirstOrderFromHalfStepDamping) {
  for (bool wall : {false, true}) {
    HeadOn h = hooke_head_on(3, wall, 0.9, 50);
    const double g = h.gamma_n, w0 = h.omega0, dt = h.dt;
    const double wd2 = w0 * w0 - g * g / 4;
    const double predicted = -(g * dt / 4) * (w0 * w0 - g * g / 2) / wd2 - wd2 * dt * dt / 24;
    std::printf("  %s e=0.9 dt=t_col/50: t_col err %+.4e (predicted %+.4e), e err %+.4e\n", wall ? "wall" : "pair",
                h.t_err(), predicted, h.e_err());
    EXPECT_NEAR(h.t_err() / predicted, 1.0, 0.02);
    EXPECT_LT(std::fabs(h.t_err()), 2e-3);
    EXPECT_LT(std::fabs(h.e_err()), 2e-3);
    Sweep s = sweep(3, wall, 0.9);
    EXPECT_LT(s.t_err.back(), 3e-4);
    EXPECT_LT(s.e_err.back(), 3e-4);
    const double st = log_log_slope(s.dt, s.t_err), se = log_log_slope(s.dt, s.e_err);
    std::printf("  %s e=0.9: slopes t_col %.3f, e %.3f\n", wall ? "wall" : "pair", st, se);
    EXPECT_NEAR(st, 1.0, 0.3);
    EXPECT_NEAR(se, 1.0, 0.3);
  }
}

// e = 0.9 with the full-step dashpot: both errors below 1e-3 at dt = t_col/50 (measured
// t_col -1.6e-4, e -2.3e-4 in the pair), falling at second order (fitted 2 +- 0.3).
TEST(PhysicsHookeCollision, DampedFullStepDashpotSecondOrder) {
  for (bool wall : {false, true}) {
    HeadOn h = hooke_head_on(3, wall, 0.9, 50, true);
    std::printf("  %s e=0.9 full-step dashpot dt=t_col/50: t_col err %+.4e, e err %+.4e\n", wall ? "wall" : "pair",
                h.t_err(), h.e_err());
    EXPECT_LT(std::fabs(h.t_err()), 1e-3);
    EXPECT_LT(std::fabs(h.e_err()), 1e-3);
    Sweep s = sweep(3, wall, 0.9, true);
    const double st = log_log_slope(s.dt, s.t_err), se = log_log_slope(s.dt, s.e_err);
    std::printf("  %s e=0.9 full-step: slopes t_col %.3f, e %.3f\n", wall ? "wall" : "pair", st, se);
    EXPECT_NEAR(st, 2.0, 0.3);
    EXPECT_NEAR(se, 2.0, 0.3);
  }
}

// [contact] clip_normal_force: with e = 0.3 the damped force turns attractive before the
// overlap closes; clipped, the grains leave at the speed they have when the force reaches
// zero. Reference: the finely integrated clipped law (two_grain_collision.hpp). The
// clipped restitution is larger than the unclipped one (no attraction pulls them back).
TEST(PhysicsHookeCollision, ClippedNormalForceMatchesTheClippedLaw) {
  for (bool wall : {false, true}) {
    const double m = sphere_mass(kR), meff = wall ? m : 0.5 * m;
    NormalLaw law;
    law.k_n = kKn;
    law.gamma_n = hooke_gamma_from_restitution(kKn, meff, 0.3);
    law.clip = true;
    const CollisionResult ref = simulate_head_on(law, meff, wall ? kR : 0.5 * kR, kSpeed);
    HeadOn clipped = hooke_head_on(3, wall, 0.3, 400, true, true), free = hooke_head_on(3, wall, 0.3, 400, true);
    std::printf("  %s e=0.3 clipped: e %.5f (clipped law %.5f), unclipped %.5f\n", wall ? "wall" : "pair", clipped.e,
                ref.restitution, free.e);
    EXPECT_NEAR(clipped.e, ref.restitution, 1e-3 * ref.restitution);
    EXPECT_GT(clipped.e, free.e * 1.05);
    EXPECT_NEAR(free.e, 0.3, 1e-3);
  }
}

// The same collision in a 2D engine (spheres confined to the plane): identical numbers.
TEST(PhysicsHookeCollision, TwoDimensionalEngineAgrees) {
  for (bool wall : {false, true}) {
    HeadOn h2 = hooke_head_on(2, wall, 0.9, 50), h3 = hooke_head_on(3, wall, 0.9, 50);
    EXPECT_NEAR(h2.t_col, h3.t_col, 1e-12 * h3.t_col);
    EXPECT_NEAR(h2.e, h3.e, 1e-12);
  }
}

}  // namespace
