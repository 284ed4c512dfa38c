#include "analysis/dissipation_map.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace crater::analysis {

DissipationMap dissipation_map(const Snapshot& frame, std::size_t nx) {
  const std::size_t n = frame.particle_count();
  if (frame.dissipated.size() != n || n == 0) throw std::invalid_argument("frame has no per-grain dissipation");
  if (nx == 0) throw std::invalid_argument("dissipation map: nx must be > 0");
  const int up = frame.dimension == 2 ? 1 : 2;
  auto is_grain = [&](std::size_t i) { return frame.kind.size() != n || frame.kind[i] == ParticleKind::grain; };
  DissipationMap m;
  m.nx = nx;
  m.x_lo = frame.box_lo[0];
  m.x_hi = frame.box_hi[0];
  m.h_lo = frame.box_lo[up];
  double top = m.h_lo;
  double x_min = INFINITY, x_max = -INFINITY;
  for (std::size_t i = 0; i < n; ++i) {
    if (!is_grain(i)) continue;
    top = std::max(top, frame.position[3 * i + up] + frame.radius[i]);
    x_min = std::min(x_min, frame.position[3 * i] - frame.radius[i]);
    x_max = std::max(x_max, frame.position[3 * i] + frame.radius[i]);
  }
  if (!(m.x_hi > m.x_lo)) {
    m.x_lo = x_min;
    m.x_hi = x_max;
  }  // box unknown: grain extent
  if (!(m.x_hi > m.x_lo) || !(top > m.h_lo)) throw std::invalid_argument("dissipation map: empty bed extent");
  const double cell = (m.x_hi - m.x_lo) / nx;
  m.nh = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil((top - m.h_lo) / cell)));
  m.h_hi = m.h_lo + m.nh * cell;
  const double depth = frame.dimension == 3 ? frame.box_hi[1] - frame.box_lo[1] : 1.0;
  m.cell_measure = cell * cell * (frame.dimension == 3 ? depth : 1.0);
  m.energy.assign(m.nx * m.nh, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    if (!is_grain(i)) continue;
    double x = frame.position[3 * i];
    if (frame.periodic[0])
      x = m.x_lo + std::fmod(std::fmod(x - m.x_lo, m.x_hi - m.x_lo) + (m.x_hi - m.x_lo), m.x_hi - m.x_lo);
    const auto ix = static_cast<std::size_t>(std::clamp((x - m.x_lo) / cell, 0.0, static_cast<double>(m.nx - 1)));
    const auto ih = static_cast<std::size_t>(
        std::clamp((frame.position[3 * i + up] - m.h_lo) / cell, 0.0, static_cast<double>(m.nh - 1)));
    m.energy[ih * m.nx + ix] += frame.dissipated[i];
    m.total += frame.dissipated[i];
  }
  return m;
}

}  // namespace crater::analysis
