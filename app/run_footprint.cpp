#include "app/run_footprint.hpp"

#include <malloc.h>
#include <omp.h>

#include <algorithm>
#include <vector>

#include "sim/decomposed_engine.hpp"
#include "sim/resident_memory.hpp"
#include "sim/run_setup.hpp"

namespace crater {

void log_memory(RunLog& log, std::size_t particles, MPI_Comm comm) {
  // what the run holds, not what the allocator kept of what it freed (the bed as read, the
  // frames and checkpoints gathered on rank 0)
  malloc_trim(0);
  const ResidentMemory m = resident_memory();
  int ranks = 1;
  std::vector<std::int64_t> all{m.now, m.peak};
  if (comm != MPI_COMM_NULL) {
    MPI_Comm_size(comm, &ranks);
    all.resize(2 * static_cast<std::size_t>(ranks));
    const std::int64_t mine[2] = {m.now, m.peak};
    MPI_Gather(mine, 2, MPI_INT64_T, all.data(), 2, MPI_INT64_T, 0, comm);
  }
  std::int64_t now_lo = all[0], now_hi = all[0], peak_lo = all[1], peak_hi = all[1], sum = 0;
  for (int r = 0; r < ranks; ++r) {
    const std::int64_t now = all[2 * static_cast<std::size_t>(r)], peak = all[2 * static_cast<std::size_t>(r) + 1];
    now_lo = std::min(now_lo, now); now_hi = std::max(now_hi, now);
    peak_lo = std::min(peak_lo, peak); peak_hi = std::max(peak_hi, peak);
    sum += now;
  }
  if (m.now == 0) return;  // (no /proc)
  const double mb = 1024.0 * 1024.0, per = particles > 0 ? static_cast<double>(sum) / static_cast<double>(particles) : 0.0;
  if (ranks == 1)
    log.printf("memory           %.0f MB resident at the end, %.0f MB at the peak; %.0f bytes per particle", now_hi / mb,
               peak_hi / mb, per);
  else
    log.printf("memory           per rank %.0f-%.0f MB resident at the end, %.0f-%.0f MB at the peak; %.0f bytes per particle "
               "over the %d ranks",
               now_lo / mb, now_hi / mb, peak_lo / mb, peak_hi / mb, per, ranks);
}

void log_ranks(RunLog& log, const Scene& scene, const DerivedParameters& p, int ranks, const std::string& which) {
  const EngineConfig c = engine_config(scene, p);
  log.printf("ranks            %d MPI ranks%s x %d threads: %s, ghosts within %.6g m (D_max + skin) of a rank's (docs/parallel.md)",
             ranks, which.c_str(), omp_get_max_threads(), bricks_for(c, scene.dimension, ranks).describe().c_str(),
             ghost_reach(c, 0.5 * p.d_max));
}

void log_decomposition(RunLog& log, const Engine& decomposed) {
  const DecompositionCounts c = decomposition_counts(decomposed);
  log.printf("decomposition    per rank %lld-%lld grains owned, %lld-%lld ghosts at the end; a ghost refresh brings a rank at "
             "most %.4g kB a step",
             static_cast<long long>(c.owned_min), static_cast<long long>(c.owned_max), static_cast<long long>(c.ghosts_min),
             static_cast<long long>(c.ghosts_max), static_cast<double>(c.refresh_bytes_max) / 1024.0);
}

}  // namespace crater
