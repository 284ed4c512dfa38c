#include "sim/bed_preparation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <random>
#include <cstdlib>

#include "sim/run_setup.hpp"

namespace crater {

ParticleInit grains_of_scene(const Scene& s, const DerivedParameters& p) {
  const auto& g = s.grains;
  std::vector<std::size_t> kinds;
  std::int64_t assigned = 0;
  for (std::size_t k = 0; k < g.diameters.size(); ++k) {
    std::int64_t nk = k + 1 == g.diameters.size() ? g.count - assigned
                                                  : static_cast<std::int64_t>(std::llround(g.fractions[k] * static_cast<double>(g.count)));
    nk = std::min(nk, g.count - assigned);
    for (std::int64_t i = 0; i < nk; ++i) kinds.push_back(k);
    assigned += nk;
  }
  std::mt19937_64 rng(g.seed);
  std::shuffle(kinds.begin(), kinds.end(), rng);
  ParticleInit out;
  const double zero[3] = {0, 0, 0};
  for (std::size_t i = 0; i < kinds.size(); ++i)
    out.add(static_cast<std::int64_t>(i + 1), ParticleKind::grain, 0.5 * g.diameters[kinds[i]], p.grain_mass[kinds[i]], zero);
  return out;
}

void measure_bed(const Scene& s, const Snapshot& b, double& height, double& packing) {
  // Free surface: the top of the highest grain in each column of width D_max.
  const int v = s.dimension - 1;
  double dmax = 0;
  for (double r : b.radius) dmax = std::max(dmax, 2 * r);
  const int nx = std::max(1, static_cast<int>(s.box.width / dmax));
  const int ny = s.dimension == 3 ? std::max(1, static_cast<int>(s.box.depth / dmax)) : 1;
  std::vector<double> top(static_cast<std::size_t>(nx * ny), 0.0);
  double solid = 0;
  for (std::size_t k = 0; k < b.particle_count(); ++k) {
    if (b.kind[k] != ParticleKind::grain) continue;
    const double* x = &b.position[3 * k];
    int ix = std::clamp(static_cast<int>(x[0] / s.box.width * nx), 0, nx - 1);
    int iy = s.dimension == 3 ? std::clamp(static_cast<int>(x[1] / s.box.depth * ny), 0, ny - 1) : 0;
    auto& t = top[static_cast<std::size_t>(iy * nx + ix)];
    t = std::max(t, x[v] + b.radius[k]);
  }
  height = std::accumulate(top.begin(), top.end(), 0.0) / static_cast<double>(top.size());
  // Packing fraction of the region below 0.9 of the height (away from the rough surface).
  const double hcut = 0.9 * height;
  for (std::size_t k = 0; k < b.particle_count(); ++k) {
    if (b.kind[k] != ParticleKind::grain) continue;
    const double r = b.radius[k];
    const double z = b.position[3 * k + v];
    // the part of the grain below hcut (exact for a disc cap / sphere cap)
    double h = std::clamp(hcut - (z - r), 0.0, 2 * r);
    if (s.dimension == 2) {
      double a = r - h;
      solid += r * r * std::acos(std::clamp(a / r, -1.0, 1.0)) - a * std::sqrt(std::max(0.0, r * r - a * a));
    } else {
      solid += M_PI * h * h * (3 * r - h) / 3.0;
    }
  }
  const double base = s.dimension == 2 ? s.box.width : s.box.width * s.box.depth;
  packing = solid / (base * hcut);
}

namespace {

// Cundall local damping used while pouring and settling (0.7: falling grains still
// accelerate at 0.3 g, ringing dies within a few periods).
constexpr double kAlpha = 0.7;

// Places `count` grains from `from` on a loose jittered lattice with its bottom at `floor`.
double place_layer(const Scene& s, ParticleInit& all, std::size_t from, std::size_t count, double floor, std::mt19937_64& rng,
                   double dmax) {
  const int dim = s.dimension, v = dim - 1;
  const double a = 1.15 * dmax;
  const int nx = std::max(1, static_cast<int>(s.box.width / a));
  const int ny = dim == 3 ? std::max(1, static_cast<int>(s.box.depth / a)) : 1;
  const double ax = s.box.width / nx, ay = dim == 3 ? s.box.depth / ny : 0;
  std::uniform_real_distribution<double> u(-1, 1);
  double top = floor;
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t i = from + k;
    const std::size_t cell = k;
    const int ix = static_cast<int>(cell % static_cast<std::size_t>(nx));
    const int iy = static_cast<int>((cell / static_cast<std::size_t>(nx)) % static_cast<std::size_t>(ny));
    const int iz = static_cast<int>(cell / static_cast<std::size_t>(nx * ny));
    const double jitter = 0.5 * (a - dmax) * 0.9;
    double* x = &all.position[3 * i];
    x[0] = (ix + 0.5) * ax + jitter * u(rng);
    if (dim == 3) x[1] = (iy + 0.5) * ay + jitter * u(rng);
    x[v] = floor + 0.5 * a + iz * a + jitter * u(rng);
    double* vel = &all.velocity[3 * i];
    vel[0] = 0.01 * u(rng);
    if (dim == 3) vel[1] = 0.01 * u(rng);
    vel[v] = 0;
    top = std::max(top, x[v] + 0.5 * a);
  }
  return top;
}

double highest_top(const Snapshot& b, int v) {
  double t = 0;
  for (std::size_t k = 0; k < b.particle_count(); ++k) t = std::max(t, b.position[3 * k + v] + b.radius[k]);
  return t;
}

}  // namespace

double estimated_bed_height(const Scene& s, const ParticleInit& grains) {
  // packing fractions of a poured bed, about: 0.82 (2D disks), 0.6 (3D spheres)
  const int dim = s.dimension;
  double solid = 0;
  for (double r : grains.radius) solid += dim == 2 ? M_PI * r * r : 4.0 / 3.0 * M_PI * r * r * r;
  return solid / ((dim == 2 ? 0.82 : 0.6) * (dim == 2 ? s.box.width : s.box.width * s.box.depth));
}

double settle_force_floor(const Scene& s, const DerivedParameters& p, double h_est) {
  // A position near the top of the bed is known to eps H, so each contact force carries a
  // round-off of about k eps H: the mean |F|/(m g) cannot settle much below that.
  return p.stiffness_scale * std::numeric_limits<double>::epsilon() * h_est / (p.m_g * std::max(s.gravity, 1e-9));
}

double settle_force_target(double floor) {
  // 1e-9 is reached while the floor is within a factor 2 of it (measured: the 40000-disk
  // bed, floor 1.9e-9); stiffer or taller beds settle to the floor itself (the 2D bed with
  // k_n = 2e6 N/m, floor 9.7e-9, hovered between 1.4e-9 and 2.9e-9 for 32 s of settling).
  return floor > 2e-9 ? floor : 1e-9;
}

std::unique_ptr<Engine> prepare_bed(const Scene& s, const DerivedParameters& p, RunLog& log, BedReport& rep) {
  const auto t0 = std::chrono::steady_clock::now();
  const int dim = s.dimension, v = dim - 1;
  ParticleInit all = grains_of_scene(s, p);
  const std::size_t n = all.size();
  const int layers = std::max(1, std::min<int>(s.bed.layers, static_cast<int>(n)));
  std::mt19937_64 rng(s.grains.seed * 7919 + 17);
  const double g = std::max(s.gravity, 1e-9);
  // Slowest mode of the bed: period about 4 H / c, c = D_p sqrt(k/m_g) for the linear law.
  const double h_est = estimated_bed_height(s, all);
  const double c = p.d_p * std::sqrt(p.stiffness_scale / p.m_g);
  // Pouring and settling only need a stable integration, not the run's accuracy: the static
  // packing they end in does not depend on dt. So they run at about t_col/10 (a quarter of
  // Verlet's single-contact limit 2/omega, room for several contacts per grain), and the
  // run's own dt takes over for the last relaxation and the undisturbed check.
  DerivedParameters pp = p;
  pp.dt = std::max(p.dt, std::min(0.1 * p.t_col, 0.15 * p.dt_stable));
  // Pouring friction ([bed] pour_mu): frictionless pouring needs no shear springs at all
  // (the engine without history), packs denser and settles without the frictional creep
  // of a loose packing; the resting bed then gets the scene's friction, which a static
  // packing with no tangential forces does not disturb.
  Scene ps = s;
  if (s.bed.pour_mu) {
    ps.contact.mu = pp.mu = *s.bed.pour_mu;
    if (*s.bed.pour_mu == 0) ps.contact.k_t = pp.k_t = 0;
  }
  log.printf("prepare: %zu grains in %d layers; estimated bed height %.4g m (%.4g D_p); Cundall local damping %.2g; "
             "pouring at dt = %.4g s (t_col/%.3g) with friction mu = %.3g%s, checked at the run's dt with mu = %.3g",
             n, layers, h_est, h_est / p.d_p, kAlpha, pp.dt, p.t_col / pp.dt, pp.mu, pp.k_t == 0 ? " (no shear springs)" : "", p.mu);

  std::unique_ptr<Engine> e;
  CheckpointState state;
  double floor = 0;
  std::size_t placed = 0;
  for (int L = 0; L < layers; ++L) {
    const std::size_t count = (n - placed) / static_cast<std::size_t>(layers - L);
    double top = place_layer(s, all, placed, count, floor, rng, p.d_max);
    if (top > s.box.height)
      throw InputError(s.where("box", "height") + ": a poured layer reaches " + std::to_string(top) +
                       " m, above the box; raise [box] height or [bed] layers");
    ParticleInit layer;
    for (std::size_t k = placed; k < placed + count; ++k)
      layer.add(all.id[k], ParticleKind::grain, all.radius[k], all.mass[k], &all.position[3 * k], &all.velocity[3 * k]);
    if (!e) {
      e = make_scene_engine(ps, pp, layer, false);
      e->setup();
    } else {
      state = e->checkpoint();
      for (std::size_t k = 0; k < layer.size(); ++k) {
        state.id.push_back(layer.id[k]);
        state.kind.push_back(0);
        state.radius.push_back(layer.radius[k]);
        state.mass.push_back(layer.mass[k]);
        for (int d = 0; d < dim; ++d) {
          state.position.push_back(layer.position[3 * k + d]);
          state.velocity.push_back(layer.velocity[3 * k + d]);
          state.force.push_back(d == v ? -layer.mass[k] * s.gravity : 0.0);
          state.reference_position.push_back(layer.position[3 * k + d]);
        }
        for (int d = 0; d < (dim == 2 ? 1 : 3); ++d) { state.omega.push_back(0); state.torque.push_back(0); }
      }
      e = restored_scene_engine(ps, pp, state, false);
    }
    placed += count;
    // The layer falls as a block onto the bed and compacts row by row: the time to fall
    // the gap plus the rows' free space, with margin, under the local damping (falling
    // grains accelerate at (1 - alpha) g).
    const double rows = std::ceil((top - floor) / (1.15 * p.d_max));
    const double fall = 0.75 * p.d_max + rows * (1.15 * p.d_max - p.d_p);
    const double t_fall = 1.5 * std::sqrt(2.0 * fall / ((1.0 - kAlpha) * g)) + 50.0 * p.t_col;
    e->set_local_damping(kAlpha);
    e->advance(static_cast<std::int64_t>(t_fall / pp.dt));
    Snapshot snap;
    e->snapshot(SnapshotFields{}, snap);
    floor = highest_top(snap, v) + 0.2 * p.d_max;
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    log.printf("layer %d/%d poured: %zu grains, bed top %.4g m, simulated %.4g s, %.0f s elapsed, ETA of the pouring %.0f s",
               L + 1, layers, placed, floor - 0.2 * p.d_max, e->time(), wall, wall * (layers - L - 1) / (L + 1));
  }
  // settle: FIRE (or, for comparison, damped dynamics) until the net forces are tiny
  const double weight = p.m_g * g;
  const bool fire = std::getenv("CRATER_SETTLE_CUNDALL") == nullptr;
  e->set_local_damping(fire ? 0.0 : kAlpha);
  e->set_fire_relaxation(fire);
  const std::int64_t chunk = 2000;
  // The limit only stops a bed that never settles: 3D beds creep for longer than 2D ones
  // (the 3D reference bed was still at 2e-3 after 200 periods).
  double settle_limit = s.bed.settle_time > 0 ? s.bed.settle_time : 2000.0 * (4.0 * h_est / c);
  // The settled target: mean |F| below 1e-9 of the weight, unless round-off forbids it.
  const double floor_ratio = settle_force_floor(s, p, h_est);
  const double target = settle_force_target(floor_ratio);
  log.printf("settle: FIRE until the mean |F|/(m g) < %.3g (1e-9, or the round-off floor k eps H/(m g) = %.3g)", target,
             floor_ratio);
  double settled = 0;
  int chunks = 0;
  for (;;) {
    e->advance(chunk);
    settled += static_cast<double>(chunk) * pp.dt;
    auto st = e->grain_motion_stats();
    const double fr = st[1] / static_cast<double>(n) / weight;
    if (++chunks % 10 == 0) {
      log.printf("settle: t = %.4g s, mean |F|/(m g) = %.3g, largest speed %.3g m/s", settled, fr, st[0]);
    }
    if (fr < target) break;
    if (settled > settle_limit) {
      log.printf("settle: stopped at the limit t = %.4g s ([bed] settle_time) with mean |F|/(m g) = %.3g", settled, fr);
      break;
    }
  }
  // the run's dt and the scene's friction from here on; remove the last motion, then the real law alone
  e = restored_scene_engine(s, p, e->checkpoint(), false);
  e->set_local_damping(0.0);
  e->freeze_grains();
  e->advance(2000);
  e->freeze_grains();
  // check: undisturbed run with the real law, no grain moves more than 1e-6 D_p
  Snapshot before, after;
  e->snapshot(SnapshotFields{}, before);
  const std::int64_t check = 10000;
  CheckpointState ready = e->checkpoint();
  e->advance(check);
  e->snapshot(SnapshotFields{}, after);
  double worst = 0;
  {
    std::vector<std::size_t> idx_after(after.particle_count());
    std::vector<std::size_t> pos(static_cast<std::size_t>(*std::max_element(after.id.begin(), after.id.end()) + 1));
    for (std::size_t k = 0; k < after.particle_count(); ++k) pos[static_cast<std::size_t>(after.id[k])] = k;
    for (std::size_t k = 0; k < before.particle_count(); ++k) {
      const std::size_t m = pos[static_cast<std::size_t>(before.id[k])];
      double d2 = 0;
      for (int d = 0; d < dim; ++d) {
        double dx = after.position[3 * m + d] - before.position[3 * k + d];
        if (before.periodic[d]) { double len = before.box_hi[d] - before.box_lo[d]; dx -= len * std::nearbyint(dx / len); }
        d2 += dx * dx;
      }
      worst = std::max(worst, std::sqrt(d2));
    }
  }
  // the bed handed on is the one before the check (the check only verifies it)
  e = restored_scene_engine(s, p, ready, scene_needs_ledger(s));
  auto st = e->grain_motion_stats();
  rep.mean_force_ratio = st[1] / static_cast<double>(n) / weight;
  rep.mean_torque_ratio = st[2] / static_cast<double>(n) / weight;
  rep.kinetic_energy = e->energy().kinetic_translation + e->energy().kinetic_rotation;
  rep.max_check_move_over_dp = worst / p.d_p;
  rep.check_steps = check;
  rep.steps = e->step();
  double h, pf;
  measure_bed(s, before, h, pf);
  rep.height_over_dp = h / p.d_p;
  rep.packing_fraction = pf;
  rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return e;
}

std::string describe(const BedReport& r) {
  char buf[1024];
  std::snprintf(buf, sizeof buf,
                "bed: height %.4g D_p, packing fraction %.4f, mean |F|/(m g) = %.3g, mean |tau|/(r m g) = %.3g, kinetic energy "
                "%.3g J\n"
                "bed check: %lld undisturbed steps with the real law, largest move %.3g D_p (%s 1e-6)\n"
                "bed prepared in %lld steps, %.1f s",
                r.height_over_dp, r.packing_fraction, r.mean_force_ratio, r.mean_torque_ratio, r.kinetic_energy,
                static_cast<long long>(r.check_steps), r.max_check_move_over_dp, r.max_check_move_over_dp <= 1e-6 ? "passes" : "FAILS",
                static_cast<long long>(r.steps), r.seconds);
  return buf;
}

}  // namespace crater
