#pragma once
// Arrival of the first disturbance at the bottom wall (the study's time-of-flight estimate
// of the propagation speed, fig. 2c-d).
//
// Baseline: the wall-force samples before the impact time (the bed at rest under gravity);
// its mean mu and standard deviation sigma. Arrival: the first sample after the impact
// whose force departs from mu by more than k sigma_eff, where
// sigma_eff = max(sigma, relative_floor |mu|) so that a noise-free (or perfectly static)
// baseline still needs a real departure. The arrival time is that sample's time.
#include <cstddef>
#include <optional>
#include <vector>

namespace crater::analysis {

struct ArrivalSettings {
  double noise_sigmas = 5.0;     // k
  double relative_floor = 1e-6;  // sigma_eff floor relative to |baseline|
  // Runs often record only the launch row before the impact (the gap is crossed within one
  // output interval); then sigma is 0 and the floor sets the threshold.
  std::size_t min_baseline_samples = 1;
};

struct Arrival {
  double baseline = 0, baseline_sigma = 0, threshold = 0;  // N (threshold = k sigma_eff)
  std::size_t baseline_samples = 0;
  std::optional<std::size_t> index;  // sample of arrival, if any
  std::optional<double> time;        // s
};

// Throws std::invalid_argument if fewer than min_baseline_samples precede impact_time.
Arrival detect_arrival(const std::vector<double>& time, const std::vector<double>& force, double impact_time,
                       const ArrivalSettings& settings = {});

}  // namespace crater::analysis
