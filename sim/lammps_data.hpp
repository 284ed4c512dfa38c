#pragma once
// LAMMPS data files, atom_style sphere, read and written by LAMMPS's own convention
// (29Sep2021, AtomVecSphere::data_atom_post and pack_data_pre):
//
//   Atoms # sphere     id type diameter density x y z [ix iy iz]
//   Velocities         id vx vy vz wx wy wz
//
// The density column is a mass per VOLUME in every dimension: LAMMPS reads it as
// rmass = density * 4/3 pi r^3 (`rmass *= 4.0*MY_PI/3.0 * r*r*r`) and writes
// rmass / (4/3 pi r^3), also for a 2D disc whose mass `set density/disc` made
// pi r^2 rho_area (its file then holds 3 rho_area / (4 r)). Whether a 2D grain turns as a
// disc or a sphere (`fix nve/sphere disc`) is not in the file: crater's mass model
// decides the moment of inertia only, never the mass. Image flags and velocities are
// read when present (absent: 0). Units are the input script's (crater: SI).
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "sim/particle_init.hpp"
#include "sim/scene.hpp"

namespace crater {

struct LammpsData {
  std::string path;
  std::array<double, 3> lo{0, 0, 0}, hi{0, 0, 0};  // box, m
  int atom_types = 0;                              // the header's "N atom types"
  // Per atom, in file order; vectors 3 per atom.
  std::vector<std::int64_t> id;
  std::vector<int> type;
  std::vector<long> line;                // line of the atom's Atoms row, for messages
  std::vector<double> radius, density, mass;  // m; kg/m^3 as in the file; kg
  std::vector<double> position, velocity, omega;
  std::vector<int> image;
  bool image_flags = false;              // the Atoms rows carry ix iy iz
  bool velocities = false;               // a Velocities section was read
  std::vector<std::string> skipped_sections;  // e.g. "Masses" (unused by atom_style sphere)
  std::size_t size() const { return id.size(); }
};

// Throws InputError "FILE:LINE: what is wrong" (or "FILE: ..." for the whole file).
LammpsData read_lammps_data(const std::string& path);

// The atoms as they are, without checks against a scene: atoms of `intruder_type` (0: none)
// the intruder; in 2D z, vz, wx and wy are set to 0 (as fix enforce2d does); image flags kept.
ParticleInit lammps_particles(const LammpsData& data, int dimension, int intruder_type = 0);

// LAMMPS's mass of a sphere-style atom of radius r (m) from the file's density column,
// operation for operation as data_atom_post computes it, so the result is bitwise LAMMPS's.
double lammps_mass(double density, double radius);
// The density column that gives `mass` back through lammps_mass: to the last bit where a
// density does (most masses), else to the nearest double (one ulp, 2.2e-16 relative).
double lammps_density(double mass, double radius);

// The shortest decimal text that reads back as exactly v (std::to_chars): "0.06", not
// "0.059999999999999998", in the files and inputs crater writes for LAMMPS.
std::string exact_text(double v);

// A periodic coordinate brought into [lo, lo + length) as LAMMPS's Domain::remap does,
// counting the image: x + image length is unchanged. False, x unchanged, for a coordinate
// more than kMaxRemapPeriods periods away: the loop would turn |x| / length times (forever
// once adding a period no longer changes x: x = 1e300 in a data file hung crater run); the
// caller refuses the atom (far_from_periodic_box).
constexpr double kMaxRemapPeriods = 1 << 20;
[[nodiscard]] inline bool remap_periodic(double& x, double lo, double length, int& image) {
  if (!(std::fabs(x - lo) <= kMaxRemapPeriods * length)) return false;
  while (x < lo) { x += length; --image; }
  while (x >= lo + length) { x -= length; ++image; }
  if (x < lo) x = lo;
  return true;
}
// "x = X lies more than 1048576 periods (L m) from the periodic box", for that refusal.
std::string far_from_periodic_box(char axis, double x, double length);

// Writes `particles` with one atom type per grain diameter (ascending: type 1 the
// smallest) and the intruder, if any, as the type after them; positions, image flags
// (those of `particles`, else 0), velocities and spins at full precision. Written to
// PATH.tmp and renamed. Returns the number of atom types.
int write_lammps_data(const std::string& path, const ParticleInit& particles, const std::array<double, 3>& lo,
                      const std::array<double, 3>& hi);

}  // namespace crater
