#pragma once
// The grains around the intruder: those whose centre lies within a distance w of the
// intruder's surface, |r_g - r_I| - R_I <= w (periodic minimum image), for the anisotropy
// of the force network next to the intruder rather than over the whole bed.
#include <vector>

#include "sim/snapshot.hpp"

namespace crater::analysis {

// One flag per particle of the frame (the intruder itself: 0). Throws
// std::invalid_argument if the frame carries no intruder (no kinds, or none is the intruder).
std::vector<char> grains_near_intruder(const Snapshot& frame, double distance);

}  // namespace crater::analysis
