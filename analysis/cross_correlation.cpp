#include "analysis/cross_correlation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "analysis/time_series.hpp"

namespace crater::analysis {
namespace {

// r of a[i] against b[i + lag] over their overlap; NaN if undefined.
double correlation_at(const std::vector<double>& a, const std::vector<double>& b, long lag, std::size_t& overlap) {
  const long n = static_cast<long>(a.size());
  const long lo = std::max(0L, -lag), hi = std::min(n, n - lag);  // i in [lo, hi)
  overlap = hi > lo ? static_cast<std::size_t>(hi - lo) : 0;
  if (overlap < 2) return NAN;
  double ma = 0, mb = 0;
  for (long i = lo; i < hi; ++i) {
    ma += a[i];
    mb += b[i + lag];
  }
  ma /= overlap;
  mb /= overlap;
  double sab = 0, saa = 0, sbb = 0;
  for (long i = lo; i < hi; ++i) {
    const double da = a[i] - ma, db = b[i + lag] - mb;
    sab += da * db;
    saa += da * da;
    sbb += db * db;
  }
  return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : NAN;
}

}  // namespace

double median_spacing(const std::vector<double>& time) {
  if (time.size() < 2) throw std::invalid_argument("median spacing: need >= 2 samples");
  std::vector<double> d;
  for (std::size_t i = 0; i + 1 < time.size(); ++i) d.push_back(time[i + 1] - time[i]);
  std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
  return d[d.size() / 2];
}

std::vector<double> resample(const std::vector<double>& time, const std::vector<double>& y, double t0, double dt,
                             std::size_t count) {
  std::vector<double> out(count);
  for (std::size_t k = 0; k < count; ++k) out[k] = interpolate(time, y, t0 + k * dt);
  return out;
}

double pearson_correlation(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return NAN;
  std::size_t overlap = 0;
  return correlation_at(a, b, 0, overlap);
}

LaggedCorrelation best_lag(const std::vector<double>& a, const std::vector<double>& b, double dt, long min_lag,
                           long max_lag, std::size_t min_overlap) {
  if (a.size() != b.size()) throw std::invalid_argument("cross correlation: the signals differ in length");
  LaggedCorrelation best;
  bool found = false;
  for (long lag = min_lag; lag <= max_lag; ++lag) {
    std::size_t overlap = 0;
    const double r = correlation_at(a, b, lag, overlap);
    if (overlap < std::max<std::size_t>(min_overlap, 2) || std::isnan(r)) continue;
    if (!found || r > best.correlation) {
      best.lag = lag;
      best.correlation = r;
      best.overlap = overlap;
      found = true;
    }
  }
  if (!found) throw std::invalid_argument("cross correlation: no lag in the range leaves enough varying samples");
  best.lag_time = best.lag * dt;
  best.at_range_edge = min_lag < max_lag && (best.lag == min_lag || best.lag == max_lag);
  best.zero_lag_correlation = pearson_correlation(a, b);
  return best;
}

}  // namespace crater::analysis
