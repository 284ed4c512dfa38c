// run.h5 reader; layout in docs/output.md.
#include "io/hdf5_archive_source.hpp"

#include <algorithm>
#include <sstream>
#include <string_view>

#include "io/derived_attributes.hpp"
#include "io/run_archive_layout.hpp"
#include "sim/scene.hpp"

namespace crater {

namespace {

herr_t collect_name(hid_t, const char* name, const H5L_info_t*, void* out) {
  static_cast<std::vector<std::string>*>(out)->emplace_back(name);
  return 0;
}

// Reads an optional per-particle or per-contact field; leaves `out` empty when absent.
template <class T>
void read_optional(hid_t g, const char* name, std::vector<T>& out, std::size_t rows, std::size_t columns,
                   const std::string& where) {
  if (!hdf5::has_link(g, name)) return;
  const hdf5::Shape shape = hdf5::read_dataset(g, name, out, where);
  if (shape.rows != rows || shape.columns != columns)
    throw InputError(where + ": dataset '" + name + "' is " + std::to_string(shape.rows) + " x " +
                     std::to_string(shape.columns) + ", expected " + std::to_string(rows) + " x " + std::to_string(columns));
}

}  // namespace

Hdf5ArchiveSource::Hdf5ArchiveSource(const std::string& path) : path_(path) {
  // everything a reader may ask of the archive, first in a child (hdf5_file.hpp)
  if (!hdf5::metadata_only())
    hdf5::probe_in_child(path_, [&] {
      const Hdf5ArchiveSource source(path_);
      for (std::size_t f = 0; f < source.frame_count(); ++f) (void)source.read(f);
      (void)source.scene_text();
      if (source.has_derived()) (void)source.derived();
    });
  const hdf5::ConcurrentUse use;
  hdf5::QuietErrors quiet;
  file_ = hdf5::open_read_only(path_);
  if (!hdf5::has_attribute(file_.get(), "format") ||
      hdf5::read_text_attribute(file_.get(), "format", path_) != run_archive::kFormat)
    throw InputError(path_ + ": not a crater run archive (no 'format' attribute \"" + run_archive::kFormat + "\")");
  hdf5::Handle frames = hdf5::open_group(file_.get(), run_archive::kFramesGroup);
  if (!frames.valid()) throw InputError(path_ + ": no /frames group");
  std::vector<std::string> names;
  if (H5Literate(frames.get(), H5_INDEX_NAME, H5_ITER_INC, nullptr, collect_name, &names) < 0)
    throw InputError(path_ + ": /frames is unreadable (" + hdf5::innermost_error() + ")");
  std::sort(names.begin(), names.end());
  for (const auto& name : names) {
    hdf5::Handle g = hdf5::open_group(frames.get(), name);
    if (g.valid() && hdf5::has_attribute(g.get(), run_archive::kCompleteAttribute) &&
        hdf5::read_int_attribute(g.get(), run_archive::kCompleteAttribute, path_) == 1)
      frame_names_.push_back(name);
  }
}

Hdf5ArchiveSource::~Hdf5ArchiveSource() {
  const hdf5::ConcurrentUse use;
  file_.close();
}

Snapshot Hdf5ArchiveSource::read(std::size_t frame) const {
  const hdf5::ConcurrentUse use;
  if (frame >= frame_names_.size())
    throw InputError(path_ + ": frame " + std::to_string(frame) + " requested, the archive has " +
                     std::to_string(frame_names_.size()));
  hdf5::QuietErrors quiet;
  const std::string group_path = std::string("/") + run_archive::kFramesGroup + "/" + frame_names_[frame];
  const std::string where = path_ + ": " + group_path;
  hdf5::Handle g(H5Gopen2(file_.get(), group_path.c_str(), H5P_DEFAULT));
  if (!g.valid()) throw InputError(where + ": cannot open (" + hdf5::innermost_error() + ")");

  Snapshot s;
  s.step = hdf5::read_int_attribute(g.get(), "step", where);
  s.time = hdf5::read_double_attribute(g.get(), "time", where);
  s.dimension = static_cast<int>(hdf5::read_int_attribute(g.get(), "dimension", where));
  const auto lo = hdf5::read_double_array_attribute(g.get(), "box_lo", where);
  const auto hi = hdf5::read_double_array_attribute(g.get(), "box_hi", where);
  const auto periodic = hdf5::read_double_array_attribute(g.get(), "periodic", where);
  if (lo.size() != 3 || hi.size() != 3 || periodic.size() != 3) throw InputError(where + ": box attributes need 3 values");
  for (int a = 0; a < 3; ++a) { s.box_lo[a] = lo[a]; s.box_hi[a] = hi[a]; s.periodic[a] = periodic[a] != 0; }

  const std::size_t n = hdf5::read_dataset(g.get(), "id", s.id, where).rows;
  std::vector<std::uint8_t> kind;
  read_optional(g.get(), "kind", kind, n, 1, where);
  s.kind.assign(n, ParticleKind::grain);
  for (std::size_t k = 0; k < kind.size(); ++k) s.kind[k] = static_cast<ParticleKind>(kind[k]);
  const std::size_t m = hdf5::has_link(g.get(), "contact_i") ? hdf5::read_dataset(g.get(), "contact_i", s.contact_i, where).rows : 0;
  run_archive::for_each_frame_field([&](const auto& f) {
    const std::string_view name = f.name;
    if (name != "id" && name != "contact_i") read_optional(g.get(), f.name, s.*f.member, f.per_contact ? m : n, f.columns, where);
  });
  for (std::size_t c = 0; c < m; ++c) {
    const bool i_ok = s.contact_i[c] >= 0 && static_cast<std::size_t>(s.contact_i[c]) < n;
    const bool j_ok = s.contact_j[c] == kWallIndex || (s.contact_j[c] >= 0 && static_cast<std::size_t>(s.contact_j[c]) < n);
    if (!i_ok || !j_ok) throw InputError(where + ": contact " + std::to_string(c) + " names a particle index out of range");
  }
  return s;
}

std::string Hdf5ArchiveSource::missing(const SnapshotFields& needed) const {
  if (!needed.dissipation || frame_names_.empty()) return {};
  const hdf5::ConcurrentUse use;
  hdf5::QuietErrors quiet;
  const std::string group_path = std::string("/") + run_archive::kFramesGroup + "/" + frame_names_.front();
  hdf5::Handle g(H5Gopen2(file_.get(), group_path.c_str(), H5P_DEFAULT));
  if (g.valid() && hdf5::has_link(g.get(), "dissipated")) return {};
  return "each grain's dissipated energy, which a run over several MPI ranks does not keep (no energy ledger): run it on one "
         "rank for this view";
}

std::string Hdf5ArchiveSource::scene_text() const {
  const hdf5::ConcurrentUse use;
  hdf5::QuietErrors quiet;
  std::string text;
  if (hdf5::has_attribute(file_.get(), "scene_toml")) text = hdf5::read_text_attribute(file_.get(), "scene_toml", path_);
  if (hdf5::has_attribute(file_.get(), "derived_parameters")) {
    std::istringstream lines(hdf5::read_text_attribute(file_.get(), "derived_parameters", path_));
    text += "\n# derived parameters\n";
    for (std::string line; std::getline(lines, line);) text += "# " + line + "\n";
  }
  return text;
}

bool Hdf5ArchiveSource::has_derived() const {
  const hdf5::ConcurrentUse use;
  return hdf5::has_attribute(file_.get(), "v_a");
}

DerivedParameters Hdf5ArchiveSource::derived() const {
  const hdf5::ConcurrentUse use;
  hdf5::QuietErrors quiet;
  return read_derived_attributes(file_.get(), path_);
}

}  // namespace crater
