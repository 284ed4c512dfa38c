#pragma once
// The study's "early stage peak force": the largest intruder force before the pulse that
// the impact sent down can come back up to the intruder after its reflection from the
// bottom wall.
//
// Time of flight: the first disturbance leaves the bed surface at the impact t_i and
// reaches the wall (height 0) at t_a (arrival_detection on wall.csv), so the measured
// front speed is c = H / (t_a - t_i), H the bed height under the impact point. Reflected
// at t_a, the front climbs back at the same c: at t > t_a it is at height c (t - t_a).
// It is back at the intruder at the first t_r > t_a with
//     c (t_r - t_a) >= h_b(t_r),
// h_b the height of the intruder's bottom above the wall (linear between samples). With
// the intruder at rest this is the doubled flight time t_i + 2 (t_a - t_i); since the
// intruder descends meanwhile, t_r comes earlier by up to its penetration over c.
// F_early = the largest force sample with t_i <= t <= t_r.
#include <cstddef>
#include <optional>
#include <vector>

#include "analysis/time_series.hpp"

namespace crater::analysis {

// t_r, s; nothing if the record ends first. bottom_height in m above the wall, front_speed
// in m/s (> 0). Throws std::invalid_argument on mismatched series or front_speed <= 0.
std::optional<double> reflected_front_return(const std::vector<double>& time, const std::vector<double>& bottom_height,
                                             double arrival_time, double front_speed);

// The largest value among the samples with from <= time <= to (first one if tied).
// Throws std::invalid_argument if no sample lies in that window.
Peak largest_in_window(const std::vector<double>& time, const std::vector<double>& value, double from, double to);

}  // namespace crater::analysis
