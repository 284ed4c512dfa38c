#include "analysis/time_series.hpp"

#include <algorithm>
#include <stdexcept>

namespace crater::analysis {

Peak find_peak(const std::vector<double>& time, const std::vector<double>& value) {
  if (value.empty() || time.size() != value.size())
    throw std::invalid_argument("find_peak: empty or mismatched series");
  Peak p;
  p.value = value[0];
  for (std::size_t i = 1; i < value.size(); ++i)
    if (value[i] > p.value) {
      p.value = value[i];
      p.index = i;
    }
  p.time = time[p.index];
  return p;
}

double interpolate(const std::vector<double>& x, const std::vector<double>& y, double x0) {
  if (x.empty() || x.size() != y.size()) throw std::invalid_argument("interpolate: empty or mismatched series");
  if (x0 <= x.front()) return y.front();
  if (x0 >= x.back()) return y.back();
  const std::size_t i = std::upper_bound(x.begin(), x.end(), x0) - x.begin();  // x[i-1] <= x0 < x[i]
  const double s = (x0 - x[i - 1]) / (x[i] - x[i - 1]);
  return y[i - 1] + s * (y[i] - y[i - 1]);
}

std::optional<double> first_crossing(const std::vector<double>& y, double level) {
  if (!y.empty() && y[0] >= level) return 0.0;
  for (std::size_t i = 1; i < y.size(); ++i)
    if (y[i - 1] < level && y[i] >= level) return static_cast<double>(i - 1) + (level - y[i - 1]) / (y[i] - y[i - 1]);
  return std::nullopt;
}

double at_position(const std::vector<double>& y, double position) {
  const std::size_t i = static_cast<std::size_t>(position);
  if (i + 1 >= y.size()) return y.back();
  const double s = position - static_cast<double>(i);
  return y[i] + s * (y[i + 1] - y[i]);
}

std::vector<double> moving_average(const std::vector<double>& y, std::size_t half_width) {
  std::vector<double> out(y.size());
  for (std::size_t i = 0; i < y.size(); ++i) {
    // Shrink symmetrically at the ends so that the average stays centred (no lag).
    const std::size_t w = std::min({half_width, i, y.size() - 1 - i});
    double sum = 0;
    for (std::size_t k = i - w; k <= i + w; ++k) sum += y[k];
    out[i] = sum / static_cast<double>(2 * w + 1);
  }
  return out;
}

std::vector<double> detrended(const std::vector<double>& y, std::size_t half_width) {
  std::vector<double> d = moving_average(y, half_width);
  for (std::size_t i = 0; i < d.size(); ++i) d[i] = y[i] - d[i];
  return d;
}

std::vector<double> derivative(const std::vector<double>& time, const std::vector<double>& y) {
  const std::size_t n = y.size();
  if (n < 2 || time.size() != n) throw std::invalid_argument("derivative: need >= 2 matched samples");
  std::vector<double> d(n);
  d[0] = (y[1] - y[0]) / (time[1] - time[0]);
  d[n - 1] = (y[n - 1] - y[n - 2]) / (time[n - 1] - time[n - 2]);
  for (std::size_t i = 1; i + 1 < n; ++i) d[i] = (y[i + 1] - y[i - 1]) / (time[i + 1] - time[i - 1]);
  return d;
}

}  // namespace crater::analysis
