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
#include <memory>
#include <string>
#include <vector>

#include "sim/impact_run.hpp"
#include "sim/snapshot_sink.hpp"

namespace crater {

RunSummary run_impact(const Scene& scene, const DerivedParameters& p, Engine& engine, const std::string& dir,
                      std::vector<std::unique_ptr<SnapshotSink>> sinks, RunLog& log,
                      const CheckpointState::RunProgress* resume = nullptr);

}  // namespace crater
