#pragma once
// The engine of a run shared among the ranks of an MPI communicator (sim/decomposed_engine.hpp),
// each rank starting from its share of the grains (sim/brick_share.hpp) and building its
// engine from it, so that no rank holds the engine of the whole run: a bed's checkpoint is
// read in part (read_checkpoint_part: no rank holds the whole of it either), as crater run
// reads a run's checkpoint on resume; a LAMMPS data file is read whole, then cut to the
// share. No energy ledger (not built over ranks).
#include <mpi.h>

#include <memory>

#include "sim/checkpoint_state.hpp"
#include "sim/derived_parameters.hpp"
#include "sim/engine.hpp"
#include "sim/run_log.hpp"
#include "sim/scene.hpp"

namespace crater {

// The scene's bed, which must exist (a LAMMPS data file, a checkpoint, or the bed cache's
// copy of a pour or pack: obtain_bed prepares it), ready to advance.
std::unique_ptr<Engine> decomposed_bed(const Scene& scene, const DerivedParameters& p, RunLog& log, MPI_Comm comm);
// A run from its checkpoint (or a bed's), every rank given the whole of it: `state` is left
// holding this rank's share.
std::unique_ptr<Engine> decomposed_restore(const Scene& scene, const DerivedParameters& p, CheckpointState& state, MPI_Comm comm);

}  // namespace crater
