#include "analysis/stop_and_go.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace crater::analysis {

std::vector<Spell> stop_and_go_spells(const std::vector<double>& time, const std::vector<double>& depth,
                                      const std::vector<double>& velocity, const std::vector<double>& force,
                                      double weight, double min_speed, double from) {
  const std::size_t n = time.size();
  if (depth.size() != n || velocity.size() != n || force.size() != n)
    throw std::invalid_argument("stop and go: mismatched series");
  if (!(weight > 0)) throw std::invalid_argument("stop and go: the weight must be > 0");
  double v_max = 0;
  for (double v : velocity) v_max = std::max(v_max, -v);
  if (!(v_max > min_speed)) return {};  // never moves down faster than the threshold
  std::vector<double> q(n);
  for (std::size_t i = 0; i < n; ++i)
    q[i] = time[i] < from ? -1.0 : std::min((weight - force[i]) / weight, (-velocity[i] - min_speed) / v_max);
  // Where the margin crosses 0 between samples i and i + 1: the fraction s along the interval.
  auto crossing = [&](std::size_t i) { return q[i] / (q[i] - q[i + 1]); };
  auto at = [](const std::vector<double>& y, std::size_t i, double s) { return y[i] + s * (y[i + 1] - y[i]); };
  std::vector<Spell> spells;
  for (std::size_t i = 0; i < n; ++i) {
    if (!(q[i] > 0)) continue;
    const std::size_t first = i;
    while (i + 1 < n && q[i + 1] > 0) ++i;
    Spell s;
    // the spell starts where q rises through 0 before `first` (at `first` itself if it is
    // the first sample or the sample before lies before the impact)
    if (first > 0 && time[first - 1] >= from) {
      const double f = crossing(first - 1);
      s.start_time = at(time, first - 1, f);
      s.start_depth = at(depth, first - 1, f);
    } else {
      s.start_time = time[first];
      s.start_depth = depth[first];
    }
    if (i + 1 < n) {
      const double f = crossing(i);
      s.end_time = at(time, i, f);
      s.end_depth = at(depth, i, f);
    } else {
      s.end_time = time[i];
      s.end_depth = depth[i];
      s.ends_in_record = false;
    }
    s.duration = s.end_time - s.start_time;
    s.lowest_force = *std::min_element(force.begin() + first, force.begin() + i + 1);
    spells.push_back(s);
  }
  return spells;
}

}  // namespace crater::analysis
