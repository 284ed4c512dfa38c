#pragma once
// Ordinary least squares y = intercept + slope x with standard errors: the building block
// of the power-law fit (on logarithms) and the drag-law lines.
#include <cstddef>
#include <vector>

namespace crater::analysis {

struct LinearFit {
  std::size_t n = 0;
  double slope = 0, intercept = 0;
  double slope_se = 0, intercept_se = 0;  // standard errors (need n >= 3; NaN otherwise)
  double residual_sum_squares = 0;        // sum of squared residuals
  double x_mean = 0, sxx = 0;             // mean of x and sum (x - x_mean)^2
};

// Throws std::invalid_argument if fewer than two points or all x equal.
LinearFit fit_line(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace crater::analysis
