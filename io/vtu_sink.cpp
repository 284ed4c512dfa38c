// VtuSink and the .vtu file writer.
#include "io/vtu_sink.hpp"

#include <vtkLZ4DataCompressor.h>
#include <vtkNew.h>
#include <vtkXMLUnstructuredGridWriter.h>
#include <vtkZLibDataCompressor.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <cstdlib>
#include <stdexcept>

#include "sim/scene.hpp"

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

namespace {
std::string frame_file_name(std::size_t frame) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%06zu.vtu", frame);
  return name;
}
}  // namespace

void VtuSink::resume(const RunInfo& info, const ResumePoint& at) {
  namespace fs = std::filesystem;
  begin(info);
  if (dir_.empty()) throw std::invalid_argument("VtuSink: no directory and no run directory");
  const std::string pvd = (fs::path(dir_) / "run.pvd").string();
  const auto keep = static_cast<std::size_t>(at.frames_kept(interval_));
  std::error_code ec;
  if (!fs::exists(pvd, ec)) throw InputError(pvd + ": missing; the run being resumed wrote it (run the scene again)");
  std::vector<PvdEntry> listed = read_pvd(pvd);
  if (listed.size() < keep)
    throw InputError(pvd + ": lists " + std::to_string(listed.size()) + " frames, the checkpoint at step " + std::to_string(at.step) +
                     " follows " + std::to_string(keep));
  listed.resize(keep);
  for (std::size_t k = 0; k < keep; ++k)
    if (listed[k].file != frame_file_name(k) || !fs::is_regular_file(fs::path(dir_) / listed[k].file, ec))
      throw InputError(pvd + ": frame " + std::to_string(k) + " (" + listed[k].file + ") is not the run's frame file " +
                       frame_file_name(k) + " in " + dir_);
  // the frames written after the checkpoint, whole or cut short
  std::vector<fs::path> later;
  for (const auto& e : fs::directory_iterator(dir_, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("frame_", 0) != 0) continue;
    const bool part = e.path().extension() == ".part";
    const std::string stem = part ? e.path().stem().string() : name;
    const std::size_t index = std::strtoull(stem.c_str() + 6, nullptr, 10);
    if (part || index >= keep) later.push_back(e.path());
  }
  for (const auto& p : later) fs::remove(p, ec);
  fs::remove(pvd + ".part", ec);
  entries_ = std::move(listed);
  write_pvd(pvd, entries_);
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
  const std::string name = frame_file_name(entries_.size());
  write_vtu_file((std::filesystem::path(dir_) / name).string(), frame, compression_);
  entries_.push_back({frame.time, name});
  write_pvd((std::filesystem::path(dir_) / "run.pvd").string(), entries_);
}

}  // namespace crater
