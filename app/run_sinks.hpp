#pragma once
// Every sink a scene asks for: run.h5 and vtu/ ([output]) and one in-situ video per
// [[video]] table. Built (and their options checked) before the run writes anything.
#include <memory>
#include <vector>

#include "sim/scene.hpp"
#include "sim/snapshot_sink.hpp"

namespace crater {

std::vector<std::unique_ptr<SnapshotSink>> scene_sinks(const Scene& scene);

}  // namespace crater
