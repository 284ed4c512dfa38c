#pragma once
// Per-grain scalars the views colour grains by. Each fills out[i] for every particle i of
// the snapshot (resized to particle_count(); no allocation once it has that size).
#include <vector>

#include "render/frame_geometry.hpp"
#include "sim/snapshot.hpp"

namespace crater {

// |v_i|, m/s (0 if the snapshot has no velocities).
void grain_speed(const Snapshot& s, std::vector<float>& out);
// Energy dissipated at the grain's contacts so far, J (0 if absent).
void grain_dissipated(const Snapshot& s, std::vector<float>& out);
// Contact pressure: sum over the grain's contacts of |F_n| divided by its surface,
// 2 pi R in 2D (N/m, force per unit perimeter) or 4 pi R^2 in 3D (Pa).
void grain_pressure(const Snapshot& s, std::vector<float>& out);
// In-plane principal stress difference sigma1 - sigma2 of the grain's mean stress
// sigma_ab = (1/V) sum_c r_a f_b (r from the centre to the contact point, f the force on the
// grain, symmetrised), V = pi R^2 (2D, N/m) or 4/3 pi R^3 (3D, Pa); in-plane = the view's
// horizontal and vertical axes. tensor: scratch (3 per grain), reused.
void grain_stress_difference(const Snapshot& s, const FrameGeometry& g, std::vector<double>& tensor,
                             std::vector<float>& out);
// Synthetic photoelastic brightness from the stress difference (docs/rendering.md):
// I = sin^2(pi (sigma1 - sigma2) / sigma_f), sigma_f = fringe * <sigma1 - sigma2> over the
// loaded grains of the frame (so the mean loaded grain sits at 1/fringe of a fringe order).
void photoelastic_intensity(const std::vector<float>& stress_difference, double fringe, std::vector<float>& out);

// The q-quantile (0..1) of values (the largest if q = 1); 0 for an empty set. scratch is reused.
double quantile(const std::vector<float>& values, double q, std::vector<float>& scratch);

}  // namespace crater
