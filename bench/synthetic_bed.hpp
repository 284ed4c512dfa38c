#pragma once
// Synthetic snapshots for the render benchmark and tests: a packed bed of grains on a
// triangular (2D) or cubic (3D) lattice with an intruder on top, contacts between lattice
// neighbours with random forces, velocities and displacements. Deterministic (seeded).
#include <cstddef>

#include "sim/snapshot.hpp"

namespace crater {

// 2D: `grains` bidisperse disks (D = 0.2, 0.28 m), ~2 contacts per grain.
Snapshot synthetic_bed_2d(std::size_t grains, unsigned seed = 1);
// 3D: `grains` spheres (D = 0.2 m) on a cubic lattice, 3 contacts per grain.
Snapshot synthetic_bed_3d(std::size_t grains, unsigned seed = 1);

}  // namespace crater
