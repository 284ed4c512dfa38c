#include "analysis/bottom_displacement.hpp"

#include <stdexcept>
#include <unordered_map>

namespace crater::analysis {
namespace {

int up_axis(const Snapshot& s) { return s.dimension == 3 ? 2 : 1; }
bool is_grain(const Snapshot& s, std::size_t i) {
  return s.kind.size() != s.particle_count() || s.kind[i] == ParticleKind::grain;
}

LayerDisplacement finish(double sum, std::size_t count) {
  if (count == 0) throw std::invalid_argument("no grain lies in the bottom layers");
  return {sum / static_cast<double>(count), count};
}

}  // namespace

LayerDisplacement bottom_layer_displacement(const Snapshot& frame, double layer_height) {
  const std::size_t n = frame.particle_count();
  if (frame.displacement.size() != 3 * n) throw std::invalid_argument("the frame carries no displacement field");
  const int up = up_axis(frame);
  const double wall = frame.box_lo[up];
  double sum = 0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!is_grain(frame, i)) continue;
    const double u = frame.displacement[3 * i + up];
    if (frame.position[3 * i + up] - u - wall >= layer_height) continue;
    sum += u;
    ++count;
  }
  return finish(sum, count);
}

LayerDisplacement bottom_layer_displacement(const Snapshot& frame, const Snapshot& reference, double layer_height) {
  const int up = up_axis(reference);
  const double wall = reference.box_lo[up];
  std::unordered_map<std::int64_t, double> reference_height;
  for (std::size_t i = 0; i < reference.particle_count(); ++i)
    if (is_grain(reference, i) && reference.position[3 * i + up] - wall < layer_height)
      reference_height[reference.id[i]] = reference.position[3 * i + up];
  double sum = 0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < frame.particle_count(); ++i) {
    const auto r = reference_height.find(frame.id[i]);
    if (r == reference_height.end() || !is_grain(frame, i)) continue;
    sum += frame.position[3 * i + up] - r->second;
    ++count;
  }
  return finish(sum, count);
}

}  // namespace crater::analysis
