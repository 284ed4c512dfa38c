#pragma once
// Reversals of a signed signal with hysteresis: the compression/decompression cycles of
// the bottom layers' mean displacement u(t).
//
// The state starts undecided (0) and becomes -1 when u < -epsilon, +1 when u > +epsilon;
// it changes only when u crosses the opposite threshold, so noise inside the band
// [-epsilon, epsilon] cannot flip it. A reversal is a change between -1 and +1; a
// negative (compression) phase is each entry into -1, a positive (decompression) phase
// each entry into +1; a cycle is a compression followed by a decompression (each -1 -> +1).
#include <cstddef>
#include <vector>

namespace crater::analysis {

struct SignPhases {
  std::vector<int> state;  // per sample: -1, 0 (still undecided) or +1
  std::size_t negative_phases = 0, positive_phases = 0;
  std::size_t reversals = 0, cycles = 0;
  std::vector<double> reversal_times;  // s, the first sample past the opposite threshold
  double first_decided_time = 0;       // s, when the state first left 0 (NaN if never)
  int first_state = 0;                 // the state it entered then (0 if never)
};

// epsilon >= 0 in u's unit. Throws std::invalid_argument on mismatched series or epsilon < 0.
SignPhases sign_phases(const std::vector<double>& time, const std::vector<double>& u, double epsilon);

}  // namespace crater::analysis
