#include "analysis/arrival_detection.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace crater::analysis {

Arrival detect_arrival(const std::vector<double>& time, const std::vector<double>& force, double impact_time,
                       const ArrivalSettings& settings) {
  if (time.size() != force.size()) throw std::invalid_argument("arrival: time and force differ in length");
  Arrival a;
  double sum = 0;
  for (std::size_t i = 0; i < time.size() && time[i] < impact_time; ++i) {
    sum += force[i];
    ++a.baseline_samples;
  }
  if (a.baseline_samples < settings.min_baseline_samples)
    throw std::invalid_argument("arrival: only " + std::to_string(a.baseline_samples) +
                                " wall-force samples before the impact; need " +
                                std::to_string(settings.min_baseline_samples) + " for a baseline");
  a.baseline = sum / a.baseline_samples;
  double var = 0;
  for (std::size_t i = 0; i < a.baseline_samples; ++i) var += (force[i] - a.baseline) * (force[i] - a.baseline);
  a.baseline_sigma = a.baseline_samples > 1 ? std::sqrt(var / (a.baseline_samples - 1)) : 0.0;
  const double sigma_eff = std::max(a.baseline_sigma, settings.relative_floor * std::fabs(a.baseline));
  a.threshold = settings.noise_sigmas * sigma_eff;
  for (std::size_t i = a.baseline_samples; i < time.size(); ++i) {
    if (std::fabs(force[i] - a.baseline) > a.threshold) {
      a.index = i;
      a.time = time[i];
      break;
    }
  }
  return a;
}

}  // namespace crater::analysis
