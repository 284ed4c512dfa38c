// libFuzzer harness: a LAMMPS data file (atom_style sphere) as `crater run` reads a scene's
// [bed] source = "lammps_data": the reader, the particles taken from it, the intruder atom
// ([bed] intruder_type), the scene's parameters derived with it, and the bed checked
// against the scene's grains and box (bed_from_lammps_data). The first byte picks the scene:
// bit 0 3D (else 2D), bit 1 walls at x = 0 and width (else periodic), bit 2 atom type 3 the
// intruder; the rest is the file (the seeds: crater-written beds of those scenes). Bad input
// must end in one InputError.
#include <cstddef>
#include <cstdint>
#include <string>

#include "sim/derived_parameters.hpp"
#include "sim/lammps_data.hpp"
#include "sim/run_setup.hpp"
#include "sim/scene.hpp"
#include "tests/fuzz/fuzz_input_file.hpp"

namespace {
std::string scene_text(std::uint8_t pick, const std::string& file) {
  const bool three_d = pick & 1, walls = pick & 2, intruder = pick & 4;
  return std::string("[scene]\ndimension = ") + (three_d ? "3" : "2") + "\n[grains]\ncount = " + (three_d ? "30" : "40") +
         "\ndiameters = [0.2, 0.28]\nmass_smallest = 0.133\n" + (three_d ? "" : "mass_model = \"disc\"\n") +
         "[box]\nwidth = " + (three_d ? "1.2\ndepth = 1.2\nheight = 6.0\n" : "2.0\nheight = 8.0\n") +
         "periodic_x = " + (walls ? "false" : "true") + "\n[contact]\nk_n = 2.0e5\nrestitution = 0.9\nmu = 0.5\n" +
         "[time]\nsteps = 10\n[bed]\nsource = \"lammps_data\"\nfile = \"" + file + "\"\n" + (intruder ? "intruder_type = 3\n" : "");
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  static const crater::fuzz::InputFile file("bed.data");
  if (!file.write(data + 1, size - 1)) return 0;
  const std::string& path = file.path();
  try {
    const crater::LammpsData bed = crater::read_lammps_data(path);
    const crater::ParticleInit particles = crater::lammps_particles(bed, data[0] & 1 ? 3 : 2, data[0] & 4 ? 3 : 0);
    (void)particles;
    const crater::Scene scene = crater::parse_scene(scene_text(data[0], path), "fuzz_bed.toml");
    const crater::LammpsBed grains = crater::bed_from_lammps_data(scene, crater::derive_parameters(scene));
    (void)grains;
    crater::fuzz::report("accepted");
  } catch (const crater::InputError& e) {
    crater::fuzz::report(e.what());
  }
  return 0;
}
