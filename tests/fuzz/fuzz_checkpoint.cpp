// libFuzzer harness: the checkpoint reader (read_checkpoint, as crater run --resume and a
// bed from a checkpoint use it). Bad input must end in one InputError.
#include <cstddef>
#include <cstdint>
#include <string>

#include "sim/checkpoint_state.hpp"
#include "sim/scene.hpp"
#include "tests/fuzz/fuzz_input_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const crater::fuzz::InputFile file("checkpoint.h5");
  if (!file.write(data, size)) return 0;
  const std::string& path = file.path();
  try {
    const crater::CheckpointState state = crater::read_checkpoint(path);
    (void)state;
    crater::fuzz::report("accepted");
  } catch (const crater::InputError& e) {
    crater::fuzz::report(e.what());
  }
  return 0;
}
