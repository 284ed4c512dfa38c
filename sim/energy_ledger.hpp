#pragma once
// The energy ledger of DESIGN.md: state energies and running totals of the work of the
// dissipative forces, in J. total() is conserved to round-off (integration_loss holds
// Verlet's own error on the normal springs; see docs/engine.md).

namespace crater {

struct EnergyLedger {
  double kinetic_translation = 0;
  double kinetic_rotation = 0;
  double gravitational = 0;            // m g h, h above the bottom wall
  double elastic_normal = 0;           // springs of the normal contact law
  double elastic_tangential = 0;       // 1/2 k_t (scale) |s|^2 of the shear springs
  double dissipated_normal_damping = 0;
  double dissipated_tangential_damping = 0;
  double dissipated_sliding = 0;       // shear-spring energy lost: Coulomb rewind, rotation of the
                                       // history into the tangent plane, history deleted at separation,
                                       // (Hertz) the work of the stiffness that follows the overlap
  // Velocity Verlet's kinetic energy is 1/2 m v_{n-1/2}.v_{n+1/2} = 1/2 m v_n^2 - dt^2 |F_n|^2/(8m)
  // (and the same for spin): its change over a step is exactly the work of the forces over the
  // step's displacement. This is the (small, <= 0) difference, summed over particles.
  double verlet_kinetic_correction = 0;
  // Verlet's own error on the normal springs at the steps where contacts close or open: the
  // energy those steps removed (negative when they added energy), a running total. It
  // vanishes as dt^2 (the first and last step of a contact are where the discrete force
  // departs from the spring's), and tells how far a run's dt is from energy-exact.
  double integration_loss = 0;

  double total() const {
    return kinetic_translation + kinetic_rotation + gravitational + elastic_normal + elastic_tangential +
           dissipated_normal_damping + dissipated_tangential_damping + dissipated_sliding + verlet_kinetic_correction +
           integration_loss;
  }
};

}  // namespace crater
