// crater against LAMMPS on the same work (BENCHMARKS.md, table 1): one impact scene, its
// bed from a LAMMPS data file, the intruder placed and launched by crater and written into
// a second data file that both codes start from; same parameters, same skin; LAMMPS and
// crater alternate, at 1 and 2 cores, `--repeats` times. Prints a Markdown table of
// medians (min, max) of atom-steps per second and the ratio, and the largest position
// difference between the two codes at the end.
//
// usage: lammps_comparison SCENE.toml BED.data [--steps N] [--repeats R] [--work DIR]
//                          [--crater-only CORES]
// --crater-only times crater alone at CORES threads (for profiling) and prints a digest of
// the final positions, so that two builds can be checked for bitwise-equal trajectories.
// --decomposed THREADS, under mpirun: crater alone, the run shared among the MPI ranks
// (sim/decomposed_engine.hpp), THREADS threads each; rank 0 prints the slowest rank's
// advance() time and the digest of the final positions ordered by id, which --crater-only
// prints too (the same for a trajectory bitwise one rank's).
// --tile N: the bed N times side by side along x (a periodic axis), the box N times as wide,
// the intruder at its middle: a bed of N times the grains for the size benchmarks.
#include <mpi.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "bench/lammps_reference.hpp"
#include "bench/spread.hpp"
#include "sim/decomposed_engine.hpp"
#include "sim/derived_parameters.hpp"
#include "sim/lammps_data.hpp"
#include "sim/run_setup.hpp"

using namespace crater;


int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s SCENE.toml BED.data [--steps N] [--repeats R] [--work DIR] [--crater-only CORES]\n", argv[0]);
    return 2;
  }
  std::string scene_path = argv[1], bed_path = argv[2], work = "/tmp/crater_lammps_comparison";
  long steps = 10000;
  int repeats = 5;
  int crater_only = 0, decomposed = 0, tile = 1;
  for (int k = 3; k + 1 < argc; k += 2) {
    std::string o = argv[k];
    if (o == "--steps") steps = std::atol(argv[k + 1]);
    else if (o == "--repeats") repeats = std::atoi(argv[k + 1]);
    else if (o == "--work") work = argv[k + 1];
    else if (o == "--crater-only") {
      crater_only = std::atoi(argv[k + 1]);
      if (crater_only < 1) { std::fprintf(stderr, "--crater-only: a thread count >= 1, got '%s'\n", argv[k + 1]); return 2; }
    }
    else if (o == "--tile") {
      tile = std::atoi(argv[k + 1]);
      if (tile < 1) { std::fprintf(stderr, "--tile: a count >= 1, got '%s'\n", argv[k + 1]); return 2; }
    }
    else if (o == "--decomposed") {
      decomposed = std::atoi(argv[k + 1]);
      if (decomposed < 1) { std::fprintf(stderr, "--decomposed: a thread count >= 1, got '%s'\n", argv[k + 1]); return 2; }
    }
    else { std::fprintf(stderr, "unknown option %s\n", o.c_str()); return 2; }
  }
  int rank = 0, ranks = 1;
  if (decomposed > 0) {
    MPI_Init(&argc, &argv);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &ranks);
    work += "/rank" + std::to_string(rank);  // every rank writes its own copy of the start
  }
  // the final positions ordered by id, summed as crater_only's digest is
  const auto id_digest = [](const Snapshot& s) {
    std::vector<std::size_t> order(s.particle_count());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return s.id[a] < s.id[b]; });
    double digest = 0;
    for (std::size_t k : order)
      for (int d = 0; d < 3; ++d) digest = digest * 0.999 + s.position[3 * k + d];
    return digest;
  };
  try {
    Scene scene = load_scene(scene_path);
    scene.bed.source = BedSource::lammps_data;
    scene.bed.file = bed_path;
    DerivedParameters p = derive_parameters(scene);
    EngineConfig cfg = engine_config(scene, p);
    cfg.ledger = false;  // LAMMPS keeps no energy ledger either
    ParticleInit bed = bed_from_lammps_data(scene, p).grains;
    if (tile > 1) {
      if (!scene.box.periodic_x) throw InputError("--tile: the scene's box is not periodic along x");
      const double w = scene.box.width;
      std::int64_t top = 0;
      for (auto i : bed.id) top = std::max(top, i);
      ParticleInit tiled;
      for (int t = 0; t < tile; ++t)
        for (std::size_t k = 0; k < bed.size(); ++k) {
          double x[3] = {bed.position[3 * k], bed.position[3 * k + 1], bed.position[3 * k + 2]};
          x[0] = x[0] - w * std::floor(x[0] / w) + t * w;
          tiled.add(bed.id[k] + t * top, bed.kind[k], bed.radius[k], bed.mass[k], x, &bed.velocity[3 * k], &bed.omega[3 * k]);
        }
      bed = std::move(tiled);
      scene.box.width *= tile;
      scene.grains.count *= tile;
      p = derive_parameters(scene);
      cfg = engine_config(scene, p);
      cfg.ledger = false;
    }
    std::filesystem::create_directories(work);

    // Place and launch the intruder as crater run does, then write the common start.
    auto e0 = make_scene_engine(scene, p, bed);
    e0->setup();
    Snapshot snap;
    e0->snapshot(SnapshotFields{}, snap);
    IntruderPlacement ip = place_intruder(scene, p, snap);
    ParticleInit start = bed;
    std::int64_t next_id = 0;
    for (auto id : start.id) next_id = std::max(next_id, id + 1);
    start.add(next_id, ParticleKind::intruder, ip.radius, ip.mass, ip.position.data(), ip.velocity.data());
    std::array<double, 3> lo = {0, 0, 0}, hi = {scene.box.width, scene.dimension == 3 ? scene.box.depth : scene.box.height, 0};
    const int v = scene.dimension - 1;
    hi[v] = scene.box.height;
    lo[v] = -p.d_max;
    if (scene.dimension == 2) { lo[2] = -0.5 * p.d_max; hi[2] = 0.5 * p.d_max; }
    const std::string start_file = work + "/start.data";
    const int types = write_lammps_data(start_file, start, lo, hi);
    const ParticleInit start_read = lammps_particles(read_lammps_data(start_file), scene.dimension, types);

    testing::LammpsRun lr;
    lr.dimension = scene.dimension;
    lr.law = scene.contact.law;
    lr.mass_model = scene.grains.mass_model;
    lr.config = cfg;
    lr.data_file = start_file;
    lr.steps = steps;
    lr.multi = true;
    lr.final_dump = true;

    const double atoms = static_cast<double>(start_read.size());
    // crater's impact on `cores` threads from the common start: advance()'s wall time (s)
    // and the number of list builds, and the final state in `s`
    struct CraterRun {
      double seconds;
      std::int64_t list_builds;
    };
    auto run_crater = [&](int cores, Snapshot& s) {
      omp_set_num_threads(cores);
      auto e = make_scene_engine(scene, p, start_read, false);  // no ledger: LAMMPS keeps none
      e->setup();
      auto t0 = std::chrono::steady_clock::now();
      e->advance(steps);
      const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      e->snapshot(SnapshotFields{}, s);
      return CraterRun{sec, e->rebuild_count()};
    };
    if (decomposed > 0) {
      std::vector<double> secs;
      for (int rep = 0; rep < repeats; ++rep) {
        omp_set_num_threads(decomposed);
        // each rank's share of the start, set up once decomposed, as crater run starts
        ParticleInit mine = start_read;
        share_of_rank(cfg, scene.dimension, max_grain_radius(mine), MPI_COMM_WORLD).keep(mine);
        auto e = decompose(make_scene_engine(scene, cfg, mine), cfg, MPI_COMM_WORLD);
        e->setup();
        MPI_Barrier(MPI_COMM_WORLD);
        auto t0 = std::chrono::steady_clock::now();
        e->advance(steps);
        double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), slowest = 0;
        MPI_Allreduce(&sec, &slowest, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
        Snapshot s;
        e->snapshot(SnapshotFields{}, s);
        secs.push_back(slowest);
        if (rank == 0)
          std::printf("crater, %d rank(s) x %d thread(s): %.4f s, %.4e atom-steps/s, %lld list builds, id-ordered digest %.17g\n", ranks,
                      decomposed, slowest, atoms * static_cast<double>(steps) / slowest, static_cast<long long>(e->rebuild_count()),
                      id_digest(s));
      }
      const bench::Spread c = bench::spread(secs);
      if (rank == 0) std::printf("median %.4f s [%.4f, %.4f]\n", c.median, c.min, c.max);
      MPI_Finalize();
      return 0;
    }
    if (crater_only > 0) {
      std::vector<double> secs;
      for (int rep = 0; rep < repeats; ++rep) {
        Snapshot s;
        const CraterRun run = run_crater(crater_only, s);
        secs.push_back(run.seconds);
        double digest = 0;  // order-dependent, so any change of any bit shows
        for (std::size_t k = 0; k < s.position.size(); ++k) digest = digest * 0.999 + s.position[k];
        std::printf("crater, %d thread(s): %.4f s, %.4e atom-steps/s, %lld list builds, position digest %.17g, id-ordered digest %.17g\n",
                    crater_only, secs.back(), atoms * static_cast<double>(steps) / secs.back(),
                    static_cast<long long>(run.list_builds), digest, id_digest(s));
      }
      const bench::Spread c = bench::spread(secs);
      std::printf("median %.4f s [%.4f, %.4f]\n", c.median, c.min, c.max);
      return 0;
    }
    std::vector<double> lmp_rate[3], crater_rate[3];
    double worst_diff = 0;
    for (int rep = 0; rep < repeats; ++rep) {
      for (int cores : {1, 2}) {
        lr.ranks = cores;
        lr.work_dir = work + "/lammps_" + std::to_string(cores);
        testing::LammpsResult ref = testing::run_lammps(lr);
        lmp_rate[cores].push_back(atoms * static_cast<double>(steps) / ref.loop_seconds);

        Snapshot s;
        const double sec = run_crater(cores, s).seconds;
        crater_rate[cores].push_back(atoms * static_cast<double>(steps) / sec);
        std::fprintf(stderr, "repeat %d, %d core(s): LAMMPS %.3g s, crater %.3g s\n", rep + 1, cores, ref.loop_seconds, sec);

        for (std::size_t k = 0; k < s.particle_count(); ++k) {
          auto it = ref.atoms.find(s.id[k]);
          if (it == ref.atoms.end()) continue;
          for (int d = 0; d < scene.dimension; ++d) {
            double diff = s.position[3 * k + d] - it->second.x[d];
            if (s.periodic[d]) { double len = s.box_hi[d] - s.box_lo[d]; diff -= len * std::nearbyint(diff / len); }
            worst_diff = std::max(worst_diff, std::fabs(diff));
          }
        }
      }
    }
    std::printf("| cores | LAMMPS atom-steps/s (median [min, max]) | crater atom-steps/s (median [min, max]) | crater / LAMMPS (medians) |\n");
    std::printf("|---|---|---|---|\n");
    for (int cores : {1, 2}) {
      const bench::Spread l = bench::spread(lmp_rate[cores]), c = bench::spread(crater_rate[cores]);
      std::printf("| %d | %.3e [%.3e, %.3e] | %.3e [%.3e, %.3e] | %.2f |\n", cores, l.median, l.min, l.max, c.median, c.min, c.max,
                  c.median / l.median);
    }
    std::printf("\n%.0f atoms, %ld steps, %d repeats; largest position difference between the codes at the end: %.3g m (%.3g D_p)\n",
                atoms, steps, repeats, worst_diff, worst_diff / p.d_p);
  } catch (const std::exception& ex) {
    std::fprintf(stderr, "lammps_comparison: %s\n", ex.what());
    return 1;
  }
  return 0;
}
