#pragma once
// [bed] intruder_type: the intruder is an atom of the LAMMPS data file, taken as it is.
#include "sim/scene.hpp"

namespace crater {

// Reads the scene's [bed] file and sets [intruder] from its one atom of type
// bed.intruder_type: diameter, position (periodic coordinates wrapped into the box, as
// LAMMPS's read_data does), velocity (V0 = |velocity|), spin, atom id and mass (from the
// density column by LAMMPS's rule, not from the scene's density). Throws InputError naming
// the key and the file when there is not exactly one such atom or it does not move.
void take_intruder_from_data_file(Scene& scene);

}  // namespace crater
