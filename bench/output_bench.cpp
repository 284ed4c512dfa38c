// Output size and speed: bytes per grain per frame and write time per frame of run.h5
// and of the VTU series, for synthetic frames the size of the reference beds (2D: 10000
// grains, ~20000 contacts; 3D: 50000 grains, ~150000 contacts). Each format is measured
// in R runs (default 5), each writing N frames (default 3) into a fresh output; a run's
// time per frame is its mean, and the table gives the median over runs (and the range).
// Results in docs/output.md. usage: output_bench [--runs R] [--frames N] [--dir DIR]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "bench/spread.hpp"
#include "bench/synthetic_frame.hpp"
#include "io/hdf5_archive_sink.hpp"
#include "io/vtu_sink.hpp"

namespace fs = std::filesystem;
using namespace crater;

namespace {

struct Measurement {
  double median_seconds = 0, min_seconds = 0, max_seconds = 0;
  double bytes_per_frame = 0;
};

std::uintmax_t tree_bytes(const fs::path& p) {
  if (fs::is_regular_file(p)) return fs::file_size(p);
  std::uintmax_t total = 0;
  for (const auto& e : fs::recursive_directory_iterator(p))
    if (e.is_regular_file() && e.path().extension() == ".vtu") total += e.file_size();
  return total;
}

// `runs` times: a fresh sink from make_sink() writes `frames` frames (each timed), then
// the bytes it left at `output` are counted.
Measurement measure(const std::function<std::unique_ptr<SnapshotSink>()>& make_sink, const Snapshot& frame, int runs, int frames,
                    const fs::path& dir, const fs::path& output) {
  std::vector<double> per_run;
  Measurement m;
  for (int r = 0; r < runs; ++r) {
    fs::remove_all(dir);
    fs::create_directories(dir);
    auto sink = make_sink();
    sink->begin(RunInfo{});
    double total = 0;
    for (int f = 0; f < frames; ++f) {
      const auto start = std::chrono::steady_clock::now();
      sink->write(frame);
      total += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    sink->end();
    per_run.push_back(total / frames);
    m.bytes_per_frame = static_cast<double>(tree_bytes(output)) / frames;
  }
  const crater::bench::Spread t = crater::bench::spread(per_run);
  m.median_seconds = t.median;
  m.min_seconds = t.min;
  m.max_seconds = t.max;
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 5, frames = 3;
  fs::path dir = fs::temp_directory_path() / "crater_output_bench";
  for (int a = 1; a < argc; ++a) {
    if (!std::strcmp(argv[a], "--runs") && a + 1 < argc) runs = std::max(1, std::atoi(argv[++a]));
    else if (!std::strcmp(argv[a], "--frames") && a + 1 < argc) frames = std::max(1, std::atoi(argv[++a]));
    else if (!std::strcmp(argv[a], "--dir") && a + 1 < argc) dir = argv[++a];
    else {
      std::fprintf(stderr, "usage: output_bench [--runs R] [--frames N] [--dir DIR]\n");
      return 2;
    }
  }
  std::printf("%-4s %7s %8s  %-16s %12s %12s %14s %10s\n", "dim", "grains", "contacts", "format", "MB/frame", "B/grain", "ms/frame(med)",
              "range");
  struct Bed { int dimension; long grains; };
  for (const Bed bed : {Bed{2, 10000}, Bed{3, 50000}}) {
    const Snapshot frame = make_synthetic_frame(bed.dimension, bed.grains, 1);
    const double n = static_cast<double>(frame.particle_count());
    auto report = [&](const char* format, const Measurement& m) {
      std::printf("%-4d %7zu %8zu  %-16s %12.2f %12.1f %14.1f %5.0f-%.0f\n", bed.dimension, frame.particle_count(), frame.contact_count(),
                  format, m.bytes_per_frame / 1e6, m.bytes_per_frame / n, 1e3 * m.median_seconds, 1e3 * m.min_seconds, 1e3 * m.max_seconds);
      std::fflush(stdout);
    };
    for (int level : {0, 1, 4}) {
      hdf5::DatasetOptions options;
      options.deflate_level = level;
      auto make = [&] { return std::make_unique<Hdf5ArchiveSink>(1, (dir / "run.h5").string(), options); };
      const std::string name = level == 0 ? "hdf5 raw" : "hdf5 deflate=" + std::to_string(level);
      report(name.c_str(), measure(make, frame, runs, frames, dir, dir / "run.h5"));
    }
    for (auto [compression, name] : {std::pair{VtuCompression::lz4, "vtu lz4"}, std::pair{VtuCompression::zlib, "vtu zlib"},
                                     std::pair{VtuCompression::none, "vtu raw"}}) {
      auto make = [&, c = compression] { return std::make_unique<VtuSink>(1, (dir / "vtu").string(), c); };
      report(name, measure(make, frame, runs, frames, dir, dir / "vtu"));
    }
  }
  fs::remove_all(dir);
  return 0;
}
