#pragma once
// The harnesses' readers take a path: each input is written to one file per process (in
// /dev/shm when it exists, so the fuzzer does not wear a disk), overwritten every time.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace crater::fuzz {

// With CRATER_FUZZ_REPORT set, what the reader said of an input (its error line, or
// "accepted"), for the table of bad inputs in docs/reliability.md.
inline void report(const char* outcome) {
  static const bool on = std::getenv("CRATER_FUZZ_REPORT") != nullptr;
  if (on) std::printf("  -> %s\n", outcome);
}

// The file, removed when the process exits.
class InputFile {
 public:
  explicit InputFile(const char* name) {
    const char* dir = std::filesystem::is_directory("/dev/shm") ? "/dev/shm" : "/tmp";
    path_ = std::string(dir) + "/crater-fuzz-" + std::to_string(::getpid()) + "-" + name;
  }
  ~InputFile() { std::remove(path_.c_str()); }
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;
  const std::string& path() const { return path_; }
  // Writes the bytes; false if it cannot (then the input is skipped).
  bool write(const void* data, std::size_t size) const {
    FILE* f = std::fopen(path_.c_str(), "wb");
    if (!f) return false;
    const bool ok = size == 0 || std::fwrite(data, 1, size, f) == size;  // (an empty input's data may be null)
    return std::fclose(f) == 0 && ok;
  }

 private:
  std::string path_;
};

}  // namespace crater::fuzz
