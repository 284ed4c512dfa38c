#pragma once
// One run over the ranks of an MPI communicator, behind the interface of one engine: each
// rank's engine holds the grains of its brick and the ghosts around them
// (brick_decomposition.hpp), and what the run reads back is the whole run's, the same on
// every rank: snapshot() gathers every rank's owned grains (ordered by id, the intruder
// last) and their contacts (ordered by their two particles), checkpoint() the grains in one
// rank's order with their histories, the intruder and the wall force are summed over the
// ranks inside the step, the largest overlap and the grain statistics are reduced;
// restore() decomposes the restored run afresh. A checkpoint, and a frame with any field
// beyond the positions (an output's), are gathered on rank 0 alone, which writes them (the
// other ranks get them empty of particles); a frame of positions alone on every rank. Every rank calls every method in the same
// order (the run loop is the same on all); the trajectory is bitwise the run on one rank.
// Not built over several ranks: the energy ledger (frames carry no dissipated energy), FIRE
// and held grains (bed preparation).
#include <mpi.h>

#include <memory>

#include "sim/engine.hpp"
#include "sim/brick_share.hpp"

namespace crater {

// `engine`: every grain of the run, the same on every rank, set up or restored; or this
// rank's share of them (share_of_rank, sim/brick_share.hpp), restored, or set up after
// decompose() (its forces need the ghosts); `config` the one it was made with (box, skin).
std::unique_ptr<Engine> decompose(std::unique_ptr<Engine> engine, const EngineConfig& config, MPI_Comm comm);

// How the grains of a decomposed engine lie over its ranks (collective): the fewest and most
// grains a rank owns and holds as ghosts, and the bytes a rank receives in a step's ghost
// refresh (positions, velocities, spins), at most.
struct DecompositionCounts {
  std::int64_t owned_min = 0, owned_max = 0, ghosts_min = 0, ghosts_max = 0;
  std::int64_t refresh_bytes_max = 0;
};
DecompositionCounts decomposition_counts(const Engine& decomposed);

// The bricks of a run of `dimension` over `ranks` ranks: over x and y in 3D, the nearest to
// squares the rank count allows (BrickGeometry::for_ranks); slabs along x in 2D.
BrickGeometry bricks_for(const EngineConfig& config, int dimension, int ranks);

// The ghosts' reach (m): every grain a list entry of an owned grain can name, 2 r_max + skin.
double ghost_reach(const EngineConfig& config, double max_grain_radius);

// Rank `rank`'s share of a run's grains among `ranks`: those within the ghosts' reach of its
// brick.
BrickShare share_of(const EngineConfig& config, int dimension, double max_grain_radius, int rank, int ranks);
// This rank's share in `comm`, r_max the largest of every rank's `max_grain_radius`
// (collective: a rank holding a share already need not hold the run's largest grain).
BrickShare share_of_rank(const EngineConfig& config, int dimension, double max_grain_radius, MPI_Comm comm);

}  // namespace crater
