#pragma once
// Distribution functions the fits need: Student t quantiles for confidence intervals and
// the F distribution's upper tail for the common-slope test. Self-contained (no Boost).
namespace crater::analysis {

// Regularised incomplete beta function I_x(a, b), a, b > 0, 0 <= x <= 1.
double regularized_incomplete_beta(double a, double b, double x);

// P(T <= t) for Student's t with dof degrees of freedom (dof > 0).
double student_t_cdf(double t, double dof);

// t such that P(T <= t) = p, 0 < p < 1.
double student_t_quantile(double p, double dof);

// P(F > f) for the F distribution with (dof1, dof2) degrees of freedom.
double f_distribution_upper_tail(double f, double dof1, double dof2);

}  // namespace crater::analysis
