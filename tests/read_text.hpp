#pragma once
// A whole text file as a string (empty if it cannot be read), for tests that check what a
// command wrote.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace crater::test {

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace crater::test
