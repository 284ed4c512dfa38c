#include "sim/bed_preparation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <random>
#include <cstdlib>

#include "sim/random_packing.hpp"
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

// The settling target of the mean |F|/(m g) (the study's "of the order of 1e-9"), and how
// the settling notices that round-off forbids it: once below the floor k eps H/(m g), no new
// lowest value by this factor for this many chunks of 2000 steps (measured on a 1000-grain
// 2D bed at the study's parameters, floor 1.0e-8: the mean wanders between 1e-9 and 3e-9 from
// 2.4 s of settling on, its lowest drifting down by 10% in 20 s).
constexpr double kSettleTarget = 1e-9;
constexpr double kFloorGain = 0.8;
constexpr int kFloorPatience = 10;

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
  return p.stiffness_scale * std::numeric_limits<double>::epsilon() * h_est / (p.m_smallest * std::max(s.gravity, 1e-9));
}

namespace {

// Pouring and settling only need a stable integration, not the run's accuracy: the static
// packing they end in does not depend on dt. So they run at about t_col/10 (a quarter of
// Verlet's single-contact limit 2/omega, room for several contacts per grain), and the
// run's own dt takes over for the last relaxation and the undisturbed check.
// Pouring friction ([bed] pour_mu): frictionless pouring needs no shear springs at all
// (the engine without history), packs denser and settles without the frictional creep
// of a loose packing; the resting bed then gets the scene's friction, which a static
// packing with no tangential forces does not disturb.
struct PreparationLaw {
  Scene scene;
  DerivedParameters p;
};
PreparationLaw preparation_law(const Scene& s, const DerivedParameters& p) {
  PreparationLaw l{s, p};
  l.p.dt = std::max(p.dt, std::min(0.1 * p.t_col, 0.15 * p.dt_stable));
  if (s.bed.pour_mu) {
    l.scene.contact.mu = l.p.mu = *s.bed.pour_mu;
    if (*s.bed.pour_mu == 0) l.scene.contact.k_t = l.p.k_t = 0;
  }
  return l;
}

// The study's protocol: layers poured one after the other onto the bed below, each falling
// as a block under Cundall's local damping.
std::unique_ptr<Engine> pour_layers(const Scene& s, const DerivedParameters& p, const PreparationLaw& law, ParticleInit& all,
                                    RunLog& log, const std::chrono::steady_clock::time_point t0) {
  const int dim = s.dimension, v = dim - 1;
  const std::size_t n = all.size();
  const int layers = std::max(1, std::min<int>(s.bed.layers, static_cast<int>(n)));
  std::mt19937_64 rng(s.grains.seed * 7919 + 17);
  const double g = std::max(s.gravity, 1e-9);
  const double h_est = estimated_bed_height(s, all);
  const Scene& ps = law.scene;
  const DerivedParameters& pp = law.p;
  log.printf("prepare: %zu grains poured in %d layers; estimated bed height %.4g m (%.4g D_p); Cundall local damping %.2g; "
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
  return e;
}

// A random packing at packing fraction phi (random_packing.hpp) between the bottom wall and a
// lid at the height those grains fill at phi, handed to the engine at rest.
std::unique_ptr<Engine> pack_grains(const Scene& s, const DerivedParameters& p, const PreparationLaw& law, ParticleInit& all,
                                    double phi, RunLog& log, const std::chrono::steady_clock::time_point t0) {
  PackingRegion region{s.dimension, s.box.width, s.box.depth, 0.0, s.box.periodic_x, s.box.periodic_y};
  region.height = 1.0;
  region.height = packing_fraction_of(region, all.radius) / phi;
  const double room = s.box.height - (s.intruder.present ? 2.0 * p.intruder_diameter : 0.0);
  if (region.height > room)
    throw InputError(s.where("bed", "packing_fraction") + ": the grains fill " + std::to_string(region.height) +
                     " m at this packing fraction, more than the box holds above them with room for the intruder; raise [box] height");
  RandomPackingOptions o;
  o.seed = s.grains.seed;
  o.report = [&](const std::string& line) { log.line(line); };
  log.printf("prepare: %zu grains packed at random to packing fraction %.4g between the bottom wall and a lid at %.6g m (%.4g D_p), "
             "FIRE on the overlaps while the radii grow from %.2g to 1",
             all.size(), phi, region.height, region.height / p.d_p, o.start_scale);
  const RandomPacking pk = random_packing(region, all.radius, o);
  if (!pk.converged)
    throw InputError(s.where("bed", "packing_fraction") + " = " + std::to_string(phi) +
                     ": these grains jam below it (overlaps of " + std::to_string(pk.largest_overlap / p.d_p) +
                     " D_p remain after " + std::to_string(pk.iterations) + " iterations); lower packing_fraction");
  all.position = pk.position;
  std::fill(all.velocity.begin(), all.velocity.end(), 0.0);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  log.printf("pack: %lld iterations, no overlaps left (largest %.3g D_p), %.1f s elapsed; gravity and friction mu = %.3g on, "
             "settling at dt = %.4g s (t_col/%.3g)",
             static_cast<long long>(pk.iterations), pk.largest_overlap / p.d_p, wall, law.p.mu, law.p.dt, p.t_col / law.p.dt);
  auto e = make_scene_engine(law.scene, law.p, all, false);
  e->setup();
  return e;
}

// How a bed relaxes to rest: FIRE for a poured bed (a 3D bed of 50000 spheres poured with
// friction still crept after 39 minutes of Cundall-damped settling, mean |F|/(m g) about
// 1e-4), Cundall's local damping for a packed one (4700 spheres packed at 0.62, 42 D high,
// at the study's parameters: at rest in 76000 steps with it, 182000 with FIRE, which kept
// stopping the grains in small avalanches). CRATER_SETTLE_CUNDALL=1 takes Cundall's for both.
bool settles_by_fire(const Scene& s) {
  return s.bed.source != BedSource::pack && std::getenv("CRATER_SETTLE_CUNDALL") == nullptr;
}

// Relaxation of the bed in `e`, in chunks of 2000 steps, until the mean |F|/(m g) is below
// 1e-9, or, once below the round-off floor, until it stops falling; `lowest` then holds the
// state of the lowest value seen. Returns true in the second case.
bool settle(const Scene& s, const DerivedParameters& p, double dt, Engine& e, std::size_t n, double h_est, RunLog& log,
            CheckpointState& lowest) {
  const double weight = p.m_smallest * std::max(s.gravity, 1e-9);
  bool fire = settles_by_fire(s);
  e.set_local_damping(fire ? 0.0 : kAlpha);
  e.set_fire_relaxation(fire);
  const std::int64_t chunk = 2000;
  // The limit only stops a bed that never settles: 3D beds creep for longer than 2D ones
  // (a poured 3D bed was still at 2e-3 after 200 periods).
  const double settle_limit = s.bed.settle_time > 0 ? s.bed.settle_time : 2000.0 * (4.0 * h_est / p.grain_speed);
  const double floor_ratio = settle_force_floor(s, p, h_est);
  log.printf("settle: %s until the mean |F|/(m g) < %.3g, or, below the round-off floor k eps H/(m g) = %.3g, until it "
             "stops falling (no new low by a factor %.2g in %lld steps; the lowest state is kept)",
             fire ? "FIRE" : "Cundall's local damping (0.7)", kSettleTarget, floor_ratio, kFloorGain,
             static_cast<long long>(kFloorPatience * chunk));
  double settled = 0, best = INFINITY;
  int chunks = 0, since_best = 0;
  for (;;) {
    e.advance(chunk);
    settled += static_cast<double>(chunk) * dt;
    auto st = e.grain_motion_stats();
    const double fr = st[1] / static_cast<double>(n) / weight;
    if (++chunks % 10 == 0) log.printf("settle: t = %.4g s, mean |F|/(m g) = %.3g, largest speed %.3g m/s", settled, fr, st[0]);
    if (fr < kSettleTarget) {
      lowest = e.checkpoint();
      return false;
    }
    if (!fire && fr < floor_ratio) {
      // at the floor: FIRE's stops explore more states near it than the damping does
      fire = true;
      e.set_local_damping(0.0);
      e.set_fire_relaxation(true);
      log.printf("settle: below the floor at t = %.4g s (mean |F|/(m g) = %.3g); FIRE from here", settled, fr);
    }
    if (fr < floor_ratio && fr < best) {
      if (fr < kFloorGain * best) since_best = 0;
      best = fr;
      lowest = e.checkpoint();
    } else if (best < floor_ratio && ++since_best >= kFloorPatience) {
      log.printf("settle: at the round-off floor after %.4g s: mean |F|/(m g) = %.3g, lowest %.3g (kept)", settled, fr, best);
      return true;
    }
    if (settled > settle_limit) {
      log.printf("settle: stopped at the limit t = %.4g s ([bed] settle_time) with mean |F|/(m g) = %.3g", settled, fr);
      if (!(best < fr)) lowest = e.checkpoint();
      return false;
    }
  }
}

}  // namespace

std::unique_ptr<Engine> prepare_bed(const Scene& s, const DerivedParameters& p, RunLog& log, BedReport& rep) {
  const auto t0 = std::chrono::steady_clock::now();
  const int dim = s.dimension;
  ParticleInit all = grains_of_scene(s, p);
  const std::size_t n = all.size();
  const double weight = p.m_smallest * std::max(s.gravity, 1e-9);
  const double h_est = estimated_bed_height(s, all);
  const PreparationLaw law = preparation_law(s, p);
  std::unique_ptr<Engine> e = s.bed.source == BedSource::pack ? pack_grains(s, p, law, all, s.bed.packing_fraction, log, t0)
                                                              : pour_layers(s, p, law, all, log, t0);
  CheckpointState settled;
  rep.at_round_off_floor = settle(s, p, law.p.dt, *e, n, h_est, log, settled);
  // The run's dt and the scene's friction from here on. The bed at rest under the real law:
  // every grain stopped and the forces evaluated afresh (no dashpot of the last step's
  // velocities in them); the mean |F|/(m g) of that.
  const auto stop_and_weigh = [&](Engine& en) {
    en.freeze_grains();
    en.setup();
    return en.grain_motion_stats()[1] / static_cast<double>(n) / weight;
  };
  e = restored_scene_engine(s, p, settled, false);
  e->set_local_damping(0.0);
  const double relaxed = stop_and_weigh(*e);
  CheckpointState lowest = e->checkpoint();
  e->advance(2000);
  // The settled state or 2000 steps of the real law from it: the lower (the settled one in the
  // packed test beds: 2.2e-9 against 1.4e-8 in 2D, 1.3e-9 against 8.4e-9 in 3D).
  if (const double after = stop_and_weigh(*e); after <= kSettleTarget || after <= relaxed) {
    lowest = e->checkpoint();
  } else {
    log.printf("settle: 2000 steps of the real law end at mean |F|/(m g) = %.3g, the settled state at %.3g: the settled one is the bed",
               after, relaxed);
  }
  e = restored_scene_engine(s, p, lowest, false);
  stop_and_weigh(*e);
  // check: undisturbed run with the real law, no grain moves more than 1e-6 D_p
  Snapshot& before = rep.bed;
  Snapshot after;
  SnapshotFields with_contacts;
  with_contacts.contacts = true;
  e->snapshot(with_contacts, before);
  const std::int64_t check = 10000;
  CheckpointState ready = e->checkpoint();
  e->advance(check);
  e->snapshot(SnapshotFields{}, after);
  double worst = 0;
  {
    std::vector<std::size_t> pos(static_cast<std::size_t>(*std::max_element(after.id.begin(), after.id.end()) + 1));
    for (std::size_t k = 0; k < after.particle_count(); ++k) pos[static_cast<std::size_t>(after.id[k])] = k;
    for (std::size_t k = 0; k < before.particle_count(); ++k) {
      const std::size_t m = pos[static_cast<std::size_t>(before.id[k])];
      double d2 = 0;
      for (int d = 0; d < dim; ++d) {
        const double dx = before.nearest_image(d, after.position[3 * m + d] - before.position[3 * k + d]);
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
  rep.coordination = coordination_number(before);
  rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return e;
}

double coordination_number(const Snapshot& b) {
  std::size_t grains = 0, ends = 0;
  for (std::size_t k = 0; k < b.particle_count(); ++k) grains += b.kind[k] == ParticleKind::grain;
  for (std::size_t c = 0; c < b.contact_count(); ++c) ends += b.contact_j[c] == kWallIndex ? 1 : 2;
  return grains ? static_cast<double>(ends) / static_cast<double>(grains) : 0.0;
}

std::string describe(const BedReport& r) {
  char buf[1024];
  std::snprintf(buf, sizeof buf,
                "bed: height %.4g D_p, packing fraction %.4f, coordination number %.3f, mean |F|/(m g) = %.3g, mean |tau|/(r m g) = %.3g "
                "(%s), kinetic energy %.3g J\n"
                "bed check: %lld undisturbed steps with the real law, largest move %.3g D_p (%s 1e-6)\n"
                "bed prepared in %lld steps, %.1f s",
                r.height_over_dp, r.packing_fraction, r.coordination, r.mean_force_ratio, r.mean_torque_ratio,
                r.at_round_off_floor ? "settled to the round-off floor of the positions" : "settled below 1e-9",
                r.kinetic_energy, static_cast<long long>(r.check_steps), r.max_check_move_over_dp,
                r.max_check_move_over_dp <= 1e-6 ? "passes" : "FAILS", static_cast<long long>(r.steps), r.seconds);
  return buf;
}

}  // namespace crater
