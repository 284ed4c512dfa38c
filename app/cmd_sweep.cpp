// crater sweep SCENE --v0-over-va LIST -o DIR: impacts at several speeds from one bed.
#include <omp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>
#include <vector>

#include "sim/fork_guard.hpp"
#include "sim/interrupt.hpp"
#include "app/bed_source.hpp"
#include "app/binary_identity.hpp"
#include "app/command.hpp"
#include "app/impact.hpp"
#include "app/mpi_ranks.hpp"
#include "app/run_directory.hpp"
#include "app/run_resume.hpp"
#include "app/run_sinks.hpp"
#include "app/frame_peers.hpp"
#include "app/run_footprint.hpp"
#include "app/decomposed_start.hpp"
#include "sim/bed_hash.hpp"
#include "sim/run_setup.hpp"
#include "sim/brick_share.hpp"
#include "sim/decomposed_engine.hpp"
#include "sim/impact_run.hpp"

namespace crater {

namespace {

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::vector<double> parse_list(const std::string& opt, const std::string& text) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    char* end = nullptr;
    double v = std::strtod(item.c_str(), &end);
    if (item.empty() || !end || *end || !(v > 0))
      throw InputError(opt + " " + text + ": '" + item + "' is not a positive number (give a comma-separated list, e.g. 0.008,0.015,0.03)");
    out.push_back(v);
  }
  if (out.empty()) throw InputError(opt + " needs at least one value");
  std::sort(out.begin(), out.end());
  return out;
}

// DIR/sweep_plan.txt: what `crater sweep --resume DIR` needs besides DIR/scene.toml (the
// scene file's path, which names the scene, the speeds, and the text the scene file held,
// which DIR/scene.toml holds with its [bed] file made absolute; the runs' run.h5 carry it).
struct SweepPlan {
  std::string scene_path, list_opt, list, scene_text;
  int ranks_per_impact = 1;  // (absent from the plans of sweeps before it was recorded: 1)
};
constexpr const char* kSceneTextFollows = "scene_text follows:";

void write_sweep_plan(const std::string& dir, const SweepPlan& plan) {
  write_text_file(dir + "/sweep_plan.txt", "# crater sweep: what crater sweep --resume DIR reads\nscene_path = " + plan.scene_path +
                                               "\noption = " + plan.list_opt + "\nspeeds = " + plan.list +
                                               "\nranks_per_impact = " + std::to_string(plan.ranks_per_impact) + "\n" +
                                               kSceneTextFollows + "\n" + plan.scene_text);
}

SweepPlan read_sweep_plan(const std::string& dir) {
  const std::string path = dir + "/sweep_plan.txt";
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(dir + ": not a sweep directory that can be resumed (no sweep_plan.txt of a crater sweep)");
  SweepPlan plan;
  bool text = false;
  for (std::string line; !text && std::getline(in, line);) {
    const auto eq = line.find(" = ");
    if (line == kSceneTextFollows) text = true;
    if (line.empty() || line[0] == '#' || eq == std::string::npos) continue;
    const std::string key = line.substr(0, eq), value = line.substr(eq + 3);
    if (key == "scene_path") plan.scene_path = value;
    else if (key == "option") plan.list_opt = value;
    else if (key == "speeds") plan.list = value;
    else if (key == "ranks_per_impact") plan.ranks_per_impact = std::atoi(value.c_str());
  }
  if (text) {
    std::stringstream rest;
    rest << in.rdbuf();
    plan.scene_text = rest.str();
  }
  if (plan.scene_path.empty() || (plan.list_opt != "--v0-over-va" && plan.list_opt != "--v0") || plan.list.empty() || !text)
    throw InputError(path + ": needs scene_path, option (--v0-over-va or --v0) and speeds lines, then the scene's text");
  return plan;
}

// A run of a sweep being resumed: finished (its summary.csv row), to resume (its
// checkpoint), or to run afresh.
struct SweepRunState {
  std::string summary_row;
  std::unique_ptr<CheckpointState> checkpoint;
  bool finished() const { return !summary_row.empty(); }
};


// A run's outcome as the sweep records it: 'O' its sweep.csv row '\n' its log line, or 'E'
// the line saying why it failed.
std::string outcome_of(const std::string& name, const DerivedParameters& p, const RunSummary& result, const std::string& error) {
  if (!error.empty()) return "E" + name + ": FAILED: " + error;
  char line[512];
  std::snprintf(line, sizeof line, "%s: F_max = %.6g N, penetration %.4g m, %s, %.1f s", name.c_str(), result.f_max,
                result.penetration_depth, result.rested ? "at rest" : "limit", result.wall_seconds);
  return "O" + summary_csv_row(p, result) + "\n" + line;
}

// Runs run(log) for a run of the sweep in its directory `sub`, which only `writes` touches:
// made afresh with its scene.toml, or, resuming from `checkpoint`, its FAILED removed; the
// log (sub/log.txt where it writes) begun with the scene's description or the resume.
template <class Run>
RunSummary in_run_directory(const std::string& sub, const Scene& scene, const DerivedParameters& p,
                            const CheckpointState* checkpoint, bool writes, const Run& run) {
  if (writes) {
    std::error_code ec;
    if (checkpoint) std::filesystem::remove(sub + "/FAILED", ec);
    else {
      prepare_run_directory(sub);
      write_text_file(sub + "/scene.toml", scene.source_text);
    }
  }
  RunLog log(writes ? sub + "/log.txt" : std::string(), true, checkpoint != nullptr);
  if (checkpoint)
    log.printf("resumed from %s/checkpoint.h5 at step %lld (t = %.6g s) by %s", sub.c_str(), static_cast<long long>(checkpoint->step),
               checkpoint->time, crater_binary_identity().c_str());
  else
    log.line(describe(scene, p));
  return run(log);
}

// Which grains of a bed this rank's group shares with it (--ranks-per-impact `per`: the
// groups of consecutive ranks of run_in_rank_groups): a brick of the box among `per`, as
// share_of_rank gives it on the group's communicator.
std::function<bool(double, double)> group_share(const Scene& scene, const DerivedParameters& p, const std::string& bed, int per) {
  // (the same file on every rank: the same largest grain)
  const BrickShare share = share_of(engine_config(scene, p), scene.dimension, checkpoint_max_grain_radius(bed), ranks::rank() % per, per);
  return [share](double x, double y) { return share.holds(x, y); };
}

// A sweep whose impacts are each shared among a group of ranks (--ranks-per-impact R): the
// world's ranks form K/R groups of R consecutive ranks, group g runs the speeds g, g + K/R,
// ... one after the other, each as `mpirun -np R crater run` runs one impact (the domain
// decomposition, no energy ledger); the group's first rank writes the run's directory.
struct RankGroupSweep {
  const std::vector<Scene>& scenes;
  const std::vector<DerivedParameters>& params;
  std::vector<SweepRunState>& state;
  const CheckpointState& bed;
  const std::string& dir;
  const std::vector<double>& speeds;
  bool ratio;
  int per;
};

void run_in_rank_groups(const RankGroupSweep& w, std::vector<std::string>& rows, std::vector<std::string>& errors, RunLog& log) {
  const int rank = ranks::rank(), groups = ranks::size() / w.per, group = rank / w.per;
  const bool leader = rank % w.per == 0;
  MPI_Comm comm;
  MPI_Comm_split(MPI_COMM_WORLD, group, rank, &comm);
  log.printf("sweep: %zu speeds over %d groups of %d MPI ranks, each impact shared among the ranks of one group, %d thread(s) "
             "per rank; speed k to group k mod %d",
             w.speeds.size(), groups, w.per, omp_get_max_threads(), groups);
  const auto ranks_of = [&](int g) {
    return "ranks " + std::to_string(g * w.per) + "-" + std::to_string(g * w.per + w.per - 1);
  };
  std::size_t done = 0;
  for (const auto& st : w.state) done += st.finished();
  const auto record = [&](std::size_t k, int g, const std::string& outcome) {
    const std::size_t eol = outcome.find('\n');
    const std::string line = eol == std::string::npos ? outcome.substr(1) : outcome.substr(eol + 1);
    if (outcome[0] == 'O') rows[k] = outcome.substr(1, eol - 1);
    else errors[k] = line;
    log.printf("[%zu/%zu] %s (%s)", ++done, w.speeds.size(), line.c_str(), ranks_of(g).c_str());
  };
  // this group's outcomes ("k\n" outcome '\x1e' each) for rank 0, which logs its own group's as they end
  std::string mine;
  for (std::size_t k = static_cast<std::size_t>(group); k < w.speeds.size(); k += static_cast<std::size_t>(groups)) {
    if (w.state[k].finished()) continue;
    const std::string name = sweep_run_name(w.speeds[k], w.ratio), sub = w.dir + "/" + name;
    // a signal reaches the ranks at different moments: the group starts the run only if none saw one
    int stop = interrupt_signal() != 0, any = 0;
    MPI_Allreduce(&stop, &any, 1, MPI_INT, MPI_MAX, comm);
    std::string outcome;
    if (any) {
      outcome = "E" + name + ": not run: the sweep was interrupted";
    } else {
      const Scene& scene = w.scenes[k];
      const DerivedParameters& p = w.params[k];
      const CheckpointState* checkpoint = w.state[k].checkpoint.get();
      RunSummary result;
      try {
        result = in_run_directory(sub, scene, p, checkpoint, leader, [&](RunLog& run_log) {
          log_ranks(run_log, scene, p, w.per, " (" + ranks_of(group) + " of the sweep)");
          std::vector<std::unique_ptr<SnapshotSink>> sinks = scene_sinks(scene);
          if (!leader) sinks = frame_peers(sinks);
          CheckpointState bed_share;  // (each run from the group's share of the bed)
          if (!checkpoint) bed_share = w.bed;
          auto e = decomposed_restore(scene, p, checkpoint ? *w.state[k].checkpoint : bed_share, comm);
          const RunSummary r = run_impact(scene, p, *e, leader ? sub : std::string(), std::move(sinks), run_log,
                                          checkpoint ? &checkpoint->run : nullptr, w.per);
          log_memory(run_log, e->particle_count(), comm);
          log_decomposition(run_log, *e);
          return r;
        });
        w.state[k].checkpoint.reset();
      } catch (const std::exception& ex) {
        // the group's other ranks wait in the step for this one: every rank stops (the run's
        // directory has its FAILED, written by run_impact on the leader)
        if (!leader) write_text_file(sub + "/FAILED", std::string(ex.what()) + " (rank " + std::to_string(rank) + ")\n");
        std::fprintf(stderr, "crater sweep: %s: %s (rank %d); every rank stopped\n", name.c_str(), ex.what(), rank);
        ranks::abort_all(kExitRunFailed);
      }
      outcome = outcome_of(name, p, result, "");
    }
    if (!leader) continue;
    if (rank == 0) record(k, group, outcome);
    else mine += std::to_string(k) + "\n" + outcome + "\x1e";
  }
  MPI_Comm_free(&comm);
  const std::vector<std::string> all = ranks::gather(mine);  // (collective: after every group's last run)
  for (std::size_t r = 1; r < all.size(); ++r) {
    std::stringstream in(all[r]);
    for (std::string item; std::getline(in, item, '\x1e');) {
      const std::size_t eol = item.find('\n');
      record(static_cast<std::size_t>(std::stoul(item.substr(0, eol))), static_cast<int>(r) / w.per, item.substr(eol + 1));
    }
  }
}
}  // namespace

int cmd_sweep(const std::vector<std::string>& args) {
  install_interrupt_handlers();  // Ctrl-C / SIGTERM stop between steps, outputs closed
  std::string scene_path, dir, list_opt, list, resume;
  std::vector<double> speeds;
  int jobs = 0, per = 0;  // per: --ranks-per-impact (0: not given)
  for (std::size_t k = 0; k < args.size(); ++k) {
    const std::string& s = args[k];
    auto value = [&]() {
      if (k + 1 >= args.size()) throw InputError(s + " needs a value");
      return args[++k];
    };
    if (s == "-o") dir = value();
    else if (s == "--resume") resume = value();
    else if (s == "--v0-over-va" || s == "--v0") { list_opt = s; list = value(); speeds = parse_list(s, list); }
    else if (s == "--jobs") {
      std::string v = value();
      char* end = nullptr;
      long j = std::strtol(v.c_str(), &end, 10);
      if (!end || *end || j < 1 || j > 64) throw InputError("--jobs " + v + ": must be an integer from 1 to 64");
      jobs = static_cast<int>(j);
    } else if (s == "--ranks-per-impact") {
      std::string v = value();
      char* end = nullptr;
      long r = std::strtol(v.c_str(), &end, 10);
      if (!end || *end || r < 1 || r > ranks::size())
        throw InputError("--ranks-per-impact " + v + ": must be an integer from 1 to the number of MPI ranks (" +
                         std::to_string(ranks::size()) + ")");
      per = static_cast<int>(r);
    } else if (!s.empty() && s[0] == '-') throw InputError("unknown option '" + s + "'; see crater sweep --help");
    else if (scene_path.empty()) scene_path = s;
    else throw InputError("unexpected argument '" + s + "'");
  }
  Scene base;
  if (!resume.empty()) {
    if (!scene_path.empty() || !dir.empty() || !speeds.empty())
      throw InputError("--resume " + resume + " takes the sweep's scene, speeds and directory from " + resume +
                       " (give only --jobs or --ranks-per-impact)");
    dir = resume;
    const SweepPlan plan = read_sweep_plan(dir);
    // the runs of a sweep over rank groups keep no energy ledger, the others do: not mixed
    if (per == 0) per = plan.ranks_per_impact;
    if ((per > 1) != (plan.ranks_per_impact > 1))
      throw InputError(plan.ranks_per_impact > 1
                           ? dir + ": the sweep began with --ranks-per-impact " + std::to_string(plan.ranks_per_impact) +
                                 " (runs without the energy ledger); resume it with --ranks-per-impact 2 or more"
                           : dir + ": the sweep began with one rank per impact (runs with the energy ledger); resume it "
                                   "without --ranks-per-impact");
    scene_path = plan.scene_path;
    list_opt = plan.list_opt;
    list = plan.list;
    speeds = parse_list(list_opt, list);
    base = scene_as_begun(read_scene_text(dir + "/scene.toml"), plan.scene_text, scene_path,
                          dir + "/scene.toml: not the scene the sweep began with");
  } else {
    if (scene_path.empty() || dir.empty() || speeds.empty())
      throw InputError("usage: crater sweep SCENE.toml --v0-over-va 0.008,0.015,0.03 -o DIR");
    base = load_scene(scene_path);
  }
  if (per == 0) per = 1;
  if (ranks::size() % per != 0)
    throw InputError("--ranks-per-impact " + std::to_string(per) + ": mpirun started " + std::to_string(ranks::size()) +
                     " ranks, which " + std::to_string(per) + " does not divide; give a divisor of the rank count");
  if (per > 1 && jobs > 1)
    throw InputError("--jobs " + std::to_string(jobs) + " with --ranks-per-impact " + std::to_string(per) +
                     ": each group of ranks runs one impact at a time");
  if (per > 1) (void)fit_outputs_to_ranks(base);  // (no energy.csv over ranks: the runs' scene texts say so)
  if (!base.intruder.present) throw InputError(scene_path + ": a sweep needs an [intruder] section");
  if (base.intruder.velocity)  // [intruder] velocity, or the data file's intruder atom
    throw InputError((base.intruder.from_data_file ? base.where("bed", "intruder_type") : base.where("intruder", "velocity")) +
                     ": the intruder is launched with its own velocity; a sweep sets the speed (straight down), so "
                     "run these speeds one by one with crater run");
  // In-situ video renders through one off-screen OpenGL context per run, and VTK's OpenGL
  // layer is not safe to drive from two threads of one process (two at once crashed).
  if (!base.videos.empty() && jobs > 1)
    throw InputError("--jobs " + std::to_string(jobs) + ": " + scene_path +
                     " renders [[video]] in situ, which a sweep does one run at a time; use --jobs 1 (the default "
                     "then), or render the runs afterwards with crater render DIR, which renders them in parallel");
  const bool ratio = list_opt == "--v0-over-va";
  // One bed and one time step for every run: Hertz takes t_col at the fastest speed.
  auto scene_at = [&](double v) {
    Scene s = base;
    s.intruder.v0.reset();
    s.intruder.v0_over_va.reset();
    if (ratio) s.intruder.v0_over_va = v;
    else s.intruder.v0 = v;
    return s;
  };
  {
    Scene fastest = scene_at(speeds.back());
    DerivedParameters pf = derive_parameters(fastest);
    if (base.contact.law == ContactLaw::hertz && !base.time.reference_speed) base.time.reference_speed = pf.v0;
  }
  std::vector<Scene> scenes;
  std::vector<DerivedParameters> params;
  for (double v : speeds) {
    scenes.push_back(scene_at(v));
    params.push_back(derive_parameters(scenes.back()));
  }
  for (const auto& s : scenes) (void)scene_sinks(s);  // options checked before any work
  for (std::size_t k = 0; k < speeds.size(); ++k) {
    std::string text = scene_text_with_key(resolved_scene_text(base), "intruder", ratio ? "v0_over_va" : "v0", number_text(speeds[k]),
                                           {"v0", "v0_over_va"}, "crater sweep");
    if (base.time.reference_speed)
      text = scene_text_with_key(text, "time", "reference_speed", number_text(*base.time.reference_speed), {"reference_speed"},
                                 "crater sweep");
    // each run's scene.toml, archive and checkpoints hold the run's own scene (its speed),
    // not the sweep's
    scenes[k].source_text = text;
  }

  // Resuming: each run's state, checked before anything is written.
  std::vector<SweepRunState> state(speeds.size());
  std::size_t finished = 0, continued = 0;
  for (std::size_t k = 0; k < speeds.size() && !resume.empty(); ++k) {
    const std::string sub = dir + "/" + sweep_run_name(speeds[k], ratio);
    std::error_code ec;
    if (!std::filesystem::exists(sub + "/scene.toml", ec)) continue;  // not started
    if (read_scene_text(sub + "/scene.toml") != scenes[k].source_text)
      throw InputError(sub + "/scene.toml: not the scene this sweep gives the run (it differs at " +
                       first_difference(read_scene_text(sub + "/scene.toml"), scenes[k].source_text) + ")");
    if (run_finished(sub)) {
      std::istringstream rows(read_scene_text(sub + "/summary.csv"));
      std::string header;
      std::getline(rows, header);
      std::getline(rows, state[k].summary_row);
      if (header != summary_csv_header() || state[k].summary_row.empty())
        throw InputError(sub + "/summary.csv: not the summary of a finished run");
      ++finished;
    } else if (std::filesystem::exists(sub + "/checkpoint.h5", ec)) {
      state[k].checkpoint = std::make_unique<CheckpointState>(read_run_checkpoint(sub, scenes[k].source_text));
      ++continued;
    }
  }
  if (!resume.empty() && finished == speeds.size())
    throw InputError(dir + ": the sweep finished (every run has its summary); there is nothing to resume");
  const bool fresh_runs = finished + continued < speeds.size();

  // Under MPI (app/mpi_ranks.hpp) rank 0 writes the sweep's own files and log; every rank
  // writes the directories of the runs it runs.
  const bool root = ranks::root();
  const std::size_t cleared = resume.empty() && root ? prepare_run_directory(dir) : 0;
  if (resume.empty() && root) {
    write_text_file(dir + "/scene.toml", resolved_scene_text(base));
    write_sweep_plan(dir, SweepPlan{scene_path, list_opt, list, base.source_text, per});
  }
  RunLog log(root ? dir + "/log.txt" : std::string(), !root, !resume.empty());
  if (resume.empty()) log.line(describe(scenes.front(), params.front()));
  else
    log.printf("sweep resumed: %zu runs finished, %zu continued from their checkpoints, %zu run afresh", finished, continued,
               speeds.size() - finished - continued);
  log_cleared(log, cleared, dir);
  CheckpointState bed;
  if (fresh_runs) {
    // Rank 0 obtains the bed (from the cache, or prepared) and hands it to the other ranks
    // as a checkpoint in DIR, which every rank reads (the bed cache need not be shared).
    const std::string handed = dir + "/bed_for_ranks.h5";
    int status = kExitOk;
    if (root) {
      try {
        bed = scene_checkpoint(*obtain_bed(scenes.front(), params.front(), log), scenes.front(), params.front());
        if (ranks::size() > 1) write_checkpoint(handed, bed);
      } catch (const RunError& e) {
        log.printf("sweep stopped: %s", e.what());
        status = kExitRunFailed;
      }
    }
    if (ranks::broadcast(status) != kExitOk) return kExitRunFailed;
    if (ranks::size() > 1) {
      // (impacts shared among rank groups: each rank reads its part of it, one chunk at a time)
      if (per > 1) bed = read_checkpoint_part(handed, bed_hash(scenes.front(), params.front()),
                                              group_share(scenes.front(), params.front(), handed, per));
      else if (!root) bed = read_checkpoint(handed, bed_hash(scenes.front(), params.front()));
      (void)ranks::gather("");  // every rank has read it
      std::error_code ec;
      if (root) std::filesystem::remove(handed, ec);
    }
  }

  std::vector<std::string> rows(speeds.size()), errors(speeds.size());
  for (std::size_t k = 0; k < speeds.size(); ++k) rows[k] = state[k].summary_row;
  if (per > 1) {
    run_in_rank_groups(RankGroupSweep{scenes, params, state, bed, dir, speeds, ratio, per}, rows, errors, log);
  } else {
    // Small beds: one run per core, one thread each; large beds: one run at a time on all cores.
    const int cores = std::max(1, omp_get_max_threads());
    if (jobs == 0) jobs = base.grains.count < 4000 && base.videos.empty() ? cores : 1;
    jobs = std::min<int>(jobs, static_cast<int>(speeds.size()));
    const int threads_per_run = std::max(1, cores / jobs);
    if (ranks::size() > 1)
      log.printf("sweep: %zu speeds over %d MPI ranks, %d at a time on rank 0, %d thread(s) each; a run goes to the first "
                 "worker free", speeds.size(), ranks::size(), jobs, threads_per_run);
    else
      log.printf("sweep: %zu speeds, %d at a time, %d thread(s) each", speeds.size(), jobs, threads_per_run);

    // Each run's outcome: its sweep.csv row, or why it failed, and its line in the log, made
    // where it ran and recorded on rank 0 (the other ranks send theirs with their next request).
    int done = static_cast<int>(finished);  // (a resumed sweep counts its finished runs)
    std::mutex log_mutex;
    auto record = [&](long k, int rank, const std::string& outcome) {  // outcome: 'O' row '\n' line, or 'E' line
      if (outcome.empty()) return;  // a finished run, skipped
      const std::size_t eol = outcome.find('\n');
      const std::string line = eol == std::string::npos ? outcome.substr(1) : outcome.substr(eol + 1);
      std::lock_guard<std::mutex> lock(log_mutex);
      if (outcome[0] == 'O') rows[k] = outcome.substr(1, eol - 1);
      else errors[k] = line;
      ++done;
      log.printf("[%d/%zu] %s%s", done, speeds.size(), line.c_str(),
                 ranks::size() > 1 ? (" (rank " + std::to_string(rank) + ")").c_str() : "");
    };
    ranks::TaskQueue queue(static_cast<long>(speeds.size()), record);
    auto worker = [&]() {
      omp_set_num_threads(threads_per_run);
      long previous = -1;
      std::string outcome;
      for (;;) {
        if (previous >= 0 && root) record(previous, 0, outcome);
        const long next = queue.next(previous, outcome);
        if (next < 0) return;
        const std::size_t k = static_cast<std::size_t>(next);
        previous = next;
        outcome.clear();
        if (state[k].finished()) continue;
        const std::string name = sweep_run_name(speeds[k], ratio);
        const std::string sub = dir + "/" + name;
        if (interrupt_signal()) {  // not started: no directory that could pass for a run
          outcome = "E" + name + ": not run: the sweep was interrupted";
          continue;
        }
        RunSummary result;
        std::string error;
        try {
          // (the run may hold the allocator's lock whenever it is not between two steps:
          // another run's probe of a file forks only then, sim/fork_guard.hpp)
          const fork_guard::Busy busy;
          const CheckpointState* checkpoint = state[k].checkpoint.get();
          result = in_run_directory(sub, scenes[k], params[k], checkpoint, true, [&](RunLog& run_log) {
            const bool ledger = scene_needs_ledger(scenes[k]) && (!checkpoint || checkpoint->run.ledger_kept);
            auto e = restored_scene_engine(scenes[k], params[k], checkpoint ? *checkpoint : bed, ledger);
            return run_impact(scenes[k], params[k], *e, sub, scene_sinks(scenes[k]), run_log, checkpoint ? &checkpoint->run : nullptr);
          });
          state[k].checkpoint.reset();
        } catch (const std::exception& ex) {
          error = ex.what();
        }
        outcome = outcome_of(name, params[k], result, error);
      }
    };
    std::vector<std::thread> pool;
    for (int j = 0; j < jobs; ++j) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
    queue.finish();
  }

  int failed = 0;
  if (root) {
    std::string csv = summary_csv_header() + "\n";
    for (std::size_t k = 0; k < speeds.size(); ++k) {
      if (!errors[k].empty() || rows[k].empty()) { ++failed; continue; }
      csv += rows[k] + "\n";
    }
    write_text_file(dir + "/sweep.csv", csv);
    log.printf("wrote %s/sweep.csv (%zu runs, %d failed)", dir.c_str(), speeds.size() - static_cast<std::size_t>(failed), failed);
  }
  return ranks::broadcast(failed ? kExitRunFailed : kExitOk);
}

}  // namespace crater
