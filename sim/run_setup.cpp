#include "sim/run_setup.hpp"

#include <algorithm>
#include <cmath>

#include "sim/lammps_data.hpp"

namespace crater {

bool scene_has_friction(const Scene& s) { return s.contact.mu > 0 || s.contact.k_t > 0; }

EngineConfig engine_config(const Scene& s, const DerivedParameters& p) {
  EngineConfig c;
  c.dt = p.dt;
  c.gravity = s.gravity;
  const int v = s.dimension - 1;
  c.box_lo = {0, 0, 0};
  c.box_hi = {s.box.width, s.dimension == 3 ? s.box.depth : s.box.height, s.dimension == 3 ? s.box.height : 0};
  c.box_hi[v] = s.box.height;
  c.periodic = {s.box.periodic_x, s.dimension == 3 && s.box.periodic_y, false};
  c.k_n = p.k_n;
  c.k_t = p.k_t;
  c.gamma_n = p.gamma_n;
  c.gamma_t = p.gamma_t;
  c.mu = p.mu;
  c.inertia_factor = p.inertia_factor;
  c.skin = 0.3 * p.d_p;
  c.intruder_skin = c.skin + 1.0 * p.d_p;
  c.max_overlap_fraction = s.guards.max_overlap;
  c.clip_normal_force = s.contact.clip_normal_force;
  c.full_step_dashpot = s.contact.full_step_dashpot;
  c.ledger = scene_needs_ledger(s);
  return c;
}

bool scene_needs_ledger(const Scene& s) {
  if (s.output.energy_csv || s.output.hdf5_interval > 0 || s.output.vtu_interval > 0) return true;
  for (const VideoSpec& v : s.videos)
    if (v.view == "quantity" && v.quantity == "dissipated") return true;
  return false;
}

std::unique_ptr<Engine> make_scene_engine(const Scene& s, const DerivedParameters& p, const ParticleInit& bed) {
  return make_scene_engine(s, p, bed, scene_needs_ledger(s));
}

std::unique_ptr<Engine> make_scene_engine(const Scene& s, const DerivedParameters& p, const ParticleInit& bed, bool ledger) {
  EngineConfig c = engine_config(s, p);
  c.ledger = ledger;
  return make_engine(s.dimension, s.contact.law, scene_has_friction(s), c, bed);
}

std::unique_ptr<Engine> restored_scene_engine(const Scene& s, const DerivedParameters& p, const CheckpointState& state,
                                              bool ledger) {
  auto e = make_scene_engine(s, p, ParticleInit{}, ledger);
  e->restore(state);
  return e;
}

ParticleInit bed_from_lammps_data(const Scene& s, const DerivedParameters& p) {
  LammpsData d = read_lammps_data(s.bed.file, s.dimension, s.grains.mass_model);
  const int v = s.dimension - 1;
  std::size_t grains = 0;
  for (std::size_t k = 0; k < d.particles.size(); ++k) {
    if (d.particles.kind[k] != ParticleKind::grain) continue;
    ++grains;
    const double* x = &d.particles.position[3 * k];
    const double r = d.particles.radius[k];
    if (x[v] - r < -0.5 * r || x[v] > s.box.height)
      throw InputError(s.bed.file + ": atom id " + std::to_string(d.particles.id[k]) +
                       " lies outside the scene's box vertically (wall at 0, [box] height " + std::to_string(s.box.height) + " m)");
    if (x[0] < -r || x[0] > s.box.width + r || (s.dimension == 3 && (x[1] < -r || x[1] > s.box.depth + r)))
      throw InputError(s.bed.file + ": atom id " + std::to_string(d.particles.id[k]) + " lies outside the scene's box horizontally");
  }
  if (static_cast<std::int64_t>(grains) != s.grains.count)
    throw InputError(s.where("grains", "count") + " = " + std::to_string(s.grains.count) + ": the LAMMPS data file " +
                     s.bed.file + " holds " + std::to_string(grains) + " grains; make them agree");
  (void)p;
  return d.particles;
}

IntruderPlacement place_intruder(const Scene& s, const DerivedParameters& p, const Snapshot& bed) {
  IntruderPlacement ip;
  const int dim = s.dimension, v = dim - 1;
  ip.radius = 0.5 * p.intruder_diameter;
  ip.mass = p.intruder_mass;
  std::array<double, 3> c{0.5 * s.box.width, dim == 3 ? 0.5 * s.box.depth : 0.0, 0.0};
  double top = 0;
  for (std::size_t k = 0; k < bed.particle_count(); ++k) {
    if (bed.kind[k] != ParticleKind::grain) continue;
    const double* x = &bed.position[3 * k];
    double h2 = 0;
    for (int d = 0; d < v; ++d) {
      double dx = x[d] - c[d];
      const double len = d == 0 ? s.box.width : s.box.depth;
      if (bed.periodic[d]) dx -= len * std::nearbyint(dx / len);
      h2 += dx * dx;
    }
    const double r = bed.radius[k];
    const double reach = ip.radius + r;
    if (h2 >= reach * reach) continue;
    // height of the intruder centre at which it would just touch this grain
    top = std::max(top, x[v] + std::sqrt(reach * reach - h2));
  }
  ip.surface_height = top - ip.radius;
  ip.position = c;
  ip.position[v] = top + s.intruder.gap_over_dp * p.d_p;
  ip.velocity = {0, 0, 0};
  ip.velocity[v] = -p.v0;
  if (ip.position[v] + ip.radius > s.box.height)
    throw InputError(s.where("box", "height") + ": the intruder placed above the bed (top at " +
                     std::to_string(ip.position[v] + ip.radius) + " m) does not fit the box; raise height");
  return ip;
}

}  // namespace crater
