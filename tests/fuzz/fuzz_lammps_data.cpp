// libFuzzer harness: the LAMMPS data file reader (atom_style sphere) and the particles
// taken from it. The first byte picks the dimension (bit 0) and the intruder's atom type
// (bits 1-2, 0: none), the rest is the file. Bad input must end in one InputError.
#include <cstddef>
#include <cstdint>
#include <string>

#include "sim/lammps_data.hpp"
#include "tests/fuzz/fuzz_input_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  static const crater::fuzz::InputFile file("bed.data");
  if (!file.write(data + 1, size - 1)) return 0;
  const std::string& path = file.path();
  const int dimension = data[0] & 1 ? 3 : 2;
  const int intruder_type = (data[0] >> 1) & 3;
  try {
    const crater::LammpsData bed = crater::read_lammps_data(path);
    const crater::ParticleInit particles = crater::lammps_particles(bed, dimension, intruder_type);
    (void)particles;
    crater::fuzz::report("accepted");
  } catch (const crater::InputError& e) {
    crater::fuzz::report(e.what());
  }
  return 0;
}
