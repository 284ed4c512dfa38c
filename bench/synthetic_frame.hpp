#pragma once
// Synthetic frames for the output tests and benchmarks: grains on a jittered lattice
// touching their lattice neighbours (2 contacts per grain in 2D, 3 in 3D, as a settled
// bed has), the bottom row touching the wall, one intruder above the bed, pseudo-random
// but deterministic values (a frame is a pure function of its arguments, so a reader can
// check what a killed writer had written).
#include <cstdint>

#include "sim/snapshot.hpp"

namespace crater {

// grains: lattice grain count (rounded down to whole rows); seed varies the values.
Snapshot make_synthetic_frame(int dimension, std::int64_t grains, std::uint64_t seed, std::int64_t step = 0);

}  // namespace crater
