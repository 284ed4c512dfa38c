// VtuSink and the .vtu file writer.
#include "io/vtu_sink.hpp"

#include <vtkLZ4DataCompressor.h>
#include <vtkNew.h>
#include <vtkXMLUnstructuredGridWriter.h>
#include <vtkZLibDataCompressor.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "io/paraview_state_script.hpp"
#include "io/vtu_grid.hpp"

namespace crater {

void write_vtu_file(const std::string& path, const Snapshot& frame, VtuCompression compression) {
  const std::string part = path + ".part";
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writer->SetFileName(part.c_str());
  writer->SetInputData(make_vtu_grid(frame));
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();   // raw binary, not base64
  writer->SetHeaderTypeToUInt64();   // blocks over 4 GiB
  switch (compression) {
    case VtuCompression::none: writer->SetCompressorTypeToNone(); break;
    case VtuCompression::zlib: writer->SetCompressorTypeToZLib(); break;
    case VtuCompression::lz4: writer->SetCompressorTypeToLZ4(); break;
  }
  if (writer->Write() != 1 || writer->GetErrorCode() != 0) throw std::runtime_error(part + ": VTK could not write the frame");
  std::filesystem::rename(part, path);
}

VtuSink::VtuSink(std::int64_t interval, std::string dir, VtuCompression compression)
    : interval_(interval), dir_(std::move(dir)), compression_(compression) {
  if (interval_ < 1) throw std::invalid_argument("VtuSink: interval must be >= 1 step");
}

SnapshotFields VtuSink::fields() const {
  SnapshotFields f;
  f.velocities = f.spins = f.displacements = f.contacts = f.dissipation = true;
  return f;
}

void VtuSink::begin(const RunInfo& info) {
  if (dir_.empty() && !info.run_dir.empty()) dir_ = (std::filesystem::path(info.run_dir) / "vtu").string();
}

void VtuSink::write(const Snapshot& frame) {
  if (dir_.empty()) throw std::invalid_argument("VtuSink: no directory and no run directory");
  if (entries_.empty()) {
    std::filesystem::create_directories(dir_);
    double smallest = 0;
    for (std::size_t i = 0; i < frame.radius.size(); ++i)
      if (frame.kind[i] == ParticleKind::grain && (smallest == 0 || frame.radius[i] < smallest)) smallest = frame.radius[i];
    write_paraview_state_script(dir_, {frame.dimension, smallest > 0 ? smallest : 0.1});
  }
  char name[32];
  std::snprintf(name, sizeof name, "frame_%06zu.vtu", entries_.size());
  write_vtu_file((std::filesystem::path(dir_) / name).string(), frame, compression_);
  entries_.push_back({frame.time, name});
  write_pvd((std::filesystem::path(dir_) / "run.pvd").string(), entries_);
}

}  // namespace crater
