// libFuzzer harness: the LAMMPS data file reader (atom_style sphere). The first byte picks
// the dimension and mass model, the rest is the file. Bad input must end in one InputError.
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
  const crater::MassModel model = dimension == 2 && (data[0] & 2) ? crater::MassModel::disc : crater::MassModel::sphere;
  try {
    const crater::LammpsData bed = crater::read_lammps_data(path, dimension, model);
    (void)bed;
    crater::fuzz::report("accepted");
  } catch (const crater::InputError& e) {
    crater::fuzz::report(e.what());
  }
  return 0;
}
