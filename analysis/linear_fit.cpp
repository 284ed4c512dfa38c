#include "analysis/linear_fit.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace crater::analysis {

LinearFit fit_line(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size()) throw std::invalid_argument("fit_line: x and y differ in length");
  LinearFit f;
  f.n = x.size();
  if (f.n < 2) throw std::invalid_argument("fit_line: need at least two points");
  double ym = 0;
  for (std::size_t i = 0; i < f.n; ++i) {
    f.x_mean += x[i];
    ym += y[i];
  }
  f.x_mean /= f.n;
  ym /= f.n;
  double sxy = 0;
  for (std::size_t i = 0; i < f.n; ++i) {
    f.sxx += (x[i] - f.x_mean) * (x[i] - f.x_mean);
    sxy += (x[i] - f.x_mean) * (y[i] - ym);
  }
  if (!(f.sxx > 0)) throw std::invalid_argument("fit_line: all x values are equal");
  f.slope = sxy / f.sxx;
  f.intercept = ym - f.slope * f.x_mean;
  for (std::size_t i = 0; i < f.n; ++i) {
    const double r = y[i] - (f.intercept + f.slope * x[i]);
    f.residual_sum_squares += r * r;
  }
  if (f.n >= 3) {
    const double s2 = f.residual_sum_squares / (f.n - 2);  // residual variance
    f.slope_se = std::sqrt(s2 / f.sxx);
    f.intercept_se = std::sqrt(s2 * (1.0 / f.n + f.x_mean * f.x_mean / f.sxx));
  } else {
    f.slope_se = f.intercept_se = std::numeric_limits<double>::quiet_NaN();
  }
  return f;
}

}  // namespace crater::analysis
