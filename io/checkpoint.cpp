// Checkpoints (sim/checkpoint_state.hpp) as HDF5: every field, checksummed chunks,
// written to a temporary file, synced and renamed so that a file with the final name is
// always whole. Layout in docs/output.md.
#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <algorithm>
#include <filesystem>
#include <functional>
#include <unordered_set>
#include <vector>
#include <stdexcept>

#include "io/hdf5_file.hpp"
#include "sim/checkpoint_state.hpp"
#include "sim/scene.hpp"

namespace crater {

namespace {

constexpr const char* kFormat = "crater checkpoint";
// 2: periodic images, per-particle dissipation, pending dashpot work, the run's records and
// progress (reference_position unfolded when `image` is there). 1 is still read.
constexpr std::int64_t kFormatVersion = 2;

hdf5::DatasetOptions checkpoint_options() {
  hdf5::DatasetOptions o;
  o.checksum = true;   // a flipped bit anywhere in the data makes the read fail
  o.deflate_level = 1;
  return o;
}

// Reads `name` whole, or with `part` only its rows r with (*part)[r] set; returns the file's
// shape of it either way.
template <class T>
hdf5::Shape read_rows(hid_t file, const char* name, std::vector<T>& out, const std::vector<std::uint8_t>* part,
                      const std::string& where) {
  return part ? hdf5::read_dataset_rows(file, name, out, *part, where) : hdf5::read_dataset(file, name, out, where);
}

// Reads `name` (whole, or its rows of `part`) and checks it is rows x columns (a 1-column
// dataset is rank 1).
template <class T>
void read_exact(hid_t file, const char* name, std::vector<T>& out, std::size_t rows, std::size_t columns, const std::string& where,
                const std::vector<std::uint8_t>* part = nullptr) {
  const hdf5::Shape shape = read_rows(file, name, out, part, where);
  if (shape.rows != rows || shape.columns != columns)
    throw InputError(where + ": dataset '" + name + "' is " + std::to_string(shape.rows) + " x " + std::to_string(shape.columns) +
                     ", expected " + std::to_string(rows) + " x " + std::to_string(columns));
}

// An optional dataset: absent, 0 rows, or exactly rows x columns.
template <class T>
void read_optional_rows(hid_t file, const char* name, std::vector<T>& out, std::size_t rows, std::size_t columns,
                        const std::string& where, const std::vector<std::uint8_t>* part = nullptr) {
  if (!hdf5::has_link(file, name)) return;
  const hdf5::Shape shape = read_rows(file, name, out, part, where);
  if (shape.rows != 0 && (shape.rows != rows || shape.columns != columns))
    throw InputError(where + ": dataset '" + name + "' is " + std::to_string(shape.rows) + " x " + std::to_string(shape.columns) +
                     ", expected " + std::to_string(rows) + " x " + std::to_string(columns) + " or none");
}

template <class T>
void write_rows(hid_t file, const char* name, const std::vector<T>& values, std::size_t rows, std::size_t columns) {
  if (values.size() != rows * columns)
    throw std::invalid_argument(std::string("write_checkpoint: '") + name + "' has " + std::to_string(values.size()) +
                                " values, expected " + std::to_string(rows) + " x " + std::to_string(columns));
  hdf5::write_dataset(file, name, values.data(), rows, columns, checkpoint_options());
}

// The seal: from format 2 on the file begins with a 512-byte HDF5 user block holding the
// length of the file and an FNV-1a 64 checksum of every byte after the block, so that any
// change to a checkpoint after it was written (a flipped bit, a copy cut short) is refused
// before HDF5 reads it (HDF5 checksums none of the metadata of the files crater writes).
constexpr std::size_t kSealBytes = 512;
constexpr const char* kSealMagic = "crater checkpoint seal 1\n";

struct Seal {
  std::uint64_t length = 0, checksum = 0;
};

// The length and checksum of the file's bytes from kSealBytes on.
Seal measure(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw InputError(path + ": cannot read");
  Seal s;
  s.checksum = 1469598103934665603ull;
  std::vector<unsigned char> buffer(1 << 20);
  std::size_t at = 0;
  for (std::size_t n; (n = std::fread(buffer.data(), 1, buffer.size(), f)) > 0;) {
    for (std::size_t k = at < kSealBytes ? kSealBytes - at : 0; k < n; ++k) {
      s.checksum ^= buffer[k];
      s.checksum *= 1099511628211ull;
    }
    at += n;
  }
  std::fclose(f);
  s.length = at;
  return s;
}

void write_seal(const std::string& path) {
  const Seal s = measure(path);
  char block[kSealBytes] = {};
  std::snprintf(block, sizeof block, "%slength %llu\nfnv1a64 %016llx\n", kSealMagic, static_cast<unsigned long long>(s.length),
                static_cast<unsigned long long>(s.checksum));
  std::FILE* f = std::fopen(path.c_str(), "r+b");
  if (!f) throw std::runtime_error(path + ": cannot reopen to seal");
  const bool ok = std::fwrite(block, 1, sizeof block, f) == sizeof block;
  if (std::fclose(f) != 0 || !ok) throw std::runtime_error(path + ": writing the seal failed");
}

// Whether the file is sealed; throws InputError when the seal does not match its bytes.
bool check_seal(const std::string& path) {
  char block[kSealBytes + 1] = {};
  {
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) throw InputError(path + ": cannot read");
    const std::size_t n = std::fread(block, 1, kSealBytes, f);
    std::fclose(f);
    if (n < std::strlen(kSealMagic) || std::memcmp(block, kSealMagic, std::strlen(kSealMagic)) != 0) return false;
  }
  unsigned long long length = 0, checksum = 0;
  if (std::sscanf(block + std::strlen(kSealMagic), "length %llu\nfnv1a64 %16llx", &length, &checksum) != 2)
    throw InputError(path + ": corrupt checkpoint (its seal, the first 512 bytes, is unreadable)");
  const Seal s = measure(path);
  if (s.length != length)
    throw InputError(path + ": " + (s.length < length ? "truncated" : "corrupt") + " checkpoint (" + std::to_string(s.length) +
                     " bytes, it was written with " + std::to_string(length) + ")");
  if (s.checksum != checksum)
    throw InputError(path + ": corrupt checkpoint (its bytes changed after it was written: checksum mismatch)");
  return true;
}

void sync_file(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) throw std::runtime_error(path + ": cannot reopen to sync");
  const int rc = ::fsync(fd);
  ::close(fd);
  if (rc != 0) throw std::runtime_error(path + ": fsync failed");
}

}  // namespace

void write_checkpoint(const std::string& path, const CheckpointState& s) {
  const hdf5::ConcurrentUse use;
  if (s.dimension != 2 && s.dimension != 3) throw std::invalid_argument("write_checkpoint: dimension must be 2 or 3");
  const std::size_t n = s.id.size(), h = s.history_id_i.size();
  const std::size_t dim = static_cast<std::size_t>(s.dimension), spin = s.dimension == 2 ? 1 : 3;
  const std::string temp = path + ".tmp" + std::to_string(::getpid());
  {
    hdf5::QuietErrors quiet;
    hdf5::Handle fcpl(H5Pcreate(H5P_FILE_CREATE));
    H5Pset_userblock(fcpl.get(), kSealBytes);  // the seal's room
    hdf5::Handle file(H5Fcreate(temp.c_str(), H5F_ACC_TRUNC, fcpl.get(), H5P_DEFAULT));
    if (!file.valid()) throw std::runtime_error(temp + ": cannot create checkpoint: " + hdf5::innermost_error());
    const hid_t f = file.get();
    hdf5::write_attribute(f, "format", std::string(kFormat));
    hdf5::write_attribute(f, "format_version", kFormatVersion);
    hdf5::write_attribute(f, "dimension", static_cast<std::int64_t>(s.dimension));
    hdf5::write_attribute(f, "step", s.step);
    hdf5::write_attribute(f, "time", s.time);
    hdf5::write_attribute(f, "bed_hash", s.bed_hash);
    hdf5::write_attribute(f, "scene_text", s.scene_text);
    hdf5::write_attribute(f, "derived_text", s.derived_text);
    hdf5::write_attribute(f, "particle_count", static_cast<std::int64_t>(n));
    hdf5::write_attribute(f, "history_count", static_cast<std::int64_t>(h));
    write_rows(f, "id", s.id, n, 1);
    write_rows(f, "kind", s.kind, n, 1);
    write_rows(f, "radius", s.radius, n, 1);
    write_rows(f, "mass", s.mass, n, 1);
    write_rows(f, "position", s.position, n, dim);
    write_rows(f, "velocity", s.velocity, n, dim);
    write_rows(f, "omega", s.omega, n, spin);
    write_rows(f, "force", s.force, n, dim);
    write_rows(f, "torque", s.torque, n, spin);
    write_rows(f, "reference_position", s.reference_position, s.reference_position.empty() ? 0 : n, dim);
    write_rows(f, "list_position", s.list_position, s.list_position.size() / dim, dim);
    write_rows(f, "history_id_i", s.history_id_i, h, 1);
    write_rows(f, "history_id_j", s.history_id_j, h, 1);
    write_rows(f, "history_shear", s.history_shear, h, dim);
    write_rows(f, "ledger", s.ledger, s.ledger.size(), 1);
    write_rows(f, "image", s.image, s.image.empty() ? 0 : n, dim);
    write_rows(f, "dissipated", s.dissipated, s.dissipated.empty() ? 0 : n, 1);
    const std::size_t pending = s.damping_pending.size();
    write_rows(f, "damping_id_i", s.damping_id_i, pending, 1);
    write_rows(f, "damping_id_j", s.damping_id_j, pending, 1);
    write_rows(f, "damping_pending", s.damping_pending, pending, 1);
    if (s.has_records) {
      hdf5::write_attribute(f, "peak_force", s.peak_force);
      hdf5::write_attribute(f, "peak_time", s.peak_time);
      hdf5::write_attribute(f, "lowest", s.lowest);
      hdf5::write_attribute(f, "overlap_fraction", s.overlap_fraction);
      hdf5::write_attribute(f, "overlap_step", s.overlap_step);
      hdf5::write_attribute(f, "overlap_id_i", s.overlap_id_i);
      hdf5::write_attribute(f, "overlap_id_j", s.overlap_id_j);
    }
    if (s.run.present) {
      hdf5::write_attribute(f, "run_crater_version", s.run.crater_version);
      hdf5::write_attribute(f, "run_scene_path", s.run.scene_path);
      hdf5::write_attribute(f, "run_start_step", s.run.start_step);
      hdf5::write_attribute(f, "run_start_time", s.run.start_time);
      hdf5::write_attribute(f, "run_slow_since", s.run.slow_since);
      hdf5::write_attribute(f, "run_energy_initial", s.run.energy_initial);
      hdf5::write_attribute(f, "run_surface_height", s.run.surface_height);
      hdf5::write_attribute(f, "run_ledger_kept", std::int64_t{s.run.ledger_kept ? 1 : 0});
      write_rows(f, "run_sink_marks", s.run.sink_marks, s.run.sink_marks.size(), 1);
    }
    hdf5::write_attribute(f, "complete", std::int64_t{1});
    if (file.close() < 0) throw std::runtime_error(temp + ": closing the checkpoint failed: " + hdf5::innermost_error());
  }
  write_seal(temp);
  sync_file(temp);
  std::error_code ec;
  std::filesystem::rename(temp, path, ec);
  if (ec) throw std::runtime_error(path + ": cannot move the checkpoint into place: " + ec.message());
}

namespace {
using GrainFilter = std::function<bool(double, double)>;
CheckpointState read_sealed_or_not(const std::string& path, const std::string& expected_hash, bool sealed, const GrainFilter* holds);
}  // namespace

CheckpointState read_checkpoint(const std::string& path, const std::string& expected_hash) {
  if (!std::filesystem::exists(path)) throw InputError(path + ": no such checkpoint file");
  const bool sealed = check_seal(path);
  // first in a child (hdf5_file.hpp): a file with a seal that matches was written by crater,
  // but one without is anybody's
  hdf5::probe_in_child(path, [&] { (void)read_sealed_or_not(path, expected_hash, sealed, nullptr); });
  return read_sealed_or_not(path, expected_hash, sealed, nullptr);
}

CheckpointState read_checkpoint_part(const std::string& path, const std::string& expected_hash, const GrainFilter& holds) {
  if (!std::filesystem::exists(path)) throw InputError(path + ": no such checkpoint file");
  const bool sealed = check_seal(path);
  hdf5::probe_in_child(path, [&] { (void)read_sealed_or_not(path, expected_hash, sealed, &holds); });
  return read_sealed_or_not(path, expected_hash, sealed, &holds);
}

double checkpoint_max_grain_radius(const std::string& path) {
  if (!std::filesystem::exists(path)) throw InputError(path + ": no such checkpoint file");
  const auto read = [&] {
    const hdf5::ConcurrentUse use;
    hdf5::QuietErrors quiet;
    hdf5::Handle file = hdf5::open_read_only(path);
    std::vector<std::uint8_t> kind;
    hdf5::read_dataset(file.get(), "kind", kind, path);
    double rmax = 0;
    hdf5::visit_dataset(file.get(), "radius", std::function<void(std::size_t, std::size_t, const double*)>(
                                                  [&](std::size_t first, std::size_t rows, const double* r) {
                                                    for (std::size_t k = 0; k < rows; ++k)
                                                      if (first + k < kind.size() && kind[first + k] == 0) rmax = std::max(rmax, r[k]);
                                                  }),
                        path);
    return rmax;
  };
  hdf5::probe_in_child(path, [&] { (void)read(); });
  return read();
}

namespace {
// The particle datasets read whole, or (holds) only the rows of the grains whose first two
// coordinates it holds and of the intruder, with the histories of those grains' contacts
// (a history with a kept grain, or the intruder's with the wall) and the kept grains' places
// among the file's grains as their order keys (sort_cell).
CheckpointState read_sealed_or_not(const std::string& path, const std::string& expected_hash, bool sealed, const GrainFilter* holds) {
  const hdf5::ConcurrentUse use;
  hdf5::QuietErrors quiet;
  hdf5::Handle file = hdf5::open_read_only(path);
  const hid_t f = file.get();
  if (!hdf5::has_attribute(f, "format") || hdf5::read_text_attribute(f, "format", path) != kFormat)
    throw InputError(path + ": not a crater checkpoint (no 'format' attribute \"" + std::string(kFormat) + "\")");
  const auto version = hdf5::read_int_attribute(f, "format_version", path);
  if (version < 1 || version > kFormatVersion)
    throw InputError(path + ": checkpoint format version " + std::to_string(version) + ", this crater reads 1 to " +
                     std::to_string(kFormatVersion));
  if (!hdf5::has_attribute(f, "complete")) throw InputError(path + ": incomplete checkpoint (written by a run that stopped)");
  if (version >= 2 && !sealed) throw InputError(path + ": corrupt checkpoint (format 2 without its seal, the first 512 bytes)");

  CheckpointState s;
  s.bed_hash = hdf5::read_text_attribute(f, "bed_hash", path);
  if (!expected_hash.empty() && s.bed_hash != expected_hash)
    throw InputError(path + ": checkpoint is of bed hash " + s.bed_hash + ", the scene's bed hash is " + expected_hash +
                     " (the bed parameters changed)");
  s.dimension = static_cast<int>(hdf5::read_int_attribute(f, "dimension", path));
  if (s.dimension != 2 && s.dimension != 3) throw InputError(path + ": dimension " + std::to_string(s.dimension) + ", expected 2 or 3");
  s.step = hdf5::read_int_attribute(f, "step", path);
  s.time = hdf5::read_double_attribute(f, "time", path);
  s.scene_text = hdf5::read_text_attribute(f, "scene_text", path);
  s.derived_text = hdf5::read_text_attribute(f, "derived_text", path);
  const auto n = static_cast<std::size_t>(hdf5::read_int_attribute(f, "particle_count", path));
  const auto h = static_cast<std::size_t>(hdf5::read_int_attribute(f, "history_count", path));
  const std::size_t dim = static_cast<std::size_t>(s.dimension), spin = s.dimension == 2 ? 1 : 3;

  // the rows to read: every one, or those of a part
  std::vector<std::uint8_t> keep, keep_history;
  if (holds) {
    std::vector<std::uint8_t> kind;
    read_exact(f, "kind", kind, n, 1, path);
    keep.assign(n, 1);
    hdf5::visit_dataset(f, "position", std::function<void(std::size_t, std::size_t, const double*)>(
                                           [&](std::size_t first, std::size_t rows, const double* x) {
                                             for (std::size_t k = 0; k < rows && first + k < n; ++k)
                                               if (kind[first + k] == 0) keep[first + k] = (*holds)(x[k * dim], x[k * dim + 1]);
                                           }),
                        path);
    std::size_t grains = 0;
    while (grains < n && kind[grains] == 0) ++grains;
    for (std::size_t k = grains; k < n; ++k)
      if (kind[k] == 0) throw InputError(path + ": a checkpoint whose grains are not all before its intruder");
    for (std::size_t k = 0; k < grains; ++k)
      if (keep[k]) s.sort_cell.push_back(k);
  }
  // (whole, or the rows of the part)
  const std::vector<std::uint8_t>* particles = holds ? &keep : nullptr;
  const std::vector<std::uint8_t>* contacts = holds ? &keep_history : nullptr;
  read_exact(f, "id", s.id, n, 1, path, particles);
  read_exact(f, "kind", s.kind, n, 1, path, particles);
  read_exact(f, "radius", s.radius, n, 1, path, particles);
  read_exact(f, "mass", s.mass, n, 1, path, particles);
  read_exact(f, "position", s.position, n, dim, path, particles);
  read_exact(f, "velocity", s.velocity, n, dim, path, particles);
  read_exact(f, "omega", s.omega, n, spin, path, particles);
  read_exact(f, "force", s.force, n, dim, path, particles);
  read_exact(f, "torque", s.torque, n, spin, path, particles);
  const hdf5::Shape reference = read_rows(f, "reference_position", s.reference_position, particles, path);
  if (reference.rows != 0 && (reference.rows != n || reference.columns != dim))
    throw InputError(path + ": dataset 'reference_position' does not match the particle count");
  if (hdf5::has_link(f, "list_position")) {  // absent from the oldest checkpoints
    const hdf5::Shape listed = read_rows(f, "list_position", s.list_position, particles, path);
    if (listed.rows > n || (listed.rows != 0 && listed.columns != dim))
      throw InputError(path + ": dataset 'list_position' does not match the particle count");
  }
  if (holds) {
    std::unordered_set<std::int64_t> grains, bodies;
    for (std::size_t k = 0; k < s.id.size(); ++k) (s.kind[k] == 0 ? grains : bodies).insert(s.id[k]);
    keep_history.assign(h, 0);
    const auto mark = [&](const char* name, bool first_end) {
      hdf5::visit_dataset(f, name, std::function<void(std::size_t, std::size_t, const std::int64_t*)>(
                                       [&](std::size_t first, std::size_t rows, const std::int64_t* ids) {
                                         for (std::size_t k = 0; k < rows && first + k < h; ++k)
                                           keep_history[first + k] |= grains.count(ids[k]) || (first_end && bodies.count(ids[k]));
                                       }),
                          path);
    };
    mark("history_id_i", true);
    mark("history_id_j", false);
  }
  read_exact(f, "history_id_i", s.history_id_i, h, 1, path, contacts);
  read_exact(f, "history_id_j", s.history_id_j, h, 1, path, contacts);
  read_exact(f, "history_shear", s.history_shear, h, dim, path, contacts);
  hdf5::read_dataset(f, "ledger", s.ledger, path);
  if (version < 2) return s;

  read_optional_rows(f, "image", s.image, n, dim, path, particles);
  read_optional_rows(f, "dissipated", s.dissipated, n, 1, path, particles);
  if (!holds) {  // (the pending dashpot work is the energy ledger's, which a part is not read for)
    const hdf5::Shape pending = hdf5::read_dataset(f, "damping_pending", s.damping_pending, path);
    read_exact(f, "damping_id_i", s.damping_id_i, pending.rows, 1, path);
    read_exact(f, "damping_id_j", s.damping_id_j, pending.rows, 1, path);
  }
  s.has_records = hdf5::has_attribute(f, "overlap_fraction");
  if (s.has_records) {
    s.peak_force = hdf5::read_double_attribute(f, "peak_force", path);
    s.peak_time = hdf5::read_double_attribute(f, "peak_time", path);
    s.lowest = hdf5::read_double_attribute(f, "lowest", path);
    s.overlap_fraction = hdf5::read_double_attribute(f, "overlap_fraction", path);
    s.overlap_step = hdf5::read_int_attribute(f, "overlap_step", path);
    s.overlap_id_i = hdf5::read_int_attribute(f, "overlap_id_i", path);
    s.overlap_id_j = hdf5::read_int_attribute(f, "overlap_id_j", path);
  }
  s.run.present = hdf5::has_attribute(f, "run_start_step");
  if (s.run.present) {
    s.run.crater_version = hdf5::read_text_attribute(f, "run_crater_version", path);
    s.run.scene_path = hdf5::read_text_attribute(f, "run_scene_path", path);
    s.run.start_step = hdf5::read_int_attribute(f, "run_start_step", path);
    s.run.start_time = hdf5::read_double_attribute(f, "run_start_time", path);
    s.run.slow_since = hdf5::read_double_attribute(f, "run_slow_since", path);
    s.run.energy_initial = hdf5::read_double_attribute(f, "run_energy_initial", path);
    s.run.surface_height = hdf5::read_double_attribute(f, "run_surface_height", path);
    // (absent in the checkpoints of runs before it was recorded: they ran on one rank)
    s.run.ledger_kept = !hdf5::has_attribute(f, "run_ledger_kept") || hdf5::read_int_attribute(f, "run_ledger_kept", path) != 0;
    hdf5::read_dataset(f, "run_sink_marks", s.run.sink_marks, path);
  }
  return s;
}
}  // namespace

}  // namespace crater
