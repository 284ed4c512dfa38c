#include "sim/impact_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "sim/csv_series.hpp"
#include "sim/fork_guard.hpp"
#include "sim/interrupt.hpp"

namespace crater {

namespace {
double speed(const BodyState& b) {
  return std::sqrt(b.velocity[0] * b.velocity[0] + b.velocity[1] * b.velocity[1] + b.velocity[2] * b.velocity[2]);
}

// Every output closed after a stop, whatever the others do: the first error is the one to report.
void close_after_stop(RunPlan& plan) {
  for (auto& sink : plan.sinks) {
    try {
      sink->end();
    } catch (...) {
    }
  }
}
}  // namespace

RunSummary run_to_end(const Scene& s, const DerivedParameters& p, Engine& e, RunPlan& plan, RunLog& log) {
  RunSummary out;
  const auto t0 = std::chrono::steady_clock::now();
  const CheckpointState::RunProgress* resumed = plan.resume;
  const std::int64_t start = resumed ? resumed->start_step : e.step();
  const double t_start = resumed ? resumed->start_time : e.time();
  if (resumed) plan.surface_height = resumed->surface_height;
  const BodyState b0 = e.intruder();
  out.intruder = b0.present;
  const int v = s.dimension - 1;

  // How the run ends.
  std::int64_t total = p.steps;
  double time_limit = 0;
  double rest_speed = 0, rest_time = 0;
  if (total == 0) {
    if (!out.intruder)
      throw InputError(s.where("time", "steps") + ": a scene without an intruder needs [time] steps or duration");
    time_limit = s.intruder.time_limit();
    rest_speed = s.intruder.rest_speed > 0 ? s.intruder.rest_speed : 0.02 * p.v0;
    rest_time = s.intruder.rest_time > 0 ? s.intruder.rest_time : 50.0 * p.t_col;
    log.printf("stop when the intruder is slower than %.4g m/s for %.4g s, or at t = %.4g s after launch", rest_speed,
               rest_time, time_limit);
  } else {
    log.printf("run %lld steps (%.6g s)", static_cast<long long>(total), static_cast<double>(total) * p.dt);
  }

  CsvSeries intruder_csv, wall_csv, energy_csv;
  // a new series, or a resumed run's cut back to its checkpoint
  auto series = [&](const char* name, const char* header) {
    const std::string path = plan.dir + "/" + name;
    return resumed ? CsvSeries::continued(path, header, e.step()) : CsvSeries(path, header);
  };
  if (!plan.dir.empty() && plan.write_csv) {
    if (out.intruder && s.output.intruder_csv)
      // fx fy fz: contact force only (grains and wall), no gravity; *_total: with gravity, as
      // LAMMPS's fcm() of the intruder's group sums it
      intruder_csv = series("intruder.csv", "step,time,x,y,z,vx,vy,vz,fx,fy,fz,fx_total,fy_total,fz_total");
    wall_csv = series("wall.csv", "step,time,fx,fy,fz");
    if (s.output.energy_csv)
      energy_csv = series("energy.csv",
                          "step,time,kinetic_translation,kinetic_rotation,gravitational,elastic_normal,elastic_tangential,"
                          "dissipated_normal_damping,dissipated_tangential_damping,dissipated_sliding,verlet_kinetic_correction,"
                          "integration_loss,total");
  }
  RunInfo info{&s, &p, plan.dir};
  if (resumed && resumed->sink_marks.size() != plan.sinks.size())
    throw InputError("the checkpoint holds the state of " + std::to_string(resumed->sink_marks.size()) +
                     " outputs (run.h5, vtu/, videos), the scene asks for " + std::to_string(plan.sinks.size()));
  for (std::size_t k = 0; k < plan.sinks.size(); ++k) {
    if (resumed) plan.sinks[k]->resume(info, ResumePoint{start, e.step(), resumed->sink_marks[k]});
    else plan.sinks[k]->begin(info);
  }
  out.energy_initial = resumed ? resumed->energy_initial : e.energy().total();

  auto write_rows = [&]() {
    const double t = e.time();
    const long long st = e.step();
    if (intruder_csv.open()) {
      BodyState b = e.intruder();
      intruder_csv.row(st, {t, b.position[0], b.position[1], b.position[2], b.velocity[0], b.velocity[1], b.velocity[2],
                            b.force[0], b.force[1], b.force[2], b.total_force[0], b.total_force[1], b.total_force[2]});
    }
    if (wall_csv.open()) {
      auto w = e.wall_force();
      wall_csv.row(st, {t, w[0], w[1], w[2]});
    }
    if (energy_csv.open()) {
      EnergyLedger l = e.energy();
      energy_csv.row(st, {t, l.kinetic_translation, l.kinetic_rotation, l.gravitational, l.elastic_normal, l.elastic_tangential,
                          l.dissipated_normal_damping, l.dissipated_tangential_damping, l.dissipated_sliding,
                          l.verlet_kinetic_correction, l.integration_loss, l.total()});
    }
  };
  Snapshot frame;
  auto feed_sinks = [&]() {
    SnapshotFields want;
    bool any = false;
    for (auto& sink : plan.sinks)
      if ((e.step() - start) % sink->interval() == 0) { want |= sink->fields(); any = true; }
    if (!any) return;
    e.snapshot(want, frame);
    for (auto& sink : plan.sinks)
      if ((e.step() - start) % sink->interval() == 0) sink->write(frame);
  };

  // The chunk between events: the output interval and every sink interval.
  std::int64_t chunk = s.output.interval;
  for (auto& sink : plan.sinks) chunk = std::gcd(chunk, sink->interval());
  if (rest_time > 0) chunk = std::max<std::int64_t>(1, std::min<std::int64_t>(chunk, static_cast<std::int64_t>(rest_time / p.dt / 10)));

  // (a resumed run's rows and frames up to its checkpoint are written)
  if (!resumed) {
    write_rows();
    feed_sinks();
  }
  double slow_since = resumed ? resumed->slow_since : -1;
  const std::int64_t every = plan.save_checkpoint ? plan.checkpoint_interval : 0;
  auto take_checkpoint = [&]() {
    CheckpointState::RunProgress progress;
    progress.present = true;
    progress.start_step = start;
    progress.start_time = t_start;
    progress.slow_since = slow_since;
    progress.energy_initial = out.energy_initial;
    progress.surface_height = plan.surface_height;
    for (auto& sink : plan.sinks) progress.sink_marks.push_back(sink->checkpoint());
    plan.save_checkpoint(progress);
  };
  if (every > 0)
    log.printf("checkpoints every %lld steps (%.6g s) into %s/checkpoint.h5", static_cast<long long>(every),
               static_cast<double>(every) * p.dt, plan.dir.c_str());
  bool advancing = false;
  try {
    for (;;) {
      const std::int64_t done = e.step() - start;
      if (total > 0 && done >= total) break;
      std::int64_t n = chunk - done % chunk;
      if (total > 0) n = std::min(n, total - done);
      if (every > 0) n = std::min(n, every - done % every);
      advancing = true;
      e.advance(n);
      advancing = false;
      fork_guard::safe_point();  // between two steps: another thread's probe may fork now
      const std::int64_t now = e.step() - start;
      if (now % s.output.interval == 0) write_rows();
      feed_sinks();
      log.progress(e.step(), total > 0 ? start + total : 0, e.time() - t_start, time_limit);
      if (total == 0) {
        const double t = e.time() - t_start;
        BodyState b = e.intruder();
        // at rest only after it has met the bed
        if (speed(b) < rest_speed && b.peak_force > 0) {
          if (slow_since < 0) slow_since = t;
          if (t - slow_since >= rest_time) { out.rested = true; out.stop_time = slow_since; break; }
        } else {
          slow_since = -1;
        }
        if (t >= time_limit) break;
      }
      if (every > 0 && now % every == 0 && !(total > 0 && now >= total)) take_checkpoint();
    }
  } catch (const Interrupted&) {
    // Stopped by a signal between two steps, the outputs written up to the last event
    // before: the run can go on from here.
    log.end_progress();
    if (advancing && plan.save_checkpoint && plan.checkpoint_at_stop) {
      try {
        take_checkpoint();
        log.printf("checkpoint at step %lld (t = %.6g s): crater run --resume %s continues the run", static_cast<long long>(e.step()),
                   e.time(), plan.dir.c_str());
      } catch (const std::exception& x) {
        log.printf("no checkpoint at the stop: %s", x.what());
      }
    }
    close_after_stop(plan);
    throw;
  } catch (...) {
    log.end_progress();
    close_after_stop(plan);
    // An output failing because the signal reached its helper too (ffmpeg in a terminal's
    // process group) is still the interruption.
    if (interrupt_signal()) throw RunError(interrupted_message(e.step(), e.time()));
    throw;
  }
  log.end_progress();
  for (auto& sink : plan.sinks) sink->end();
  for (auto& sink : plan.sinks) sink->drop_resume_files();
  if ((e.step() - start) % s.output.interval != 0) write_rows();

  out.steps = e.step() - start;
  out.sim_time = e.time() - t_start;
  out.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!out.rested) out.stop_time = out.sim_time;
  BodyState b = e.intruder();
  if (b.present) {
    out.f_max = b.peak_force;
    out.time_to_peak = b.peak_time - t_start;
    out.penetration_depth = std::max(0.0, plan.surface_height - (b.lowest - b.radius));
  }
  (void)v;
  out.max_overlap = e.largest_overlap().fraction;
  out.energy_final = e.energy().total();
  return out;
}

std::string summary_line(const RunSummary& s) {
  char buf[512];
  if (s.intruder)
    std::snprintf(buf, sizeof buf,
                  "%sF_max = %.6g N at %.6g s, penetration %.6g m, %s at %.6g s, largest overlap %.4g D, %lld steps in %.4g s",
                  kSummaryLinePrefix, s.f_max, s.time_to_peak, s.penetration_depth, s.rested ? "at rest" : "stopped (limit)", s.stop_time,
                  s.max_overlap, static_cast<long long>(s.steps), s.wall_seconds);
  else
    std::snprintf(buf, sizeof buf, "%s%lld steps (%.6g s) in %.4g s, largest overlap %.4g D", kSummaryLinePrefix, static_cast<long long>(s.steps),
                  s.sim_time, s.wall_seconds, s.max_overlap);
  return buf;
}

std::string summary_csv_header() {
  return "v0_over_va,v0,b_study,b_measured,f_max,f_max_over_knd,time_to_peak,penetration_depth,stop_time,max_overlap_over_d,run_time";
}

std::string summary_csv_row(const DerivedParameters& p, const RunSummary& s) {
  char buf[512];
  std::snprintf(buf, sizeof buf, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.6g", p.v0_over_va, p.v0,
                p.b_study, p.b_measured, s.f_max, s.f_max / (p.stiffness_scale * p.d_p), s.time_to_peak, s.penetration_depth,
                s.stop_time, s.max_overlap, s.wall_seconds);
  return buf;
}

}  // namespace crater
