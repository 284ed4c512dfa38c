// libFuzzer harness: the run.h5 reader (Hdf5ArchiveSource): the archive opened, every
// complete frame read, the scene text and the derived parameters. Bad input must end in one
// InputError.
#include <cstddef>
#include <cstdint>
#include <string>

#include "io/hdf5_archive_source.hpp"
#include "sim/scene.hpp"
#include "tests/fuzz/fuzz_input_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const crater::fuzz::InputFile file("run.h5");
  if (!file.write(data, size)) return 0;
  const std::string& path = file.path();
  try {
    const crater::Hdf5ArchiveSource source(path);
    for (std::size_t f = 0; f < source.frame_count(); ++f) (void)source.read(f);
    (void)source.scene_text();
    if (source.has_derived()) (void)source.derived();
    crater::fuzz::report("accepted");
  } catch (const crater::InputError& e) {
    crater::fuzz::report(e.what());
  }
  return 0;
}
