#include "analysis/peak_transient.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "analysis/time_series.hpp"

namespace crater::analysis {

PeakTransient peak_transient(const Trajectory& run, double gravity, std::size_t smoothing_half_width, double fraction) {
  if (run.time.size() < 3 || run.depth.size() != run.time.size() || run.velocity.size() != run.time.size())
    throw std::invalid_argument("peak transient: need >= 3 matched samples");
  if (!(fraction > 0 && fraction < 1)) throw std::invalid_argument("peak transient: the fraction must be in (0, 1)");
  std::vector<double> a_plus_g = derivative(run.time, moving_average(run.velocity, smoothing_half_width));
  for (double& a : a_plus_g) a += gravity;
  const Peak peak = find_peak(run.time, a_plus_g);
  PeakTransient t;
  t.peak_time = peak.time;
  t.peak_a_plus_g = peak.value;
  std::size_t end = run.time.size() - 1;
  for (std::size_t i = peak.index + 1; i < run.time.size(); ++i)
    if (a_plus_g[i] < fraction * peak.value) {
      end = i;
      t.ended = true;
      break;
    }
  t.end_time = run.time[end];
  t.end_depth = *std::max_element(run.depth.begin(), run.depth.begin() + end + 1);
  t.final_depth = *std::max_element(run.depth.begin(), run.depth.end());
  return t;
}

std::vector<double> depths_past_transients(const std::vector<PeakTransient>& runs, int count) {
  double z_t = -INFINITY, z_f = INFINITY;
  for (const auto& r : runs) {
    if (!r.ended) continue;
    z_t = std::max(z_t, r.end_depth);
    z_f = std::min(z_f, r.final_depth);
  }
  std::vector<double> depths;
  if (!std::isfinite(z_t) || !(z_f > z_t) || count < 1) return depths;
  for (int i = 0; i < count; ++i)
    depths.push_back(z_t + (z_f - z_t) * (count == 1 ? 0.5 : 0.2 + 0.6 * i / (count - 1)));
  return depths;
}

}  // namespace crater::analysis
