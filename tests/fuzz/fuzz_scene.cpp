// libFuzzer harness: the scene parser (TOML text -> validated Scene). Bad input must end in
// one InputError; anything else (another exception, a crash, a sanitizer report) is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "sim/scene.hpp"
#include "tests/fuzz/fuzz_input_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const crater::Scene scene = crater::parse_scene(text, "fuzz.toml");
    (void)scene;
    crater::fuzz::report("accepted");
  } catch (const crater::InputError& e) {
    crater::fuzz::report(e.what());
  }
  return 0;
}
