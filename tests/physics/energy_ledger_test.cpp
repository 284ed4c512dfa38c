// Closure of the energy ledger (EnergyLedger::total(): kinetic with velocity Verlet's
// correction, gravitational, elastic and the running totals of the dissipated energy).
// The accounting is an exact discrete balance (sim/engine_impl.hpp account_damping and
// energy(), granular_contact.hpp slide_loss): where no contact opens or closes the ledger
// closes to round-off. A normal contact that opens or closes leaves Verlet's own error of
// the spring, 1/2 k delta^2 against the trapezoid work of the first and last contact step,
// O((omega dt)^2) of the collision energy: over a whole impact run the ledger closes to the
// integration error of the same run without friction and damping.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "sim/derived_parameters.hpp"
#include "tests/physics/physics_helpers.hpp"

using namespace crater;
using namespace crater::physics;

namespace {

// Largest |total - E0| / E0 over `steps` steps sampled every `every` steps.
double max_ledger_error(Engine& e, double e0, std::int64_t steps, std::int64_t every) {
  double worst = 0;
  for (std::int64_t k = 0; k < steps; k += every) {
    e.advance(every);
    worst = std::max(worst, std::fabs(e.energy().total() - e0) / e0);
  }
  return worst;
}

// A grain sliding on the wall under gravity until it rolls (rolling_test.cpp): the normal
// contact never opens, the tangential spring goes through Coulomb sliding, the rewind and
// the damped relaxation. E0 = kinetic + gravitational (height above the wall) + elastic.
// Closure to 1e-12 (measured 4e-15): every joule of the sliding loss (1.48 J in 3D, the
// kinetic energy lost, 2/7 of 1/2 m v0^2) is accounted. The former accounting (slide_loss
// 1/2 k (|s_pre|^2 - |s_post|^2) and the dashpot charged at the half-step velocity) was
// off by 7e-3 of E0 here.
TEST(PhysicsEnergyLedger, SlidingToRollingClosesToRoundOff) {
  for (int dim : {2, 3}) {
    // in 2D some spin against the motion, to slide longer
    const SlidingGrain sg = sliding_grain(dim, 0.4, 1.0, dim == 2 ? 3.0 : 0.0);
    auto e = build(dim, ContactLaw::hooke, true, sg.cfg, {sg.grain});
    const EngineConfig& cfg = sg.cfg;
    const double e0 = e->energy().total();
    const double err = max_ledger_error(*e, e0, static_cast<std::int64_t>(0.6 / cfg.dt), 10);
    const EnergyLedger l = e->energy();
    std::printf("  %dD sliding: max |total - E0|/E0 = %.2e (sliding loss %.4f J, damping %.4f + %.4f J, E0 %.4f J)\n",
                dim, err, l.dissipated_sliding, l.dissipated_normal_damping, l.dissipated_tangential_damping, e0);
    EXPECT_GT(l.dissipated_sliding, 0.01 * e0);
    EXPECT_LT(err, 1e-12);
  }
}

// Damped oblique impacts on the wall (Chung & Ooi test 4 geometry: sticking at 20 deg, the
// threshold region at 45, gross sliding at 80), Hooke, e = 0.9, g = 0, dt = t_col/100.
// The ledger closes to round-off (measured 1e-15 of E0; before the accounting of Verlet's
// spring error it was 4.4e-5, and 2e-3 before the exact dashpot accounting). Verlet's error
// itself is the integration_loss channel: 1/2 k delta^2 against the trapezoid work of the
// first and last contact steps, O((omega dt)^2) of the impact energy, so it falls by 4 per
// halving of dt; the wall's normal is fixed, so friction does not change it.
struct ObliqueImpact {
  double closure, integration_loss;
};
ObliqueImpact oblique_impact(double deg, bool friction, double steps_per_tcol) {
  const double th = deg * M_PI / 180, r = 0.1, m = sphere_mass(r);
  EngineConfig cfg = open_box(3, 10.0, 10.0);
  set_hooke_contact(cfg, m, 0.9, 0.3, steps_per_tcol);
  Grain a{r, m};
  a.x = {5.0, 5.0, r + std::cos(th) * cfg.dt * 10.5};
  a.v = {std::sin(th), 0.0, -std::cos(th)};
  auto e = build(3, ContactLaw::hooke, friction, cfg, {a});
  const double e0 = e->energy().total();
  e->advance(static_cast<std::int64_t>(2 * steps_per_tcol));  // the contact lasts steps_per_tcol steps
  const EnergyLedger l = e->energy();
  return {(l.total() - e0) / e0, l.integration_loss / e0};
}

TEST(PhysicsEnergyLedger, ObliqueImpactsCloseToRoundOff) {
  for (double deg : {20.0, 45.0, 80.0}) {
    const ObliqueImpact with = oblique_impact(deg, true, 100);
    const ObliqueImpact without = oblique_impact(deg, false, 100);
    const ObliqueImpact finer = oblique_impact(deg, true, 200);
    std::printf("  %2.0f deg: (total - E0)/E0 after the impact %+.3e (without friction %+.3e, at dt/2 %+.3e); "
                "integration loss %+.3e of E0, at dt/2 %+.3e (ratio %.2f)\n",
                deg, with.closure, without.closure, finer.closure, with.integration_loss, finer.integration_loss,
                with.integration_loss / finer.integration_loss);
    EXPECT_LT(std::fabs(with.closure), 1e-12) << deg << " deg";
    EXPECT_LT(std::fabs(without.closure), 1e-12) << deg << " deg";
    EXPECT_LT(std::fabs(finer.closure), 1e-12) << deg << " deg";
    EXPECT_GT(std::fabs(with.integration_loss), 1e-6) << deg << " deg: the channel holds Verlet's error";
    EXPECT_NEAR(with.integration_loss / finer.integration_loss, 4.0, 1.0) << deg << " deg";
    EXPECT_NEAR(with.integration_loss, without.integration_loss, 1e-12) << deg << " deg";
  }
}

// The run of the issue: 300 bidisperse grains (2D, 10 columns x 30 layers) collapse onto
// the wall under gravity, friction on (mu 0.5, e 0.9), for 1 s; then an intruder (R 0.5 m,
// 5 m/s down) is added with add_intruder and falls into them for 0.3 s. The issue target is
// 1e-6 of the initial energy. Measured at dt = t_col/50, max over samples every 50 steps,
// relative to the total at t = 0 (collapse) and just after add_intruder (impact):
//   friction and damping   collapse 2.0e-13, impact 1.2e-14 (dt/2: 4.4e-13, 6.8e-14)
//   neither                collapse 2.1e-13, impact 1.6e-14
//   damping only           collapse 2.7e-13, impact 2.7e-14
//   friction only          collapse 2.3e-13, impact 2.8e-14
// History of this test: 2.5e-3 and 8.8e-4 before the exact dashpot accounting (first order
// in dt); 6.1e-5 and 7.7e-6 before Verlet's spring error had its channel
// (integration_loss); 4.2e-6 and 1.9e-7 while the sliding channel was charged by a
// per-step formula along the current tangent plane (the shear force does its work along
// the previous one when the normal turns) and add_intruder dropped the pending dashpot
// halves. Asserted: round-off (1e-11) in all four.
struct ColumnRun {
  double settle_error = 0, impact_error = 0;
  EnergyLedger end;
  double map_sum = 0;  // J: the per-grain dissipation map summed over grains and intruder
};
ColumnRun column_run(bool friction, double gamma_scale, double dt_scale, bool full_step_dashpot = false) {
  const int cols = 10, layers = 30;
  EngineConfig cfg = column_config(2, cols, layers);
  cfg.full_step_dashpot = full_step_dashpot;
  cfg.gamma_n *= gamma_scale;
  cfg.gamma_t *= gamma_scale;
  cfg.dt *= dt_scale;
  auto e = build(2, ContactLaw::hooke, friction, cfg, column(2, cols, layers));
  ColumnRun out;
  const double e0 = e->energy().total();
  out.settle_error = max_ledger_error(*e, e0, static_cast<std::int64_t>(1.0 / cfg.dt), 50);
  Snapshot s;
  e->snapshot(SnapshotFields{}, s);
  double top = 0;
  for (std::size_t i = 0; i < s.particle_count(); ++i) top = std::max(top, s.position[3 * i + 1] + s.radius[i]);
  e->add_intruder(0.5, sphere_mass(0.5, 32.0), {cols * 0.15, top + 0.6, 0.0}, {0.0, -5.0, 0.0});
  const double e1 = e->energy().total();
  out.impact_error = max_ledger_error(*e, e1, static_cast<std::int64_t>(0.3 / cfg.dt), 50);
  out.end = e->energy();
  SnapshotFields map;
  map.dissipation = true;
  Snapshot m;
  e->snapshot(map, m);
  for (double d : m.dissipated) out.map_sum += d;
  return out;
}

TEST(PhysicsEnergyLedger, ColumnWithIntruderCloses) {
  const ColumnRun full = column_run(true, 1.0, 1.0);
  const ColumnRun half = column_run(true, 1.0, 0.5);
  const ColumnRun elastic = column_run(false, 0.0, 1.0);
  const ColumnRun damped = column_run(false, 1.0, 1.0);
  const ColumnRun frictional = column_run(true, 0.0, 1.0);
  // [contact] dashpot = "full_step": the dashpots see other velocities, the accounting is the same
  const ColumnRun full_step = column_run(true, 1.0, 1.0, true);
  std::printf("  full-step dashpot, friction+damping: settle %.2e, impact %.2e\n", full_step.settle_error,
              full_step.impact_error);
  std::printf("  damping only: settle %.2e, impact %.2e; friction only: settle %.2e, impact %.2e\n",
              damped.settle_error, damped.impact_error, frictional.settle_error, frictional.impact_error);
  std::printf("  friction+damping dt=t_col/50: settle %.2e, impact %.2e; dt/2: settle %.2e, impact %.2e\n",
              full.settle_error, full.impact_error, half.settle_error, half.impact_error);
  std::printf("  frictionless undamped dt=t_col/50 (integration error alone): settle %.2e, impact %.2e\n",
              elastic.settle_error, elastic.impact_error);
  std::printf("  dissipated by the end: normal %.1f J, tangential %.1f J, sliding %.1f J\n",
              full.end.dissipated_normal_damping, full.end.dissipated_tangential_damping, full.end.dissipated_sliding);
  EXPECT_GT(full.end.dissipated_sliding, 100.0);  // every channel is exercised
  // The per-grain map holds the same energy as the channels (its sliding share is the
  // per-step formula, O(dt) from the channel; the dashpots' is charged identically; the
  // pending halves of the last step are in the channels, not the map): within 1e-3
  // (measured 8e-6 to 8e-5; a rebuild that dropped the pending dashpot work: -8e-3 to -3e-2).
  for (const ColumnRun* r : {&full, &half, &damped, &frictional, &full_step}) {
    const double channels = r->end.dissipated_normal_damping + r->end.dissipated_tangential_damping + r->end.dissipated_sliding;
    std::printf("  per-grain map %.6g J, channels %.6g J (%+.2e)\n", r->map_sum, channels, r->map_sum / channels - 1);
    EXPECT_NEAR(r->map_sum, channels, 1e-3 * channels);
  }
  for (const ColumnRun* r : {&full, &half, &elastic, &damped, &frictional, &full_step}) {
    EXPECT_LT(r->settle_error, 1e-11);
    EXPECT_LT(r->impact_error, 1e-11);
  }
}

}  // namespace
