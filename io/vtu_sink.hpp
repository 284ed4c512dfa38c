#pragma once
// VTU for ParaView: DIR/vtu/frame_NNNNNN.vtu per frame (binary appended data), DIR/vtu/run.pvd
// with the frame times, rewritten after every frame so it is valid at any moment, and
// DIR/vtu/crater_state.py (grains as spheres, force chains as tubes). Arrays: vtu_grid.hpp.
#include <cstdint>
#include <string>
#include <vector>

#include "io/pvd_index.hpp"
#include "sim/snapshot_sink.hpp"

namespace crater {

enum class VtuCompression { none, zlib, lz4 };

class VtuSink : public SnapshotSink {
 public:
  // dir: where the series goes; empty = RUN_DIR/vtu from RunInfo at begin().
  // interval: steps between frames (OutputSpec::vtu_interval).
  explicit VtuSink(std::int64_t interval, std::string dir = "", VtuCompression compression = VtuCompression::lz4);

  SnapshotFields fields() const override;
  std::int64_t interval() const override { return interval_; }
  void begin(const RunInfo& info) override;
  void write(const Snapshot& frame) override;
  // Keeps the frames up to the checkpoint (listed in run.pvd; every frame file is whole or
  // a .part), removes the later ones and rewrites run.pvd with the kept ones.
  void resume(const RunInfo& info, const ResumePoint& at) override;

  const std::string& directory() const { return dir_; }
  std::size_t frames_written() const { return entries_.size(); }

 private:
  std::int64_t interval_;
  std::string dir_;
  VtuCompression compression_;
  std::vector<PvdEntry> entries_;
};

// Writes one frame as a .vtu file (written to FILE.part, then renamed).
void write_vtu_file(const std::string& path, const Snapshot& frame, VtuCompression compression);

}  // namespace crater
