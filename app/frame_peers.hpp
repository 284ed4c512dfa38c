#pragma once
// For the ranks of a run shared among several MPI ranks that do not write it: a sink per
// sink of the writing rank, asking for the same fields at the same interval and writing
// nothing. The frames of a shared run are gathered from every rank (a collective call), so
// every rank has to take them at the same steps as the one that writes them.
#include <memory>
#include <vector>

#include "sim/snapshot_sink.hpp"

namespace crater {

std::vector<std::unique_ptr<SnapshotSink>> frame_peers(const std::vector<std::unique_ptr<SnapshotSink>>& sinks);

}  // namespace crater
