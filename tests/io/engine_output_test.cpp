// The outputs with the real engine: a checkpoint taken mid-run, written, read back and
// restored continues bitwise like the run never stopped (2D and 3D, every frame field);
// engine frames go through run.h5 and the VTU series unchanged.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "io/hdf5_archive_sink.hpp"
#include "io/hdf5_archive_source.hpp"
#include "io/output_sinks.hpp"
#include "io/vtu_series.hpp"
#include "io/vtu_sink.hpp"
#include "sim/checkpoint_state.hpp"
#include "sim/derived_parameters.hpp"
#include "sim/engine.hpp"
#include "tests/io/frame_compare.hpp"
#include "tests/io/scratch_dir.hpp"

using namespace crater;
using crater::testing::ScratchDir;

namespace {

// A small bed on a jittered lattice just above the wall, moving, with an intruder above it.
struct SmallBed {
  EngineConfig config;
  ParticleInit particles;
};

SmallBed make_bed(int dim) {
  SmallBed b;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  const int nx = dim == 2 ? 16 : 6, ny = dim == 2 ? 1 : 6, nz = dim == 2 ? 10 : 5;
  const double a = 0.21, r = 0.1, mass = 0.133;
  std::int64_t id = 1;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        double x[3] = {(i + 0.5) * a + 0.01 * u(rng), 0, 0};
        const double h = r + k * a * 0.97;
        if (dim == 2) x[1] = h; else { x[1] = (j + 0.5) * a + 0.01 * u(rng); x[2] = h; }
        const double v[3] = {0.2 * u(rng), 0.2 * u(rng), dim == 3 ? 0.2 * u(rng) : 0.0};
        b.particles.add(id, ParticleKind::grain, r * (1 + 0.2 * static_cast<double>(id % 2)), mass, x, v);
        ++id;
      }
  double x[3] = {0.5 * nx * a, 0.5 * ny * a, 0};
  x[dim - 1] = nz * a + 0.6;
  double v[3] = {0, 0, 0};
  v[dim - 1] = -3.0;
  b.particles.add(id, ParticleKind::intruder, 0.5, 20 * mass, x, v);

  EngineConfig& c = b.config;
  c.k_n = 2e5;
  c.gamma_n = hooke_gamma_from_restitution(c.k_n, 0.5 * mass, 0.9);
  c.k_t = c.k_n * 2.0 / 7.0;
  c.gamma_t = 0.5 * c.gamma_n;
  c.mu = 0.5;
  c.dt = hooke_collision_time(c.k_n, 0.5 * mass, c.gamma_n) / 50;
  c.gravity = 9.8;
  c.box_lo = {0, 0, 0};
  c.box_hi = {nx * a, dim == 2 ? 30.0 : ny * a, dim == 2 ? 0.0 : 30.0};
  if (dim == 2) { c.box_lo[2] = -0.5; c.box_hi[2] = 0.5; }
  c.periodic = {true, dim == 3, false};
  c.skin = 0.02;
  c.intruder_skin = 0.2;
  return b;
}

SnapshotFields all_fields() {
  SnapshotFields f;
  f.velocities = f.spins = f.displacements = f.contacts = f.dissipation = true;
  return f;
}

}  // namespace

class CheckpointRestart : public ::testing::TestWithParam<int> {};

// An engine run 400 steps on the small bed, and a second one restored from its checkpoint
// through the file (the list positions dropped first unless keep_list_positions), then
// both advanced `after` steps; their final frames.
struct RestartedRun {
  std::unique_ptr<Engine> unbroken, restarted;
  CheckpointState saved, read;
  Snapshot a, b;
};
RestartedRun restart_through_file(int dim, bool keep_list_positions, std::int64_t after) {
  ScratchDir dir;
  const SmallBed bed = make_bed(dim);
  RestartedRun r;
  r.unbroken = make_engine(dim, ContactLaw::hooke, true, bed.config, bed.particles);
  r.unbroken->setup();
  r.unbroken->set_reference();
  r.unbroken->advance(400);
  r.saved = r.unbroken->checkpoint();
  r.saved.bed_hash = "0123456789abcdef";
  if (!keep_list_positions) r.saved.list_position.clear();
  const std::string path = dir / "bed.h5";
  write_checkpoint(path, r.saved);
  r.read = read_checkpoint(path, r.saved.bed_hash);
  r.restarted = make_engine(dim, ContactLaw::hooke, true, bed.config, bed.particles);
  r.restarted->restore(r.read);
  r.unbroken->advance(after);
  r.restarted->advance(after);
  r.unbroken->snapshot(all_fields(), r.a);
  r.restarted->snapshot(all_fields(), r.b);
  return r;
}

TEST_P(CheckpointRestart, ThroughTheFileIsBitwise) {
  const int dim = GetParam();
  RestartedRun r = restart_through_file(dim, true, 400);
  // the positions of the last list build: a restart builds the same lists from them
  EXPECT_EQ(r.saved.list_position.size(), (r.a.particle_count() - 1) * static_cast<std::size_t>(dim));
  EXPECT_EQ(r.read.list_position, r.saved.list_position);
  ASSERT_GT(r.a.contact_count(), 10u);
  // everything, the per-grain dissipated energy too (the checkpoint holds it, and the
  // dashpot work of the saved step not yet added into it)
  ASSERT_FALSE(r.a.dissipated.empty());
  EXPECT_TRUE(std::any_of(r.b.dissipated.begin(), r.b.dissipated.end(), [](double d) { return d > 0; }));
  EXPECT_FALSE(r.saved.damping_pending.empty());
  crater::testing::expect_same_frame(r.a, r.b);
  const EnergyLedger ea = r.unbroken->energy(), eb = r.restarted->energy();
  EXPECT_EQ(ea.kinetic_translation, eb.kinetic_translation);
  EXPECT_EQ(ea.elastic_tangential, eb.elastic_tangential);
  EXPECT_EQ(ea.dissipated_normal_damping, eb.dissipated_normal_damping);
  EXPECT_EQ(ea.dissipated_sliding, eb.dissipated_sliding);
  EXPECT_EQ(ea.total(), eb.total());
}

// A checkpoint without the list positions (written before they were kept) restarts with
// lists built afresh from the saved positions: the same physics, the force sums in another
// order wherever a contact formed or broke since the saved run's last build, so the run
// stays within round-off of the unbroken one over a short stretch (bitwise only if no
// contact changed in between).
TEST_P(CheckpointRestart, WithoutListPositionsRestartsWithinRoundOff) {
  const int dim = GetParam();
  const RestartedRun r = restart_through_file(dim, false, 400);
  EXPECT_TRUE(r.read.list_position.empty());
  ASSERT_EQ(r.a.id, r.b.id);
  ASSERT_GT(r.a.contact_count(), 10u);
  double worst = 0;
  for (std::size_t k = 0; k < r.a.position.size(); ++k) worst = std::max(worst, std::fabs(r.a.position[k] - r.b.position[k]));
  EXPECT_LT(worst, 1e-9);  // m; grains of 0.1 m radius
  std::printf("  %dD: largest position difference after the restart %.3g m\n", dim, worst);
}

// Grains that crossed a periodic side before the checkpoint (wrapped into the box at the
// 1000-step sort, their image counts changed): the displacements after the restart are
// the unbroken run's bit for bit, which they are only when the checkpoint keeps the
// image counts and the unwrapped reference (format 2) instead of folding them together.
TEST_P(CheckpointRestart, AcrossPeriodicSidesDisplacementsAreBitwise) {
  const int dim = GetParam();
  ScratchDir dir;
  SmallBed bed = make_bed(dim);
  for (std::size_t k = 0; k < bed.particles.size(); ++k)
    if (bed.particles.kind[k] == ParticleKind::grain) bed.particles.velocity[3 * k] += 6.0;  // m/s, the whole bed drifts along x
  auto unbroken = make_engine(dim, ContactLaw::hooke, true, bed.config, bed.particles);
  unbroken->setup();
  unbroken->set_reference();
  unbroken->advance(1100);  // past the sort at step 1000
  CheckpointState saved = unbroken->checkpoint();
  saved.bed_hash = "0123456789abcdef";
  ASSERT_EQ(saved.image.size(), saved.id.size() * static_cast<std::size_t>(dim));
  EXPECT_TRUE(std::any_of(saved.image.begin(), saved.image.end(), [](std::int32_t i) { return i != 0; }))
      << "no grain crossed a periodic side: the test tests nothing";
  write_checkpoint(dir / "drift.h5", saved);
  auto restarted = make_engine(dim, ContactLaw::hooke, true, bed.config, bed.particles);
  restarted->restore(read_checkpoint(dir / "drift.h5", saved.bed_hash));
  unbroken->advance(300);
  restarted->advance(300);
  Snapshot a, b;
  unbroken->snapshot(all_fields(), a);
  restarted->snapshot(all_fields(), b);
  crater::testing::expect_same_frame(a, b);
}

INSTANTIATE_TEST_SUITE_P(Dimensions, CheckpointRestart, ::testing::Values(2, 3),
                         [](const auto& info) { return std::to_string(info.param) + "D"; });

TEST(EngineOutput, FramesThroughArchiveAndVtuUnchanged) {
  ScratchDir dir;
  const SmallBed bed = make_bed(2);
  auto engine = make_engine(2, ContactLaw::hooke, true, bed.config, bed.particles);
  engine->setup();
  engine->set_reference();
  OutputSpec output;
  output.hdf5_interval = 100;
  output.vtu_interval = 100;
  const auto sinks = make_output_sinks(output);
  ASSERT_EQ(sinks.size(), 2u);
  const RunInfo info{nullptr, nullptr, dir.path().string()};
  SnapshotFields fields;
  for (const auto& sink : sinks) {
    sink->begin(info);
    fields |= sink->fields();
    EXPECT_EQ(sink->interval(), 100);
  }
  std::vector<Snapshot> frames;
  for (int f = 0; f < 3; ++f) {
    engine->advance(100);
    frames.emplace_back();
    engine->snapshot(fields, frames.back());
    for (const auto& sink : sinks) sink->write(frames.back());
  }
  for (const auto& sink : sinks) sink->end();

  Hdf5ArchiveSource source((dir / "run.h5").string());
  ASSERT_EQ(source.frame_count(), 3u);
  const VtuSeries series = read_vtu_series((dir / "vtu").string());
  ASSERT_EQ(series.frames.size(), 3u);
  for (std::size_t f = 0; f < 3; ++f) {
    crater::testing::expect_same_frame(source.read(f), frames[f]);
    std::size_t wall = 0;
    for (auto j : frames[f].contact_j) wall += j == kWallIndex;
    EXPECT_GT(wall, 0u);
    EXPECT_EQ(series.frames[f].points, static_cast<vtkIdType>(frames[f].particle_count() + wall));
    EXPECT_EQ(series.frames[f].cells, static_cast<vtkIdType>(frames[f].particle_count() + frames[f].contact_count()));
    EXPECT_EQ(series.frames[f].time, frames[f].time);
  }
}
