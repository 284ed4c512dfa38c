#pragma once
// Where in the bed the energy was dissipated: Snapshot::dissipated (J per grain, each
// grain carrying half of each of its contacts' share) summed on a regular grid over the
// horizontal coordinate x and the height (y in 2D, z in 3D; 3D sums over y).
#include <cstddef>
#include <vector>

#include "sim/snapshot.hpp"

namespace crater::analysis {

struct DissipationMap {
  std::size_t nx = 0, nh = 0;  // cells across, cells up
  double x_lo = 0, x_hi = 0;   // m
  double h_lo = 0, h_hi = 0;   // m
  std::vector<double> energy;  // J per cell, energy[ih * nx + ix]
  double cell_measure = 0;     // cell area (2D, m^2) or volume (3D: area times box depth, m^3)
  double total = 0;            // J, sum over grains (grains only, not the intruder)
};

// nx cells across the box; the height range is [wall, highest grain top] split into square
// cells. Throws std::invalid_argument if the frame carries no dissipation.
DissipationMap dissipation_map(const Snapshot& frame, std::size_t nx = 60);

}  // namespace crater::analysis
