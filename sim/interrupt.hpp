#pragma once
// Ctrl-C (SIGINT) and a batch system's SIGTERM (SLURM's at the time limit, before its
// SIGKILL) stop a run between two steps instead of killing it mid-write: the engine throws
// RunError at the next step, the run closes its outputs (videos finished, run.h5 and the
// CSV series readable up to that step), writes DIR/FAILED and its log says why; the
// process then exits with 128 + the signal, as the shell expects. A second signal kills
// at once (the default action).
#include <cstdint>
#include <string>

#include "sim/engine_config.hpp"

namespace crater {

// What the engine throws at the step boundary where it sees the signal: its state is then
// whole, so the run can take a checkpoint there (a guard's RunError leaves a step half done).
struct Interrupted : RunError {
  using RunError::RunError;
};

void install_interrupt_handlers();  // SIGINT and SIGTERM; idempotent
int interrupt_signal();             // 0, or the first signal received
// The RunError message for a stop at this step and time (s).
std::string interrupted_message(std::int64_t step, double time);

}  // namespace crater
