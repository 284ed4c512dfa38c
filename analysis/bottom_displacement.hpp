#pragma once
// The displacement field near the bottom wall (the study's fig. 3(a)-(b)): the mean
// vertical displacement of the grains of the bottom layers,
//     u(t) = (1/N_b) sum over bottom grains of (z_i(t) - z_i(ref)),
// the bottom grains being those whose reference centre lies less than a layer height h_b
// above the wall (the box's lower face). u < 0: the layers are pushed toward the wall
// (compression); u > 0: they move back up (decompression).
// Reference: the engine's pre-impact reference when the frame carries its displacement
// field (Snapshot::displacement; the reference height is then z - u_z), otherwise a
// reference frame (the last frame at or before the impact), grains matched by id.
#include <cstddef>

#include "sim/snapshot.hpp"

namespace crater::analysis {

struct LayerDisplacement {
  double mean = 0;         // m, u
  std::size_t grains = 0;  // N_b
};

// From the frame's own displacement field. Throws std::invalid_argument if the frame
// carries none or no grain lies in the layers.
LayerDisplacement bottom_layer_displacement(const Snapshot& frame, double layer_height);

// Against a reference frame, grains matched by id (those missing from either frame are
// left out). Throws std::invalid_argument if no grain of the layers is in both.
LayerDisplacement bottom_layer_displacement(const Snapshot& frame, const Snapshot& reference, double layer_height);

}  // namespace crater::analysis
