#pragma once
// Distribution functions the fits need: Student t quantiles for confidence intervals and
// the F distribution's upper tail for the common-slope test, and the mean of a few
// realisations with its Student t interval. Self-contained (no Boost).
#include <cstddef>
#include <vector>

namespace crater::analysis {

// Regularised incomplete beta function I_x(a, b), a, b > 0, 0 <= x <= 1.
double regularized_incomplete_beta(double a, double b, double x);

// P(T <= t) for Student's t with dof degrees of freedom (dof > 0).
double student_t_cdf(double t, double dof);

// t such that P(T <= t) = p, 0 < p < 1.
double student_t_quantile(double p, double dof);

// P(F > f) for the F distribution with (dof1, dof2) degrees of freedom.
double f_distribution_upper_tail(double f, double dof1, double dof2);

// Mean of n values with the Student t interval mean +- t_{(1+C)/2, n-1} s / sqrt(n),
// s the sample standard deviation (n - 1 in the denominator). One value: s, low and
// high are NaN (no spread to measure). Throws std::invalid_argument on no values or
// C outside (0, 1).
struct MeanInterval {
  std::size_t n = 0;
  double mean = 0, sd = 0;
  double low = 0, high = 0;  // the interval, in the values' unit
  double confidence = 0.95;
};
MeanInterval mean_interval(const std::vector<double>& values, double confidence = 0.95);

}  // namespace crater::analysis
