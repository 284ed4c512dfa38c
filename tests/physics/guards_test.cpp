// Guards (docs/engine.md): a run never continues past NaN, a runaway overlap or a grain
// through a wall. Each stops with a RunError that names the step, the particle and what
// to change; the largest overlap seen is kept for the report.
#include <gtest/gtest.h>

#include <string>

#include "tests/physics/physics_helpers.hpp"

using namespace crater;
using namespace crater::physics;

namespace {
std::string run_until_stopped(Engine& e, std::int64_t steps) {
  try {
    e.advance(steps);
  } catch (const RunError& err) {
    return err.what();
  }
  return {};
}

void expect_contains(const std::string& text, const char* part) {
  EXPECT_NE(text.find(part), std::string::npos) << "'" << part << "' not in: " << text;
}
}  // namespace

// Two grains driven into each other far faster than the springs can stop them: the
// overlap guard (default 0.5 of the smaller diameter) stops the run at the step it is
// crossed, naming both grains and the fix.
TEST(Guards, RunawayOverlapStopsTheRun) {
  const double r = 0.1, m = sphere_mass(r);
  EngineConfig cfg = open_box(2, 10.0, 10.0);
  set_hooke_contact(cfg, 0.5 * m, 0.9, 0.0);
  cfg.max_overlap_fraction = 0.5;
  Grain a{r, m}, b{r, m};
  a.x = {4.0, 5.0, 0.0};
  b.x = {4.0 + 2 * r + 0.01, 5.0, 0.0};
  // closing at 800 m/s: the springs would stop it only at an overlap of
  // v sqrt(m_eff/k_n) = 4 m, twenty diameters
  a.v = {400.0, 0.0, 0.0};
  b.v = {-400.0, 0.0, 0.0};
  auto e = build(2, ContactLaw::hooke, false, cfg, {a, b});
  const std::string msg = run_until_stopped(*e, 2000);
  ASSERT_FALSE(msg.empty()) << "the overlap guard did not stop the run";
  expect_contains(msg, "step ");
  expect_contains(msg, "grains 0 and 1");
  expect_contains(msg, "max_overlap");
  expect_contains(msg, "raise k_n, lower V0 or dt");
  EXPECT_GT(e->largest_overlap().fraction, 0.5);
  EXPECT_LT(e->largest_overlap().fraction, 1.0);
}

// A time step far past Verlet's limit: the state blows up within a few steps, and the run
// stops on the overlap guard or on the non-finite state, never continuing with NaN.
TEST(Guards, TimeStepPastTheStableLimitStopsWithoutNaN) {
  const double r = 0.1, m = sphere_mass(r);
  EngineConfig cfg = open_box(2, 10.0, 10.0);
  set_hooke_contact(cfg, 0.5 * m, 1.0, 0.0);
  cfg.dt *= 50 * 3.0 / 3.14159;  // 3 x the single-contact limit 2/omega (t_col = pi/omega)
  std::vector<Grain> gs;
  for (int k = 0; k < 6; ++k) {  // a touching row under slight compression
    Grain g{r, m};
    g.x = {3.0 + k * 1.98 * r, 5.0, 0.0};
    gs.push_back(g);
  }
  auto e = build(2, ContactLaw::hooke, false, cfg, gs);
  const std::string msg = run_until_stopped(*e, 100000);
  ASSERT_FALSE(msg.empty()) << "an unstable dt ran 100000 steps unnoticed";
  EXPECT_TRUE(msg.find("overlap") != std::string::npos || msg.find("NaN") != std::string::npos) << msg;
  expect_contains(msg, "dt");
  expect_contains(msg, "step ");
}

// The top of the box is open (docs/engine.md): two grains thrown upward past it, closing
// on each other horizontally, meet near their apex 3 m above the top, bounce (binned in the
// top row of cells, the contact is found) and fall back on the parabola they left on.
TEST(Guards, GrainsAboveTheOpenTopFlyOnAndStillCollide) {
  const double r = 0.1, m = sphere_mass(r), g = 9.8, up = 10.0, u = 0.5;
  EngineConfig cfg = open_box(3, 4.0, 3.0);
  set_hooke_contact(cfg, 0.5 * m, 0.9, 0.5);
  cfg.gravity = g;
  const double apex_time = up / g;  // they touch then: gap 2 u t = 2 d - 2 r
  const double d = r + u * apex_time;
  Grain a{r, m}, b{r, m};
  a.x = {2.0 - d, 2.0, 1.0};
  b.x = {2.0 + d, 2.0, 1.0};
  a.v = {u, 0.0, up};
  b.v = {-u, 0.0, up};
  auto e = build(3, ContactLaw::hooke, true, cfg, {a, b});
  const auto steps = static_cast<std::int64_t>(std::llround(2 * up / g / cfg.dt));
  ASSERT_EQ(run_until_stopped(*e, steps), "");
  const double t = static_cast<double>(steps) * cfg.dt;
  const State st = read_state(*e);
  for (int k = 0; k < 2; ++k) {
    // the contact is along x only: the vertical motion is free fall to round-off
    EXPECT_NEAR(st.x[k][2], 1.0 + up * t - 0.5 * g * t * t, 1e-9) << "grain " << k;
    EXPECT_NEAR(st.v[k][2], up - g * t, 1e-9) << "grain " << k;
  }
  // they bounced apart (e = 0.9 for the pair: each leaves at about 0.9 u)
  EXPECT_NEAR(st.v[0][0], -0.9 * u, 0.02 * u);
  EXPECT_NEAR(st.v[1][0], 0.9 * u, 0.02 * u);
  EXPECT_NEAR(st.v[0][0] + st.v[1][0], 0.0, 1e-12);
}

// A grain driven through the bottom wall faster than the wall's spring can stop it: the
// run stops when it is wholly below the floor, naming the grain, the axis and what to change.
TEST(Guards, GrainThroughTheFloorIsNamed) {
  const double r = 0.1, m = sphere_mass(r);
  EngineConfig cfg = open_box(3, 2.0, 3.0);
  set_hooke_contact(cfg, m, 0.9, 0.5);
  cfg.max_overlap_fraction = 1e9;  // the overlap guard off: the box check is under test
  Grain a{r, m};
  a.x = {1.0, 1.0, 1.5 * r};
  a.v = {0.0, 0.0, -1e4};  // 0.5 m v^2 = 2e5 J against 0.5 k_n (2 r)^2 = 4e3 J
  auto e = build(3, ContactLaw::hooke, true, cfg, {a});
  const std::string msg = run_until_stopped(*e, 1000);
  ASSERT_FALSE(msg.empty());
  expect_contains(msg, "grain id 0 passed through the bottom wall");
  expect_contains(msg, "z = ");
  expect_contains(msg, "lower the impact speed or dt");
}
