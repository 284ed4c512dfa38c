#pragma once
// The study's drag-law test (fig. 4). A drag F = f(z) + h V^2 with depth-independent h
// gives, at every fixed depth z, a + g = f(z)/m + (h/m) V^2: straight lines in V^2 with one
// common slope. Here a = dv_vertical/dt (upward positive, so a + g is the contact force per
// unit mass) and V the downward speed.
//
// Per run: the trajectory depth(t), V(t) is smoothed (centred moving average of the
// velocity), a is its central difference, and depth, V and a are interpolated at the first
// time the intruder reaches each chosen depth. Per depth: a straight-line fit of a + g
// against V^2 over the runs. Parallelism: the F-test of a common slope (ANCOVA),
//     F = ((RSS_common - RSS_separate)/(K - 1)) / (RSS_separate/(N - 2K)),
// RSS_separate the residuals of K independent lines, RSS_common of K lines sharing one
// slope (own intercepts), N points in all; p = P(F_{K-1, N-2K} > F).
#include <cstddef>
#include <string>
#include <vector>

#include "analysis/linear_fit.hpp"

namespace crater::analysis {

struct Trajectory {
  double label = 0;              // V0/V_a of the run
  std::vector<double> time;      // s
  std::vector<double> depth;     // m, positive downward from the launch height
  std::vector<double> velocity;  // m/s, vertical component (negative while falling)
};

struct DragLawPoint {
  double depth = 0, label = 0;
  double speed_squared = 0;  // V^2, m^2/s^2
  double a_plus_g = 0;       // m/s^2
  std::size_t run = 0;       // which run (index into the caller's list), for leave-one-run-out
};

struct DepthLine {
  double depth = 0;
  LinearFit fit;  // a + g = intercept + slope V^2; slope in 1/m
};

struct DragLawTest {
  std::vector<DragLawPoint> points;
  std::vector<DepthLine> lines;  // depths with at least 3 runs reaching them
  double common_slope = 0;       // 1/m
  double f_statistic = 0, dof1 = 0, dof2 = 0, p_value = 1;
  double significance = 0.05;
  bool parallel = true;  // p >= significance
  std::string verdict;
};

// Velocity smoothed over 2 smoothing_half_width + 1 samples before differentiating.
std::vector<DragLawPoint> sample_at_depths(const Trajectory& run, const std::vector<double>& depths, double gravity,
                                           std::size_t smoothing_half_width);

// Throws std::invalid_argument when fewer than 2 depths have 3 runs (no test possible).
DragLawTest test_drag_law(const std::vector<DragLawPoint>& points, double significance = 0.05);

// Default depths: count depths evenly spaced over [0.2, 0.8] of the smallest final depth
// among the runs (so that every run reaches every depth).
std::vector<double> default_depths(const std::vector<Trajectory>& runs, int count = 4);

}  // namespace crater::analysis
