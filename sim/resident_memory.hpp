#pragma once
// The memory this process holds (Linux: /proc/self/status), for the run log and the
// benchmarks: what is resident now (VmRSS) and the most it has been (VmHWM), in bytes;
// 0 where the system does not say.
#include <cstdint>
#include <fstream>
#include <string>

namespace crater {

struct ResidentMemory {
  std::int64_t now = 0, peak = 0;  // bytes
};

inline ResidentMemory resident_memory() {
  ResidentMemory m;
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);) {
    const auto kb = [&](const char* key) { return static_cast<std::int64_t>(std::stoll(line.substr(std::string(key).size()))) * 1024; };
    if (line.rfind("VmRSS:", 0) == 0) m.now = kb("VmRSS:");
    else if (line.rfind("VmHWM:", 0) == 0) m.peak = kb("VmHWM:");
  }
  return m;
}

}  // namespace crater
