#pragma once
// The engines one dimension is built for: Hooke and Hertz, each with LAMMPS's half-step
// dashpot or the full-step one, with friction (shear history) or without. Defined in
// engine_2d.cpp and engine_3d.cpp, one translation unit per dimension so they compile in
// parallel.
#include <memory>

#include "sim/engine.hpp"

namespace crater {

template <int Dim>
std::unique_ptr<Engine> make_engine_of_dimension(ContactLaw law, bool friction, const EngineConfig& config,
                                                 const ParticleInit& particles);

}  // namespace crater
