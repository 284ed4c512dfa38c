#pragma once
// The study's "stop and go" motion: spells inside the bed during which the intruder falls
// freely or nearly so, its contact force F below its weight W = m g (net acceleration
// a = F/m - g downward) while it still moves down faster than a threshold V_min.
//
// A sample is in a spell when t >= t_from (the impact: free flight before it is not a
// spell), F < W and V = -v > V_min. A spell is a maximal run of such samples; its ends
// are placed between the neighbouring samples by linear interpolation of the margin
//     q = min((W - F)/W, (V - V_min)/V_max)          (V_max the largest V of the record)
// which is positive inside a spell, so a spell that starts or ends between two samples
// is timed to a fraction of a sample (exact for a margin linear between the samples).
// Depths are interpolated at the same fractions. A spell still running at the last sample
// ends there (ends_in_record = false).
#include <cstddef>
#include <vector>

namespace crater::analysis {

struct Spell {
  double start_time = 0, end_time = 0, duration = 0;  // s
  double start_depth = 0, end_depth = 0;              // m, as the depth series given
  double lowest_force = 0;                            // N, smallest sampled F in the spell
  bool ends_in_record = true;
};

// time (s), depth (m), velocity (m/s, vertical, negative downward), force (N, vertical,
// positive up), weight (N, > 0), min_speed (m/s, >= 0), from (s). Throws
// std::invalid_argument on mismatched series or weight <= 0.
std::vector<Spell> stop_and_go_spells(const std::vector<double>& time, const std::vector<double>& depth,
                                      const std::vector<double>& velocity, const std::vector<double>& force,
                                      double weight, double min_speed, double from);

}  // namespace crater::analysis
