#pragma once
// A content hash of everything that determines a prepared bed: dimension, grains, box,
// contact law and its parameters, gravity, time step and the pouring protocol. Two scenes
// with the same hash share a cached bed; a checkpoint with another hash is refused.
#include <string>

#include "sim/derived_parameters.hpp"
#include "sim/scene.hpp"

namespace crater {

std::string bed_hash(const Scene& scene, const DerivedParameters& p);

}  // namespace crater
