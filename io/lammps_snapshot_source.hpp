#pragma once
// Frames from LAMMPS text dumps made with the command set of docs/output.md:
//   dump custom: id type x y z vx vy vz radius [omegax omegay omegaz] [mass]
//   dump local:  c_pp[1] c_pp[2] c_pl[1] c_pl[2] c_pl[3] c_pl[4] [c_pl[5] c_pl[6] c_pl[7]]
//     from compute pp all property/local patom1 patom2
//     and  compute pl all pair/local dist fx fy fz [p1 p2 p3]
// Frames are matched by timestep (with a local dump: the timesteps both dumps hold).
#include <memory>
#include <string>
#include <vector>

#include <array>
#include <unordered_map>

#include "io/lammps_dump_file.hpp"
#include "io/snapshot_source.hpp"

namespace crater {

class LammpsSnapshotSource : public SnapshotSource {
 public:
  // local_dump may be empty (no contacts). Throws InputError naming the file and the
  // missing column, or the timesteps that do not match.
  explicit LammpsSnapshotSource(const std::string& custom_dump, const std::string& local_dump = "");

  std::size_t frame_count() const override { return frames_.size(); }
  // Displacements are from the dump's first frame (by atom id, nearest periodic image).
  Snapshot read(std::size_t frame) const override;
  // Contacts only with a dump local; no per-grain dissipated energy.
  std::string missing(const SnapshotFields& needed) const override;

 private:
  struct FramePair { std::size_t custom = 0; std::ptrdiff_t local = -1; };
  void pair_with_local_dump(const std::string& local_dump);
  Snapshot read_frame(std::size_t custom_frame, std::ptrdiff_t local_frame) const;  // local -1: none
  void read_contacts(std::size_t local_frame, Snapshot& s) const;

  LammpsDumpFile custom_;
  std::unique_ptr<LammpsDumpFile> local_;
  std::vector<FramePair> frames_;
  std::unordered_map<std::int64_t, std::array<double, 3>> first_position_;  // by atom id, frame 0
};

}  // namespace crater
