#pragma once
// y = prefactor x^exponent fitted by least squares on (ln x, ln y), with a confidence
// interval on the exponent from the t distribution with n - 2 degrees of freedom.
// Used for F_max/(k_n D) against V0/V_a (the study's figure 1c-d).
#include <cstddef>
#include <vector>

namespace crater::analysis {

struct PowerLawFit {
  std::size_t n = 0;  // points used (x, y > 0 and inside the range)
  double exponent = 0, exponent_se = 0;
  double prefactor = 0;  // exp(intercept of the log fit)
  double confidence = 0.95;
  double exponent_low = 0, exponent_high = 0;  // the confidence interval
  double x_min = 0, x_max = 0;                 // fit range actually used
};

// Points with x or y <= 0 or x outside [x_lo, x_hi] are left out. Needs n >= 3 after that
// (a confidence interval needs a dof); throws std::invalid_argument otherwise.
PowerLawFit fit_power_law(const std::vector<double>& x, const std::vector<double>& y, double confidence = 0.95,
                          double x_lo = 0, double x_hi = 1e300);

// The fitted line for a plot: points + 1 values of x spaced evenly in ln x over the fit
// range, and prefactor x^exponent at each.
void power_law_curve(const PowerLawFit& fit, std::vector<double>& x, std::vector<double>& y, int points = 50);

}  // namespace crater::analysis
