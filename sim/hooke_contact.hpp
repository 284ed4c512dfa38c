#pragma once
// Linear spring-dashpot contact, LAMMPS pair gran/hooke/history and fix wall/gran
// hooke/history: F_n = k_n delta - m_eff gamma_n v_n; F_t = -(k_t s + m_eff gamma_t v_t).
// Units: k in N/m, gamma in 1/s.

namespace crater {

struct HookeContact {
  static constexpr bool is_hertz = false;
  static constexpr bool full_step_dashpot = false;  // LAMMPS: the dashpots see v(t - dt/2)
  double k_n = 0, k_t = 0, gamma_n = 0, gamma_t = 0, mu = 0;
  bool clip_normal = false;  // clip the damped normal force at zero ([contact] clip_normal_force)

  // Factor multiplying the whole normal and tangential force: 1 for Hooke. Exact in
  // floating point, so the generic kernel rounds exactly as LAMMPS's Hooke code does.
  static constexpr double pair_scale(double /*overlap*/, double /*ri*/, double /*rj*/, double /*radsum*/) { return 1.0; }
  static constexpr double wall_scale(double /*overlap*/, double /*r*/) { return 1.0; }

  // Elastic normal energy of an overlap (J), for the energy ledger.
  double normal_energy(double overlap, double /*reff*/) const { return 0.5 * k_n * overlap * overlap; }
};

}  // namespace crater
