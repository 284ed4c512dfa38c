// open_snapshots(): picks the reader from what the path is (run directory, HDF5 file,
// LAMMPS text dump), looking at the file's first bytes rather than trusting its name.
#include <filesystem>
#include <fstream>

#include "io/hdf5_archive_source.hpp"
#include "io/lammps_snapshot_source.hpp"
#include "io/snapshot_source.hpp"
#include "sim/scene.hpp"

namespace crater {

namespace {

std::string first_bytes(const std::string& path, std::size_t count) {
  std::ifstream in(path, std::ios::binary);
  std::string bytes(count, '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(count));
  bytes.resize(static_cast<std::size_t>(in.gcount()));
  return bytes;
}

}  // namespace

std::unique_ptr<SnapshotSource> open_snapshots(const std::string& path, const std::string& local_dump) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    const fs::path archive = fs::path(path) / "run.h5";
    if (!fs::exists(archive)) throw InputError(path + ": a run directory without run.h5 (the scene had no [output] hdf5_interval)");
    return std::make_unique<Hdf5ArchiveSource>(archive.string());
  }
  if (!fs::exists(path, ec)) throw InputError(path + ": no such file or directory");
  const std::string head = first_bytes(path, 16);
  if (head.rfind("\x89HDF\r\n\x1a\n", 0) == 0 || fs::path(path).extension() == ".h5")
    return std::make_unique<Hdf5ArchiveSource>(path);
  if (head.rfind("ITEM: ", 0) == 0) return std::make_unique<LammpsSnapshotSource>(path, local_dump);
  throw InputError(path + ": neither an HDF5 run archive nor a LAMMPS text dump (it does not start with 'ITEM: ')");
}

}  // namespace crater
