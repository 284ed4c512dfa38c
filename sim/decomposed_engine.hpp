#pragma once
// One run over the ranks of an MPI communicator, behind the interface of one engine: each
// rank's engine holds the grains of its slab and the ghosts around them
// (slab_decomposition.hpp), and what the run reads back is the whole run's, the same on
// every rank: snapshot() and checkpoint() gather every rank's owned grains (ordered by id,
// the intruder last), the intruder and the wall force are summed over the ranks inside the
// step, the largest overlap and the grain statistics are reduced. Every rank calls every
// method in the same order (the run loop is the same on all); the trajectory is bitwise the
// run on one rank. Not built over several ranks: frames with contacts, the energy ledger,
// FIRE and held grains (bed preparation), restore().
#include <mpi.h>

#include <memory>

#include "sim/engine.hpp"

namespace crater {

// `engine`: every grain of the run, set up or restored, the same on every rank; `config`
// the one it was made with (box, skin).
std::unique_ptr<Engine> decompose(std::unique_ptr<Engine> engine, const EngineConfig& config, MPI_Comm comm);

}  // namespace crater
