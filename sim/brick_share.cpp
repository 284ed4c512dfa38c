#include "sim/brick_share.hpp"

#include <algorithm>
#include <stdexcept>
#include <unordered_set>

#include "sim/keep_rows.hpp"

namespace crater {

double max_grain_radius(const ParticleInit& bed) {
  double rmax = 0;
  for (std::size_t k = 0; k < bed.size(); ++k)
    if (bed.kind[k] == ParticleKind::grain) rmax = std::max(rmax, bed.radius[k]);
  return rmax;
}

double max_grain_radius(const CheckpointState& state) {
  double rmax = 0;
  for (std::size_t k = 0; k < state.id.size(); ++k)
    if (state.kind[k] == 0) rmax = std::max(rmax, state.radius[k]);
  return rmax;
}

void BrickShare::keep(ParticleInit& bed) const {
  const std::size_t n = bed.size();
  std::vector<std::uint8_t> mask(n);
  for (std::size_t k = 0; k < n; ++k) mask[k] = bed.kind[k] != ParticleKind::grain || holds(bed.position[3 * k], bed.position[3 * k + 1]);
  keep_rows(bed.id, 1, n, mask);
  keep_rows(bed.kind, 1, n, mask);
  keep_rows(bed.radius, 1, n, mask);
  keep_rows(bed.mass, 1, n, mask);
  keep_rows(bed.position, 3, n, mask);
  keep_rows(bed.velocity, 3, n, mask);
  keep_rows(bed.omega, 3, n, mask);
  keep_rows(bed.image, 3, n, mask);
}

void BrickShare::keep(CheckpointState& s) const {
  const int dim = s.dimension;
  const std::size_t n = s.id.size();
  std::size_t grains = 0;
  while (grains < n && s.kind[grains] == 0) ++grains;
  for (std::size_t k = grains; k < n; ++k)
    if (s.kind[k] == 0) throw std::logic_error("a checkpoint whose grains are not all before its intruder");
  if (s.sort_cell.empty())
    for (std::size_t k = 0; k < grains; ++k) s.sort_cell.push_back(k);
  std::vector<std::uint8_t> mask(n, 1);
  std::unordered_set<std::int64_t> kept, bodies;
  for (std::size_t k = grains; k < n; ++k) bodies.insert(s.id[k]);
  for (std::size_t k = 0; k < grains; ++k) {
    mask[k] = holds(s.position[k * static_cast<std::size_t>(dim)], s.position[k * static_cast<std::size_t>(dim) + 1]);
    if (mask[k]) kept.insert(s.id[k]);
  }
  for_each_particle_array(s, [&](auto& v, std::size_t stride) { keep_rows(v, stride, n, mask); });
  const std::vector<std::uint8_t> grain_mask(mask.begin(), mask.begin() + static_cast<std::ptrdiff_t>(grains));
  for_each_grain_array(s, [&](auto& v, std::size_t stride) { keep_rows(v, stride, grains, grain_mask); });
  // a contact's history with one of the share's grains, and the intruder's with the wall
  const std::size_t h = s.history_id_i.size();
  std::vector<std::uint8_t> hmask(h);
  for (std::size_t k = 0; k < h; ++k) {
    const std::int64_t a = s.history_id_i[k], b = s.history_id_j[k];
    hmask[k] = kept.count(a) || kept.count(b) || bodies.count(a);
  }
  for_each_history_array(s, [&](auto& v, std::size_t stride) { keep_rows(v, stride, h, hmask); });
  // (the pending dashpot work belongs to the energy ledger, which a run over ranks does not keep)
  s.damping_id_i.clear();
  s.damping_id_j.clear();
  s.damping_pending.clear();
}

}  // namespace crater
