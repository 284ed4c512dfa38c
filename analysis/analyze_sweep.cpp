// Sweep-level observables: F_max/(k_n D) against V0/V_a with its power-law fit, velocity
// against depth for every run, the drag-law test, the propagation speed and the largest
// overlap against V0/V_a.
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "analysis/analyze_directory.hpp"
#include "analysis/drag_law_test.hpp"
#include "analysis/intruder_motion.hpp"
#include "analysis/power_law_fit.hpp"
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
    for (int i = 0; i <= 50; ++i) {
      const double xi = f.x_min * std::pow(f.x_max / f.x_min, i / 50.0);
      fx.push_back(xi);
      fy.push_back(f.prefactor * std::pow(xi, f.exponent));
    }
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

void drag_law_outputs(const std::vector<RunDirectory>& runs, const AnalysisOptions& options, AnalysisOutput& out) {
  std::vector<Trajectory> tracks;
  for (const auto& run : runs)
    tracks.push_back(
        {run.parameters.v0_over_va, run.intruder.time, intruder_depth(run.intruder), run.intruder.velocity});
  const std::vector<double> depths =
      options.depths.empty() ? default_depths(tracks, options.depth_count) : options.depths;
  std::vector<DragLawPoint> points;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    auto p = sample_at_depths(tracks[r], depths, runs[r].parameters.gravity, options.smoothing_half_width);
    points.insert(points.end(), p.begin(), p.end());
  }
  std::vector<double> pd, pl, px, py;
  for (const auto& p : points) {
    pd.push_back(p.depth);
    pl.push_back(p.label);
    px.push_back(p.speed_squared);
    py.push_back(p.a_plus_g);
  }
  out.table("drag_law_points.csv", {"depth_m", "v0_over_va", "speed_squared_m2_per_s2", "a_plus_g_m_per_s2"},
            {pd, pl, px, py});
  DragLawTest t;
  try {
    t = test_drag_law(points);
  } catch (const std::invalid_argument& e) {
    out.note(std::string("drag-law test skipped: ") + e.what());
    return;
  }
  std::vector<double> ld, ln, ls, lse, li, lie;
  LinePlot plot =
      line_plot("drag_law.png", "Drag-law test: a + g against V^2 at fixed depths", "V^2 (m^2/s^2)", "a + g (m/s^2)");
  plot.legend_left = true;
  for (std::size_t k = 0; k < t.lines.size(); ++k) {
    const DepthLine& l = t.lines[k];
    ld.push_back(l.depth);
    ln.push_back(static_cast<double>(l.fit.n));
    ls.push_back(l.fit.slope);
    lse.push_back(l.fit.slope_se);
    li.push_back(l.fit.intercept);
    lie.push_back(l.fit.intercept_se);
    std::vector<double> x, y;
    for (const auto& p : points)
      if (p.depth == l.depth) {
        x.push_back(p.speed_squared);
        y.push_back(p.a_plus_g);
      }
    const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
    const std::vector<double> fx = {*lo, *hi};
    const std::vector<double> fy = {l.fit.intercept + l.fit.slope * *lo, l.fit.intercept + l.fit.slope * *hi};
    plot.series.push_back(markers(format("depth %.3g m", l.depth), x, y, palette_colour(k)));
    plot.series.push_back(curve(format("fit, slope %.3g 1/m", l.fit.slope), fx, fy, palette_colour(k)));
  }
  out.table("drag_law_fits.csv",
            {"depth_m", "runs", "slope_per_m", "slope_se_per_m", "intercept_m_per_s2", "intercept_se_m_per_s2"},
            {ld, ln, ls, lse, li, lie});
  out.text_table("drag_law_test.csv",
                 {"depths", "points", "common_slope_per_m", "f_statistic", "dof1", "dof2", "p_value", "significance",
                  "parallel", "verdict"},
                 {{format("%zu", t.lines.size()), format("%zu", t.points.size()), format("%.17g", t.common_slope),
                   format("%.17g", t.f_statistic), format("%g", t.dof1), format("%g", t.dof2),
                   format("%.17g", t.p_value), format("%g", t.significance), t.parallel ? "yes" : "no", t.verdict}});
  out.note("drag law: " + t.verdict);
  out.line_plots.push_back(plot);
}

// One row per run from a one-row table each run's analysis wrote (RUN/plots/file):
// the run's V0/V_a first, then the named columns. Runs without the table are left out.
std::vector<std::vector<double>> per_run_rows(const std::vector<RunDirectory>& runs, const std::string& file,
                                              const std::vector<std::string>& columns) {
  std::vector<std::vector<double>> table(columns.size() + 1);
  for (const auto& run : runs) {
    const fs::path p = fs::path(run.path) / "plots" / file;
    if (!fs::exists(p)) continue;
    const CsvTable t = read_csv(p.string());
    table[0].push_back(run.parameters.v0_over_va);
    for (std::size_t k = 0; k < columns.size(); ++k) table[k + 1].push_back(t.column(columns[k]).at(0));
  }
  return table;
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

}  // namespace

std::vector<AnalysisOutput> analyze_sweep(const std::string& dir, const AnalysisOptions& options,
                                          const FrameOpener& open_frames) {
  std::vector<AnalysisOutput> outputs;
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
    drag_law_outputs(runs, options, out);
    propagation_outputs(runs, out);
    anisotropy_lag_outputs(runs, out);
  }
  outputs.push_back(std::move(out));
  return outputs;
}

}  // namespace crater::analysis
