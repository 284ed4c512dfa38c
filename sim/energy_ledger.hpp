#pragma once
// The energy ledger of DESIGN.md: state energies and running totals of the work of the
// dissipative forces, in J. total() is conserved up to the integration error.

namespace crater {

struct EnergyLedger {
  double kinetic_translation = 0;
  double kinetic_rotation = 0;
  double gravitational = 0;            // m g h, h above the bottom wall
  double elastic_normal = 0;           // springs of the normal contact law
  double elastic_tangential = 0;       // 1/2 k_t (scale) |s|^2 of the shear springs
  double dissipated_normal_damping = 0;
  double dissipated_tangential_damping = 0;
  double dissipated_sliding = 0;       // Coulomb sliding (spring energy lost at the rewind)

  double total() const {
    return kinetic_translation + kinetic_rotation + gravitational + elastic_normal + elastic_tangential +
           dissipated_normal_damping + dissipated_tangential_damping + dissipated_sliding;
  }
};

}  // namespace crater
