#include "analysis/statistics.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace crater::analysis {
namespace {

// Continued fraction for I_x(a, b) by the modified Lentz method (converges fast for
// x < (a + 1)/(a + b + 2); the caller uses the symmetry I_x(a,b) = 1 - I_{1-x}(b,a) otherwise).
double beta_continued_fraction(double a, double b, double x) {
  constexpr double tiny = 1e-300;
  constexpr double eps = 1e-15;
  const double qab = a + b, qap = a + 1, qam = a - 1;
  double c = 1.0;
  double d = 1.0 - qab * x / qap;
  if (std::fabs(d) < tiny) d = tiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= 10000; ++m) {
    const double m2 = 2.0 * m;
    double aa = m * (b - m) * x / ((qam + m2) * (a + m2));
    d = 1.0 + aa * d;
    if (std::fabs(d) < tiny) d = tiny;
    c = 1.0 + aa / c;
    if (std::fabs(c) < tiny) c = tiny;
    d = 1.0 / d;
    h *= d * c;
    aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2));
    d = 1.0 + aa * d;
    if (std::fabs(d) < tiny) d = tiny;
    c = 1.0 + aa / c;
    if (std::fabs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double del = d * c;
    h *= del;
    if (std::fabs(del - 1.0) < eps) return h;
  }
  return h;  // not converged to eps; still accurate far beyond what the fits need
}

}  // namespace

double regularized_incomplete_beta(double a, double b, double x) {
  if (!(a > 0) || !(b > 0)) throw std::invalid_argument("incomplete beta: a, b must be > 0");
  if (x <= 0) return 0.0;
  if (x >= 1) return 1.0;
  const double log_front = std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x);
  const double front = std::exp(log_front);
  if (x < (a + 1) / (a + b + 2)) return front * beta_continued_fraction(a, b, x) / a;
  return 1.0 - front * beta_continued_fraction(b, a, 1.0 - x) / b;
}

double student_t_cdf(double t, double dof) {
  if (!(dof > 0)) throw std::invalid_argument("student t: dof must be > 0");
  const double tail = 0.5 * regularized_incomplete_beta(dof / 2, 0.5, dof / (dof + t * t));
  return t >= 0 ? 1.0 - tail : tail;
}

double student_t_quantile(double p, double dof) {
  if (!(p > 0 && p < 1)) throw std::invalid_argument("student t quantile: p must be in (0, 1)");
  if (p == 0.5) return 0.0;
  // Bisection on the monotone CDF; bracket grows until it contains the quantile.
  double lo = -1, hi = 1;
  while (student_t_cdf(lo, dof) > p) lo *= 2;
  while (student_t_cdf(hi, dof) < p) hi *= 2;
  for (int i = 0; i < 200 && hi - lo > 1e-13 * std::max(1.0, std::fabs(hi)); ++i) {
    const double mid = 0.5 * (lo + hi);
    (student_t_cdf(mid, dof) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double f_distribution_upper_tail(double f, double dof1, double dof2) {
  if (!(dof1 > 0) || !(dof2 > 0)) throw std::invalid_argument("F distribution: dof must be > 0");
  if (std::isinf(f)) return 0.0;
  if (f <= 0) return 1.0;
  return regularized_incomplete_beta(dof2 / 2, dof1 / 2, dof2 / (dof2 + dof1 * f));
}

MeanInterval mean_interval(const std::vector<double>& values, double confidence) {
  if (values.empty()) throw std::invalid_argument("mean interval: no values");
  if (!(confidence > 0 && confidence < 1)) throw std::invalid_argument("mean interval: confidence must be in (0, 1)");
  MeanInterval m;
  m.n = values.size();
  m.confidence = confidence;
  for (double v : values) m.mean += v;
  m.mean /= static_cast<double>(m.n);
  if (m.n < 2) {
    m.sd = m.low = m.high = std::numeric_limits<double>::quiet_NaN();
    return m;
  }
  double ss = 0;
  for (double v : values) ss += (v - m.mean) * (v - m.mean);
  m.sd = std::sqrt(ss / static_cast<double>(m.n - 1));
  const double half = student_t_quantile(0.5 + confidence / 2, static_cast<double>(m.n - 1)) * m.sd /
                      std::sqrt(static_cast<double>(m.n));
  m.low = m.mean - half;
  m.high = m.mean + half;
  return m;
}

}  // namespace crater::analysis
