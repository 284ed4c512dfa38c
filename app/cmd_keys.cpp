#include <cstdio>
#include <string>

#include "app/command.hpp"
#include "sim/scene.hpp"
#include "sim/scene_schema.hpp"

namespace crater {

// Prints the scene-key table, as text or as the Markdown of docs/scenes.md.
int cmd_keys(const std::vector<std::string>& args) {
  bool md = !args.empty() && args[0] == "--markdown";
  if (!args.empty() && !md) throw InputError("unknown option '" + args[0] + "'; allowed: --markdown");
  std::string_view section = "\x01";
  for (const auto& k : scene_keys()) {
    if (k.section != section) {
      section = k.section;
      if (md) {
        std::printf("\n## %s\n\n| key | type | units | default | allowed | meaning |\n|---|---|---|---|---|---|\n",
                    section == "video" ? "[[video]] (any number of blocks)"
                                       : std::string("[").append(section).append("]").c_str());
      } else {
        std::printf("\n[%.*s]\n", static_cast<int>(section.size()), section.data());
      }
    }
    auto s = [](std::string_view v) { return std::string(v); };
    if (md)
      std::printf("| `%s` | %s | %s | %s | %s | %s |\n", s(k.key).c_str(), s(key_type_name(k.type)).c_str(),
                  k.units.empty() ? "-" : s(k.units).c_str(), s(k.default_value).c_str(), s(k.allowed).c_str(), s(k.meaning).c_str());
    else
      std::printf("  %-22s %-10s default %-22s allowed %s\n", s(k.key).c_str(), k.units.empty() ? "-" : s(k.units).c_str(),
                  s(k.default_value).c_str(), s(k.allowed).c_str());
  }
  return kExitOk;
}

}  // namespace crater
