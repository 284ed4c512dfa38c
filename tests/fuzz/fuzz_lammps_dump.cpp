// libFuzzer harness: the LAMMPS text dump readers (dump custom, with a dump local after a
// line "#LOCAL" when the input has one), every frame read as a Snapshot. Bad input must end
// in one InputError.
#include <cstddef>
#include <cstdint>
#include <string>

#include "io/lammps_snapshot_source.hpp"
#include "sim/scene.hpp"
#include "tests/fuzz/fuzz_input_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const crater::fuzz::InputFile custom("custom.dump"), local("local.dump");
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::string marker = "\n#LOCAL\n";
  const auto split = text.find(marker);
  const std::string first = text.substr(0, split);
  if (!custom.write(first.data(), first.size())) return 0;
  if (split != std::string::npos) {
    const std::string second = text.substr(split + marker.size());
    if (!local.write(second.data(), second.size())) return 0;
  }
  try {
    const crater::LammpsSnapshotSource source(custom.path(), split == std::string::npos ? "" : local.path());
    for (std::size_t f = 0; f < source.frame_count(); ++f) (void)source.read(f);
    crater::fuzz::report("accepted");
  } catch (const crater::InputError& e) {
    crater::fuzz::report(e.what());
  }
  return 0;
}
