// The outputs with the real engine: a checkpoint taken mid-run, written, read back and
// restored continues bitwise like the run never stopped (2D and 3D); engine frames go
// through run.h5 and the VTU series unchanged.
#include <gtest/gtest.h>

#include <cmath>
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

TEST_P(CheckpointRestart, ThroughTheFileIsBitwise) {
  const int dim = GetParam();
  ScratchDir dir;
  const SmallBed bed = make_bed(dim);
  auto unbroken = make_engine(dim, ContactLaw::hooke, true, bed.config, bed.particles);
  unbroken->setup();
  unbroken->set_reference();
  unbroken->advance(400);

  CheckpointState state = unbroken->checkpoint();
  state.bed_hash = "0123456789abcdef";
  const std::string path = dir / "bed.h5";
  write_checkpoint(path, state);
  auto restarted = make_engine(dim, ContactLaw::hooke, true, bed.config, bed.particles);
  restarted->restore(read_checkpoint(path, state.bed_hash));

  unbroken->advance(400);
  restarted->advance(400);
  Snapshot a, b;
  unbroken->snapshot(all_fields(), a);
  restarted->snapshot(all_fields(), b);
  ASSERT_GT(a.contact_count(), 10u);
  // CheckpointState has no per-grain dissipated energy (sim/checkpoint_state.hpp), so the
  // restarted engine counts it from the restart on; everything else must be identical.
  EXPECT_NE(a.dissipated, b.dissipated);
  a.dissipated.clear();
  b.dissipated.clear();
  crater::testing::expect_same_frame(a, b);
  const EnergyLedger ea = unbroken->energy(), eb = restarted->energy();
  EXPECT_EQ(ea.kinetic_translation, eb.kinetic_translation);
  EXPECT_EQ(ea.elastic_tangential, eb.elastic_tangential);
  EXPECT_EQ(ea.dissipated_normal_damping, eb.dissipated_normal_damping);
  EXPECT_EQ(ea.dissipated_sliding, eb.dissipated_sliding);
  EXPECT_EQ(ea.total(), eb.total());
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
