// One run over several MPI ranks (brick_decomposition.hpp) against the same run on one rank,
// bitwise: every rank evaluates the contacts of its owned grains with the same numbers and
// sums each grain's forces, and the intruder's, in the order of one rank (grain_halo.hpp),
// so positions, velocities and spins must agree to the last bit (no tolerance: an order
// that depended on the rank count would show within a few hundred steps of this chaotic
// run). The run: threads_test's column of bidisperse grains collapsing under gravity with
// friction in a box periodic along x, then an intruder falling into it: list builds (each
// one an exchange of grains and histories between ranks), the spatial sort every 1000
// steps, grains crossing the slabs and the periodic boundary, the intruder across slabs.
// Run under mpirun with 2 and 3 ranks (tests/mpi/CMakeLists.txt); each rank also runs the
// one-rank reference itself.
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <vector>

#include "sim/decomposed_engine.hpp"
#include "sim/brick_decomposition.hpp"
#include "tests/physics/physics_helpers.hpp"

using namespace crater;
using namespace crater::physics;

namespace {

struct GrainRecord {
  std::array<double, 3> x{}, v{}, w{};
};
struct Outcome {
  std::map<std::int64_t, GrainRecord> grains;  // this rank's owned grains (all, on one rank)
  CheckpointState body;                        // the intruder's row of the checkpoint
  std::size_t ghosts = 0;
  std::int64_t arrivals = 0;  // grains that changed rank
  std::int64_t rebuilds = 0;
};

double top_of(const CheckpointState& s, int dim) {
  double h = 0;
  for (std::size_t k = 0; k < s.id.size(); ++k)
    if (s.kind[k] == 0) h = std::max(h, s.position[k * dim + dim - 1] + s.radius[k]);
  return h;
}

template <int Dim>
Outcome run(ContactLaw law, bool distributed, int steps_before, int steps_after) {
  const int cols = Dim == 2 ? 80 : 18, layers = Dim == 2 ? 52 : 13;
  EngineConfig cfg = column_config(Dim, cols, layers);
  cfg.ledger = false;
  if (law == ContactLaw::hertz) {  // as threads_test: about the Hooke contact at 1 mm overlap
    cfg.k_n = 2e5 / std::sqrt(0.05 * 1e-3);
    cfg.k_t = cfg.k_n * 2.0 / 7.0;
    cfg.gamma_n /= std::sqrt(0.05 * 1e-3);
    cfg.gamma_t /= std::sqrt(0.05 * 1e-3);
  }
  ParticleInit p;
  std::int64_t id = 0;
  // at t_col/12.5 (the column falls about 0.9 m in the 3000 steps), the whole bed drifting
  // along x (and y) over the bottom wall, whose friction shears it: grains cross the slabs'
  // boundaries and the periodic one
  cfg.dt *= 4.0;
  for (Grain g : column(Dim, cols, layers)) {
    g.v[0] += 1.0;
    if (Dim == 3) g.v[1] += 0.5;
    p.add(id++, ParticleKind::grain, g.radius, g.mass, g.x.data(), g.v.data(), g.w.data());
  }
  auto e = make_engine(Dim, law, true, cfg, p);
  int ranks = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  const BrickGeometry bricks = bricks_for(cfg, Dim, ranks);
  if (Dim == 3 && ranks == 4) {  // (the column's square base: bricks over both axes)
    EXPECT_EQ(bricks.n[0], 2);
    EXPECT_EQ(bricks.n[1], 2);
  }
  BrickDecomposition<Dim> halo(MPI_COMM_WORLD, bricks, ghost_reach(cfg, 0.14));
  if (distributed) e->set_halo(&halo);
  e->setup();
  e->advance(steps_before);
  const CheckpointState mid = e->checkpoint();
  double h = top_of(mid, Dim);
  if (distributed) h = halo.max_over_ranks(h);
  std::array<double, 3> x{cols * 0.15, cols * 0.15, 0.0}, v{};
  x[Dim - 1] = h + 0.55;
  v[Dim - 1] = -5.0;
  e->add_intruder(0.5, sphere_mass(0.5, 32.0), x, v);
  e->advance(steps_after);
  const CheckpointState s = e->checkpoint();
  Outcome out;
  constexpr int R = Dim == 2 ? 1 : 3;
  for (std::size_t k = 0; k < s.id.size(); ++k) {
    if (s.kind[k] != 0) {
      out.body.position.assign(s.position.begin() + k * Dim, s.position.begin() + (k + 1) * Dim);
      out.body.velocity.assign(s.velocity.begin() + k * Dim, s.velocity.begin() + (k + 1) * Dim);
      out.body.force.assign(s.force.begin() + k * Dim, s.force.begin() + (k + 1) * Dim);
      out.body.omega.assign(s.omega.begin() + k * R, s.omega.begin() + (k + 1) * R);
      continue;
    }
    GrainRecord g;
    for (int d = 0; d < Dim; ++d) { g.x[d] = s.position[k * Dim + d]; g.v[d] = s.velocity[k * Dim + d]; }
    for (int d = 0; d < R; ++d) g.w[d] = s.omega[k * R + d];
    out.grains[s.id[k]] = g;
  }
  out.ghosts = distributed ? halo.ghost_count() : 0;
  out.arrivals = halo.arrivals();
  out.rebuilds = e->rebuild_count();
  return out;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// A checkpoint gathered on rank 0 (DecomposedEngine::checkpoint), as every rank restores it
// from the file rank 0 writes: its rows, its histories and what restore() reads besides.
void broadcast_from_rank_0(CheckpointState& s) {
  const auto vector = [](auto& v, std::size_t) {
    long n = static_cast<long>(v.size());
    MPI_Bcast(&n, 1, MPI_LONG, 0, MPI_COMM_WORLD);
    v.resize(static_cast<std::size_t>(n));
    MPI_Bcast(v.data(), static_cast<int>(v.size() * sizeof(v[0])), MPI_BYTE, 0, MPI_COMM_WORLD);
  };
  for_each_particle_array(s, vector);
  for_each_grain_array(s, vector);
  for_each_history_array(s, vector);
  vector(s.ledger, 1);
  double values[5] = {s.time, s.peak_force, s.peak_time, s.lowest, s.overlap_fraction};
  std::int64_t ints[5] = {s.step, s.overlap_step, s.overlap_id_i, s.overlap_id_j, s.has_records ? 1 : 0};
  MPI_Bcast(values, 5, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  MPI_Bcast(ints, 5, MPI_INT64_T, 0, MPI_COMM_WORLD);
  s.time = values[0]; s.peak_force = values[1]; s.peak_time = values[2]; s.lowest = values[3]; s.overlap_fraction = values[4];
  s.step = ints[0]; s.overlap_step = ints[1]; s.overlap_id_i = ints[2]; s.overlap_id_j = ints[3]; s.has_records = ints[4] != 0;
}

// The values of positions, velocities and spins of frame s that are not the reference
// frame's to the bit, particle by particle (matched by id).
int frame_bits_differing(const Snapshot& s, const Snapshot& reference) {
  std::map<std::int64_t, std::size_t> at;
  for (std::size_t k = 0; k < reference.particle_count(); ++k) at[reference.id[k]] = k;
  int differ = 0;
  for (std::size_t k = 0; k < s.particle_count(); ++k) {
    const std::size_t j = at.at(s.id[k]);
    for (int d = 0; d < 3; ++d)
      differ += !same_bits(s.position[3 * k + d], reference.position[3 * j + d]) ||
                !same_bits(s.velocity[3 * k + d], reference.velocity[3 * j + d]) || !same_bits(s.omega[3 * k + d], reference.omega[3 * j + d]);
  }
  return differ;
}

// The same for the engine's frame.
int bits_differing(const Engine& e, const Snapshot& reference) {
  SnapshotFields all;
  all.velocities = all.spins = true;
  Snapshot s;
  e.snapshot(all, s);  // (a decomposed engine's on rank 0: every rank's grains)
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank != 0 && s.particle_count() == 0) return 0;
  EXPECT_EQ(s.particle_count(), reference.particle_count());
  return frame_bits_differing(s, reference);
}

template <int Dim>
void expect_same_as_one_rank(ContactLaw law) {
  int ranks = 1, rank = 0;
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  const Outcome one = run<Dim>(law, false, 1500, 1500);
  const Outcome many = run<Dim>(law, true, 1500, 1500);
  // every grain is owned by exactly one rank
  long mine = static_cast<long>(many.grains.size()), total = 0;
  MPI_Allreduce(&mine, &total, 1, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
  EXPECT_EQ(total, static_cast<long>(one.grains.size()));
  if (ranks > 1) {
    EXPECT_GT(many.ghosts, 0u);
    EXPECT_GT(many.arrivals, 0);
  }
  EXPECT_EQ(many.rebuilds, one.rebuilds);
  int differ = 0;
  double worst = 0;
  for (const auto& [gid, g] : many.grains) {
    const auto it = one.grains.find(gid);
    ASSERT_NE(it, one.grains.end()) << "grain " << gid;
    for (int d = 0; d < 3; ++d) {
      const bool same = same_bits(g.x[d], it->second.x[d]) && same_bits(g.v[d], it->second.v[d]) && same_bits(g.w[d], it->second.w[d]);
      if (!same) ++differ;
      worst = std::max(worst, std::fabs(g.x[d] - it->second.x[d]));
    }
  }
  EXPECT_EQ(differ, 0) << "rank " << rank << " of " << ranks << ": largest position difference " << worst << " m";
  ASSERT_EQ(many.body.position.size(), one.body.position.size());
  for (std::size_t d = 0; d < one.body.position.size(); ++d) {
    EXPECT_TRUE(same_bits(many.body.position[d], one.body.position[d])) << many.body.position[d] - one.body.position[d];
    EXPECT_TRUE(same_bits(many.body.velocity[d], one.body.velocity[d]));
    EXPECT_TRUE(same_bits(many.body.force[d], one.body.force[d]));
  }
  for (std::size_t d = 0; d < one.body.omega.size(); ++d) EXPECT_TRUE(same_bits(many.body.omega[d], one.body.omega[d]));
}

TEST(BrickDecomposition, OwnerAndDistanceOnAPeriodicBox) {
  int ranks = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  // 2D: slabs along x
  const double lo[2] = {0.0, 0.0}, hi[2] = {12.0, 3.0};
  const bool periodic[2] = {true, true};
  const BrickGeometry slabs = BrickGeometry::for_ranks(ranks, lo, hi, periodic, false);
  EXPECT_EQ(slabs.n[0], ranks);
  EXPECT_EQ(slabs.n[1], 1);
  BrickDecomposition<2> s(MPI_COMM_WORLD, slabs, 0.5);
  const double w = 12.0 / ranks;
  EXPECT_EQ(s.owner_of(0.0, 2.0), 0);
  EXPECT_EQ(s.owner_of(11.999, 2.0), ranks - 1);
  EXPECT_EQ(s.owner_of(12.0 + 0.25 * w, 0.0), 0);   // an image past the top end
  EXPECT_EQ(s.owner_of(-0.25 * w, 0.0), ranks - 1);  // and before the bottom one
  EXPECT_DOUBLE_EQ(s.distance_to_brick(0.5 * w, 2.9, 0), 0.0);
  if (ranks > 1) {
    EXPECT_NEAR(s.distance_to_brick(w + 0.1, 1.0, 0), 0.1, 1e-12);     // just past slab 0's end
    EXPECT_NEAR(s.distance_to_brick(12.0 - 0.1, 1.0, 0), 0.1, 1e-12);  // across the periodic boundary
  }
  // 3D: bricks as near to squares as the count allows, more along x on a tie
  const double square[2] = {6.0, 6.0}, long_x[2] = {24.0, 6.0};
  const auto bricks = [&](int p, const double* box) { return BrickGeometry::for_ranks(p, lo, box, periodic, true); };
  EXPECT_EQ(bricks(4, square).n[0], 2);
  EXPECT_EQ(bricks(4, square).n[1], 2);
  EXPECT_EQ(bricks(3, square).n[0], 3);
  EXPECT_EQ(bricks(4, long_x).n[0], 4);
  EXPECT_EQ(bricks(16, long_x).n[0], 8);
  EXPECT_EQ(bricks(16, long_x).n[1], 2);
  const BrickGeometry b = bricks(4, square);  // 3 m x 3 m bricks: rank 3 holds x, y in [3, 6)
  EXPECT_EQ(b.owner_of(4.0, 4.0), 3);
  EXPECT_EQ(b.owner_of(4.0, 1.0), 1);
  EXPECT_NEAR(b.distance_to_brick(0.3, 0.4, 3), 0.5, 1e-12);  // across both periodic boundaries, to its corner
  EXPECT_NEAR(b.distance_to_brick(2.9, 4.0, 3), 0.1, 1e-12);
  EXPECT_DOUBLE_EQ(b.distance_to_brick(5.9, 3.1, 3), 0.0);
  // the bricks within reach, found among the near ones, are those of a search of every brick
  int differ = 0;
  for (const bool wrap : {true, false})
    for (const int p : {1, 3, 4, 16, 24}) {
      const bool box_periodic[2] = {wrap, wrap};
      const BrickGeometry g = BrickGeometry::for_ranks(p, lo, long_x, box_periodic, true);
      for (double x = -0.3; x < 24.3; x += 0.37)
        for (double y = -0.2; y < 6.2; y += 0.29)
          for (const double reach : {0.26, 2.0, 7.0}) {
            std::vector<int> near, every;
            g.for_each_brick_within(x, y, reach, [&](int r) { near.push_back(r); });
            for (int r = 0; r < p; ++r)
              if (g.distance_to_brick(x, y, r) < reach) every.push_back(r);
            std::sort(near.begin(), near.end());
            differ += near != every;
          }
    }
  EXPECT_EQ(differ, 0);
}

TEST(BrickDecomposition, Hooke2DSameAsOneRankBitwise) { expect_same_as_one_rank<2>(ContactLaw::hooke); }
TEST(BrickDecomposition, Hooke3DSameAsOneRankBitwise) { expect_same_as_one_rank<3>(ContactLaw::hooke); }
TEST(BrickDecomposition, Hertz3DSameAsOneRankBitwise) { expect_same_as_one_rank<3>(ContactLaw::hertz); }

// The 2D column of expect_same_as_one_rank's runs, drifting at 1 m/s along x, at t_col/12.5.
void drifting_column_2d(int cols, EngineConfig& cfg, ParticleInit& p) {
  const int layers = 52;
  cfg = column_config(2, cols, layers);
  cfg.ledger = false;
  cfg.dt *= 4.0;
  std::int64_t id = 0;
  for (Grain g : column(2, cols, layers)) {
    g.v[0] += 1.0;
    p.add(id++, ParticleKind::grain, g.radius, g.mass, g.x.data(), g.v.data(), g.w.data());
  }
}

// The run as decompose() shows it (sim/decomposed_engine.hpp): frames and checkpoints hold
// every grain once, with one rank's bits; the overlap record and the wall force are the run's.
TEST(BrickDecomposition, DecomposedEngineShowsTheWholeRun) {
  const int cols = 80;
  EngineConfig cfg;
  ParticleInit p;
  drifting_column_2d(cols, cfg, p);
  auto one = make_engine(2, ContactLaw::hooke, true, cfg, p);
  one->setup();
  auto inner = make_engine(2, ContactLaw::hooke, true, cfg, p);
  inner->setup();
  auto many = decompose(std::move(inner), cfg, MPI_COMM_WORLD);  // after set-up, as crater run does
  one->advance(2700);
  many->advance(2700);
  // and an intruder pressed into the bed: its contacts are every rank's
  Snapshot before;
  one->snapshot(SnapshotFields{}, before);
  double top = 0;
  for (std::size_t k = 0; k < before.particle_count(); ++k) top = std::max(top, before.position[3 * k + 1] + before.radius[k]);
  const std::array<double, 3> x{cols * 0.15, top + 0.55, 0.0}, v{0.0, -5.0, 0.0};
  for (Engine* e : {one.get(), many.get()}) e->add_intruder(0.5, sphere_mass(0.5, 32.0), x, v);
  for (int chunk = 0; chunk < 60 && one->intruder().force[1] == 0.0; ++chunk)  // (the same steps on every rank)
    for (Engine* e : {one.get(), many.get()}) e->advance(50);
  ASSERT_GT(one->intruder().force[1], 0.0) << "the intruder in the bed";
  EXPECT_EQ(many->particle_count(), one->particle_count());
  SnapshotFields all;
  all.velocities = all.spins = true;
  Snapshot a, b;
  one->snapshot(all, a);
  many->snapshot(all, b);
  SnapshotFields chains;
  chains.contacts = true;
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank != 0) {  // frames with fields and checkpoints are gathered on rank 0: the same calls here
    EXPECT_EQ(b.particle_count(), 0u);
    Snapshot c;
    many->snapshot(chains, c);
    EXPECT_EQ(c.contact_count(), 0u);
    EXPECT_TRUE(many->checkpoint().id.empty());
    EXPECT_EQ(many->largest_overlap().fraction, one->largest_overlap().fraction);
    return;
  }
  ASSERT_EQ(b.particle_count(), a.particle_count());
  EXPECT_EQ(frame_bits_differing(b, a), 0);
  EXPECT_TRUE(std::is_sorted(b.id.begin(), b.id.end()));
  // the contacts (force chains): each once, with one rank's forces to the bit
  Snapshot ca_frame, cb_frame;
  one->snapshot(chains, ca_frame);
  many->snapshot(chains, cb_frame);
  const auto contacts_by_ids = [](const Snapshot& s) {
    std::map<std::pair<std::int64_t, std::int64_t>, std::vector<double>> out;
    for (std::size_t c = 0; c < s.contact_count(); ++c) {
      const std::int64_t j = s.contact_j[c] == kWallIndex ? -1 : s.id[static_cast<std::size_t>(s.contact_j[c])];
      std::vector<double> v(s.force_normal.begin() + 3 * c, s.force_normal.begin() + 3 * c + 3);
      v.insert(v.end(), s.force_tangential.begin() + 3 * c, s.force_tangential.begin() + 3 * c + 3);
      v.push_back(s.overlap[c]);
      v.push_back(s.sliding[c]);
      EXPECT_TRUE(out.emplace(std::make_pair(s.id[static_cast<std::size_t>(s.contact_i[c])], j), v).second) << "a contact twice";
    }
    return out;
  };
  const auto one_contacts = contacts_by_ids(ca_frame), many_contacts = contacts_by_ids(cb_frame);
  EXPECT_GT(one_contacts.size(), 100u);
  const std::int64_t body = ca_frame.id.back(), wall = -1;
  EXPECT_GT(std::count_if(one_contacts.begin(), one_contacts.end(), [&](const auto& c) { return c.first.second == body; }), 0);
  EXPECT_GT(std::count_if(one_contacts.begin(), one_contacts.end(), [&](const auto& c) { return c.first.second == wall; }), 0);
  EXPECT_EQ(many_contacts.size(), one_contacts.size());
  int contacts_differ = 0;
  for (const auto& [pair, v] : one_contacts) {
    const auto it = many_contacts.find(pair);
    if (it == many_contacts.end()) { ++contacts_differ; continue; }
    for (std::size_t k = 0; k < v.size(); ++k) contacts_differ += !same_bits(v[k], it->second[k]);
  }
  EXPECT_EQ(contacts_differ, 0);
  const CheckpointState ca = one->checkpoint(), cb = many->checkpoint();
  EXPECT_EQ(cb.id.size(), ca.id.size());
  EXPECT_EQ(cb.list_position.size(), ca.list_position.size());
  EXPECT_EQ(cb.history_id_i.size(), ca.history_id_i.size());
  const auto wa = one->wall_force(), wb = many->wall_force();
  for (int d = 0; d < 3; ++d) EXPECT_TRUE(same_bits(wa[d], wb[d])) << wa[d] << " " << wb[d];
  EXPECT_GT(-wa[1], 0.0);
  const OverlapRecord oa = one->largest_overlap(), ob = many->largest_overlap();
  EXPECT_EQ(ob.fraction, oa.fraction);
  EXPECT_EQ(ob.id_i, oa.id_i);
  EXPECT_EQ(ob.id_j, oa.id_j);
}

// A checkpoint of a run over the ranks restarts bitwise on one rank and on the ranks, and one
// of a run on one rank restarts bitwise on the ranks: the run never stopped, to the last bit.
TEST(BrickDecomposition, CheckpointRestartsOnAnyRankCount) {
  const int cols = 80;
  EngineConfig cfg;
  ParticleInit p;
  drifting_column_2d(cols, cfg, p);
  const std::array<double, 3> x{cols * 0.15, 18.0, 0.0}, v{0.0, -8.0, 0.0};
  // 1000 steps, the intruder, 300 steps: the checkpoint; then 1200 more (two sorts on the way)
  const auto first_part = [&](Engine& e) {
    e.advance(1000);
    e.add_intruder(0.5, sphere_mass(0.5, 32.0), x, v);
    e.advance(300);
  };
  const auto fresh = [&] {
    auto e = make_engine(2, ContactLaw::hooke, true, cfg, p);
    return e;
  };
  auto one = fresh();
  one->setup();
  first_part(*one);
  const CheckpointState one_at = one->checkpoint();
  one->advance(1200);
  auto many = decompose(fresh(), cfg, MPI_COMM_WORLD);
  many->setup();
  first_part(*many);
  CheckpointState many_at = many->checkpoint();  // (on rank 0: handed to every rank)
  broadcast_from_rank_0(many_at);
  ASSERT_EQ(many_at.id.size(), one_at.id.size());
  Snapshot reference;
  SnapshotFields all;
  all.velocities = all.spins = true;
  one->snapshot(all, reference);
  const auto differing = [&](Engine& e) {
    e.advance(1200);
    return bits_differing(e, reference);
  };
  {  // the ranks' checkpoint on one rank
    auto e = fresh();
    e->restore(many_at);
    EXPECT_EQ(differing(*e), 0);
  }
  {  // ... and on the ranks
    auto e = decompose(fresh(), cfg, MPI_COMM_WORLD);
    e->restore(many_at);
    EXPECT_EQ(differing(*e), 0);
  }
  {  // one rank's checkpoint on the ranks
    auto e = decompose(fresh(), cfg, MPI_COMM_WORLD);
    e->restore(one_at);
    EXPECT_EQ(differing(*e), 0);
  }
}

}  // namespace

// Each rank starting from its share of the grains (sim/brick_share.hpp), set up once
// decomposed or restored from its share of a checkpoint, runs the run of one rank bitwise:
// no rank holds the whole run's engine.
TEST(BrickDecomposition, EachRankStartsFromItsShareAsFromTheWhole) {
  int ranks = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  const int cols = 80;
  EngineConfig cfg;
  ParticleInit p;
  drifting_column_2d(cols, cfg, p);
  const std::array<double, 3> x{cols * 0.15, 18.0, 0.0}, v{0.0, -8.0, 0.0};
  auto one = make_engine(2, ContactLaw::hooke, true, cfg, p);
  one->setup();
  one->advance(1000);
  one->add_intruder(0.5, sphere_mass(0.5, 32.0), x, v);
  one->advance(300);
  const CheckpointState mid = one->checkpoint();
  one->advance(1200);
  Snapshot reference;
  SnapshotFields all;
  all.velocities = all.spins = true;
  one->snapshot(all, reference);
  const auto differing = [&](Engine& e) { return bits_differing(e, reference); };
  const BrickShare share = share_of_rank(cfg, 2, max_grain_radius(p), MPI_COMM_WORLD);
  {  // from the bed: its share, set up once decomposed
    ParticleInit mine = p;
    share.keep(mine);
    if (ranks > 1) {
      EXPECT_LT(mine.size(), p.size() * 3 / 4) << "a share, not the whole";
    }
    auto e = decompose(make_engine(2, ContactLaw::hooke, true, cfg, mine), cfg, MPI_COMM_WORLD);
    e->setup();
    e->advance(1000);
    e->add_intruder(0.5, sphere_mass(0.5, 32.0), x, v);
    e->advance(1500);
    EXPECT_EQ(differing(*e), 0) << "from the bed's share";
  }
  {  // from the checkpoint: its share, restored (the grains' keys of the whole run's order kept)
    CheckpointState mine = mid;
    mine.sort_cell.clear();  // as read from a file
    share.keep(mine);
    if (ranks > 1) {
      EXPECT_LT(mine.id.size(), mid.id.size() * 3 / 4) << "a share, not the whole";
    }
    EXPECT_EQ(mine.sort_cell.size() + 1, mine.id.size());
    auto r = make_engine(2, ContactLaw::hooke, true, cfg, ParticleInit{});
    r->restore(mine);
    auto e = decompose(std::move(r), cfg, MPI_COMM_WORLD);
    e->advance(1200);
    EXPECT_EQ(differing(*e), 0) << "from the checkpoint's share";
  }
}
