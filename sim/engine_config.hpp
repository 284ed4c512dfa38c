#pragma once
// What an engine needs from a scene, after derivation: SI units.
#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace crater {

// A run stopped by a guard (NaN, runaway overlap, a grain leaving the box). The message
// names the step, the particle id, the quantity and what to change. Exit status 1.
struct RunError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct EngineConfig {
  double dt = 0;                      // s
  double gravity = 0;                 // m/s^2, along -vertical
  std::array<double, 3> box_lo{0, 0, 0}, box_hi{0, 0, 0};  // m; vertical lo is the bottom wall
  std::array<bool, 3> periodic{true, true, false};         // horizontal axes; false = walls
  double k_n = 0, k_t = 0, gamma_n = 0, gamma_t = 0, mu = 0;
  double inertia_factor = 0.4;        // I = factor m r^2 (0.4 sphere, 0.5 disc)
  double skin = 0;                    // m, Verlet skin of the grain list
  double intruder_skin = 0;           // m, skin of the intruder's list
  // m, the skin that sizes the spatial sort's cells (2 r_max + sort_skin; < 0: the list's skin).
  // The grains' order is that of these cells, and the sums over all grains (FIRE's power, the
  // bed statistics) run in it: with a run's sort_skin, an engine with thinner lists keeps a
  // run's order of the grains.
  double sort_skin = -1;
  double max_overlap_fraction = 0.5;  // of the smaller diameter
  bool ledger = true;                 // keep the energy ledger
  bool clip_normal_force = false;
  bool full_step_dashpot = false;     // dashpots see the predicted v(t + dt), not v(t + dt/2)
};

}  // namespace crater
