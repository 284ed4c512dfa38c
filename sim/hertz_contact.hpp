#pragma once
// Hertzian contact, LAMMPS pair gran/hertz/history and fix wall/gran hertz/history: the
// Hooke normal and tangential forces multiplied by sqrt(delta R_i R_j / (R_i + R_j))
// (against a wall sqrt(delta R_i)). Units: k in Pa (N/m^2), gamma in 1/(s m).
#include <cmath>

#include "sim/double_lanes.hpp"

namespace crater {

struct HertzContact {
  static constexpr bool is_hertz = true;
  static constexpr bool full_step_dashpot = false;  // LAMMPS: the dashpots see v(t - dt/2)
  double k_n = 0, k_t = 0, gamma_n = 0, gamma_t = 0, mu = 0;
  bool clip_normal = false;  // clip the damped normal force at zero ([contact] clip_normal_force)

  // Same operation order as LAMMPS: sqrt((radsum - r) * radi * radj / radsum). T: double,
  // or lanes of them (double_lanes.hpp) for the hand-vectorised pair kernel.
  template <class T>
  static T pair_scale(T overlap, T ri, T rj, T radsum) {
    return square_root(overlap * ri * rj / radsum);
  }
  static double wall_scale(double overlap, double r) { return std::sqrt(overlap * r); }

  // Elastic normal energy: integral of k_n sqrt(R_eff) delta^1.5 = 2/5 k_n sqrt(R_eff) delta^2.5.
  double normal_energy(double overlap, double reff) const {
    return 0.4 * k_n * std::sqrt(reff * overlap) * overlap * overlap;
  }
};

}  // namespace crater
