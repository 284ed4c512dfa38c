#pragma once
// The file sinks a scene's [output] section asks for: run.h5 every hdf5_interval steps
// and vtu/ every vtu_interval steps (0 = none), both under the run directory given to
// begin() in RunInfo::run_dir.
#include <memory>
#include <vector>

#include "sim/scene.hpp"
#include "sim/snapshot_sink.hpp"

namespace crater {

std::vector<std::unique_ptr<SnapshotSink>> make_output_sinks(const OutputSpec& output);

}  // namespace crater
