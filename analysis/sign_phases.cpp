#include "analysis/sign_phases.hpp"

#include <cmath>
#include <stdexcept>

namespace crater::analysis {

SignPhases sign_phases(const std::vector<double>& time, const std::vector<double>& u, double epsilon) {
  if (time.size() != u.size()) throw std::invalid_argument("sign phases: mismatched series");
  if (!(epsilon >= 0)) throw std::invalid_argument("sign phases: the threshold must be >= 0");
  SignPhases p;
  p.first_decided_time = NAN;
  int state = 0;
  for (std::size_t i = 0; i < u.size(); ++i) {
    const int next = u[i] < -epsilon ? -1 : u[i] > epsilon ? 1 : state;
    if (next != state) {
      if (state == 0) {
        p.first_decided_time = time[i];
        p.first_state = next;
      } else {
        ++p.reversals;
        p.reversal_times.push_back(time[i]);
        if (next == 1) ++p.cycles;
      }
      ++(next < 0 ? p.negative_phases : p.positive_phases);
      state = next;
    }
    p.state.push_back(state);
  }
  return p;
}

}  // namespace crater::analysis
