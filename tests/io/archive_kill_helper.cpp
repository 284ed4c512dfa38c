// Writes synthetic frames into an archive forever, printing each frame's index once it
// is flushed; the SIGKILL test kills it mid-run. usage: archive_kill_helper PATH GRAINS
#include <cstdio>
#include <cstdlib>

#include "bench/synthetic_frame.hpp"
#include "io/hdf5_archive_sink.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: archive_kill_helper PATH GRAINS\n");
    return 2;
  }
  crater::Hdf5ArchiveSink sink(100, argv[1]);
  sink.begin(crater::RunInfo{});
  const long grains = std::atol(argv[2]);
  for (std::uint64_t frame = 0; frame < 100000; ++frame) {
    sink.write(crater::make_synthetic_frame(2, grains, frame, static_cast<std::int64_t>(frame) * 100));
    std::printf("%llu\n", static_cast<unsigned long long>(frame));
    std::fflush(stdout);
  }
  return 0;
}
