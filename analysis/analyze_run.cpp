// Per-run observables: intruder force and peak, velocity against depth, wall force and
// the arrival of the first disturbance, the energy budget, and (from frames) anisotropy
// and the dissipation map.
#include <cmath>
#include <filesystem>

#include "analysis/analyze_directory.hpp"
#include "analysis/energy_budget.hpp"
#include "analysis/frame_analysis.hpp"
#include "analysis/intruder_motion.hpp"
#include "analysis/time_series.hpp"

namespace crater::analysis {
namespace {

std::string vertical_name(int dimension) { return dimension == 3 ? "z" : "y"; }
const char* vertical_force_column(int dimension) { return dimension == 3 ? "fz" : "fy"; }

void intruder_outputs(const RunDirectory& run, double impact, AnalysisOutput& out) {
  const IntruderTrack& tr = run.intruder;
  const RunParameters& p = run.parameters;
  std::vector<double> since(tr.time.size());
  for (std::size_t i = 0; i < since.size(); ++i) since[i] = tr.time[i] - impact;
  out.table("intruder_force.csv", {"time_s", "time_since_impact_s", "force_N"}, {tr.time, since, tr.force});
  const ForcePeak fp = intruder_force_peak(tr, impact);
  const double f_over = fp.peak.value / p.force_scale;
  out.table("intruder_peak.csv",
            {"v0_over_va", "impact_time_s", "f_max_N", "peak_time_s", "time_to_peak_s", "f_max_over_knd"},
            {{p.v0_over_va}, {impact}, {fp.peak.value}, {fp.peak.time}, {fp.time_to_peak}, {f_over}});
  out.note(format("intruder: impact at t = %.6g s, F_max = %.6g N (F_max/(k_n D) = %.5g) at %.6g s after impact",
                  impact, fp.peak.value, f_over, fp.time_to_peak));

  LinePlot f = line_plot("intruder_force.png", format("Force on the intruder, V0/V_a = %.4g", p.v0_over_va), "time (s)",
                         "intruder force F_" + vertical_name(p.dimension) + " (N)");
  f.series.push_back(curve("intruder force", tr.time, tr.force, palette_colour(0)));
  out.line_plots.push_back(f);

  const std::vector<double> depth = intruder_depth(tr), speed = intruder_speed(tr);
  out.table("velocity_depth.csv", {"time_s", "depth_m", "speed_m_per_s"}, {tr.time, depth, speed});
  LinePlot v = line_plot("velocity_depth.png", format("Intruder speed against depth, V0/V_a = %.4g", p.v0_over_va),
                         "depth below launch height (m)", "downward speed (m/s)");
  v.series.push_back(curve("speed", depth, speed, palette_colour(0)));
  out.line_plots.push_back(v);
}

void wall_outputs(const RunDirectory& run, double impact, const ArrivalSettings& settings, AnalysisOutput& out) {
  if (!run.wall) {
    out.note("wall force skipped: no wall.csv");
    return;
  }
  const RunParameters& p = run.parameters;
  const std::vector<double>& time = run.wall->column("time");
  std::vector<double> load = run.wall->column(vertical_force_column(p.dimension));
  for (double& f : load) f = -f;  // the grains push the wall down: report that push as positive
  out.table("wall_force.csv", {"time_s", "wall_load_N"}, {time, load});

  LinePlot w =
      line_plot("wall_force.png", format("Force on the bottom wall and on the intruder, V0/V_a = %.4g", p.v0_over_va),
                "time (s)", "force (N)");
  w.series.push_back(curve("wall load (downward push)", time, load, palette_colour(0)));
  w.series.push_back(curve("intruder force (upward)", run.intruder.time, run.intruder.force, palette_colour(1)));
  out.line_plots.push_back(w);

  Arrival a;
  try {
    a = detect_arrival(time, load, impact, settings);
  } catch (const std::invalid_argument& e) {
    out.note(std::string("wall arrival skipped: ") + e.what());
    return;
  }
  // Distance the front travels: from the bed surface under the intruder down to the wall
  // at height 0; the intruder is launched launch_gap above that surface.
  // (placed explicitly, the gap is not known: the intruder's bottom at its first recorded contact)
  std::size_t touch = 0;
  while (touch + 1 < run.intruder.force.size() && run.intruder.force[touch] == 0.0) ++touch;
  const double bed_height = std::isnan(p.launch_gap) ? run.intruder.height[touch] - p.intruder_diameter / 2
                                                     : run.intruder.height[0] - p.intruder_diameter / 2 - p.launch_gap;
  const double travel = a.time ? *a.time - impact : NAN;
  const double speed = a.time && travel > 0 ? bed_height / travel : NAN;
  // The study compares with V_a = sqrt(k_n/m_g) (m_g per unit area); the wave speed of a
  // grain chain scales as D_p sqrt(k_n/m) (crater info prints both).
  const double grain_wave_speed = p.grain_speed;
  out.table("wall_arrival.csv",
            {"impact_time_s", "arrival_time_s", "travel_time_s", "baseline_N", "baseline_sigma_N", "threshold_N",
             "noise_sigmas", "bed_height_m", "propagation_speed_m_per_s", "v_a_m_per_s", "speed_over_va",
             "grain_wave_speed_m_per_s", "speed_over_grain_wave_speed"},
            {{impact},
             {a.time ? *a.time : NAN},
             {travel},
             {a.baseline},
             {a.baseline_sigma},
             {a.threshold},
             {settings.noise_sigmas},
             {bed_height},
             {speed},
             {p.v_a},
             {speed / p.v_a},
             {grain_wave_speed},
             {speed / grain_wave_speed}});
  if (a.time)
    out.note(
        format("wall: first disturbance at t = %.6g s (%.4g s after impact, > %.3g sigma of a %zu-sample "
               "baseline); bed height %.4g m gives %.5g m/s = %.4g V_a",
               *a.time, travel, settings.noise_sigmas, a.baseline_samples, bed_height, speed, speed / p.v_a));
  else
    out.note("wall: no departure from the pre-impact baseline detected");
}

void energy_outputs(const RunDirectory& run, AnalysisOutput& out) {
  if (!run.energy) {
    out.note("energy budget skipped: no energy.csv");
    return;
  }
  const EnergyBudget b = energy_budget(*run.energy);
  std::vector<std::string> names = {"time_s"};
  std::vector<std::vector<double>> columns = {b.time};
  for (std::size_t k = 0; k < energy_channels().size(); ++k) {
    names.push_back(energy_channels()[k] + "_J");
    columns.push_back(b.channels[k]);
  }
  names.insert(names.end(), {"total_J", "closure"});
  columns.push_back(b.total);
  columns.push_back(b.closure);
  out.table("energy_budget.csv", names, columns);
  out.note(
      format("energy: max |closure| = %.3g (total vs initial %.6g J); energy.csv total column differs from "
             "the channel sum by at most %.3g J",
             b.max_abs_closure, b.total[0], b.max_total_column_mismatch));

  LinePlot e = line_plot("energy_budget.png", "Energy budget", "time (s)", "energy (J)");
  for (std::size_t k = 0; k < energy_channels().size(); ++k)
    e.series.push_back(curve(energy_channels()[k], b.time, b.channels[k], palette_colour(k)));
  e.series.push_back(curve("total", b.time, b.total, {0, 0, 0}));
  out.line_plots.push_back(e);

  LinePlot c =
      line_plot("energy_closure.png", "Energy closure (total - initial) / |initial|", "time (s)", "closure (-)");
  c.series.push_back(curve("closure", b.time, b.closure, palette_colour(0)));
  out.line_plots.push_back(c);
}

}  // namespace

AnalysisOutput analyze_run(const RunDirectory& run, const AnalysisOptions& options, const FrameOpener& open_frames) {
  AnalysisOutput out;
  out.directory = (std::filesystem::path(run.path) / "plots").string();
  std::filesystem::create_directories(out.directory);
  // a run a guard stopped is analysed as far as it got, and says so first
  if (!run.failed.empty()) out.note("run stopped early (FAILED: a guard, a failed output or an interruption): " + run.failed);
  const double impact = impact_time(run.intruder, run.parameters, run.path + "/intruder.csv");
  intruder_outputs(run, impact, out);
  wall_outputs(run, impact, options.arrival, out);
  energy_outputs(run, out);
  std::string why_not;
  std::unique_ptr<SnapshotSource> frames = open_frames ? open_frames(run.path, why_not) : nullptr;
  if (frames) {
    try {
      analyze_frames(*frames, run, impact, options.bins, options.map_cells, out);
    } catch (const std::exception& e) {  // a damaged frame: the tables above still stand
      out.note(std::string("anisotropy and dissipation map stopped: ") + e.what());
    }
  } else {
    out.note("anisotropy and dissipation map skipped: " + (open_frames ? why_not : std::string("no frame reader")));
  }
  return out;
}

}  // namespace crater::analysis
