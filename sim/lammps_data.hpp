#pragma once
// LAMMPS data files, atom_style sphere: "Atoms # sphere" rows `id type diameter density x y z
// [ix iy iz]` and optional "Velocities" rows `id vx vy vz wx wy wz`.
//
// Mass from the density column, as LAMMPS computes it: sphere (3D, and 2D sphere-in-plane,
// LAMMPS's default) m = density * 4/3 pi r^3; disc (2D, what LAMMPS's `set density/disc`
// gives) m = density * pi r^2 with density per unit area. Type 2 rows are the intruder
// when `intruder_type` says so.
#include <array>
#include <string>

#include "sim/particle_init.hpp"
#include "sim/scene.hpp"

namespace crater {

struct LammpsData {
  ParticleInit particles;
  std::array<double, 3> lo{0, 0, 0}, hi{0, 0, 0};  // box, m
  std::vector<double> density;                      // as read, per particle
};

// Throws InputError naming the file, the line and what is wrong.
LammpsData read_lammps_data(const std::string& path, int dimension, MassModel model, int intruder_type = 2);

// Writes `particles` (grains type 1, intruder type 2) with the density that gives each
// mass under `model`, full precision, and velocities.
void write_lammps_data(const std::string& path, const ParticleInit& particles, int dimension, MassModel model,
                       const std::array<double, 3>& lo, const std::array<double, 3>& hi);

}  // namespace crater
