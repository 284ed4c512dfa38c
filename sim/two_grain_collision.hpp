#pragma once
// A head-on two-body collision under the normal part of a contact law, integrated
// finely: the measured collision time and restitution that B and the Hertz time step
// are derived from. Units SI.
#include "sim/scene.hpp"

namespace crater {

struct NormalLaw {
  ContactLaw law = ContactLaw::hooke;
  double k_n = 0;      // N/m or Pa
  double gamma_n = 0;  // 1/s or 1/(s m)
  bool clip = false;
};

struct CollisionResult {
  double contact_time = 0;   // s, from first touch to separation
  double restitution = 0;    // separation speed / approach speed
  double peak_overlap = 0;   // m
};

// m_eff: effective mass (kg); r_eff: R_i R_j / (R_i + R_j) (m; for a wall, R_i);
// speed: approach speed (m/s).
CollisionResult simulate_head_on(const NormalLaw& law, double m_eff, double r_eff, double speed);

}  // namespace crater
