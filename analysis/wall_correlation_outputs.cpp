// Per run: the wall force against the intruder force. Both on one uniform grid from the
// impact on; the slow trend (a running mean over a stated window) removed; the
// correlation of the fluctuations at zero lag and at the lag that maximises it; the
// pulses of each, paired intruder -> wall; propagation speeds from the lag and from the
// pulse pairs, in m/s and in D_p sqrt(k_n/m); pulse amplitudes against depth.
#include <algorithm>
#include <cmath>

#include "analysis/cross_correlation.hpp"
#include "analysis/force_pulses.hpp"
#include "analysis/intruder_motion.hpp"
#include "analysis/run_outputs.hpp"
#include "analysis/statistics.hpp"
#include "analysis/time_series.hpp"

namespace crater::analysis {
namespace {

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

}  // namespace

void wall_correlation_outputs(const RunDirectory& run, double impact, const std::optional<FrontFlight>& flight,
                              const AnalysisOptions& options, AnalysisOutput& out) {
  if (!run.wall) {
    out.note("wall against intruder force skipped: no wall.csv");
    return;
  }
  const IntruderTrack& tr = run.intruder;
  const RunParameters& p = run.parameters;
  const std::vector<double>& wall_time = run.wall->column("time");
  const double dt = median_spacing(tr.time);
  const double t_end = std::min(tr.time.back(), wall_time.back());
  const std::size_t n = t_end > impact ? static_cast<std::size_t>((t_end - impact) / dt) + 1 : 0;
  const double window = options.detrend_window_tcol * p.t_col;  // s, full width of the running mean
  const std::size_t half = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(window / dt / 2)));
  if (n < 4 * half + 4) {
    out.note(
        format("wall against intruder force skipped: %zu samples after the impact, fewer than twice the "
               "detrending window (%.4g s = %.3g t_col)",
               n, window, options.detrend_window_tcol));
    return;
  }
  std::vector<double> grid(n);
  for (std::size_t k = 0; k < n; ++k) grid[k] = impact + k * dt;
  const std::vector<double> force = resample(tr.time, tr.force, impact, dt, n);
  const std::vector<double> load = resample(wall_time, wall_load(run), impact, dt, n);
  const std::vector<double> bottom = resample(tr.time, intruder_bottom_height(run), impact, dt, n);
  const std::vector<double> depth = resample(tr.time, intruder_depth(tr), impact, dt, n);
  const std::vector<double> df = detrended(force, half), dw = detrended(load, half);
  out.table("force_fluctuations.csv",
            {"time_s", "intruder_force_N", "wall_load_N", "intruder_fluctuation_N", "wall_fluctuation_N"},
            {grid, force, load, df, dw});

  // The wall follows the intruder: lags 0 .. 3 flight times (half the record at most).
  long max_lag = static_cast<long>(n / 2);
  if (flight) max_lag = std::min(max_lag, static_cast<long>(std::ceil(3 * flight->travel_time / dt)));
  LaggedCorrelation c;
  try {
    c = best_lag(df, dw, dt, 0, std::max(max_lag, 1L), n / 2);
  } catch (const std::invalid_argument& e) {
    out.note(std::string("wall against intruder force skipped: ") + e.what());
    return;
  }
  double mean_bottom = 0;
  for (std::size_t k = 0; k < n; ++k) mean_bottom += bottom[k] / n;
  const double lag_speed = c.lag > 0 ? mean_bottom / c.lag_time : NAN;

  // Pulses, and their pairing at the expected delay h_b(t)/c (c: the time of flight's
  // speed, else the lag's), within 20% of it (and at least one sample).
  const double sigma_f = mean_interval(df).sd, sigma_w = mean_interval(dw).sd;
  const std::vector<Pulse> fp = detect_pulses(grid, df, options.pulse_sigmas * sigma_f);
  const std::vector<Pulse> wp = detect_pulses(grid, dw, options.pulse_sigmas * sigma_w);
  const double pair_speed = flight ? flight->speed : lag_speed;
  std::vector<PulsePair> pairs;
  if (pair_speed > 0) {
    auto delay = [&](double t) { return interpolate(grid, bottom, t) / pair_speed; };
    pairs = pair_pulses(fp, wp, delay, [&](double t) { return std::max(0.2 * delay(t), dt); });
  }
  const std::size_t np = fp.size();
  std::vector<double> pt(np), ps(np), pz(np), pzs(np), ph(np), pa(np), wt(np, NAN), wa(np, NAN), pd(np, NAN),
      pv(np, NAN);
  for (std::size_t k = 0; k < np; ++k) {
    pt[k] = fp[k].time;
    ps[k] = fp[k].time - impact;
    pz[k] = depth[fp[k].index];
    pzs[k] = pz[k] - p.launch_gap;
    ph[k] = bottom[fp[k].index];
    pa[k] = fp[k].amplitude;
  }
  std::vector<double> matched_f, matched_w, speeds;
  for (const auto& pr : pairs) {
    wt[pr.source] = wp[pr.response].time;
    wa[pr.source] = wp[pr.response].amplitude;
    pd[pr.source] = pr.delay;
    pv[pr.source] = pr.delay > 0 ? ph[pr.source] / pr.delay : NAN;
    matched_f.push_back(pa[pr.source]);
    matched_w.push_back(wa[pr.source]);
    if (pr.delay > 0) speeds.push_back(pv[pr.source]);
  }
  out.table("force_pulses.csv",
            {"time_s", "time_since_impact_s", "depth_m", "depth_below_surface_m", "bottom_height_m",
             "intruder_amplitude_N", "wall_time_s", "wall_amplitude_N", "delay_s", "speed_m_per_s"},
            {pt, ps, pz, pzs, ph, pa, wt, wa, pd, pv});
  const double pulse_r = matched_f.size() >= 3 ? pearson_correlation(matched_f, matched_w) : NAN;
  const double pulse_speed = median(speeds);
  const double ws = p.grain_speed;
  out.table("wall_intruder_correlation.csv",
            {"v0_over_va",
             "bed_seed",
             "samples",
             "sample_interval_s",
             "detrend_window_s",
             "detrend_window_over_tcol",
             "zero_lag_correlation",
             "best_lag_correlation",
             "best_lag_s",
             "best_lag_over_tcol",
             "mean_bottom_height_m",
             "lag_speed_m_per_s",
             "lag_speed_over_grain_wave_speed",
             "lag_speed_over_va",
             "pulse_sigmas",
             "intruder_pulses",
             "wall_pulses",
             "paired_pulses",
             "pulse_amplitude_correlation",
             "pulse_speed_m_per_s",
             "pulse_speed_over_grain_wave_speed",
             "pulse_speed_over_va",
             "lag_at_range_edge"},
            {{p.v0_over_va},
             {p.bed_seed},
             {static_cast<double>(n)},
             {dt},
             {2 * half * dt},
             {2 * half * dt / p.t_col},
             {c.zero_lag_correlation},
             {c.correlation},
             {c.lag_time},
             {c.lag_time / p.t_col},
             {mean_bottom},
             {lag_speed},
             {lag_speed / ws},
             {lag_speed / p.v_a},
             {options.pulse_sigmas},
             {static_cast<double>(fp.size())},
             {static_cast<double>(wp.size())},
             {static_cast<double>(pairs.size())},
             {pulse_r},
             {pulse_speed},
             {pulse_speed / ws},
             {pulse_speed / p.v_a},
             {c.at_range_edge ? 1.0 : 0.0}});
  out.note(
      format("wall against intruder: fluctuations about a %.4g s (%.3g t_col) running mean correlate at r = %.3f "
             "(zero lag) and r = %.3f with the wall %.4g s (%.3g t_col) behind, i.e. %.5g m/s = %.4g D_p "
             "sqrt(k_n/m) over the mean height %.4g m%s",
             2 * half * dt, 2 * half * dt / p.t_col, c.zero_lag_correlation, c.correlation, c.lag_time,
             c.lag_time / p.t_col, lag_speed, lag_speed / ws, mean_bottom,
             c.at_range_edge ? " (at the edge of the lag range: r may peak beyond it)" : ""));
  const std::string amplitudes = std::isnan(pulse_r) ? std::string("too few pairs (< 3) to correlate their amplitudes")
                                                     : format("their amplitudes correlate at r = %.3f", pulse_r);
  const std::string speed =
      speeds.empty() ? std::string("no pulse speed")
                     : format("median pulse speed %.5g m/s = %.4g D_p sqrt(k_n/m)", pulse_speed, pulse_speed / ws);
  out.note(format("force pulses (> %.3g sigma): %zu on the intruder, %zu on the wall, %zu paired; %s; %s",
                  options.pulse_sigmas, fp.size(), wp.size(), pairs.size(), amplitudes.c_str(), speed.c_str()));

  std::vector<double> since(n);
  for (std::size_t k = 0; k < n; ++k) since[k] = grid[k] - impact;
  LinePlot f = line_plot("force_fluctuations.png",
                         format("Force fluctuations about a %.3g t_col running mean, V0/V_a = %.4g",
                                2 * half * dt / p.t_col, p.v0_over_va),
                         "time since impact (s)", "fluctuation (N)");
  f.series.push_back(curve("intruder", since, df, palette_colour(0)));
  f.series.push_back(curve("wall", since, dw, palette_colour(1)));
  out.line_plots.push_back(f);
  if (!fp.empty()) {
    LinePlot a = line_plot("pulse_amplitude_depth.png",
                           format("Force pulse amplitude against depth, V0/V_a = %.4g", p.v0_over_va),
                           "intruder depth below launch height (m)", "pulse amplitude (N)");
    a.series.push_back(markers("intruder pulses", pz, pa, palette_colour(0)));
    std::vector<double> mz, ma;
    for (std::size_t k = 0; k < np; ++k)
      if (!std::isnan(wa[k])) {
        mz.push_back(pz[k]);
        ma.push_back(wa[k]);
      }
    if (!mz.empty()) a.series.push_back(markers("wall pulses (at the depth they left)", mz, ma, palette_colour(1)));
    out.line_plots.push_back(a);
  }
}

}  // namespace crater::analysis
