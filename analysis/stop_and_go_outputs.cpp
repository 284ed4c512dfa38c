// Per run: the stop-and-go spells (analysis/stop_and_go.hpp) into stop_and_go.csv, their
// count into stop_and_go_summary.csv, and stop_and_go.png.
#include <algorithm>
#include <cmath>

#include "analysis/intruder_motion.hpp"
#include "analysis/run_outputs.hpp"
#include "analysis/stop_and_go.hpp"

namespace crater::analysis {

void stop_and_go_outputs(const RunDirectory& run, double impact, const AnalysisOptions& options, AnalysisOutput& out) {
  const IntruderTrack& tr = run.intruder;
  const RunParameters& p = run.parameters;
  const double weight = p.intruder_mass * p.gravity;
  if (!(weight > 0)) {
    out.note("stop and go skipped: no gravity, the intruder has no weight to fall below");
    return;
  }
  const double min_speed = options.stop_go_speed_fraction * p.v0;
  const std::vector<double> depth = intruder_depth(tr);
  const std::vector<Spell> spells =
      stop_and_go_spells(tr.time, depth, tr.velocity, tr.force, weight, min_speed, impact);
  // depth below the surface: the intruder's bottom starts launch_gap above it (NaN when placed explicitly)
  const double gap = p.launch_gap;
  std::vector<double> number, t0, t1, dur, z0, z1, s0, s1, low, closed;
  double total = 0;
  for (std::size_t k = 0; k < spells.size(); ++k) {
    const Spell& s = spells[k];
    number.push_back(static_cast<double>(k + 1));
    t0.push_back(s.start_time);
    t1.push_back(s.end_time);
    dur.push_back(s.duration);
    z0.push_back(s.start_depth);
    z1.push_back(s.end_depth);
    s0.push_back(s.start_depth - gap);
    s1.push_back(s.end_depth - gap);
    low.push_back(s.lowest_force);
    closed.push_back(s.ends_in_record ? 1.0 : 0.0);
    total += s.duration;
  }
  out.table("stop_and_go.csv",
            {"spell", "start_time_s", "end_time_s", "duration_s", "start_depth_m", "end_depth_m",
             "start_depth_below_surface_m", "end_depth_below_surface_m", "lowest_force_N", "ends_in_record"},
            {number, t0, t1, dur, z0, z1, s0, s1, low, closed});
  out.table("stop_and_go_summary.csv",
            {"v0_over_va", "bed_seed", "spells", "total_duration_s", "weight_N", "min_speed_m_per_s",
             "first_start_depth_m", "last_end_depth_m"},
            {{p.v0_over_va},
             {p.bed_seed},
             {static_cast<double>(spells.size())},
             {total},
             {weight},
             {min_speed},
             {spells.empty() ? NAN : spells.front().start_depth},
             {spells.empty() ? NAN : spells.back().end_depth}});
  if (spells.empty())
    out.note(
        format("stop and go: no spell with the contact force below the weight m g = %.4g N while moving down "
               "faster than %.3g m/s",
               weight, min_speed));
  else
    out.note(
        format("stop and go: %zu spell%s with the contact force below the weight m g = %.4g N while moving down "
               "faster than %.3g m/s, %.4g s in all, from depth %.4g m to %.4g m (below the launch height)",
               spells.size(), spells.size() == 1 ? "" : "s", weight, min_speed, total, spells.front().start_depth,
               spells.back().end_depth));

  LinePlot plot =
      line_plot("stop_and_go.png", format("Stop and go, V0/V_a = %.4g: contact force against depth", p.v0_over_va),
                "depth below launch height (m)", "intruder force (N)");
  plot.series.push_back(curve("intruder force", depth, tr.force, palette_colour(0)));
  if (!depth.empty())
    plot.series.push_back(
        curve(format("weight m g = %.3g N", weight),
              {*std::min_element(depth.begin(), depth.end()), *std::max_element(depth.begin(), depth.end())},
              {weight, weight}, palette_colour(1)));
  if (!spells.empty())
    plot.series.push_back(markers(format("%zu spells (start)", spells.size()), z0,
                                  std::vector<double>(z0.size(), weight), palette_colour(2)));
  out.line_plots.push_back(plot);
}

}  // namespace crater::analysis
