// crater sweep SCENE --v0-over-va LIST -o DIR: impacts at several speeds from one bed.
#include <omp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <sstream>
#include <thread>
#include <vector>

#include "sim/interrupt.hpp"
#include "app/bed_source.hpp"
#include "app/command.hpp"
#include "app/impact.hpp"
#include "app/run_directory.hpp"
#include "app/run_sinks.hpp"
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

}  // namespace

int cmd_sweep(const std::vector<std::string>& args) {
  install_interrupt_handlers();  // Ctrl-C / SIGTERM stop between steps, outputs closed
  std::string scene_path, dir, list_opt;
  std::vector<double> speeds;
  int jobs = 0;
  for (std::size_t k = 0; k < args.size(); ++k) {
    const std::string& s = args[k];
    auto value = [&]() {
      if (k + 1 >= args.size()) throw InputError(s + " needs a value");
      return args[++k];
    };
    if (s == "-o") dir = value();
    else if (s == "--v0-over-va" || s == "--v0") { list_opt = s; speeds = parse_list(s, value()); }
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
  if (scene_path.empty() || dir.empty() || speeds.empty())
    throw InputError("usage: crater sweep SCENE.toml --v0-over-va 0.008,0.015,0.03 -o DIR");
  Scene base = load_scene(scene_path);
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
  std::vector<std::string> run_text;
  for (double v : speeds) {
    std::string text = scene_text_with_key(resolved_scene_text(base), "intruder", ratio ? "v0_over_va" : "v0", number_text(v),
                                           {"v0", "v0_over_va"}, "crater sweep");
    if (base.time.reference_speed)
      text = scene_text_with_key(text, "time", "reference_speed", number_text(*base.time.reference_speed), {"reference_speed"},
                                 "crater sweep");
    run_text.push_back(text);
  }

  const std::size_t cleared = prepare_run_directory(dir);
  write_text_file(dir + "/scene.toml", resolved_scene_text(base));
  RunLog log(dir + "/log.txt");
  log.line(describe(scenes.front(), params.front()));
  log_cleared(log, cleared, dir);
  std::unique_ptr<Engine> bed_engine;
  try {
    bed_engine = obtain_bed(scenes.front(), params.front(), log);
  } catch (const RunError& e) {
    log.printf("sweep stopped: %s", e.what());
    return kExitRunFailed;
  }
  const CheckpointState bed = bed_engine->checkpoint();
  bed_engine.reset();

  // Small beds: one run per core, one thread each; large beds: one run at a time on all cores.
  const int cores = std::max(1, omp_get_max_threads());
  if (jobs == 0) jobs = base.grains.count < 4000 && base.videos.empty() ? cores : 1;
  jobs = std::min<int>(jobs, static_cast<int>(speeds.size()));
  const int threads_per_run = std::max(1, cores / jobs);
  log.printf("sweep: %zu speeds, %d at a time, %d thread(s) each", speeds.size(), jobs, threads_per_run);

  std::vector<RunSummary> results(speeds.size());
  std::vector<std::string> errors(speeds.size());
  std::atomic<std::size_t> next{0};
  std::atomic<int> done{0};
  std::mutex log_mutex;
  auto worker = [&]() {
    omp_set_num_threads(threads_per_run);
    for (;;) {
      const std::size_t k = next++;
      if (k >= speeds.size()) return;
      const std::string sub = dir + "/" + sweep_run_name(speeds[k], ratio);
      if (interrupt_signal()) {  // not started: no directory that could pass for a run
        errors[k] = "not run: the sweep was interrupted";
        std::lock_guard<std::mutex> lock(log_mutex);
        ++done;
        log.printf("[%d/%zu] %s: %s", done.load(), speeds.size(), sweep_run_name(speeds[k], ratio).c_str(), errors[k].c_str());
        continue;
      }
      try {
        prepare_run_directory(sub);
        write_text_file(sub + "/scene.toml", run_text[k]);
        RunLog run_log(sub + "/log.txt", true);
        run_log.line(describe(scenes[k], params[k]));
        auto e = restored_scene_engine(scenes[k], params[k], bed, scene_needs_ledger(scenes[k]));
        results[k] = run_impact(scenes[k], params[k], *e, sub, scene_sinks(scenes[k]), run_log);
      } catch (const std::exception& ex) {
        errors[k] = ex.what();
      }
      std::lock_guard<std::mutex> lock(log_mutex);
      ++done;
      if (errors[k].empty())
        log.printf("[%d/%zu] %s: F_max = %.6g N, penetration %.4g m, %s, %.1f s", done.load(), speeds.size(), sweep_run_name(speeds[k], ratio).c_str(),
                   results[k].f_max, results[k].penetration_depth, results[k].rested ? "at rest" : "limit", results[k].wall_seconds);
      else
        log.printf("[%d/%zu] %s: FAILED: %s", done.load(), speeds.size(), sweep_run_name(speeds[k], ratio).c_str(), errors[k].c_str());
    }
  };
  std::vector<std::thread> pool;
  for (int j = 0; j < jobs; ++j) pool.emplace_back(worker);
  for (auto& t : pool) t.join();

  std::string csv = summary_csv_header() + "\n";
  int failed = 0;
  for (std::size_t k = 0; k < speeds.size(); ++k) {
    if (!errors[k].empty()) { ++failed; continue; }
    csv += summary_csv_row(params[k], results[k]) + "\n";
  }
  write_text_file(dir + "/sweep.csv", csv);
  log.printf("wrote %s/sweep.csv (%zu runs, %d failed)", dir.c_str(), speeds.size() - static_cast<std::size_t>(failed), failed);
  return failed ? kExitRunFailed : kExitOk;
}

}  // namespace crater
