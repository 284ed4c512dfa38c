#include "analysis/power_law_fit.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "analysis/linear_fit.hpp"
#include "analysis/statistics.hpp"

namespace crater::analysis {

PowerLawFit fit_power_law(const std::vector<double>& x, const std::vector<double>& y, double confidence, double x_lo,
                          double x_hi) {
  if (x.size() != y.size()) throw std::invalid_argument("power-law fit: x and y differ in length");
  if (!(confidence > 0 && confidence < 1)) throw std::invalid_argument("power-law fit: confidence must be in (0, 1)");
  std::vector<double> lx, ly;
  PowerLawFit p;
  p.confidence = confidence;
  p.x_min = 1e300;
  p.x_max = -1e300;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!(x[i] > 0 && y[i] > 0) || x[i] < x_lo || x[i] > x_hi) continue;
    lx.push_back(std::log(x[i]));
    ly.push_back(std::log(y[i]));
    p.x_min = std::min(p.x_min, x[i]);
    p.x_max = std::max(p.x_max, x[i]);
  }
  p.n = lx.size();
  if (p.n < 3)
    throw std::invalid_argument("power-law fit: need at least 3 positive points in the fit range, have " +
                                std::to_string(p.n));
  const LinearFit line = fit_line(lx, ly);
  p.exponent = line.slope;
  p.exponent_se = line.slope_se;
  p.prefactor = std::exp(line.intercept);
  const double t = student_t_quantile(0.5 + confidence / 2, static_cast<double>(p.n - 2));
  p.exponent_low = p.exponent - t * p.exponent_se;
  p.exponent_high = p.exponent + t * p.exponent_se;
  return p;
}

void power_law_curve(const PowerLawFit& fit, std::vector<double>& x, std::vector<double>& y, int points) {
  x.clear();
  y.clear();
  for (int i = 0; i <= points; ++i) {
    const double xi = fit.x_min * std::pow(fit.x_max / fit.x_min, static_cast<double>(i) / points);
    x.push_back(xi);
    y.push_back(fit.prefactor * std::pow(xi, fit.exponent));
  }
}

}  // namespace crater::analysis
