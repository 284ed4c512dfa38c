#pragma once
// Reading frames back for `crater render` and `crater analyze`: a run directory, a
// run.h5 archive, or LAMMPS text dumps. Implemented in io/.
#include <cstddef>
#include <memory>
#include <string>

#include "sim/derived_parameters.hpp"
#include "sim/snapshot.hpp"

namespace crater {

class SnapshotSource {
 public:
  virtual ~SnapshotSource() = default;
  virtual std::size_t frame_count() const = 0;
  virtual Snapshot read(std::size_t frame) const = 0;
  // Run attributes as text (scene TOML, derived parameters), empty if unknown
  // (LAMMPS dumps).
  virtual std::string scene_text() const { return {}; }
  // The derived parameters the run itself used (a crater run archive stores them), if known:
  // the truth about the run, where scene_text() is the text it was given.
  virtual bool has_derived() const { return false; }
  virtual DerivedParameters derived() const { return {}; }
  // What of `needed` the frames do not hold, and how to get it; empty when they hold it
  // all (a crater run archive holds every field a view draws).
  virtual std::string missing(const SnapshotFields& /*needed*/) const { return {}; }
};

// path: a run directory (reads DIR/run.h5), a .h5 file, or a LAMMPS `dump custom` file
// (id type x y z vx vy vz radius; optional omegax omegay omegaz), optionally with a
// matching `dump local` of contacts given as `local_dump`. Throws InputError naming the
// file and what is wrong.
std::unique_ptr<SnapshotSource> open_snapshots(const std::string& path, const std::string& local_dump = "");

}  // namespace crater
