#pragma once
// Observables of the intruder's own track: impact time, peak force, depth and speed.
//
// depth(t) = launch height - current height, both of the intruder's bottom measured above
// the bed surface; the surface cancels, so depth = height(0) - height(t) of the centre:
// positive downward, 0 at launch. The intruder is launched a small gap (launch_gap,
// gap_over_dp D_p) above the surface, so depth below the surface is depth - launch_gap.
#include <vector>

#include "analysis/run_directory.hpp"
#include "analysis/time_series.hpp"

namespace crater::analysis {

// Impact time, s: the intruder is launched launch_gap above the highest grain under it, so
// in free flight (speed |v(0)|, gravity g) its bottom reaches the bed at
//     t0 + (sqrt(v(0)^2 + 2 g gap) - |v(0)|) / g,
// exact however coarse the samples. If a non-zero contact force is sampled before that
// (contact with a grain off the axis), the first such sample is the impact instead; it is
// the impact too when launch_gap is NaN (the intruder placed explicitly).
// Throws InputError if the intruder force is zero throughout (no impact recorded).
double impact_time(const IntruderTrack& track, const RunParameters& parameters, const std::string& source);

std::vector<double> intruder_depth(const IntruderTrack& track);  // m
std::vector<double> intruder_speed(const IntruderTrack& track);  // m/s, downward speed -v

// Peak of the vertical contact force (the study's F_max) and its time since impact.
struct ForcePeak {
  Peak peak;                // time is absolute (s)
  double time_to_peak = 0;  // s after the impact
};
ForcePeak intruder_force_peak(const IntruderTrack& track, double impact);

}  // namespace crater::analysis
