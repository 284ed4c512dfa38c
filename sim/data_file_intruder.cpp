#include "sim/data_file_intruder.hpp"

#include <cmath>

#include "sim/lammps_data.hpp"

namespace crater {

void take_intruder_from_data_file(Scene& s) {
  const int type = *s.bed.intruder_type;
  const LammpsData d = read_lammps_data(s.bed.file);
  const std::string key = s.where("bed", "intruder_type") + " = " + std::to_string(type);
  if (type > d.atom_types)
    throw InputError(key + ": " + s.bed.file + " has atom types 1 to " + std::to_string(d.atom_types));
  std::size_t found = d.size(), count = 0;
  for (std::size_t k = 0; k < d.size(); ++k)
    if (d.type[k] == type) { found = k; ++count; }
  if (count != 1)
    throw InputError(key + ": " + s.bed.file + " holds " + std::to_string(count) + " atoms of type " + std::to_string(type) +
                     "; the intruder is one atom");
  const std::size_t k = found;
  const int dim = s.dimension, v = dim - 1;
  std::array<double, 3> x{}, u{}, w{};
  for (int c = 0; c < 3; ++c) {
    x[c] = d.position[3 * k + c];
    u[c] = d.velocity[3 * k + c];
    w[c] = d.omega[3 * k + c];
  }
  if (dim == 2) { x[2] = 0; u[2] = 0; w[0] = w[1] = 0; }  // as fix enforce2d
  // periodic coordinates into the scene's box, as LAMMPS's read_data remaps them
  const double length[2] = {s.box.width, s.box.depth};
  const bool periodic[2] = {s.box.periodic_x, dim == 3 && s.box.periodic_y};
  const std::string atom = s.bed.file + ":" + std::to_string(d.line[k]) + ": the intruder (atom id " + std::to_string(d.id[k]) + ")";
  for (int c = 0; c < v; ++c) {
    int image = 0;
    if (periodic[c] && !remap_periodic(x[c], 0.0, length[c], image))
      throw InputError(atom + ": " + far_from_periodic_box("xyz"[c], x[c], length[c]));
  }
  const double speed = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  if (!(speed > 0))
    throw InputError(atom + " does not move (its Velocities row is 0 or absent); crater's impact needs it launched");
  IntruderSpec& in = s.intruder;
  in.present = true;
  in.diameter = 2.0 * d.radius[k];
  in.v0 = speed;
  in.position = x;
  in.velocity = u;
  in.from_data_file = IntruderSpec::FromDataFile{d.id[k], d.line[k], d.mass[k], w};
}

}  // namespace crater
