#include "analysis/scaling_over_realisations.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace crater::analysis {
namespace {

// Distinct speeds, increasing: each point's x snapped to the first speed within 1e-6.
std::vector<double> distinct_speeds(const std::vector<RealisationPoint>& points) {
  std::vector<double> xs;
  for (const auto& p : points) xs.push_back(p.x);
  std::sort(xs.begin(), xs.end());
  std::vector<double> out;
  for (double x : xs)
    if (out.empty() || x > out.back() * (1 + 1e-6)) out.push_back(x);
  return out;
}

std::size_t speed_index(const std::vector<double>& speeds, double x) {
  for (std::size_t k = 0; k < speeds.size(); ++k)
    if (std::fabs(x - speeds[k]) <= 1e-6 * speeds[k]) return k;
  return speeds.size();
}

}  // namespace

ScalingOverRealisations scaling_over_realisations(const std::vector<RealisationPoint>& all_points, double confidence,
                                                  double x_lo, double x_hi) {
  if (!(confidence > 0 && confidence < 1)) throw std::invalid_argument("scaling: confidence must be in (0, 1)");
  ScalingOverRealisations s;
  s.confidence = confidence;
  s.x_lo = x_lo;
  s.x_hi = x_hi;
  std::vector<RealisationPoint> points;
  for (const auto& p : all_points)
    if (p.x > 0 && p.y > 0) points.push_back(p);
  if (points.empty()) return s;

  // Per realisation, in order of first appearance.
  std::vector<std::string> names;
  std::map<std::string, std::pair<std::vector<double>, std::vector<double>>> by_bed;
  std::vector<double> px, py;
  for (const auto& p : points) {
    if (!by_bed.count(p.realisation)) names.push_back(p.realisation);
    by_bed[p.realisation].first.push_back(p.x);
    by_bed[p.realisation].second.push_back(p.y);
    px.push_back(p.x);
    py.push_back(p.y);
  }
  for (const auto& name : names) {
    try {
      s.fits.push_back({name, fit_power_law(by_bed[name].first, by_bed[name].second, confidence, x_lo, x_hi)});
    } catch (const std::invalid_argument&) {
      s.too_few_points.push_back(name);
    }
  }
  try {
    s.pooled = fit_power_law(px, py, confidence, x_lo, x_hi);
  } catch (const std::invalid_argument&) {
  }
  if (s.fits.size() >= 2) {
    std::vector<double> b;
    for (const auto& f : s.fits) b.push_back(f.fit.exponent);
    s.exponent = mean_interval(b, confidence);
  }

  // Per speed and realisation: the mean of that bed's runs at that speed (normally one).
  const std::vector<double> speeds = distinct_speeds(points);
  std::vector<std::map<std::string, std::vector<double>>> at(speeds.size());
  for (const auto& p : points) at[speed_index(speeds, p.x)][p.realisation].push_back(p.y);
  std::vector<std::map<std::string, double>> bed_value(speeds.size());
  for (std::size_t k = 0; k < speeds.size(); ++k) {
    std::vector<double> ys;
    for (const auto& [bed, values] : at[k]) {
      double m = 0;
      for (double v : values) m += v;
      bed_value[k][bed] = m / values.size();
      ys.push_back(bed_value[k][bed]);
    }
    s.means.push_back({speeds[k], mean_interval(ys, confidence)});
  }
  for (std::size_t k = 0; k + 1 < speeds.size(); ++k) {
    LocalSlope l;
    l.x_low = speeds[k];
    l.x_high = speeds[k + 1];
    l.x_mid = std::sqrt(l.x_low * l.x_high);
    const double log_dx = std::log(l.x_high / l.x_low);
    l.slope_of_means = std::log(s.means[k + 1].y.mean / s.means[k].y.mean) / log_dx;
    std::vector<double> slopes;
    for (const auto& [bed, y_low] : bed_value[k]) {
      const auto high = bed_value[k + 1].find(bed);
      if (high != bed_value[k + 1].end()) slopes.push_back(std::log(high->second / y_low) / log_dx);
    }
    if (slopes.empty()) {
      l.slope.n = 0;
      l.slope.mean = l.slope.sd = l.slope.low = l.slope.high = NAN;
      l.slope.confidence = confidence;
    } else {
      l.slope = mean_interval(slopes, confidence);
    }
    s.local_slopes.push_back(l);
  }
  return s;
}

}  // namespace crater::analysis
