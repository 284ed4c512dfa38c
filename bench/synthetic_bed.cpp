#include "bench/synthetic_bed.hpp"

#include <cmath>
#include <random>

namespace crater {

namespace {

void add_particle(Snapshot& s, ParticleKind kind, double r, double x, double y, double z, std::mt19937& rng) {
  std::normal_distribution<double> small(0.0, 1.0);
  s.id.push_back(static_cast<std::int64_t>(s.id.size()));
  s.kind.push_back(kind);
  s.radius.push_back(r);
  s.mass.push_back(r * r);
  for (double c : {x, y, z}) s.position.push_back(c);
  for (int k = 0; k < 3; ++k) s.velocity.push_back(s.dimension == 2 && k == 2 ? 0.0 : small(rng));
  for (int k = 0; k < 3; ++k) s.displacement.push_back(s.dimension == 2 && k == 2 ? 0.0 : 1e-3 * small(rng));
  s.dissipated.push_back(std::abs(small(rng)));
}

void add_contact(Snapshot& s, std::size_t i, std::size_t j, std::mt19937& rng) {
  std::exponential_distribution<double> force(1.0);
  s.contact_i.push_back(static_cast<std::int32_t>(i));
  s.contact_j.push_back(static_cast<std::int32_t>(j));
  double d[3];
  double n2 = 0;
  for (int k = 0; k < 3; ++k) {
    d[k] = s.position[3 * i + k] - s.position[3 * j + k];
    n2 += d[k] * d[k];
  }
  const double f = 100 * force(rng), n = std::sqrt(n2);
  for (int k = 0; k < 3; ++k) s.force_normal.push_back(f * d[k] / n);
  for (int k = 0; k < 3; ++k) s.force_tangential.push_back(0.0);
  s.overlap.push_back(1e-4);
  s.sliding.push_back(0);
}

// Displacements pushed away from the intruder, decaying over 5 m: a field with visible
// arrows at x40 (up to ~4 D_p long near the intruder).
void radial_displacement(Snapshot& s) {
  const std::size_t n = s.particle_count(), intruder = n - 1;
  for (std::size_t i = 0; i < intruder; ++i) {
    double d[3], r2 = 0;
    for (int k = 0; k < 3; ++k) {
      d[k] = s.position[3 * i + k] - s.position[3 * intruder + k];
      r2 += d[k] * d[k];
    }
    const double r = std::sqrt(r2);
    for (int k = 0; k < 3; ++k) s.displacement[3 * i + k] += 0.02 * std::exp(-r / 5.0) * d[k] / r;
  }
}

}  // namespace

Snapshot synthetic_bed_2d(std::size_t grains, unsigned seed) {
  std::mt19937 rng(seed);
  Snapshot s;
  s.dimension = 2;
  s.time = 1e-3;
  const std::size_t columns = 100;
  const double pitch = 0.28;
  const std::size_t rows = (grains + columns - 1) / columns;
  s.box_lo = {0, 0, -0.5};
  s.box_hi = {columns * pitch, 1000 * 0.2, 0.5};
  s.periodic = {true, false, false};
  for (std::size_t k = 0; k < grains; ++k) {
    const std::size_t row = k / columns, col = k % columns;
    const double x = (static_cast<double>(col) + 0.5 * static_cast<double>(row % 2)) * pitch;
    const double y = 0.14 + static_cast<double>(row) * pitch * 0.866;
    add_particle(s, ParticleKind::grain, k % 2 ? 0.14 : 0.1, x, y, 0.0, rng);
    // Contacts to the left neighbour and the one below: ~2 per grain.
    if (col > 0) add_contact(s, k, k - 1, rng);
    if (row > 0) add_contact(s, k, k - columns, rng);
  }
  const double top = 0.14 + static_cast<double>(rows) * pitch * 0.866;
  add_particle(s, ParticleKind::intruder, 1.0, 0.5 * columns * pitch, top + 1.0, 0.0, rng);
  radial_displacement(s);
  return s;
}

Snapshot synthetic_bed_3d(std::size_t grains, unsigned seed) {
  std::mt19937 rng(seed);
  Snapshot s;
  s.dimension = 3;
  s.time = 1e-3;
  const std::size_t side = 30;
  const double pitch = 0.2;
  const std::size_t layer = side * side;
  const std::size_t layers = (grains + layer - 1) / layer;
  s.box_lo = {0, 0, 0};
  s.box_hi = {side * pitch, side * pitch, 500 * pitch};
  s.periodic = {true, true, false};
  for (std::size_t k = 0; k < grains; ++k) {
    const std::size_t z = k / layer, y = (k % layer) / side, x = k % side;
    add_particle(s, ParticleKind::grain, 0.1, (x + 0.5) * pitch, (y + 0.5) * pitch, (z + 0.5) * pitch, rng);
    if (x > 0) add_contact(s, k, k - 1, rng);
    if (y > 0) add_contact(s, k, k - side, rng);
    if (z > 0) add_contact(s, k, k - layer, rng);
  }
  add_particle(s, ParticleKind::intruder, 1.0, 0.5 * side * pitch, 0.5 * side * pitch,
               static_cast<double>(layers) * pitch + 1.0, rng);
  radial_displacement(s);
  return s;
}

}  // namespace crater
