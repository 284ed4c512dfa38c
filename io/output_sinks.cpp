// make_output_sinks(): OutputSpec -> Hdf5ArchiveSink / VtuSink.
#include "io/output_sinks.hpp"

#include "io/hdf5_archive_sink.hpp"
#include "io/vtu_sink.hpp"

namespace crater {

std::vector<std::unique_ptr<SnapshotSink>> make_output_sinks(const OutputSpec& output) {
  std::vector<std::unique_ptr<SnapshotSink>> sinks;
  if (output.hdf5_interval > 0) sinks.push_back(std::make_unique<Hdf5ArchiveSink>(output.hdf5_interval));
  if (output.vtu_interval > 0) sinks.push_back(std::make_unique<VtuSink>(output.vtu_interval));
  return sinks;
}

}  // namespace crater
