// Thread-count independence: the engine keeps every neighbour row sorted, writes pair
// forces to per-entry slots and gathers them per particle in a fixed order, so positions,
// velocities and spins must be bitwise identical for 1 and 2 OpenMP threads (no tolerance:
// any reduction whose order depended on the thread count would show in the last bits
// within a few hundred steps of a chaotic granular run). The run: a column of 4160 (2D) or
// 4212 (3D) grains, above the size where the loops go parallel, collapsing
// under gravity with friction, then an intruder falling into it, 3000 + 1500 steps, which
// includes Verlet-list rebuilds, the spatial re-sort every 1000 steps and the intruder's
// own list. Also: the lane loop (no ledger) against the per-entry loop (ledger), bitwise.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "tests/physics/physics_helpers.hpp"

using namespace crater;
using namespace crater::physics;

namespace {

struct Result {
  Snapshot snap;
  EnergyLedger ledger;
  std::int64_t rebuilds = 0;
};

// step_by_step: every advance() one step long (else 3000 and 1500 steps in one call each)
// How the column relaxes besides its own dashpots (the bed preparation's two ways).
enum class Relaxation { none, cundall_damping, fire };

// skin: the grain list's Verlet skin (m; 0: column_config's 0.02 m, 0.1 D)
Result run(int threads, int dim, ContactLaw law, bool ledger, bool full_step = false, bool clip = false,
           bool step_by_step = false, double skin = 0, Relaxation relaxation = Relaxation::none) {
  omp_set_num_threads(threads);
  EXPECT_EQ(omp_get_max_threads(), threads);
  // above the engine's kParallelMin (4000 grains), below which every loop runs on one thread
  const int cols = dim == 2 ? 80 : 18, layers = dim == 2 ? 52 : 13;
  EngineConfig cfg = column_config(dim, cols, layers);
  cfg.ledger = ledger;  // without it one thread adds each contact's force at once (engine_impl.hpp)
  cfg.full_step_dashpot = full_step;
  cfg.clip_normal_force = clip;
  if (skin > 0) { cfg.skin = skin; cfg.sort_skin = 0.06; }  // the grains sorted as at 0.3 D
  if (law == ContactLaw::hertz) {  // Pa and 1/(s m): about the Hooke contact at 1 mm overlap
    cfg.k_n = 2e5 / std::sqrt(0.05 * 1e-3);
    cfg.k_t = cfg.k_n * 2.0 / 7.0;
    cfg.gamma_n /= std::sqrt(0.05 * 1e-3);
    cfg.gamma_t /= std::sqrt(0.05 * 1e-3);
  }
  auto e = build(dim, law, true, cfg, column(dim, cols, layers));
  if (relaxation == Relaxation::cundall_damping) e->set_local_damping(0.7);
  if (relaxation == Relaxation::fire) e->set_fire_relaxation(true);
  auto advance = [&](std::int64_t n) {
    if (!step_by_step) e->advance(n);
    else for (std::int64_t k = 0; k < n; ++k) e->advance(1);
  };
  advance(3000);
  Snapshot top;
  e->snapshot(SnapshotFields{}, top);
  double h = 0;
  for (std::size_t i = 0; i < top.particle_count(); ++i) h = std::max(h, top.position[3 * i + dim - 1] + top.radius[i]);
  std::array<double, 3> x{cols * 0.15, cols * 0.15, 0.0}, v{};
  x[dim - 1] = h + 0.55;
  v[dim - 1] = -5.0;
  e->add_intruder(0.5, sphere_mass(0.5, 32.0), x, v);
  advance(1500);
  Result r;
  SnapshotFields all;
  all.velocities = all.spins = true;
  e->snapshot(all, r.snap);
  r.ledger = e->energy();
  r.rebuilds = e->rebuild_count();
  omp_set_num_threads(1);
  return r;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

void check(int dim, ContactLaw law, bool ledger = true) {
  const Result one = run(1, dim, law, ledger), two = run(2, dim, law, ledger);
  ASSERT_EQ(one.snap.id, two.snap.id);
  ASSERT_GT(one.snap.particle_count(), 4001u) << "too few grains for the threaded loops";
  EXPECT_TRUE(same_bits(one.snap.position, two.snap.position));
  EXPECT_TRUE(same_bits(one.snap.velocity, two.snap.velocity));
  EXPECT_TRUE(same_bits(one.snap.omega, two.snap.omega));
  EXPECT_EQ(one.rebuilds, two.rebuilds);
  EXPECT_GT(one.rebuilds, 3);
  // the ledger's totals are summed in a fixed order too (fixed_order_sum.hpp, il_part_):
  // bitwise equal
  const double t1 = one.ledger.total(), t2 = two.ledger.total();
  std::printf("  %dD %s: %zu particles, %lld list builds, positions bitwise equal: %s; ledger total %.17g vs %.17g\n",
              dim, law == ContactLaw::hooke ? "hooke" : "hertz", one.snap.particle_count(),
              static_cast<long long>(one.rebuilds), same_bits(one.snap.position, two.snap.position) ? "yes" : "no", t1, t2);
  if (ledger) {
    EXPECT_EQ(t1, t2);
    EXPECT_EQ(one.ledger.dissipated_normal_damping, two.ledger.dissipated_normal_damping);
    EXPECT_EQ(one.ledger.dissipated_tangential_damping, two.ledger.dissipated_tangential_damping);
    EXPECT_EQ(one.ledger.dissipated_sliding, two.ledger.dissipated_sliding);
    EXPECT_EQ(one.ledger.integration_loss, two.ledger.integration_loss);
    // contacts slid (for Hertz the channel also holds the work of the shear stiffness that
    // follows the overlap, docs/engine.md "Energy ledger", so it may be negative)
    EXPECT_NE(one.ledger.dissipated_sliding, 0.0);
  }
}

TEST(PhysicsThreads, OneAndTwoThreadsBitwiseIdentical2DHooke) { check(2, ContactLaw::hooke); }
TEST(PhysicsThreads, OneAndTwoThreadsBitwiseIdentical3DHertz) { check(3, ContactLaw::hertz); }
TEST(PhysicsThreads, OneAndTwoThreadsBitwiseIdenticalWithoutLedger) {
  check(2, ContactLaw::hooke, false);
  check(3, ContactLaw::hooke, false);
}

// The run without the ledger goes through the vectorised lane loop (engine_impl.hpp
// pair_lanes, and its hand-written form pair_kernel unless the dashpots are full-step), the
// run with it through the per-entry loop: the same evaluate_contact lane
// by lane, so the trajectories must be bitwise equal (the ledger only observes).
void check_lanes(int dim, ContactLaw law, bool full_step = false, bool clip = false) {
  const Result lanes = run(1, dim, law, false, full_step, clip), entries = run(1, dim, law, true, full_step, clip);
  ASSERT_EQ(lanes.snap.id, entries.snap.id);
  EXPECT_TRUE(same_bits(lanes.snap.position, entries.snap.position));
  EXPECT_TRUE(same_bits(lanes.snap.velocity, entries.snap.velocity));
  EXPECT_TRUE(same_bits(lanes.snap.omega, entries.snap.omega));
  EXPECT_EQ(lanes.rebuilds, entries.rebuilds);
}
TEST(PhysicsThreads, LaneLoopBitwiseEqualsPerEntryLoop2DHooke) { check_lanes(2, ContactLaw::hooke); }
TEST(PhysicsThreads, LaneLoopBitwiseEqualsPerEntryLoop3DHertz) { check_lanes(3, ContactLaw::hertz); }
TEST(PhysicsThreads, LaneLoopBitwiseEqualsPerEntryLoopClipped) {
  check_lanes(2, ContactLaw::hertz, false, true);
  check_lanes(3, ContactLaw::hooke, false, true);
}
TEST(PhysicsThreads, LaneLoopBitwiseEqualsPerEntryLoopFullStepClipped) {
  check_lanes(2, ContactLaw::hooke, true, true);
  check_lanes(3, ContactLaw::hertz, true, false);
}

// Within one advance() the engine leaves each step's second half kick to the next step's
// first (one loop over the grains, engine_impl.hpp kick_and_drift): an advance() of many
// steps must be bitwise the one-step advance()s, which kick at the end of every step.
void check_step_by_step(int dim, ContactLaw law, int threads) {
  const Result whole = run(threads, dim, law, false), steps = run(threads, dim, law, false, false, false, true);
  ASSERT_EQ(whole.snap.id, steps.snap.id);
  ASSERT_GT(whole.snap.particle_count(), 4001u) << "too few grains for the threaded loops";
  EXPECT_GT(whole.rebuilds, 3);
  EXPECT_TRUE(same_bits(whole.snap.position, steps.snap.position));
  EXPECT_TRUE(same_bits(whole.snap.velocity, steps.snap.velocity));
  EXPECT_TRUE(same_bits(whole.snap.omega, steps.snap.omega));
  EXPECT_EQ(whole.rebuilds, steps.rebuilds);
}
TEST(PhysicsThreads, LongAdvanceBitwiseEqualsOneStepAdvances) {
  check_step_by_step(2, ContactLaw::hooke, 1);
  check_step_by_step(3, ContactLaw::hertz, 2);
}

// FIRE relaxation (how `crater prepare` settles a bed) mixes the velocities by sums over
// every grain (F.v, |F|^2, |v|^2): the settled bed must not depend on the thread count
// either, nor, from three threads on, on the order in which the threads finish.
std::vector<double> fire_positions(int threads, int dim) {
  omp_set_num_threads(threads);
  const int cols = dim == 2 ? 80 : 18, layers = dim == 2 ? 52 : 13;
  EngineConfig cfg = column_config(dim, cols, layers);
  cfg.ledger = false;
  auto e = build(dim, ContactLaw::hooke, true, cfg, column(dim, cols, layers));
  e->set_fire_relaxation(true);
  e->advance(1500);
  Snapshot s;
  e->snapshot(SnapshotFields{}, s);
  omp_set_num_threads(1);
  EXPECT_GT(s.particle_count(), 4001u) << "too few grains for the threaded loops";
  return s.position;
}
TEST(PhysicsThreads, FireRelaxationBitwiseIndependentOfThreadCount) {
  for (int dim : {2, 3}) {
    const std::vector<double> one = fire_positions(1, dim);
    EXPECT_TRUE(same_bits(one, fire_positions(2, dim))) << dim << "D, 1 against 2 threads";
    EXPECT_TRUE(same_bits(one, fire_positions(3, dim))) << dim << "D, 1 against 3 threads";
  }
}

}  // namespace

// The Verlet skin decides which pairs the lists hold, not which touch: a thinner skin (bed
// preparation runs at 0.05 D_p, a run at 0.3 D_p) rebuilds the lists more often and must give
// the same trajectory up to the order in which a grain's contacts are summed. That order is
// the rows' (sorted by partner) but for a contact formed since the last build, which comes
// after them until the next; with the grains sorted alike (sort_skin) the runs below came
// out bitwise equal at t_col/50 (a variant at t_col/25 ended 2.2e-16 m apart after 4500 steps:
// one ulp of a position). The bound, 1e-12 m (5e-12 D), is round-off that chaos has not yet grown; a
// contact missed by a list would move a grain by far more within a few steps.
// a per-particle field (3 a particle) in the order of the particles' ids: the lists' order of
// the grains (sorted in space at each re-sort) is not the same at another skin
std::vector<double> by_id(const Snapshot& s, const std::vector<double>& field) {
  std::vector<std::size_t> order(s.particle_count());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return s.id[a] < s.id[b]; });
  std::vector<double> out;
  for (std::size_t k : order) out.insert(out.end(), &field[3 * k], &field[3 * k] + 3);
  return out;
}

void check_skin(int dim, ContactLaw law, int threads, Relaxation relaxation = Relaxation::none) {
  const Result wide = run(threads, dim, law, false, false, false, false, 0.06, relaxation),
               thin = run(threads, dim, law, false, false, false, false, 0.01, relaxation);
  ASSERT_EQ(wide.snap.particle_count(), thin.snap.particle_count());
  EXPECT_GT(thin.rebuilds, wide.rebuilds);
  double worst = 0;
  const auto a = by_id(wide.snap, wide.snap.position), b = by_id(thin.snap, thin.snap.position);
  for (std::size_t k = 0; k < a.size(); ++k) worst = std::max(worst, std::fabs(a[k] - b[k]));
  EXPECT_LT(worst, 1e-12) << "m, the largest difference of a position";
  std::printf("  %dD, %d threads: %lld list builds at skin 0.3 D, %lld at 0.05 D; largest position difference %.3g m\n", dim,
              threads, static_cast<long long>(wide.rebuilds), static_cast<long long>(thin.rebuilds), worst);
}
TEST(PhysicsThreads, ThinSkinSameTrajectory2DHooke) { check_skin(2, ContactLaw::hooke, 1); }
TEST(PhysicsThreads, ThinSkinSameTrajectory3DHookeTwoThreads) { check_skin(3, ContactLaw::hooke, 2); }
TEST(PhysicsThreads, ThinSkinSameTrajectoryDamped) { check_skin(2, ContactLaw::hooke, 1, Relaxation::cundall_damping); check_skin(3, ContactLaw::hooke, 2, Relaxation::cundall_damping); }
TEST(PhysicsThreads, ThinSkinSameTrajectoryFire) { check_skin(2, ContactLaw::hooke, 1, Relaxation::fire); check_skin(3, ContactLaw::hooke, 2, Relaxation::fire); }
