#pragma once
// Correlation of two signals and the lag between them, for the wall force against the
// intruder force and the anisotropy a_n(t) against the intruder force.
//
// Both signals are first put on one uniform time grid (linear interpolation). Pearson's
//     r = sum (a - <a>)(b - <b>) / sqrt(sum (a - <a>)^2 sum (b - <b>)^2)
// and the lagged correlation r(L) = r of a[i] against b[i + L] over the samples where both
// exist: L > 0 means b follows a (b's features come L dt later). best_lag is the L in
// [min_lag, max_lag] with the largest r(L) (positive correlation: the same features, not
// their mirror image), among lags that keep at least min_overlap common samples.
#include <cstddef>
#include <vector>

namespace crater::analysis {

// The median of time[i + 1] - time[i] (s). Throws std::invalid_argument with < 2 samples.
double median_spacing(const std::vector<double>& time);

// y(t) at t0 + k dt, k = 0 .. count - 1, linearly interpolated (clamped at the ends).
std::vector<double> resample(const std::vector<double>& time, const std::vector<double>& y, double t0, double dt,
                             std::size_t count);

// NaN when either signal is constant (no fluctuation to correlate) or they differ in length.
double pearson_correlation(const std::vector<double>& a, const std::vector<double>& b);

struct LaggedCorrelation {
  long lag = 0;            // samples; b follows a when > 0
  double lag_time = 0;     // s, lag dt
  double correlation = 0;  // r at the best lag
  double zero_lag_correlation = 0;
  std::size_t overlap = 0;     // samples compared at the best lag
  bool at_range_edge = false;  // the best lag is min_lag or max_lag: r may peak outside the range
};

// a and b on one grid of spacing dt (s). Throws std::invalid_argument when the signals
// differ in length or no lag in the range keeps min_overlap samples with a defined r.
LaggedCorrelation best_lag(const std::vector<double>& a, const std::vector<double>& b, double dt, long min_lag,
                           long max_lag, std::size_t min_overlap = 3);

}  // namespace crater::analysis
