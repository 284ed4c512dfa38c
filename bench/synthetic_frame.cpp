// Synthetic bed frames; see synthetic_frame.hpp.
#include "bench/synthetic_frame.hpp"

#include <cmath>
#include <random>

namespace crater {

namespace {

void push3(std::vector<double>& v, double x, double y, double z) {
  v.push_back(x);
  v.push_back(y);
  v.push_back(z);
}

}  // namespace

Snapshot make_synthetic_frame(int dimension, std::int64_t grains, std::uint64_t seed, std::int64_t step) {
  constexpr double kDiameter = 0.2;  // m, the study's D_p
  Snapshot s;
  s.dimension = dimension;
  s.step = step;
  s.time = 1e-5 * static_cast<double>(step);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.01 * kDiameter, 0.01 * kDiameter);
  std::lognormal_distribution<double> force(0.0, 1.0);  // N; contact forces are broad
  std::normal_distribution<double> speed(0.0, 0.1);    // m/s

  // Lattice: nx (x ny in 3D) grains per layer, as wide as the reference beds (100 D in
  // 2D, 30 D x 30 D in 3D).
  const std::int64_t nx = dimension == 2 ? 100 : 30, ny = dimension == 2 ? 1 : 30;
  const std::int64_t layers = std::max<std::int64_t>(1, grains / (nx * ny));
  const std::int64_t n = layers * nx * ny;
  const int up = dimension == 2 ? 1 : 2;
  auto index = [&](std::int64_t ix, std::int64_t iy, std::int64_t iz) { return (iz * ny + iy) * nx + ix; };
  for (std::int64_t iz = 0; iz < layers; ++iz)
    for (std::int64_t iy = 0; iy < ny; ++iy)
      for (std::int64_t ix = 0; ix < nx; ++ix) {
        double p[3] = {(static_cast<double>(ix) + 0.5) * kDiameter, 0.0, 0.0};
        p[0] += jitter(rng);
        if (dimension == 3) p[1] = (static_cast<double>(iy) + 0.5) * kDiameter + jitter(rng);
        p[up] = (static_cast<double>(iz) + 0.5) * kDiameter * 0.999;
        p[up] += jitter(rng);
        s.id.push_back(index(ix, iy, iz) + 1);
        s.kind.push_back(ParticleKind::grain);
        s.radius.push_back(0.5 * kDiameter * (1.0 + 0.4 * static_cast<double>((ix + iz) % 2)));
        s.mass.push_back(0.133);
        push3(s.position, p[0], p[1], p[2]);
        // Drawn one by one: the order of function arguments is unspecified.
        double r[9];
        for (double& x : r) x = speed(rng);
        const bool d3 = dimension == 3;
        push3(s.velocity, r[0], r[1], d3 ? r[2] : 0.0);
        push3(s.omega, d3 ? r[3] : 0.0, d3 ? r[4] : 0.0, r[5]);
        push3(s.displacement, 1e-3 * r[6], 1e-3 * r[7], d3 ? 1e-3 * r[8] : 0.0);
        s.dissipated.push_back(std::abs(speed(rng)));
      }
  // The intruder, 10 D across, above the bed centre.
  s.id.push_back(n + 1);
  s.kind.push_back(ParticleKind::intruder);
  s.radius.push_back(5 * kDiameter);
  s.mass.push_back(100 * 0.133);
  push3(s.position, 0.5 * static_cast<double>(nx) * kDiameter, dimension == 3 ? 0.5 * static_cast<double>(ny) * kDiameter : 0.0, 0.0);
  s.position[s.position.size() - 3 + up] = (static_cast<double>(layers) + 6.0) * kDiameter;
  push3(s.velocity, 0, 0, 0);
  s.velocity[s.velocity.size() - 3 + up] = -30.0;
  push3(s.omega, 0, 0, 0);
  push3(s.displacement, 0, 0, 0);
  s.dissipated.push_back(0.0);

  auto add_contact = [&](std::int64_t i, std::int64_t j, const double* normal) {
    s.contact_i.push_back(static_cast<std::int32_t>(i));
    s.contact_j.push_back(static_cast<std::int32_t>(j));
    const double fn = force(rng);
    const double ft = 0.3 * fn * jitter(rng) / (0.01 * kDiameter);
    // A tangent perpendicular to the normal: (n rotated in the vertical plane).
    const double t[3] = {-normal[up], 0.0, 0.0};
    push3(s.force_normal, fn * normal[0], fn * normal[1], fn * normal[2]);
    double tt[3] = {t[0], t[1], t[2]};
    tt[up] = normal[0];
    push3(s.force_tangential, ft * tt[0], ft * tt[1], ft * tt[2]);
    s.overlap.push_back(1e-4 * fn);
    s.sliding.push_back(static_cast<std::uint8_t>(std::abs(ft) >= 0.5 * fn));
  };
  const double along_x[3] = {-1, 0, 0}, along_y[3] = {0, -1, 0};
  double along_up[3] = {0, 0, 0};
  along_up[up] = -1;
  double wall_normal[3] = {0, 0, 0};
  wall_normal[up] = 1;
  for (std::int64_t iz = 0; iz < layers; ++iz)
    for (std::int64_t iy = 0; iy < ny; ++iy)
      for (std::int64_t ix = 0; ix < nx; ++ix) {
        const std::int64_t i = index(ix, iy, iz);
        if (ix + 1 < nx) add_contact(i, index(ix + 1, iy, iz), along_x);
        if (dimension == 3 && iy + 1 < ny) add_contact(i, index(ix, iy + 1, iz), along_y);
        if (iz + 1 < layers) add_contact(i, index(ix, iy, iz + 1), along_up);
        if (iz == 0) add_contact(i, kWallIndex, wall_normal);
      }
  s.box_lo = {0, 0, 0};
  s.box_hi = {static_cast<double>(nx) * kDiameter, dimension == 3 ? static_cast<double>(ny) * kDiameter : 0.0, 0.0};
  s.box_hi[up] = 1000 * kDiameter;
  s.periodic = {true, dimension == 3, false};
  return s;
}

}  // namespace crater
