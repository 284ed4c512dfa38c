#include "app/binary_identity.hpp"

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <vector>

#include "crater_version.hpp"

namespace crater {

const std::string& crater_binary_identity() {
  static const std::string identity = [] {
    std::ifstream in("/proc/self/exe", std::ios::binary);
    std::uint64_t h = 1469598103934665603ull;  // FNV-1a, 64 bit
    std::vector<char> buffer(1 << 20);
    while (in) {
      in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
      for (std::streamsize k = 0; k < in.gcount(); ++k) {
        h ^= static_cast<unsigned char>(buffer[static_cast<std::size_t>(k)]);
        h *= 1099511628211ull;
      }
    }
    char text[96];
    std::snprintf(text, sizeof text, "crater %s, executable %016llx", CRATER_VERSION, static_cast<unsigned long long>(h));
    return std::string(text);
  }();
  return identity;
}

}  // namespace crater
