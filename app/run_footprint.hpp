#pragma once
// What a run holds, for the end of its log: the memory resident at its end and at its peak,
// of this process or of every rank of `comm` (collective; MPI_COMM_NULL: this process
// alone), with the bytes per particle of the run (the resident memory of every rank, summed,
// over the run's particles); and over ranks, how its grains lie on them.
#include <mpi.h>

#include <cstddef>

#include "sim/engine.hpp"
#include "sim/run_log.hpp"

namespace crater {

void log_memory(RunLog& log, std::size_t particles, MPI_Comm comm);
// How a decomposed engine's grains lie over its ranks at the end (decomposition_counts,
// collective).
void log_decomposition(RunLog& log, const Engine& decomposed);

}  // namespace crater
