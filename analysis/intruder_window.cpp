#include "analysis/intruder_window.hpp"

#include <cmath>
#include <stdexcept>

namespace crater::analysis {

std::vector<char> grains_near_intruder(const Snapshot& frame, double distance) {
  const std::size_t n = frame.particle_count();
  if (frame.kind.size() != n) throw std::invalid_argument("the frame carries no particle kinds (no intruder)");
  std::size_t intruder = n;
  for (std::size_t i = 0; i < n && intruder == n; ++i)
    if (frame.kind[i] == ParticleKind::intruder) intruder = i;
  if (intruder == n) throw std::invalid_argument("the frame has no intruder");
  std::vector<char> near(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (frame.kind[i] != ParticleKind::grain) continue;
    double r2 = 0;
    for (int k = 0; k < 3; ++k) {
      const double d = frame.nearest_image(k, frame.position[3 * i + k] - frame.position[3 * intruder + k]);
      r2 += d * d;
    }
    near[i] = std::sqrt(r2) - frame.radius[intruder] <= distance;
  }
  return near;
}

}  // namespace crater::analysis
