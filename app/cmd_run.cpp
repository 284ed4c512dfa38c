// crater run SCENE -o DIR: a whole run of a scene into its run directory.
#include <omp.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "sim/interrupt.hpp"
#include "app/command.hpp"
#include "app/bed_source.hpp"
#include "app/impact.hpp"
#include "app/mpi_ranks.hpp"
#include "app/binary_identity.hpp"
#include "app/run_directory.hpp"
#include "app/run_resume.hpp"
#include "app/run_sinks.hpp"
#include "app/frame_peers.hpp"
#include "app/run_footprint.hpp"
#include "sim/bed_hash.hpp"
#include "sim/checkpoint_state.hpp"
#include "app/decomposed_start.hpp"
#include "sim/decomposed_engine.hpp"
#include "sim/derived_parameters.hpp"
#include "sim/impact_run.hpp"
#include "sim/run_setup.hpp"

namespace crater {

namespace {
struct RunArgs {
  std::string scene, dir, resume;
  int threads = 0;
  bool quiet = false;
};

RunArgs parse_run_args(const std::vector<std::string>& a) {
  RunArgs r;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const std::string& s = a[k];
    auto value = [&](const char* opt) {
      if (k + 1 >= a.size()) throw InputError(std::string(opt) + " needs a value");
      return a[++k];
    };
    if (s == "-o" || s == "--output") r.dir = value("-o");
    else if (s == "--resume") r.resume = value("--resume");
    else if (s == "--threads") {
      std::string v = value("--threads");
      char* end = nullptr;
      long t = std::strtol(v.c_str(), &end, 10);
      if (!end || *end || t < 1 || t > 256) throw InputError("--threads " + v + ": must be an integer from 1 to 256");
      r.threads = static_cast<int>(t);
    } else if (s == "--quiet" || s == "-q") r.quiet = true;
    else if (!s.empty() && s[0] == '-') throw InputError("unknown option '" + s + "'; see crater run --help");
    else if (r.scene.empty()) r.scene = s;
    else throw InputError("unexpected argument '" + s + "'; one scene file per run");
  }
  if (!r.resume.empty()) {
    if (!r.dir.empty()) throw InputError("--resume " + r.resume + " continues the run in its own directory: give no -o");
    return r;
  }
  if (r.scene.empty()) throw InputError("missing SCENE: crater run SCENE.toml -o DIR");
  if (r.dir.empty()) throw InputError("missing -o DIR: the run directory to write into");
  return r;
}

// The run in DIR (--resume DIR [SCENE]): its scene as it began and the checkpoint to go on
// from (app/run_resume.hpp); SCENE, when given, must be DIR's.
struct RunToResume {
  Scene scene;
  CheckpointState checkpoint;
};
// Over the ranks of `comm` (not MPI_COMM_NULL) each rank reads only its share of the
// checkpoint (read_run_checkpoint_part), its bricks those of DIR's scene.
RunToResume run_to_resume(const RunArgs& a, MPI_Comm comm = MPI_COMM_NULL) {
  const std::string& dir = a.resume;
  require_run_directory(dir);
  const std::string text = read_scene_text(dir + "/scene.toml");
  if (!a.scene.empty()) {  // (compared as DIR keeps it: the [bed] file made absolute)
    const std::string given = resolved_scene_text(load_scene(a.scene));
    if (given != text)
      throw InputError(a.scene + ": not the scene of the run in " + dir + " (it differs from " + dir + "/scene.toml at " +
                       first_difference(given, text) + "); crater run --resume " + dir + " resumes that run");
  }
  RunToResume r;
  if (comm == MPI_COMM_NULL) {
    r.checkpoint = read_run_checkpoint(dir);
  } else {
    const Scene begun = parse_scene(text, dir + "/scene.toml");
    EngineConfig c = engine_config(begun, derive_parameters(begun));
    const std::string path = dir + "/checkpoint.h5";
    // (a missing checkpoint is refused, with the reason, by the read below)
    const BrickShare share = share_of_rank(c, begun.dimension, std::filesystem::exists(path) ? checkpoint_max_grain_radius(path) : 0.0, comm);
    r.checkpoint = read_run_checkpoint_part(dir, [&](double x, double y) { return share.holds(x, y); });
  }
  r.scene = scene_as_begun(text, r.checkpoint.scene_text, r.checkpoint.run.scene_path,
                           dir + "/checkpoint.h5: written for another scene than " + dir + "/scene.toml");
  return r;
}

// A run needs something that ends it: refused before the bed is made.
void refuse_endless_run(const Scene& scene, const DerivedParameters& p) {
  if (!p.has_intruder && p.steps == 0)
    throw InputError(scene.where("time", "steps") +
                     ": a scene without an [intruder] needs [time] steps or duration (crater prepare makes its bed)");
}

// The log's line for a resumed run.
void log_resumed(RunLog& log, const std::string& dir, const CheckpointState& checkpoint) {
  log.printf("resumed from %s/checkpoint.h5 at step %lld (t = %.6g s) by %s, %d threads", dir.c_str(),
             static_cast<long long>(checkpoint.step), checkpoint.time, crater_binary_identity().c_str(), omp_get_max_threads());
}

// crater run --resume DIR [SCENE]: the run in DIR from its checkpoint.
int resume_run(const RunArgs& a) {
  const std::string dir = a.resume;
  RunToResume r = run_to_resume(a);
  const Scene& scene = r.scene;
  CheckpointState& checkpoint = r.checkpoint;
  const DerivedParameters p = derive_parameters(scene);
  if (a.threads > 0) omp_set_num_threads(a.threads);
  std::vector<std::unique_ptr<SnapshotSink>> sinks = scene_sinks(scene);
  // (a run begun over several ranks goes on without the ledger)
  auto engine = restored_scene_engine(scene, p, checkpoint, scene_needs_ledger(scene) && checkpoint.run.ledger_kept);
  std::error_code ec;
  std::filesystem::remove(dir + "/FAILED", ec);  // running again
  RunLog log(dir + "/log.txt", a.quiet, true);
  log_resumed(log, dir, checkpoint);
  try {
    run_impact(scene, p, *engine, dir, std::move(sinks), log, &checkpoint.run);
    log_memory(log, engine->particle_count(), MPI_COMM_NULL);
  } catch (const RunError& e) {
    std::fprintf(stderr, "crater run: %s\n", e.what());
    return kExitRunFailed;
  }
  return kExitOk;
}

// crater run under mpirun: one run shared among the ranks (sim/decomposed_engine.hpp). Every
// rank runs the same loop; rank 0 alone writes the run directory. --resume restarts a run
// from its checkpoint, whichever rank count wrote it.
int decomposed_run(const RunArgs& a) {
  const bool root = ranks::root();
  const bool resuming = !a.resume.empty();
  const std::string dir = resuming ? a.resume : a.dir;
  RunToResume r;
  if (resuming) r = run_to_resume(a, MPI_COMM_WORLD);
  else r.scene = load_scene(a.scene);
  Scene& scene = r.scene;
  CheckpointState& checkpoint = r.checkpoint;
  const DerivedParameters p = derive_parameters(scene);
  refuse_endless_run(scene, p);
  if (resuming && checkpoint.run.ledger_kept && scene_needs_ledger(scene))
    throw InputError(dir + ": the run keeps the energy ledger (energy.csv, the frames' dissipated energy), which a run over "
                     "several MPI ranks does not; resume it on one rank");
  const bool energy = fit_outputs_to_ranks(scene);
  if (a.threads > 0) omp_set_num_threads(a.threads);
  // run.h5, vtu/ and videos written by rank 0 from the frames gathered at the same steps on
  // every rank (built and checked on every rank, so a bad option stops them all alike)
  std::vector<std::unique_ptr<SnapshotSink>> sinks = scene_sinks(scene);
  if (!root) sinks = frame_peers(sinks);
  if (root && !resuming) {
    const std::size_t cleared = prepare_run_directory(dir);
    write_text_file(dir + "/scene.toml", resolved_scene_text(scene));
    RunLog log(dir + "/log.txt", a.quiet);
    log.line(describe(scene, p));
    log_cleared(log, cleared, dir);
  }
  if (root && resuming) {
    std::error_code ec;
    std::filesystem::remove(dir + "/FAILED", ec);  // running again
  }
  RunLog log(root ? dir + "/log.txt" : std::string(), !root || a.quiet, true);
  if (resuming) log_resumed(log, dir, checkpoint);
  log_ranks(log, scene, p, ranks::size(), "");
  if (energy) log.line("energy.csv       not written: the energy ledger is not built for a run over several MPI ranks");
  if (scene.output.hdf5_interval > 0 || scene.output.vtu_interval > 0)
    log.line("frames           without the dissipated energy: the energy ledger is not built for a run over several MPI ranks");
  std::unique_ptr<Engine> engine;
  if (resuming) {
    engine = decomposed_restore(scene, p, checkpoint, MPI_COMM_WORLD);
  } else {
    // the bed: rank 0 prepares a pour or pack the cache does not hold, then every rank reads
    // its share of it
    int status = kExitOk;
    if (root && bed_needs_preparing(scene, p)) {
      try {
        obtain_bed(scene, p, log, false);
      } catch (const RunError& e) {
        record_stop(log, dir, "run", e.what());
        std::fprintf(stderr, "crater run: %s\n", e.what());
        status = kExitRunFailed;
      }
    }
    status = ranks::broadcast(status);
    if (status != kExitOk) return status;
    engine = decomposed_bed(scene, p, log, MPI_COMM_WORLD);
  }
  try {
    run_impact(scene, p, *engine, root ? dir : std::string(), std::move(sinks), log, resuming ? &checkpoint.run : nullptr,
               ranks::size());
    log_memory(log, engine->particle_count(), MPI_COMM_WORLD);
    log_decomposition(log, *engine);
  } catch (const std::exception& e) {  // (a guard's RunError, or an output failing on rank 0)
    // a guard on one rank: its message, its stop in the run directory, every rank stopped
    if (!root) write_text_file(dir + "/FAILED", std::string(e.what()) + " (rank " + std::to_string(ranks::rank()) + ")\n");
    std::fprintf(stderr, "crater run: %s%s\n", e.what(), root ? "" : (" (rank " + std::to_string(ranks::rank()) + ")").c_str());
    ranks::abort_all(kExitRunFailed);
  }
  return kExitOk;
}
}  // namespace

int cmd_run(const std::vector<std::string>& args) {
  install_interrupt_handlers();  // Ctrl-C / SIGTERM stop between steps, outputs closed
  RunArgs a = parse_run_args(args);
  if (ranks::size() > 1) return decomposed_run(a);
  if (!a.resume.empty()) return resume_run(a);
  Scene scene = load_scene(a.scene);
  DerivedParameters p = derive_parameters(scene);
  refuse_endless_run(scene, p);
  if (a.threads > 0) omp_set_num_threads(a.threads);
  // sinks are built (and their options checked) before anything is written
  std::vector<std::unique_ptr<SnapshotSink>> sinks = scene_sinks(scene);

  const std::size_t cleared = prepare_run_directory(a.dir);
  write_text_file(a.dir + "/scene.toml", resolved_scene_text(scene));
  RunLog log(a.dir + "/log.txt", a.quiet);
  log.line(describe(scene, p));
  log_cleared(log, cleared, a.dir);
  log.printf("threads          %d", omp_get_max_threads());

  std::unique_ptr<Engine> engine;
  try {
    engine = obtain_bed(scene, p, log);
  } catch (const RunError& e) {
    record_stop(log, a.dir, "run", e.what());
    std::fprintf(stderr, "crater run: %s\n", e.what());
    return kExitRunFailed;
  }
  try {
    run_impact(scene, p, *engine, a.dir, std::move(sinks), log);
    log_memory(log, engine->particle_count(), MPI_COMM_NULL);
  } catch (const RunError& e) {
    std::fprintf(stderr, "crater run: %s\n", e.what());
    return kExitRunFailed;
  }
  return kExitOk;
}

}  // namespace crater
