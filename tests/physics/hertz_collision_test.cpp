// Hertz (gran/hertz/history, fix wall/gran hertz) head-on elastic collisions against Hertz
// theory. The engine's normal force is k_n sqrt(delta R_eff) delta, so energy conservation
// gives 1/2 m_eff v^2 = 2/5 k_n sqrt(R_eff) delta_max^(5/2):
//   delta_max = (5 m_eff v^2 / (4 k_n sqrt(R_eff)))^(2/5),
//   t_col = 2 (delta_max / v) int_0^1 dx / sqrt(1 - x^(5/2)) = 2.9432 delta_max / v
// (the integral is (2/5) B(2/5, 1/2), exactly 0.8 Gamma(2/5) sqrt(pi) / Gamma(9/10) for the
// factor). gamma_n = 0: there is no damping, and the force (and its derivative) vanish at
// touch, so velocity Verlet is second order here and the errors at dt = t_col/50 are of the
// order (pi/50)^2/24 = 2e-4; the tolerance is the 1% asked of the engine, the printed
// numbers show the margin.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "sim/two_grain_collision.hpp"
#include "tests/physics/physics_helpers.hpp"

using namespace crater;
using namespace crater::physics;

namespace {

const double kHertzFactor = 0.8 * std::tgamma(0.4) * std::sqrt(M_PI) / std::tgamma(0.9);

struct HertzCase {
  const char* name;
  double r1, r2;  // r2 = 0: the wall
  double speed;
};

void check_hertz(const HertzCase& c, double steps_per_tcol, double tol, double* t_err = nullptr) {
  const double kn = 1e9;  // Pa: delta_max / R about 1% at 1 m/s
  const double m1 = sphere_mass(c.r1), m2 = c.r2 > 0 ? sphere_mass(c.r2) : 0.0;
  const double meff = c.r2 > 0 ? m1 * m2 / (m1 + m2) : m1;
  const double reff = c.r2 > 0 ? c.r1 * c.r2 / (c.r1 + c.r2) : c.r1;
  const double dmax = std::pow(5.0 * meff * c.speed * c.speed / (4.0 * kn * std::sqrt(reff)), 0.4);
  const double tcol = kHertzFactor * dmax / c.speed;
  ImpactSpec s;
  s.law = ContactLaw::hertz;
  s.cfg.k_n = kn;
  s.cfg.dt = tcol / steps_per_tcol;
  s.radius1 = c.r1; s.mass1 = m1; s.radius2 = c.r2; s.mass2 = m2;
  s.speed = c.speed;
  ImpactResult r = run_impact(s);
  ASSERT_TRUE(r.record.separated);
  const double et = r.record.duration() / tcol - 1, ed = r.record.peak_overlap / dmax - 1;
  std::printf("  %-12s v=%5.2f dt=t_col/%-4.0f t_col %.6e (err %+.2e)  delta_max %.6e (err %+.2e)  e-1 %+.1e\n",
              c.name, c.speed, steps_per_tcol, r.record.duration(), et, r.record.peak_overlap, ed,
              r.restitution - 1);
  EXPECT_LT(std::fabs(et), tol) << c.name;
  EXPECT_LT(std::fabs(ed), tol) << c.name;
  EXPECT_LT(std::fabs(r.restitution - 1), tol) << c.name;
  if (t_err) *t_err = std::fabs(et);
}

TEST(PhysicsHertzCollision, PairAndWallMatchHertzTheory) {
  for (HertzCase c : {HertzCase{"pair", 0.1, 0.1, 1.0}, HertzCase{"wall", 0.1, 0.0, 1.0},
                      HertzCase{"pair unequal", 0.1, 0.25, 1.0}, HertzCase{"wall unequal", 0.25, 0.0, 1.0}})
    check_hertz(c, 50, 0.01);
}

// The Hertz law's collision time depends on speed, t_col ~ v^(-1/5): three speeds over two
// decades, each at dt = t_col(v)/50.
TEST(PhysicsHertzCollision, SpeedDependenceOfCollisionTime) {
  for (double v : {0.1, 1.0, 10.0}) check_hertz(HertzCase{"pair", 0.1, 0.1, v}, 50, 0.01);
}

// Undamped Hertz is integrated at second order: the t_col error falls by about 4 per
// halving of dt (fitted slope 2 +- 0.3 over dt = t_col/{25,50,100,200}).
TEST(PhysicsHertzCollision, SecondOrderConvergence) {
  std::vector<double> n = {25, 50, 100, 200}, err(4), dts(4);
  for (int k = 0; k < 4; ++k) {
    check_hertz(HertzCase{"pair", 0.1, 0.1, 1.0}, n[k], 0.01, &err[k]);
    dts[k] = 1.0 / n[k];
  }
  const double slope = log_log_slope(dts, err);
  std::printf("  t_col error slope %.3f\n", slope);
  EXPECT_NEAR(slope, 2.0, 0.3);
}

// Damped Hertz (gamma_n = 1e4 1/(s m): e about 0.9 at 1 m/s) against the finely integrated
// two-grain collision (two_grain_collision.hpp): LAMMPS's half-step dashpot is first order
// in dt (t_col error 9.3e-4 at t_col/50, fitted order 1.17), dashpot = "full_step" second
// order (1.7e-4, order 2.04) and within 1e-3 in t_col and e at dt = t_col/50.
TEST(PhysicsHertzCollision, DampedFullStepDashpotSecondOrder) {
  const double kn = 1e9, gn = 1e4, r = 0.1, m = sphere_mass(r), meff = 0.5 * m, reff = 0.5 * r;
  const CollisionResult ref = simulate_head_on({ContactLaw::hertz, kn, gn, false}, meff, reff, 1.0);
  double half_step_t_err = 0;
  for (bool full : {false, true}) {
    std::vector<double> dts, et, ee;
    for (double n : {25.0, 50.0, 100.0, 200.0}) {
      ImpactSpec s;
      s.law = ContactLaw::hertz;
      s.cfg.k_n = kn;
      s.cfg.gamma_n = gn;
      s.cfg.dt = ref.contact_time / n;
      s.cfg.full_step_dashpot = full;
      s.radius1 = r; s.mass1 = m; s.radius2 = r; s.mass2 = m;
      s.speed = 1.0;
      const ImpactResult res = run_impact(s);
      dts.push_back(s.cfg.dt);
      et.push_back(std::fabs(res.record.duration() / ref.contact_time - 1));
      ee.push_back(std::fabs(res.restitution / ref.restitution - 1));
      std::printf("  %s dashpot dt=t_col/%-3.0f: t_col err %.3e, e err %.3e (e = %.5f, reference %.5f)\n",
                  full ? "full-step" : "half-step", n, et.back(), ee.back(), res.restitution, ref.restitution);
    }
    const double st = log_log_slope(dts, et);
    std::printf("  %s: t_col error slope %.3f\n", full ? "full-step" : "half-step", st);
    // (the e errors reach a floor of about 2e-5 at t_col/200, the measurement's: the e
    // order is checked as the fall from t_col/25 to t_col/50)
    if (full) {
      EXPECT_LT(et[1], 1e-3);
      EXPECT_LT(ee[1], 1e-3);
      EXPECT_NEAR(st, 2.0, 0.3);
      EXPECT_GT(ee[0] / ee[1], 3.0);
      half_step_t_err /= et[1];
    } else {
      EXPECT_NEAR(st, 1.0, 0.3);
      half_step_t_err = et[1];
    }
  }
  // at t_col/50 the full-step t_col error is several times smaller (measured 9.3e-4 and 1.7e-4)
  EXPECT_GT(half_step_t_err, 4.0);
}

}  // namespace
