#include "analysis/intruder_motion.hpp"

#include <algorithm>
#include <cmath>

#include "sim/scene.hpp"

namespace crater::analysis {

double impact_time(const IntruderTrack& track, const RunParameters& parameters, const std::string& source) {
  std::size_t first_contact = track.force.size();
  for (std::size_t i = 0; i < track.force.size() && first_contact == track.force.size(); ++i)
    if (track.force[i] != 0.0) first_contact = i;
  if (first_contact == track.force.size())
    throw InputError(source + ": the intruder force is zero throughout (no impact recorded)");
  const double speed = std::fabs(track.velocity[0]), g = parameters.gravity, gap = parameters.launch_gap;
  if (std::isnan(gap)) return track.time[first_contact];  // placed explicitly: the first recorded contact
  const double flight = g > 0 ? (std::sqrt(speed * speed + 2 * g * gap) - speed) / g : (speed > 0 ? gap / speed : 0.0);
  return std::min(track.time[0] + flight, track.time[first_contact]);
}

std::vector<double> intruder_depth(const IntruderTrack& track) {
  std::vector<double> d(track.height.size());
  for (std::size_t i = 0; i < d.size(); ++i) d[i] = track.height[0] - track.height[i];
  return d;
}

std::vector<double> intruder_speed(const IntruderTrack& track) {
  std::vector<double> s(track.velocity.size());
  for (std::size_t i = 0; i < s.size(); ++i) s[i] = -track.velocity[i];
  return s;
}

ForcePeak intruder_force_peak(const IntruderTrack& track, double impact) {
  ForcePeak f;
  f.peak = find_peak(track.time, track.force);
  f.time_to_peak = f.peak.time - impact;
  return f;
}

}  // namespace crater::analysis
