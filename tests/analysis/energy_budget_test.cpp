// Energy closure from energy.csv channels; dissipation map from per-grain totals.
#include "analysis/energy_budget.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "analysis/dissipation_map.hpp"
#include "sim/scene.hpp"

using namespace crater;
using namespace crater::analysis;

namespace {
CsvTable ledger(double leak_per_row) {
  CsvTable t;
  t.source = "energy.csv";
  t.names = {"time"};
  for (const auto& c : energy_channels()) t.names.push_back(c);
  t.names.push_back("total");
  t.columns.assign(t.names.size(), {});
  for (int i = 0; i < 5; ++i) {
    // 100 J of kinetic energy handed over to the other channels, plus a leak
    const double moved = 20.0 * i;
    const std::vector<double> c = {100 - moved, 0, 50, 0.25 * moved, 0.25 * moved, 0.5 * moved + leak_per_row * i,
                                   0,           0, 0, 0};
    t.columns[0].push_back(0.1 * i);
    double sum = 0;
    for (std::size_t k = 0; k < c.size(); ++k) {
      t.columns[k + 1].push_back(c[k]);
      sum += c[k];
    }
    t.columns.back().push_back(sum);
  }
  return t;
}
}  // namespace

TEST(EnergyBudget, ClosedLedgerClosesAndALeakShows) {
  const EnergyBudget closed = energy_budget(ledger(0.0));
  EXPECT_LT(closed.max_abs_closure, 1e-15);
  EXPECT_EQ(closed.total[0], 150.0);
  const EnergyBudget leaky = energy_budget(ledger(1.5));
  EXPECT_NEAR(leaky.closure.back(), 4 * 1.5 / 150.0, 1e-14);
  EXPECT_NEAR(leaky.max_abs_closure, 0.04, 1e-14);
  EXPECT_EQ(leaky.max_total_column_mismatch, 0.0);
}

TEST(EnergyBudget, MissingChannelIsAnInputError) {
  CsvTable t = ledger(0);
  t.names[3] = "potential";
  EXPECT_THROW(energy_budget(t), InputError);
}

TEST(DissipationMap, SumsGrainsIntoCells) {
  Snapshot s;
  s.dimension = 2;
  s.box_lo = {0, 0, 0};
  s.box_hi = {4, 10, 0};
  s.periodic = {true, false, false};
  s.id = {0, 1, 2, 3};
  s.kind = {ParticleKind::grain, ParticleKind::grain, ParticleKind::grain, ParticleKind::intruder};
  s.radius = {0.5, 0.5, 0.5, 1.0};
  s.position = {0.5, 0.5, 0, 0.7, 0.6, 0, 3.5, 2.5, 0, 2, 5, 0};
  s.dissipated = {1.0, 2.0, 4.0, 100.0};
  const DissipationMap m = dissipation_map(s, 4);
  EXPECT_EQ(m.nx, 4u);
  EXPECT_EQ(m.nh, 3u);  // top of the highest grain 3.0, cells of 1 m
  EXPECT_DOUBLE_EQ(m.energy[0], 3.0);
  EXPECT_DOUBLE_EQ(m.energy[2 * 4 + 3], 4.0);
  EXPECT_DOUBLE_EQ(m.total, 7.0);  // the intruder's share is not the bed's
  EXPECT_DOUBLE_EQ(m.cell_measure, 1.0);
}
