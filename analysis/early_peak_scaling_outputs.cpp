// Per sweep (or directory of sweeps): F_early/(k_n D) against V0/V_a with power-law fits
// per bed realisation and pooled, intervals from the spread over realisations, and the
// local slopes between neighbouring speeds (analysis/scaling_over_realisations.hpp).
#include <cmath>
#include <filesystem>
#include <map>

#include "analysis/scaling_over_realisations.hpp"
#include "analysis/sweep_outputs.hpp"

namespace crater::analysis {
namespace fs = std::filesystem;
namespace {

std::string number(double v) { return format("%.17g", v); }

std::vector<std::string> fit_row(const std::string& name, const PowerLawFit& f, const std::string& interval) {
  return {name,     format("%zu", f.n),  number(f.exponent), number(f.exponent_low), number(f.exponent_high),
          interval, number(f.prefactor), number(f.x_min),    number(f.x_max),        number(f.confidence)};
}

}  // namespace

void early_peak_scaling_outputs(const std::vector<RunDirectory>& runs, const AnalysisOptions& options,
                                AnalysisOutput& out) {
  std::vector<RealisationPoint> points;
  std::vector<double> seeds, largest;
  for (const auto& run : runs) {
    const fs::path p = fs::path(run.path) / "plots" / "early_peak_force.csv";
    if (!fs::exists(p)) continue;
    const CsvTable t = read_csv(p.string());
    points.push_back({run.parameters.bed, run.parameters.v0_over_va, t.column("f_early_over_knd").at(0)});
    largest.push_back(t.column("f_largest_over_knd").at(0));
    seeds.push_back(run.parameters.bed_seed);
  }
  if (points.empty()) {
    out.note("early peak force scaling skipped: no run has early_peak_force.csv (no wall.csv or no arrival)");
    return;
  }
  const ScalingOverRealisations s =
      scaling_over_realisations(points, options.confidence, options.fit_lo, options.fit_hi);
  std::vector<std::vector<std::string>> rows;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const bool in =
        points[i].x > 0 && points[i].y > 0 && points[i].x >= options.fit_lo && points[i].x <= options.fit_hi;
    rows.push_back({points[i].realisation, number(seeds[i]), number(points[i].x), number(points[i].y),
                    number(largest[i]), in ? "1" : "0"});
  }
  out.text_table("early_peak_force_scaling.csv",
                 {"bed", "bed_seed", "v0_over_va", "f_early_over_knd", "f_largest_over_knd", "in_fit"}, rows);

  rows.clear();
  for (const auto& f : s.fits) rows.push_back(fit_row(f.realisation, f.fit, "regression t, points - 2 dof"));
  if (s.pooled) rows.push_back(fit_row("pooled", *s.pooled, "regression t, points - 2 dof"));
  if (s.exponent) {
    double x_min = INFINITY, x_max = -INFINITY;
    for (const auto& f : s.fits) {
      x_min = std::min(x_min, f.fit.x_min);
      x_max = std::max(x_max, f.fit.x_max);
    }
    rows.push_back({"over realisations", format("%zu", s.exponent->n), number(s.exponent->mean),
                    number(s.exponent->low), number(s.exponent->high), "t over realisations, realisations - 1 dof",
                    "nan", number(x_min), number(x_max), number(s.confidence)});
  }
  out.text_table("early_peak_force_fits.csv",
                 {"fit", "points", "exponent", "exponent_ci_low", "exponent_ci_high", "interval", "prefactor",
                  "fit_v0_over_va_min", "fit_v0_over_va_max", "confidence"},
                 rows);
  {
    std::vector<double> x, n, m, sd, lo, hi;
    for (const auto& sm : s.means) {
      x.push_back(sm.x);
      n.push_back(static_cast<double>(sm.y.n));
      m.push_back(sm.y.mean);
      sd.push_back(sm.y.sd);
      lo.push_back(sm.y.low);
      hi.push_back(sm.y.high);
    }
    out.table("early_peak_force_means.csv",
              {"v0_over_va", "realisations", "mean_f_early_over_knd", "sd_f_early_over_knd", "ci_low", "ci_high"},
              {x, n, m, sd, lo, hi});
  }
  std::vector<double> sx, sm, slo, shi;
  {
    std::vector<double> xl, xh, n, mean;
    for (const auto& l : s.local_slopes) {
      xl.push_back(l.x_low);
      xh.push_back(l.x_high);
      sx.push_back(l.x_mid);
      sm.push_back(l.slope_of_means);
      n.push_back(static_cast<double>(l.slope.n));
      mean.push_back(l.slope.mean);
      slo.push_back(l.slope.low);
      shi.push_back(l.slope.high);
    }
    out.table("early_peak_force_local_slopes.csv",
              {"v0_over_va_low", "v0_over_va_high", "v0_over_va_mid", "slope_of_means", "realisations", "slope_mean",
               "slope_ci_low", "slope_ci_high"},
              {xl, xh, sx, sm, n, mean, slo, shi});
  }

  const std::string range =
      options.fit_hi < 1e300 || options.fit_lo > 0
          ? format("V0/V_a in [%.4g, %.4g] (--fit-min, --fit-max)", options.fit_lo, options.fit_hi)
          : std::string("every speed (no --fit-min, --fit-max)");
  std::map<std::string, int> beds;
  for (const auto& p : points) beds[p.realisation] = 0;
  out.note(format("early peak force scaling: %zu runs on %zu bed realisations, fit range %s", points.size(),
                  beds.size(), range.c_str()));
  for (const auto& f : s.fits)
    out.note(
        format("  %s: F_early/(k_n D) = %.4g (V0/V_a)^%.4f, %.0f%% CI [%.4f, %.4f] (regression t), %zu speeds "
               "over %.4g-%.4g",
               f.realisation.c_str(), f.fit.prefactor, f.fit.exponent, 100 * f.fit.confidence, f.fit.exponent_low,
               f.fit.exponent_high, f.fit.n, f.fit.x_min, f.fit.x_max));
  for (const auto& name : s.too_few_points)
    out.note("  " + name + ": fewer than 3 speeds in the fit range, no fit of its own");
  if (s.pooled)
    out.note(format("  pooled: exponent %.4f, %.0f%% CI [%.4f, %.4f] (regression t on %zu points)", s.pooled->exponent,
                    100 * s.confidence, s.pooled->exponent_low, s.pooled->exponent_high, s.pooled->n));
  if (s.exponent)
    out.note(format("  over realisations: exponent %.4f, %.0f%% CI [%.4f, %.4f] (Student t over %zu beds)",
                    s.exponent->mean, 100 * s.confidence, s.exponent->low, s.exponent->high, s.exponent->n));
  else
    out.note("  over realisations: no interval (fewer than 2 beds with a fit of their own)");
  if (!s.local_slopes.empty()) {
    std::string slopes;
    for (const auto& l : s.local_slopes) slopes += format(" %.3g@%.3g", l.slope_of_means, l.x_mid);
    out.note("  local slopes (slope@V0/V_a):" + slopes);
  }

  LinePlot p = line_plot("early_peak_force_scaling.png", "Early-stage peak force against impact speed", "V0/V_a (-)",
                         "F_early/(k_n D) (-)");
  p.log_x = p.log_y = true;
  p.legend_left = true;
  std::size_t colour = 0;
  for (const auto& [bed, unused] : beds) {
    std::vector<double> x, y;
    for (const auto& q : points)
      if (q.realisation == bed) {
        x.push_back(q.x);
        y.push_back(q.y);
      }
    p.series.push_back(markers(bed, x, y, palette_colour(colour++)));
  }
  if (s.pooled) {
    const PowerLawFit& f = *s.pooled;
    std::vector<double> fx, fy;
    power_law_curve(f, fx, fy);
    p.series.push_back(curve(format("pooled fit %.3g-%.3g: exponent %.3f, CI %.3f to %.3f", f.x_min, f.x_max,
                                    f.exponent, f.exponent_low, f.exponent_high),
                             fx, fy, {0, 0, 0}));
  }
  out.line_plots.push_back(p);
  if (!sx.empty()) {
    LinePlot l = line_plot("early_peak_force_local_slopes.png", "Local slope of F_early against V0/V_a",
                           "V0/V_a (geometric mid-point of the two speeds) (-)", "d ln F_early / d ln V0 (-)");
    l.log_x = true;
    l.series.push_back(markers("slope of the per-speed means", sx, sm, palette_colour(0)));
    l.series.push_back(
        markers(format("%.0f%% interval over realisations (low)", 100 * s.confidence), sx, slo, palette_colour(1)));
    l.series.push_back(
        markers(format("%.0f%% interval over realisations (high)", 100 * s.confidence), sx, shi, palette_colour(1)));
    out.line_plots.push_back(l);
  }
}

}  // namespace crater::analysis
