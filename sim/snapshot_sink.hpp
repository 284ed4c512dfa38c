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

// Where a resumed run (crater run --resume) continues a sink's output: the step of the
// run's checkpoint, the step its frames count from (one every interval() steps from
// start_step on), and the mark the sink's checkpoint() returned at that checkpoint.
struct ResumePoint {
  std::int64_t start_step = 0;
  std::int64_t step = 0;
  std::int64_t mark = 0;
  // The frames the run had written up to the checkpoint, which the sink keeps.
  std::int64_t frames_kept(std::int64_t interval) const { return (step - start_step) / interval + 1; }
};

class SnapshotSink {
 public:
  virtual ~SnapshotSink() = default;
  virtual SnapshotFields fields() const = 0;
  virtual std::int64_t interval() const = 0;   // steps between frames, >= 1
  virtual void begin(const RunInfo& /*info*/) {}
  virtual void write(const Snapshot& frame) = 0;
  virtual void end() {}                         // the run finished (or stopped): close files

  // The run takes a checkpoint after this step's frames: what was written so far must be
  // whole on disk (a kill may come next). Returns what resume() needs to continue from
  // here, kept in the checkpoint.
  virtual std::int64_t checkpoint() { return 0; }
  // Instead of begin(), in a run resumed from its checkpoint: drop whatever the stopped run
  // wrote after the checkpoint, and continue so that the output ends as the output of a
  // run never stopped would. Throws InputError naming the file when it cannot.
  virtual void resume(const RunInfo& info, const ResumePoint& at) = 0;
  // After end() in a run that finished: nothing will resume it, so what only a resume
  // needs goes.
  virtual void drop_resume_files() {}
};

}  // namespace crater
