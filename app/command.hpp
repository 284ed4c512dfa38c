#pragma once
// A subcommand of `crater`: its name, one-line summary, --help text and entry point.
#include <string>
#include <vector>

namespace crater {

// What a command does when MPI started it on several ranks (app/mpi_ranks.hpp): refuse (it
// has nothing to share out), run on rank 0 alone (it only prints), spread its independent
// runs over the ranks, or share one run among them (the domain decomposition,
// sim/decomposed_engine.hpp).
enum class UnderRanks { refuse, rank0_alone, spread, decomposed };

struct Command {
  const char* name;
  const char* summary;
  const char* help;
  int (*run)(const std::vector<std::string>& args);
  UnderRanks under_ranks = UnderRanks::refuse;
};

const std::vector<Command>& commands();

// Exit statuses: 0 success, 1 run failure (a guard stopped the run), 2 bad input.
inline constexpr int kExitOk = 0;
inline constexpr int kExitRunFailed = 1;
inline constexpr int kExitBadInput = 2;

int cmd_info(const std::vector<std::string>& args);
int cmd_keys(const std::vector<std::string>& args);
int cmd_run(const std::vector<std::string>& args);
int cmd_prepare(const std::vector<std::string>& args);
int cmd_sweep(const std::vector<std::string>& args);
int cmd_render(const std::vector<std::string>& args);
int cmd_analyze(const std::vector<std::string>& args);

}  // namespace crater
