// crater: high-speed impact on granular media. `crater SUB --help` for each subcommand.
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include "app/command.hpp"
#ifdef CRATER_HAVE_RENDER_COMMAND
#include "app/render_arguments.hpp"
#endif
#include "crater_version.hpp"
#include "sim/scene.hpp"

namespace crater {

const std::vector<Command>& commands() {
  static const std::vector<Command> k = {
      {"info", "validate a scene and print every derived parameter",
       "usage: crater info SCENE.toml\n\n"
       "Parses and validates SCENE.toml and prints every derived parameter: grain masses,\n"
       "m_g, m_eff of the smallest pair, k_n, k_t, gamma_n, gamma_t, e, t_col, dt and its\n"
       "stable limit, V_a, V0 and V0/V_a, B by the study's formula and B measured from a\n"
       "two-grain collision at V0, the grain count, the box and an estimate of the memory.\n"
       "Writes nothing. Exit status 2 on a bad scene, with one line naming the key.\n",
       cmd_info},
      {"keys", "list every scene key with its units, default and allowed range",
       "usage: crater keys [--markdown]\n\nPrints the table of scene keys (docs/scenes.md is this table with prose).\n",
       cmd_keys},
#ifdef CRATER_HAVE_RENDER_COMMAND
      {"render", "draw runs off-screen into videos (force chains, displacement, velocity, ...)",
       kRenderHelp, cmd_render},
#endif
  };
  return k;
}

}  // namespace crater

namespace {
void usage(FILE* out) {
  std::fprintf(out, "crater %s: high-speed impact on granular media (DEM, off-screen rendering, analysis)\n\n"
                    "usage: crater [--help] [--version] COMMAND [ARGS]\n\ncommands:\n", CRATER_VERSION);
  for (const auto& c : crater::commands()) std::fprintf(out, "  %-10s %s\n", c.name, c.summary);
  std::fprintf(out, "\n`crater COMMAND --help` describes a command. Scene keys: docs/scenes.md.\n");
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) { usage(stderr); return crater::kExitBadInput; }
  std::string first = argv[1];
  if (first == "--help" || first == "-h" || first == "help") { usage(stdout); return 0; }
  if (first == "--version" || first == "-V") { std::printf("crater %s\n", CRATER_VERSION); return 0; }
  for (const auto& c : crater::commands()) {
    if (first != c.name) continue;
    std::vector<std::string> args(argv + 2, argv + argc);
    for (const auto& a : args)
      if (a == "--help" || a == "-h") { std::fputs(c.help, stdout); return 0; }
    try {
      return c.run(args);
    } catch (const crater::InputError& e) {
      std::fprintf(stderr, "crater %s: error: %s\n", c.name, e.what());
      return crater::kExitBadInput;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "crater %s: error: %s\n", c.name, e.what());
      return crater::kExitRunFailed;
    }
  }
  std::fprintf(stderr, "crater: unknown command '%s'; run `crater --help` for the list\n", first.c_str());
  return crater::kExitBadInput;
}
