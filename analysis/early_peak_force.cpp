#include "analysis/early_peak_force.hpp"

#include <stdexcept>

namespace crater::analysis {

std::optional<double> reflected_front_return(const std::vector<double>& time, const std::vector<double>& bottom_height,
                                             double arrival_time, double front_speed) {
  if (time.empty() || time.size() != bottom_height.size())
    throw std::invalid_argument("reflected front: empty or mismatched series");
  if (!(front_speed > 0)) throw std::invalid_argument("reflected front: the front speed must be > 0");
  // gap(t) = c (t - t_a) - h_b(t): negative while the front is below the intruder's bottom.
  double t_prev = arrival_time;
  double gap_prev = -interpolate(time, bottom_height, arrival_time);
  if (gap_prev >= 0) return arrival_time;  // the intruder is at the wall already
  for (std::size_t i = 0; i < time.size(); ++i) {
    if (time[i] <= arrival_time) continue;
    const double gap = front_speed * (time[i] - arrival_time) - bottom_height[i];
    if (gap >= 0) return t_prev + (time[i] - t_prev) * (-gap_prev) / (gap - gap_prev);
    t_prev = time[i];
    gap_prev = gap;
  }
  return std::nullopt;
}

Peak largest_in_window(const std::vector<double>& time, const std::vector<double>& value, double from, double to) {
  if (time.size() != value.size()) throw std::invalid_argument("largest in window: mismatched series");
  Peak p;
  bool found = false;
  for (std::size_t i = 0; i < time.size(); ++i) {
    if (time[i] < from || time[i] > to) continue;
    if (!found || value[i] > p.value) {
      p.index = i;
      p.time = time[i];
      p.value = value[i];
      found = true;
    }
  }
  if (!found) throw std::invalid_argument("largest in window: no sample between the window's ends");
  return p;
}

}  // namespace crater::analysis
