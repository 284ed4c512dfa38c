#pragma once
// Median, minimum and maximum of repeated timings: what every benchmark table reports.
#include <algorithm>
#include <vector>

namespace crater::bench {

struct Spread {
  double median = 0, min = 0, max = 0;
};

// The median of an even count is the mean of the two middle values. Empty input: zeros.
inline Spread spread(std::vector<double> v) {
  if (v.empty()) return {};
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return {n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]), v.front(), v.back()};
}

}  // namespace crater::bench
