#pragma once
// Normal-force anisotropy of the contact network (DESIGN.md section 1; the study's fig. 3).
//
// Contacts are grouped into N_g orientation bins, each contact counted twice (with n and
// -n, so the distribution is centrosymmetric). The tensor is
//     xi_ab = (1/N_g) sum over non-empty bins g of  fbar_g  n_a(g) n_b(g)
// with fbar_g the mean normal force of the bin and n(g) the unit vector of the bin's mean
// orientation. Empty bins contribute nothing. xi approximates (1/|S|) integral of fbar(n) n n
// over the unit circle / sphere, so the count of contacts per direction drops out: this is
// the anisotropy of the mean force, not of the contact fabric.
//
// Normalisation: write fbar(n) = f0 (1 + A_ab n_a n_b) with A deviatoric. Then
//     2D: xi = f0 (I/2 + A/4),     so A = 4    dev(xi) / tr(xi)
//     3D: xi = f0 (I/3 + 2A/15),   so A = 15/2 dev(xi) / tr(xi)
// and a_n is the largest eigenvalue of A: the relative excess of the mean normal force along
// the principal direction over its orientation average. In 2D this is exactly the study's
//     a_n = 2 sqrt((xi11 - xi22)^2 + 4 xi12^2) / (xi11 + xi22),  tan 2 theta_f = 2 xi12 / (xi11 - xi22)
// (fbar = f0 (1 + a_n cos 2(theta - theta_f))); in 3D an axisymmetric
// fbar = f0 (1 + a_n (3 cos^2 psi - 1)/2) gives back a_n.
// theta_f: the principal direction's angle above the horizontal, degrees. 2D: angle from +x
// in [0, 180) (90 = vertical). 3D: elevation above the x-y plane in [0, 90] (90 = vertical).
#include <array>
#include <cstddef>
#include <vector>

#include "sim/snapshot.hpp"

namespace crater::analysis {

struct ContactNormalForce {
  std::array<double, 3> normal;  // unit vector (z = 0 in 2D)
  double force;                  // normal force along it, N (signed: negative is tension)
};

struct OrientationBins {
  int count_2d = 36;      // N_g in 2D: bins of 10 degrees over [0, 2 pi)
  int polar_3d = 12;      // 3D: bands of equal solid angle (uniform in cos psi) ...
  int azimuthal_3d = 24;  // ... times sectors in azimuth: N_g = polar * azimuthal
};

struct Anisotropy {
  double a_n = 0;              // see above
  double theta_f_deg = 0;      // see above
  std::array<double, 9> xi{};  // xi_ab, row-major 3x3 (2D: only the 2x2 block), N
  std::size_t contacts = 0;    // contacts used (each counted once)
  int bins_used = 0;           // non-empty bins
};

// dimension 2 or 3. Throws std::invalid_argument if no contact carries force.
Anisotropy force_anisotropy(const std::vector<ContactNormalForce>& contacts, int dimension,
                            const OrientationBins& bins = {});

// The grain-grain contacts of a frame (wall and intruder contacts left out: the study's
// "force network" is the bed's), normal from the grain centres (periodic minimum image),
// force = F_n . n.
std::vector<ContactNormalForce> grain_contact_forces(const Snapshot& frame);
// The same, only the contacts of the grains flagged in keep (one flag per particle, e.g.
// grains_near_intruder): contacts with at least one end flagged.
std::vector<ContactNormalForce> grain_contact_forces(const Snapshot& frame, const std::vector<char>& keep);

}  // namespace crater::analysis
