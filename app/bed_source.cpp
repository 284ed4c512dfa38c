#include "app/bed_source.hpp"

#include <cstdlib>
#include <filesystem>

#include "sim/bed_hash.hpp"
#include "sim/bed_preparation.hpp"
#include "sim/checkpoint_state.hpp"
#include "sim/run_setup.hpp"

namespace crater {

std::string bed_cache_dir() {
  if (const char* c = std::getenv("CRATER_BED_CACHE"); c && *c) return c;
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return std::string(x) + "/crater/beds";
  if (const char* h = std::getenv("HOME"); h && *h) return std::string(h) + "/.cache/crater/beds";
  return "/tmp/crater-beds";
}

std::string bed_checkpoint_path(const Scene& s, const DerivedParameters& p) {
  if (s.bed.source == BedSource::pour || s.bed.source == BedSource::pack) return bed_cache_dir() + "/" + bed_hash(s, p) + ".h5";
  return s.bed.file;
}

bool bed_needs_preparing(const Scene& s, const DerivedParameters& p) {
  return (s.bed.source == BedSource::pour || s.bed.source == BedSource::pack) && !std::filesystem::exists(bed_checkpoint_path(s, p));
}

std::unique_ptr<Engine> obtain_bed(const Scene& s, const DerivedParameters& p, RunLog& log, bool ledger) {
  ledger = ledger && scene_needs_ledger(s);
  const std::string hash = bed_hash(s, p);
  if (s.bed.source == BedSource::lammps_data) {
    const LammpsBed bed = bed_from_lammps_data(s, p);
    for (const std::string& note : bed.notes) log.line(note);
    auto e = make_scene_engine(s, p, bed.grains, ledger);
    e->setup();
    return e;
  }
  const std::string path = bed_checkpoint_path(s, p);
  if (bed_needs_preparing(s, p)) {
    log.printf("bed: not in the cache (%s); preparing it", path.c_str());
    BedReport rep;
    auto e = prepare_bed(s, p, log, rep);
    log.line(describe(rep));
    if (rep.max_check_move_over_dp > 1e-6)
      throw RunError("the prepared bed did not pass the undisturbed check (largest move " + std::to_string(rep.max_check_move_over_dp) +
                     " D_p > 1e-6); raise [bed] settle_time");
    const CheckpointState st = scene_checkpoint(*e, s, p);
    std::filesystem::create_directories(bed_cache_dir());
    write_checkpoint(path, st);
    log.printf("bed: cached as %s", path.c_str());
    return ledger == scene_needs_ledger(s) ? std::move(e) : restored_scene_engine(s, p, st, ledger);
  }
  CheckpointState st = read_checkpoint(path, hash);
  auto e = restored_scene_engine(s, p, st, ledger);
  log.printf("bed: %s (checkpoint, hash %s, %zu particles)", path.c_str(), hash.c_str(), st.id.size());
  return e;
}

}  // namespace crater
