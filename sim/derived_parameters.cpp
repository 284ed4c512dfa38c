#include "sim/derived_parameters.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "sim/two_grain_collision.hpp"

namespace crater {

double study_p_beta(double beta) {
  double a = 1.0 / (beta + 1.0);
  return std::pow(M_PI * (beta + 1.0) / 16.0, a) * 4.0 * std::sqrt(M_PI) * std::tgamma(1.0 + a) /
         std::tgamma(0.5 + a);
}

double hooke_gamma_from_restitution(double k_n, double m_eff, double e) {
  double l = std::log(e);
  return 2.0 * std::sqrt(k_n / m_eff) * (-l) / std::sqrt(M_PI * M_PI + l * l);
}

double hooke_collision_time(double k_n, double m_eff, double gamma_n) {
  double w2 = k_n / m_eff - gamma_n * gamma_n / 4.0;
  return w2 > 0 ? M_PI / std::sqrt(w2) : 0.0;
}

double grain_mass(int dimension, MassModel model, double density, double diameter) {
  double r = 0.5 * diameter;
  if (dimension == 2 && model == MassModel::disc) return density * (M_PI * r * r);
  return density * (4.0 * M_PI / 3.0 * r * r * r);  // LAMMPS read_data order
}

namespace {

NormalLaw normal_law(const Scene& s, double gamma_n) {
  return {s.contact.law, s.contact.k_n, gamma_n, s.contact.clip_normal_force};
}

// gamma_n giving restitution e at `speed`, by bisection on the two-grain collision: Hertz,
// and Hooke with the normal force clipped (no closed form; a linear law's e does not depend
// on the speed).
double gamma_from_restitution_by_collision(const Scene& s, double m_eff, double r_eff, double e, double speed) {
  if (e >= 1.0) return 0.0;
  double lo = 0, hi = 1.0;
  while (simulate_head_on(normal_law(s, hi), m_eff, r_eff, speed).restitution > e && hi < 1e12) hi *= 4;
  for (int it = 0; it < 60; ++it) {
    double mid = 0.5 * (lo + hi);
    if (simulate_head_on(normal_law(s, mid), m_eff, r_eff, speed).restitution > e) lo = mid;
    else hi = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

DerivedParameters derive_parameters(const Scene& s) {
  DerivedParameters p;
  const auto& g = s.grains;
  p.d_p = *std::min_element(g.diameters.begin(), g.diameters.end());
  p.d_max = *std::max_element(g.diameters.begin(), g.diameters.end());
  p.grain_count = g.count;
  p.inertia_factor = (s.dimension == 2 && g.mass_model == MassModel::disc) ? 0.5 : 0.4;
  const double area_p = M_PI * 0.25 * p.d_p * p.d_p;  // pi R_p^2, m^2
  // The smallest grain's mass fixed by one of three keys (the parser admits exactly one).
  const std::optional<double> m_fixed = g.mass_smallest ? g.mass_smallest
                                        : g.mass_per_area_smallest ? std::optional<double>(*g.mass_per_area_smallest * area_p)
                                                                   : std::nullopt;
  p.density = m_fixed ? *m_fixed / grain_mass(s.dimension, g.mass_model, 1.0, p.d_p) : *g.density;
  for (double d : g.diameters) p.grain_mass.push_back(grain_mass(s.dimension, g.mass_model, p.density, d));
  p.m_smallest = m_fixed ? *m_fixed : grain_mass(s.dimension, g.mass_model, p.density, p.d_p);
  p.m_g = p.m_smallest / area_p;
  p.m_eff = p.m_smallest * p.m_smallest / (p.m_smallest + p.m_smallest);
  p.r_eff = 0.25 * p.d_p;

  const auto& c = s.contact;
  p.k_n = c.k_n;
  p.k_t = c.k_t;
  p.mu = c.mu;
  p.beta = c.law == ContactLaw::hooke ? 1.0 : 1.5;
  p.stiffness_scale = c.law == ContactLaw::hooke ? c.k_n : c.k_n * p.d_p;
  p.v_a = std::sqrt(p.stiffness_scale / p.m_g);
  p.grain_speed = p.d_p * std::sqrt(p.stiffness_scale / p.m_smallest);

  // Intruder and V0.
  if (s.intruder.present) {
    p.has_intruder = true;
    p.v0 = s.intruder.v0 ? *s.intruder.v0 : *s.intruder.v0_over_va * p.v_a;
    p.v0_over_va = p.v0 / p.v_a;
    p.v0_over_grain_speed = p.v0 / p.grain_speed;
    p.intruder_diameter = s.intruder.diameter ? *s.intruder.diameter : s.intruder.diameter_over_dp * p.d_p;
    double rho_i = s.intruder.density ? *s.intruder.density : p.density;
    p.intruder_mass = grain_mass(s.dimension, g.mass_model, rho_i, p.intruder_diameter);
    if (s.intruder.from_data_file) p.intruder_mass = s.intruder.from_data_file->mass;  // [bed] intruder_type: as in the file
    if (p.intruder_diameter >= s.box.width || (s.dimension == 3 && p.intruder_diameter >= s.box.depth))
      throw InputError(s.where("intruder", s.intruder.diameter ? "diameter" : "diameter_over_dp") +
                       ": intruder of diameter " + std::to_string(p.intruder_diameter) +
                       " m does not fit the box width; make it smaller or the box wider");
  }
  p.reference_speed = s.time.reference_speed ? *s.time.reference_speed
                      : p.has_intruder       ? p.v0
                                             : std::sqrt(2.0 * std::max(s.gravity, 1e-12) * s.box.height);

  // Damping: gamma_n given, or derived from e for the smallest pair.
  if (c.gamma_n_given) {
    p.gamma_n = c.gamma_n;
  } else {
    p.gamma_n_derived = true;
    if (c.law == ContactLaw::hooke && !c.clip_normal_force)
      p.gamma_n = hooke_gamma_from_restitution(c.k_n, p.m_eff, *c.restitution);
    else p.gamma_n = gamma_from_restitution_by_collision(s, p.m_eff, p.r_eff, *c.restitution, p.reference_speed);
  }
  p.gamma_t = c.gamma_t >= 0 ? c.gamma_t : -c.gamma_t * p.gamma_n;

  // Collision time and restitution of the smallest pair.
  if (c.law == ContactLaw::hooke) {
    p.t_col = hooke_collision_time(c.k_n, p.m_eff, p.gamma_n);
    if (p.t_col == 0)
      throw InputError(s.where("contact", c.gamma_n_given ? "gamma_n" : "restitution") +
                       ": the smallest pair is overdamped (gamma_n^2/4 >= k_n/m_eff); lower gamma_n");
    p.restitution = std::exp(-p.gamma_n * p.t_col / 2.0);
    if (c.clip_normal_force) {  // the clipped contact ends early: its own collision
      const CollisionResult r = simulate_head_on(normal_law(s, p.gamma_n), p.m_eff, p.r_eff, p.reference_speed);
      p.t_col = r.contact_time;
      p.restitution = r.restitution;
    }
    p.dt_stable = 2.0 / std::sqrt(c.k_n / p.m_eff);
  } else {
    auto r = simulate_head_on(normal_law(s, p.gamma_n), p.m_eff, p.r_eff, p.reference_speed);
    p.t_col = r.contact_time;
    p.restitution = r.restitution;
    // Stiffness dF/d(delta) at the peak overlap of that collision.
    double kmax = 1.5 * c.k_n * std::sqrt(p.r_eff * r.peak_overlap);
    p.dt_stable = 2.0 / std::sqrt(kmax / p.m_eff);
  }
  if (c.restitution && c.law == ContactLaw::hooke) p.restitution = *c.restitution;

  if (s.time.dt) {
    p.dt = *s.time.dt;
    if (p.dt > p.dt_stable && !s.time.allow_unstable) {
      char buf[256];
      std::snprintf(buf, sizeof buf, " = %.6g: above the stable limit %.6g s (2/omega of the smallest pair; t_col = %.6g s); use dt <= %.3g or dt_over_tcol = 0.02",
                    p.dt, p.dt_stable, p.t_col, p.dt_stable);
      throw InputError(s.where("time", "dt") + buf);
    }
  } else {
    p.dt = s.time.dt_over_tcol * p.t_col;
  }

  // B two ways.
  if (p.has_intruder) {
    p.p_beta = study_p_beta(p.beta);
    p.b_study = p.p_beta * std::pow(p.v0_over_va, 2.0 / (p.beta + 1.0));
    auto r = simulate_head_on(normal_law(s, p.gamma_n), p.m_eff, p.r_eff, p.v0);
    p.t_col_at_v0 = r.contact_time;
    p.b_measured = r.contact_time * p.v0 / p.d_p;
  } else {
    p.p_beta = study_p_beta(p.beta);
  }

  // Run length.
  if (s.time.steps) p.steps = *s.time.steps;
  else if (s.time.duration) p.steps = static_cast<std::int64_t>(std::ceil(*s.time.duration / p.dt - 1e-9));
  p.duration = static_cast<double>(p.steps) * p.dt;

  // Does the bed fit? Grain area/volume at a loose packing fraction (0.80 in 2D, 0.58 in 3D)
  // must fit under the box height.
  double solid = 0;
  for (std::size_t k = 0; k < g.diameters.size(); ++k) {
    double d = g.diameters[k];
    solid += g.fractions[k] * (s.dimension == 2 ? M_PI * d * d / 4.0 : M_PI * d * d * d / 6.0);
  }
  solid *= static_cast<double>(g.count);
  double base = s.dimension == 2 ? s.box.width : s.box.width * s.box.depth;
  double phi_loose = s.dimension == 2 ? 0.80 : 0.58;
  double bed_height = solid / (phi_loose * base);
  double room = s.box.height - (p.has_intruder ? 2.0 * p.intruder_diameter : 0.0);
  if (bed_height > room) {
    char buf[256];
    std::snprintf(buf, sizeof buf, " = %.6g m: %lld grains need a bed about %.4g m high (packing %.2f), more than the box holds%s; raise height or lower count",
                  s.box.height, static_cast<long long>(g.count), bed_height, phi_loose,
                  p.has_intruder ? " with room for the intruder" : "");
    throw InputError(s.where("box", "height") + buf);
  }

  // Memory: per grain, the SoA state (position, velocity, force, spin, torque, reference
  // position, radius, mass, inverse mass, id, cell), plus per neighbour entry an index,
  // the shear history and the pair force buffer (about 4 entries per grain in 2D and 8 in
  // 3D with the skin), plus HDF5/VTU buffers of one frame.
  const int d = s.dimension;
  const int rot = d == 2 ? 1 : 3;
  std::size_t per_grain = 8 * (5 * d + 2 * rot + 4) + 8;
  std::size_t per_pair = 4 + 1 + 8 * (d + d + rot) + 8;
  std::size_t pairs_per_grain = d == 2 ? 4 : 8;
  std::size_t frame = 8 * (4 * 3 + 2) + pairs_per_grain * 8 * 8;
  p.memory_bytes = static_cast<std::size_t>(g.count) * (per_grain + pairs_per_grain * per_pair + frame);
  return p;
}

std::string describe(const Scene& s, const DerivedParameters& p) {
  std::ostringstream o;
  char line[512];
  auto put = [&](const char* fmt, auto... args) {
    std::snprintf(line, sizeof line, fmt, args...);
    o << line << '\n';
  };
  const bool hooke = s.contact.law == ContactLaw::hooke;
  put("scene            %s (%s)", s.name.c_str(), s.path.c_str());
  put("dimension        %dD, %s law%s", s.dimension, hooke ? "Hooke" : "Hertz",
      s.dimension == 2 ? (s.grains.mass_model == MassModel::disc ? ", disc mass and inertia (m = pi r^2 rho, I = m r^2/2)"
                                                                 : ", sphere-in-plane mass and inertia (m = 4/3 pi r^3 rho, I = 2 m r^2/5)")
                       : "");
  put("grains           N = %lld, D_p = %.6g m (smallest), D_max = %.6g m", static_cast<long long>(p.grain_count), p.d_p, p.d_max);
  for (std::size_t k = 0; k < s.grains.diameters.size(); ++k)
    put("  D = %.6g m     fraction %.4g, mass %.6g kg", s.grains.diameters[k], s.grains.fractions[k], p.grain_mass[k]);
  put("density          %.6g %s%s", p.density, (s.dimension == 2 && s.grains.mass_model == MassModel::disc) ? "kg/m^2" : "kg/m^3",
      s.grains.mass_smallest ? " (derived from mass_smallest)" : s.grains.mass_per_area_smallest ? " (derived from mass_per_area_smallest)" : "");
  put("m                %.6g kg (smallest grain)", p.m_smallest);
  put("m_g              %.6g kg/m^2 = m/(pi R_p^2), the study's mass per unit area of the smallest grain", p.m_g);
  put("m_eff            %.6g kg (smallest pair)", p.m_eff);
  if (s.dimension == 2)
    put("box              %.6g x %.6g m (%.4g x %.4g D_p), periodic x: %s", s.box.width, s.box.height, s.box.width / p.d_p, s.box.height / p.d_p, s.box.periodic_x ? "yes" : "no (walls)");
  else
    put("box              %.6g x %.6g x %.6g m (%.4g x %.4g x %.4g D_p), periodic x: %s, y: %s", s.box.width, s.box.depth, s.box.height,
        s.box.width / p.d_p, s.box.depth / p.d_p, s.box.height / p.d_p, s.box.periodic_x ? "yes" : "no", s.box.periodic_y ? "yes" : "no");
  put("k_n              %.6g %s", p.k_n, hooke ? "N/m" : "Pa");
  put("k_t              %.6g %s (k_t/k_n = %.6g)", p.k_t, hooke ? "N/m" : "Pa", p.k_t / p.k_n);
  put("gamma_n          %.6g %s%s", p.gamma_n, hooke ? "1/s" : "1/(s m)", p.gamma_n_derived ? " (derived from e)" : " (given)");
  put("gamma_t          %.6g %s", p.gamma_t, hooke ? "1/s" : "1/(s m)");
  put("mu               %.6g", p.mu);
  put("dashpots         %s%s", s.contact.full_step_dashpot ? "full step: see the predicted v(t + dt), second order (not LAMMPS)"
                                                                 : "half step: see v(t + dt/2), as LAMMPS",
      s.contact.clip_normal_force ? "; normal force clipped at zero (not LAMMPS)" : "");
  put("e                %.6g%s%s", p.restitution, p.gamma_n_derived ? " (given)" : " (derived from gamma_n)",
      hooke ? "" : " at the reference speed");
  if (!hooke) put("reference speed  %.6g m/s (Hertz t_col and e are taken at it)", p.reference_speed);
  put("t_col            %.6g s%s", p.t_col,
      hooke && !s.contact.clip_normal_force ? " = pi/sqrt(k_n/m_eff - gamma_n^2/4)" : " (two-grain collision)");
  put("dt               %.6g s = t_col/%.4g (stable limit %.6g s)", p.dt, p.t_col / p.dt, p.dt_stable);
  put("gravity          %.6g m/s^2", s.gravity);
  put("V_a              %.6g m/s = sqrt(%s/m_g), the study's acoustic speed", p.v_a, hooke ? "k_n" : "k_n D_p");
  put("grain speed      %.6g m/s = D_p sqrt(%s/m), a grain diameter per its contact time (%.4g V_a)", p.grain_speed,
      hooke ? "k_n" : "k_n D_p", p.grain_speed / p.v_a);
  put("P(beta)          %.5f (beta = %.2g)", p.p_beta, p.beta);
  if (p.has_intruder) {
    put("intruder         D = %.6g m (%.4g D_p), mass %.6g kg", p.intruder_diameter, p.intruder_diameter / p.d_p, p.intruder_mass);
    put("V0               %.6g m/s, V0/V_a = %.6g, V0/(D_p sqrt(%s/m)) = %.6g (grain units)", p.v0, p.v0_over_va,
        hooke ? "k_n" : "k_n D_p", p.v0_over_grain_speed);
    put("B (study)        %.6g = P(beta) (V0/V_a)^(2/(beta+1))", p.b_study);
    put("B (measured)     %.6g = t_col(V0) V0 / D_p, t_col(V0) = %.6g s", p.b_measured, p.t_col_at_v0);
  }
  if (p.steps > 0) put("run              %lld steps, %.6g s", static_cast<long long>(p.steps), p.duration);
  else if (p.has_intruder)
    put("run              until the intruder rests or max_time = %.6g s%s (%lld steps)", s.intruder.time_limit(),
        s.intruder.max_time ? "" : ", its default", static_cast<long long>(std::ceil(s.intruder.time_limit() / p.dt)));
  else
    put("run              none: no [intruder] and no [time] steps or duration (crater prepare only)");
  // What the run writes and how often, in simulated time too (the longest run's counts).
  const double longest = p.steps > 0 ? p.duration : (p.has_intruder ? s.intruder.time_limit() : 0);
  auto every = [&](std::int64_t steps) {
    char b[96];
    std::snprintf(b, sizeof b, "every %lld steps (%.4g ms)", static_cast<long long>(steps), 1e3 * steps * p.dt);
    return std::string(b);
  };
  std::string series = std::string(s.output.intruder_csv && p.has_intruder ? "intruder.csv, " : "") + "wall.csv" +
                       (s.output.energy_csv ? ", energy.csv" : "");
  put("series           %s %s", series.c_str(), every(s.output.interval).c_str());
  if (s.output.hdf5_interval > 0) put("frames           run.h5 %s", every(s.output.hdf5_interval).c_str());
  if (s.output.vtu_interval > 0) put("frames           vtu/ %s", every(s.output.vtu_interval).c_str());
  for (const VideoSpec& v : s.videos) {
    const double per_frame = v.interval * p.dt;  // s simulated per frame
    char length[160] = "";
    if (longest > 0)
      std::snprintf(length, sizeof length, "; up to %lld frames, %.3g s of video", static_cast<long long>(longest / per_frame) + 1,
                    (std::floor(longest / per_frame) + 1) / v.fps);
    put("video            videos/%s: %s, %dx%d, a frame %s, %d fps = %.4g ms simulated per s of video%s", v.file.c_str(),
        v.view.c_str(), v.width, v.height, every(v.interval).c_str(), v.fps, 1e3 * per_frame * v.fps, length);
  }
  put("memory estimate  %.4g MiB", static_cast<double>(p.memory_bytes) / (1024.0 * 1024.0));
  return o.str();
}

}  // namespace crater
