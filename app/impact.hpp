#pragma once
// One impact into its run directory, from an engine holding the bed: place and launch the
// intruder, save the pre-impact reference, run to the end, write summary.csv. Shared by
// `crater run` and `crater sweep`. A guard stopping the run, or an output failing, writes
// DIR/FAILED and the reason into the log, and rethrows.
#include <memory>
#include <string>
#include <vector>

#include "sim/impact_run.hpp"
#include "sim/snapshot_sink.hpp"

namespace crater {

RunSummary run_impact(const Scene& scene, const DerivedParameters& p, Engine& engine, const std::string& dir,
                      std::vector<std::unique_ptr<SnapshotSink>> sinks, RunLog& log);

}  // namespace crater
