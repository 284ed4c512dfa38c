// Sweep-level observables: F_max/(k_n D) against V0/V_a with its power-law fit, the early
// peak force per bed realisation, velocity against depth for every run, the drag-law
// test, the propagation speed, the largest overlap and the per-run measures against
// V0/V_a; and a directory of sweeps (bed realisations) pooled.
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "analysis/analyze_directory.hpp"
#include "analysis/intruder_motion.hpp"
#include "analysis/power_law_fit.hpp"
#include "analysis/sweep_outputs.hpp"
#include "sim/scene.hpp"

namespace crater::analysis {
namespace fs = std::filesystem;
namespace {

std::string speed_label(double v0_over_va) { return format("V0/V_a = %.4g", v0_over_va); }

void peak_force_outputs(const CsvTable& sweep, const AnalysisOptions& options, AnalysisOutput& out) {
  const auto& x = sweep.column("v0_over_va");
  const auto& y = sweep.column("f_max_over_knd");
  std::vector<double> in_fit(x.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    in_fit[i] = x[i] > 0 && y[i] > 0 && x[i] >= options.fit_lo && x[i] <= options.fit_hi;
  out.table("peak_force_scaling.csv", {"v0_over_va", "f_max_over_knd", "in_fit"}, {x, y, in_fit});
  LinePlot p =
      line_plot("peak_force_scaling.png", "Peak force against impact speed", "V0/V_a (-)", "F_max/(k_n D) (-)");
  p.log_x = p.log_y = true;
  p.legend_left = true;
  p.series.push_back(markers("runs", x, y, palette_colour(0)));
  try {
    const PowerLawFit f = fit_power_law(x, y, options.confidence, options.fit_lo, options.fit_hi);
    out.table("peak_force_fit.csv",
              {"points", "exponent", "exponent_se", "exponent_ci_low", "exponent_ci_high", "confidence", "prefactor",
               "fit_v0_over_va_min", "fit_v0_over_va_max"},
              {{static_cast<double>(f.n)},
               {f.exponent},
               {f.exponent_se},
               {f.exponent_low},
               {f.exponent_high},
               {f.confidence},
               {f.prefactor},
               {f.x_min},
               {f.x_max}});
    out.note(format(
        "peak force: F_max/(k_n D) = %.4g (V0/V_a)^%.4f, %.0f%% CI [%.4f, %.4f] (t, %zu dof), "
        "fit over V0/V_a in [%.4g, %.4g], %zu runs",
        f.prefactor, f.exponent, 100 * f.confidence, f.exponent_low, f.exponent_high, f.n - 2, f.x_min, f.x_max, f.n));
    std::vector<double> fx, fy;
    power_law_curve(f, fx, fy);
    p.series.push_back(curve(format("fit over %.3g-%.3g: exponent %.3f, %.0f%% CI %.3f to %.3f", f.x_min, f.x_max,
                                    f.exponent, 100 * f.confidence, f.exponent_low, f.exponent_high),
                             fx, fy, palette_colour(1)));
  } catch (const std::invalid_argument& e) {
    out.note(std::string("peak-force fit skipped: ") + e.what());
  }
  out.line_plots.push_back(p);
}

void overlap_outputs(const CsvTable& sweep, AnalysisOutput& out) {
  const auto& x = sweep.column("v0_over_va");
  const auto& y = sweep.column("max_overlap_over_d");
  out.table("max_overlap.csv", {"v0_over_va", "max_overlap_over_d"}, {x, y});
  LinePlot p =
      line_plot("max_overlap.png", "Largest overlap against impact speed", "V0/V_a (-)", "largest overlap delta/D (-)");
  p.legend_left = true;
  p.series.push_back(markers("largest overlap", x, y, palette_colour(0)));
  out.line_plots.push_back(p);
  if (!y.empty())
    out.note(format("largest overlap: up to %.4g D (at V0/V_a = %.4g)", *std::max_element(y.begin(), y.end()),
                    x[std::max_element(y.begin(), y.end()) - y.begin()]));
}

void trajectory_outputs(const std::vector<RunDirectory>& runs, AnalysisOutput& out) {
  LinePlot v = line_plot("velocity_depth_sweep.png", "Intruder speed against depth", "depth below launch height (m)",
                         "downward speed (m/s)");
  LinePlot f = line_plot("intruder_force_sweep.png", "Force on the intruder", "time since impact (s)",
                         "intruder force, vertical (N)");
  std::vector<double> lv, ld, ls, fv, ft, ff;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const RunDirectory& run = runs[r];
    const double label = run.parameters.v0_over_va;
    const auto depth = intruder_depth(run.intruder), speed = intruder_speed(run.intruder);
    const double impact = impact_time(run.intruder, run.parameters, run.path + "/intruder.csv");
    std::vector<double> since;
    for (double t : run.intruder.time) since.push_back(t - impact);
    for (std::size_t i = 0; i < depth.size(); ++i) {
      lv.push_back(label);
      ld.push_back(depth[i]);
      ls.push_back(speed[i]);
      fv.push_back(label);
      ft.push_back(since[i]);
      ff.push_back(run.intruder.force[i]);
    }
    v.series.push_back(curve(speed_label(label), depth, speed, palette_colour(r)));
    f.series.push_back(curve(speed_label(label), since, run.intruder.force, palette_colour(r)));
  }
  out.table("velocity_depth_sweep.csv", {"v0_over_va", "depth_m", "speed_m_per_s"}, {lv, ld, ls});
  out.table("intruder_force_sweep.csv", {"v0_over_va", "time_since_impact_s", "force_N"}, {fv, ft, ff});
  out.line_plots.push_back(v);
  out.line_plots.push_back(f);
}

void propagation_outputs(const std::vector<RunDirectory>& runs, AnalysisOutput& out) {
  const auto rows =
      per_run_rows(runs, "wall_arrival.csv", {"travel_time_s", "propagation_speed_m_per_s", "speed_over_va"});
  if (rows[0].empty()) {
    out.note("propagation speed skipped: no run has wall.csv");
    return;
  }
  out.table("propagation_speed.csv", {"v0_over_va", "travel_time_s", "propagation_speed_m_per_s", "speed_over_va"},
            rows);
  LinePlot p =
      line_plot("propagation_speed.png", "Propagation speed of the first disturbance (time of flight to the wall)",
                "V0/V_a (-)", "propagation speed / V_a (-)");
  p.series.push_back(markers("c/V_a", rows[0], rows[3], palette_colour(0)));
  out.line_plots.push_back(p);
}

// The study: the lag between the network's reorganisation and the intruder force
// decreases with the impact speed.
void anisotropy_lag_outputs(const std::vector<RunDirectory>& runs, AnalysisOutput& out) {
  const auto rows = per_run_rows(runs, "anisotropy_peaks.csv", {"a_n_peak", "a_n_peak_time_s", "lag_s"});
  if (rows[0].empty()) {
    out.note("anisotropy lag against V0/V_a skipped: no run has frames with contacts");
    return;
  }
  out.table("anisotropy_lag.csv", {"v0_over_va", "a_n_peak", "a_n_peak_time_s", "lag_s"}, rows);
  LinePlot p = line_plot("anisotropy_lag.png", "Lag of the intruder-force peak behind the a_n peak", "V0/V_a (-)",
                         "t(force peak) - t(a_n peak) (s)");
  p.series.push_back(markers("lag", rows[0], rows[3], palette_colour(0)));
  out.line_plots.push_back(p);
}

// Every run into its own plots/ (appended to outputs), then the sweep's plots/; returns
// the runs that finished, by increasing V0/V_a.
std::vector<RunDirectory> analyze_one_sweep(const std::string& dir, const AnalysisOptions& options,
                                            const FrameOpener& open_frames, std::vector<AnalysisOutput>& outputs) {
  std::vector<RunDirectory> runs;
  std::vector<std::string> stopped;
  for (const auto& path : sweep_runs(dir)) {
    RunDirectory run = load_run_directory(path);
    outputs.push_back(analyze_run(run, options, open_frames));
    // A run a guard stopped has no summary row in sweep.csv and its scene.toml does not
    // carry the sweep's speed: it is analysed alone but kept out of the sweep's curves.
    if (!run.failed.empty()) stopped.push_back(fs::path(path).filename().string());
    else runs.push_back(std::move(run));
  }
  std::sort(runs.begin(), runs.end(), [](const RunDirectory& a, const RunDirectory& b) {
    return a.parameters.v0_over_va < b.parameters.v0_over_va;
  });
  AnalysisOutput out;
  out.directory = (fs::path(dir) / "plots").string();
  fs::create_directories(out.directory);
  const CsvTable sweep = read_csv((fs::path(dir) / "sweep.csv").string());
  out.note(format("sweep: %zu rows in sweep.csv, %zu run directories", sweep.rows(), runs.size() + stopped.size()));
  for (const auto& name : stopped) out.note("left out of the sweep's curves: " + name + " (stopped early, see its FAILED)");
  peak_force_outputs(sweep, options, out);
  overlap_outputs(sweep, out);
  if (runs.empty()) {
    out.note("no run directories: velocity-depth, drag-law and propagation-speed outputs skipped");
  } else {
    trajectory_outputs(runs, out);
    early_peak_scaling_outputs(runs, options, out);
    drag_law_outputs(runs, options, out);
    propagation_outputs(runs, out);
    anisotropy_lag_outputs(runs, out);
    run_measure_tables(runs, out);
  }
  outputs.push_back(std::move(out));
  return runs;
}

// Realisations are pooled only when they are of one system: the same dimension, grains,
// contact scales and intruder (the seed, the bed's file and the speeds may differ).
void check_same_system(const RunDirectory& a, const RunDirectory& b) {
  const RunParameters &p = a.parameters, &q = b.parameters;
  auto same = [](double x, double y) { return std::fabs(x - y) <= 1e-9 * std::max(std::fabs(x), std::fabs(y)); };
  std::string what;
  if (p.dimension != q.dimension) what = format("dimension %d vs %d", p.dimension, q.dimension);
  else if (!same(p.grain_count, q.grain_count)) what = format("%.0f vs %.0f grains", p.grain_count, q.grain_count);
  else if (!same(p.v_a, q.v_a)) what = format("V_a %.6g vs %.6g m/s", p.v_a, q.v_a);
  else if (!same(p.force_scale, q.force_scale)) what = format("k_n D %.6g vs %.6g N", p.force_scale, q.force_scale);
  else if (!same(p.d_p, q.d_p)) what = format("D_p %.6g vs %.6g m", p.d_p, q.d_p);
  else if (!same(p.t_col, q.t_col)) what = format("t_col %.6g vs %.6g s", p.t_col, q.t_col);
  else if (!same(p.intruder_diameter, q.intruder_diameter) || !same(p.intruder_mass, q.intruder_mass))
    what = format("intruder %.6g m, %.6g kg vs %.6g m, %.6g kg", p.intruder_diameter, p.intruder_mass,
                  q.intruder_diameter, q.intruder_mass);
  else if (!same(p.gravity, q.gravity)) what = format("g %.6g vs %.6g m/s^2", p.gravity, q.gravity);
  if (!what.empty())
    throw InputError(a.path + " and " + b.path + " are runs of different systems (" + what +
                     "): a directory of sweeps pools bed realisations of one system only");
}

}  // namespace

std::vector<AnalysisOutput> analyze_sweep(const std::string& dir, const AnalysisOptions& options,
                                          const FrameOpener& open_frames) {
  std::vector<AnalysisOutput> outputs;
  analyze_one_sweep(dir, options, open_frames, outputs);
  return outputs;
}

bool is_sweep_set_directory(const std::string& dir) {
  if (is_sweep_directory(dir) || is_run_directory(dir)) return false;
  return !sweep_set_members(dir).empty();
}

std::vector<AnalysisOutput> analyze_sweep_set(const std::string& dir, const AnalysisOptions& options,
                                              const FrameOpener& open_frames) {
  std::vector<AnalysisOutput> outputs;
  std::vector<RunDirectory> all;
  const std::vector<std::string> members = sweep_set_members(dir);
  for (const auto& sweep : members) {
    std::vector<RunDirectory> runs = analyze_one_sweep(sweep, options, open_frames, outputs);
    for (auto& r : runs) {
      if (!all.empty()) check_same_system(all.front(), r);
      all.push_back(std::move(r));
    }
  }
  std::sort(all.begin(), all.end(), [](const RunDirectory& a, const RunDirectory& b) {
    return a.parameters.v0_over_va < b.parameters.v0_over_va;
  });
  AnalysisOutput out;
  out.directory = (fs::path(dir) / "plots").string();
  fs::create_directories(out.directory);
  out.note(format("directory of sweeps: %zu sweeps, %zu finished runs pooled as bed realisations", members.size(),
                  all.size()));
  if (all.empty())
    out.note("no finished run: the pooled early peak force scaling skipped");
  else {
    early_peak_scaling_outputs(all, options, out);
    run_measure_tables(all, out);
  }
  outputs.push_back(std::move(out));
  return outputs;
}

}  // namespace crater::analysis
