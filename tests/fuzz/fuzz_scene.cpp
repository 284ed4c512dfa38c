// libFuzzer harness: a scene as crater run reads it, the parser (TOML text -> validated
// Scene) and the parameters derived from it. Bad input must end in one InputError; anything
// else (another exception, a crash, a sanitizer report) is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "sim/derived_parameters.hpp"
#include "sim/scene.hpp"
#include "tests/fuzz/fuzz_input_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const crater::Scene scene = crater::parse_scene(text, "fuzz.toml");
    const crater::DerivedParameters derived = crater::derive_parameters(scene);
    (void)derived;
    crater::fuzz::report("accepted");
  } catch (const crater::InputError& e) {
    crater::fuzz::report(e.what());
  }
  return 0;
}
