// Writes run.h5 frame by frame; layout in docs/output.md.
#include "io/hdf5_archive_sink.hpp"

#include <filesystem>
#include <stdexcept>

#include "io/derived_attributes.hpp"
#include "io/hdf5_archive_source.hpp"
#include "io/parallel_chunk_writer.hpp"
#include "io/run_archive_layout.hpp"

namespace crater {

namespace {

// Writes `values` as `rows` x `columns` when present; an empty vector means the engine did
// not gather that field for this sink, so the dataset is left out.
template <class T>
void write_if_present(hdf5::ParallelChunkWriter& writer, hid_t group, const char* name, const std::vector<T>& values,
                      std::size_t rows, std::size_t columns) {
  if (values.empty() && rows > 0) return;
  if (values.size() != rows * columns)
    throw std::invalid_argument(std::string("Hdf5ArchiveSink: frame field '") + name + "' has " +
                                std::to_string(values.size()) + " values, expected " + std::to_string(rows * columns));
  writer.add(group, name, values.data(), rows, columns);
}

}  // namespace

Hdf5ArchiveSink::Hdf5ArchiveSink(std::int64_t interval, std::string path, hdf5::DatasetOptions options)
    : interval_(interval), path_(std::move(path)), options_(options) {
  if (interval_ < 1) throw std::invalid_argument("Hdf5ArchiveSink: interval must be >= 1 step");
}

Hdf5ArchiveSink::~Hdf5ArchiveSink() { end(); }

SnapshotFields Hdf5ArchiveSink::fields() const {
  SnapshotFields f;
  f.velocities = f.spins = f.displacements = f.contacts = f.dissipation = true;
  return f;
}

void Hdf5ArchiveSink::open_file() {
  if (path_.empty()) throw std::invalid_argument("Hdf5ArchiveSink: no path and no run directory");
  const auto parent = std::filesystem::path(path_).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
  hdf5::QuietErrors quiet;
  file_ = hdf5::create_crash_safe_file(path_);
  hdf5::write_attribute(file_.get(), "format", std::string(run_archive::kFormat));
  hdf5::write_attribute(file_.get(), "format_version", run_archive::kFormatVersion);
  frames_ = hdf5::create_group(file_.get(), run_archive::kFramesGroup);
}

void Hdf5ArchiveSink::begin(const RunInfo& info) {
  const hdf5::ConcurrentUse use;
  if (path_.empty() && !info.run_dir.empty()) path_ = (std::filesystem::path(info.run_dir) / "run.h5").string();
  open_file();
  hdf5::QuietErrors quiet;
  if (info.scene) {
    hdf5::write_attribute(file_.get(), "scene_toml", info.scene->source_text);
    hdf5::write_attribute(file_.get(), "scene_path", info.scene->path);
    if (info.derived) hdf5::write_attribute(file_.get(), "derived_parameters", describe(*info.scene, *info.derived));
  }
  if (info.derived) write_derived_attributes(file_.get(), *info.derived);
  H5Fflush(file_.get(), H5F_SCOPE_LOCAL);
}

void Hdf5ArchiveSink::write(const Snapshot& s) {
  const hdf5::ConcurrentUse use;
  if (!file_.valid()) open_file();
  hdf5::QuietErrors quiet;
  const std::size_t n = s.particle_count(), m = s.contact_count();
  hdf5::Handle g = hdf5::create_group(frames_.get(), run_archive::frame_group_name(frames_written_));
  hdf5::write_attribute(g.get(), "step", s.step);
  hdf5::write_attribute(g.get(), "time", s.time);
  hdf5::write_attribute(g.get(), "dimension", static_cast<std::int64_t>(s.dimension));
  hdf5::write_attribute(g.get(), "box_lo", std::vector<double>(s.box_lo.begin(), s.box_lo.end()));
  hdf5::write_attribute(g.get(), "box_hi", std::vector<double>(s.box_hi.begin(), s.box_hi.end()));
  hdf5::write_attribute(g.get(), "periodic", std::vector<double>{double(s.periodic[0]), double(s.periodic[1]), double(s.periodic[2])});

  hdf5::ParallelChunkWriter writer(options_);
  static_assert(sizeof(ParticleKind) == 1);
  const auto* kind = reinterpret_cast<const std::uint8_t*>(s.kind.data());
  if (s.kind.size() != n) throw std::invalid_argument("Hdf5ArchiveSink: frame has kind.size() != particle count");
  writer.add(g.get(), "kind", kind, n, 1);
  run_archive::for_each_frame_field([&](const auto& f) {
    write_if_present(writer, g.get(), f.name, s.*f.member, f.per_contact ? m : n, f.columns);
  });

  writer.write();  // the frame's data, compressed on all cores
  hdf5::write_attribute(g.get(), run_archive::kCompleteAttribute, std::int64_t{1});
  g.close();
  if (H5Fflush(file_.get(), H5F_SCOPE_LOCAL) < 0)
    throw std::runtime_error(path_ + ": HDF5 flush failed: " + hdf5::innermost_error());
  ++frames_written_;
  if (hdf5::metadata_cache_full(file_.get())) {
    frames_.close();
    file_.close();
    file_ = hdf5::reopen_crash_safe_file(path_);
    frames_ = hdf5::open_group(file_.get(), run_archive::kFramesGroup);
  }
}

void Hdf5ArchiveSink::resume(const RunInfo& info, const ResumePoint& at) {
  namespace fs = std::filesystem;
  if (path_.empty() && !info.run_dir.empty()) path_ = (fs::path(info.run_dir) / "run.h5").string();
  const std::string old = path_ + ".resume";
  // a run.h5.resume left by an earlier resume that was stopped while rebuilding is the
  // stopped run's archive; run.h5 beside it is a partial rebuild
  std::error_code ec;
  if (!fs::exists(old, ec)) {
    if (!fs::exists(path_, ec)) throw InputError(path_ + ": missing; the run being resumed wrote it (run the scene again)");
    fs::rename(path_, old, ec);
    if (ec) throw InputError(path_ + ": cannot rename it to " + old + " (" + ec.message() + ")");
  }
  const std::int64_t keep = at.frames_kept(interval_);
  {
    const Hdf5ArchiveSource source(old);
    if (static_cast<std::int64_t>(source.frame_count()) < keep)
      throw InputError(old + ": holds " + std::to_string(source.frame_count()) + " whole frames, the checkpoint at step " +
                       std::to_string(at.step) + " follows " + std::to_string(keep));
    begin(info);
    for (std::int64_t k = 0; k < keep; ++k) {
      const Snapshot frame = source.read(static_cast<std::size_t>(k));
      if (frame.step != at.start_step + k * interval_)
        throw InputError(old + ": frame " + std::to_string(k) + " is of step " + std::to_string(frame.step) + ", expected " +
                         std::to_string(at.start_step + k * interval_));
      write(frame);
    }
  }
  fs::remove(old, ec);
}

void Hdf5ArchiveSink::end() {
  const hdf5::ConcurrentUse use;
  frames_.close();
  file_.close();
}

}  // namespace crater
