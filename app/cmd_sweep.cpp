// crater sweep SCENE --v0-over-va LIST -o DIR: impacts at several speeds from one bed.
#include <omp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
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
#include "sim/bed_hash.hpp"
#include "sim/run_setup.hpp"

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
};
constexpr const char* kSceneTextFollows = "scene_text follows:";

void write_sweep_plan(const std::string& dir, const SweepPlan& plan) {
  write_text_file(dir + "/sweep_plan.txt", "# crater sweep: what crater sweep --resume DIR reads\nscene_path = " + plan.scene_path +
                                               "\noption = " + plan.list_opt + "\nspeeds = " + plan.list + "\n" +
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

}  // namespace

int cmd_sweep(const std::vector<std::string>& args) {
  install_interrupt_handlers();  // Ctrl-C / SIGTERM stop between steps, outputs closed
  std::string scene_path, dir, list_opt, list, resume;
  std::vector<double> speeds;
  int jobs = 0;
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
    } else if (!s.empty() && s[0] == '-') throw InputError("unknown option '" + s + "'; see crater sweep --help");
    else if (scene_path.empty()) scene_path = s;
    else throw InputError("unexpected argument '" + s + "'");
  }
  Scene base;
  if (!resume.empty()) {
    if (!scene_path.empty() || !dir.empty() || !speeds.empty())
      throw InputError("--resume " + resume + " takes the sweep's scene, speeds and directory from " + resume + " (give only --jobs)");
    dir = resume;
    const SweepPlan plan = read_sweep_plan(dir);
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
    write_sweep_plan(dir, SweepPlan{scene_path, list_opt, list, base.source_text});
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
      if (!root) bed = read_checkpoint(handed, bed_hash(scenes.front(), params.front()));
      (void)ranks::gather("");  // every rank has read it
      std::error_code ec;
      if (root) std::filesystem::remove(handed, ec);
    }
  }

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
  std::vector<std::string> rows(speeds.size()), errors(speeds.size());
  for (std::size_t k = 0; k < speeds.size(); ++k) rows[k] = state[k].summary_row;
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
        if (const CheckpointState* checkpoint = state[k].checkpoint.get()) {
          std::error_code ec;
          std::filesystem::remove(sub + "/FAILED", ec);
          RunLog run_log(sub + "/log.txt", true, true);
          run_log.printf("resumed from %s/checkpoint.h5 at step %lld (t = %.6g s) by %s", sub.c_str(),
                         static_cast<long long>(checkpoint->step), checkpoint->time, crater_binary_identity().c_str());
          auto e = restored_scene_engine(scenes[k], params[k], *checkpoint, scene_needs_ledger(scenes[k]));
          result = run_impact(scenes[k], params[k], *e, sub, scene_sinks(scenes[k]), run_log, &checkpoint->run);
        } else {
          prepare_run_directory(sub);
          write_text_file(sub + "/scene.toml", scenes[k].source_text);
          RunLog run_log(sub + "/log.txt", true);
          run_log.line(describe(scenes[k], params[k]));
          auto e = restored_scene_engine(scenes[k], params[k], bed, scene_needs_ledger(scenes[k]));
          result = run_impact(scenes[k], params[k], *e, sub, scene_sinks(scenes[k]), run_log);
        }
        state[k].checkpoint.reset();
      } catch (const std::exception& ex) {
        error = ex.what();
      }
      char line[512];
      if (error.empty())
        std::snprintf(line, sizeof line, "%s: F_max = %.6g N, penetration %.4g m, %s, %.1f s", name.c_str(), result.f_max,
                      result.penetration_depth, result.rested ? "at rest" : "limit", result.wall_seconds);
      outcome = error.empty() ? "O" + summary_csv_row(params[k], result) + "\n" + line : "E" + name + ": FAILED: " + error;
    }
  };
  std::vector<std::thread> pool;
  for (int j = 0; j < jobs; ++j) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  queue.finish();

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
