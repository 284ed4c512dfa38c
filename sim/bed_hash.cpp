#include "sim/bed_hash.hpp"

#include "sim/bed_preparation.hpp"

#include <cstdint>
#include <cstdio>
#include <sstream>

namespace crater {

std::string bed_hash(const Scene& s, const DerivedParameters& p) {
  std::ostringstream o;
  o.precision(17);
  o << "crater-bed-v2|" << s.dimension << '|' << s.grains.count << '|';
  for (double d : s.grains.diameters) o << d << ',';
  o << '|';
  for (double f : s.grains.fractions) o << f << ',';
  o << '|' << p.density << '|' << static_cast<int>(s.grains.mass_model) << '|' << s.grains.seed << '|' << s.box.width << '|'
    << s.box.depth << '|' << s.box.height << '|' << s.box.periodic_x << s.box.periodic_y << '|' << static_cast<int>(s.contact.law)
    << '|' << p.k_n << '|' << p.k_t << '|' << p.gamma_n << '|' << p.gamma_t << '|' << p.mu << '|' << s.contact.clip_normal_force << '|'
    << s.gravity << '|' << p.dt << '|' << s.bed.layers << '|' << s.bed.settle_time;
  // added after v2 beds were cached: only scenes that set it hash differently
  if (s.bed.pour_mu) o << "|pour_mu=" << *s.bed.pour_mu;
  if (s.contact.full_step_dashpot) o << "|dashpot=full_step";  // only when set: other cached beds stay valid
  if (s.bed.source == BedSource::pack) o << "|pack-v1=" << s.bed.packing_fraction;  // the protocol's version and target
  // and how the settling ends where round-off may stop it above 1e-9 (bed_preparation.cpp)
  if (settle_force_floor(s, p, estimated_bed_height(s, grains_of_scene(s, p))) > 1e-9) o << "|settle=floor-v2";
  // v3: settling at min(t_col/6, dt_s/4), no grain above 1e-5 of its weight, the grains on a
  // hinge relaxed on their own; v4: a damped settling whose mean stops falling near rest goes
  // on under FIRE; v5: lists of skin 0.05 D_p (the same physics, but a contact that forms
  // between two list builds is summed in another order, so the bed differs in its bits);
  // v6: grains sorted by (cell, id), ties no longer by their order before the sort (the
  // order of a decomposed run, grain_halo.hpp; again other bits)
  // (a bed cached by an earlier protocol is prepared again)
  o << "|settle-v6";
  // FNV-1a, 64 bit
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : o.str()) { h ^= c; h *= 1099511628211ull; }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace crater
