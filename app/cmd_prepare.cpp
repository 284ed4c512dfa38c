// crater prepare SCENE -o DIR: pour and settle the scene's bed, verify it, and save it.
#include <omp.h>

#include <cstdio>
#include <cstdlib>

#include "sim/interrupt.hpp"
#include "app/command.hpp"
#include <filesystem>

#include "app/bed_source.hpp"
#include "app/run_directory.hpp"
#include "sim/bed_hash.hpp"
#include "sim/checkpoint_state.hpp"
#include "sim/bed_preparation.hpp"
#include "sim/lammps_data.hpp"
#include "sim/lammps_input_script.hpp"

namespace crater {

int cmd_prepare(const std::vector<std::string>& args) {
  install_interrupt_handlers();  // Ctrl-C / SIGTERM stop between steps, outputs closed
  std::string scene_path, dir;
  int threads = 0;
  bool quiet = false;
  for (std::size_t k = 0; k < args.size(); ++k) {
    const std::string& s = args[k];
    if (s == "-o") { if (k + 1 >= args.size()) throw InputError("-o needs a directory"); dir = args[++k]; }
    else if (s == "--threads") {
      if (k + 1 >= args.size()) throw InputError("--threads needs a value");
      char* end = nullptr;
      long t = std::strtol(args[++k].c_str(), &end, 10);
      if (!end || *end || t < 1 || t > 256) throw InputError("--threads " + args[k] + ": must be an integer from 1 to 256");
      threads = static_cast<int>(t);
    } else if (s == "--quiet") quiet = true;
    else if (!s.empty() && s[0] == '-') throw InputError("unknown option '" + s + "'; see crater prepare --help");
    else if (scene_path.empty()) scene_path = s;
    else throw InputError("unexpected argument '" + s + "'");
  }
  if (scene_path.empty() || dir.empty()) throw InputError("usage: crater prepare SCENE.toml -o DIR");
  Scene scene = load_scene(scene_path);
  DerivedParameters p = derive_parameters(scene);
  if (threads > 0) omp_set_num_threads(threads);
  const std::size_t cleared = prepare_run_directory(dir);
  write_text_file(dir + "/scene.toml", scene.source_text);
  RunLog log(dir + "/log.txt", quiet);
  log.line(describe(scene, p));
  log_cleared(log, cleared, dir);
  BedReport rep;
  std::unique_ptr<Engine> engine;
  try {
    engine = prepare_bed(scene, p, log, rep);
  } catch (const RunError& e) {  // a guard, or Ctrl-C / SIGTERM: no bed file that could pass for one
    record_stop(log, dir, "prepare", e.what(), "; no bed written");
    throw;
  }
  log.line(describe(rep));
  Snapshot snap;
  SnapshotFields f;
  f.velocities = true;
  f.spins = true;
  engine->snapshot(f, snap);
  ParticleInit bed;
  for (std::size_t k = 0; k < snap.particle_count(); ++k)
    bed.add(snap.id[k], snap.kind[k], snap.radius[k], snap.mass[k], &snap.position[3 * k], &snap.velocity[3 * k], &snap.omega[3 * k]);
  std::array<double, 3> lo = snap.box_lo, hi = snap.box_hi;
  if (scene.dimension == 2) { lo[2] = -0.5 * p.d_max; hi[2] = 0.5 * p.d_max; }
  lo[scene.dimension - 1] = -p.d_max;  // LAMMPS needs the atoms inside its box; the wall stays at 0
  write_lammps_data(dir + "/bed.data", bed, lo, hi);
  log.printf("wrote %s/bed.data (LAMMPS atom_style sphere, one atom type per diameter; density column mass / (4/3 pi r^3), "
             "LAMMPS's convention in 2D too; the bottom wall is at 0)", dir.c_str());
  const long lammps_steps = p.steps > 0 ? static_cast<long>(p.steps) : static_cast<long>(rep.check_steps);
  write_text_file(dir + "/bed.in", lammps_bed_input(scene, p, "bed.data", lammps_steps));
  log.printf("wrote %s/bed.in (LAMMPS input continuing the bed: lmp -in bed.in [-var steps N], %ld steps by default)", dir.c_str(),
             lammps_steps);
  if (const std::string diff = lammps_differences(scene); !diff.empty()) log.line("bed.in: not as in crater: " + diff);
  CheckpointState st = engine->checkpoint();
  st.scene_text = scene.source_text;
  st.bed_hash = bed_hash(scene, p);
  st.derived_text = describe(scene, p);
  write_checkpoint(dir + "/bed.h5", st);
  log.printf("wrote %s/bed.h5 (checkpoint with contact history, bed hash %s)", dir.c_str(), st.bed_hash.c_str());
  if (rep.max_check_move_over_dp <= 1e-6) {
    std::filesystem::create_directories(bed_cache_dir());
    const std::string cached = bed_cache_dir() + "/" + st.bed_hash + ".h5";
    write_checkpoint(cached, st);
    log.printf("cached as %s (crater run of a scene with this bed reuses it)", cached.c_str());
  }
  return rep.max_check_move_over_dp <= 1e-6 ? kExitOk : kExitRunFailed;
}

}  // namespace crater
