#pragma once
// Reads run.h5 back: the frames whose `complete` attribute is set (a frame being written
// when the run stopped is skipped), the scene TOML and the derived parameters.
#include <string>
#include <vector>

#include "io/hdf5_file.hpp"
#include "io/snapshot_source.hpp"
#include "sim/derived_parameters.hpp"

namespace crater {

class Hdf5ArchiveSource : public SnapshotSource {
 public:
  // Throws InputError naming the file: not HDF5, truncated, not a crater run archive.
  explicit Hdf5ArchiveSource(const std::string& path);
  ~Hdf5ArchiveSource() override;

  std::size_t frame_count() const override { return frame_names_.size(); }
  Snapshot read(std::size_t frame) const override;
  // The scene TOML followed by the derived parameters as TOML comments.
  std::string scene_text() const override;
  // The derived parameters stored as root attributes; has_derived() is false for an
  // archive written without them (RunInfo::derived was null), and derived() then throws.
  bool has_derived() const override;
  DerivedParameters derived() const override;
  // A run over several MPI ranks keeps no energy ledger: its frames have no 'dissipated'.
  std::string missing(const SnapshotFields& needed) const override;

 private:
  std::string path_;
  hdf5::Handle file_;
  std::vector<std::string> frame_names_;   // completed frames, in order
};

}  // namespace crater
