#pragma once
// Small operations on sampled signals (time in s): peak, interpolation, smoothing and
// derivatives, shared by the intruder, wall, anisotropy and drag-law analyses.
#include <cstddef>
#include <optional>
#include <vector>

namespace crater::analysis {

struct Peak {
  std::size_t index = 0;
  double time = 0, value = 0;
};

// Largest value (first one if tied). Throws std::invalid_argument on empty input.
Peak find_peak(const std::vector<double>& time, const std::vector<double>& value);

// Linear interpolation of y(x) at x0 with x increasing; clamps outside the range.
double interpolate(const std::vector<double>& x, const std::vector<double>& y, double x0);

// First crossing of level by y (y[i-1] < level <= y[i]), linearly interpolated: returns
// the fractional sample position i - 1 + s, or nothing if y never reaches level.
std::optional<double> first_crossing(const std::vector<double>& y, double level);

// Value of y at fractional sample position (as first_crossing returns).
double at_position(const std::vector<double>& y, double position);

// Centred moving average over 2 half_width + 1 samples (shrinking at the ends).
std::vector<double> moving_average(const std::vector<double>& y, std::size_t half_width);

// y minus its centred moving average over 2 half_width + 1 samples: the fluctuation about
// the running mean (the slow trend removed), in y's unit.
std::vector<double> detrended(const std::vector<double>& y, std::size_t half_width);

// dy/dt by central differences (one-sided at the ends); needs >= 2 samples.
std::vector<double> derivative(const std::vector<double>& time, const std::vector<double>& y);

}  // namespace crater::analysis
