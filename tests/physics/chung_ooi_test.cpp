// The eight benchmark tests of Chung & Ooi (2011), "Benchmark tests for verifying discrete
// element modelling codes at particle impact level", Granular Matter 13:643, numbered as in
// the paper, each against the analytic result that holds for these contact laws:
//   1 elastic normal impact of two identical spheres     Hertz t_col, delta_max; Hooke t_col
//   2 elastic normal impact of a sphere with a plane     the same with m_eff = m, R_eff = R
//   3 normal sphere-plane impact, different restitution  measured e against the set e
//   4 oblique sphere-plane impact, constant speed, varying incident angle
//   5 oblique sphere-plane impact, constant normal speed, varying tangential speed
//   6 sphere-plane impact, constant normal speed, varying spin
//   7 two identical spheres, constant normal speed, varying spins
//   8 two different spheres, constant normal speed, varying tangential speed
// Tests 4-8: impulse analysis with Coulomb friction, I = 2/5 m R^2 for every sphere, normal
// impulse P_n = m_eff (1 + e) v_n (e the measured normal restitution), normal n fixed. The
// slip velocity of the contact point u = v_t - (R_i w_i + R_j w_j) x n changes by
// -7/2 P_t / m_eff per tangential impulse P_t (for a pair as for a sphere on the plane).
// - Gross sliding, the limit asked for: P_t = mu P_n opposite u0, so
//   Delta v_i = -mu P_n u^ / m_i, Delta w_i = -R_i n x (-mu P_n u^) / I_i
//   (sphere on a plane: Delta v_t = mu (1+e) v_n, w R = 5/2 mu (1+e) v_n).
// - Where it starts. The rigid-body analysis slides throughout iff |u0| >= 7/2 mu (1+e) v_n
//   (tan theta = 3.5 mu (1+e) without spin). The engine's contact is compliant: with
//   k_t/k_n = 2/7 the tangential oscillator (mass m_eff/3.5, stiffness k_t) has the normal
//   frequency, so for an undamped contact F_t/F_n = |u0|/(3.5 v_n) stays constant while it
//   sticks, and sliding, once started, lasts to the end iff it started (the spring must
//   shorten at mu dF_n/dt / k_t = 3.5 mu v_n cos(w t), the slip supplies
//   |u0| - 3.5 mu v_n (1 - cos(w t))). So the gross-sliding threshold of this model is
//   psi = |u0| / (3.5 mu v_n) = 1, i.e. tan theta = 3.5 mu, not 3.5 mu (1+e); below it the
//   contact sticks throughout and reverses the slip exactly (P_t = 4/7 m_eff |u0|). For
//   gamma_n = gamma_t = 0 the whole curve P_t = m_eff min(4/7 |u0|, 2 mu v_n) is therefore
//   analytic and is checked away from psi = 1; with damping (e = 0.9) only the
//   gross-sliding limit is (psi >= 1.2 (1+e), deep in the regime of both analyses), and
//   below the threshold P_t < mu P_n is checked.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "sim/derived_parameters.hpp"
#include "tests/physics/physics_helpers.hpp"

using namespace crater;
using namespace crater::physics;

namespace {

using Vec = std::array<double, 3>;
Vec sub(const Vec& a, const Vec& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec scale(double s, const Vec& a) { return {s * a[0], s * a[1], s * a[2]}; }
Vec cross(const Vec& a, const Vec& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double norm(const Vec& a) { return std::sqrt(dot(a, a)); }

constexpr double kKn = 2e5, kMu = 0.3, kE = 0.9;

// Hooke law with friction, k_t = 2/7 k_n; gamma_n for e (0.9 or 1 = undamped) of the pair
// or of the grain on the wall, gamma_t = gamma_n / 2.
ImpactSpec oblique_spec(double r1, double r2, double e = kE, double dt_fraction = 100) {
  ImpactSpec s;
  s.friction = true;
  s.radius1 = r1; s.mass1 = sphere_mass(r1);
  s.radius2 = r2; s.mass2 = r2 > 0 ? sphere_mass(r2) : 0.0;
  const double meff = r2 > 0 ? s.mass1 * s.mass2 / (s.mass1 + s.mass2) : s.mass1;
  set_hooke_contact(s.cfg, meff, e, kMu, dt_fraction);  // k_n = kKn
  return s;
}

struct Oblique {
  double psi = 0;            // |u0| / (3.5 mu v_n): 1 is the threshold of the compliant model
  double impulse_ratio = 0;  // |P_t| / (mu P_n) measured on body 1
  double dv_err = 0, dw_err = 0;  // relative errors against the prediction (both bodies)
  double e = 0;
};

// Runs the impact and compares with the impulse analysis (header): `elastic` predicts the
// whole curve, otherwise gross sliding.
Oblique oblique(const ImpactSpec& s, bool elastic) {
  ImpactResult r = run_impact(s);
  EXPECT_TRUE(r.record.separated);
  const bool wall = s.radius2 == 0;
  const Vec n = r.normal;
  const State& b = r.record.before;
  const State& a = r.record.after;
  const double m1 = s.mass1, m2 = s.mass2;
  const double meff = wall ? m1 : m1 * m2 / (m1 + m2);
  const Vec zero{};
  const Vec v2 = wall ? zero : b.v[1], w2 = wall ? zero : b.w[1];
  const Vec vr = sub(b.v[0], v2);
  const double vn = -dot(vr, n);
  Vec wsum = scale(s.radius1, b.w[0]);
  if (!wall) for (int d = 0; d < 3; ++d) wsum[d] += s.radius2 * w2[d];
  const Vec u0 = sub(sub(vr, scale(dot(vr, n), n)), cross(wsum, n));
  Oblique o;
  o.e = r.restitution;
  const double pn = meff * (1 + o.e) * vn;
  o.psi = norm(u0) / (3.5 * kMu * vn);
  const double pt = elastic ? std::min(meff * 2.0 * norm(u0) / 3.5, kMu * pn) : kMu * pn;
  const Vec jt = scale(-pt / norm(u0), u0);  // tangential impulse on body 1
  const Vec dv1 = sub(a.v[0], b.v[0]);
  const Vec dv1_t = sub(dv1, scale(dot(dv1, n), n));
  o.impulse_ratio = m1 * norm(dv1_t) / (kMu * pn);
  // body k takes the impulse sign * jt at the lever arm lever * n from its centre
  auto errors = [&](int k, double m, double sign, double lever) {
    const Vec dv = sub(a.v[k], b.v[k]);
    const Vec dv_t = sub(dv, scale(dot(dv, n), n));
    const Vec dv_pred = scale(sign / m, jt);
    const double inertia = 0.4 * m * lever * lever;
    const Vec dw_pred = scale(sign * lever / inertia, cross(n, jt));
    o.dv_err = std::max(o.dv_err, norm(sub(dv_t, dv_pred)) / norm(dv_pred));
    o.dw_err = std::max(o.dw_err, norm(sub(sub(a.w[k], b.w[k]), dw_pred)) / norm(dw_pred));
  };
  errors(0, m1, 1.0, -s.radius1);                // contact point at r_1 - R_1 n
  if (!wall) errors(1, m2, -1.0, s.radius2);     // at r_2 + R_2 n, the opposite impulse
  return o;
}

// Tolerances. Undamped, away from the threshold (|psi - 1| > 0.05): 3e-3, the size of
// Verlet's O(dt^2) error at dt = t_col/100 plus, for pairs, the turn of the line of centres
// (see tests 7, 8). Damped, gross sliding (psi >= 1.2 (1+e)): 1%;
// the measured 0.22% for Hooke is LAMMPS's unclipped normal force: during the short
// attractive end of the contact |F_n| still feeds the Coulomb limit, so P_t = mu int |F_n|
// slightly exceeds mu P_n. Damped, 1.1 <= psi < 1.2 (1+e), below the rigid threshold: P_t =
// mu P_n within 0.5% (sliding throughout, as the compliant analysis says). Damped, below the
// threshold (psi <= 0.9): P_t < 0.97 mu P_n.
void check_regimes(const char* name, const std::vector<Oblique>& cases, bool elastic) {
  for (const Oblique& o : cases) {
    std::printf("  %s %s: psi %.3f  P_t/(mu P_n) %.4f  dv err %.2e  dw err %.2e  e %.4f\n", name,
                elastic ? "undamped" : "e=0.9", o.psi, o.impulse_ratio, o.dv_err, o.dw_err, o.e);
    if (elastic) {
      if (std::fabs(o.psi - 1) < 0.05) continue;
      EXPECT_LT(o.dv_err, 3e-3) << name << " psi " << o.psi;
      EXPECT_LT(o.dw_err, 3e-3) << name << " psi " << o.psi;
    } else if (o.psi >= 1.2 * (1 + o.e)) {
      EXPECT_LT(o.dv_err, 0.01) << name << " psi " << o.psi;
      EXPECT_LT(o.dw_err, 0.01) << name << " psi " << o.psi;
      EXPECT_NEAR(o.impulse_ratio, 1.0, 0.01);
    } else if (o.psi >= 1.1) {
      // between the compliant and the rigid thresholds: already sliding throughout
      EXPECT_NEAR(o.impulse_ratio, 1.0, 0.005) << name << " psi " << o.psi;
    } else if (o.psi <= 0.9) {
      EXPECT_LT(o.impulse_ratio, 0.97) << name << " psi " << o.psi;
    }
  }
}

// Both variants (undamped: the whole curve; e = 0.9: gross sliding) over a parameter list.
template <class Make>
void sweep_both(const char* name, const std::vector<double>& params, Make make) {
  for (bool elastic : {true, false}) {
    std::vector<Oblique> out;
    for (double p : params) out.push_back(oblique(make(p, elastic ? 1.0 : kE), elastic));
    check_regimes(name, out, elastic);
    if (elastic) {  // the threshold is crossed within the sweep: both regimes are exercised
      bool below = false, above = false;
      for (const Oblique& o : out) { below |= o.psi < 0.95; above |= o.psi > 1.05; }
      EXPECT_TRUE(below && above) << name;
    }
  }
}

// --- 1, 2: elastic normal impacts -------------------------------------------------------

double hertz_factor() { return 0.8 * std::tgamma(0.4) * std::sqrt(M_PI) / std::tgamma(0.9); }

// Hertz theory (see hertz_collision_test.cpp for the derivation) and the undamped Hooke
// t_col = pi sqrt(m_eff/k_n), delta_max = v sqrt(m_eff/k_n); at dt = t_col/50 Verlet's
// error is about 2e-4, the tolerance 1e-3.
void elastic_normal(double r2) {
  const double r1 = 0.1, v = 1.0;
  const double m1 = sphere_mass(r1), m2 = r2 > 0 ? sphere_mass(r2) : 0.0;
  const double meff = r2 > 0 ? m1 * m2 / (m1 + m2) : m1, reff = r2 > 0 ? r1 * r2 / (r1 + r2) : r1;
  for (ContactLaw law : {ContactLaw::hertz, ContactLaw::hooke}) {
    const bool hertz = law == ContactLaw::hertz;
    const double kn = hertz ? 1e9 : kKn;
    const double dmax = hertz ? std::pow(5 * meff * v * v / (4 * kn * std::sqrt(reff)), 0.4) : v * std::sqrt(meff / kn);
    const double tcol = hertz ? hertz_factor() * dmax / v : M_PI * std::sqrt(meff / kn);
    ImpactSpec s;
    s.law = law;
    s.cfg.k_n = kn;
    s.cfg.dt = tcol / 50;
    s.radius1 = r1; s.mass1 = m1; s.radius2 = r2; s.mass2 = m2;
    s.speed = v;
    ImpactResult r = run_impact(s);
    const double et = r.record.duration() / tcol - 1, ed = r.record.peak_overlap / dmax - 1;
    std::printf("  %s %s: t_col err %+.2e  delta_max err %+.2e  e-1 %+.1e\n", hertz ? "hertz" : "hooke",
                r2 > 0 ? "pair" : "wall", et, ed, r.restitution - 1);
    EXPECT_LT(std::fabs(et), 1e-3);
    EXPECT_LT(std::fabs(ed), 1e-3);
    EXPECT_LT(std::fabs(r.restitution - 1), 1e-4);
  }
}

TEST(PhysicsChungOoi, Test1ElasticNormalImpactOfTwoIdenticalSpheres) { elastic_normal(0.1); }
TEST(PhysicsChungOoi, Test2ElasticNormalImpactOfSphereWithPlane) { elastic_normal(0.0); }

// --- 3: restitution sweep ---------------------------------------------------------------
// Hooke, gamma_n from e by the DESIGN.md formula. The half-step damping of nve/sphere
// biases e at first order in dt (hooke_collision_test.cpp); the measured leading term is
// e_meas/e - 1 = -1.6 ln^2(e) dt/t_col, so at dt = t_col/400 the bound 2 ln^2(e)/400 + 1e-5
// holds with margin for every e (0.3% at e = 0.3, 3e-5 at e = 0.9).
// Measured restitution of a sphere (r = 0.1 m) dropped on the wall at 1 m/s with gamma_n
// set for e, at dt = t_col/steps_per_tcol.
double measured_restitution(double e, double steps_per_tcol, bool full_step_dashpot) {
  const double r = 0.1, m = sphere_mass(r);
  ImpactSpec s;
  s.cfg.k_n = kKn;
  s.cfg.gamma_n = hooke_gamma_from_restitution(kKn, m, e);
  s.cfg.dt = hooke_collision_time(kKn, m, s.cfg.gamma_n) / steps_per_tcol;
  s.cfg.full_step_dashpot = full_step_dashpot;
  s.radius1 = r; s.mass1 = m; s.radius2 = 0;
  return run_impact(s).restitution;
}

TEST(PhysicsChungOoi, Test3NormalImpactWithDifferentRestitution) {
  for (double e : {0.1, 0.3, 0.5, 0.7, 0.9, 0.99}) {
    const double measured = measured_restitution(e, 400, false);
    const double rel = measured / e - 1, bound = 2 * std::log(e) * std::log(e) / 400 + 1e-5;
    std::printf("  e set %.2f measured %.6f (rel %+.2e, bound %.1e)\n", e, measured, rel, bound);
    EXPECT_LT(std::fabs(rel), bound) << "e = " << e;
  }
}

// The same sweep with [contact] dashpot = "full_step" at the default dt = t_col/50: the
// second-order scheme (hooke_collision_test.cpp) meets e within 3e-3 at every e (measured
// 1.4e-3, 2.2e-3, 1.6e-3, 8.2e-4, 2.3e-4, 2.1e-5 at e = 0.1 .. 0.99), where the
// half-step dashpot is off by -1.6 ln^2(e)/50 (17% at e = 0.1).
TEST(PhysicsChungOoi, Test3RestitutionSweepFullStepDashpot) {
  for (double e : {0.1, 0.3, 0.5, 0.7, 0.9, 0.99}) {
    const double measured = measured_restitution(e, 50, true);
    const double rel = measured / e - 1;
    std::printf("  full step, dt = t_col/50: e set %.2f measured %.6f (rel %+.2e)\n", e, measured, rel);
    EXPECT_LT(std::fabs(rel), 3e-3) << "e = " << e;
  }
}

// --- 4-6: oblique impacts on the plane (v_n about 1 m/s, mu = 0.3) ---------------------

// 4: constant speed |v| = 1 m/s, incident angle theta from the normal (tan theta = psi
// 3.5 mu: the compliant threshold is at 46.4 deg, the rigid one at 63.4 deg).
TEST(PhysicsChungOoi, Test4ObliqueSphereWallConstantSpeedVaryingAngle) {
  sweep_both("test 4", {10, 20, 30, 40, 52, 60, 65, 70, 75, 80, 85}, [](double deg, double e) {
    const double th = deg * M_PI / 180;
    ImpactSpec s = oblique_spec(0.1, 0.0, e);
    s.speed = std::cos(th);
    s.tangential = {std::sin(th), 0, 0};
    return s;
  });
}

// 5: constant normal speed 1 m/s, tangential speed swept along y. Also run with the Hertz
// law (gross-sliding limit and the stick side only: LAMMPS's Hertz shear spring scales the
// whole stored displacement by sqrt(delta R), which has no closed-form stick solution).
TEST(PhysicsChungOoi, Test5ObliqueSphereWallConstantNormalSpeedVaryingTangential) {
  sweep_both("test 5", {0.2, 0.5, 0.9, 1.2, 2.0, 4.0, 8.0}, [](double vt, double e) {
    ImpactSpec s = oblique_spec(0.1, 0.0, e);
    s.tangential = {0, vt, 0};
    return s;
  });
  std::vector<Oblique> out;
  for (double vt : {0.1, 0.3, 2.0, 4.0, 8.0}) {
    ImpactSpec s = oblique_spec(0.1, 0.0);
    s.law = ContactLaw::hertz;
    s.cfg.k_n = 1e9;  // Pa
    s.cfg.k_t = s.cfg.k_n * 2.0 / 7.0;
    s.cfg.gamma_n = 2e3;  // 1/(s m): e about 0.98 at 1 m/s
    s.cfg.gamma_t = 1e3;
    s.cfg.dt = 3e-5;  // t_col about 3.3e-3 s at 1 m/s
    s.tangential = {0, vt, 0};
    out.push_back(oblique(s, false));
  }
  check_regimes("test 5 hertz", out, false);
}

// 6: constant normal speed 1 m/s, no tangential velocity, spin about the horizontal x axis.
TEST(PhysicsChungOoi, Test6SphereWallConstantNormalSpeedVaryingSpin) {
  sweep_both("test 6", {0.2, 0.5, 0.9, 1.2, 2.5, 5.0, 10.0}, [](double wr, double e) {  // R w, m/s
    ImpactSpec s = oblique_spec(0.1, 0.0, e);
    s.w1 = {wr / 0.1, 0, 0};
    return s;
  });
}

// --- 7, 8: sphere-sphere -------------------------------------------------------------
// v_n = 0.01 m/s: the line of centres turns during the contact by v_t t_col / (R_1 + R_2);
// projected on the mean normal, the normal impulse leaks into the tangential one by a
// relative amount ~ v_n t_col / (mu (R_1 + R_2)) (independent of v_t): 2.5e-3 at 0.1 m/s,
// a few 1e-4 here; and the sweep stops at psi about 8, before the turn is a few degrees.

// 7: two identical spheres, spins about z (body 2 at -1/2 of body 1's spin).
TEST(PhysicsChungOoi, Test7TwoIdenticalSpheresVaryingSpin) {
  sweep_both("test 7", {0.002, 0.005, 0.008, 0.013, 0.03, 0.06, 0.12}, [](double wr, double e) {  // R w1, m/s
    ImpactSpec s = oblique_spec(0.1, 0.1, e);
    s.speed = 0.01;
    s.w1 = {0, 0, wr / 0.1};
    s.w2 = {0, 0, -0.5 * wr / 0.1};
    return s;
  });
}

// 8: different spheres (R 0.1 and 0.2, masses 1 : 8), tangential speed of body 1 swept;
// and the head-on t_col and e of the pair with m_eff (Hooke formula at m_eff).
TEST(PhysicsChungOoi, Test8TwoDifferentSpheresVaryingTangential) {
  sweep_both("test 8", {0.002, 0.005, 0.009, 0.012, 0.025, 0.05}, [](double vt, double e) {
    ImpactSpec s = oblique_spec(0.1, 0.2, e);
    s.speed = 0.01;
    s.tangential = {0, vt, 0};
    return s;
  });

  ImpactSpec s = oblique_spec(0.1, 0.2, kE, 400);
  s.friction = false;
  const double meff = s.mass1 * s.mass2 / (s.mass1 + s.mass2);
  const double tcol = hooke_collision_time(kKn, meff, s.cfg.gamma_n);
  ImpactResult r = run_impact(s);
  std::printf("  test 8 head-on: t_col err %+.2e  e err %+.2e\n", r.record.duration() / tcol - 1, r.restitution / kE - 1);
  // first-order half-step damping error at dt = t_col/400: about 1.5e-4 on t_col, 5e-5 on e
  EXPECT_NEAR(r.record.duration() / tcol, 1.0, 5e-4);
  EXPECT_NEAR(r.restitution / kE, 1.0, 2e-4);
}

}  // namespace
