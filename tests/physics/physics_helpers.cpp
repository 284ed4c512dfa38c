#include "tests/physics/physics_helpers.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "sim/derived_parameters.hpp"

namespace crater::physics {

// The physics tests run on one thread unless a test asks for more (threads_test.cpp).
const int kOneThreadByDefault = (omp_set_num_threads(1), 1);

double sphere_mass(double r, double rho) { return rho * 4.0 / 3.0 * M_PI * r * r * r; }

EngineConfig open_box(int dim, double width, double height) {
  EngineConfig c;
  c.box_lo = {0, 0, 0};
  c.box_hi = {width, width, width};
  c.box_hi[dim - 1] = height;
  if (dim == 2) { c.box_lo[2] = -0.5; c.box_hi[2] = 0.5; }
  c.periodic = {true, dim == 3, false};
  c.gravity = 0;
  c.skin = 0.02;
  c.intruder_skin = 0.3;
  c.ledger = true;
  return c;
}

void set_hooke_contact(EngineConfig& c, double meff, double e, double mu, double steps_per_tcol) {
  c.k_n = 2e5;
  c.gamma_n = e < 1 ? hooke_gamma_from_restitution(c.k_n, meff, e) : 0.0;
  c.k_t = c.k_n * 2.0 / 7.0;
  c.gamma_t = 0.5 * c.gamma_n;
  c.mu = mu;
  c.dt = hooke_collision_time(c.k_n, meff, c.gamma_n) / steps_per_tcol;
}

SlidingGrain sliding_grain(int dim, double inertia_factor, double v0, double spin_z) {
  SlidingGrain s;
  const double r = 0.1, m = sphere_mass(r);
  s.cfg = open_box(dim, 10.0, 5.0);
  s.cfg.gravity = 9.8;
  s.cfg.inertia_factor = inertia_factor;
  set_hooke_contact(s.cfg, m, 0.5, 0.5);
  s.grain = Grain{r, m};
  s.grain.x = {1.0, 5.0, 0.0};
  s.grain.x[dim - 1] = r - m * s.cfg.gravity / s.cfg.k_n;  // resting overlap: no bounce
  s.grain.v = {v0, 0.0, 0.0};
  s.grain.w = {0.0, 0.0, spin_z};
  return s;
}

std::unique_ptr<Engine> build(int dim, ContactLaw law, bool friction, const EngineConfig& cfg,
                              const std::vector<Grain>& grains) {
  ParticleInit p;
  std::int64_t id = 0;
  for (const Grain& g : grains) p.add(id++, ParticleKind::grain, g.radius, g.mass, g.x.data(), g.v.data(), g.w.data());
  auto e = make_engine(dim, law, friction, cfg, p);
  e->setup();
  return e;
}

State read_state(const Engine& e) {
  Snapshot s;
  SnapshotFields f;
  f.velocities = true;
  f.spins = true;
  e.snapshot(f, s);
  const std::size_t n = s.particle_count();
  State st;
  st.x.resize(n); st.v.resize(n); st.w.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const auto i = static_cast<std::size_t>(s.id[k]);
    if (i >= n) throw std::logic_error("read_state: ids must be 0..n-1");
    for (int d = 0; d < 3; ++d) {
      st.x[i][d] = s.position[3 * k + d];
      st.v[i][d] = s.velocity[3 * k + d];
      st.w[i][d] = s.omega[3 * k + d];
    }
  }
  return st;
}

ImpactRecord follow_impact(Engine& e, const std::function<double(const State&)>& overlap, std::int64_t max_steps) {
  ImpactRecord rec;
  rec.before = read_state(e);
  double prev = overlap(rec.before), prev_t = e.time();
  if (prev > 0) throw std::logic_error("follow_impact: the bodies start in contact");
  bool started = false;
  int after_steps = 0;
  double s0 = 0, s1 = 0, s2 = prev;  // last three overlaps (s2 newest)
  for (std::int64_t k = 0; k < max_steps; ++k) {
    e.advance(1);
    const State st = read_state(e);
    const double ov = overlap(st), t = e.time();
    s0 = s1; s1 = s2; s2 = ov;
    if (!started && ov > 0) {
      started = true;
      rec.touch = st;
      rec.t_start = prev_t + (t - prev_t) * (-prev) / (ov - prev);
    } else if (started && !rec.separated) {
      // peak: parabola through the three samples around a local maximum
      if (k >= 2 && s1 >= s0 && s1 >= s2 && s1 > 0) {
        const double den = s0 - 2 * s1 + s2;
        const double peak = den < 0 ? s1 - 0.125 * (s2 - s0) * (s2 - s0) / den : s1;
        rec.peak_overlap = std::max(rec.peak_overlap, peak);
      }
      if (ov <= 0) {
        rec.separated = true;
        rec.release = st;
        rec.t_end = prev_t + (t - prev_t) * prev / (prev - ov);
      }
    } else if (rec.separated && ++after_steps >= 3) {
      rec.after = st;
      return rec;
    }
    prev = ov;
    prev_t = t;
  }
  rec.separated = false;
  rec.after = read_state(e);
  return rec;
}

ImpactResult run_impact(const ImpactSpec& s) {
  const bool wall = s.radius2 == 0;
  const int V = s.dim - 1;
  EngineConfig cfg = s.cfg;
  const EngineConfig box = open_box(s.dim, 10.0, 10.0);
  cfg.box_lo = box.box_lo; cfg.box_hi = box.box_hi; cfg.periodic = box.periodic;
  cfg.skin = box.skin; cfg.intruder_skin = box.intruder_skin;
  const double gap = s.speed * cfg.dt * (10.0 + s.onset_phase);
  std::vector<Grain> g;
  Grain a{s.radius1, s.mass1};
  a.x = {5.0, 5.0, 5.0};
  a.w = s.w1;
  for (int d = 0; d < 3; ++d) a.v[d] = s.tangential[d];
  if (wall) {
    a.x[V] = s.radius1 + gap;
    a.v[V] = -s.speed;
    g.push_back(a);
  } else {
    Grain b{s.radius2, s.mass2};
    b.x = {5.0, 5.0, 5.0};
    b.w = s.w2;
    a.x[0] = 5.0 - s.radius1 - 0.5 * gap;
    b.x[0] = 5.0 + s.radius2 + 0.5 * gap;
    // approach at `speed` with zero total momentum along x
    const double mt = s.mass1 + s.mass2;
    a.v[0] = s.speed * s.mass2 / mt;
    b.v[0] = -s.speed * s.mass1 / mt;
    g = {a, b};
  }
  auto e = build(s.dim, s.law, s.friction, cfg, g);
  auto centre_gap = [&](const State& st, double* n) {
    double r2 = 0;
    for (int d = 0; d < 3; ++d) { n[d] = st.x[0][d] - st.x[1][d]; r2 += n[d] * n[d]; }
    const double r = std::sqrt(r2);
    for (int d = 0; d < 3; ++d) n[d] /= r;
    return r;
  };
  auto overlap = [&](const State& st) {
    if (wall) return s.radius1 - st.x[0][V];
    double n[3];
    return s.radius1 + s.radius2 - centre_gap(st, n);
  };
  // the contact lasts a few hundred steps at most in these tests
  ImpactResult out;
  out.record = follow_impact(*e, overlap, 100000);
  if (wall) {
    out.normal[V] = 1.0;
  } else {
    double n0[3], n1[3];
    centre_gap(out.record.touch, n0);
    centre_gap(out.record.release, n1);
    double m = 0;
    for (int d = 0; d < 3; ++d) { out.normal[d] = n0[d] + n1[d]; m += out.normal[d] * out.normal[d]; }
    for (int d = 0; d < 3; ++d) out.normal[d] /= std::sqrt(m);
  }
  auto vn = [&](const State& st) {
    double v = 0;
    for (int d = 0; d < 3; ++d) v += (st.v[0][d] - (wall ? 0.0 : st.v[1][d])) * out.normal[d];
    return v;
  };
  out.restitution = -vn(out.record.after) / vn(out.record.before);
  return out;
}

constexpr double kColumnDensity = 32.0;

std::vector<Grain> column(int dim, int columns, int layers, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  const double a = 0.3;
  const int V = dim - 1;
  std::vector<Grain> out;
  const int ny = dim == 3 ? columns : 1;
  for (int k = 0; k < layers; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < columns; ++i) {
        Grain g;
        g.radius = ((i + j + k) % 2) ? 0.14 : 0.1;  // a checkerboard: the stacked grains alternate too
        g.mass = sphere_mass(g.radius, kColumnDensity);
        g.x = {(i + 0.5) * a + 0.01 * u(rng), (j + 0.5) * a + 0.01 * u(rng), 0.0};
        g.x[V] = 0.15 + k * a + 0.01 * std::fabs(u(rng));
        for (int d = 0; d < dim; ++d) g.v[d] = 0.1 * u(rng);
        out.push_back(g);
      }
  return out;
}

EngineConfig column_config(int dim, int columns, int layers) {
  EngineConfig c = open_box(dim, columns * 0.3, layers * 0.3 + 20.0);
  c.gravity = 9.8;
  set_hooke_contact(c, 0.5 * sphere_mass(0.1, kColumnDensity), 0.9, 0.5);
  return c;
}

double log_log_slope(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = x.size();
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double a = std::log(x[i]), b = std::log(y[i]);
    sx += a; sy += b; sxx += a * a; sxy += a * b;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

}  // namespace crater::physics
