#pragma once
// vtu/crater_state.py: a ParaView (5.11 simple-module API) Python state that loads
// run.pvd beside it, draws grains as spheres of their radius and force chains as tubes
// whose radius grows with f_over_mean.
#include <string>

namespace crater {

struct ParaviewStateOptions {
  int dimension = 2;            // 2: 2D camera (looking down -z); 3: from the side (along +y, z up)
  double grain_radius = 0.1;    // m, the smallest grain radius: sets the tube radius
};

// Writes DIR/crater_state.py (DIR holds run.pvd).
void write_paraview_state_script(const std::string& dir, const ParaviewStateOptions& options);

}  // namespace crater
