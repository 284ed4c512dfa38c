#pragma once
// Which depths lie past the peak transient, for the drag-law test: just after the impact
// the force on the intruder spikes (the study's early peak) and relaxes; a drag law
// F = f(z) + h V^2 speaks of the motion after that, so the test samples only depths a
// run reaches once its transient is over.
//
// Per run, on the same a + g the drag-law test samples (the velocity smoothed over
// 2 w + 1 samples, differentiated, plus g): the transient peaks at the largest a + g and
// ends at the first later sample where a + g has fallen below fraction x that peak. The
// run's transient depth z_t is the deepest it has been by then. A run contributes a point
// at depth z only when z > z_t (it gets there after its transient); a run whose a + g
// never falls that far contributes none.
#include <cstddef>
#include <vector>

#include "analysis/drag_law_test.hpp"

namespace crater::analysis {

struct PeakTransient {
  double peak_time = 0;      // s
  double peak_a_plus_g = 0;  // m/s^2
  bool ended = false;        // a + g fell below fraction x peak within the record
  double end_time = 0;       // s (the last sample's time when not ended)
  double end_depth = 0;      // m, z_t: the deepest point reached by end_time
  double final_depth = 0;    // m, the deepest point of the whole record
};

// fraction in (0, 1). Throws std::invalid_argument with fewer than 3 samples or a
// fraction outside (0, 1).
PeakTransient peak_transient(const Trajectory& run, double gravity, std::size_t smoothing_half_width, double fraction);

// count depths evenly over [z_t + 0.2 (z_f - z_t), z_t + 0.8 (z_f - z_t)], z_t the deepest
// transient depth and z_f the shallowest final depth among the runs whose transient ended,
// so that every such run reaches every depth after its transient. Empty when no transient
// ended or z_f <= z_t.
std::vector<double> depths_past_transients(const std::vector<PeakTransient>& runs, int count = 4);

}  // namespace crater::analysis
