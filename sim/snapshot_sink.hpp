#pragma once
// Where the engine streams snapshots: HDF5 and VTU writers, the in-situ renderer,
// analysis probes. A sink declares the fields and the interval it needs; the engine
// gathers only their union, and gathering never changes the trajectory.
#include <cstdint>
#include <string>

#include "sim/derived_parameters.hpp"
#include "sim/scene.hpp"
#include "sim/snapshot.hpp"

namespace crater {

// What a sink may want to know about the run once, before the first frame.
struct RunInfo {
  const Scene* scene = nullptr;
  const DerivedParameters* derived = nullptr;
  std::string run_dir;   // the run directory (outputs go under it)
};

class SnapshotSink {
 public:
  virtual ~SnapshotSink() = default;
  virtual SnapshotFields fields() const = 0;
  virtual std::int64_t interval() const = 0;   // steps between frames, >= 1
  virtual void begin(const RunInfo& /*info*/) {}
  virtual void write(const Snapshot& frame) = 0;
  virtual void end() {}                         // the run finished (or stopped): close files
};

}  // namespace crater
