#pragma once
// Engine<Dim, Law, Friction>: structure-of-arrays grains, a cell list + Verlet list with
// skin for the grains, the intruder handled apart (its own list, so it does not inflate the
// grain cells), flat walls, velocity Verlet as LAMMPS fix nve/sphere.
//
// Determinism: every list row is kept sorted by partner index, the lists are split at each
// build into the entries touching then and the rest (split_lists), and every grain's forces
// are summed in one fixed order of those entries, whichever loop and thread count adds
// them. So results are bitwise independent of the thread count; particles are re-sorted
// (and wrapped into the periodic box) only at fixed step multiples, and a checkpoint holds
// the positions the lists were built from, so a restart reproduces an uninterrupted run
// bitwise. The sort orders the grains by cell and then by id, a function of the positions
// alone: the ranks of a decomposed run (set_halo, grain_halo.hpp) each keep their grains in
// this global order, so their sums run as on one rank, and such a run is bitwise one rank's.
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <map>
#include <numeric>
#include <vector>

#include "sim/engine.hpp"
#include "sim/fire_relaxation.hpp"
#include "sim/fixed_order_sum.hpp"
#include "sim/boundary_contacts.hpp"
#include "sim/cell_grid.hpp"
#include "sim/double_lanes.hpp"
#include "sim/granular_contact_lanes.hpp"
#include "sim/granular_contact.hpp"
#include "sim/grain_state.hpp"
#include "sim/interrupt.hpp"
#include "sim/keep_rows.hpp"
#include "sim/minimum_image.hpp"
#include "sim/pair_history_table.hpp"
#include "sim/sphere_integrator.hpp"

namespace crater {

template <int Dim, class Law, bool Friction>
class EngineImpl final : public Engine {
  static constexpr int R = kSpinComponents<Dim>;
  static constexpr int V = Dim - 1;  // vertical axis
  static constexpr int H = Friction ? Dim : 0;  // history components per entry
  // Grain indices and flags of the grain-grain entries: 8 bytes, the width of the lane
  // loop's doubles (pair_lanes)
  using Index = std::uint64_t;
  static constexpr std::int64_t kSortInterval = 1000;
  // Per grain-grain entry, for the ledger: the dashpot and shear-spring forces (normal,
  // tangential dashpot, tangential rest).
  static constexpr int kPairFd = 3 * Dim;
  // Below this many grains a step is too short for threads to pay for their start-up.
  static constexpr std::size_t kParallelMin = 4000;
  // entries per chunk of the one-thread pair loop: 4 (2D) or 7 (3D) results of 8 bytes each,
  // 32 or 56 kB, in L2 (256 measured 1-2% slower, 64 25% slower: the loop's set-up per chunk)
  static constexpr std::size_t kPairChunk = 1024;

 public:
  EngineImpl(const EngineConfig& c, const ParticleInit& p) : cfg_(c) {
    integrator_.configure(c.dt, c.inertia_factor, c.gravity);
    law_.k_n = c.k_n; law_.k_t = c.k_t; law_.gamma_n = c.gamma_n; law_.gamma_t = c.gamma_t; law_.mu = c.mu;
    law_.clip_normal = c.clip_normal_force;
    for (int d = 0; d < Dim; ++d) {
      lo_[d] = c.box_lo[d];
      hi_[d] = c.box_hi[d];
      len_[d] = hi_[d] - lo_[d];
      periodic_[d] = d == V ? false : c.periodic[d];
    }
    cells_.set_box(lo_, len_, periodic_);
    std::size_t n = 0;
    for (std::size_t k = 0; k < p.size(); ++k) n += p.kind[k] == ParticleKind::grain;
    resize(n);
    std::size_t g = 0;
    for (std::size_t k = 0; k < p.size(); ++k) {
      if (p.kind[k] == ParticleKind::intruder) {
        std::array<double, 3> x{}, v{}, w{};
        for (int d = 0; d < 3; ++d) { x[d] = p.position[3 * k + d]; v[d] = p.velocity[3 * k + d]; w[d] = p.omega[3 * k + d]; }
        add_intruder_with_id(p.radius[k], p.mass[k], x, v, p.id[k], w);
        continue;
      }
      g_.id[g] = p.id[k];
      g_.radius[g] = p.radius[k];
      g_.mass[g] = p.mass[k];
      const bool images = p.image.size() == 3 * p.size();
      for (int d = 0; d < Dim; ++d) {
        g_.x[d][g] = p.position[3 * k + d];
        g_.v[d][g] = p.velocity[3 * k + d];
        if (images && periodic_[d]) g_.image[d][g] = p.image[3 * k + d];
        g_.xref[d][g] = unwrapped(d, g);
      }
      if constexpr (Dim == 2) g_.w[0][g] = p.omega[3 * k + 2];
      else for (int d = 0; d < 3; ++d) g_.w[d][g] = p.omega[3 * k + d];
      ++g;
    }
    max_radius_ = 0;
    for (double r : g_.radius) max_radius_ = std::max(max_radius_, r);
    min_radius_ = g_.radius.empty() ? 0 : *std::min_element(g_.radius.begin(), g_.radius.end());
  }

  // --- interface ---------------------------------------------------------------------
  void setup() override {
    resort();
    compute_forces(false);
    dashpots_charged_ = false;
    rebase_sliding();
  }

  // Only the last step keeps every entry's force and sliding flag for snapshot(); the
  // steps before it add each chunk of entries into the grains as it is evaluated
  // (compute_forces_impl).
  void advance(std::int64_t n) override {
    struct KeepAfter {
      bool& keep;
      ~KeepAfter() { keep = true; }
    } reset{keep_contacts_};
    for (std::int64_t k = 0; k < n; ++k) {
      if (interrupt_signal()) {
        // the state must be whole for the checkpoint an interrupted run takes here
        finish_pending_kick();
        throw Interrupted(interrupted_message(step_, time_));
      }
      keep_contacts_ = k + 1 == n;
      one_step(k + 1 < n);
    }
  }
  std::int64_t step() const override { return step_; }
  double time() const override { return time_; }
  int dimension() const override { return Dim; }
  std::size_t particle_count() const override { return n_ + (body_.present ? 1 : 0); }
  std::int64_t rebuild_count() const override { return rebuilds_; }
  OverlapRecord largest_overlap() const override { return worst_; }

  BodyState intruder() const override {
    BodyState b;
    b.present = body_.present;
    if (!b.present) return b;
    for (int d = 0; d < Dim; ++d) {
      b.position[d] = body_.x[d];
      b.velocity[d] = body_.v[d];
      b.force[d] = body_.fc[d];
      b.total_force[d] = body_.f[d];
    }
    b.radius = body_.radius;
    b.mass = body_.mass;
    b.peak_force = body_.peak_force;
    b.peak_time = body_.peak_time;
    b.lowest = body_.lowest;
    return b;
  }
  std::array<double, 3> wall_force() const override {
    std::array<double, 3> out{};
    for (int d = 0; d < Dim; ++d) out[d] = wall_force_[d];
    return out;
  }

  // Folds the shear springs' running work into the sliding channel, so that the channel is
  // continuous where the stored forces are dropped (set-up, a new intruder).
  void rebase_sliding() {
    if constexpr (Friction) {
      if (!ledger_on()) return;
      const double et = elastic_energies()[1];
      ledger_acc_.dissipated_sliding = sliding_before_pending(et);
      spring_absorbed_ = 0;
      sliding_offset_ = et;
    }
  }

  // The sliding channel before the pending half of the last charge is taken back (J), with
  // et the shear springs' energy now.
  double sliding_before_pending(double et) const {
    return ledger_acc_.dissipated_sliding + (spring_absorbed_ - et + sliding_offset_);
  }

  // Elastic energy of every touching contact's springs, J: [0] normal, [1] tangential.
  std::array<double, 2> elastic_energies() const;

  void reset_clock() override {
    clock_origin_ = step_;
    time_ = 0;
  }

  void set_reference() override {
    for (int d = 0; d < Dim; ++d)
      for (std::size_t i = 0; i < n_; ++i) g_.xref[d][i] = unwrapped(d, i);
    std::fill(g_.dissipated.begin(), g_.dissipated.end(), 0.0);
    std::fill(pair_damp_.begin(), pair_damp_.end(), 0.0);
    ledger_acc_ = {};
  }

  void add_intruder(double radius, double mass, const std::array<double, 3>& position, const std::array<double, 3>& velocity,
                    std::int64_t id, const std::array<double, 3>& omega) override {
    std::int64_t next = 0;
    for (auto i : g_.id) {
      next = std::max(next, i + 1);
      if (i == id) throw InputError("the intruder's atom id " + std::to_string(id) + " is a grain's id too");
    }
    if (halo_ != nullptr) next = static_cast<std::int64_t>(halo_->max_over_ranks(static_cast<double>(next)));
    add_intruder_with_id(radius, mass, position, velocity, id >= 0 ? id : next, omega);
    build_intruder_list();
    // over several ranks the ghosts' velocities and spins are the owners' after the drift;
    // the forces below need them after the last kick
    if (halo_ != nullptr) halo_->refresh(g_);
    // the grains' forces are recomputed unchanged (same state), so the dashpot and spring
    // charges of the last step stand, with their pending halves
    compute_forces(false);
    rebase_sliding();
  }

  void set_halo(GrainHaloBase* halo) override {
    halo_ = dynamic_cast<GrainHalo<Dim>*>(halo);
    if (halo != nullptr && halo_ == nullptr) throw InputError("the decomposition is of another dimension than the engine");
    if (halo_ != nullptr && ledger_on())
      throw InputError("the energy ledger is not built for a run over several MPI ranks; run on one rank or without [output] energy");
    // a restored or set-up engine goes over to the ranks now, its lists built again where
    // they were (as restore() builds them), so that it continues as on one rank
    if (halo_ != nullptr && lists_built()) migrate(true);
  }

  void freeze_grains() override {
    for (int d = 0; d < Dim; ++d) std::fill(g_.v[d].begin(), g_.v[d].end(), 0.0);
    for (int d = 0; d < R; ++d) std::fill(g_.w[d].begin(), g_.w[d].end(), 0.0);
  }
  void set_local_damping(double alpha) override { local_damping_ = alpha; }
  void set_fire_relaxation(bool on) override {
    if (on && halo_ != nullptr) throw InputError("FIRE relaxation is not built for a run over several MPI ranks");
    fire_.set(on);
  }
  void set_mobile_grains(const std::vector<std::int64_t>& ids) override {
    mobile_by_id_.clear();
    if (ids.empty()) return;
    std::int64_t top = 0;
    for (auto i : g_.id) top = std::max(top, i);
    mobile_by_id_.assign(static_cast<std::size_t>(top) + 1, 0);
    for (auto i : ids)
      if (i >= 0 && i <= top) mobile_by_id_[static_cast<std::size_t>(i)] = 1;
    hold_immobile_grains();
  }
  void scale_grain_velocities(double s) override {
    for (int d = 0; d < Dim; ++d) for (auto& x : g_.v[d]) x *= s;
    for (int d = 0; d < R; ++d) for (auto& x : g_.w[d]) x *= s;
  }
  std::array<double, 4> grain_motion_stats() const override {
    double vmax2 = 0, fsum = 0, tsum = 0, fmax2 = 0;
    for (std::size_t i = 0; i < n_; ++i) {
      double v2 = 0, f2 = 0, t2 = 0;
      for (int d = 0; d < Dim; ++d) { v2 += g_.v[d][i] * g_.v[d][i]; f2 += g_.f[d][i] * g_.f[d][i]; }
      for (int d = 0; d < R; ++d) t2 += g_.t[d][i] * g_.t[d][i];
      vmax2 = std::max(vmax2, v2);
      fmax2 = std::max(fmax2, f2);
      fsum += std::sqrt(f2);
      tsum += std::sqrt(t2) / g_.radius[i];
    }
    return {std::sqrt(vmax2), fsum, tsum, std::sqrt(fmax2)};
  }

  EnergyLedger energy() const override;
  void snapshot(const SnapshotFields& fields, Snapshot& out) const override;
  CheckpointState checkpoint() const override;
  void restore(const CheckpointState& s) override;
  void keep_owned(CheckpointState& s) const;

 private:
  struct Body {
    bool present = false;
    std::int64_t id = -1;
    double x[Dim]{}, v[Dim]{}, f[Dim]{}, fc[Dim]{}, w[R]{}, t[R]{}, xbuild[Dim]{}, xref[Dim]{};
    double vd[Dim]{}, wd[R]{};  // the dashpots' predicted velocities (Law::full_step_dashpot)
    double radius = 0, mass = 0, dissipated = 0;
    double peak_force = 0, peak_time = 0, lowest = 0;
  };

  // --- state -------------------------------------------------------------------------
  void resize(std::size_t n) {
    // grain indices are 32-bit in the cells and the transposed lists
    if (n >= (std::size_t{1} << 32) - 1)
      throw InputError("at most 4294967294 grains per run (" + std::to_string(n) + " given)");
    n_ = n;
    g_.resize(n);
    integrator_.invalidate();
  }

  // omega: spin, rad/s (2D: its z component)
  void add_intruder_with_id(double radius, double mass, const std::array<double, 3>& x, const std::array<double, 3>& v,
                            std::int64_t id, const std::array<double, 3>& omega) {
    body_ = Body{};
    body_.present = true;
    body_.id = id;
    body_.radius = radius;
    body_.mass = mass;
    for (int d = 0; d < Dim; ++d) { body_.x[d] = x[d]; body_.v[d] = v[d]; body_.xref[d] = x[d]; }
    if constexpr (Dim == 2) body_.w[0] = omega[2];
    else for (int d = 0; d < 3; ++d) body_.w[d] = omega[d];
    body_.lowest = body_.x[V];
  }

  double unwrapped(int d, std::size_t i) const {
    return periodic_[d] ? g_.x[d][i] + static_cast<double>(g_.image[d][i]) * len_[d] : g_.x[d][i];
  }

  // --- integration (LAMMPS fix nve/sphere) -------------------------------------------
  // `more`: another step follows in this advance(), so the grains' second half kick may be
  // left to the next step's first half kick, in one loop (kick_pending_; not with the
  // ledger or FIRE, which read the velocities in between). Between advance() calls the
  // state is whole.
  void one_step(bool more) {
    const double dt = cfg_.dt;
    const double dtf = 0.5 * dt;
    const double dtfrotate = dtf / cfg_.inertia_factor;
    int left_box = 0;  // some grain is outside the box (check_box then names it)
    // the grains' gravity goes into the second half kick's loop (one parallel region less per
    // step), unless local damping reads the whole force first; fixed within an advance()
    const bool gravity_in_kick = local_damping_ <= 0 && cfg_.gravity != 0.0;
    const bool parallel = n_ > kParallelMin;
    double maxdisp2 = integrator_.kick_and_drift(g_, box_bounds(), parallel, kick_pending_, gravity_in_kick, left_box);
    kick_pending_ = false;
    const std::int64_t bad = maxdisp2 <= std::numeric_limits<double>::max() ? -1 : find_bad_state();
    if (body_.present) {
      const double dtfm = dtf / body_.mass;
      for (int d = 0; d < Dim; ++d) { body_.v[d] += dtfm * body_.f[d]; body_.x[d] += dt * body_.v[d]; }
      const double dtirotate = dtfrotate / (body_.radius * body_.radius * body_.mass);
      for (int d = 0; d < R; ++d) body_.w[d] += dtirotate * body_.t[d];
    }
    ++step_;
    time_ = static_cast<double>(step_ - clock_origin_) * dt;
    if (bad >= 0) fail_state(bad);
    // the ghosts' state from their owners (their own integration above used partial forces)
    if (halo_ != nullptr) maxdisp2 = halo_->refresh(g_);
    if (left_box) check_box();

    if (step_ % kSortInterval == 0) {
      resort();
    } else if (maxdisp2 > 0.25 * cfg_.skin * cfg_.skin) {
      rebuild();
    } else if (body_.present) {
      double b2 = 0;
      for (int d = 0; d < Dim; ++d) { double u = body_.x[d] - body_.xbuild[d]; b2 += u * u; }
      const double allow = 0.5 * (cfg_.intruder_skin - cfg_.skin);
      if (b2 > allow * allow) build_intruder_list();
    }
    compute_forces(true, gravity_in_kick);

    if (more && !ledger_on() && !fire_.on() && mobile_by_id_.empty()) {
      kick_pending_ = true;
      kick_gravity_ = gravity_in_kick;
    } else integrator_.kick(g_, parallel, gravity_in_kick);
    if (body_.present) {
      const double dtfm = dtf / body_.mass;
      for (int d = 0; d < Dim; ++d) body_.v[d] += dtfm * body_.f[d];
      const double dtirotate = dtfrotate / (body_.radius * body_.radius * body_.mass);
      for (int d = 0; d < R; ++d) body_.w[d] += dtirotate * body_.t[d];
    }
    if (ledger_on()) account_damping();
    if (!mobile_by_id_.empty()) hold_immobile_grains();
    if (fire_.on()) fire_mix();
  }

  // A held grain's velocity, spin, force and torque are zeroed at the end of each step: the
  // next step's first half kick then leaves it where it is, and FIRE's sums do not see it.
  void hold_immobile_grains() {
#pragma omp parallel for schedule(static) if (n_ > kParallelMin)
    for (std::size_t i = 0; i < n_; ++i)
      if (!mobile_by_id_[static_cast<std::size_t>(g_.id[i])]) {
        for (int d = 0; d < Dim; ++d) g_.v[d][i] = g_.f[d][i] = 0.0;
        for (int d = 0; d < R; ++d) g_.w[d][i] = g_.t[d][i] = 0.0;
      }
  }

  // The second half kick one_step left to the next step, done now: the same operations as
  // in a step that ends an advance() (the intruder's kick does not depend on the grains').
  void finish_pending_kick() {
    if (!kick_pending_) return;
    integrator_.kick(g_, n_ > kParallelMin, kick_gravity_);
    kick_pending_ = false;
  }

  void fire_mix() {
    if (!fire_.mix<Dim>(n_, n_ > kParallelMin, sum_scratch_, g_.f, g_.v)) freeze_grains();
  }

  std::int64_t find_bad_state() const {
    for (std::size_t i = 0; i < n_; ++i)
      for (int d = 0; d < Dim; ++d)
        if (!std::isfinite(g_.x[d][i]) || !std::isfinite(g_.v[d][i])) return static_cast<std::int64_t>(i);
    return -1;
  }
  [[noreturn]] void fail_state(std::int64_t i) const {
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "step %lld: grain id %lld has a non-finite position or velocity (NaN/Inf); the time step is "
                  "too large for the contact stiffness or an overlap ran away: use a smaller dt (dt_over_tcol)",
                  static_cast<long long>(step_), static_cast<long long>(g_.id[static_cast<std::size_t>(i)]));
    throw RunError(buf);
  }

  // The box as per-axis bounds: a grain is outside along d when x < lo - r or x > hi + r,
  // wholly through the bottom wall or a side wall. A periodic axis has infinite bounds, and
  // so has the top: it is open (grains splashed above it fly on under gravity and still
  // collide, binned in the top row of cells), as a LAMMPS box shrink-wrapped upward; the box
  // height only sizes the cell grid. One form for the threaded position update
  // (kick_and_drift) and for check_box, which then names the first such grain and stops.
  using BoxBounds = typename SphereIntegrator<Dim>::BoxBounds;
  BoxBounds box_bounds() const {
    BoxBounds b{};
    constexpr double inf = std::numeric_limits<double>::infinity();
    for (int d = 0; d < Dim; ++d) {
      const bool walled = d == V || !periodic_[d];
      b.lo[d] = walled ? lo_[d] : -inf;
      b.hi[d] = walled && d != V ? hi_[d] : inf;
    }
    return b;
  }

  void check_box() const {
    const BoxBounds box = box_bounds();
    for (std::size_t i = 0; i < n_; ++i) {
      for (int d = 0; d < Dim; ++d) {
        const double x = g_.x[d][i];
        if (!std::isfinite(x)) fail_state(static_cast<std::int64_t>(i));
        if (box.outside(d, x, g_.radius[i])) {
          static const char* axis = "xyz";
          char buf[512];
          std::snprintf(buf, sizeof buf,
                        "step %lld: grain id %lld passed through the %s (%c = %.6g m, box %.6g to %.6g m): the contact "
                        "did not hold it; lower the impact speed or dt (dt_over_tcol)",
                        static_cast<long long>(step_), static_cast<long long>(g_.id[i]),
                        d == V ? "bottom wall" : "side wall", axis[d], x, lo_[d], hi_[d]);
          throw RunError(buf);
        }
      }
    }
  }

  // --- neighbour search ----------------------------------------------------------------
  // Both grids of the cell grid (cell_grid.hpp) for the grains now: the lists' and the sort's.
  void setup_cells() { cells_.setup(max_radius_, cfg_.skin, cfg_.sort_skin < 0 ? cfg_.skin : cfg_.sort_skin); }

  // Wraps periodic coordinates into the box and orders the grains by cell (spatial sort).
  void resort() {
    if (halo_ == nullptr) save_history(false);  // (migrate() carries them over several ranks)
    for (int d = 0; d < Dim; ++d) {
      if (!periodic_[d]) continue;
      for (std::size_t i = 0; i < n_; ++i) {
        double& x = g_.x[d][i];
        while (x < lo_[d]) { x += len_[d]; --g_.image[d][i]; }
        while (x >= hi_[d]) { x -= len_[d]; ++g_.image[d][i]; x = std::max(x, lo_[d]); }
      }
    }
    if (!cells_.ready()) setup_cells();
    for (std::size_t i = 0; i < n_; ++i) g_.sort_cell[i] = cells_.sort_key(g_, i);
    if (halo_ != nullptr) {
      migrate();
      return;
    }
    // by cell, then by id: the order is a function of the positions alone, so that every
    // rank of a decomposed run keeps its grains in the order of one rank (grain_halo.hpp)
    std::vector<std::uint32_t> order(n_);
    std::iota(order.begin(), order.end(), 0u);
    std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
      return in_global_order(g_.sort_cell[a], g_.id[a], g_.sort_cell[b], g_.id[b]);
    });
    g_.permute(order);
    integrator_.invalidate();
    build_lists();
  }

  // A list build over several ranks: the contact histories leave with their grains, the
  // halo hands back the rank's new grains (in global order), and the lists are built anew,
  // the histories found by id pair as after a sort.
  void migrate(bool at_build_positions = false) {
    history_records_.clear();
    if constexpr (Friction)
      visit_histories(true, [&](std::int64_t a, std::int64_t b, const double* sh) {
        HistoryRecord h;
        h.a = a;
        h.b = b;
        for (int d = 0; d < Dim; ++d) h.shear[d] = sh[d];
        history_records_.push_back(h);
      });
    halo_->exchange(g_, history_records_);
    n_ = g_.size();
    integrator_.invalidate();
    old_rows_ = false;
    if constexpr (Friction) {
      // the grain and wall histories go by id pair (finish_row, build_wall_list), the
      // intruder's through its own list (build_intruder_list keeps what it holds)
      history_.clear_and_reserve(history_records_.size());
      body_contacts_.grain.clear(); body_contacts_.grain_id.clear(); body_contacts_.touching.clear(); body_contacts_.shear.clear();
      for (const HistoryRecord& h : history_records_) {
        if (body_.present && h.b == body_.id) {
          body_contacts_.grain.push_back(0);
          body_contacts_.grain_id.push_back(h.a);
          body_contacts_.touching.push_back(1);
          for (int d = 0; d < Dim; ++d) body_contacts_.shear.push_back(h.shear[d]);
          continue;
        }
        history_.put(h.a, h.b, h.shear);
      }
    }
    if (at_build_positions) {
      std::array<std::vector<double>, Dim> now = g_.x;
      g_.x = g_.xbuild;
      build_lists();
      g_.x = std::move(now);
    } else {
      build_lists();
    }
  }

  // History of every touching contact before the lists change, and the ledger's spring
  // cache (cached_spring_loss), so that they survive the rebuild. When the grain order
  // stays (`same_order`: a rebuild between sorts) the old lists themselves are kept and
  // build_lists merges each new row with the old one (both sorted by partner); after a
  // sort, by id pair through hash tables. Walls and the intruder always go by id pair.
  void save_history(bool same_order) {
    flush_pair_damping();  // the entries are about to change
    spring_saved_ = ledger_on() && spring_cache_valid_ && lists_built();
    old_rows_ = same_order && lists_built();
    if (old_rows_) {
      old_start_.swap(nbr_start_);
      old_far_start_.swap(far_start_);
      old_j_.swap(nbr_j_);
      old_touching_.swap(touching_);
      if constexpr (Friction) old_shear_.swap(shear_);
      if (spring_saved_) old_spring_.swap(pair_spring_);
    } else if (spring_saved_) {
      spring_history_.clear_and_reserve(nbr_j_.size());
      for (std::size_t i = 0; i < n_; ++i)
        for (std::size_t e : row_entries(i))
          if (touching_[e]) spring_history_.put(g_.id[i], g_.id[nbr_j_[e]], &pair_spring_[e * (Dim + 1)]);
    }
    if constexpr (Friction) {
      history_.clear_and_reserve((old_rows_ ? 0 : nbr_j_.size()) + wall_contacts_.grain.size() + body_contacts_.grain.size());
      visit_histories(!old_rows_, [&](std::int64_t a, std::int64_t b, const double* sh) { history_.put(a, b, sh); });
    }
  }

  // Every shear history the state carries, as put(id, partner id, shear seen from the
  // first): the grain pairs of the lists (with `pairs`; carries_shear, not the touching
  // flags, which without the ledger only the last step of an advance() writes), the walls'
  // (partner -2 - wall) and the intruder's. (The intruder's own against the wall apart.)
  template <class Put>
  void visit_histories(bool pairs, const Put& put) const {
    if (pairs && lists_built())
      for (std::size_t i = 0; i < n_; ++i)
        for (std::size_t e : row_entries(i))
          if (carries_shear(touching_, shear_, e)) put(g_.id[i], g_.id[nbr_j_[e]], &shear_[e * H]);
    for (std::size_t e = 0; e < wall_contacts_.grain.size(); ++e)
      if (wall_contacts_.touching[e]) put(g_.id[wall_contacts_.grain[e]], -2 - wall_contacts_.wall[e], &wall_contacts_.shear[e * H]);
    for (std::size_t e = 0; e < body_contacts_.grain.size(); ++e)
      if (body_contacts_.touching[e]) put(g_.id[body_contacts_.grain[e]], body_.id, &body_contacts_.shear[e * H]);
  }

  void rebuild() {
    if (halo_ != nullptr) {
      migrate();
      return;
    }
    save_history(true);
    build_lists();
  }

  // Builds the grain list, the wall list and the intruder list from the current positions.
  void build_lists() {
    ++rebuilds_;
    cells_.bin(g_, n_);
    // Rows in one visit of the cells per grain: each thread collects the rows of its share
    // of grains in its own buffers, which are then copied into place; each row is sorted by
    // partner index.
    nbr_start_.assign(n_ + 1, 0);
    const double skin = cfg_.skin;
    const int threads = n_ > kParallelMin ? omp_get_max_threads() : 1;
    scratch_j_.resize(static_cast<std::size_t>(threads));
#pragma omp parallel num_threads(threads)
    {
      const std::size_t t = static_cast<std::size_t>(omp_get_thread_num());
      const std::size_t nt = static_cast<std::size_t>(omp_get_num_threads());
      const std::size_t r0 = n_ * t / nt, r1 = n_ * (t + 1) / nt;
      std::vector<Index>& sj = scratch_j_[t];
      std::size_t count = 0;
      for (std::size_t i = r0; i < r1; ++i) {
        const std::size_t before = count;
        count = cells_.neighbours(g_, i, skin, sj, count);
        nbr_start_[i + 1] = count - before;
      }
#pragma omp barrier
#pragma omp single
      {
        for (std::size_t i = 0; i < n_; ++i) nbr_start_[i + 1] += nbr_start_[i];
        const std::size_t m = nbr_start_[n_];
        resize_with_room(nbr_j_, m);
        resize_with_room(nbr_i_, m);
        resize_with_room(split_near_, m);
        split_count_.resize(n_);
        for (int d = 0; d < Dim; ++d) resize_with_room(pair_f_[d], m);
        for (int d = 0; d < R; ++d) resize_with_room(pair_t_[d], m);
        resize_with_room(pair_ov_, m);
        resize_with_room(pair_meff_, m);
        assign_with_room(touching_, m, Index{0});
        assign_with_room(sliding_, m, Index{0});
        if constexpr (Friction) assign_with_room(shear_, m * H, 0.0);
        // the buffers save_history swaps in at the next rebuild, as large (so that their
        // pages are faulted in here, once, and not in the middle of a run)
        old_j_.reserve(nbr_j_.capacity());
        old_touching_.reserve(touching_.capacity());
        if constexpr (Friction) old_shear_.reserve(shear_.capacity());
        if (ledger_on()) {
          assign_with_room(pair_diss_, m, 0.0);
          assign_with_room(pair_damp_, m, 0.0);
          assign_with_room(pair_fd_, m * kPairFd, 0.0);
          assign_with_room(pair_spring_, m * (Dim + 1), 0.0);
        }
        // valid again if save_history kept it (a rebuild in a run); not after a restore or set-up
        spring_cache_valid_ = spring_saved_;
        spring_saved_ = false;
      }
      std::copy(sj.begin(), sj.begin() + static_cast<std::ptrdiff_t>(count),
                nbr_j_.begin() + static_cast<std::ptrdiff_t>(nbr_start_[r0]));
      for (std::size_t i = r0; i < r1; ++i) finish_row(i);
    }
    split_lists();
    old_rows_ = false;
    rev_built_ = false;  // built when a gather needs it (build_transposed)
    if (ledger_on()) build_transposed();  // pending_pair_damping reads them at any time
    build_wall_list();
    for (int d = 0; d < Dim; ++d) std::copy(g_.x[d].begin(), g_.x[d].end(), g_.xbuild[d].begin());
    build_intruder_list();
  }

  // The transposed lists: for each grain, the entries where it is the partner, in entry
  // order (the threaded and the ledger gathers; one thread without the ledger needs none).
  void build_transposed() {
    if (rev_built_) return;
    rev_built_ = true;
    auto transpose = [&](std::size_t e0, std::size_t e1, std::vector<std::size_t>& start, std::vector<std::uint32_t>& entry) {
      start.assign(n_ + 1, 0);
      for (std::size_t e = e0; e < e1; ++e) ++start[nbr_j_[e] + 1];
      for (std::size_t i = 0; i < n_; ++i) start[i + 1] += start[i];
      entry.resize(e1 - e0);
      std::vector<std::size_t> fill(start.begin(), start.end() - 1);
      for (std::size_t e = e0; e < e1; ++e) entry[fill[nbr_j_[e]]++] = static_cast<std::uint32_t>(e);
    };
    transpose(0, nbr_start_[n_], rev_start_, rev_entry_);
    if (ledger_on()) transpose(nbr_start_[n_], nbr_j_.size(), far_rev_start_, far_rev_entry_);
  }

  // Whether entry e of these lists (the current or the saved ones) carries its shear history
  // into the new lists: a contact touching at the last evaluation. With the ledger every
  // step writes the touching flags; without it the lane loop writes them only at the steps
  // snapshot() reads (pair_lanes' Keep), so the test is then on the history itself: every
  // step stores +0 into each component of an open entry, and a touching entry whose shear
  // is all +0 carries exactly what a new entry starts with.
  bool carries_shear(const std::vector<Index>& touching, const std::vector<double>& shear, std::size_t e) const {
    if (ledger_on()) return touching[e] != 0;
    return !all_plus_zero(&shear[e * H]);
  }
  // Whether every component of a shear history is +0 (bits; -0 is a history to keep).
  static bool all_plus_zero(const double* sh) {
    for (int d = 0; d < H; ++d) {
      std::uint64_t bits;
      std::memcpy(&bits, &sh[d], sizeof bits);
      if (bits != 0) return false;
    }
    return true;
  }

  // Row i of the new lists, its entries in place: sorted by partner, each entry's effective
  // mass and whether it touches, and the history carried over (merged with the old row, or
  // by id pair); split_lists then moves the entries into their segments.
  void finish_row(std::size_t i) {
    std::size_t b = nbr_start_[i];
    // insertion sort by j (rows are short)
    for (std::size_t a = b + 1; a < nbr_start_[i + 1]; ++a) {
      const Index j = nbr_j_[a];
      std::size_t k = a;
      while (k > b && nbr_j_[k - 1] > j) {
        nbr_j_[k] = nbr_j_[k - 1];
        --k;
      }
      nbr_j_[k] = j;
    }
    for (std::size_t e = b; e < nbr_start_[i + 1]; ++e) {
      const Index j = nbr_j_[e];
      const double mi = g_.mass[i], mj = g_.mass[j];
      pair_meff_[e] = mi * mj / (mi + mj);
    }
    classify_row(i);
    if (old_rows_) {
      // merge with the old row's near and far parts: same grains, each sorted by partner
      std::size_t a_near = old_start_[i], a_far = old_far_start_[i];
      const std::size_t near_end = old_start_[i + 1], far_end = old_far_start_[i + 1];
      for (std::size_t e = b; e < nbr_start_[i + 1]; ++e) {
        const Index j = nbr_j_[e];
        while (a_near < near_end && old_j_[a_near] < j) ++a_near;
        while (a_far < far_end && old_j_[a_far] < j) ++a_far;
        std::size_t a;
        if (a_near < near_end && old_j_[a_near] == j) a = a_near;
        else if (a_far < far_end && old_j_[a_far] == j) a = a_far;
        else continue;
        if constexpr (Friction) {
          if (carries_shear(old_touching_, old_shear_, a)) {
            for (int d = 0; d < H; ++d) shear_[e * H + d] = old_shear_[a * H + d];
            touching_[e] = 1;
          }
        }
        if (spring_cache_valid_ && old_touching_[a]) {
          for (int d = 0; d <= Dim; ++d) pair_spring_[e * (Dim + 1) + d] = old_spring_[a * (Dim + 1) + d];
          touching_[e] = 1;
        }
      }
      return;
    }
    if constexpr (Friction) {
      for (std::size_t e = b; e < nbr_start_[i + 1]; ++e)
        if (history_.get(g_.id[i], g_.id[nbr_j_[e]], &shear_[e * H])) touching_[e] = 1;
    }
    if (spring_cache_valid_) {
      for (std::size_t e = b; e < nbr_start_[i + 1]; ++e)
        if (spring_history_.get(g_.id[i], g_.id[nbr_j_[e]], &pair_spring_[e * (Dim + 1)])) touching_[e] = 1;
    }
  }

  // Which entries of the finished row i touch at these positions (the lane loop's test on
  // the same numbers), and how many.
  void classify_row(std::size_t i) {
    const double radi = g_.radius[i];
    std::size_t count = 0;
    for (std::size_t e = nbr_start_[i]; e < nbr_start_[i + 1]; ++e) {
      double del[Dim];
      pair_del(i, e, del);
      const double radsum = radi + g_.radius[nbr_j_[e]];
      const bool near = squared_length<Dim>(del) < radsum * radsum;
      split_near_[e] = near;
      count += near;
    }
    split_count_[i] = count;
  }

  // Splits the finished rows (nbr_start_: each row whole, sorted by partner) into the near
  // segment (the entries touching now) and the far one, each in row order and keeping the
  // rows' partner order. Most far entries stay open for the lists' life: the pair loop
  // skips their blocks of 8 after a test of the distance alone (far_blocks). Without the
  // split the open entries, half of the 3D list, are spread over nearly every vector of
  // the lane loop.
  void split_lists() {
    const std::size_t m = nbr_j_.size();
    std::vector<std::size_t>& near_start = old_start_;  // free once the rows are merged
    std::vector<std::size_t>& far_start = old_far_start_;
    near_start.assign(n_ + 1, 0);
    far_start.assign(n_ + 1, 0);
    for (std::size_t i = 0; i < n_; ++i) near_start[i + 1] = near_start[i] + split_count_[i];
    far_start[0] = near_start[n_];
    for (std::size_t i = 0; i < n_; ++i)
      far_start[i + 1] = far_start[i] + (nbr_start_[i + 1] - nbr_start_[i] - split_count_[i]);
    // the destination of each entry, and each new entry's row (the lane loop's i)
    resize_with_room(split_index_, m);
#pragma omp parallel for schedule(static) if (n_ > kParallelMin)
    for (std::size_t i = 0; i < n_; ++i) {
      std::size_t a = near_start[i], c = far_start[i];
      for (std::size_t e = nbr_start_[i]; e < nbr_start_[i + 1]; ++e) split_index_[e] = split_near_[e] ? a++ : c++;
      std::fill(nbr_i_.begin() + static_cast<std::ptrdiff_t>(near_start[i]),
                nbr_i_.begin() + static_cast<std::ptrdiff_t>(near_start[i + 1]), static_cast<Index>(i));
      std::fill(nbr_i_.begin() + static_cast<std::ptrdiff_t>(far_start[i]),
                nbr_i_.begin() + static_cast<std::ptrdiff_t>(far_start[i + 1]), static_cast<Index>(i));
    }
    auto permute = [&](auto& v, std::size_t width, auto& tmp) {
      resize_with_room(tmp, m * width);
      const Index* to = split_index_.data();
#pragma omp parallel for schedule(static) if (n_ > kParallelMin)
      for (std::size_t e = 0; e < m; ++e)
        for (std::size_t d = 0; d < width; ++d) tmp[to[e] * width + d] = v[e * width + d];
      v.swap(tmp);
    };
    permute(nbr_j_, 1, old_j_);
    permute(touching_, 1, old_touching_);
    permute(pair_meff_, 1, split_value_);
    if constexpr (Friction) permute(shear_, H, old_shear_);
    if (ledger_on()) permute(pair_spring_, Dim + 1, old_spring_);
    nbr_start_.swap(near_start);
    far_start_.swap(far_start);
    // a far block is dirty if a history carried into it is not all +0 (carries_shear's test)
    const std::size_t far0 = nbr_start_[n_];
    far_dirty_.assign((m - far0 + 7) / 8, 0);
    far_live_.assign(far_dirty_.size(), std::uint8_t{1});
    if constexpr (Friction)
      for (std::size_t e = far0; e < m; ++e)
        if (!all_plus_zero(&shear_[e * H])) far_dirty_[(e - far0) / 8] = 1;
  }

  // v = n copies of `value`, growing the capacity with room to spare: the lists' length
  // changes a little at every rebuild, and a fresh allocation each time would fault in
  // new pages (measured: a tenth of the 3D run's time in the kernel).
  template <class T>
  static void assign_with_room(std::vector<T>& v, std::size_t n, T value) {
    if (v.capacity() < n) v.reserve(n + n / 4);
    v.assign(n, value);
  }
  // v resized to n, growing the capacity with the same room (a plain resize doubles it for
  // a list four entries longer: about 45 MB of fresh pages at the first 3D rebuild)
  template <class T>
  static void resize_with_room(std::vector<T>& v, std::size_t n) {
    if (v.capacity() < n) v.reserve(n + n / 4);
    v.resize(n);
  }

  // Walls: 0 the bottom, then 1,2 x lo/hi and 3,4 y lo/hi for non-periodic sides.
  void build_wall_list() { wall_contacts_.template build<H>(g_, n_, cfg_.skin, lo_, hi_, periodic_, ledger_on(), history_); }

  void build_intruder_list() {
    if (!body_.present) return;
    body_contacts_.template build<H>(g_, n_, body_.x, body_.radius, body_.id, cfg_.intruder_skin, periodic_, len_, ledger_on());
    for (int d = 0; d < Dim; ++d) body_.xbuild[d] = body_.x[d];
  }

  // --- forces --------------------------------------------------------------------------
  bool ledger_on() const { return cfg_.ledger; }
  // the grain lists exist (not before the first build)
  bool lists_built() const { return nbr_start_.size() == n_ + 1; }

  // Row i's entries, its near part then its far part: `for (std::size_t e : row_entries(i))`.
  struct RowEntries {
    std::size_t a0, a1, b0, b1;
    struct It {
      std::size_t e, a1, b0;
      std::size_t operator*() const { return e; }
      It& operator++() {
        if (++e == a1) e = b0;
        return *this;
      }
      bool operator!=(const It& o) const { return e != o.e; }
    };
    It begin() const { return {a0 == a1 ? b0 : a0, a1, b0}; }
    It end() const { return {b1, a1, b0}; }
  };
  RowEntries row_entries(std::size_t i) const { return {nbr_start_[i], nbr_start_[i + 1], far_start_[i], far_start_[i + 1]}; }

  // del = r_i - r_j of grain-grain entry e of row i (LAMMPS: delx = xtmp - x[j] with the
  // ghost x[j] = x + pbc*prd), m.
  void pair_del(std::size_t i, std::size_t e, double* del) const {
    const Index j = nbr_j_[e];
    for (int d = 0; d < Dim; ++d)
      del[d] = periodic_[d] ? g_.x[d][i] - (g_.x[d][j] + cells_.image().shift(d, g_.x[d][i] - g_.x[d][j])) : g_.x[d][i] - g_.x[d][j];
  }

  // defer_gravity: the grains' gravity left to the kick that follows (kick<true>)
  void compute_forces(bool update, bool defer_gravity = false) {
    if (!update) flush_pair_damping();  // this gather does not add the pending dashpot work
    if (ledger_on()) compute_forces_impl<true>(update, defer_gravity);
    else compute_forces_impl<false>(update, defer_gravity);
  }

  // The end-of-step velocities the dashpots see when Law::full_step_dashpot
  // (full_step_dashpot.hpp): v(t + dt/2) + dt F(t)/(2m), F(t) the force of the last step
  // (still in g_.f and g_.t here), and the spins likewise; at set-up (no half kick yet) v itself.
  // (grain_v and the others with `ahead`: the next half kick's arithmetic)
  void predict_dashpot_velocities(bool update) {
    for (int d = 0; d < Dim; ++d) vd_[d].resize(n_);
    for (int d = 0; d < R; ++d) wd_[d].resize(n_);
#pragma omp parallel for schedule(static) if (n_ > kParallelMin)
    for (std::size_t i = 0; i < n_; ++i) {
      for (int d = 0; d < Dim; ++d) vd_[d][i] = grain_v(d, i, update);
      for (int d = 0; d < R; ++d) wd_[d][i] = grain_w(d, i, update);
    }
    if (body_.present) {
      for (int d = 0; d < Dim; ++d) body_.vd[d] = body_v(d, update);
      for (int d = 0; d < R; ++d) body_.wd[d] = body_w(d, update);
    }
  }

  // Fills the dashpots' velocities of a contact input (Law::full_step_dashpot only): vi, wi
  // of the first body, vj, wj of the second (nullptr: a wall, at rest).
  static void set_dashpot_velocities(ContactInput<Dim>& in, const double* vi, const double* wi, const double* vj,
                                     const double* wj) {
    for (int d = 0; d < Dim; ++d) in.vd[d] = vj ? vi[d] - vj[d] : vi[d];
    for (int d = 0; d < R; ++d) { in.wdi[d] = wi[d]; in.wdj[d] = wj ? wj[d] : 0.0; }
  }
  // The same for grain i (and grain j), from the predicted arrays.
  void set_grain_dashpot_velocities(ContactInput<Dim>& in, std::size_t i, const double* vj, const double* wj) const {
    double vi[Dim], wi[R];
    for (int d = 0; d < Dim; ++d) vi[d] = vd_[d][i];
    for (int d = 0; d < R; ++d) wi[d] = wd_[d][i];
    set_dashpot_velocities(in, vi, wi, vj, wj);
  }

  // One grain-grain entry e of row i with the energy ledger: the contact (or its opening),
  // its result in pair_f_, pair_t_, pair_ov_, and what the ledger needs; Verlet's spring
  // error of the step accumulates into il.
  [[gnu::always_inline]] inline void pair_entry_ledger(std::size_t i, double radi, std::size_t e, bool update, bool cache_valid,
                                                       double& my_il) {
    const double dt = cfg_.dt;
    const Index j = nbr_j_[e];
    ContactInput<Dim> in;
    pair_del(i, e, in.del);
    in.rsq = squared_length<Dim>(in.del);
    const double radj = g_.radius[j];
    const double radsum = radi + radj;
    if (in.rsq >= radsum * radsum) {
      pair_diss_[e] = 0;
      if (update) {
        double vr[Dim];
        for (int d = 0; d < Dim; ++d) vr[d] = g_.v[d][i] - g_.v[d][j];
        if (cache_valid) {
          if (touching_[e]) my_il += cached_spring_loss(&pair_spring_[e * (Dim + 1)], vr, 0.0, 0.0);
        } else {
          my_il += spring_loss<false>(in.del, vr, radi, radj, false);
        }
        if (touching_[e]) {
          double wi[R], wj[R];
          for (int d = 0; d < R; ++d) { wi[d] = g_.w[d][i]; wj[d] = g_.w[d][j]; }
          pair_diss_[e] = broken_shear_energy(shear_.data() + e * H, in.del, radi, radj, vr, wi, wj);
        }
      }
      touching_[e] = 0;
      if constexpr (Friction) for (int d = 0; d < Dim; ++d) shear_[e * H + d] = 0.0;
      for (int d = 0; d < Dim; ++d) pair_f_[d][e] = 0;
      for (int d = 0; d < R; ++d) pair_t_[d][e] = 0;
      pair_ov_[e] = 0;
      return;
    }
    const bool was_touching = touching_[e];
    touching_[e] = 1;
    in.radi = radi;
    in.radj = radj;
    for (int d = 0; d < Dim; ++d) in.vr[d] = g_.v[d][i] - g_.v[d][j];
    for (int d = 0; d < R; ++d) { in.wi[d] = g_.w[d][i]; in.wj[d] = g_.w[d][j]; }
    if constexpr (Law::full_step_dashpot) {
      double vj[Dim], wj[R];
      for (int d = 0; d < Dim; ++d) vj[d] = vd_[d][j];
      for (int d = 0; d < R; ++d) wj[d] = wd_[d][j];
      set_grain_dashpot_velocities(in, i, vj, wj);
    }
    in.meff = pair_meff_[e];
    ContactOutput<Dim> co;
    double* sh = Friction ? &shear_[e * H] : nullptr;
    evaluate_contact<Dim, Law, Friction, false, true>(law_, in, sh, dt, update, co);
    sliding_[e] = co.sliding;
    for (int d = 0; d < Dim; ++d) pair_f_[d][e] = co.f[d];
    for (int d = 0; d < R; ++d) pair_t_[d][e] = co.tor[d];
    pair_ov_[e] = co.overlap;
    {
      // the spring's power and energy now (from the kernel's numbers), kept for the next step
      double* cache = &pair_spring_[e * (Dim + 1)];
      const double fs = spring_force(co.overlap, co.scale);
      const double u1 = law_.normal_energy(co.overlap, radi * radj / radsum);
      if (update) {
        if (!cache_valid) my_il += spring_loss<false>(in.del, in.vr, radi, radj, true);
        else {
          const double p1 = fs * co.vn_rate;
          my_il += was_touching ? cached_spring_loss(cache, in.vr, p1, u1) : -(0.5 * p1 * dt + u1);
        }
      }
      store_spring(cache, in.del, co.rinv, fs, u1);
      pair_diss_[e] = slide_loss(co, update);
      store_dashpots(co, &pair_fd_[e * kPairFd]);
    }
  }

  // Where the lane loop writes entry e's force, torque factor and overlap: at e - base of
  // each array (the lists' own arrays with base 0, or one chunk's buffers).
  struct PairResultArrays {
    double *f0, *f1, *f2, *t0, *t1, *t2, *ov;
    std::size_t base;
  };

  // The grain-grain entries [e0, e1) without the ledger, in one loop the compiler
  // vectorises across entries (8 lanes of AVX-512, 4 of AVX2; `ivdep`, as `omp simd` would make the
  // contact structs per-lane arrays in memory). Every entry is
  // evaluated and the open ones' results are selected away, so there is no branch on
  // "touching" to mispredict. The arithmetic is evaluate_contact's, lane by lane, so the
  // results are bitwise those of a loop over single entries (no fused multiply-add:
  // -ffp-contract=off; an open axis shifts by 0, and x_j + 0 is x_j). Everything the
  // loop reads or writes is 8 bytes wide (indices, flags), so that it runs 8 lanes of
  // doubles: one 1-byte or 4-byte array sets 64 or 16 lanes, and the registers spill.
  template <bool Update, bool Keep>
  void pair_lanes(std::size_t e0, std::size_t e1, const PairResultArrays& out) {
    const double dt = cfg_.dt;
    const Law law = law_;
    // per-axis arrays as named pointers, indexed by axis in straight-line code: GCC 12 does
    // not vectorise the loop when they sit in an array, are chosen by a loop index or are
    // captured by a lambda (it then reloads the pointers in every lane)
    constexpr int D1 = Dim > 1 ? 1 : 0, D2 = Dim > 2 ? 2 : 0, R1 = R > 1 ? 1 : 0, R2 = R > 2 ? 2 : 0;
    const double *x0 = g_.x[0].data(), *x1 = g_.x[D1].data(), *x2 = g_.x[D2].data();
    const double *v0 = g_.v[0].data(), *v1 = g_.v[D1].data(), *v2 = g_.v[D2].data();
    const double *w0 = g_.w[0].data(), *w1 = g_.w[R1].data(), *w2 = g_.w[R2].data();
    const double *vd0 = nullptr, *vd1 = nullptr, *vd2 = nullptr, *wd0 = nullptr, *wd1 = nullptr, *wd2 = nullptr;
    if constexpr (Law::full_step_dashpot) {
      vd0 = vd_[0].data(); vd1 = vd_[D1].data(); vd2 = vd_[D2].data();
      wd0 = wd_[0].data(); wd1 = wd_[R1].data(); wd2 = wd_[R2].data();
    }
    double *f0 = out.f0, *f1 = out.f1, *f2 = out.f2, *t0 = out.t0, *t1 = out.t1, *t2 = out.t2, *ovo = out.ov;
    const std::size_t base = out.base;
    const Index* ni = nbr_i_.data();
    const Index* nj = nbr_j_.data();
    const double h0 = cells_.image().half[0], h1 = cells_.image().half[D1], l0 = cells_.image().len[0], l1 = cells_.image().len[D1];
    double* shear = Friction ? shear_.data() : nullptr;
    Index* touching = touching_.data();
    Index* sliding = sliding_.data();
    const double* rad = g_.radius.data();
    const double* pmeff = pair_meff_.data();
#pragma GCC ivdep
    for (std::size_t e = e0; e < e1; ++e) {
      const Index i = ni[e], j = nj[e];
      ContactInput<Dim> in;
      lane_del<Dim>(x0, x1, x2, i, j, h0, l0, h1, l1, in.del);
      in.rsq = squared_length<Dim>(in.del);
      in.radi = rad[i];
      in.radj = rad[j];
      const double radsum = in.radi + in.radj;
      const bool touch = in.rsq < radsum * radsum;
      in.vr[0] = v0[i] - v0[j];
      in.vr[1] = v1[i] - v1[j];
      if constexpr (Dim == 3) in.vr[2] = v2[i] - v2[j];
      in.wi[0] = w0[i]; in.wj[0] = w0[j];
      if constexpr (R == 3) { in.wi[1] = w1[i]; in.wj[1] = w1[j]; in.wi[2] = w2[i]; in.wj[2] = w2[j]; }
      if constexpr (Law::full_step_dashpot) {
        in.vd[0] = vd0[i] - vd0[j];
        in.vd[1] = vd1[i] - vd1[j];
        if constexpr (Dim == 3) in.vd[2] = vd2[i] - vd2[j];
        in.wdi[0] = wd0[i]; in.wdj[0] = wd0[j];
        if constexpr (R == 3) { in.wdi[1] = wd1[i]; in.wdj[1] = wd1[j]; in.wdi[2] = wd2[i]; in.wdj[2] = wd2[j]; }
      }
      in.meff = pmeff[e];
      double sh[Dim];
      if constexpr (Friction) for (int d = 0; d < Dim; ++d) sh[d] = shear[e * H + d];
      ContactOutput<Dim> co;
      evaluate_contact<Dim, Law, Friction, false, false>(law, in, sh, dt, Update, co);
      if constexpr (Friction) for (int d = 0; d < Dim; ++d) shear[e * H + d] = touch ? sh[d] : 0.0;
      if constexpr (Keep) {
        touching[e] = touch;
        sliding[e] = touch && co.sliding;
      }
      const std::size_t k = e - base;
      f0[k] = touch ? co.f[0] : 0.0;
      f1[k] = touch ? co.f[1] : 0.0;
      if constexpr (Dim == 3) f2[k] = touch ? co.f[D2] : 0.0;
      t0[k] = touch ? co.tor[0] : 0.0;
      if constexpr (R == 3) { t1[k] = touch ? co.tor[R1] : 0.0; t2[k] = touch ? co.tor[R2] : 0.0; }
      ovo[k] = touch ? co.overlap : 0.0;
    }
  }

  // pair_lanes<true, false> with friction and LAMMPS's dashpots (every step of a run but
  // the set-up and the steps snapshot() reads), kKernelLanes entries at a time (8 with
  // AVX-512, else 4) through evaluate_contact_lanes (granular_contact_lanes.hpp, written by
  // hand: bitwise evaluate_contact, lane by lane, but with the Coulomb branch skipped when
  // no lane needs it). The entries after the last whole group go through pair_lanes.
  void pair_kernel(std::size_t e0, std::size_t e1, const PairResultArrays& out) {
    using fl = lanes::Lanes<lanes::kKernelLanes>;
    using V = fl::V;
    constexpr std::size_t W = fl::width;
    const std::size_t ew = e0 + (e1 - e0) / W * W;
    constexpr int D1 = Dim > 1 ? 1 : 0, D2 = Dim > 2 ? 2 : 0, R1 = R > 1 ? 1 : 0, R2 = R > 2 ? 2 : 0;
    const double *x0 = g_.x[0].data(), *x1 = g_.x[D1].data(), *x2 = g_.x[D2].data();
    const double *v0 = g_.v[0].data(), *v1 = g_.v[D1].data(), *v2 = g_.v[D2].data();
    const double *w0 = g_.w[0].data(), *w1 = g_.w[R1].data(), *w2 = g_.w[R2].data();
    double *f0 = out.f0, *f1 = out.f1, *f2 = out.f2, *t0 = out.t0, *t1 = out.t1, *t2 = out.t2, *ovo = out.ov;
    const std::size_t base = out.base;
    const Index* ni = nbr_i_.data();
    const Index* nj = nbr_j_.data();
    double* shear = shear_.data();
    const double* rad = g_.radius.data();
    const double* pmeff = pair_meff_.data();
    const V h0 = fl::splat(cells_.image().half[0]), h1 = fl::splat(cells_.image().half[D1]);
    const V l0 = fl::splat(cells_.image().len[0]), l1 = fl::splat(cells_.image().len[D1]);
    const V zero = fl::splat(0.0);
    const double dt = cfg_.dt;
    const Law law = law_;
    for (std::size_t e = e0; e < ew; e += W) {
      const Index* i = ni + e;
      const Index* j = nj + e;
      ContactLanesInput<Dim, fl> in;
      {  // lane_del
        const V xi = fl::gather(x0, i), xj = fl::gather(x0, j);
        in.del[0] = xi - (xj + image_shift(xi - xj, h0, l0));
      }
      if constexpr (Dim == 3) {
        const V xi = fl::gather(x1, i), xj = fl::gather(x1, j);
        in.del[1] = xi - (xj + image_shift(xi - xj, h1, l1));
        in.del[2] = fl::gather(x2, i) - fl::gather(x2, j);
      } else {
        in.del[1] = fl::gather(x1, i) - fl::gather(x1, j);
      }
      in.rsq = squared_length<Dim>(in.del);
      in.radi = fl::gather(rad, i);
      in.radj = fl::gather(rad, j);
      const V radsum = in.radi + in.radj;
      const fl::Mask touch = in.rsq < radsum * radsum;
      in.live = touch;
      in.vr[0] = fl::gather(v0, i) - fl::gather(v0, j);
      in.vr[1] = fl::gather(v1, i) - fl::gather(v1, j);
      if constexpr (Dim == 3) in.vr[2] = fl::gather(v2, i) - fl::gather(v2, j);
      in.wi[0] = fl::gather(w0, i); in.wj[0] = fl::gather(w0, j);
      if constexpr (R == 3) {
        in.wi[1] = fl::gather(w1, i); in.wj[1] = fl::gather(w1, j);
        in.wi[2] = fl::gather(w2, i); in.wj[2] = fl::gather(w2, j);
      }
      in.meff = fl::load(pmeff + e);
      V sh[Dim];
      fl::load_records<Dim>(shear + e * Dim, sh);
      ContactLanesOutput<Dim, fl> co;
      evaluate_contact_lanes<Dim, fl>(law, in, sh, dt, co);
      const std::size_t k = e - base;
      fl::store(f0 + k, touch ? co.f[0] : zero);
      fl::store(f1 + k, touch ? co.f[1] : zero);
      if constexpr (Dim == 3) fl::store(f2 + k, touch ? co.f[D2] : zero);
      fl::store(t0 + k, touch ? co.tor[0] : zero);
      if constexpr (R == 3) {
        fl::store(t1 + k, touch ? co.tor[R1] : zero);
        fl::store(t2 + k, touch ? co.tor[R2] : zero);
      }
      fl::store(ovo + k, touch ? co.overlap : zero);
      for (int d = 0; d < Dim; ++d) sh[d] = touch ? sh[d] : zero;
      fl::store_records<Dim>(shear + e * Dim, sh);
    }
    (void)f2; (void)t1; (void)t2;
    if (ew < e1) pair_lanes<true, false>(ew, e1, out);
  }

  // Whether each far entry of [c0, c1) touches (flags[e - c0]; the lane loop's test on the
  // same numbers), in a loop vectorised like pair_lanes.
  void far_touch_flags(std::size_t c0, std::size_t c1, Index* flags) const {
    constexpr int D1 = Dim > 1 ? 1 : 0, D2 = Dim > 2 ? 2 : 0;
    const double *x0 = g_.x[0].data(), *x1 = g_.x[D1].data(), *x2 = g_.x[D2].data();
    const Index* ni = nbr_i_.data();
    const Index* nj = nbr_j_.data();
    const double* rad = g_.radius.data();
    const double h0 = cells_.image().half[0], h1 = cells_.image().half[D1], l0 = cells_.image().len[0], l1 = cells_.image().len[D1];
#pragma GCC ivdep
    for (std::size_t e = c0; e < c1; ++e) {
      const Index i = ni[e], j = nj[e];
      double del[Dim];
      lane_del<Dim>(x0, x1, x2, i, j, h0, l0, h1, l1, del);
      const double radsum = rad[i] + rad[j];
      flags[e - c0] = squared_length<Dim>(del) < radsum * radsum;
    }
  }

  // The far entries [e0, e1) (from a block boundary) in chunks: each chunk's distances
  // first, then only its blocks of 8 entries holding a touching one, or a history to clear
  // (far_dirty_), through the lane loop, into a chunk's buffers (chunk_out, unless keep) or
  // the lists' arrays (chunk_out null), each such block then handed to `evaluated(b0, b1,
  // out)`; far_live_ records which blocks went through. A skipped block's forces are all
  // zero and a grain's sums never hold -0 (they start at +0), so leaving it out changes no
  // bit.
  template <class Evaluated>
  void scan_far_blocks(std::size_t e0, std::size_t e1, bool update, bool keep, const PairResultArrays* chunk_out,
                       Index* flags, Evaluated&& evaluated) {
    const std::size_t far0 = nbr_start_[n_];
    for (std::size_t c0 = e0; c0 < e1; c0 += kPairChunk) {
      const std::size_t c1 = std::min(e1, c0 + kPairChunk);
      far_touch_flags(c0, c1, flags);
      PairResultArrays out = list_results();
      if (chunk_out && !keep) {
        out = *chunk_out;
        out.base = c0;
      }
      for (std::size_t b0 = c0; b0 < c1; b0 += 8) {
        const std::size_t b1 = std::min(c1, b0 + 8), block = (b0 - far0) / 8;
        Index any = 0;
        for (std::size_t e = b0; e < b1; ++e) any |= flags[e - c0];
        far_live_[block] = any || far_dirty_[block];
        if (!far_live_[block]) {
          if (keep) clear_results(b0, b1);
          continue;
        }
        lane_loop(b0, b1, update, keep, out);
        far_dirty_[block] = Friction && any;  // the lanes stored +0 into every open one's history
        evaluated(b0, b1, out);
      }
    }
  }

  // The far segment on one thread: the evaluated blocks' results added into the grains in
  // entry order (straight into the records: a far row's own additions follow every entry
  // naming its grain).
  void far_blocks(bool update, bool keep, const PairResultArrays& chunk_out, double bound_d, double& worst_out,
                  std::size_t& worst_e_out) {
    constexpr int S = Dim + R;
    double worst = worst_out;
    std::size_t worst_e = worst_e_out;
    double* acc = acc_.data();
    far_flags_.resize(kPairChunk);
    scan_far_blocks(nbr_start_[n_], nbr_j_.size(), update, keep, &chunk_out, far_flags_.data(),
                    [&](std::size_t b0, std::size_t b1, const PairResultArrays& out) {
                      for (std::size_t e = b0; e < b1; ++e) {
                        const std::size_t k = e - out.base;
                        const double f[3] = {out.f0[k], out.f1[k], out.f2[k]}, t[3] = {out.t0[k], out.t1[k], out.t2[k]};
                        const Index i = nbr_i_[e], j = nbr_j_[e];
                        const double radi = g_.radius[i], radj = g_.radius[j];
                        double *ai = acc + i * S, *aj = acc + j * S;
                        for (int d = 0; d < Dim; ++d) { aj[d] -= f[d]; ai[d] += f[d]; }
                        for (int d = 0; d < R; ++d) { aj[Dim + d] -= radj * t[d]; ai[Dim + d] -= radi * t[d]; }
                        if (out.ov[k] > worst * bound_d) note_fraction(out.ov[k], e, radi, radj, worst, worst_e);
                      }
                    });
    worst_out = worst;
    worst_e_out = worst_e;
  }

  // Several threads without the ledger: the evaluated far blocks' results (far_live_) added
  // into grains [g0, g1) of g_.f and g_.t, which this thread has just gathered the near entries
  // into, in entry order, so each grain's sum takes them in the one-thread order (far
  // entries naming it, then its own far row). Every thread reads all evaluated blocks and
  // adds what falls into its grains; they are few (contacts formed since the lists were
  // built).
  void far_additions(std::size_t g0, std::size_t g1, double bound_d, double& worst_out, std::size_t& worst_e_out) {
    const std::size_t far0 = nbr_start_[n_], m = nbr_j_.size();
    double worst = worst_out;
    std::size_t worst_e = worst_e_out;
    for (std::size_t block = 0; block < far_live_.size(); ++block) {
      if (!far_live_[block]) continue;
      const std::size_t b0 = far0 + block * 8, b1 = std::min(m, b0 + 8);
      for (std::size_t e = b0; e < b1; ++e) {
        if (pair_ov_[e] == 0.0) continue;  // open: its force and torque are +0
        const Index i = nbr_i_[e], j = nbr_j_[e];
        if (j >= g0 && j < g1) {
          const double radj = g_.radius[j];
          for (int d = 0; d < Dim; ++d) g_.f[d][j] -= pair_f_[d][e];
          for (int d = 0; d < R; ++d) g_.t[d][j] -= radj * pair_t_[d][e];
        }
        if (i >= g0 && i < g1) {
          const double radi = g_.radius[i];
          for (int d = 0; d < Dim; ++d) g_.f[d][i] += pair_f_[d][e];
          for (int d = 0; d < R; ++d) g_.t[d][i] -= radi * pair_t_[d][e];
          if (pair_ov_[e] > worst * bound_d) note_fraction(pair_ov_[e], e, radi, g_.radius[j], worst, worst_e);
        }
      }
    }
    worst_out = worst;
    worst_e_out = worst_e;
  }

  // The threads' runs of the near segment [0, near_end) for this step (near_bound_, on
  // 8-entry boundaries), from near_share_, which moves halfway each step towards the shares
  // that would have given every thread the same time on the last step: its near entries at
  // its measured rate plus its far share's time (pair_seconds_). Equal entry counts left
  // one of two threads waiting 14% of a 3D impact's time: the contacts forming at the
  // intruder fall in one thread's far share, and the near entries there cost more (the
  // grains' data moves). Which thread evaluates an entry changes no result.
  void set_near_bounds(std::size_t threads, std::size_t near_end) {
    if (near_share_.size() != threads) {
      near_share_.assign(threads, 1.0 / static_cast<double>(threads));
      pair_seconds_.assign(2 * threads, 0.0);
    } else if (threads > 1) {
      // rate r_t = near seconds per entry; the common time T solves sum_t (T - F_t) / r_t = N
      double inv_r = 0, f_over_r = 0;
      bool measured = true;
      for (std::size_t t = 0; t < threads; ++t) {
        const double n = static_cast<double>(near_bound_[t + 1] - near_bound_[t]);
        if (n < 64 || pair_seconds_[2 * t] <= 0) measured = false;
        else { inv_r += n / pair_seconds_[2 * t]; f_over_r += pair_seconds_[2 * t + 1] * n / pair_seconds_[2 * t]; }
      }
      if (measured) {
        const double total_t = (static_cast<double>(near_bound_[threads]) + f_over_r) / inv_r;
        // thread t's share for the common time, at least a tenth of an equal share, so that
        // every thread's rate stays measured
        auto want = [&](std::size_t t) {
          const double n = static_cast<double>(near_bound_[t + 1] - near_bound_[t]);
          return std::max(0.1 / static_cast<double>(threads), (total_t - pair_seconds_[2 * t + 1]) * n /
                                                                   pair_seconds_[2 * t] /
                                                                   static_cast<double>(near_bound_[threads]));
        };
        double sum = 0;
        for (std::size_t t = 0; t < threads; ++t) sum += want(t);
        for (std::size_t t = 0; t < threads; ++t) near_share_[t] = 0.5 * near_share_[t] + 0.5 * want(t) / sum;
      }
    }
    near_bound_.resize(threads + 1);
    near_bound_[0] = 0;
    double cum = 0;
    for (std::size_t t = 0; t + 1 < threads; ++t) {
      cum += near_share_[t];
      const auto b = static_cast<std::size_t>(cum * static_cast<double>(near_end)) / 8 * 8;
      near_bound_[t + 1] = std::clamp(b, near_bound_[t], near_end);
    }
    near_bound_[threads] = near_end;
  }

  // Thread t's equal share [s0, s1) of the entries [a, b) among nt, on 8-entry boundaries
  // from a (whole vectors, whole far blocks).
  static void equal_share(std::size_t a, std::size_t b, std::size_t t, std::size_t nt, std::size_t& s0, std::size_t& s1) {
    const std::size_t step = ((b - a) / nt + 7) / 8 * 8;
    s0 = std::min(b, a + t * step);
    s1 = t + 1 == nt ? b : std::min(b, a + (t + 1) * step);
  }

  // Entries [e0, e1) open: what the lane loop stores for them (the flags only at a step
  // snapshot() reads).
  void clear_results(std::size_t e0, std::size_t e1, bool flags = true) {
    for (std::size_t e = e0; e < e1; ++e) {
      for (int d = 0; d < Dim; ++d) pair_f_[d][e] = 0.0;
      for (int d = 0; d < R; ++d) pair_t_[d][e] = 0.0;
      pair_ov_[e] = 0.0;
      if (flags) { touching_[e] = 0; sliding_[e] = 0; }
    }
  }

  // The lane loop's results into the lists' own arrays (base 0).
  PairResultArrays list_results() {
    constexpr int D1 = Dim > 1 ? 1 : 0, D2 = Dim > 2 ? 2 : 0, R1 = R > 1 ? 1 : 0, R2 = R > 2 ? 2 : 0;
    return {pair_f_[0].data(), pair_f_[D1].data(), pair_f_[D2].data(), pair_t_[0].data(), pair_t_[R1].data(),
            pair_t_[R2].data(), pair_ov_.data(), 0};
  }
  // The lane loop's instantiation for this call; `keep`: also the sliding flags (the step's
  // results are the ones snapshot() reads, keep_contacts_). A step's update with friction
  // and LAMMPS's dashpots goes through the hand-written kernel.
  void lane_loop(std::size_t e0, std::size_t e1, bool update, bool keep, const PairResultArrays& out) {
    if constexpr (Friction && !Law::full_step_dashpot) {
      if (update && !keep) { pair_kernel(e0, e1, out); return; }
    }
    if (update) keep ? pair_lanes<true, true>(e0, e1, out) : pair_lanes<true, false>(e0, e1, out);
    else keep ? pair_lanes<false, true>(e0, e1, out) : pair_lanes<false, false>(e0, e1, out);
  }

  // Entries [e0, e1) of either kind of loop, the results in the lists' arrays; with the
  // ledger, each entry's integration loss into its block's il_part_ (the threads' runs
  // start on 8-entry boundaries of their segment, so each block is one thread's).
  template <bool Ledger>
  void pair_range(std::size_t e0, std::size_t e1, bool update, bool cache_valid) {
    if constexpr (Ledger) {
      for (std::size_t e = e0; e < e1;) {
        const std::size_t block = il_block(e), end = std::min(e1, il_block_end(e));
        double loss = 0;  // J (in a register: the entries' stores could alias il_part_)
        for (; e < end; ++e) {
          const std::size_t i = nbr_i_[e];
          pair_entry_ledger(i, g_.radius[i], e, update, cache_valid, loss);
        }
        il_part_[block] += loss;
      }
    } else {
      (void)cache_valid;
      lane_loop(e0, e1, update, keep_contacts_, list_results());
    }
  }
  // Entry e's block of il_part_: 8 entries from the start of its segment (near, far).
  std::size_t il_block(std::size_t e) const {
    const std::size_t near_end = nbr_start_[n_];
    return e < near_end ? e / 8 : (near_end + 7) / 8 + (e - near_end) / 8;
  }
  // One past the last entry of e's block.
  std::size_t il_block_end(std::size_t e) const {
    const std::size_t near_end = nbr_start_[n_];
    return e < near_end ? std::min(near_end, (e / 8 + 1) * 8) : near_end + ((e - near_end) / 8 + 1) * 8;
  }

  // Entry e's overlap ov as a fraction of the smaller diameter, if larger than `worst`.
  static void note_fraction(double ov, std::size_t e, double radi, double radj, double& worst, std::size_t& worst_e) {
    const double frac = ov / (2.0 * std::min(radi, radj));
    // the smallest entry of equal largest ones, whatever the order the entries come in
    if (frac > worst || (frac == worst && e < worst_e)) { worst = frac; worst_e = e; }
  }

  // The row of entry e.
  std::size_t row_of(std::size_t e) const { return static_cast<std::size_t>(nbr_i_[e]); }

  // 3D, one thread (compute_forces_impl's direct additions): the whole fours of entries
  // of chunk [c0, c1) added into acc_, entry by entry in entry order with the same
  // operations on each component as the entry loop there, but each four's results loaded
  // as vectors and transposed into one record per entry (force and the torque factor's
  // first component in one register, its other two in a second), so that an entry's
  // additions are a few vector operations instead of seven loads packed into registers
  // (3D 400 steps 2.07 -> 1.95 s, docs/engine.md). Row i's sums (fi, ti, radi) come in and
  // go out; returns the first entry left to the entry loop.
  std::size_t add_near_records(std::size_t c0, std::size_t c1, std::size_t near_end, const PairResultArrays& out,
                               double bound_d, std::size_t& i, double* fi, double* ti, double& radi, double& worst,
                               std::size_t& worst_e) {
    using fl = lanes::Lanes<4>;
    using V = fl::V;
    using V2 = lanes::V2;
    constexpr int S = 6;
    double* acc = acc_.data();
    const std::size_t* start = nbr_start_.data();
    const Index* nj = nbr_j_.data();
    const double* rad = g_.radius.data();
    // the row's sums: fi and ti[0] in F, ti[1..2] in T; aj -= f is done as aj - f * 1 and
    // ti -= radi t as ti + t * (-radi), which round the same (x * 1 is x, a + -b is a - b)
    V F = V{fi[0], fi[1], fi[2], ti[0]};
    V2 T = V2{ti[1], ti[2]};
    V mi = V{1.0, 1.0, 1.0, -radi};
    V2 mi2 = V2{-radi, -radi};
    std::size_t row_end = start[i + 1];
    const std::size_t e4 = c0 + (c1 - c0) / 4 * 4;
    for (std::size_t e = c0; e < e4; e += 4) {
      const std::size_t k = e - out.base;
      V rec[4];
      lanes::transpose(fl::load(out.f0 + k), fl::load(out.f1 + k), fl::load(out.f2 + k), fl::load(out.t0 + k), rec);
      const V t1 = fl::load(out.t1 + k), t2 = fl::load(out.t2 + k);
      const V t12lo = lanes::shuffle(t1, t2, lanes::Mask4{0, 4, 1, 5});
      const V t12hi = lanes::shuffle(t1, t2, lanes::Mask4{2, 6, 3, 7});
      const V2 tt[4] = {V2{t12lo[0], t12lo[1]}, V2{t12lo[2], t12lo[3]}, V2{t12hi[0], t12hi[1]}, V2{t12hi[2], t12hi[3]}};
      const V ov = fl::load(out.ov + k);
#pragma GCC unroll 4
      for (int l = 0; l < 4; ++l) {
        const std::size_t ee = e + l;
        while (ee >= row_end) {
          double* ar = acc + i * S;
          fl::store(ar, F);
          lanes::store_as(ar + 4, T);
          ++i;
          row_end = start[i + 1];
          ar = acc + i * S;
          F = fl::load(ar);
          T = lanes::load_as<V2>(ar + 4);
          radi = rad[i];
          mi = V{1.0, 1.0, 1.0, -radi};
          mi2 = V2{-radi, -radi};
        }
        prefetch_partner_record(ee, near_end);
        const Index j = nj[ee];
        const double radj = rad[j];
        double* aj = acc + j * S;
        fl::store(aj, fl::load(aj) - rec[l] * V{1.0, 1.0, 1.0, radj});
        lanes::store_as(aj + 4, lanes::load_as<V2>(aj + 4) - V2{radj, radj} * tt[l]);
        F = F + rec[l] * mi;
        T = T + tt[l] * mi2;
        if (ov[l] > worst * bound_d) note_fraction(ov[l], ee, radi, radj, worst, worst_e);
      }
    }
    fi[0] = F[0]; fi[1] = F[1]; fi[2] = F[2]; ti[0] = F[3]; ti[1] = T[0]; ti[2] = T[1];
    return e4;
  }

  static constexpr std::size_t kAccAhead = 32;
  // The one-thread additions' partner record of entry e + kAccAhead (acc_), fetched for
  // writing: it was last written about a layer of cells ago and is mostly out of L2 by now.
  void prefetch_partner_record(std::size_t e, std::size_t near_end) const {
    constexpr int S = Dim + R;
    if (e + kAccAhead < near_end) {
      const double* ahead = acc_.data() + nbr_j_[e + kAccAhead] * S;
      __builtin_prefetch(ahead, 1);
      __builtin_prefetch(ahead + S - 1, 1);
    }
  }
  template <bool Ledger>
  void compute_forces_impl(bool update, bool defer_gravity) {
    if constexpr (Law::full_step_dashpot) predict_dashpot_velocities(update);
    double worst = 0;
    std::size_t worst_e = 0;
    worst_step_fraction_ = 0;
    bad_frac_ = 0;
    const bool cache_valid = spring_cache_valid_;
    const std::size_t m = nbr_j_.size();
    if constexpr (Ledger) il_part_.assign(m > 0 ? il_block(m - 1) + 1 : 0, 0.0);
    // One thread and no ledger (LAMMPS's kind of run): the forces are added to both grains
    // entry by entry, in the order the gather below sums them (the transposed entries,
    // then the row's), so the result is bitwise the same for any thread count
    // (tests/physics/threads_test.cpp).
    const bool direct = !Ledger && (n_ <= kParallelMin || omp_get_max_threads() == 1);
    // the largest overlap fraction ov / (2 min(r_i, r_j)) is worked out only for entries
    // that could beat the running largest: ov / (2 r_min) bounds it (margin for rounding)
    const double bound_d = 2.0 * min_radius_ * (1.0 - 1e-12);
    if (direct) {
      // The entries go in chunks: the lane loop evaluates a chunk into buffers small enough
      // to stay in cache (kPairChunk) and the loop below adds them into the grains straight away, so the
      // per-entry results never go out to memory (in 3D the lists are 270000 entries of 56
      // bytes of results each step); the last step of an advance() writes them into the
      // lists' arrays, which snapshot() reads.
      // The sums go into one record per grain (force, torque: one cache line per partner
      // instead of one per component array), copied into g_.f and g_.t afterwards. Row i's own
      // sums stay in registers: every entry naming i as partner lies in an earlier row, so
      // its record is complete up to them here and the additions keep their order.
      constexpr int S = Dim + R;
      // acc_ is all zeros between steps (the copy below clears what it reads): a fresh fill
      // of the whole array every step was 4% of a 3D step
      if (acc_.size() != n_ * S) acc_.assign(n_ * S, 0.0);
      double* acc = acc_.data();
      constexpr int D1 = Dim > 1 ? 1 : 0, D2 = Dim > 2 ? 2 : 0, R1 = R > 1 ? 1 : 0, R2 = R > 2 ? 2 : 0;
      chunk_results_.resize((Dim + R + 1) * kPairChunk);
      double* cb = chunk_results_.data();
      const PairResultArrays chunk_out{cb, cb + D1 * kPairChunk, cb + D2 * kPairChunk, cb + Dim * kPairChunk,
                                       cb + (Dim + R1) * kPairChunk, cb + (Dim + R2) * kPairChunk,
                                       cb + (Dim + R) * kPairChunk, 0};
      const bool keep = keep_contacts_;
      std::size_t i = 0;
      double fi[Dim] = {}, ti[R] = {}, radi = 0;
      auto enter_row = [&](std::size_t r) {
        const double* ar = acc + r * S;
        for (int d = 0; d < Dim; ++d) fi[d] = ar[d];
        for (int d = 0; d < R; ++d) ti[d] = ar[Dim + d];
        radi = g_.radius[r];
      };
      auto leave_row = [&](std::size_t r) {
        double* ar = acc + r * S;
        for (int d = 0; d < Dim; ++d) ar[d] = fi[d];
        for (int d = 0; d < R; ++d) ar[Dim + d] = ti[d];
      };
      const std::size_t near_end = nbr_start_[n_];
      if (near_end > 0) enter_row(0);
      for (std::size_t c0 = 0; c0 < near_end; c0 += kPairChunk) {
        const std::size_t c1 = std::min(near_end, c0 + kPairChunk);
        PairResultArrays out = chunk_out;
        out.base = c0;
        if (keep) out = list_results();
        lane_loop(c0, c1, update, keep, out);
        std::size_t e = c0;
        if constexpr (Dim == 3) e = add_near_records(c0, c1, near_end, out, bound_d, i, fi, ti, radi, worst, worst_e);
        for (; e < c1; ++e) {
          while (e >= nbr_start_[i + 1]) { leave_row(i); enter_row(++i); }
          const std::size_t k = e - out.base;
          const double f[3] = {out.f0[k], out.f1[k], out.f2[k]}, t[3] = {out.t0[k], out.t1[k], out.t2[k]};
          prefetch_partner_record(e, near_end);
          const Index j = nbr_j_[e];
          const double radj = g_.radius[j];
          double* aj = acc + j * S;
          for (int d = 0; d < Dim; ++d) { aj[d] -= f[d]; fi[d] += f[d]; }
          for (int d = 0; d < R; ++d) { aj[Dim + d] -= radj * t[d]; ti[d] -= radi * t[d]; }
          if (out.ov[k] > worst * bound_d) note_fraction(out.ov[k], e, radi, radj, worst, worst_e);
        }
      }
      if (near_end > 0) leave_row(i);
      far_blocks(update, keep, chunk_out, bound_d, worst, worst_e);
      for (std::size_t g = 0; g < n_; ++g) {
        for (int d = 0; d < Dim; ++d) g_.f[d][g] = acc[g * S + d];
        for (int d = 0; d < R; ++d) g_.t[d][g] = acc[g * S + Dim + d];
        for (int d = 0; d < S; ++d) acc[g * S + d] = 0.0;
      }
    } else {
    const std::size_t threads = static_cast<std::size_t>(omp_get_max_threads());
    far_flags_.resize(threads * kPairChunk);
    build_transposed();
    const std::size_t near_end = nbr_start_[n_];
    set_near_bounds(threads, near_end);
#pragma omp parallel if (n_ > kParallelMin)
    {
      double my_worst = 0;
      std::size_t my_e = 0;
      {
        // Each thread one run of each segment's entries, on 8-entry boundaries from the
        // segment's start (whole vectors, whole far blocks); the rows of a thread's gather
        // below are about those of its entries, so their data stays in its cache (handing
        // out chunks dynamically measured 30% slower in 2D). The far segment in equal shares;
        // the near one as set_near_bounds balanced it on the last step's times.
        const std::size_t nt = static_cast<std::size_t>(omp_get_num_threads());
        const std::size_t t = static_cast<std::size_t>(omp_get_thread_num());
        const double t_start = omp_get_wtime();
        std::size_t e0, e1;
        // (a team of another size than the balance's, e.g. one thread below kParallelMin:
        // equal shares)
        if (nt == threads) { e0 = near_bound_[t]; e1 = near_bound_[t + 1]; }
        else equal_share(0, near_end, t, nt, e0, e1);
        pair_range<Ledger>(e0, e1, update, cache_valid);
        const double t_near = omp_get_wtime();
        equal_share(near_end, m, t, nt, e0, e1);
        if constexpr (Ledger) pair_range<true>(e0, e1, update, cache_valid);
        else scan_far_blocks(e0, e1, update, keep_contacts_, nullptr, far_flags_.data() + t * kPairChunk,
                             [](std::size_t, std::size_t, const PairResultArrays&) {});
        if (nt == threads) {
          pair_seconds_[2 * t] = t_near - t_start;
          pair_seconds_[2 * t + 1] = omp_get_wtime() - t_near;
        }
      }
#pragma omp barrier
      // gather in a fixed order (the order the direct loop above adds them in): the near
      // entries naming i as partner (in entry order), i's own near row, then the same for
      // the far segment (without the ledger: far_additions, for the same grains)
      const std::size_t nt = static_cast<std::size_t>(omp_get_num_threads());
      const std::size_t t = static_cast<std::size_t>(omp_get_thread_num());
      const std::size_t g0 = n_ * t / nt, g1 = n_ * (t + 1) / nt;
      for (std::size_t i = g0; i < g1; ++i) {
        double fi[Dim] = {};
        double ti[R] = {};
        double di = 0;
        const double radi = g_.radius[i];
        auto partner_of = [&](const std::vector<std::size_t>& start, const std::vector<std::uint32_t>& entry) {
          for (std::size_t k = start[i]; k < start[i + 1]; ++k) {
            const std::size_t e = entry[k];
            for (int d = 0; d < Dim; ++d) fi[d] -= pair_f_[d][e];
            for (int d = 0; d < R; ++d) ti[d] -= radi * pair_t_[d][e];
            if constexpr (Ledger) di += 0.5 * (pair_diss_[e] + pair_damp_[e]);
          }
        };
        auto own = [&](std::size_t e0, std::size_t e1) {
          for (std::size_t e = e0; e < e1; ++e) {
            for (int d = 0; d < Dim; ++d) fi[d] += pair_f_[d][e];
            for (int d = 0; d < R; ++d) ti[d] -= radi * pair_t_[d][e];
            if constexpr (Ledger) di += 0.5 * (pair_diss_[e] + pair_damp_[e]);
            if (pair_ov_[e] > my_worst * bound_d) note_fraction(pair_ov_[e], e, radi, g_.radius[nbr_j_[e]], my_worst, my_e);
          }
        };
        partner_of(rev_start_, rev_entry_);
        own(nbr_start_[i], nbr_start_[i + 1]);
        if constexpr (Ledger) {
          partner_of(far_rev_start_, far_rev_entry_);
          own(far_start_[i], far_start_[i + 1]);
        }
        for (int d = 0; d < Dim; ++d) g_.f[d][i] = fi[d];
        for (int d = 0; d < R; ++d) g_.t[d][i] = ti[d];
        if constexpr (Ledger) if (update) g_.dissipated[i] += di;
      }
      if constexpr (!Ledger) far_additions(g0, g1, bound_d, my_worst, my_e);
#pragma omp critical
      {
        if (my_worst > worst || (my_worst == worst && my_e < worst_e)) { worst = my_worst; worst_e = my_e; }
      }
    }
    }
    if (worst > 0) {
      const std::size_t i = row_of(worst_e);
      note_overlap(worst, g_.id[i], g_.id[nbr_j_[worst_e]]);
    }
    if constexpr (Ledger) {
      if (update) {
        double il = 0;
        for (double part : il_part_) il += part;
        ledger_acc_.integration_loss += il;
      }
    }
    spring_cache_valid_ = Ledger;

    intruder_forces<Ledger>(update);
    wall_forces<Ledger>(update);
    // gravity (LAMMPS fix gravity: f += m * (-g) along the vertical)
    const double gacc = -cfg_.gravity;
    if (gacc != 0.0) {
      if (!defer_gravity) {
#pragma omp parallel for schedule(static) if (n_ > kParallelMin)
        for (std::size_t i = 0; i < n_; ++i) g_.f[V][i] += g_.mass[i] * gacc;
      }
      if (body_.present) body_.f[V] += body_.mass * gacc;
    }
    if (bad_frac_ > cfg_.max_overlap_fraction) fail_overlap();
    if (local_damping_ > 0) apply_local_damping();
  }

  // Cundall's factor 1 - a sign(f v) as a select, not a branch: the sign of f v is a coin
  // toss in a settling bed, and branches on it cost 11% of a 3D settling step in
  // mispredictions. f * 1.0 is f (also -0), so a grain with f v = 0 keeps its bits.
  void apply_local_damping() {
    const double a = local_damping_, down = 1.0 - a, up = 1.0 + a;
    const auto damp = [down, up](double* f, const double* v, std::size_t n) {
#pragma omp simd
      for (std::size_t i = 0; i < n; ++i) {
        const double fv = f[i] * v[i];
        f[i] *= fv > 0 ? down : (fv < 0 ? up : 1.0);
      }
    };
    const bool parallel = n_ > kParallelMin;
#pragma omp parallel for schedule(static) if (parallel)
    for (std::size_t c = 0; c < n_; c += kDampingChunk) {
      const std::size_t m = std::min(kDampingChunk, n_ - c);
      for (int d = 0; d < Dim; ++d) damp(g_.f[d].data() + c, g_.v[d].data() + c, m);
      for (int d = 0; d < R; ++d) damp(g_.t[d].data() + c, g_.w[d].data() + c, m);
    }
  }
  static constexpr std::size_t kDampingChunk = 4096;


  double shear_energy(const double* sh, double scale) const {
    if constexpr (!Friction) return 0;
    double s2 = 0;
    for (int d = 0; d < Dim; ++d) s2 += sh[d] * sh[d];
    return 0.5 * law_.k_t * scale * s2;
  }

  // The shear-spring energy the history update of this step removed (granular_contact.hpp
  // slide_loss), J: the per-grain dissipation map's share of sliding. The ledger's channels
  // are charged in account_damping.
  static double slide_loss(const ContactOutput<Dim>& co, bool update) {
    if constexpr (Friction) return update ? co.slide_loss : 0.0;
    (void)co; (void)update;
    return 0.0;
  }

  // Verlet's error on a normal spring over one step, J (the ledger's integration_loss).
  // Velocity Verlet's kinetic term changes by the trapezoid work 1/2 (F_n + F_{n+1}).dr of
  // each step, the spring's energy by U(delta_{n+1}) - U(delta_n); this returns
  // -(W + dU), the energy the step removed. It is largest at the steps where a contact
  // closes or opens (the force is zero at one end: O(k delta^2) each), and elsewhere of
  // third order (the normal turns; Hertz's spring is not linear). del and vr at step n+1
  // (vr the half-step velocity, so del_n = del - vr dt exactly; a wall's del has one
  // nonzero axis, radj = 0).
  template <bool IsWall>
  double spring_loss(const double* del, const double* vr, double radi, double radj, bool touching_now) const {
    const double dt = cfg_.dt;
    const double radsum = IsWall ? radi : radi + radj;
    const double reff = IsWall ? radi : radi * radj / radsum;
    double prev[Dim], r0sq = 0, r1sq = 0;
    for (int d = 0; d < Dim; ++d) {
      prev[d] = (IsWall && del[d] == 0.0) ? 0.0 : del[d] - vr[d] * dt;
      r0sq += prev[d] * prev[d];
      r1sq += del[d] * del[d];
    }
    const bool touching_before = IsWall ? r0sq <= radsum * radsum : r0sq < radsum * radsum;
    if (!touching_before && !touching_now) return 0.0;
    // spring force along the normal times the normal velocity, and energy, at one end
    auto end = [&](const double* at, double rsq, double& power, double& energy) {
      const double r = std::sqrt(rsq);
      const double ov = radsum - r;
      power = energy = 0;
      if (!(ov > 0) || r == 0.0) return;
      const double scale = IsWall ? Law::wall_scale(ov, radi) : Law::pair_scale(ov, radi, radj, radsum);
      double vn = 0;
      for (int d = 0; d < Dim; ++d) vn += at[d] * vr[d];
      power = law_.k_n * scale * ov * vn / r;
      energy = law_.normal_energy(ov, reff);
    };
    double p0 = 0, u0 = 0, p1 = 0, u1 = 0;
    if (touching_before) end(prev, r0sq, p0, u0);
    if (touching_now) end(del, r1sq, p1, u1);
    return -(0.5 * (p0 + p1) * dt + (u1 - u0));
  }

  // The spring's normal force (N) at an overlap with the law's factor (1 for Hooke).
  double spring_force(double overlap, double scale) const { return law_.k_n * scale * overlap; }
  // The cache entry of cached_spring_loss: the spring force fs (N) along del (1/|del| =
  // rinv) and its energy u (J).
  static void store_spring(double* cache, const double* del, double rinv, double fs, double u) {
    for (int d = 0; d < Dim; ++d) cache[d] = fs * rinv * del[d];
    cache[Dim] = u;
  }

  // After a restore the positions are those of the saved step's force evaluation: the
  // spring cache is that evaluation's, computed with the kernel's arithmetic (r, 1/r, the
  // overlap and the factor as evaluate_contact has them), so a restarted run continues
  // the ledger bitwise. Also marks the touching entries (frictionless runs have no history).
  void refresh_spring_cache() {
    if (!ledger_on()) return;
    for (std::size_t i = 0; i < n_; ++i) {
      const double radi = g_.radius[i];
      for (std::size_t e : row_entries(i)) {
        double del[Dim];
        pair_del(i, e, del);
        const double rsq = squared_length<Dim>(del), radj = g_.radius[nbr_j_[e]], radsum = radi + radj;
        if (rsq >= radsum * radsum) { touching_[e] = 0; continue; }
        touching_[e] = 1;
        const double r = std::sqrt(rsq);
        const double rinv = 1.0 / r;
        const double overlap = radsum - r;
        const double scale = Law::pair_scale(radsum - r, radi, radj, radsum);
        store_spring(&pair_spring_[e * (Dim + 1)], del, rinv, spring_force(overlap, scale),
                     law_.normal_energy(overlap, radi * radj / radsum));
      }
    }
    spring_cache_valid_ = true;
  }

  // spring_loss from the spring's force (N, vector on i) and energy (J) kept at the last
  // evaluation (cache: Dim + 1 values) and its power p1 (W) and energy u1 now (0, 0 when
  // it has opened); vr the step's half-step velocity. The same trapezoid balance without
  // rebuilding the step's start from del - vr dt (a square root per contact); spring_loss
  // stands in only while the cache holds no evaluation of these lists.
  double cached_spring_loss(const double* cache, const double* vr, double p1, double u1) const {
    double p0 = 0;
    for (int d = 0; d < Dim; ++d) p0 += cache[d] * vr[d];
    return -(0.5 * (p0 + p1) * cfg_.dt + (u1 - cache[Dim]));
  }

  // Shear-spring energy lost when a contact opens (LAMMPS zeroes the shear at once), J: the
  // slide_loss formula of granular_contact.hpp with s_post = 0, 1/2 k_t (s + v_t dt).s, with
  // v_t the slip velocity of this (half-)step. Hooke only: for Hertz the factor
  // sqrt(delta R) of the last contact step is not kept, so nothing is charged (0).
  double broken_shear_energy(const double* sh, const double* del, double radi, double radj, const double* vr,
                             const double* wi, const double* wj) const {
    if constexpr (!Friction || Law::is_hertz) {
      (void)sh; (void)del; (void)radi; (void)radj; (void)vr; (void)wi; (void)wj;
      return 0.0;
    } else {
      double rsq = 0, vnnr = 0;
      for (int d = 0; d < Dim; ++d) { rsq += del[d] * del[d]; vnnr += vr[d] * del[d]; }
      double vt[Dim];
      for (int d = 0; d < Dim; ++d) vt[d] = vr[d] - del[d] * vnnr / rsq;
      double p[3], fd[3 * Dim] = {};
      // slip velocity: dashpot_power's tangential velocity of vt (its normal part is 0)
      double acc = 0;
      for (int k = 0; k < Dim; ++k) {
        for (int d = 0; d < 3 * Dim; ++d) fd[d] = 0;
        fd[Dim + k] = 1.0;
        dashpot_power(del, radi, radj, vt, wi, wj, fd, p);
        acc += (sh[k] + p[1] * cfg_.dt) * sh[k];
      }
      return 0.5 * law_.k_t * acc;
    }
  }

  // Keeps a contact's dashpot forces (normal, then tangential) for account_damping.
  static void store_dashpots(const ContactOutput<Dim>& co, double* dst) {
    for (int d = 0; d < Dim; ++d) { dst[d] = co.fdn[d]; dst[Dim + d] = co.fdt[d]; dst[2 * Dim + d] = co.fst[d]; }
  }

  // Power of a contact's stored dashpot forces fd (on i) at the current velocities: [0]
  // normal, [1] tangential (W). del = r_i - r_j (or the wall point), radj = 0 for a wall.
  static void dashpot_power(const double* del, double radi, double radj, const double* vr, const double* wi,
                            const double* wj, const double* fd, double* p) {
    double rsq = 0;
    for (int d = 0; d < Dim; ++d) rsq += del[d] * del[d];
    const double rinv = 1.0 / std::sqrt(rsq);
    double vtr[Dim];
    if constexpr (Dim == 2) {
      const double wr3 = (radi * wi[0] + radj * wj[0]) * rinv;
      vtr[0] = vr[0] + del[1] * wr3;
      vtr[1] = vr[1] - del[0] * wr3;
    } else {
      double wr[3];
      for (int d = 0; d < 3; ++d) wr[d] = (radi * wi[d] + radj * wj[d]) * rinv;
      vtr[0] = vr[0] - (del[2] * wr[1] - del[1] * wr[2]);
      vtr[1] = vr[1] - (del[0] * wr[2] - del[2] * wr[0]);
      vtr[2] = vr[2] - (del[1] * wr[0] - del[0] * wr[1]);
    }
    p[0] = p[1] = p[2] = 0;
    for (int d = 0; d < Dim; ++d) { p[0] += fd[d] * vr[d]; p[1] += fd[Dim + d] * vtr[d]; p[2] += fd[2 * Dim + d] * vtr[d]; }
  }

  // The dashpots' work, charged at the end of the step. Velocity Verlet changes the kinetic
  // energy by exactly the trapezoid of F.v at whole steps, minus a bounded term
  // dt^2/(8m)(|F_N|^2 - |F_0|^2); the work of the force F_n is dt F_n . v_n with v_n the
  // end-of-step velocity (half of it over this step's second half kick, half over the
  // next step's first), not dt F_n . g_.v{n-1/2} with the half-step velocity the force was
  // computed from: that leaves a first-order (in dt) gap at every contact. (The dashpot
  // part of the force is the unscaled one even when the contact slides: see
  // ContactOutput. In a sliding step the whole tangential force is Coulomb friction, so
  // the dashpot's share goes to the sliding channel with the rewind loss: the split of
  // LAMMPS's rewind into an unscaled dashpot and a spring that gives energy back is not
  // physical, their sum is.) energy() takes back the half not yet done
  // (pending_dashpot_work).
  void account_damping() {
    const double dt = cfg_.dt;
    // the grain-grain charges in a fixed order, so that the ledger's totals are bitwise the
    // same on any number of threads: normal, tangential (sticking), sliding, spring
    const auto sums = fixed_order_sum<4>(n_, n_ > kParallelMin, sum_scratch_, [&](std::size_t i, double* s) {
      for (std::size_t e : row_entries(i)) {
        if (!touching_[e]) { pair_damp_[e] = 0; continue; }
        double p[3];
        pair_dashpot_power(i, e, false, p);
        s[0] -= dt * p[0];
        s[sliding_[e] ? 2 : 1] -= dt * p[1];
        s[3] -= dt * p[2];
        pair_damp_[e] = -dt * (p[0] + p[1]);
      }
    });
    double dn = sums[0], dtd = sums[1], ds = sums[2], sa = sums[3];
    // pair_damp_ reaches the grains' g_.dissipated in the next force evaluation's gather
    // (pending_pair_damping), which walks the same entries anyway
    // the serial rest: charges one contact's powers p, returns the energy (J)
    auto charge = [&](const double* p, bool slid) {
      dn -= dt * p[0];
      (slid ? ds : dtd) -= dt * p[1];
      sa -= dt * p[2];
      return -dt * (p[0] + p[1]);
    };
    double p[3];
    for (std::size_t e = 0; e < wall_contacts_.grain.size(); ++e) {
      if (!wall_contacts_.touching[e]) continue;
      wall_dashpot_power(e, false, p);
      g_.dissipated[wall_contacts_.grain[e]] += charge(p, wall_contacts_.sliding[e]);
    }
    if (body_.present) {
      for (std::size_t e = 0; e < body_contacts_.grain.size(); ++e) {
        if (!body_contacts_.touching[e]) continue;
        body_dashpot_power(e, false, p);
        const double w = charge(p, body_contacts_.sliding[e]);
        g_.dissipated[body_contacts_.grain[e]] += 0.5 * w;
        body_.dissipated += 0.5 * w;
      }
      if (body_wall_touching_) {
        body_wall_dashpot_power(false, p);
        body_.dissipated += charge(p, body_wall_sliding_);
      }
    }
    ledger_acc_.dissipated_normal_damping += dn;
    ledger_acc_.dissipated_tangential_damping += dtd;
    ledger_acc_.dissipated_sliding += ds;
    spring_absorbed_ += sa;
    dashpots_charged_ = true;
  }

  // The grain-grain dashpot work of the last charge not yet in g_.dissipated (J, grain i's
  // half of each of its contacts'): the next force evaluation's gather adds it; a list
  // rebuild, a set-up evaluation and snapshot() take it from here.
  double pending_pair_damping(std::size_t i) const {
    double di = 0;
    for (std::size_t e : row_entries(i)) di += 0.5 * pair_damp_[e];
    for (std::size_t k = rev_start_[i]; k < rev_start_[i + 1]; ++k) di += 0.5 * pair_damp_[rev_entry_[k]];
    for (std::size_t k = far_rev_start_[i]; k < far_rev_start_[i + 1]; ++k) di += 0.5 * pair_damp_[far_rev_entry_[k]];
    return di;
  }
  bool pair_damping_pending() const { return ledger_on() && lists_built() && !pair_damp_.empty(); }
  void flush_pair_damping() {
    if (!pair_damping_pending()) return;
#pragma omp parallel for schedule(static) if (n_ > kParallelMin)
    for (std::size_t i = 0; i < n_; ++i) g_.dissipated[i] += pending_pair_damping(i);
    std::fill(pair_damp_.begin(), pair_damp_.end(), 0.0);
  }

  // The half of the last charge that the next half kick has not yet done: 1/2 dt F_n .
  // g_.v{n+1/2}, with g_.v{n+1/2} = v_n + dt F_n/(2m) (and the spins likewise), J; [0] normal,
  // [1] tangential damping, [2] sliding (the tangential dashpot of a sliding contact). 0 when
  // no step has charged the current dashpot forces.
  void pending_dashpot_work(double* out) const {
    out[0] = out[1] = out[2] = out[3] = 0;
    if (!cfg_.ledger || !dashpots_charged_) return;
    const double h = 0.5 * cfg_.dt;
    auto add = [&](const double* p, bool slid) {
      out[0] -= h * p[0];
      out[slid ? 2 : 1] -= h * p[1];
      out[3] -= h * p[2];
    };
    double p[3];
    for (std::size_t i = 0; i < n_; ++i)
      for (std::size_t e : row_entries(i))
        if (touching_[e]) { pair_dashpot_power(i, e, true, p); add(p, sliding_[e]); }
    for (std::size_t e = 0; e < wall_contacts_.grain.size(); ++e)
      if (wall_contacts_.touching[e]) { wall_dashpot_power(e, true, p); add(p, wall_contacts_.sliding[e]); }
    if (body_.present) {
      for (std::size_t e = 0; e < body_contacts_.grain.size(); ++e)
        if (body_contacts_.touching[e]) { body_dashpot_power(e, true, p); add(p, body_contacts_.sliding[e]); }
      if (body_wall_touching_) { body_wall_dashpot_power(true, p); add(p, body_wall_sliding_); }
    }
  }

  // Velocities now or, `ahead`, after the next half kick (the same arithmetic as one_step).
  double grain_v(int d, std::size_t i, bool ahead) const {
    return ahead ? g_.v[d][i] + 0.5 * cfg_.dt / g_.mass[i] * g_.f[d][i] : g_.v[d][i];
  }
  double grain_w(int d, std::size_t i, bool ahead) const {
    return ahead ? g_.w[d][i] + 0.5 * cfg_.dt / cfg_.inertia_factor / (g_.radius[i] * g_.radius[i] * g_.mass[i]) * g_.t[d][i]
                 : g_.w[d][i];
  }
  double body_v(int d, bool ahead) const { return ahead ? body_.v[d] + 0.5 * cfg_.dt / body_.mass * body_.f[d] : body_.v[d]; }
  double body_w(int d, bool ahead) const {
    return ahead ? body_.w[d] + 0.5 * cfg_.dt / cfg_.inertia_factor / (body_.radius * body_.radius * body_.mass) * body_.t[d]
                 : body_.w[d];
  }

  // Power of one contact's stored dashpot forces (dashpot_power) at those velocities.
  void pair_dashpot_power(std::size_t i, std::size_t e, bool ahead, double* p) const {
    const Index j = nbr_j_[e];
    double del[Dim], vr[Dim], wi[R], wj[R];
    pair_del(i, e, del);
    for (int d = 0; d < Dim; ++d) vr[d] = grain_v(d, i, ahead) - grain_v(d, j, ahead);
    for (int d = 0; d < R; ++d) { wi[d] = grain_w(d, i, ahead); wj[d] = grain_w(d, j, ahead); }
    dashpot_power(del, g_.radius[i], g_.radius[j], vr, wi, wj, &pair_fd_[e * kPairFd], p);
  }
  void wall_dashpot_power(std::size_t e, bool ahead, double* p) const {
    const std::uint32_t i = wall_contacts_.grain[e];
    const int w = wall_contacts_.wall[e];
    double del[Dim] = {}, vr[Dim], wi[R];
    const double zero[R] = {};
    if (w == 0) del[V] = g_.x[V][i] - lo_[V];
    else {
      const int ax = (w - 1) / 2;
      del[ax] = (w % 2 == 1) ? g_.x[ax][i] - lo_[ax] : -(hi_[ax] - g_.x[ax][i]);
    }
    for (int d = 0; d < Dim; ++d) vr[d] = grain_v(d, i, ahead);
    for (int d = 0; d < R; ++d) wi[d] = grain_w(d, i, ahead);
    dashpot_power(del, g_.radius[i], 0.0, vr, wi, zero, &wall_contacts_.fd[e * 3 * Dim], p);
  }
  void body_dashpot_power(std::size_t e, bool ahead, double* p) const {
    const std::uint32_t i = body_contacts_.grain[e];
    double del[Dim], vr[Dim], wi[R], wb[R];
    for (int d = 0; d < Dim; ++d) {
      del[d] = periodic_[d] ? g_.x[d][i] - (body_.x[d] + static_cast<double>(body_contacts_.shift[e * Dim + d]) * len_[d])
                            : g_.x[d][i] - body_.x[d];
      vr[d] = grain_v(d, i, ahead) - body_v(d, ahead);
    }
    for (int d = 0; d < R; ++d) { wi[d] = grain_w(d, i, ahead); wb[d] = body_w(d, ahead); }
    dashpot_power(del, g_.radius[i], body_.radius, vr, wi, wb, &body_contacts_.fd[e * 3 * Dim], p);
  }
  void body_wall_dashpot_power(bool ahead, double* p) const {
    double del[Dim] = {}, vr[Dim], wb[R];
    const double zero[R] = {};
    del[V] = body_.x[V] - lo_[V];
    for (int d = 0; d < Dim; ++d) vr[d] = body_v(d, ahead);
    for (int d = 0; d < R; ++d) wb[d] = body_w(d, ahead);
    dashpot_power(del, body_.radius, 0.0, vr, wb, zero, body_wall_fd_, p);
  }

  void note_overlap(double frac, std::int64_t a, std::int64_t b) {
    worst_step_fraction_ = std::max(worst_step_fraction_, frac);
    if (frac > worst_.fraction) { worst_.fraction = frac; worst_.step = step_; worst_.id_i = a; worst_.id_j = b; }
    if (frac > cfg_.max_overlap_fraction) { bad_a_ = a; bad_b_ = b; bad_frac_ = frac; }
  }
  [[noreturn]] void fail_overlap() {
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "step %lld: overlap of grains %lld and %lld reached %.3g of the smaller diameter (limit %.3g, [guards] "
                  "max_overlap); the contacts are too soft for this impact or dt is too large: raise k_n, lower V0 or dt",
                  static_cast<long long>(step_), static_cast<long long>(bad_a_), static_cast<long long>(bad_b_), bad_frac_,
                  cfg_.max_overlap_fraction);
    throw RunError(buf);
  }

  template <bool Ledger>
  void intruder_forces(bool update) {
    for (int d = 0; d < Dim; ++d) { body_.f[d] = 0; body_.fc[d] = 0; }
    for (int d = 0; d < R; ++d) body_.t[d] = 0;
    if (!body_.present) return;
    const double dt = cfg_.dt;
    // over several ranks each contact's share of the intruder's forces goes through the
    // halo, which puts every rank's in global order (the order of one rank's list)
    const std::uint8_t* owned = halo_ != nullptr ? halo_->owned().data() : nullptr;
    body_shares_.clear();
    for (std::size_t e = 0; e < body_contacts_.grain.size(); ++e) {
      const std::uint32_t i = body_contacts_.grain[e];
      ContactInput<Dim> in;
      for (int d = 0; d < Dim; ++d)
        in.del[d] = periodic_[d] ? g_.x[d][i] - (body_.x[d] + static_cast<double>(body_contacts_.shift[e * Dim + d]) * len_[d])
                                 : g_.x[d][i] - body_.x[d];
      in.rsq = squared_length<Dim>(in.del);
      const double radsum = g_.radius[i] + body_.radius;
      if (in.rsq >= radsum * radsum) {
        if constexpr (Ledger) {
          if (update) {
            double vr[Dim];
            for (int d = 0; d < Dim; ++d) vr[d] = g_.v[d][i] - body_.v[d];
            ledger_acc_.integration_loss += spring_loss<false>(in.del, vr, g_.radius[i], body_.radius, false);
            if (body_contacts_.touching[e]) {
              double wi[R];
              for (int d = 0; d < R; ++d) wi[d] = g_.w[d][i];
              const double eb = broken_shear_energy(body_contacts_.shear.data() + e * H, in.del, g_.radius[i], body_.radius, vr, wi, body_.w);
              g_.dissipated[i] += 0.5 * eb;
              body_.dissipated += 0.5 * eb;
            }
          }
        }
        body_contacts_.touching[e] = 0;
        if constexpr (Friction) for (int d = 0; d < Dim; ++d) body_contacts_.shear[e * H + d] = 0.0;
        continue;
      }
      body_contacts_.touching[e] = 1;
      in.radi = g_.radius[i];
      in.radj = body_.radius;
      for (int d = 0; d < Dim; ++d) in.vr[d] = g_.v[d][i] - body_.v[d];
      for (int d = 0; d < R; ++d) { in.wi[d] = g_.w[d][i]; in.wj[d] = body_.w[d]; }
      if constexpr (Law::full_step_dashpot) set_grain_dashpot_velocities(in, i, body_.vd, body_.wd);
      in.meff = g_.mass[i] * body_.mass / (g_.mass[i] + body_.mass);
      double* sh = Friction ? &body_contacts_.shear[e * H] : nullptr;
      ContactOutput<Dim> co;
      evaluate_contact<Dim, Law, Friction, false, Ledger>(law_, in, sh, dt, update, co);
      body_contacts_.sliding[e] = co.sliding;
      auto& o = body_contacts_.out[e];
      for (int d = 0; d < Dim; ++d) { o.f[d] = co.f[d]; g_.f[d][i] += co.f[d]; }
      for (int d = 0; d < R; ++d) { o.tor[d] = co.tor[d]; g_.t[d][i] -= in.radi * co.tor[d]; }
      if (owned == nullptr) {
        for (int d = 0; d < Dim; ++d) { body_.f[d] -= co.f[d]; body_.fc[d] -= co.f[d]; }
        for (int d = 0; d < R; ++d) body_.t[d] -= body_.radius * co.tor[d];
      } else if (owned[i]) {
        body_shares_.push_back(share_of(i, co));
      }
      const double frac = co.overlap / (2.0 * g_.radius[i]);
      if (frac > worst_step_fraction_ || frac > worst_.fraction) note_overlap(frac, g_.id[i], body_.id);
      if constexpr (Ledger) {
        if (update) {
          const double sl = slide_loss(co, update);
          g_.dissipated[i] += 0.5 * sl;
          body_.dissipated += 0.5 * sl;
          ledger_acc_.integration_loss += spring_loss<false>(in.del, in.vr, in.radi, in.radj, true);
        }
        store_dashpots(co, &body_contacts_.fd[e * 3 * Dim]);
      }
    }
    if (owned != nullptr) {
      halo_->gather_shares(body_shares_);
      for (const BodyShare& sh : body_shares_) {
        for (int d = 0; d < Dim; ++d) { body_.f[d] -= sh.f[d]; body_.fc[d] -= sh.f[d]; }
        for (int d = 0; d < R; ++d) body_.t[d] -= body_.radius * sh.tor[d];
      }
    }
    // the intruder against the bottom wall
    body_wall_contact<Ledger>(update);
    if (update) {
      if (body_.fc[V] > body_.peak_force) { body_.peak_force = body_.fc[V]; body_.peak_time = time_; }
      body_.lowest = std::min(body_.lowest, body_.x[V]);
    }
  }

  // grain i's contact result as its share of a sum over ranks, with its place in the global order
  BodyShare share_of(std::size_t i, const ContactOutput<Dim>& co) const {
    BodyShare sh;
    sh.sort_cell = g_.sort_cell[i];
    sh.id = g_.id[i];
    for (int d = 0; d < Dim; ++d) sh.f[d] = co.f[d];
    for (int d = 0; d < R; ++d) sh.tor[d] = co.tor[d];
    return sh;
  }

  template <bool Ledger>
  void body_wall_contact(bool update) {
    const double dz = body_.x[V] - lo_[V];
    if (dz * dz > body_.radius * body_.radius) {
      if constexpr (Ledger) {
        if (update) {
          double del[Dim] = {};
          del[V] = dz;
          ledger_acc_.integration_loss += spring_loss<true>(del, body_.v, body_.radius, 0.0, false);
          if (body_wall_touching_) {
            const double zero[R] = {};
            body_.dissipated += broken_shear_energy(body_wall_shear_, del, body_.radius, 0.0, body_.v, body_.w, zero);
          }
        }
      }
      body_wall_touching_ = false;
      for (auto& s : body_wall_shear_) s = 0;
      return;
    }
    body_wall_touching_ = true;
    ContactInput<Dim> in{};
    for (int d = 0; d < Dim; ++d) in.del[d] = 0;
    in.del[V] = dz;
    in.rsq = squared_length<Dim>(in.del);
    in.radi = body_.radius;
    in.radj = 0;
    for (int d = 0; d < Dim; ++d) in.vr[d] = body_.v[d];
    for (int d = 0; d < R; ++d) { in.wi[d] = body_.w[d]; in.wj[d] = 0; }
    if constexpr (Law::full_step_dashpot) set_dashpot_velocities(in, body_.vd, body_.wd, nullptr, nullptr);
    in.meff = body_.mass;
    ContactOutput<Dim> co;
    evaluate_contact<Dim, Law, Friction, true, Ledger>(law_, in, Friction ? body_wall_shear_ : nullptr, cfg_.dt, update, co);
    body_wall_sliding_ = co.sliding;
    for (int d = 0; d < Dim; ++d) { body_.f[d] += co.f[d]; body_.fc[d] += co.f[d]; wall_force_[d] -= co.f[d]; }
    for (int d = 0; d < R; ++d) body_.t[d] -= body_.radius * co.tor[d];
    if constexpr (Ledger) {
      if (update) {
        body_.dissipated += slide_loss(co, update);
        ledger_acc_.integration_loss += spring_loss<true>(in.del, in.vr, in.radi, 0.0, true);
      }
      store_dashpots(co, body_wall_fd_);
    }
  }

  template <bool Ledger>
  void wall_forces(bool update) {
    for (int d = 0; d < Dim; ++d) wall_force_[d] = 0;
    // over several ranks the wall's force is summed from every rank's shares only at the
    // steps whose results are read (the last of an advance(), as the contacts' results):
    // it is an output, and the gather is a call on every rank
    const bool gather_wall = halo_ != nullptr && keep_contacts_;
    wall_shares_.clear();
    const double dt = cfg_.dt;
    for (std::size_t e = 0; e < wall_contacts_.grain.size(); ++e) {
      const std::uint32_t i = wall_contacts_.grain[e];
      const int w = wall_contacts_.wall[e];
      ContactInput<Dim> in;
      for (int d = 0; d < Dim; ++d) in.del[d] = 0;
      // LAMMPS fix wall/gran: del = x - wall on the wall's axis, 0 elsewhere
      if (w == 0) in.del[V] = g_.x[V][i] - lo_[V];
      else {
        const int ax = (w - 1) / 2;
        in.del[ax] = (w % 2 == 1) ? g_.x[ax][i] - lo_[ax] : -(hi_[ax] - g_.x[ax][i]);
      }
      in.rsq = squared_length<Dim>(in.del);
      const double rad = g_.radius[i];
      if (in.rsq > rad * rad) {
        if constexpr (Ledger) {
          if (update) {
            double vr[Dim];
            for (int d = 0; d < Dim; ++d) vr[d] = g_.v[d][i];
            ledger_acc_.integration_loss += spring_loss<true>(in.del, vr, rad, 0.0, false);
            if (wall_contacts_.touching[e]) {
              double wi[R];
              const double zero[R] = {};
              for (int d = 0; d < R; ++d) wi[d] = g_.w[d][i];
              g_.dissipated[i] += broken_shear_energy(wall_contacts_.shear.data() + e * H, in.del, rad, 0.0, vr, wi, zero);
            }
          }
        }
        wall_contacts_.touching[e] = 0;
        if constexpr (Friction) for (int d = 0; d < Dim; ++d) wall_contacts_.shear[e * H + d] = 0.0;
        continue;
      }
      wall_contacts_.touching[e] = 1;
      in.radi = rad;
      in.radj = 0;
      for (int d = 0; d < Dim; ++d) in.vr[d] = g_.v[d][i];
      for (int d = 0; d < R; ++d) { in.wi[d] = g_.w[d][i]; in.wj[d] = 0; }
      if constexpr (Law::full_step_dashpot) set_grain_dashpot_velocities(in, i, nullptr, nullptr);
      in.meff = g_.mass[i];
      double* sh = Friction ? &wall_contacts_.shear[e * H] : nullptr;
      ContactOutput<Dim> co;
      evaluate_contact<Dim, Law, Friction, true, Ledger>(law_, in, sh, dt, update, co);
      wall_contacts_.sliding[e] = co.sliding;
      auto& o = wall_contacts_.out[e];
      for (int d = 0; d < Dim; ++d) { o.f[d] = co.f[d]; g_.f[d][i] += co.f[d]; if (w == 0 && halo_ == nullptr) wall_force_[d] -= co.f[d]; }
      if (w == 0 && gather_wall && halo_->owned()[i]) wall_shares_.push_back(share_of(i, co));
      for (int d = 0; d < R; ++d) { o.tor[d] = co.tor[d]; g_.t[d][i] -= rad * co.tor[d]; }
      const double frac = co.overlap / (2.0 * rad);
      if (frac > worst_step_fraction_ || frac > worst_.fraction) note_overlap(frac, g_.id[i], -1);
      if constexpr (Ledger) {
        if (update) {
          g_.dissipated[i] += slide_loss(co, update);
          ledger_acc_.integration_loss += spring_loss<true>(in.del, in.vr, rad, 0.0, true);
        }
        store_dashpots(co, &wall_contacts_.fd[e * 3 * Dim]);
      }
    }
    if (gather_wall) {  // the bottom wall's force, summed over the ranks in one rank's order
      halo_->gather_shares(wall_shares_);
      for (const BodyShare& sh : wall_shares_)
        for (int d = 0; d < Dim; ++d) wall_force_[d] -= sh.f[d];
    }
  }

  // --- data ----------------------------------------------------------------------------
  EngineConfig cfg_;
  Law law_;
  double lo_[Dim]{}, hi_[Dim]{}, len_[Dim]{};
  bool periodic_[Dim]{};
  std::size_t n_ = 0;
  GrainState<Dim> g_;
  std::array<std::vector<double>, Dim> vd_;  // Law::full_step_dashpot: predict_dashpot_velocities
  std::array<std::vector<double>, R> wd_;
  SphereIntegrator<Dim> integrator_;
  double max_radius_ = 0, min_radius_ = 0;
  Body body_;

  CellGrid<Dim> cells_;

  // The grain lists come in two segments, each in row order and sorted by partner within a
  // row: the near entries [0, nbr_start_[n_]), whose grains touched when the lists were
  // built (row i's: [nbr_start_[i], nbr_start_[i + 1])), then the far ones (row i's:
  // [far_start_[i], far_start_[i + 1]), far_start_[n_] the entry count). Every grain's sum
  // takes, in this order: the near entries naming it as partner, its own near row, the far
  // entries naming it, its own far row (row_entries(i) visits a row's both parts).
  std::vector<std::size_t> nbr_start_{0}, far_start_{0}, rev_start_, far_rev_start_;
  std::vector<Index> nbr_j_;
  std::vector<std::uint32_t> rev_entry_, far_rev_entry_;
  // per block of 8 far entries (from nbr_start_[n_]): 1 if a shear history in it may be
  // non-zero (so that a block found all open must still be evaluated to clear it); read
  // only without the ledger (a ledger run, fixed by the config, evaluates every entry)
  std::vector<std::uint8_t> far_dirty_;
  std::vector<Index> far_flags_;  // far_blocks: one chunk's touching flags (per thread)
  std::vector<std::uint8_t> far_live_;  // several threads: each far block evaluated this step
  std::vector<std::uint8_t> split_near_;  // build_lists: each entry of a finished row touches
  std::vector<std::size_t> split_count_;  // build_lists: each row's near entries
  std::vector<Index> split_index_;        // split_lists' scratch
  std::vector<double> split_value_;
  bool rev_built_ = false;  // rev_start_, rev_entry_ are those of the current lists
  std::vector<double> acc_;  // one thread: each grain's force and torque sums (Dim + R values)
  // one thread: the lane loop's results of one chunk of entries (f, t, overlap; kPairChunk each)
  std::vector<double> chunk_results_;
  std::vector<double> sum_scratch_;  // fixed_order_sum's block sums
  // with the ledger: each block of 8 entries' integration loss (il_block), summed in block
  // order after the pair loop so that the total does not depend on the thread count
  std::vector<double> il_part_;
  bool kick_pending_ = false;  // one_step: the last step's second half kick, still to do
  bool kick_gravity_ = false;  // ... with the grains' gravity in it (gravity_in_kick)
  // threaded pair loop's balance (set_near_bounds): each thread's share of the near
  // segment, its run of it this step, and the last step's near and far seconds per thread
  std::vector<double> near_share_;
  std::vector<std::size_t> near_bound_;
  std::vector<double> pair_seconds_;
  bool keep_contacts_ = true;  // this step's entry results go into pair_f_, pair_t_, pair_ov_, sliding_
  std::vector<std::vector<Index>> scratch_j_;    // build_lists: each thread's rows
  // the lists before a rebuild that keeps the grain order (save_history)
  bool old_rows_ = false;
  std::vector<std::size_t> old_start_, old_far_start_;
  std::vector<Index> old_j_, old_touching_;
  std::vector<double> old_shear_, old_spring_;
  std::vector<Index> nbr_i_;     // the row of each entry (the lane loop's i)
  // each entry's contact result, structure of arrays (the lane loop writes them in lanes):
  // force on the row's grain (N), torque factor (N, times -radius on each grain), overlap
  std::array<std::vector<double>, Dim> pair_f_;
  std::array<std::vector<double>, R> pair_t_;
  std::vector<double> pair_ov_;  // m: the overlap (0 when open)
  // m: the entry's effective mass m_i m_j / (m_i + m_j), kg, fixed per list (a contiguous
  // load in the lane loop instead of two gathers and a division)
  std::vector<double> pair_meff_;
  std::vector<Index> touching_, sliding_;
  std::vector<double> shear_, pair_diss_, pair_damp_, pair_fd_;
  std::vector<double> pair_spring_;  // ledger: cached_spring_loss's cache per entry
  bool spring_cache_valid_ = false;  // pair_spring_ holds the last evaluation of these lists
  bool spring_saved_ = false;        // save_history kept the cache in spring_history_
  PairHistoryTable<Dim + 1, Dim> spring_history_;  // force components flip with the pair, energy not

  WallContacts<Dim> wall_contacts_;

  IntruderContacts<Dim> body_contacts_;
  bool body_wall_touching_ = false;
  double body_wall_shear_[Dim]{};
  double body_wall_fd_[3 * Dim]{};
  bool dashpots_charged_ = false;  // the stored dashpot forces were charged by account_damping
  // The sliding channel, exactly: the shear springs' forces are charged like the dashpots
  // (spring_absorbed_: minus their work, J), and what they did not store is lost:
  // sliding = charged dashpot shares + spring_absorbed_ - elastic_tangential + sliding_offset_.
  // (The per-grain map keeps the per-step formula slide_loss of granular_contact.hpp.)
  double spring_absorbed_ = 0;
  double sliding_offset_ = 0;
  bool body_wall_sliding_ = false;

  PairHistoryTable<Dim> history_;
  double wall_force_[Dim]{};
  EnergyLedger ledger_acc_;
  OverlapRecord worst_;
  double worst_step_fraction_ = 0;
  std::int64_t bad_a_ = -1, bad_b_ = -1;
  double bad_frac_ = 0;
  std::int64_t step_ = 0, rebuilds_ = 0;
  double time_ = 0;
  std::int64_t clock_origin_ = 0;  // step at which time() was 0
  double local_damping_ = 0.0;
  std::vector<std::uint8_t> mobile_by_id_;  // set_mobile_grains: 1 for a grain that moves, by id
  FireRelaxation fire_;
  GrainHalo<Dim>* halo_ = nullptr;  // set_halo: a run over several ranks
  std::vector<HistoryRecord> history_records_;  // migrate()
  std::vector<BodyShare> body_shares_;          // intruder_forces over several ranks
  std::vector<BodyShare> wall_shares_;          // wall_forces over several ranks
};

}  // namespace crater

namespace crater {

template <int Dim, class Law, bool Friction>
EnergyLedger EngineImpl<Dim, Law, Friction>::energy() const {
  EnergyLedger e = ledger_acc_;
  {
    double pending[4];
    pending_dashpot_work(pending);
    e.dissipated_normal_damping -= pending[0];
    e.dissipated_tangential_damping -= pending[1];
    e.dissipated_sliding -= pending[2];
    e.dissipated_sliding += spring_absorbed_ - pending[3] + sliding_offset_;  // minus elastic_tangential, below
  }
  double kt = 0, kr = 0, pg = 0, kc = 0;
  const double g = cfg_.gravity;
  const double h2 = cfg_.dt * cfg_.dt / 8.0;
  // over several ranks: this rank's owned grains, the intruder's terms on one rank
  const std::uint8_t* owned = halo_ != nullptr ? halo_->owned().data() : nullptr;
  const bool body_here = body_.present && (halo_ == nullptr || halo_->counts_body());
  for (std::size_t i = 0; i < n_; ++i) {
    if (owned != nullptr && !owned[i]) continue;
    double v2 = 0, w2 = 0, f2 = 0, t2 = 0;
    for (int d = 0; d < Dim; ++d) { v2 += g_.v[d][i] * g_.v[d][i]; f2 += g_.f[d][i] * g_.f[d][i]; }
    for (int d = 0; d < R; ++d) { w2 += g_.w[d][i] * g_.w[d][i]; t2 += g_.t[d][i] * g_.t[d][i]; }
    const double inertia = cfg_.inertia_factor * g_.mass[i] * g_.radius[i] * g_.radius[i];
    kt += 0.5 * g_.mass[i] * v2;
    kr += 0.5 * inertia * w2;
    kc -= h2 * (f2 / g_.mass[i] + t2 / inertia);
    pg += g_.mass[i] * g * (g_.x[V][i] - lo_[V]);
  }
  if (body_here) {
    double v2 = 0, w2 = 0, f2 = 0, t2 = 0;
    for (int d = 0; d < Dim; ++d) { v2 += body_.v[d] * body_.v[d]; f2 += body_.f[d] * body_.f[d]; }
    for (int d = 0; d < R; ++d) { w2 += body_.w[d] * body_.w[d]; t2 += body_.t[d] * body_.t[d]; }
    const double inertia = cfg_.inertia_factor * body_.mass * body_.radius * body_.radius;
    kt += 0.5 * body_.mass * v2;
    kr += 0.5 * inertia * w2;
    kc -= h2 * (f2 / body_.mass + t2 / inertia);
    pg += body_.mass * g * (body_.x[V] - lo_[V]);
  }
  e.verlet_kinetic_correction = kc;
  e.kinetic_translation = kt;
  e.kinetic_rotation = kr;
  e.gravitational = pg;
  const std::array<double, 2> el = elastic_energies();
  e.elastic_normal = el[0];
  e.elastic_tangential = el[1];
  e.dissipated_sliding -= el[1];
  return e;
}

template <int Dim, class Law, bool Friction>
std::array<double, 2> EngineImpl<Dim, Law, Friction>::elastic_energies() const {
  double en = 0, et = 0;
  auto add = [&](double overlap, double reff, double scale, const double* sh) {
    en += law_.normal_energy(overlap, reff);
    if constexpr (Friction) et += shear_energy(sh, scale);
    (void)sh; (void)scale;
  };
  const std::uint8_t* owned = halo_ != nullptr ? halo_->owned().data() : nullptr;
  for (std::size_t i = 0; i < n_; ++i) {
    if (owned != nullptr && !owned[i]) continue;  // each pair on the rank owning its row's grain
    for (std::size_t e2 : row_entries(i)) {
      if (!touching_[e2]) continue;
      const Index j = nbr_j_[e2];
      double del[Dim];
      pair_del(i, e2, del);
      const double r = std::sqrt(squared_length<Dim>(del));
      const double rs = g_.radius[i] + g_.radius[j];
      if (r >= rs) continue;
      add(rs - r, g_.radius[i] * g_.radius[j] / rs, Law::pair_scale(rs - r, g_.radius[i], g_.radius[j], rs), Friction ? &shear_[e2 * H] : nullptr);
    }
  }
  for (std::size_t e2 = 0; e2 < wall_contacts_.grain.size(); ++e2) {
    if (!wall_contacts_.touching[e2]) continue;
    const std::uint32_t i = wall_contacts_.grain[e2];
    if (owned != nullptr && !owned[i]) continue;
    const int w = wall_contacts_.wall[e2];
    double dist = w == 0 ? g_.x[V][i] - lo_[V] : ((w % 2 == 1) ? g_.x[(w - 1) / 2][i] - lo_[(w - 1) / 2] : hi_[(w - 1) / 2] - g_.x[(w - 1) / 2][i]);
    const double ov = g_.radius[i] - std::fabs(dist);
    if (ov <= 0) continue;
    add(ov, g_.radius[i], Law::wall_scale(ov, g_.radius[i]), Friction ? &wall_contacts_.shear[e2 * H] : nullptr);
  }
  if (body_.present) {
    for (std::size_t e2 = 0; e2 < body_contacts_.grain.size(); ++e2) {
      if (!body_contacts_.touching[e2]) continue;
      const std::uint32_t i = body_contacts_.grain[e2];
      if (owned != nullptr && !owned[i]) continue;
      double del[Dim];
      for (int d = 0; d < Dim; ++d)
        del[d] = periodic_[d] ? g_.x[d][i] - (body_.x[d] + static_cast<double>(body_contacts_.shift[e2 * Dim + d]) * len_[d]) : g_.x[d][i] - body_.x[d];
      const double r = std::sqrt(squared_length<Dim>(del));
      const double rs = g_.radius[i] + body_.radius;
      if (r >= rs) continue;
      add(rs - r, g_.radius[i] * body_.radius / rs, Law::pair_scale(rs - r, g_.radius[i], body_.radius, rs), Friction ? &body_contacts_.shear[e2 * H] : nullptr);
    }
    if (body_wall_touching_ && (halo_ == nullptr || halo_->counts_body())) {
      const double ov = body_.radius - (body_.x[V] - lo_[V]);
      if (ov > 0) add(ov, body_.radius, Law::wall_scale(ov, body_.radius), Friction ? body_wall_shear_ : nullptr);
    }
  }
  return {en, et};
}

template <int Dim, class Law, bool Friction>
void EngineImpl<Dim, Law, Friction>::snapshot(const SnapshotFields& fields, Snapshot& out) const {
  const std::size_t np = n_ + (body_.present ? 1 : 0);
  out.dimension = Dim;
  out.step = step_;
  out.time = time_;
  for (int d = 0; d < 3; ++d) {
    out.box_lo[d] = d < Dim ? lo_[d] : 0;
    out.box_hi[d] = d < Dim ? hi_[d] : 0;
    out.periodic[d] = d < Dim ? periodic_[d] : false;
  }
  out.id.resize(np);
  out.kind.resize(np);
  out.radius.resize(np);
  out.mass.resize(np);
  out.position.assign(3 * np, 0.0);
  auto wrap = [&](int d, double x) {
    if (!periodic_[d]) return x;
    double y = std::fmod(x - lo_[d], len_[d]);
    if (y < 0) y += len_[d];
    return lo_[d] + y;
  };
  for (std::size_t i = 0; i < n_; ++i) {
    out.id[i] = g_.id[i];
    out.kind[i] = ParticleKind::grain;
    out.radius[i] = g_.radius[i];
    out.mass[i] = g_.mass[i];
    for (int d = 0; d < Dim; ++d) out.position[3 * i + d] = wrap(d, g_.x[d][i]);
  }
  if (body_.present) {
    out.id[n_] = body_.id;
    out.kind[n_] = ParticleKind::intruder;
    out.radius[n_] = body_.radius;
    out.mass[n_] = body_.mass;
    for (int d = 0; d < Dim; ++d) out.position[3 * n_ + d] = wrap(d, body_.x[d]);
  }
  auto fill3 = [&](std::vector<double>& dst, auto&& grain, auto&& body, int comps) {
    dst.assign(3 * np, 0.0);
    for (std::size_t i = 0; i < n_; ++i)
      for (int d = 0; d < comps; ++d) dst[3 * i + (comps == 1 ? 2 : d)] = grain(d, i);
    if (body_.present)
      for (int d = 0; d < comps; ++d) dst[3 * n_ + (comps == 1 ? 2 : d)] = body(d);
  };
  if (fields.velocities)
    fill3(out.velocity, [&](int d, std::size_t i) { return g_.v[d][i]; }, [&](int d) { return body_.v[d]; }, Dim);
  else out.velocity.clear();
  if (fields.spins)
    fill3(out.omega, [&](int d, std::size_t i) { return g_.w[d][i]; }, [&](int d) { return body_.w[d]; }, R);
  else out.omega.clear();
  if (fields.displacements)
    fill3(out.displacement, [&](int d, std::size_t i) { return unwrapped(d, i) - g_.xref[d][i]; },
          [&](int d) { return body_.x[d] - body_.xref[d]; }, Dim);
  else out.displacement.clear();
  if (fields.dissipation && ledger_on()) {  // (without the ledger nothing counts it: no field)
    out.dissipated.assign(np, 0.0);
    const bool pending = pair_damping_pending();
    for (std::size_t i = 0; i < n_; ++i) out.dissipated[i] = g_.dissipated[i] + (pending ? pending_pair_damping(i) : 0.0);
    if (body_.present) out.dissipated[n_] = body_.dissipated;
  } else out.dissipated.clear();

  out.contact_i.clear(); out.contact_j.clear(); out.force_normal.clear(); out.force_tangential.clear();
  out.overlap.clear(); out.sliding.clear();
  if (!fields.contacts) return;
  // over several ranks each contact once, from the rank owning the grain it acts on (the
  // earlier of a pair in the global order, whose row lists it on every rank holding both)
  const std::uint8_t* owned = halo_ != nullptr ? halo_->owned().data() : nullptr;
  auto push = [&](std::int32_t a, std::int32_t b, const double* del, const double* f, double overlap, bool slid) {
    double rsq = squared_length<Dim>(del);
    double fdot = 0;
    for (int d = 0; d < Dim; ++d) fdot += f[d] * del[d];
    out.contact_i.push_back(a);
    out.contact_j.push_back(b);
    for (int d = 0; d < 3; ++d) {
      double fn = d < Dim ? fdot / rsq * del[d] : 0.0;
      out.force_normal.push_back(fn);
      out.force_tangential.push_back(d < Dim ? f[d] - fn : 0.0);
    }
    out.overlap.push_back(overlap);
    out.sliding.push_back(slid ? 1 : 0);
  };
  for (std::size_t i = 0; i < n_; ++i) {
    if (owned != nullptr && !owned[i]) continue;
    for (std::size_t e : row_entries(i)) {
      if (!touching_[e]) continue;
      const Index j = nbr_j_[e];
      double del[Dim];
      pair_del(i, e, del);
      double ov = g_.radius[i] + g_.radius[j] - std::sqrt(squared_length<Dim>(del));
      if (ov <= 0) continue;
      double f[Dim];
      for (int d = 0; d < Dim; ++d) f[d] = pair_f_[d][e];
      push(static_cast<std::int32_t>(i), static_cast<std::int32_t>(j), del, f, ov, sliding_[e]);
    }
  }
  for (std::size_t e = 0; e < body_contacts_.grain.size(); ++e) {
    if (!body_contacts_.touching[e]) continue;
    const std::uint32_t i = body_contacts_.grain[e];
    if (owned != nullptr && !owned[i]) continue;
    double del[Dim];
    for (int d = 0; d < Dim; ++d)
      del[d] = periodic_[d] ? g_.x[d][i] - (body_.x[d] + static_cast<double>(body_contacts_.shift[e * Dim + d]) * len_[d]) : g_.x[d][i] - body_.x[d];
    double ov = g_.radius[i] + body_.radius - std::sqrt(squared_length<Dim>(del));
    if (ov <= 0) continue;
    push(static_cast<std::int32_t>(i), static_cast<std::int32_t>(n_), del, body_contacts_.out[e].f, ov, body_contacts_.sliding[e]);
  }
  for (std::size_t e = 0; e < wall_contacts_.grain.size(); ++e) {
    if (!wall_contacts_.touching[e] || wall_contacts_.wall[e] != 0) continue;
    const std::uint32_t i = wall_contacts_.grain[e];
    if (owned != nullptr && !owned[i]) continue;
    double del[Dim] = {};
    del[V] = g_.x[V][i] - lo_[V];
    double ov = g_.radius[i] - del[V];
    if (ov <= 0) continue;
    push(static_cast<std::int32_t>(i), kWallIndex, del, wall_contacts_.out[e].f, ov, wall_contacts_.sliding[e]);
  }
}

template <int Dim, class Law, bool Friction>
CheckpointState EngineImpl<Dim, Law, Friction>::checkpoint() const {
  CheckpointState s;
  s.dimension = Dim;
  s.step = step_;
  s.time = time_;
  const std::size_t np = n_ + (body_.present ? 1 : 0);
  s.id.resize(np); s.kind.resize(np); s.radius.resize(np); s.mass.resize(np);
  s.position.resize(np * Dim); s.velocity.resize(np * Dim); s.force.resize(np * Dim);
  s.omega.resize(np * R); s.torque.resize(np * R); s.reference_position.resize(np * Dim);
  s.image.assign(np * Dim, 0);
  s.dissipated.resize(np);
  s.sort_cell.assign(g_.sort_cell.begin(), g_.sort_cell.end());
  if (lists_built()) {
    s.list_position.resize(n_ * Dim);
    for (std::size_t i = 0; i < n_; ++i)
      for (int d = 0; d < Dim; ++d) s.list_position[i * Dim + d] = g_.xbuild[d][i];
  }
  for (std::size_t i = 0; i < n_; ++i) {
    s.id[i] = g_.id[i]; s.kind[i] = 0; s.radius[i] = g_.radius[i]; s.mass[i] = g_.mass[i]; s.dissipated[i] = g_.dissipated[i];
    for (int d = 0; d < Dim; ++d) {
      s.position[i * Dim + d] = g_.x[d][i];
      s.velocity[i * Dim + d] = g_.v[d][i];
      s.force[i * Dim + d] = g_.f[d][i];
      s.reference_position[i * Dim + d] = g_.xref[d][i];
      s.image[i * Dim + d] = g_.image[d][i];
    }
    for (int d = 0; d < R; ++d) { s.omega[i * R + d] = g_.w[d][i]; s.torque[i * R + d] = g_.t[d][i]; }
  }
  if (body_.present) {
    const std::size_t i = n_;
    s.id[i] = body_.id; s.kind[i] = 1; s.radius[i] = body_.radius; s.mass[i] = body_.mass; s.dissipated[i] = body_.dissipated;
    for (int d = 0; d < Dim; ++d) {
      s.position[i * Dim + d] = body_.x[d]; s.velocity[i * Dim + d] = body_.v[d]; s.force[i * Dim + d] = body_.f[d];
      s.reference_position[i * Dim + d] = body_.xref[d];
    }
    for (int d = 0; d < R; ++d) { s.omega[i * R + d] = body_.w[d]; s.torque[i * R + d] = body_.t[d]; }
  }
  if constexpr (Friction) {
    auto put = [&](std::int64_t a, std::int64_t b, const double* sh) {
      s.history_id_i.push_back(a); s.history_id_j.push_back(b);
      for (int d = 0; d < Dim; ++d) s.history_shear.push_back(sh[d]);
    };
    // (a stop by a signal checkpoints in the middle of an advance(): visit_histories)
    visit_histories(true, put);
    if (body_wall_touching_) put(body_.id, -2, body_wall_shear_);
  }
  if (pair_damping_pending())
    for (std::size_t i = 0; i < n_; ++i)
      for (std::size_t e : row_entries(i))
        if (pair_damp_[e] != 0.0) {
          s.damping_id_i.push_back(g_.id[i]);
          s.damping_id_j.push_back(g_.id[nbr_j_[e]]);
          s.damping_pending.push_back(pair_damp_[e]);
        }
  if (halo_ != nullptr) keep_owned(s);
  s.has_records = true;
  s.peak_force = body_.peak_force;
  s.peak_time = body_.peak_time;
  s.lowest = body_.lowest;
  s.overlap_fraction = worst_.fraction;
  s.overlap_step = worst_.step;
  s.overlap_id_i = worst_.id_i;
  s.overlap_id_j = worst_.id_j;
  const EnergyLedger& l = ledger_acc_;
  double sliding = l.dissipated_sliding;
  if constexpr (Friction) if (ledger_on()) sliding = sliding_before_pending(elastic_energies()[1]);
  s.ledger = {l.dissipated_normal_damping, l.dissipated_tangential_damping, sliding, l.integration_loss};
  // and the sliding channel's three running parts as they are, so that a restart continues
  // it bitwise (the folded sum above rounds differently from the parts it is made of)
  if constexpr (Friction)
    if (ledger_on()) s.ledger.insert(s.ledger.end(), {l.dissipated_sliding, spring_absorbed_, sliding_offset_});
  return s;
}

// Over several ranks: only the rank's owned grains, and the histories of their contacts.
template <int Dim, class Law, bool Friction>
void EngineImpl<Dim, Law, Friction>::keep_owned(CheckpointState& s) const {
  const std::vector<std::uint8_t>& keep = halo_->owned();  // (the intruder, after the grains, stays)
  const std::size_t np = s.id.size();
  std::vector<std::int64_t> owned_ids;
  for (std::size_t i = 0; i < n_; ++i)
    if (keep[i]) owned_ids.push_back(g_.id[i]);
  std::sort(owned_ids.begin(), owned_ids.end());
  // the intruder's own (against the wall) go with every rank's
  const auto mine = [&](std::int64_t id) {
    return (body_.present && id == body_.id) || std::binary_search(owned_ids.begin(), owned_ids.end(), id);
  };
  for_each_particle_array(s, [&](auto& v, std::size_t stride) { keep_rows(v, stride, np, keep); });
  for_each_grain_array(s, [&](auto& v, std::size_t stride) { keep_rows(v, stride, n_, keep); });
  std::size_t out = 0;
  for (std::size_t k = 0; k < s.history_id_i.size(); ++k) {
    const std::int64_t a = s.history_id_i[k], b = s.history_id_j[k];
    if (!mine(a) && !(b >= 0 && b != body_.id && mine(b))) continue;
    s.history_id_i[out] = s.history_id_i[k];
    s.history_id_j[out] = s.history_id_j[k];
    for (int d = 0; d < Dim; ++d) s.history_shear[out * Dim + d] = s.history_shear[k * Dim + d];
    ++out;
  }
  s.history_id_i.resize(out); s.history_id_j.resize(out); s.history_shear.resize(out * Dim);
}

template <int Dim, class Law, bool Friction>
void EngineImpl<Dim, Law, Friction>::restore(const CheckpointState& s) {
  if (s.dimension != Dim) throw InputError("checkpoint is " + std::to_string(s.dimension) + "D, the scene " + std::to_string(Dim) + "D");
  const std::size_t np = s.id.size();
  std::size_t ng = 0;
  for (auto k : s.kind) ng += k == 0;
  resize(ng);
  body_ = Body{};
  // (a state put together by hand, as bed preparation's poured layers, may leave these out)
  const bool images = s.image.size() == np * Dim, dissipated = s.dissipated.size() == np;
  // the records belong to a run: a bed's checkpoint starts the run's records afresh
  const bool records = s.has_records && s.run.present;
  // the dashpot forces of the saved step are not in the checkpoint: until the next step,
  // energy() reports the dissipation including the half of their work still to come
  dashpots_charged_ = false;
  std::size_t g = 0;
  for (std::size_t k = 0; k < np; ++k) {
    if (s.kind[k] == 1) {
      body_.present = true; body_.id = s.id[k]; body_.radius = s.radius[k]; body_.mass = s.mass[k];
      for (int d = 0; d < Dim; ++d) {
        body_.x[d] = s.position[k * Dim + d]; body_.v[d] = s.velocity[k * Dim + d]; body_.f[d] = s.force[k * Dim + d];
        body_.xref[d] = s.reference_position.empty() ? body_.x[d] : s.reference_position[k * Dim + d];
      }
      for (int d = 0; d < R; ++d) { body_.w[d] = s.omega[k * R + d]; body_.t[d] = s.torque[k * R + d]; }
      body_.lowest = body_.x[V];
      if (dissipated) body_.dissipated = s.dissipated[k];
      if (records) { body_.peak_force = s.peak_force; body_.peak_time = s.peak_time; body_.lowest = s.lowest; }
      continue;
    }
    g_.id[g] = s.id[k]; g_.radius[g] = s.radius[k]; g_.mass[g] = s.mass[k];
    g_.dissipated[g] = dissipated ? s.dissipated[k] : 0.0;
    for (int d = 0; d < Dim; ++d) {
      g_.x[d][g] = s.position[k * Dim + d]; g_.v[d][g] = s.velocity[k * Dim + d]; g_.f[d][g] = s.force[k * Dim + d];
      g_.xref[d][g] = s.reference_position.empty() ? g_.x[d][g] : s.reference_position[k * Dim + d];
      g_.image[d][g] = images ? s.image[k * Dim + d] : 0;
    }
    for (int d = 0; d < R; ++d) { g_.w[d][g] = s.omega[k * R + d]; g_.t[d][g] = s.torque[k * R + d]; }
    ++g;
  }
  max_radius_ = 0;
  for (double r : g_.radius) max_radius_ = std::max(max_radius_, r);
  // until the next sort the order is the saved one: as keys, the state's own (a share of a
  // run's grains, sim/brick_share.hpp), or their places in it (the same on every rank
  // restoring this state, grain_halo.hpp)
  const bool keyed = s.sort_cell.size() == n_;
  for (std::size_t i = 0; i < n_; ++i) g_.sort_cell[i] = keyed ? s.sort_cell[i] : i;
  step_ = s.step;
  time_ = s.time;
  clock_origin_ = s.step - std::llround(s.time / cfg_.dt);
  worst_ = OverlapRecord{};
  if (records) worst_ = OverlapRecord{s.overlap_fraction, s.overlap_step, s.overlap_id_i, s.overlap_id_j};
  if (s.ledger.size() >= 3) {
    ledger_acc_.dissipated_normal_damping = s.ledger[0];
    ledger_acc_.dissipated_tangential_damping = s.ledger[1];
    ledger_acc_.dissipated_sliding = s.ledger[2];
    ledger_acc_.integration_loss = s.ledger.size() >= 4 ? s.ledger[3] : 0.0;
  }
  setup_cells();
  if constexpr (Friction) {
    history_.clear_and_reserve(s.history_id_i.size());
    for (std::size_t k = 0; k < s.history_id_i.size(); ++k) {
      if (body_.present && s.history_id_i[k] == body_.id && s.history_id_j[k] == -2) {
        for (int d = 0; d < Dim; ++d) body_wall_shear_[d] = s.history_shear[k * Dim + d];
        body_wall_touching_ = true;
        continue;
      }
      history_.put(s.history_id_i[k], s.history_id_j[k], &s.history_shear[k * Dim]);
    }
  }
  // lists without re-sorting: the order stays as saved, and the grain lists are built from
  // the positions the saved run built its lists from, so the continuation is bitwise
  body_contacts_.grain.clear(); body_contacts_.touching.clear(); body_contacts_.grain_id.clear();
  if (s.list_position.size() == n_ * Dim && n_ > 0) {
    std::array<std::vector<double>, Dim> now = g_.x;
    for (std::size_t i = 0; i < n_; ++i)
      for (int d = 0; d < Dim; ++d) g_.x[d][i] = s.list_position[i * Dim + d];
    build_lists();  // g_.xbuild = the saved list positions
    g_.x = std::move(now);
  } else {
    build_lists();
  }
  if (!s.damping_pending.empty() && pair_damping_pending()) {
    // the lists are built as the saved run's were: its pending dashpot work goes back into
    // the same entries, so the next gather adds it into the grains in the same order
    std::map<std::pair<std::int64_t, std::int64_t>, double> pending;
    for (std::size_t k = 0; k < s.damping_pending.size(); ++k) pending[{s.damping_id_i[k], s.damping_id_j[k]}] = s.damping_pending[k];
    for (std::size_t i = 0; i < n_; ++i)
      for (std::size_t e : row_entries(i))
        if (const auto it = pending.find({g_.id[i], g_.id[nbr_j_[e]]}); it != pending.end()) pair_damp_[e] = it->second;
  }
  refresh_spring_cache();
  if constexpr (Friction) {
    if (body_.present) {
      body_contacts_.shear.assign(body_contacts_.grain.size() * H, 0.0);
      for (std::size_t e = 0; e < body_contacts_.grain.size(); ++e)
        if (history_.get(g_.id[body_contacts_.grain[e]], body_.id, &body_contacts_.shear[e * H])) body_contacts_.touching[e] = 1;
    }
  }
  spring_absorbed_ = 0;
  sliding_offset_ = 0;
  if constexpr (Friction) {
    if (ledger_on()) {
      if (s.ledger.size() >= 7) {  // the sliding channel's parts (checkpoint())
        ledger_acc_.dissipated_sliding = s.ledger[4];
        spring_absorbed_ = s.ledger[5];
        sliding_offset_ = s.ledger[6];
      } else {
        sliding_offset_ = elastic_energies()[1];
      }
    }
  }
}

}  // namespace crater
