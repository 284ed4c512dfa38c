#pragma once
// Pulses of a force fluctuation (a detrended force, N) and their pairing between the
// intruder, where they start, and the bottom wall, where they arrive.
//
// A pulse is a maximal run of samples whose fluctuation exceeds a threshold (k sigma of
// the fluctuation, chosen by the caller); its time and amplitude are those of its largest
// sample. Pairing: each source pulse (the intruder's, in time order) takes the response
// pulse (the wall's) nearest to its expected arrival t + delay(t) within +- tolerance(t),
// each response pulse at most once.
#include <cstddef>
#include <functional>
#include <vector>

namespace crater::analysis {

struct Pulse {
  std::size_t index = 0;  // sample of the largest value
  double time = 0;        // s
  double amplitude = 0;   // N, the fluctuation at that sample
};

// Throws std::invalid_argument on mismatched series.
std::vector<Pulse> detect_pulses(const std::vector<double>& time, const std::vector<double>& fluctuation,
                                 double threshold);

struct PulsePair {
  std::size_t source = 0, response = 0;  // indices into the two pulse lists
  double delay = 0;                      // s, response time - source time
};

// expected_delay(t) and tolerance(t) in s for a source pulse at t.
std::vector<PulsePair> pair_pulses(const std::vector<Pulse>& source, const std::vector<Pulse>& response,
                                   const std::function<double(double)>& expected_delay,
                                   const std::function<double(double)>& tolerance);

}  // namespace crater::analysis
