#pragma once
// One run over the ranks of an MPI communicator, behind the interface of one engine: each
// rank's engine holds the grains of its slab and the ghosts around them
// (slab_decomposition.hpp), and what the run reads back is the whole run's, the same on
// every rank: snapshot() gathers every rank's owned grains (ordered by id, the intruder
// last) and their contacts (ordered by their two particles), checkpoint() the grains in one
// rank's order with their histories, the intruder and the wall force are summed over the
// ranks inside the step, the largest overlap and the grain statistics are reduced;
// restore() decomposes the restored run afresh. Every rank calls every method in the same
// order (the run loop is the same on all); the trajectory is bitwise the run on one rank.
// Not built over several ranks: the energy ledger (frames carry no dissipated energy), FIRE
// and held grains (bed preparation).
#include <mpi.h>

#include <memory>

#include "sim/engine.hpp"

namespace crater {

// `engine`: every grain of the run, set up or restored, the same on every rank; `config`
// the one it was made with (box, skin).
std::unique_ptr<Engine> decompose(std::unique_ptr<Engine> engine, const EngineConfig& config, MPI_Comm comm);

}  // namespace crater
