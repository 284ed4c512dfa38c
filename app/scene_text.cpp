// Edits of a scene file's text, for the scene.toml of a run that a command varied.
#include "app/scene_text.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace crater {

// The scene text with `key = value` in [section], replacing any of the keys in `drop`
// there (a run directory's scene.toml must reproduce that run on its own).
std::string with_key(const std::string& text, const std::string& section, const std::string& key, const std::string& value,
                     const std::vector<std::string>& drop, const std::string& by) {
  std::istringstream in(text);
  std::ostringstream out;
  std::string line, current;
  bool placed = false;
  while (std::getline(in, line)) {
    const auto first = line.find_first_not_of(" \t");
    if (first != std::string::npos && line[first] == '[') {
      const auto close = line.find(']', first);
      current = close == std::string::npos ? "" : line.substr(first + 1, close - first - 1);
      out << line << '\n';
      if (current == section && !placed) {
        out << key << " = " << value << "   # set by " << by << '\n';
        placed = true;
      }
      continue;
    }
    if (current == section && first != std::string::npos) {
      const auto eq = line.find('=');
      std::string k = eq == std::string::npos ? "" : line.substr(first, eq - first);
      while (!k.empty() && (k.back() == ' ' || k.back() == '\t')) k.pop_back();
      if (std::find(drop.begin(), drop.end(), k) != drop.end()) continue;
    }
    out << line << '\n';
  }
  if (!placed) out << "\n[" << section << "]\n" << key << " = " << value << "   # set by " << by << '\n';
  return out.str();
}

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace crater
