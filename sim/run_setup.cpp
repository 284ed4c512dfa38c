#include "sim/run_setup.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sim/bed_hash.hpp"
#include "sim/lammps_data.hpp"

namespace crater {

bool scene_has_friction(const Scene& s) { return s.contact.mu > 0 || s.contact.k_t > 0; }

EngineConfig engine_config(const Scene& s, const DerivedParameters& p, double skin_over_dp) {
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
  c.skin = skin_over_dp * p.d_p;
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
  return make_scene_engine(s, c, bed);
}

std::unique_ptr<Engine> restored_scene_engine(const Scene& s, const DerivedParameters& p, const CheckpointState& state,
                                              bool ledger) {
  EngineConfig c = engine_config(s, p);
  c.ledger = ledger;
  return restored_scene_engine(s, c, state);
}

std::unique_ptr<Engine> make_scene_engine(const Scene& s, const EngineConfig& c, const ParticleInit& bed) {
  return make_engine(s.dimension, s.contact.law, scene_has_friction(s), c, bed);
}

std::unique_ptr<Engine> restored_scene_engine(const Scene& s, const EngineConfig& c, const CheckpointState& state) {
  auto e = make_scene_engine(s, c, ParticleInit{});
  e->restore(state);
  return e;
}

namespace {
std::string number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}
}  // namespace

LammpsBed bed_from_lammps_data(const Scene& s, const DerivedParameters& p) {
  const LammpsData d = read_lammps_data(s.bed.file);
  const std::string& file = s.bed.file;
  const int dim = s.dimension, v = dim - 1;
  const char* axis = "xyz";
  const double length[2] = {s.box.width, s.box.depth};
  const bool periodic[2] = {s.box.periodic_x, dim == 3 && s.box.periodic_y};
  for (int c = 0; c < v; ++c)
    if (periodic[c] && (std::fabs(d.lo[c]) > 1e-9 * length[c] || std::fabs(d.hi[c] - length[c]) > 1e-9 * length[c]))
      throw InputError(file + ": " + axis[c] + "lo " + axis[c] + "hi = " + number(d.lo[c]) + " " + number(d.hi[c]) +
                       ", the scene's periodic " + axis[c] + " runs from 0 to " + number(length[c]) + " m ([box] " +
                       (c == 0 ? "width" : "depth") + "); the periods must agree");
  auto atom = [&](std::size_t k) {
    return file + ":" + std::to_string(d.line[k]) + ": atom id " + std::to_string(d.id[k]) + " (type " + std::to_string(d.type[k]) + ")";
  };
  LammpsBed out;
  std::vector<std::size_t> per_type(static_cast<std::size_t>(d.atom_types) + 1, 0);
  std::size_t wrapped = 0, images_reset = 0, planar_reset = 0;
  double worst_mass = 0;
  out.grains.image.reserve(3 * d.size());
  for (std::size_t k = 0; k < d.size(); ++k) {
    if (s.bed.intruder_type && d.type[k] == *s.bed.intruder_type) continue;
    ++per_type[d.type[k]];
    double x[3], u[3], w[3];
    int image[3];
    for (int c = 0; c < 3; ++c) {
      x[c] = d.position[3 * k + c];
      u[c] = d.velocity[3 * k + c];
      w[c] = d.omega[3 * k + c];
      image[c] = d.image[3 * k + c];
    }
    if (dim == 2) {
      if (x[2] != d.position[2]) throw InputError(atom(k) + ": z = " + number(x[2]) + ", the first atom's " + number(d.position[2]) +
                                                  "; a 2D bed lies in one plane");
      if (u[2] != 0 || w[0] != 0 || w[1] != 0) ++planar_reset;
      x[2] = u[2] = w[0] = w[1] = 0;
    }
    for (int c = 0; c < 3; ++c) {
      if (c < v && periodic[c]) {
        const double before = x[c];
        if (!remap_periodic(x[c], 0.0, length[c], image[c]))
          throw InputError(atom(k) + ": " + far_from_periodic_box(axis[c], x[c], length[c]));
        wrapped += x[c] != before;
      } else if (image[c] != 0) {
        image[c] = 0;
        ++images_reset;
      }
    }
    const double r = d.radius[k], m = d.mass[k];
    std::size_t j = 0;
    while (j < s.grains.diameters.size() && std::fabs(2 * r - s.grains.diameters[j]) > 1e-9 * s.grains.diameters[j]) ++j;
    if (j == s.grains.diameters.size()) {
      std::string list;
      for (double dd : s.grains.diameters) list += (list.empty() ? "" : ", ") + number(dd);
      throw InputError(atom(k) + ": diameter " + number(2 * r) + " m is none of the scene's [grains] diameters (" + list + ")" +
                       (2 * r > p.d_max ? "; if it is the intruder, set [bed] intruder_type = " + std::to_string(d.type[k])
                                        : "; make them agree"));
    }
    const double expected = p.grain_mass[j], relative = std::fabs(m - expected) / expected;
    if (relative > 1e-9)
      throw InputError(atom(k) + ": mass " + number(m) + " kg (density column " + number(d.density[k]) +
                       " per volume, m = density 4/3 pi r^3 as LAMMPS reads it, in 2D too) is " + number(m / expected) +
                       " times the scene's " + number(expected) + " kg for D = " + number(s.grains.diameters[j]) + " m ([grains] " +
                       (s.grains.density ? "density" : "mass_smallest") + ", mass_model \"" +
                       (s.grains.mass_model == MassModel::disc ? "disc\": m = pi r^2 rho" : "sphere\": m = 4/3 pi r^3 rho") +
                       "); make them agree");
    worst_mass = std::max(worst_mass, relative);
    if (x[v] - r < -0.5 * r || x[v] > s.box.height)
      throw InputError(atom(k) + " lies outside the scene's box vertically (wall at 0, [box] height " + number(s.box.height) + " m)");
    if ((!periodic[0] && (x[0] < -r || x[0] > s.box.width + r)) ||
        (dim == 3 && !periodic[1] && (x[1] < -r || x[1] > s.box.depth + r)))
      throw InputError(atom(k) + " lies outside the scene's box horizontally");
    out.grains.add(d.id[k], ParticleKind::grain, r, m, x, u, w);
    out.grains.image.insert(out.grains.image.end(), image, image + 3);
  }
  const std::size_t grains = out.grains.size();
  if (static_cast<std::int64_t>(grains) != s.grains.count)
    throw InputError(s.where("grains", "count") + " = " + std::to_string(s.grains.count) + ": the LAMMPS data file " + file +
                     " holds " + std::to_string(grains) + " grains; make them agree");

  auto& n = out.notes;
  std::string types;
  for (std::size_t t = 1; t < per_type.size(); ++t)
    if (per_type[t]) types += (types.empty() ? "" : ", ") + std::to_string(per_type[t]) + " of type " + std::to_string(t);
  n.push_back("bed: " + file + ": LAMMPS data file, atom_style sphere, " + std::to_string(d.size()) + " atoms of " +
              std::to_string(d.atom_types) + (d.atom_types == 1 ? " type" : " types") + "; grains: " + types + "; " +
              (s.intruder.from_data_file ? "the intruder: atom id " + std::to_string(s.intruder.from_data_file->id) + " (type " +
                                               std::to_string(*s.bed.intruder_type) + "), taken as it is"
                                         : std::string("no intruder atom ([bed] intruder_type unset: every atom is a grain)")));
  n.push_back(std::string("bed: Atoms columns read as id, type, diameter (m), density (kg/m^3, per volume as LAMMPS: mass = density "
                          "4/3 pi r^3, in 2D too), x y z (m)") +
              (d.image_flags ? ", ix iy iz (images: unwrapped positions continue the file's)" : "; no image flags (0)"));
  n.push_back("bed: masses are the scene's for each diameter (largest relative difference " + number(worst_mass) +
              "); the mass model " + (s.grains.mass_model == MassModel::disc ? "\"disc\"" : "\"sphere\"") +
              " sets the inertia only, I = " + (p.inertia_factor == 0.5 ? "1/2" : "2/5") + " m r^2" +
              (s.grains.mass_model == MassModel::disc ? " (LAMMPS fix nve/sphere disc)" : " (LAMMPS fix nve/sphere)"));
  n.push_back(d.velocities ? "bed: Velocities read as vx vy vz (m/s), wx wy wz (rad/s), every atom"
                           : "bed: no Velocities section: every velocity and spin is 0");
  if (wrapped)
    n.push_back("bed: " + std::to_string(wrapped) +
                " coordinates outside the periodic box brought into it by whole periods, images counted (as read_data does)");
  if (images_reset)
    n.push_back("bed: " + std::to_string(images_reset) +
                " non-zero image flags along non-periodic directions reset to 0 (as read_data does)");
  if (planar_reset)
    n.push_back("bed: 2D: " + std::to_string(planar_reset) + " atoms had vz, wx or wy != 0: set to 0, as fix enforce2d does");
  for (const auto& sec : d.skipped_sections)
    n.push_back("bed: section " + sec + " skipped (atom_style sphere has a mass per atom; crater's contact law is the scene's)");
  n.push_back("bed: no contact history (a data file holds none: LAMMPS's read_data starts without it too)");
  return out;
}

IntruderPlacement place_intruder(const Scene& s, const DerivedParameters& p, const Snapshot& bed) {
  IntruderPlacement ip;
  const int dim = s.dimension, v = dim - 1;
  const IntruderSpec& in = s.intruder;
  ip.radius = 0.5 * p.intruder_diameter;
  ip.mass = p.intruder_mass;
  std::array<double, 3> c{0.5 * s.box.width, dim == 3 ? 0.5 * s.box.depth : 0.0, 0.0};
  if (in.position) c = *in.position;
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
  if (!in.position) ip.position[v] = top + in.gap_over_dp * p.d_p;
  ip.velocity = {0, 0, 0};
  ip.velocity[v] = -p.v0;
  if (in.velocity) ip.velocity = *in.velocity;
  if (in.from_data_file) {
    ip.id = in.from_data_file->id;
    ip.omega = in.from_data_file->omega;
    ip.given_by = "the data file's atom id " + std::to_string(ip.id) + ", line " + std::to_string(in.from_data_file->line);
  } else if (in.position) {
    ip.given_by = "[intruder] position";
  }
  const std::string key = in.from_data_file ? s.where("bed", "intruder_type") : in.position ? s.where("intruder", "position") : "";
  if (ip.position[v] + ip.radius > s.box.height)
    throw InputError((in.position ? key : s.where("box", "height")) + ": the intruder placed above the bed (top at " +
                     std::to_string(ip.position[v] + ip.radius) + " m) does not fit the box; " +
                     (in.position ? "place it lower or raise [box] height" : "raise height"));
  if (in.position && ip.position[v] - ip.radius < 0)
    throw InputError(key + ": the intruder (radius " + number(ip.radius) + " m) at height " + number(ip.position[v]) +
                     " m reaches below the bottom wall at 0");
  const double extent[2] = {s.box.width, s.box.depth};
  const bool periodic[2] = {s.box.periodic_x, dim == 3 && s.box.periodic_y};
  for (int d = 0; d < v; ++d)
    if (in.position && !periodic[d] && (ip.position[d] - ip.radius < 0 || ip.position[d] + ip.radius > extent[d]))
      throw InputError(key + ": the intruder (radius " + number(ip.radius) + " m) at " + "xyz"[d] + " = " + number(ip.position[d]) +
                       " m crosses a side wall (0 and " + number(extent[d]) + " m)");
  return ip;
}

CheckpointState scene_checkpoint(const Engine& engine, const Scene& scene, const DerivedParameters& p) {
  CheckpointState state = engine.checkpoint();
  state.scene_text = scene.source_text;
  state.bed_hash = bed_hash(scene, p);
  state.derived_text = describe(scene, p);
  return state;
}

}  // namespace crater
