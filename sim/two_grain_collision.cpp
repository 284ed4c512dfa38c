#include "sim/two_grain_collision.hpp"

#include <cmath>

namespace crater {

CollisionResult simulate_head_on(const NormalLaw& law, double m_eff, double r_eff, double speed) {
  // Overlap u and its rate w = du/dt; m_eff dw/dt = -F(u, w).
  auto force = [&](double u, double w) {
    double scale = law.law == ContactLaw::hertz ? std::sqrt(u * r_eff) : 1.0;
    double f = scale * (law.k_n * u + m_eff * law.gamma_n * w);
    return (law.clip && f < 0) ? 0.0 : f;
  };
  // Time scale of the undamped contact, to pick the step: Hooke pi sqrt(m/k);
  // Hertz 2.94 u_max / v with u_max = (5 m v^2 / (4 k sqrt(r)))^(2/5).
  double t_est;
  if (law.law == ContactLaw::hooke) {
    t_est = M_PI * std::sqrt(m_eff / law.k_n);
  } else {
    double umax = std::pow(5.0 * m_eff * speed * speed / (4.0 * law.k_n * std::sqrt(r_eff)), 0.4);
    t_est = 2.94 * umax / speed;
  }
  const double h = t_est / 200000.0;
  double u = 0, w = speed, t = 0, peak = 0;
  double a = -force(u, w) / m_eff;
  // Velocity Verlet with the velocity-dependent force taken at the half step.
  for (long k = 0; k < 100000000L; ++k) {
    double w_half = w + 0.5 * h * a;
    double u_new = u + h * w_half;
    if (u_new <= 0 && k > 0) {
      double frac = u / (u - u_new);  // linear interpolation of the crossing
      t += frac * h;
      return {t, w_half / speed < 0 ? -w_half / speed : 0.0, peak};
    }
    u = u_new;
    t += h;
    peak = std::max(peak, u);
    double a_new = -force(u, w_half) / m_eff;
    // one corrector pass so the damping force sees the end-of-step velocity
    double w_new = w_half + 0.5 * h * a_new;
    a_new = -force(u, w_new) / m_eff;
    w = w_half + 0.5 * h * a_new;
    a = a_new;
    if (w < 0 && u < peak * 1e-12) break;  // stuck at zero overlap (clipped, fully damped)
  }
  return {t, 0.0, peak};
}

}  // namespace crater
