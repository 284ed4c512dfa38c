#pragma once
// What a run holds, for the end of its log: the memory resident at its end and at its peak,
// of this process or of every rank of `comm` (collective; MPI_COMM_NULL: this process
// alone), with the bytes per particle of the run (the resident memory of every rank, summed,
// over the run's particles); and over ranks, how the run is cut and how its grains lie on
// the ranks.
#include <mpi.h>

#include <cstddef>
#include <string>

#include "sim/derived_parameters.hpp"
#include "sim/engine.hpp"
#include "sim/run_log.hpp"
#include "sim/scene.hpp"

namespace crater {

void log_memory(RunLog& log, std::size_t particles, MPI_Comm comm);
// The `ranks` line of a run shared among `ranks` MPI ranks (`which`: which ranks they are, or
// empty): the threads, the bricks and the ghosts' reach.
void log_ranks(RunLog& log, const Scene& scene, const DerivedParameters& p, int ranks, const std::string& which);
// How a decomposed engine's grains lie over its ranks at the end (decomposition_counts,
// collective).
void log_decomposition(RunLog& log, const Engine& decomposed);

}  // namespace crater
