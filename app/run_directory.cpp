#include "app/run_directory.hpp"

#include <filesystem>
#include <fstream>

namespace crater {

void prepare_run_directory(const std::string& dir, const char* option) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw InputError(std::string(option) + " " + dir + ": cannot create the run directory (" + ec.message() + ")");
  const fs::path probe = fs::path(dir) / ".crater-write-test";
  {
    std::ofstream f(probe);
    if (!f) throw InputError(std::string(option) + " " + dir + ": the run directory is not writable");
  }
  fs::remove(probe, ec);
  fs::remove(fs::path(dir) / "FAILED", ec);
  fs::remove(fs::path(dir) / "summary.csv", ec);
}

void write_text_file(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  if (!f) throw InputError(path + ": cannot write");
  f << text;
}

}  // namespace crater
