#include "app/decomposed_start.hpp"

#include "app/bed_source.hpp"
#include "sim/bed_hash.hpp"
#include "sim/decomposed_engine.hpp"
#include "sim/run_setup.hpp"

namespace crater {

namespace {
EngineConfig without_ledger(const Scene& s, const DerivedParameters& p) {
  EngineConfig c = engine_config(s, p);
  c.ledger = false;
  return c;
}
}  // namespace

std::unique_ptr<Engine> decomposed_bed(const Scene& s, const DerivedParameters& p, RunLog& log, MPI_Comm comm) {
  if (s.bed.source != BedSource::lammps_data) {
    // this rank's part of the checkpoint alone, read one chunk at a time
    const std::string path = bed_checkpoint_path(s, p);
    const EngineConfig c = without_ledger(s, p);
    const BrickShare share = share_of_rank(c, s.dimension, checkpoint_max_grain_radius(path), comm);
    CheckpointState state = read_checkpoint_part(path, bed_hash(s, p), [&](double x, double y) { return share.holds(x, y); });
    log.printf("bed: %s (checkpoint, hash %s; this rank's share: %zu particles)", path.c_str(), bed_hash(s, p).c_str(),
               state.id.size());
    return decompose(restored_scene_engine(s, c, state), c, comm);
  }
  LammpsBed bed = bed_from_lammps_data(s, p);
  for (const std::string& note : bed.notes) log.line(note);
  const EngineConfig c = without_ledger(s, p);
  share_of_rank(c, s.dimension, max_grain_radius(bed.grains), comm).keep(bed.grains);
  // set up once decomposed: a grain's first forces need its ghosts
  auto e = decompose(make_scene_engine(s, c, bed.grains), c, comm);
  e->setup();
  return e;
}

std::unique_ptr<Engine> decomposed_restore(const Scene& s, const DerivedParameters& p, CheckpointState& state, MPI_Comm comm) {
  const EngineConfig c = without_ledger(s, p);
  share_of_rank(c, s.dimension, max_grain_radius(state), comm).keep(state);
  return decompose(restored_scene_engine(s, c, state), c, comm);
}

}  // namespace crater
