#pragma once
// The run log's line on the memory a run holds at its end and held at its peak: of this
// process, or of every rank of `comm` (collective; MPI_COMM_NULL: this process alone), with
// the bytes per particle of the run (the resident memory of every rank, summed, over the
// run's particles).
#include <mpi.h>

#include <cstddef>

#include "sim/run_log.hpp"

namespace crater {

void log_memory(RunLog& log, std::size_t particles, MPI_Comm comm);

}  // namespace crater
