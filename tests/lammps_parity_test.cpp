// LAMMPS parity: the same data file run by the Debian `lmp` and by crater with the same
// parameters; after 1000 steps every position agrees to 1e-8 of a diameter and the summed
// force on the bottom wall to 1e-6 relative. Friction, rotation, the wall and gravity are on.
// Built a second time for mpirun (CRATER_PARITY_OVER_RANKS, tests/mpi/CMakeLists.txt): the
// same test with crater's run shared among the ranks (sim/decomposed_engine.hpp), each rank
// against its own LAMMPS run, without the ledger (not distributed).
#include <gtest/gtest.h>
#ifdef CRATER_PARITY_OVER_RANKS
#include <mpi.h>

#include "sim/decomposed_engine.hpp"
#endif

#include <cmath>
#include <filesystem>
#include <random>

#include "sim/derived_parameters.hpp"
#include "sim/engine.hpp"
#include "sim/lammps_data.hpp"
#include "bench/lammps_reference.hpp"

using namespace crater;
using namespace crater::testing;
namespace fs = std::filesystem;

namespace {

struct ParityCase {
  const char* name;
  int dim;
  ContactLaw law;
  MassModel model;
  bool intruder;
};

// A jittered lattice of grains with small random velocities and spins, just touching the
// wall: many contacts form within the first steps.
ParticleInit make_bed(int dim, MassModel model, std::array<double, 3>& lo, std::array<double, 3>& hi, bool intruder,
                      double density) {
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> u(-1, 1);
  const double d1 = 0.2, d2 = 0.28;
  const int nx = dim == 2 ? 25 : 8, ny = dim == 2 ? 1 : 8, nz = dim == 2 ? 24 : 9;
  const double a = 0.285;  // lattice spacing, slightly above the large diameter
  lo = {0, 0, 0};
  hi = {nx * a, dim == 2 ? 60.0 : ny * a, dim == 2 ? 0 : 60.0};
  if (dim == 2) { lo[1] = -0.5; lo[2] = -0.5; hi[2] = 0.5; }
  else lo[2] = -0.5;
  ParticleInit p;
  std::int64_t id = 1;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        double diam = (id % 2) ? d1 : d2;
        if (dim == 3) diam = d1 * (1.0 + 0.15 * (id % 3));
        double r = 0.5 * diam;
        double x[3] = {(i + 0.5) * a + 0.02 * u(rng), 0, 0};
        double h = r + k * a * 0.93 + 0.01 * std::fabs(u(rng));
        if (dim == 2) x[1] = h; else { x[1] = (j + 0.5) * a + 0.02 * u(rng); x[2] = h; }
        double v[3] = {0.3 * u(rng), 0.3 * u(rng), dim == 3 ? 0.3 * u(rng) : 0.0};
        double w[3] = {dim == 3 ? 2 * u(rng) : 0.0, dim == 3 ? 2 * u(rng) : 0.0, 2 * u(rng)};
        double vol = (dim == 2 && model == MassModel::disc) ? M_PI * r * r : 4.0 * M_PI / 3.0 * r * r * r;
        p.add(id++, ParticleKind::grain, r, density * vol, x, v, w);
      }
  if (intruder) {
    double R = 2 * d1;
    double x[3] = {0.5 * nx * a, 0, 0};
    double top = nz * a * 0.93 + R + 0.2;
    if (dim == 2) x[1] = top; else { x[1] = 0.5 * ny * a; x[2] = top; }
    double v[3] = {0, 0, 0};
    v[dim - 1] = -2.0;
    double vol = (dim == 2 && model == MassModel::disc) ? M_PI * R * R : 4.0 * M_PI / 3.0 * R * R * R;
    p.add(id++, ParticleKind::intruder, R, density * vol, x, v);
  }
  return p;
}

class LammpsParity : public ::testing::TestWithParam<ParityCase> {};

TEST_P(LammpsParity, PositionsAndWallForceAgree) {
  if (!lammps_available()) GTEST_SKIP() << "lmp not installed (scripts/install-deps.sh installs it)";
  const ParityCase c = GetParam();
  const double density = 100.0;
  std::array<double, 3> lo{}, hi{};
  ParticleInit bed = make_bed(c.dim, c.model, lo, hi, c.intruder, density);
  std::string name = std::string("crater_parity_") + c.name;
#ifdef CRATER_PARITY_OVER_RANKS
  // a directory per rank and per rank count: the test runs under 2 and 3 ranks, at the same
  // time when ctest runs tests in parallel
  int rank = 0, ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  name += "_of" + std::to_string(ranks) + "_rank" + std::to_string(rank);
#endif
  fs::path dir = fs::temp_directory_path() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string data = (dir / "bed.data").string();
  const int types = write_lammps_data(data, bed, lo, hi);
  const ParticleInit particles = lammps_particles(read_lammps_data(data), c.dim, c.intruder ? types : 0);

  EngineConfig cfg;
  const double m_small = particles.mass[0];
  const double meff = 0.5 * m_small;
  if (c.law == ContactLaw::hooke) {
    cfg.k_n = 2e5;
    cfg.gamma_n = hooke_gamma_from_restitution(cfg.k_n, meff, 0.7);
  } else {
    cfg.k_n = 1e6;
    cfg.gamma_n = 2000.0;
  }
  cfg.k_t = cfg.k_n * 2.0 / 7.0;
  cfg.gamma_t = 0.5 * cfg.gamma_n;
  cfg.mu = 0.5;
  double tcol = c.law == ContactLaw::hooke ? hooke_collision_time(cfg.k_n, meff, cfg.gamma_n) : 2e-3;
  cfg.dt = tcol / 50;
  cfg.gravity = 9.8;
  cfg.box_lo = {lo[0], lo[1], lo[2]};
  cfg.box_hi = {hi[0], hi[1], hi[2]};
  cfg.box_lo[c.dim - 1] = 0.0;  // the wall
  cfg.periodic = {true, c.dim == 3, false};
  cfg.inertia_factor = c.model == MassModel::disc ? 0.5 : 0.4;
  cfg.skin = 0.02;
  cfg.intruder_skin = 0.3;
  cfg.max_overlap_fraction = 0.5;

  LammpsRun lr;
  lr.dimension = c.dim;
  lr.law = c.law;
  lr.mass_model = c.model;
  lr.config = cfg;
  lr.data_file = data;
  lr.work_dir = dir.string();
  lr.steps = 1000;
  LammpsResult ref = run_lammps(lr);

  // Both force loops: the ledger's per-entry one and the lane loop (no ledger, as in the
  // speed comparison against LAMMPS, BENCHMARKS.md table 1).
#ifdef CRATER_PARITY_OVER_RANKS
  for (bool ledger : {false}) {
#else
  for (bool ledger : {true, false}) {
#endif
    SCOPED_TRACE(ledger ? "with the energy ledger" : "without the ledger (lane loop)");
    cfg.ledger = ledger;
    auto engine = make_engine(c.dim, c.law, true, cfg, particles);
    engine->setup();
#ifdef CRATER_PARITY_OVER_RANKS
    engine = decompose(std::move(engine), cfg, MPI_COMM_WORLD);
#endif
    engine->advance(lr.steps);
    Snapshot s;
    SnapshotFields all;
    all.velocities = true;
    engine->snapshot(all, s);
#ifdef CRATER_PARITY_OVER_RANKS
    if (rank != 0) continue;  // (a frame with velocities is gathered on rank 0, every rank's grains)
#endif

    ASSERT_EQ(s.particle_count(), ref.atoms.size());
    double worst = 0;
    long long worst_id = -1;
    const double dmin = 0.2;
    for (std::size_t k = 0; k < s.particle_count(); ++k) {
      const auto& a = ref.atoms.at(s.id[k]);
      for (int d = 0; d < c.dim; ++d) {
        double diff = s.position[3 * k + d] - a.x[d];
        double len = hi[d] - lo[d];
        if (cfg.periodic[d]) diff -= len * std::nearbyint(diff / len);
        if (std::fabs(diff) > worst) { worst = std::fabs(diff); worst_id = s.id[k]; }
      }
    }
    RecordProperty(ledger ? "max_position_error_over_d" : "max_position_error_over_d_lane_loop", std::to_string(worst / dmin));
    std::printf("[%s%s] max |dx|/D = %.3g (id %lld); wall force crater %.10g lammps %.10g\n", c.name,
                ledger ? "" : ", lane loop", worst / dmin, worst_id, engine->wall_force()[c.dim - 1], ref.wall_force[c.dim - 1]);
    EXPECT_LT(worst / dmin, 1e-8) << "particle " << worst_id;
    const double fw = engine->wall_force()[c.dim - 1], fl = ref.wall_force[c.dim - 1];
    EXPECT_GT(std::fabs(fl), 0.0);
    EXPECT_LT(std::fabs(fw - fl), 1e-6 * std::fabs(fl));
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, LammpsParity,
    ::testing::Values(ParityCase{"hooke_2d_sphere", 2, ContactLaw::hooke, MassModel::sphere, false},
                      ParityCase{"hooke_2d_disc_intruder", 2, ContactLaw::hooke, MassModel::disc, true},
                      ParityCase{"hertz_2d_sphere", 2, ContactLaw::hertz, MassModel::sphere, false},
                      ParityCase{"hooke_3d", 3, ContactLaw::hooke, MassModel::sphere, false},
                      ParityCase{"hertz_3d_intruder", 3, ContactLaw::hertz, MassModel::sphere, true}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
