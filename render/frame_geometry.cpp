#include "render/frame_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace crater {

void FrameGeometry::minimum_image(const Snapshot& s, const double* a, const double* b, double out[3]) const {
  for (int k = 0; k < 3; ++k) out[k] = s.nearest_image(k, b[k] - a[k]);
}

void compute_frame_geometry(const Snapshot& s, double slab, FrameGeometry& g) {
  const std::size_t n = s.particle_count();
  g.horizontal = 0;
  g.vertical = s.dimension == 3 ? 2 : 1;
  g.depth = s.dimension == 3 ? 1 : 2;
  g.wall = s.box_lo[g.vertical];
  g.intruder = -1;
  double r_min = std::numeric_limits<double>::infinity(), r_sum = 0, top = g.wall;
  std::size_t grains = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (s.kind[i] == ParticleKind::intruder) {
      g.intruder = static_cast<std::int64_t>(i);
      continue;
    }
    r_min = std::min(r_min, s.radius[i]);
    r_sum += s.radius[i];
    ++grains;
    top = std::max(top, s.position[3 * i + g.vertical] + s.radius[i]);
  }
  g.d_p = grains ? 2 * r_min : 1.0;
  g.mean_radius = grains ? r_sum / static_cast<double>(grains) : 0.5;
  g.bed_top = top;
  for (int k = 0; k < 3; ++k) g.axis_point[k] = 0.5 * (s.box_lo[k] + s.box_hi[k]);
  if (g.intruder >= 0)
    for (int k = 0; k < 3; ++k) g.axis_point[k] = s.position[3 * static_cast<std::size_t>(g.intruder) + k];

  g.visible.assign(n, 1);
  if (s.dimension == 3 && slab > 0) {
    const double half = 0.5 * slab * g.d_p;
    for (std::size_t i = 0; i < n; ++i) {
      if (static_cast<std::int64_t>(i) == g.intruder) continue;
      g.visible[i] = std::abs(s.nearest_image(g.depth, s.position[3 * i + g.depth] - g.axis_point[g.depth])) <= half;
    }
  }
}

}  // namespace crater
