#pragma once
// Everything DESIGN.md section 1 derives from a scene, computed once and printed by
// `crater info` and at the top of every run log. SI units.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sim/scene.hpp"

namespace crater {

struct DerivedParameters {
  double d_p = 0;                    // smallest grain diameter, m
  double d_max = 0;                  // largest grain diameter, m
  double density = 0;                // kg/m^3 (sphere) or kg/m^2 (disc)
  std::vector<double> grain_mass;    // kg, per scene diameter
  double m_smallest = 0;             // mass of the smallest grain, kg
  // The study's m_g: the MASS PER UNIT AREA of the smallest grain, m_smallest / (pi R_p^2),
  // kg/m^2 (LAMMPS's default density 1 and D_p = 0.2 m give 0.13333, the study's 0.133).
  double m_g = 0;
  double m_eff = 0;                  // effective mass of the smallest pair, kg
  double r_eff = 0;                  // R_i R_j/(R_i+R_j) of that pair, m
  double inertia_factor = 0.4;       // I = factor m r^2

  double k_n = 0, k_t = 0, gamma_n = 0, gamma_t = 0, mu = 0;
  double restitution = 0;            // e of the smallest pair (at reference_speed for Hertz)
  bool gamma_n_derived = false;      // true when e was given and gamma_n derived

  double reference_speed = 0;        // m/s, the speed t_col is taken at (Hertz)
  double t_col = 0;                  // s, smallest pair (Hertz: at reference_speed)
  double dt = 0;                     // s
  double dt_stable = 0;              // s, stability limit 2/omega_max of velocity Verlet
  double stiffness_scale = 0;        // N/m: k_n (Hooke) or k_n D_p (Hertz)
  double v_a = 0;                    // m/s, sqrt(stiffness_scale / m_g), the study's V_a
  double grain_speed = 0;            // m/s, D_p sqrt(stiffness_scale / m_smallest): a grain's length per its contact time

  bool has_intruder = false;
  double v0 = 0, v0_over_va = 0;     // m/s, and in units of V_a
  double v0_over_grain_speed = 0;    // V0 / (D_p sqrt(k/m)), V0 in grain units
  double intruder_diameter = 0, intruder_mass = 0;
  double beta = 1;                   // 1 Hooke, 1.5 Hertz
  double p_beta = 0;                 // P(beta) of the study
  double b_study = 0;                // P(beta) (V0/V_a)^(2/(beta+1))
  double b_measured = 0;             // t_col(V0) V0 / D_p from a two-grain collision at V0
  double t_col_at_v0 = 0;            // s

  std::int64_t grain_count = 0;
  std::int64_t steps = 0;            // 0: until the intruder rests or max_time
  double duration = 0;               // s
  std::size_t memory_bytes = 0;      // estimate for a run
};

// Throws InputError (naming the key) when the scene is inconsistent: a bed that cannot fit
// the box, a time step above the stable limit, ...
DerivedParameters derive_parameters(const Scene& scene);

// P(beta) = (pi(beta+1)/16)^(1/(beta+1)) 4 sqrt(pi) Gamma(1+1/(beta+1)) / Gamma(1/2+1/(beta+1)).
double study_p_beta(double beta);

// gamma_n from e for the Hooke law: 2 sqrt(k_n/m_eff)(-ln e)/sqrt(pi^2 + ln^2 e).
double hooke_gamma_from_restitution(double k_n, double m_eff, double e);
// Hooke collision time pi / sqrt(k_n/m_eff - gamma_n^2/4) (s); 0 if overdamped.
double hooke_collision_time(double k_n, double m_eff, double gamma_n);

// Grain mass of diameter d (m) under the scene's convention, computed as LAMMPS does.
double grain_mass(int dimension, MassModel model, double density, double diameter);

// A multi-line, human-readable listing of every derived parameter.
std::string describe(const Scene& scene, const DerivedParameters& p);

}  // namespace crater
