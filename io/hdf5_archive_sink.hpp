#pragma once
// The run archive run.h5: one group per frame, chunked and deflated, the scene TOML and
// every derived parameter as root attributes. Flushed after every frame, and written so
// that a run killed at any moment (even SIGKILL) leaves a file that opens and holds every
// completed frame (see hdf5_file.hpp, create_crash_safe_file). The same frames give the
// same bytes: no object timestamps are stored.
#include <cstdint>
#include <string>

#include "io/hdf5_file.hpp"
#include "sim/snapshot_sink.hpp"

namespace crater {

class Hdf5ArchiveSink : public SnapshotSink {
 public:
  // path: the archive; empty = RUN_DIR/run.h5 from RunInfo at begin(). interval: steps
  // between frames (OutputSpec::hdf5_interval).
  explicit Hdf5ArchiveSink(std::int64_t interval, std::string path = "", hdf5::DatasetOptions options = {});
  ~Hdf5ArchiveSink() override;

  SnapshotFields fields() const override;
  std::int64_t interval() const override { return interval_; }
  void begin(const RunInfo& info) override;
  void write(const Snapshot& frame) override;
  void end() override;
  // run.h5 is written anew with the kept frames of the stopped run's archive, read back
  // from it (renamed run.h5.resume meanwhile): the same HDF5 calls in the same order as
  // the run that wrote them made, so that the file continues byte for byte as the archive
  // of a run never stopped. (HDF5 updates its metadata in place, so the stopped run's file
  // cannot just be cut back.)
  void resume(const RunInfo& info, const ResumePoint& at) override;

  const std::string& path() const { return path_; }
  std::size_t frames_written() const { return frames_written_; }

 private:
  void open_file();

  std::int64_t interval_;
  std::string path_;
  hdf5::DatasetOptions options_;
  hdf5::Handle file_, frames_;
  std::size_t frames_written_ = 0;
};

}  // namespace crater
