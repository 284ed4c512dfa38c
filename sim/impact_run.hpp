#pragma once
// The run protocol of `crater run`: advance an engine to the end of the scene (its steps,
// or until the intruder rests, or a time limit), writing intruder.csv, wall.csv and
// energy.csv at the output interval and streaming snapshots to the sinks.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "sim/derived_parameters.hpp"
#include "sim/engine.hpp"
#include "sim/run_log.hpp"
#include "sim/scene.hpp"
#include "sim/snapshot_sink.hpp"

namespace crater {

struct RunSummary {
  std::int64_t steps = 0;
  double sim_time = 0;           // s
  double wall_seconds = 0;       // s of computer time
  bool intruder = false;
  bool rested = false;           // the intruder came to rest (else a limit ended the run)
  double f_max = 0;              // N, peak upward contact force on the intruder
  double time_to_peak = 0;       // s after launch
  double penetration_depth = 0;  // m, first-touch height of the intruder bottom - lowest bottom
  double stop_time = 0;          // s after launch when it came to rest (or the end)
  double max_overlap = 0;        // largest overlap / smaller diameter
  double energy_initial = 0, energy_final = 0;  // J, ledger totals
};

struct RunPlan {
  std::string dir;                                  // run directory ("" = write nothing)
  std::vector<std::unique_ptr<SnapshotSink>> sinks;
  double surface_height = 0;                        // intruder bottom at first touch, m
  bool write_csv = true;
  // Checkpoints: every checkpoint_interval steps after the launch (0: none), and at the
  // step where Ctrl-C or SIGTERM stops the run, once the outputs are written up to there,
  // save_checkpoint gets the run's progress to save with the engine's state (none is
  // taken without it).
  std::int64_t checkpoint_interval = 0;
  std::function<void(const CheckpointState::RunProgress&)> save_checkpoint;
  // false over several MPI ranks: a signal reaches the ranks at different steps, and the
  // checkpoint is a collective call (the periodic ones are taken at the same step on all)
  bool checkpoint_at_stop = true;
  // A resumed run: the progress of the checkpoint the engine was restored from. The CSV
  // series and the sinks then continue their files from its step instead of starting them.
  const CheckpointState::RunProgress* resume = nullptr;
};

RunSummary run_to_end(const Scene& scene, const DerivedParameters& p, Engine& engine, RunPlan& plan, RunLog& log);

// The one-line summary, and the summary.csv header/row. The summary line is the last a
// finished run writes into its log, and starts with kSummaryLinePrefix (run_finished()).
inline constexpr const char* kSummaryLinePrefix = "summary: ";
std::string summary_line(const RunSummary& s);
std::string summary_csv_header();
std::string summary_csv_row(const DerivedParameters& p, const RunSummary& s);

}  // namespace crater
