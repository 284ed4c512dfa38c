// crater run SCENE -o DIR: a whole run of a scene into its run directory.
#include <omp.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "app/command.hpp"
#include "app/bed_source.hpp"
#include "app/run_directory.hpp"
#include "io/output_sinks.hpp"
#include "sim/bed_hash.hpp"
#include "sim/checkpoint_state.hpp"
#include "sim/derived_parameters.hpp"
#include "sim/impact_run.hpp"
#include "sim/run_setup.hpp"

namespace crater {

namespace {
struct RunArgs {
  std::string scene, dir;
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
  if (r.scene.empty()) throw InputError("missing SCENE: crater run SCENE.toml -o DIR");
  if (r.dir.empty()) throw InputError("missing -o DIR: the run directory to write into");
  return r;
}
}  // namespace

int cmd_run(const std::vector<std::string>& args) {
  RunArgs a = parse_run_args(args);
  Scene scene = load_scene(a.scene);
  DerivedParameters p = derive_parameters(scene);
  if (a.threads > 0) omp_set_num_threads(a.threads);
  // sinks are built (and their options checked) before anything is written
  std::vector<std::unique_ptr<SnapshotSink>> sinks = make_output_sinks(scene.output);

  prepare_run_directory(a.dir);
  write_text_file(a.dir + "/scene.toml", scene.source_text);
  RunLog log(a.dir + "/log.txt", a.quiet);
  log.line(describe(scene, p));
  log.printf("threads          %d", omp_get_max_threads());

  std::unique_ptr<Engine> engine;
  try {
    engine = obtain_bed(scene, p, log);
  } catch (const RunError& e) {
    log.printf("run stopped: %s", e.what());
    write_text_file(a.dir + "/FAILED", std::string(e.what()) + "\n");
    std::fprintf(stderr, "crater run: %s\n", e.what());
    return kExitRunFailed;
  }
  RunPlan plan;
  plan.dir = a.dir;
  plan.sinks = std::move(sinks);
  if (p.has_intruder) {
    Snapshot s;
    engine->snapshot(SnapshotFields{}, s);
    IntruderPlacement ip = place_intruder(scene, p, s);
    engine->set_reference();
    {
      CheckpointState ref = engine->checkpoint();
      ref.scene_text = scene.source_text;
      ref.bed_hash = bed_hash(scene, p);
      ref.derived_text = describe(scene, p);
      write_checkpoint(a.dir + "/reference.h5", ref);
    }
    engine->add_intruder(ip.radius, ip.mass, ip.position, ip.velocity);
    plan.surface_height = ip.surface_height;
    log.printf("intruder placed at height %.6g m (bottom %.4g D_p above first touch), launched at %.6g m/s", ip.position[scene.dimension - 1],
               scene.intruder.gap_over_dp, p.v0);
  }
  RunSummary sum;
  try {
    sum = run_to_end(scene, p, *engine, plan, log);
  } catch (const RunError& e) {
    log.printf("run stopped: %s", e.what());
    log.printf("largest overlap %.4g of the smaller diameter (grains %lld and %lld, step %lld)", engine->largest_overlap().fraction,
               static_cast<long long>(engine->largest_overlap().id_i), static_cast<long long>(engine->largest_overlap().id_j),
               static_cast<long long>(engine->largest_overlap().step));
    write_text_file(a.dir + "/FAILED", std::string(e.what()) + "\n");
    std::fprintf(stderr, "crater run: %s\n", e.what());
    return kExitRunFailed;
  }
  log.line(summary_line(sum));
  auto ov = engine->largest_overlap();
  log.printf("largest overlap %.4g of the smaller diameter (grains %lld and %lld, step %lld)%s", ov.fraction,
             static_cast<long long>(ov.id_i), static_cast<long long>(ov.id_j), static_cast<long long>(ov.step),
             ov.fraction > 0.1 ? " - overlaps are no longer small: consider a stiffer k_n" : "");
  log.printf("energy ledger: total %.10g J at start, %.10g J at end (relative change %.3g)", sum.energy_initial, sum.energy_final,
             (sum.energy_final - sum.energy_initial) / sum.energy_initial);
  if (p.has_intruder) write_text_file(a.dir + "/summary.csv", summary_csv_header() + "\n" + summary_csv_row(p, sum) + "\n");
  return kExitOk;
}

}  // namespace crater
