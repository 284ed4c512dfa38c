#pragma once
// One impact into its run directory, from an engine holding the bed: place and launch the
// intruder, save the pre-impact reference, run to the end, write summary.csv. Shared by
// `crater run` and `crater sweep`. A guard stopping the run, or an output failing, writes
// DIR/FAILED and the reason into the log, and rethrows.
//
// Checkpoints go to DIR/checkpoint.h5 ([output] checkpoint_interval, and at a stop by
// Ctrl-C or SIGTERM), with the run's progress and this binary's identity; a finished run
// removes it. With `resume` (the progress of that checkpoint, the engine restored from
// it), the run goes on from there: nothing is placed, the outputs continue (run_to_end).
//
// `ranks` > 1: one run shared among that many MPI ranks (sim/decomposed_engine.hpp): every
// rank calls this with the same arguments but `dir` and `sinks`, which only the rank
// writing the run has (dir empty, sinks that write nothing, elsewhere); no energy ledger.
#include <memory>
#include <string>
#include <vector>

#include "sim/impact_run.hpp"
#include "sim/snapshot_sink.hpp"

namespace crater {

// For a run over several MPI ranks: refuses what it cannot write (a video of the dissipated
// energy, by its key: the energy ledger is not built over ranks) and drops energy.csv from
// the scene and its text (so that its scene.toml and checkpoints say so). Returns whether
// energy.csv was asked for.
bool fit_outputs_to_ranks(Scene& scene);

RunSummary run_impact(const Scene& scene, const DerivedParameters& p, Engine& engine, const std::string& dir,
                      std::vector<std::unique_ptr<SnapshotSink>> sinks, RunLog& log,
                      const CheckpointState::RunProgress* resume = nullptr, int ranks = 1);

}  // namespace crater
