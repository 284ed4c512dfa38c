#include "analysis/frame_analysis.hpp"

#include <algorithm>
#include <cmath>

#include "analysis/bottom_displacement.hpp"
#include "analysis/cross_correlation.hpp"
#include "analysis/dissipation_map.hpp"
#include "analysis/intruder_window.hpp"
#include "analysis/sign_phases.hpp"
#include "analysis/time_series.hpp"

namespace crater::analysis {
namespace {

// Fewer contacts than this leave most of the 36 (2D) orientation bins empty: the window's
// a_n is then not measured (NaN) rather than measured on a handful of contacts.
constexpr std::size_t kMinWindowContacts = 10;

// One pass over the frames: the anisotropy (bed and window) and the bottom layers' mean
// vertical displacement.
struct FrameSeries {
  AnisotropySeries anisotropy;
  BottomDisplacementSeries bottom;
  std::string bottom_skipped;  // why the bottom displacement is missing, if it is
};

FrameSeries frame_series(const SnapshotSource& frames, double impact, const OrientationBins& bins,
                         double window_distance, double layer_height) {
  FrameSeries out;
  AnisotropySeries& s = out.anisotropy;
  BottomDisplacementSeries& b = out.bottom;
  Snapshot reference;  // the last frame at or before the impact, when frames carry no displacement field
  bool have_reference = false;
  for (std::size_t f = 0; f < frames.frame_count(); ++f) {
    const Snapshot frame = frames.read(f);
    // bottom layers
    try {
      if (frame.displacement.size() == 3 * frame.particle_count() && frame.particle_count() > 0) {
        const LayerDisplacement u = bottom_layer_displacement(frame, layer_height);
        b.time.push_back(frame.time);
        b.mean.push_back(u.mean);
        b.grains.push_back(static_cast<double>(u.grains));
      } else if (frame.time <= impact) {
        reference = frame;
        have_reference = true;
      } else if (have_reference) {
        const LayerDisplacement u = bottom_layer_displacement(frame, reference, layer_height);
        b.engine_reference = false;
        b.reference_time = reference.time;
        b.time.push_back(frame.time);
        b.mean.push_back(u.mean);
        b.grains.push_back(static_cast<double>(u.grains));
      } else if (out.bottom_skipped.empty()) {
        out.bottom_skipped = "the frames carry no displacement field and none lies at or before the impact";
      }
    } catch (const std::invalid_argument& e) {
      if (out.bottom_skipped.empty()) out.bottom_skipped = e.what();
    }
    // anisotropy, bed-wide
    const auto contacts = grain_contact_forces(frame);
    if (contacts.empty()) {
      ++s.frames_without_contacts;
      continue;
    }
    Anisotropy a;
    try {
      a = force_anisotropy(contacts, frame.dimension, bins);
    } catch (const std::invalid_argument&) {
      ++s.frames_without_contacts;  // contacts present but all forces zero
      continue;
    }
    s.time.push_back(frame.time);
    s.a_n.push_back(a.a_n);
    s.theta_f_deg.push_back(a.theta_f_deg);
    s.contacts.push_back(static_cast<double>(a.contacts));
    // and in the window around the intruder
    double wa = NAN, wt = NAN, wc = 0, wg = 0;
    try {
      const std::vector<char> near = grains_near_intruder(frame, window_distance);
      wg = static_cast<double>(std::count(near.begin(), near.end(), 1));
      const auto local = grain_contact_forces(frame, near);
      wc = static_cast<double>(local.size());
      if (local.size() >= kMinWindowContacts) {
        const Anisotropy w = force_anisotropy(local, frame.dimension, bins);
        wa = w.a_n;
        wt = w.theta_f_deg;
      }
    } catch (const std::invalid_argument&) {  // no intruder in the frame, or no force in the window
    }
    s.window_a_n.push_back(wa);
    s.window_theta_f_deg.push_back(wt);
    s.window_contacts.push_back(wc);
    s.window_grains.push_back(wg);
  }
  if (b.time.empty() && out.bottom_skipped.empty()) out.bottom_skipped = "no frame after the impact";
  return out;
}

// Lead or lag of the intruder force behind a(t): the frames in [impact, impact + window]
// put on a uniform grid at their median spacing; lags up to a quarter of that grid either way.
std::optional<LaggedCorrelation> force_lag_behind(const std::vector<double>& time, const std::vector<double>& a,
                                                  const RunDirectory& run, double impact, double window, double& dt) {
  std::vector<double> t, y;
  for (std::size_t i = 0; i < time.size(); ++i)
    if (time[i] >= impact && time[i] <= impact + window && !std::isnan(a[i])) {
      t.push_back(time[i]);
      y.push_back(a[i]);
    }
  if (t.size() < 8) return std::nullopt;
  dt = median_spacing(t);
  if (!(dt > 0)) return std::nullopt;
  const std::size_t n = static_cast<std::size_t>((t.back() - t.front()) / dt) + 1;
  const std::vector<double> ua = resample(t, y, t.front(), dt, n);
  const std::vector<double> uf = resample(run.intruder.time, run.intruder.force, t.front(), dt, n);
  const long max_lag = static_cast<long>(n / 4);
  try {
    return best_lag(ua, uf, dt, -max_lag, max_lag, n / 2);
  } catch (const std::invalid_argument&) {
    return std::nullopt;
  }
}

void anisotropy_outputs(const AnisotropySeries& s, const RunDirectory& run, double impact,
                        const AnalysisOptions& options, AnalysisOutput& out) {
  const RunParameters& p = run.parameters;
  const double window_dp = options.window_dp, lag_window = options.lag_window_tcol * p.t_col;
  std::vector<double> force(s.time.size());
  for (std::size_t i = 0; i < s.time.size(); ++i)
    force[i] = interpolate(run.intruder.time, run.intruder.force, s.time[i]);
  out.table("anisotropy.csv",
            {"time_s", "a_n", "theta_f_deg", "grain_contacts", "intruder_force_N", "window_a_n", "window_theta_f_deg",
             "window_grain_contacts", "window_grains"},
            {s.time, s.a_n, s.theta_f_deg, s.contacts, force, s.window_a_n, s.window_theta_f_deg, s.window_contacts,
             s.window_grains});

  // Peaks after the impact: the study compares the rise of a_n with the intruder force.
  std::vector<double> t_after, a_after;
  for (std::size_t i = 0; i < s.time.size(); ++i)
    if (s.time[i] >= impact) {
      t_after.push_back(s.time[i]);
      a_after.push_back(s.a_n[i]);
    }
  if (!t_after.empty()) {
    const Peak a_peak = find_peak(t_after, a_after);
    const Peak f_peak = find_peak(run.intruder.time, run.intruder.force);
    const double lag = f_peak.time - a_peak.time;
    out.table("anisotropy_peaks.csv", {"a_n_peak", "a_n_peak_time_s", "force_peak_N", "force_peak_time_s", "lag_s"},
              {{a_peak.value}, {a_peak.time}, {f_peak.value}, {f_peak.time}, {lag}});
    out.note(
        format("anisotropy: a_n peaks at %.4g (t = %.6g s), intruder force at t = %.6g s: force lags by %.4g s "
               "(frame spacing limits this to +-%.3g s)",
               a_peak.value, a_peak.time, f_peak.time, lag,
               s.time.size() > 1 ? (s.time.back() - s.time.front()) / (s.time.size() - 1) : 0.0));
  } else {
    out.note("anisotropy: no frame after the impact; peak lag not measured");
  }

  // Cross-correlation: how far the intruder force follows a_n (bed-wide and in the window).
  double dt_bed = NAN, dt_window = NAN;
  const auto bed = force_lag_behind(s.time, s.a_n, run, impact, lag_window, dt_bed);
  const auto window = force_lag_behind(s.time, s.window_a_n, run, impact, lag_window, dt_window);
  if (bed || window) {
    auto col = [&](const std::optional<LaggedCorrelation>& c, double LaggedCorrelation::*field) {
      return std::vector<double>{c ? (*c).*field : NAN};
    };
    out.table(
        "anisotropy_cross_correlation.csv",
        {"v0_over_va", "b_study", "bed_seed", "t_col_s", "window_dp", "lag_window_s", "frame_interval_s", "bed_lag_s",
         "bed_lag_over_tcol", "bed_correlation", "bed_zero_lag_correlation", "window_lag_s", "window_lag_over_tcol",
         "window_correlation", "window_zero_lag_correlation", "bed_lag_at_range_edge", "window_lag_at_range_edge"},
        {{p.v0_over_va},
         {p.b_study},
         {p.bed_seed},
         {p.t_col},
         {window_dp},
         {lag_window},
         {bed ? dt_bed : dt_window},
         col(bed, &LaggedCorrelation::lag_time),
         {bed ? bed->lag_time / p.t_col : NAN},
         col(bed, &LaggedCorrelation::correlation),
         col(bed, &LaggedCorrelation::zero_lag_correlation),
         col(window, &LaggedCorrelation::lag_time),
         {window ? window->lag_time / p.t_col : NAN},
         col(window, &LaggedCorrelation::correlation),
         col(window, &LaggedCorrelation::zero_lag_correlation),
         {bed ? double(bed->at_range_edge) : NAN},
         {window ? double(window->at_range_edge) : NAN}});
    auto describe = [&](const char* what, const std::optional<LaggedCorrelation>& c) {
      return c ? format("%s: the force follows a_n by %.4g s = %.3g t_col (r = %.3f; %.3f at zero lag)%s", what,
                        c->lag_time, c->lag_time / p.t_col, c->correlation, c->zero_lag_correlation,
                        c->at_range_edge ? " at the edge of the lag range (a quarter of the window)" : "")
               : format("%s: too few frames with contacts", what);
    };
    out.note(format("anisotropy cross-correlation with the intruder force over the first %.4g s (%.3g t_col) after "
                    "the impact, ",
                    lag_window, options.lag_window_tcol) +
             describe("bed", bed) + "; " + describe(format("window of %.3g D_p", window_dp).c_str(), window));
  } else {
    out.note(
        format("anisotropy cross-correlation skipped: fewer than 8 frames with contacts in the first %.4g s "
               "(%.3g t_col) after the impact",
               lag_window, options.lag_window_tcol));
  }

  LinePlot plot =
      line_plot("anisotropy.png", "Normal-force anisotropy and intruder force", "time (s)", "intruder force F_y (N)");
  plot.y_right_label = "anisotropy a_n (-)";
  if (p.dimension == 3) plot.y_label = "intruder force F_z (N)";
  plot.series.push_back(curve("intruder force", run.intruder.time, run.intruder.force, palette_colour(0)));
  plot.series.push_back(curve("a_n", s.time, s.a_n, palette_colour(1), true));
  std::vector<double> wt, wa, wd;
  for (std::size_t i = 0; i < s.time.size(); ++i)
    if (!std::isnan(s.window_a_n[i])) {
      wt.push_back(s.time[i]);
      wa.push_back(s.window_a_n[i]);
      wd.push_back(s.window_theta_f_deg[i]);
    }
  if (!wt.empty())
    plot.series.push_back(
        curve(format("a_n within %.3g D_p of the intruder", window_dp), wt, wa, palette_colour(3), true));
  out.line_plots.push_back(plot);

  LinePlot d = line_plot("anisotropy_direction.png", "Principal direction of the normal-force network", "time (s)",
                         "theta_f (degrees above horizontal)");
  d.series.push_back(curve("theta_f", s.time, s.theta_f_deg, palette_colour(2)));
  if (!wt.empty())
    d.series.push_back(curve(format("theta_f within %.3g D_p of the intruder", window_dp), wt, wd, palette_colour(4)));
  out.line_plots.push_back(d);
}

void bottom_outputs(const BottomDisplacementSeries& b, const RunDirectory& run, const AnalysisOptions& options,
                    AnalysisOutput& out) {
  const RunParameters& p = run.parameters;
  double largest = 0;
  for (double u : b.mean) largest = std::max(largest, std::fabs(u));
  const double epsilon = options.reversal_threshold_dp * p.d_p;
  const SignPhases ph = sign_phases(b.time, b.mean, epsilon);
  std::vector<double> over(b.mean.size()), state(ph.state.begin(), ph.state.end());
  for (std::size_t i = 0; i < over.size(); ++i) over[i] = b.mean[i] / p.d_p;
  out.table("bottom_displacement.csv",
            {"time_s", "mean_vertical_displacement_m", "mean_vertical_displacement_over_dp", "state", "grains"},
            {b.time, b.mean, over, state, b.grains});
  const double layer = options.bottom_layers_dp * p.d_p;
  out.table(
      "bottom_displacement_cycles.csv",
      {"v0_over_va", "bed_seed", "layer_height_m", "layer_height_over_dp", "grains", "engine_reference",
       "reference_time_s", "largest_abs_displacement_m", "threshold_m", "threshold_over_dp", "compression_phases",
       "decompression_phases", "reversals", "cycles", "first_phase", "first_phase_time_s", "first_reversal_time_s"},
      {{p.v0_over_va},
       {p.bed_seed},
       {layer},
       {options.bottom_layers_dp},
       {b.grains.empty() ? 0.0 : b.grains.front()},
       {b.engine_reference ? 1.0 : 0.0},
       {b.engine_reference ? NAN : b.reference_time},
       {largest},
       {epsilon},
       {epsilon / p.d_p},
       {static_cast<double>(ph.negative_phases)},
       {static_cast<double>(ph.positive_phases)},
       {static_cast<double>(ph.reversals)},
       {static_cast<double>(ph.cycles)},
       {static_cast<double>(ph.first_state)},
       {ph.first_decided_time},
       {ph.reversal_times.empty() ? NAN : ph.reversal_times.front()}});
  out.note(
      format("bottom layers (%.3g D_p above the wall, %.0f grains): mean vertical displacement up to %.4g m "
             "(%.4g D_p); with a hysteresis of +-%.3g D_p (%.3g m) it starts %s at %.6g s; reversals: %zu, "
             "compression phases: %zu, decompression phases: %zu, cycles: %zu",
             options.bottom_layers_dp, b.grains.empty() ? 0.0 : b.grains.front(), largest, largest / p.d_p,
             options.reversal_threshold_dp, epsilon,
             ph.first_state < 0   ? "downward (compression)"
             : ph.first_state > 0 ? "upward"
                                  : "undecided",
             ph.first_decided_time, ph.reversals, ph.negative_phases, ph.positive_phases, ph.cycles));
  LinePlot plot = line_plot(
      "bottom_displacement.png",
      format("Mean vertical displacement of the grains within %.3g D_p of the bottom wall", options.bottom_layers_dp),
      "time (s)", "mean vertical displacement (D_p)");
  plot.series.push_back(curve("bottom layers", b.time, over, palette_colour(0)));
  if (!b.time.empty()) {
    const std::vector<double> ends = {b.time.front(), b.time.back()};
    plot.series.push_back(curve(format("hysteresis +%.3g D_p", epsilon / p.d_p), ends,
                                {epsilon / p.d_p, epsilon / p.d_p}, palette_colour(1)));
    plot.series.push_back(curve(format("hysteresis -%.3g D_p", epsilon / p.d_p), ends,
                                {-epsilon / p.d_p, -epsilon / p.d_p}, palette_colour(1)));
  }
  out.line_plots.push_back(plot);
}

void dissipation_outputs(const SnapshotSource& frames, std::size_t map_cells, AnalysisOutput& out) {
  // The last frame carries the running totals, hence the whole run's dissipation.
  for (std::size_t f = frames.frame_count(); f-- > 0;) {
    const Snapshot frame = frames.read(f);
    if (frame.dissipated.size() != frame.particle_count() || frame.particle_count() == 0) continue;
    const DissipationMap m = dissipation_map(frame, map_cells);
    std::vector<double> xc, hc, e, density;
    const double cell = (m.x_hi - m.x_lo) / m.nx;
    for (std::size_t ih = 0; ih < m.nh; ++ih)
      for (std::size_t ix = 0; ix < m.nx; ++ix) {
        xc.push_back(m.x_lo + (ix + 0.5) * cell);
        hc.push_back(m.h_lo + (ih + 0.5) * cell);
        e.push_back(m.energy[ih * m.nx + ix]);
        density.push_back(m.energy[ih * m.nx + ix] / m.cell_measure);
      }
    const bool three_d = frame.dimension == 3;
    out.table("dissipation_map.csv",
              {"x_m", "height_m", "dissipated_J",
               three_d ? "dissipated_per_volume_J_per_m3" : "dissipated_per_area_J_per_m2"},
              {xc, hc, e, density});
    out.note(format("dissipation map: frame at t = %.6g s, %zu x %zu cells of %.4g m, %.6g J dissipated in the bed",
                    frame.time, m.nx, m.nh, cell, m.total));
    HeatMap h;
    h.file = "dissipation_map.png";
    h.title = "Energy dissipated per cell (J), whole run";
    h.x_label = "x (m)";
    h.y_label = three_d ? "z (m)" : "y (m)";
    h.value_label = "dissipated (J)";
    h.nx = m.nx;
    h.ny = m.nh;
    h.x_lo = m.x_lo;
    h.x_hi = m.x_hi;
    h.y_lo = m.h_lo;
    h.y_hi = m.h_hi;
    h.values = m.energy;
    out.heat_maps.push_back(h);
    return;
  }
  out.note("dissipation map skipped: no frame carries per-grain dissipation (scene output did not ask for it)");
}

}  // namespace

void analyze_frames(const SnapshotSource& frames, const RunDirectory& run, double impact,
                    const AnalysisOptions& options, AnalysisOutput& out) {
  const double d_p = run.parameters.d_p;
  const FrameSeries fs =
      frame_series(frames, impact, options.bins, options.window_dp * d_p, options.bottom_layers_dp * d_p);
  const AnisotropySeries& s = fs.anisotropy;
  if (s.time.empty()) {
    out.note(format("anisotropy skipped: none of the %zu frames carries grain-grain contacts", frames.frame_count()));
  } else {
    if (s.frames_without_contacts)
      out.note(format("anisotropy: %zu frames without contacts left out", s.frames_without_contacts));
    anisotropy_outputs(s, run, impact, options, out);
  }
  if (fs.bottom.time.empty())
    out.note("bottom displacement skipped: " + fs.bottom_skipped);
  else
    bottom_outputs(fs.bottom, run, options, out);
  dissipation_outputs(frames, options.map_cells, out);
}

}  // namespace crater::analysis
