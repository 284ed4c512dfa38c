#include "analysis/force_pulses.hpp"

#include <cmath>
#include <stdexcept>

namespace crater::analysis {

std::vector<Pulse> detect_pulses(const std::vector<double>& time, const std::vector<double>& fluctuation,
                                 double threshold) {
  if (time.size() != fluctuation.size()) throw std::invalid_argument("pulses: mismatched series");
  std::vector<Pulse> out;
  for (std::size_t i = 0; i < time.size(); ++i) {
    if (!(fluctuation[i] > threshold)) continue;
    Pulse p{i, time[i], fluctuation[i]};
    while (i + 1 < time.size() && fluctuation[i + 1] > threshold) {
      ++i;
      if (fluctuation[i] > p.amplitude) p = {i, time[i], fluctuation[i]};
    }
    out.push_back(p);
  }
  return out;
}

std::vector<PulsePair> pair_pulses(const std::vector<Pulse>& source, const std::vector<Pulse>& response,
                                   const std::function<double(double)>& expected_delay,
                                   const std::function<double(double)>& tolerance) {
  std::vector<PulsePair> pairs;
  std::vector<bool> taken(response.size(), false);
  for (std::size_t s = 0; s < source.size(); ++s) {
    const double expected = source[s].time + expected_delay(source[s].time);
    const double tol = tolerance(source[s].time);
    std::size_t best = response.size();
    for (std::size_t r = 0; r < response.size(); ++r) {
      if (taken[r] || std::fabs(response[r].time - expected) > tol) continue;
      if (best == response.size() || std::fabs(response[r].time - expected) < std::fabs(response[best].time - expected))
        best = r;
    }
    if (best == response.size()) continue;
    taken[best] = true;
    pairs.push_back({s, best, response[best].time - source[s].time});
  }
  return pairs;
}

}  // namespace crater::analysis
