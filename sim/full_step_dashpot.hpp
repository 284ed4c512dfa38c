#pragma once
// A contact law whose dashpots see the predicted end-of-step velocity
// v(t + dt) ~ v(t + dt/2) + dt F(t) / (2 m) instead of LAMMPS's half-step velocity
// v(t + dt/2) ([contact] dashpot = "full_step"). With the half-step velocity, velocity
// Verlet solves m d'' = -k d - m gamma d'(t - dt/2): a first-order error in dt in the
// collision time and the restitution (1.2e-3 and 3.6e-4 at dt = t_col/50, e = 0.9). With
// the prediction the error of the damping force is O(dt^2) per step, and the scheme is
// second order again (docs/engine.md). The springs, the shear-history increment
// (v_t(t + dt/2) dt, the exact displacement of the step) and everything else are LAMMPS's.
// Not LAMMPS: runs with it do not match LAMMPS to round-off.

namespace crater {

template <class Law>
struct FullStepDashpot : Law {
  static constexpr bool full_step_dashpot = true;
};

}  // namespace crater
