// BENCHMARKS.md table 2: cost per step and memory per grain against the grain count.
// Beds are the synthetic lattice beds of bench/synthetic_frame.hpp (grains touching their
// lattice neighbours and the wall, the box as wide as the reference beds), run with the
// contact law of the reference scenes (Hooke, friction, gravity, no ledger, no output);
// after 200 untimed steps, `--steps` steps are timed `--repeats` times (median, min, max).
// Memory: the resident set after the engine is set up, minus before, per grain.
// usage: cost_growth [--steps N] [--repeats R] [--dim 2|3]
#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "bench/spread.hpp"
#include "bench/synthetic_frame.hpp"
#include "sim/derived_parameters.hpp"
#include "sim/run_setup.hpp"

using namespace crater;

namespace {
double resident_bytes() {
  std::ifstream f("/proc/self/statm");
  long pages_total = 0, pages_resident = 0;
  f >> pages_total >> pages_resident;
  return static_cast<double>(pages_resident) * static_cast<double>(sysconf(_SC_PAGESIZE));
}
}  // namespace

int main(int argc, char** argv) {
  long steps = 1000;
  int repeats = 5, only_dim = 0;
  const char* usage = "usage: cost_growth [--steps N >= 1] [--repeats R >= 1] [--dim 2|3]\n";
  for (int k = 1; k < argc; k += 2) {
    const std::string o = argv[k];
    if (o != "--steps" && o != "--repeats" && o != "--dim") {
      std::fprintf(stderr, "cost_growth: unknown option '%s'\n%s", o.c_str(), usage);
      return 2;
    }
    if (k + 1 >= argc) { std::fprintf(stderr, "cost_growth: %s needs a value\n%s", o.c_str(), usage); return 2; }
    const long value = std::atol(argv[k + 1]);
    if (o == "--steps" && value >= 1) steps = value;
    else if (o == "--repeats" && value >= 1) repeats = static_cast<int>(value);
    else if (o == "--dim" && (value == 2 || value == 3)) only_dim = static_cast<int>(value);
    else { std::fprintf(stderr, "cost_growth: bad option or value '%s %s'\n%s", o.c_str(), argv[k + 1], usage); return 2; }
  }
  std::printf("threads %d, %ld steps x %d repeats\n\n", omp_get_max_threads(), steps, repeats);
  std::printf("| dim | grains | contacts | ms/step (median [min, max]) | ns per grain-step | memory (bytes/grain) |\n|---|---|---|---|---|---|\n");
  for (int dim : {2, 3}) {
    if (only_dim && dim != only_dim) continue;
    const Scene scene = load_scene(std::string(CRATER_SOURCE_DIR) + (dim == 2 ? "/scenes/2d_reference_10000.toml" : "/scenes/3d_reference_50000.toml"));
    const DerivedParameters p = derive_parameters(scene);
    const std::vector<long> counts = dim == 2 ? std::vector<long>{2500, 5000, 10000, 20000, 40000}
                                              : std::vector<long>{10000, 25000, 50000, 100000, 250000};
    for (long n : counts) {
      const Snapshot s = make_synthetic_frame(dim, n, 1);
      ParticleInit bed;
      for (std::size_t k = 0; k < s.particle_count(); ++k) {
        if (s.kind[k] != ParticleKind::grain) continue;
        bed.add(s.id[k], ParticleKind::grain, s.radius[k], s.mass[k], &s.position[3 * k]);
      }
      Scene sc = scene;
      sc.box.width = s.box_hi[0] - s.box_lo[0];
      if (dim == 3) sc.box.depth = s.box_hi[1] - s.box_lo[1];
      sc.box.height = s.box_hi[dim - 1] - s.box_lo[dim - 1];
      const double before = resident_bytes();
      auto e = make_scene_engine(sc, p, bed, false);
      e->setup();
      e->advance(200);
      const double bytes = (resident_bytes() - before) / static_cast<double>(bed.size());
      std::vector<double> ms;
      for (int r = 0; r < repeats; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        e->advance(steps);
        ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() / static_cast<double>(steps));
      }
      const bench::Spread t = bench::spread(ms);
      Snapshot c;
      SnapshotFields f;
      f.contacts = true;
      e->snapshot(f, c);
      std::printf("| %d | %zu | %zu | %.3f [%.3f, %.3f] | %.1f | %.0f |\n", dim, bed.size(), c.contact_count(), t.median,
                  t.min, t.max, 1e6 * t.median / static_cast<double>(bed.size()), bytes);
      std::fflush(stdout);
    }
  }
  return 0;
}
