#pragma once
// Which crater binary this is: its version and a hash of the executable's bytes. A run's
// checkpoint records it, and `crater run --resume` refuses a checkpoint of another binary:
// a run continues bitwise only on the same machine code (the same sources built with
// another compiler, other flags or another -march may round differently).
#include <string>

namespace crater {

// "crater VERSION, executable HASH" (FNV-1a 64 of /proc/self/exe, hex); computed once.
const std::string& crater_binary_identity();

}  // namespace crater
