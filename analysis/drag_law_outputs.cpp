// Per sweep: the drag-law test (analysis/drag_law_test.hpp) on depths past every run's
// peak transient (analysis/peak_transient.hpp), with the verdict recomputed leaving each
// run out (analysis/drag_law_leave_one_out.hpp).
#include <algorithm>
#include <cmath>

#include "analysis/drag_law_leave_one_out.hpp"
#include "analysis/drag_law_test.hpp"
#include "analysis/intruder_motion.hpp"
#include "analysis/peak_transient.hpp"
#include "analysis/sweep_outputs.hpp"

namespace crater::analysis {

void drag_law_outputs(const std::vector<RunDirectory>& runs, const AnalysisOptions& options, AnalysisOutput& out) {
  std::vector<Trajectory> tracks;
  std::vector<PeakTransient> transients;
  for (const auto& run : runs) {
    tracks.push_back(
        {run.parameters.v0_over_va, run.intruder.time, intruder_depth(run.intruder), run.intruder.velocity});
    PeakTransient t;
    try {
      t = peak_transient(tracks.back(), run.parameters.gravity, options.smoothing_half_width,
                         options.transient_fraction);
    } catch (const std::invalid_argument&) {  // < 3 samples: no transient measured, the run gives no point
    }
    transients.push_back(t);
  }
  {
    std::vector<double> v, seed, pt, pa, ended, et, ed, fd;
    for (std::size_t r = 0; r < runs.size(); ++r) {
      const PeakTransient& t = transients[r];
      v.push_back(runs[r].parameters.v0_over_va);
      seed.push_back(runs[r].parameters.bed_seed);
      pt.push_back(t.peak_time);
      pa.push_back(t.peak_a_plus_g);
      ended.push_back(t.ended ? 1.0 : 0.0);
      et.push_back(t.end_time);
      ed.push_back(t.end_depth);
      fd.push_back(t.final_depth);
    }
    out.table("drag_law_transients.csv",
              {"v0_over_va", "bed_seed", "peak_time_s", "peak_a_plus_g_m_per_s2", "transient_ended",
               "transient_end_time_s", "transient_depth_m", "final_depth_m"},
              {v, seed, pt, pa, ended, et, ed, fd});
  }
  std::vector<double> depths = options.depths;
  if (depths.empty()) {
    depths = depths_past_transients(transients, options.depth_count);
    if (depths.empty()) {
      out.note(
          format("drag-law test skipped: no depth lies past every run's peak transient (a + g below %.3g of "
                 "its peak; drag_law_transients.csv) and within every run's reach",
                 options.transient_fraction));
      return;
    }
  }
  std::vector<DragLawPoint> points;
  std::size_t dropped = 0;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    for (auto p : sample_at_depths(tracks[r], depths, runs[r].parameters.gravity, options.smoothing_half_width)) {
      if (!transients[r].ended || !(p.depth > transients[r].end_depth)) {
        ++dropped;  // reached during the run's transient
        continue;
      }
      p.run = r;
      points.push_back(p);
    }
  }
  if (dropped)
    out.note(format("drag law: %zu points left out, reached before their run's peak transient was over", dropped));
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

  const LeaveOneOutCheck check = leave_one_run_out(points, t.parallel, t.significance);
  {
    std::vector<double> v, seed, tested, pv, par, agree;
    for (const auto& r : check.runs) {
      v.push_back(r.label);
      seed.push_back(runs[r.run].parameters.bed_seed);
      tested.push_back(r.tested ? 1.0 : 0.0);
      pv.push_back(r.tested ? r.p_value : NAN);
      par.push_back(r.tested ? (r.parallel ? 1.0 : 0.0) : NAN);
      agree.push_back(r.agrees ? 1.0 : 0.0);
    }
    out.table("drag_law_leave_one_out.csv",
              {"left_out_v0_over_va", "left_out_bed_seed", "tested", "p_value", "parallel", "agrees"},
              {v, seed, tested, pv, par, agree});
  }
  out.text_table(
      "drag_law_test.csv",
      {"depths", "points", "common_slope_per_m", "f_statistic", "dof1", "dof2", "p_value", "significance", "parallel",
       "verdict", "transient_fraction", "leave_one_out_runs", "leave_one_out_tested", "leave_one_out_agreeing"},
      {{format("%zu", t.lines.size()), format("%zu", t.points.size()), format("%.17g", t.common_slope),
        format("%.17g", t.f_statistic), format("%g", t.dof1), format("%g", t.dof2), format("%.17g", t.p_value),
        format("%g", t.significance), t.parallel ? "yes" : "no", t.verdict, format("%g", options.transient_fraction),
        format("%zu", check.runs.size()), format("%zu", check.tested), format("%zu", check.agreeing)}});
  out.note("drag law: " + t.verdict);
  out.note(
      format("drag law, leaving one run out: %zu of %zu recomputed verdicts agree with it (%zu of the %zu runs "
             "could not be left out and still leave 2 depths with 3 runs)",
             check.agreeing, check.tested, check.runs.size() - check.tested, check.runs.size()));
  out.line_plots.push_back(plot);
}

}  // namespace crater::analysis
