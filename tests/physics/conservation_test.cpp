// Conservation laws of the integrator.
// - Energy, gamma = 0 and mu = 0 (friction=false): velocity Verlet is symplectic, its
//   energy error during a contact oscillates with amplitude O(dt^2); the Hooke force is
//   continuous at touch (only its derivative jumps), so each collision leaves an O(dt^3)
//   residual whose sign depends on where the touch falls between steps.
// - Momentum, periodic sides, no gravity, far above the wall: forces come in exact +-
//   pairs (the gather subtracts the stored pair force), so the total momentum is constant
//   to round-off even with friction and rotation on.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "sim/derived_parameters.hpp"
#include "tests/physics/physics_helpers.hpp"

using namespace crater;
using namespace crater::physics;

namespace {

// A 2D gas embedded in 3D: grains in the plane z = 5 of a periodic 3 m x 3 m box, random
// in-plane velocities (~1 m/s), so nothing ever moves vertically (del_z = 0 exactly) and
// the wall is never reached. Bidisperse radii 0.1 / 0.14 m. spins: random 3D spins.
std::vector<Grain> planar_gas(bool spins, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Grain> g;
  const int n = 5;
  const double a = 0.6;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      Grain x;
      x.radius = (g.size() % 2) ? 0.14 : 0.1;
      x.mass = sphere_mass(x.radius);
      x.x = {(i + 0.5) * a + 0.1 * u(rng), (j + 0.5) * a + 0.1 * u(rng), 5.0};
      x.v = {u(rng), u(rng), 0.0};
      if (spins) x.w = {20 * u(rng), 20 * u(rng), 20 * u(rng)};
      g.push_back(x);
    }
  return g;
}

// A few grains on a periodic line (x) at y = 5, z = 5 with x velocities only: they collide
// head-on again and again, in a fixed order (they cannot pass), so the runs at dt and dt/2
// see the same sequence of collisions and their maximum errors can be compared.
std::vector<Grain> chain() {
  std::vector<Grain> g;
  const double r[4] = {0.1, 0.14, 0.12, 0.1}, v[4] = {0.8, -0.3, 0.5, -1.0}, x[4] = {0.3, 1.0, 1.7, 2.5};
  for (int i = 0; i < 4; ++i) {
    Grain a;
    a.radius = r[i];
    a.mass = sphere_mass(r[i]);
    a.x = {x[i], 5.0, 5.0};
    a.v = {v[i], 0.0, 0.0};
    g.push_back(a);
  }
  return g;
}

EngineConfig gas_config(double dt_fraction) {
  EngineConfig c = open_box(3, 3.0, 10.0);
  c.k_n = 2e5;
  const double m = sphere_mass(0.1);
  c.dt = hooke_collision_time(c.k_n, 0.5 * m, 0.0) / dt_fraction;
  return c;
}

double total_energy(const Engine& e) {
  const EnergyLedger l = e.energy();
  return l.kinetic_translation + l.kinetic_rotation + l.gravitational + l.elastic_normal + l.elastic_tangential;
}

// Energy errors over `time` s, sampled every step, relative to E(0): `drift` is the largest
// error at steps with no contact anywhere (what the collisions leave behind), `swing` the
// largest departure during contacts from the energy at the last contact-free step.
struct EnergyErrors {
  double total = 0, drift = 0, swing = 0, contact_fraction = 0;
};
EnergyErrors energy_errors(const std::vector<Grain>& grains, double dt_fraction, double time) {
  EngineConfig cfg = gas_config(dt_fraction);
  auto e = build(3, ContactLaw::hooke, false, cfg, grains);
  const double e0 = total_energy(*e);
  const auto steps = static_cast<std::int64_t>(std::llround(time / cfg.dt));
  EnergyErrors out;
  double free_e = e0;
  std::int64_t in_contact = 0;
  for (std::int64_t k = 0; k < steps; ++k) {
    e->advance(1);
    const EnergyLedger l = e->energy();
    const double en = l.kinetic_translation + l.kinetic_rotation + l.gravitational + l.elastic_normal + l.elastic_tangential;
    if (l.elastic_normal > 0) {
      ++in_contact;
      out.swing = std::max(out.swing, std::fabs(en - free_e) / e0);
    } else {
      free_e = en;
      out.drift = std::max(out.drift, std::fabs(en - e0) / e0);
    }
    out.total = std::max(out.total, std::fabs(en - e0) / e0);
  }
  out.contact_fraction = static_cast<double>(in_contact) / static_cast<double>(steps);
  return out;
}

// 1e5 steps at dt = t_col/50 (32 s, hundreds of collisions), the same time at t_col/100
// and t_col/200. What is checked, and why:
// - swing (the bounded Verlet oscillation, E_shadow - E = O(dt^2)): falls by 4 per halving;
//   tolerance 4 +- 0.8, because the maxima of two runs come from neighbouring, not
//   identical, collisions (measured 3.5 to 4.3).
// - drift (what each collision leaves: O(dt^3) with a sign and size set by where the touch
//   falls between two steps, so its sum over a run is irregular in dt; measured halving
//   ratios 2.6 to 8.7): over two halvings it must fall by at least 10 (dt^2 gives 16,
//   dt^3 64; measured 19 and 28). The plain maximum |E(t) - E(0)| mixes both and is
//   therefore not a clean factor 4 (measured ratios 6.9 and 2.9 for the first halving).
// - size: below 3e-3 of E(0) at t_col/50.
void check_energy_scaling(const char* name, const std::vector<Grain>& grains) {
  const double t_col = gas_config(1.0).dt;  // dt_fraction 1: dt = t_col
  const double time = 1e5 * t_col / 50;
  std::vector<EnergyErrors> r;
  for (double n : {50.0, 100.0, 200.0}) {
    r.push_back(energy_errors(grains, n, time));
    std::printf("  %s dt=t_col/%.0f: max %.3e  drift %.3e  swing %.3e  (%.1f%% of steps in contact)\n", name, n,
                r.back().total, r.back().drift, r.back().swing, 100 * r.back().contact_fraction);
  }
  std::printf("  %s swing ratios %.3f %.3f, drift ratio over two halvings %.1f, max ratio %.3f\n", name,
              r[0].swing / r[1].swing, r[1].swing / r[2].swing, r[0].drift / r[2].drift, r[0].total / r[1].total);
  EXPECT_NEAR(r[0].swing / r[1].swing, 4.0, 0.8) << name;
  EXPECT_NEAR(r[1].swing / r[2].swing, 4.0, 0.8) << name;
  EXPECT_GT(r[0].drift / r[2].drift, 10.0) << name;
  EXPECT_LT(r[0].total, 3e-3) << name;
  EXPECT_GT(r[0].contact_fraction, 0.01) << name;
}

TEST(PhysicsConservation, EnergyErrorScalesAsDtSquaredChain) { check_energy_scaling("chain", chain()); }
TEST(PhysicsConservation, EnergyErrorScalesAsDtSquaredPlanarGas) { check_energy_scaling("gas", planar_gas(false, 11)); }

// Total momentum with friction, rotation (random 3D spins) and damping on, 1e4 steps.
// Round-off only: each step adds dt/2 (F_i + F_j) with F_j = -F_i bitwise, so the error is
// the rounding of the velocity updates (~1e-16 relative per step, random walk).
TEST(PhysicsConservation, MomentumConservedToRoundOffWithFrictionAndRotation) {
  EngineConfig cfg = gas_config(50);
  cfg.k_t = cfg.k_n * 2.0 / 7.0;
  cfg.gamma_n = 50;
  cfg.gamma_t = 25;
  cfg.mu = 0.5;
  std::vector<Grain> g = planar_gas(true, 5);
  auto e = build(3, ContactLaw::hooke, true, cfg, g);
  auto momentum = [&](const State& s, double* scale) {
    std::array<double, 3> p{};
    *scale = 0;
    for (std::size_t i = 0; i < g.size(); ++i)
      for (int d = 0; d < 3; ++d) { p[d] += g[i].mass * s.v[i][d]; *scale += g[i].mass * std::fabs(s.v[i][d]); }
    return p;
  };
  double scale = 0;
  const auto p0 = momentum(read_state(*e), &scale);
  double worst = 0;
  for (int k = 0; k < 100; ++k) {
    e->advance(100);
    double s2 = 0;
    const auto p = momentum(read_state(*e), &s2);
    for (int d = 0; d < 3; ++d) worst = std::max(worst, std::fabs(p[d] - p0[d]) / scale);
  }
  const EnergyLedger l = e->energy();
  std::printf("  max |P - P0| / sum m|v| = %.2e over 1e4 steps (dissipated %.3g J, so contacts happened)\n", worst,
              l.dissipated_normal_damping + l.dissipated_tangential_damping + l.dissipated_sliding);
  EXPECT_GT(l.dissipated_sliding + l.dissipated_tangential_damping, 0.0);
  EXPECT_LT(worst, 1e-13);
}

}  // namespace
