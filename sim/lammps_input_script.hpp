#pragma once
// LAMMPS input commands for crater's physics (LAMMPS 29Sep2021 with GRANULAR, units si):
// the same contact law, walls, integrator, gravity and time step as an engine with this
// configuration, so that LAMMPS continues a crater bed (crater prepare's bed.in) and the
// parity tests and benchmarks run the same system in both.
#include <string>

#include "sim/derived_parameters.hpp"
#include "sim/engine_config.hpp"
#include "sim/scene.hpp"

namespace crater {

struct LammpsPhysics {
  int dimension = 2;
  ContactLaw law = ContactLaw::hooke;
  MassModel mass_model = MassModel::sphere;  // disc: fix nve/sphere disc (I = 1/2 m r^2)
  EngineConfig config;  // k, gamma, mu, dt, gravity, box (bottom wall at box_lo[vertical]), periodic, skin, clipping
};

// Before read_data: units, dimension, atom_style sphere, boundary, neighbor (the grain
// skin; `multi` bins by type, for a large intruder), neigh_modify, comm_modify vel yes.
std::string lammps_setup_commands(const LammpsPhysics& physics, bool multi = false);
// After read_data: pair_style and pair_coeff, timestep, fix nve/sphere [disc], gravity, the
// bottom wall (fix ID `wall`; `contacts` keeps its per-atom contact forces for a compute),
// side walls where a horizontal axis is not periodic, and fix enforce2d in 2D. What LAMMPS
// cannot do as crater does is said in a comment line.
std::string lammps_physics_commands(const LammpsPhysics& physics, bool wall_contacts = false);
// The physics of a scene as crater derives it.
LammpsPhysics lammps_physics(const Scene& scene, const DerivedParameters& p);
// What a LAMMPS input of this scene runs differently from crater (empty: nothing).
std::string lammps_differences(const Scene& scene);

// bed.in: a complete input that reads `data_file` (a name beside it) and runs `steps`
// steps (`lmp -in bed.in -var steps N` for another number), printing the kinetic energy.
std::string lammps_bed_input(const Scene& scene, const DerivedParameters& p, const std::string& data_file, long steps);

}  // namespace crater
