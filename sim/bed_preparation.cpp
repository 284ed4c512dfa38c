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
// The largest |F|/(m g) of a settled state: a grain still rolling off a perch (a sphere on
// two contacts) or sliding has a net force that the mean hides; from rest a grain under
// f m g moves 0.5 f g t^2 in the check's 10000 steps at t_col/50 (t = 0.064 s), 1e-6 D_p at
// f = 1e-5.
constexpr double kLargestForce = 1e-5;
// Near rest (a mean |F|/(m g) below this) a bed under Cundall's damping whose mean stops
// falling (no new lowest by kFloorGain in kFloorPatience chunks) goes on under FIRE: the
// damping scales forces, so a sphere rolling freely (no force, no torque: on the bottom wall
// or in a groove) keeps its speed for ever. The 3D 250000 bed at the study's parameters: mean
// 4.5e-7 from 4.1 s to 7.2 s of settling, one sphere at a steady 5.27e-3 m/s for 2 s.
constexpr double kPlateauWatch = 1e-5;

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
// packing they end in does not depend on dt. So they run at min(t_col/6, dt_s/4), a quarter
// of Verlet's single-contact limit dt_s = 2/omega (room for several contacts per grain;
// at the study's parameters t_col/6.3, with which the 2D and 3D reference beds come to rest
// in half the steps they took at t_col/10.5), and the run's own dt takes over for the last
// relaxation and the undisturbed check.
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
  l.p.dt = std::max(p.dt, std::min(p.t_col / 6.0, 0.25 * p.dt_stable));
  if (s.bed.pour_mu) {
    l.scene.contact.mu = l.p.mu = *s.bed.pour_mu;
    if (*s.bed.pour_mu == 0) l.scene.contact.k_t = l.p.k_t = 0;
  }
  return l;
}

// The Verlet skin of a bed in preparation, in D_p. Its grains move a few hundredths of a
// diameter in all, so its lists take a thinner skin than a run's 0.3 D_p: every step scans
// the far entries (pairs in the lists but apart) for new contacts, a third of a 3D settling
// step at 0.3 D_p. Measured on the 3D 50000-sphere reference bed (two threads, its first
// 20000 settling steps, a scratch build with the skin from the environment): 4.9 ms a step at
// 0.3, 4.0 at 0.1, 3.7 at 0.05 (the lists rebuilt more often early on, when grains still
// fall); the whole beds: docs/beds.md. The grains keep a run's order (sort_skin):
// the sums over all grains (FIRE's power) run in it.
constexpr double kBedSkin = 0.05;

// The engine's parameters in preparation: no ledger, the thin lists, the grains sorted as in a run.
EngineConfig bed_config(const Scene& s, const DerivedParameters& p) {
  EngineConfig c = engine_config(s, p, kBedSkin);
  c.ledger = false;
  c.sort_skin = kRunSkinOverDp * p.d_p;
  return c;
}
std::unique_ptr<Engine> bed_engine(const Scene& s, const DerivedParameters& p, const ParticleInit& grains) {
  return make_scene_engine(s, bed_config(s, p), grains);
}
std::unique_ptr<Engine> bed_engine(const Scene& s, const DerivedParameters& p, const CheckpointState& state) {
  return restored_scene_engine(s, bed_config(s, p), state);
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
             "pouring at dt = %.4g s (t_col/%.3g) with friction mu = %.3g%s, checked at the run's dt with mu = %.3g; Verlet skin %.3g D_p",
             n, layers, h_est, h_est / p.d_p, kAlpha, pp.dt, p.t_col / pp.dt, pp.mu, pp.k_t == 0 ? " (no shear springs)" : "", p.mu,
             kBedSkin);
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
      e = bed_engine(ps, pp, layer);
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
      e = bed_engine(ps, pp, state);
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
             "settling at dt = %.4g s (t_col/%.3g), Verlet skin %.3g D_p",
             static_cast<long long>(pk.iterations), pk.largest_overlap / p.d_p, wall, law.p.mu, law.p.dt, p.t_col / law.p.dt, kBedSkin);
  auto e = bed_engine(law.scene, law.p, all);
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
// 1e-9 with no grain above kLargestForce, or, once below the round-off floor, until it stops
// falling; `lowest` then holds the best state seen (one with no grain above kLargestForce
// before any other, the lowest mean among them). Returns true in the second case. A bed
// under Cundall's damping goes on under FIRE from the floor on: the damping reduces every
// force that does work by 70%, so the forces it leaves are not those at rest, and FIRE's
// stops find lower states there (the 2D reference bed, seed 1: 5.2e-9 at rest against the
// damping's 8.2e-9).
bool settle(const Scene& s, const DerivedParameters& p, double dt, Engine& e, std::size_t n, double h_est, RunLog& log,
            CheckpointState& lowest, std::int64_t& steps_run) {
  const double weight = p.m_smallest * std::max(s.gravity, 1e-9);
  bool fire = settles_by_fire(s);
  e.set_local_damping(fire ? 0.0 : kAlpha);
  e.set_fire_relaxation(fire);
  const std::int64_t chunk = 2000;
  // The limit only stops a bed that never settles: 3D beds creep for longer than 2D ones
  // (a poured 3D bed was still at 2e-3 after 200 periods).
  const double settle_limit = s.bed.settle_time > 0 ? s.bed.settle_time : 2000.0 * (4.0 * h_est / p.grain_speed);
  const double floor_ratio = settle_force_floor(s, p, h_est);
  log.printf("settle: %s until the mean |F|/(m g) < %.3g with no grain above %.3g, or, below the round-off floor k eps H/(m g) "
             "= %.3g, until it stops falling (no better state by a factor %.2g in %lld steps; the best is kept)",
             fire ? "FIRE" : "Cundall's local damping (0.7), FIRE from the floor on", kSettleTarget, kLargestForce,
             floor_ratio, kFloorGain, static_cast<long long>(kFloorPatience * chunk));
  const auto fire_from_here = [&] {
    fire = true;
    e.set_local_damping(0.0);
    e.set_fire_relaxation(true);
  };
  const auto started = std::chrono::steady_clock::now();
  double settled = 0, best = INFINITY, damped_best = INFINITY;
  bool best_whole = false;
  int chunks = 0, since_best = 0, since_damped_best = 0;
  for (;;) {
    e.advance(chunk);
    steps_run += chunk;
    settled += static_cast<double>(chunk) * dt;
    auto st = e.grain_motion_stats();
    const double fr = st[1] / static_cast<double>(n) / weight, fmax = st[3] / weight;
    if (++chunks % 10 == 0)
      log.printf("settle: t = %.4g s, mean |F|/(m g) = %.3g, largest %.3g, largest speed %.3g m/s (%.0f s of wall time in this settling)",
                 settled, fr, fmax, st[0], std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
    // a state is whole if no grain is still on its way
    const bool whole = fmax <= kLargestForce;
    if (whole && fr < kSettleTarget) {
      lowest = e.checkpoint();
      return false;
    }
    if (!fire && fr < floor_ratio) {
      // at the floor: FIRE's stops explore more states near it than the damping does
      fire_from_here();
      log.printf("settle: below the floor at t = %.4g s (mean |F|/(m g) = %.3g, largest %.3g); FIRE from here", settled, fr, fmax);
    } else if (!fire && fr < kPlateauWatch) {
      if (fr < kFloorGain * damped_best) {
        damped_best = fr;
        since_damped_best = 0;
      } else if (++since_damped_best >= kFloorPatience) {
        fire_from_here();
        log.printf("settle: the damped mean stopped falling at t = %.4g s (mean |F|/(m g) = %.3g, no new lowest by a factor %.2g "
                   "in %lld steps, largest %.3g, largest speed %.3g m/s); FIRE from here",
                   settled, fr, kFloorGain, static_cast<long long>(kFloorPatience * chunk), fmax, st[0]);
      }
    }
    if (fr < floor_ratio && (whole > best_whole || (whole == best_whole && fr < best))) {
      if (whole > best_whole || fr < kFloorGain * best) since_best = 0;
      best = fr;
      best_whole = whole;
      lowest = e.checkpoint();
    } else if (best < floor_ratio && ++since_best >= kFloorPatience) {
      log.printf("settle: at the round-off floor after %.4g s: mean |F|/(m g) = %.3g (largest %.3g), best %.3g%s (kept)", settled, fr,
                 fmax, best, best_whole ? "" : ", with a grain above the largest");
      return true;
    }
    if (settled > settle_limit) {
      log.printf("settle: stopped at the limit t = %.4g s ([bed] settle_time) with mean |F|/(m g) = %.3g, largest %.3g", settled, fr,
                 fmax);
      if (!(best < fr)) lowest = e.checkpoint();
      return false;
    }
  }
}

// Spheres on two contacts. A sphere touching two others can turn about the line through its
// two contact points (rolling on both at once stretches no spring): a hinge held only by
// gravity, a pendulum of period about 2 pi sqrt(D_p/g) (0.9 s at D_p = 0.2 m; longer as the
// hinge tilts towards the vertical). Relaxing the whole bed cannot bring it to the bottom of
// its swing: FIRE stops every grain whenever the bed's power turns negative, which its
// 50000 other grains do every few hundred steps, and Cundall's damping reaches the round-off
// floor in a few swings. What is left, a few 1e-5 of its weight, moves it 0.5 f g t^2 in the
// check (3.7e-6 D_p at f = 3.7e-5, the 3D reference bed, seed 1). So each grain still above
// kLooseForce after the bed settled is relaxed on its own: FIRE on the grains within
// kLooseReach of such a grain, in an engine of the grains within kShellReach of one, the
// others held where they are (set_mobile_grains), until the largest force on a moving grain
// is below kLooseForce; the bed takes their new positions, spins and contact histories.
constexpr double kLooseForce = 1e-6;   // of the grain's weight
constexpr double kLooseReach = 1.1;    // D_max from a loose grain's centre: it and the grains it touches
constexpr double kShellReach = 3.0;    // D_max: the held grains around them
constexpr double kLooseSwings = 20.0;  // periods 2 pi sqrt(D_p/g) at most
constexpr int kLooseRounds = 3;        // of relaxing them and settling the bed again

// Returns false (and leaves st) when no grain is above kLooseForce.
bool relax_loose_grains(const Scene& s, const DerivedParameters& p, CheckpointState& st, RunLog& log) {
  const int dim = s.dimension;
  const std::size_t np = st.id.size();
  const double weight_g = std::max(s.gravity, 1e-9);
  // |F|/(m g) of particle k of a state
  const auto force_ratio = [&](const CheckpointState& c, std::size_t k) {
    double f2 = 0;
    for (int d = 0; d < dim; ++d) f2 += c.force[k * dim + d] * c.force[k * dim + d];
    return std::sqrt(f2) / (c.mass[k] * weight_g);
  };
  std::vector<std::size_t> loose;
  double largest = 0;
  for (std::size_t k = 0; k < np; ++k) {
    if (st.kind[k] != 0) continue;
    const double f = force_ratio(st, k);
    largest = std::max(largest, f);
    if (f > kLooseForce) loose.push_back(k);
  }
  if (loose.empty()) return false;
  const double len[3] = {s.box.width, s.box.depth, 0.0};
  const bool periodic[3] = {s.box.periodic_x, dim == 3 && s.box.periodic_y, false};
  const auto distance2 = [&](std::size_t a, std::size_t b) {
    double r2 = 0;
    for (int d = 0; d < dim; ++d) {
      double u = st.position[a * dim + d] - st.position[b * dim + d];
      if (d < dim - 1 && periodic[d]) u -= len[d] * std::round(u / len[d]);
      r2 += u * u;
    }
    return r2;
  };
  // 0: far, 1: held, 2: moves
  std::vector<std::uint8_t> role(np, 0);
  const double reach2 = std::pow(kLooseReach * p.d_max, 2), shell2 = std::pow(kShellReach * p.d_max, 2);
  for (std::size_t k = 0; k < np; ++k) {
    if (st.kind[k] != 0) continue;
    for (std::size_t l : loose) {
      const double r2 = distance2(k, l);
      if (r2 < reach2) { role[k] = 2; break; }
      if (r2 < shell2) role[k] = 1;
    }
  }
  CheckpointState sub;
  sub.dimension = dim;
  std::vector<std::int64_t> mobile;
  std::vector<std::uint8_t> in_sub_by_id;
  std::int64_t top_id = 0;
  for (auto i : st.id) top_id = std::max(top_id, i);
  in_sub_by_id.assign(static_cast<std::size_t>(top_id) + 1, 0);
  const int rdim = dim == 2 ? 1 : 3;
  const bool images = st.image.size() == np * dim, refs = st.reference_position.size() == np * dim;
  for (std::size_t k = 0; k < np; ++k) {
    if (role[k] == 0) continue;
    in_sub_by_id[static_cast<std::size_t>(st.id[k])] = role[k];
    if (role[k] == 2) mobile.push_back(st.id[k]);
    sub.id.push_back(st.id[k]);
    sub.kind.push_back(0);
    sub.radius.push_back(st.radius[k]);
    sub.mass.push_back(st.mass[k]);
    for (int d = 0; d < dim; ++d) {
      sub.position.push_back(st.position[k * dim + d]);
      sub.velocity.push_back(0.0);
      sub.force.push_back(st.force[k * dim + d]);
      if (images) sub.image.push_back(st.image[k * dim + d]);
      if (refs) sub.reference_position.push_back(st.reference_position[k * dim + d]);
    }
    for (int d = 0; d < rdim; ++d) { sub.omega.push_back(0.0); sub.torque.push_back(st.torque[k * rdim + d]); }
  }
  const auto in_sub = [&](std::int64_t id) { return id >= 0 && id <= top_id && in_sub_by_id[static_cast<std::size_t>(id)] != 0; };
  const auto moves = [&](std::int64_t id) { return id >= 0 && id <= top_id && in_sub_by_id[static_cast<std::size_t>(id)] == 2; };
  for (std::size_t h = 0; h < st.history_id_i.size(); ++h) {
    const std::int64_t i = st.history_id_i[h], j = st.history_id_j[h];
    if (!in_sub(i) || !(j < 0 || in_sub(j))) continue;
    sub.history_id_i.push_back(i);
    sub.history_id_j.push_back(j);
    for (int d = 0; d < dim; ++d) sub.history_shear.push_back(st.history_shear[h * dim + d]);
  }
  auto e = bed_engine(s, p, sub);
  e->set_mobile_grains(mobile);
  e->set_local_damping(0.0);
  const std::size_t ns = sub.id.size();
  // the largest |F|/(m g) of a moving grain, forces evaluated at rest
  const auto largest_moving = [&](Engine& en) {
    en.freeze_grains();
    en.setup();
    const CheckpointState c = en.checkpoint();
    double worst = 0;
    for (std::size_t k = 0; k < c.id.size(); ++k)
      if (c.kind[k] == 0 && moves(c.id[k])) worst = std::max(worst, force_ratio(c, k));
    en.set_mobile_grains(mobile);  // the held grains' forces of setup() would move them in the next step
    return worst;
  };
  const double swing = 2.0 * M_PI * std::sqrt(p.d_p / weight_g);
  const std::int64_t chunk = 2000, limit = static_cast<std::int64_t>(kLooseSwings * swing / p.dt);
  std::int64_t steps = 0;
  const auto t0 = std::chrono::steady_clock::now();
  double now = largest_moving(*e);
  while (now > kLooseForce && steps < limit) {
    e->set_fire_relaxation(true);  // afresh from the stopped grains
    e->advance(chunk);
    steps += chunk;
    now = largest_moving(*e);
  }
  const CheckpointState done = e->checkpoint();
  log.printf("settle: %zu grains above %.3g of their weight (largest %.3g): FIRE on the %zu grains within %.3g D_max of them, "
             "the %zu around them held, %lld steps (%.3g s simulated, %.1f s): largest on a moving grain %.3g",
             loose.size(), kLooseForce, largest, mobile.size(), kLooseReach, ns - mobile.size(), static_cast<long long>(steps),
             static_cast<double>(steps) * p.dt, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), now);
  // the bed with the moved grains' state and every contact history of theirs
  CheckpointState& out = st;
  const std::vector<std::int64_t> old_i = std::move(st.history_id_i), old_j = std::move(st.history_id_j);
  const std::vector<double> old_shear = std::move(st.history_shear);
  std::vector<std::size_t> at(static_cast<std::size_t>(top_id) + 1, np);
  for (std::size_t k = 0; k < np; ++k) at[static_cast<std::size_t>(st.id[k])] = k;
  for (std::size_t q = 0; q < done.id.size(); ++q) {
    if (done.kind[q] != 0 || !moves(done.id[q])) continue;
    const std::size_t k = at[static_cast<std::size_t>(done.id[q])];
    for (int d = 0; d < dim; ++d) {
      out.position[k * dim + d] = done.position[q * dim + d];
      out.velocity[k * dim + d] = 0.0;
      out.force[k * dim + d] = done.force[q * dim + d];
      if (images && done.image.size() == done.id.size() * dim) out.image[k * dim + d] = done.image[q * dim + d];
    }
    for (int d = 0; d < rdim; ++d) { out.omega[k * rdim + d] = 0.0; out.torque[k * rdim + d] = done.torque[q * rdim + d]; }
  }
  out.history_id_i.clear(); out.history_id_j.clear(); out.history_shear.clear();
  const auto keep = [&](std::int64_t i, std::int64_t j, const double* shear) {
    out.history_id_i.push_back(i);
    out.history_id_j.push_back(j);
    out.history_shear.insert(out.history_shear.end(), shear, shear + dim);
  };
  for (std::size_t h = 0; h < old_i.size(); ++h)
    if (!moves(old_i[h]) && !moves(old_j[h])) keep(old_i[h], old_j[h], &old_shear[h * dim]);
  for (std::size_t h = 0; h < done.history_id_i.size(); ++h)
    if (moves(done.history_id_i[h]) || moves(done.history_id_j[h]))
      keep(done.history_id_i[h], done.history_id_j[h], &done.history_shear[h * dim]);
  out.list_position.clear();  // the lists are built afresh from the new positions
  out.damping_id_i.clear(); out.damping_id_j.clear(); out.damping_pending.clear();
  return true;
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
  std::int64_t steps_run = e->step();  // the pouring's
  rep.at_round_off_floor = settle(s, p, law.p.dt, *e, n, h_est, log, settled, steps_run);
  // the grains on a hinge relaxed on their own, then the bed around them settled again (the
  // held grains took up the moved ones' change of force: 1e-2 of a weight in the 3D
  // reference bed, which a few thousand steps of the whole bed remove)
  for (int round = 0; round < kLooseRounds && relax_loose_grains(law.scene, law.p, settled, log); ++round) {
    e = bed_engine(law.scene, law.p, settled);
    rep.at_round_off_floor = settle(s, p, law.p.dt, *e, n, h_est, log, settled, steps_run);
  }
  // The run's dt and the scene's friction from here on. The bed at rest under the real law:
  // every grain stopped and the forces evaluated afresh (no dashpot of the last step's
  // velocities in them); the mean |F|/(m g) of that.
  const auto stop_and_weigh = [&](Engine& en) {
    en.freeze_grains();
    en.setup();
    return en.grain_motion_stats()[1] / static_cast<double>(n) / weight;
  };
  e = bed_engine(s, p, settled);
  e->set_local_damping(0.0);
  const double relaxed = stop_and_weigh(*e);
  CheckpointState lowest = e->checkpoint();
  e->advance(2000);
  steps_run += 2000;
  // The settled state or 2000 steps of the real law from it: the lower (the settled one in the
  // packed test beds: 1.8e-9 against 1.5e-8 in 2D, 8.3e-10 against 8.2e-9 in 3D).
  if (const double after = stop_and_weigh(*e); after <= kSettleTarget || after <= relaxed) {
    lowest = e->checkpoint();
  } else {
    log.printf("settle: 2000 steps of the real law end at mean |F|/(m g) = %.3g, the settled state at %.3g: the settled one is the bed",
               after, relaxed);
  }
  e = bed_engine(s, p, lowest);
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
  std::size_t worst_k = 0;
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
      if (d2 > worst * worst) {
        worst = std::sqrt(d2);
        worst_k = k;
      }
    }
    rep.check_worst_id = before.id[worst_k];
    rep.check_worst_height = before.position[3 * worst_k + dim - 1];
    const auto at = [&](std::int32_t q) { return q >= 0 && static_cast<std::size_t>(q) == worst_k; };
    rep.check_worst_contacts = 0;
    for (std::size_t q = 0; q < before.contact_count(); ++q)
      rep.check_worst_contacts += at(before.contact_i[q]) || at(before.contact_j[q]);
  }
  // the bed handed on is the one before the check (the check only verifies it)
  e = restored_scene_engine(s, p, ready, scene_needs_ledger(s));
  auto st = e->grain_motion_stats();
  rep.mean_force_ratio = st[1] / static_cast<double>(n) / weight;
  rep.largest_force_ratio = st[3] / weight;
  rep.mean_torque_ratio = st[2] / static_cast<double>(n) / weight;
  rep.kinetic_energy = e->energy().kinetic_translation + e->energy().kinetic_rotation;
  rep.max_check_move_over_dp = worst / p.d_p;
  rep.check_steps = check;
  rep.steps = steps_run;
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
                "(%s), largest |F|/(m g) = %.3g, kinetic energy %.3g J\n"
                "bed check: %lld undisturbed steps with the real law, largest move %.3g D_p (%s 1e-6; grain id %lld at height %.4g m, "
                "%d contacts)\n"
                "bed prepared in %lld steps, %.1f s",
                r.height_over_dp, r.packing_fraction, r.coordination, r.mean_force_ratio, r.mean_torque_ratio,
                r.at_round_off_floor ? "settled to the round-off floor of the positions" : "settled below 1e-9",
                r.largest_force_ratio, r.kinetic_energy, static_cast<long long>(r.check_steps), r.max_check_move_over_dp,
                r.max_check_move_over_dp <= 1e-6 ? "passes" : "FAILS", static_cast<long long>(r.check_worst_id), r.check_worst_height,
                r.check_worst_contacts, static_cast<long long>(r.steps), r.seconds);
  return buf;
}

}  // namespace crater
