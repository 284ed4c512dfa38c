// Guards (docs/engine.md): a run never continues past NaN, a runaway overlap or a grain
// leaving the box. Each stops with a RunError that names the step, the particle and what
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

// A grain thrown upward faster than the box is tall: the run stops when it passes the top,
// naming the grain, the axis and the key to raise.
TEST(Guards, GrainLeavingTheBoxIsNamed) {
  const double r = 0.1, m = sphere_mass(r);
  EngineConfig cfg = open_box(3, 2.0, 3.0);
  set_hooke_contact(cfg, m, 0.9, 0.5);
  Grain a{r, m};
  a.x = {1.0, 1.0, 1.0};
  a.v = {0.0, 0.0, 50.0};
  auto e = build(3, ContactLaw::hooke, true, cfg, {a});
  const std::string msg = run_until_stopped(*e, 200000);
  ASSERT_FALSE(msg.empty());
  expect_contains(msg, "grain id 0 left the box");
  expect_contains(msg, "z = ");
  expect_contains(msg, "[box] height");
}
