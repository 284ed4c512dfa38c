#include "app/impact.hpp"

#include <filesystem>

#include "app/binary_identity.hpp"
#include "app/command.hpp"
#include "app/run_directory.hpp"
#include "sim/checkpoint_state.hpp"
#include "sim/run_setup.hpp"

namespace crater {

namespace {
void log_overlap(RunLog& log, const Engine& e) {
  auto ov = e.largest_overlap();
  log.printf("largest overlap %.4g of the smaller diameter (grains %lld and %lld, step %lld)%s", ov.fraction,
             static_cast<long long>(ov.id_i), static_cast<long long>(ov.id_j), static_cast<long long>(ov.step),
             ov.fraction > 0.1 ? " - overlaps are no longer small: a stiffer k_n or a lower V0/V_a makes them smaller" : "");
}
}  // namespace

// What a run over several MPI ranks cannot write, refused by its key: the energy ledger is
// not built there, so a video of the dissipated energy is refused, frames (run.h5, vtu/) carry
// no dissipated energy, and energy.csv, on by default, is dropped (the log says so). Returns
// whether energy.csv was asked for.
bool fit_outputs_to_ranks(Scene& scene) {
  for (const VideoSpec& v : scene.videos)
    if (v.view == "quantity" && v.quantity == "dissipated")
      throw InputError(scene.where("video", "quantity") +
                       ": a video of the dissipated energy needs the energy ledger, which is not built for a run over several MPI "
                       "ranks; choose another quantity or run on one rank");
  const bool energy = scene.output.energy_csv;
  if (energy) {
    // the run is one without energy.csv, and its scene.toml and checkpoints say so, so that
    // it resumes so on any number of ranks
    scene.output.energy_csv = false;
    scene.source_text = scene_text_with_key(scene.source_text, "output", "energy_csv", "false", {"energy_csv"},
                                            "crater: energy.csv is not built for a run over several MPI ranks");
  }
  return energy;
}

RunSummary run_impact(const Scene& scene, const DerivedParameters& p, Engine& engine, const std::string& dir,
                      std::vector<std::unique_ptr<SnapshotSink>> sinks, RunLog& log,
                      const CheckpointState::RunProgress* resume, int ranks) {
  RunPlan plan;
  plan.dir = dir;
  plan.sinks = std::move(sinks);
  plan.resume = resume;
  plan.checkpoint_interval = scene.output.checkpoint_interval;
  // over several ranks every rank runs this with the engine's collective calls (the
  // checkpoint gathers the run), and rank 0 alone writes (dir empty elsewhere)
  const bool writes = !dir.empty();
  const bool shared = ranks > 1;
  plan.checkpoint_at_stop = !shared;
  // a run begun over several ranks keeps no energy ledger, wherever it is resumed
  const bool ledger_kept = !shared && (resume == nullptr || resume->ledger_kept);
  const std::string checkpoint_path = dir + "/checkpoint.h5";
  plan.save_checkpoint = [&](const CheckpointState::RunProgress& progress) {
    CheckpointState state = scene_checkpoint(engine, scene, p);
    state.run = progress;
    state.run.crater_version = crater_binary_identity();
    state.run.scene_path = scene.path;
    state.run.ledger_kept = ledger_kept;
    if (writes) write_checkpoint(checkpoint_path, state);
  };
  if (p.has_intruder && !resume) {
    Snapshot s;
    engine.snapshot(SnapshotFields{}, s);
    IntruderPlacement ip = place_intruder(scene, p, s);
    engine.set_reference();
    const CheckpointState reference = scene_checkpoint(engine, scene, p);
    if (writes) write_checkpoint(dir + "/reference.h5", reference);
    engine.add_intruder(ip.radius, ip.mass, ip.position, ip.velocity, ip.id, ip.omega);
    engine.reset_clock();
    plan.surface_height = ip.surface_height;
    const int v = scene.dimension - 1;
    if (ip.given_by.empty())
      log.printf("intruder placed at height %.6g m (%.4g D_p above first touch), launched at %.6g m/s",
                 ip.position[v], scene.intruder.gap_over_dp, p.v0);
    else
      log.printf("intruder at (%.10g, %.10g, %.10g) m as given (%s): its bottom %.4g D_p above the bed under it%s; launched at "
                 "(%.10g, %.10g, %.10g) m/s, V0 = %.6g m/s",
                 ip.position[0], ip.position[1], ip.position[2], ip.given_by.c_str(),
                 (ip.position[v] - ip.radius - ip.surface_height) / p.d_p,
                 ip.position[v] - ip.radius < ip.surface_height ? " (overlapping grains)" : "", ip.velocity[0], ip.velocity[1],
                 ip.velocity[2], p.v0);
  }
  RunSummary sum;
  try {
    sum = run_to_end(scene, p, engine, plan, log);
  } catch (const std::exception& e) {
    // A guard (RunError), or an output failing mid-run (ffmpeg, a full disk): either way the
    // directory must not look like a finished run.
    if (writes) record_stop(log, dir, "run", e.what());
    if (!shared) log_overlap(log, engine);  // (a collective call over ranks: the others may be elsewhere)
    throw;
  }
  std::error_code ec;
  if (writes) std::filesystem::remove(checkpoint_path, ec);  // finished: nothing to resume
  if (p.has_intruder && writes) write_text_file(dir + "/summary.csv", summary_csv_header() + "\n" + summary_csv_row(p, sum) + "\n");
  log.line(summary_line(sum));  // marks the run finished (run_finished)
  log_overlap(log, engine);
  if (!ledger_kept)
    log.line("energy ledger: not kept (not built for a run over several MPI ranks; frames carry no dissipated energy)");
  else if (scene_needs_ledger(scene))
    log.printf("energy ledger: total %.10g J at start, %.10g J at end (relative change %.3g)", sum.energy_initial,
               sum.energy_final, (sum.energy_final - sum.energy_initial) / sum.energy_initial);
  else
    log.line("energy ledger: not kept ([output] energy_csv = false, no frames, no video of the dissipated energy)");
  return sum;
}

}  // namespace crater
