#include "sim/decomposed_engine.hpp"

#include <algorithm>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "sim/keep_rows.hpp"
#include "sim/mpi_all_gather.hpp"
#include "sim/brick_decomposition.hpp"

namespace crater {

namespace {

// The rows of `v` (stride values each) in the order `order` (indices into the rows).
template <class T>
void reorder(std::vector<T>& v, std::size_t stride, const std::vector<std::size_t>& order) {
  if (v.empty()) return;
  std::vector<T> out;
  out.reserve(order.size() * stride);
  for (std::size_t k : order)
    for (std::size_t c = 0; c < stride; ++c) out.push_back(v[k * stride + c]);
  v.swap(out);
}

template <int Dim>
class DecomposedEngine final : public Engine {
  static constexpr int R = Dim == 2 ? 1 : 3;

 public:
  DecomposedEngine(std::unique_ptr<Engine> inner, const EngineConfig& c, MPI_Comm comm)
      : inner_(std::move(inner)), comm_(comm), gather_(comm) {
    MPI_Comm_rank(comm_, &rank_);
    Snapshot all;
    inner_->snapshot(SnapshotFields{}, all);
    double mine = 0, rmax = 0;  // (of every rank's grains: each may hold only its share)
    for (std::size_t k = 0; k < all.particle_count(); ++k)
      if (all.kind[k] == ParticleKind::grain) mine = std::max(mine, all.radius[k]);
    MPI_Allreduce(&mine, &rmax, 1, MPI_DOUBLE, MPI_MAX, comm_);
    int ranks = 1;
    MPI_Comm_size(comm_, &ranks);
    bricks_ = bricks_for(c, Dim, ranks);
    reach_ = ghost_reach(c, rmax);
    halo_ = std::make_unique<BrickDecomposition<Dim>>(comm_, bricks_, reach_);
    inner_->set_halo(halo_.get());
  }

  void setup() override { inner_->setup(); }
  void advance(std::int64_t n) override { inner_->advance(n); }
  std::int64_t step() const override { return inner_->step(); }
  double time() const override { return inner_->time(); }
  int dimension() const override { return Dim; }
  std::size_t particle_count() const override {
    long mine = static_cast<long>(halo_->owned().size() - halo_->ghost_count()), all = 0;
    MPI_Allreduce(&mine, &all, 1, MPI_LONG, MPI_SUM, comm_);
    return static_cast<std::size_t>(all) + (inner_->intruder().present ? 1 : 0);
  }

  void snapshot(const SnapshotFields& fields, Snapshot& out) const override {
    inner_->snapshot(fields, out);  // this rank's grains, owned and ghosts, then the intruder
    const std::size_t rows = out.id.size();
    // the contacts by their particles' ids (the wall as kWallId), before the rows go
    const std::size_t contacts = out.contact_i.size();
    std::vector<std::int64_t> ci(contacts), cj(contacts);
    for (std::size_t c = 0; c < contacts; ++c) {
      ci[c] = out.id[static_cast<std::size_t>(out.contact_i[c])];
      cj[c] = out.contact_j[c] == kWallIndex ? kWallId : out.id[static_cast<std::size_t>(out.contact_j[c])];
    }
    // the owned grains of every rank, the intruder (which every rank holds) from rank 0's
    const std::vector<std::uint8_t>& owned = halo_->owned();
    std::vector<std::uint8_t> keep(rows);
    for (std::size_t k = 0; k < rows; ++k) keep[k] = k < owned.size() ? owned[k] : rank_ == 0;
    // a frame of positions alone (the intruder's placement, made on every rank) goes to every
    // rank; one with fields (an output's, which rank 0 writes) to rank 0 alone; a field not
    // asked for is empty on every rank, and stays so
    const bool everywhere = !(fields.velocities || fields.spins || fields.displacements || fields.contacts || fields.dissipation);
    particle_fields(out, [&](auto& v, std::size_t stride) { gather(v, stride, rows, keep, everywhere); });
    const std::vector<std::size_t> order = by_id(out.id, out.kind);
    particle_fields(out, [&](auto& v, std::size_t stride) { reorder(v, stride, order); });
    if (!fields.contacts) return;
    // each contact comes from one rank (the one owning the grain it acts on)
    const std::vector<std::uint8_t> all;
    gather(ci, 1, contacts, all, everywhere);
    gather(cj, 1, contacts, all, everywhere);
    contact_fields(out, [&](auto& v, std::size_t stride) { gather(v, stride, contacts, all, everywhere); });
    // ids to the gathered rows (the grains sorted by id, the intruder after them)
    const std::size_t grains = static_cast<std::size_t>(
        std::partition_point(out.kind.begin(), out.kind.end(), [](ParticleKind k) { return k == ParticleKind::grain; }) -
        out.kind.begin());
    const auto row_of = [&](std::int64_t id) -> std::int32_t {
      if (id == kWallId) return kWallIndex;
      const auto it = std::lower_bound(out.id.begin(), out.id.begin() + static_cast<std::ptrdiff_t>(grains), id);
      if (it != out.id.begin() + static_cast<std::ptrdiff_t>(grains) && *it == id) return static_cast<std::int32_t>(it - out.id.begin());
      for (std::size_t k = grains; k < out.id.size(); ++k)
        if (out.id[k] == id) return static_cast<std::int32_t>(k);
      throw std::logic_error("a gathered contact names a particle no rank owns");
    };
    out.contact_i.resize(ci.size());
    out.contact_j.resize(ci.size());
    for (std::size_t c = 0; c < ci.size(); ++c) {
      out.contact_i[c] = row_of(ci[c]);
      out.contact_j[c] = row_of(cj[c]);
    }
    // in an order of their particles, whatever the number of ranks (the wall last)
    const auto key = [&](std::size_t c) {
      const auto j = out.contact_j[c];
      return std::make_pair(out.contact_i[c], j == kWallIndex ? std::numeric_limits<std::int32_t>::max() : j);
    };
    std::vector<std::size_t> by_pair(ci.size());
    std::iota(by_pair.begin(), by_pair.end(), 0);
    std::sort(by_pair.begin(), by_pair.end(), [&](std::size_t a, std::size_t b) { return key(a) < key(b); });
    reorder(out.contact_i, 1, by_pair);
    reorder(out.contact_j, 1, by_pair);
    contact_fields(out, [&](auto& v, std::size_t stride) { reorder(v, stride, by_pair); });
  }

  EnergyLedger energy() const override {
    const EnergyLedger e = inner_->energy();
    double mine[11] = {e.kinetic_translation, e.kinetic_rotation, e.gravitational, e.elastic_normal, e.elastic_tangential,
                       e.dissipated_normal_damping, e.dissipated_tangential_damping, e.dissipated_sliding,
                       e.verlet_kinetic_correction, e.integration_loss, 0.0};
    double all[11];
    MPI_Allreduce(mine, all, 11, MPI_DOUBLE, MPI_SUM, comm_);
    EnergyLedger out = e;
    out.kinetic_translation = all[0]; out.kinetic_rotation = all[1]; out.gravitational = all[2];
    out.elastic_normal = all[3]; out.elastic_tangential = all[4];
    out.dissipated_normal_damping = all[5]; out.dissipated_tangential_damping = all[6]; out.dissipated_sliding = all[7];
    out.verlet_kinetic_correction = all[8]; out.integration_loss = all[9];
    return out;
  }
  BodyState intruder() const override { return inner_->intruder(); }
  std::array<double, 3> wall_force() const override { return inner_->wall_force(); }
  OverlapRecord largest_overlap() const override {
    // the largest of the ranks' records (a ghost's contacts are its owner's too), the first
    // rank's on a tie
    const OverlapRecord mine = inner_->largest_overlap();
    struct { double fraction; int rank; } in{mine.fraction, rank_}, best{};
    MPI_Allreduce(&in, &best, 1, MPI_DOUBLE_INT, MPI_MAXLOC, comm_);
    std::int64_t rec[3] = {mine.step, mine.id_i, mine.id_j};
    MPI_Bcast(rec, 3, MPI_INT64_T, best.rank, comm_);
    return OverlapRecord{best.fraction, rec[0], rec[1], rec[2]};
  }
  std::int64_t rebuild_count() const override { return inner_->rebuild_count(); }
  void set_reference() override { inner_->set_reference(); }
  void reset_clock() override { inner_->reset_clock(); }
  void add_intruder(double radius, double mass, const std::array<double, 3>& position, const std::array<double, 3>& velocity,
                    std::int64_t id, const std::array<double, 3>& omega) override {
    inner_->add_intruder(radius, mass, position, velocity, id, omega);
  }
  void freeze_grains() override { inner_->freeze_grains(); }
  void scale_grain_velocities(double factor) override { inner_->scale_grain_velocities(factor); }
  void set_local_damping(double alpha) override { inner_->set_local_damping(alpha); }
  void set_fire_relaxation(bool on) override { inner_->set_fire_relaxation(on); }
  void set_mobile_grains(const std::vector<std::int64_t>& ids) override {
    if (!ids.empty()) throw InputError("held grains (bed preparation) are not built for a run over several MPI ranks");
    inner_->set_mobile_grains(ids);
  }
  std::array<double, 4> grain_motion_stats() const override {
    // (the sums over ranks are not in one rank's order: bed preparation does not run here)
    const std::array<double, 4> mine = inner_->grain_motion_stats();
    double mx[2] = {mine[0], mine[3]}, sums[2] = {mine[1], mine[2]}, mx_all[2], sums_all[2];
    MPI_Allreduce(mx, mx_all, 2, MPI_DOUBLE, MPI_MAX, comm_);
    MPI_Allreduce(sums, sums_all, 2, MPI_DOUBLE, MPI_SUM, comm_);
    return {mx_all[0], sums_all[0], sums_all[1], mx_all[1]};
  }

  CheckpointState checkpoint() const override {
    CheckpointState s = inner_->checkpoint();  // this rank's owned grains, then the intruder
    const std::size_t np = s.id.size();
    const std::vector<std::uint8_t> keep = without_intruder(np, [&](std::size_t k) { return s.kind[k] == 0; });
    // the grains' rows (list positions and keys) and the histories from every rank, whole
    const std::vector<std::uint8_t> all;
    const std::size_t grains = s.sort_cell.size();
    // (on rank 0 alone, which writes it: the whole run's state on every rank would be a rank's
    // share of memory many times over)
    for_each_grain_array(s, [&](auto& v, std::size_t stride) { gather(v, stride, grains, all, false); });
    for_each_particle_array(s, [&](auto& v, std::size_t stride) { gather(v, stride, np, keep, false); });
    // histories: a pair across two ranks comes from both (the same bits), once kept
    const std::size_t histories = s.history_id_i.size();
    for_each_history_array(s, [&](auto& v, std::size_t stride) { gather(v, stride, histories, all, false); });
    std::vector<std::size_t> h(s.history_id_i.size());
    std::iota(h.begin(), h.end(), 0);
    const auto pair = [&](std::size_t k) { return std::make_pair(s.history_id_i[k], s.history_id_j[k]); };
    std::stable_sort(h.begin(), h.end(), [&](std::size_t a, std::size_t b) { return pair(a) < pair(b); });
    h.erase(std::unique(h.begin(), h.end(), [&](std::size_t a, std::size_t b) { return pair(a) == pair(b); }), h.end());
    for_each_history_array(s, [&](auto& v, std::size_t stride) { reorder(v, stride, h); });
    // the grains in one rank's order, (sort cell, id), so that a restart from this state on
    // any number of ranks continues bitwise; the list positions and keys go with them (they
    // are the grains' rows, in order); the intruder last
    std::vector<std::size_t> grain_rows, body_rows;
    for (std::size_t k = 0; k < s.id.size(); ++k) (s.kind[k] == 0 ? grain_rows : body_rows).push_back(k);
    std::vector<std::size_t> lists(grain_rows.size());
    std::iota(lists.begin(), lists.end(), 0);
    std::sort(lists.begin(), lists.end(), [&](std::size_t a, std::size_t b) {
      return in_global_order(s.sort_cell[a], s.id[grain_rows[a]], s.sort_cell[b], s.id[grain_rows[b]]);
    });
    for_each_grain_array(s, [&](auto& v, std::size_t stride) {
      if (v.size() == grain_rows.size() * stride) reorder(v, stride, lists);
    });
    std::vector<std::size_t> order;
    for (std::size_t k : lists) order.push_back(grain_rows[k]);
    order.insert(order.end(), body_rows.begin(), body_rows.end());
    for_each_particle_array(s, [&](auto& v, std::size_t stride) { reorder(v, stride, order); });
    // the damping records belong to the ledger, which is not kept here
    s.damping_id_i.clear(); s.damping_id_j.clear(); s.damping_pending.clear();
    const OverlapRecord ov = largest_overlap();
    s.overlap_fraction = ov.fraction; s.overlap_step = ov.step; s.overlap_id_i = ov.id_i; s.overlap_id_j = ov.id_j;
    return s;
  }
  // The whole state on every rank, as one rank restores it, then over to the ranks again (a
  // fresh decomposition: every rank holds every grain until the exchange).
  void restore(const CheckpointState& state) override {
    inner_->set_halo(nullptr);
    inner_->restore(state);
    halo_ = std::make_unique<BrickDecomposition<Dim>>(comm_, bricks_, reach_);
    inner_->set_halo(halo_.get());
  }
  void set_halo(GrainHaloBase*) override { throw std::logic_error("a decomposed engine is decomposed once"); }

  DecompositionCounts counts() const {
    const std::int64_t ghosts = static_cast<std::int64_t>(halo_->ghost_count());
    const std::int64_t owned = static_cast<std::int64_t>(halo_->owned().size()) - ghosts;
    const std::int64_t mine[3] = {owned, ghosts, ghosts * static_cast<std::int64_t>((2 * Dim + R) * sizeof(double))};
    const std::int64_t low[2] = {-owned, -ghosts};
    std::int64_t most[3], least[2];
    MPI_Allreduce(mine, most, 3, MPI_INT64_T, MPI_MAX, comm_);
    MPI_Allreduce(low, least, 2, MPI_INT64_T, MPI_MAX, comm_);
    return DecompositionCounts{-least[0], most[0], -least[1], most[1], most[2]};
  }

 private:
  // A snapshot's per-particle and per-contact arrays (but the contacts' particles), with
  // their values per row.
  template <class F>
  static void particle_fields(Snapshot& s, F&& f) {
    f(s.id, 1); f(s.kind, 1); f(s.radius, 1); f(s.mass, 1); f(s.position, 3);
    f(s.velocity, 3); f(s.omega, 3); f(s.displacement, 3); f(s.dissipated, 1);
  }
  template <class F>
  static void contact_fields(Snapshot& s, F&& f) {
    f(s.force_normal, 3); f(s.force_tangential, 3); f(s.overlap, 1); f(s.sliding, 1);
  }
  static constexpr std::int64_t kWallId = std::numeric_limits<std::int64_t>::min();  // a contact's partner: the wall
  // The mask of a rank's rows to gather: every rank's grains, the intruder (which every rank
  // holds) from rank 0's rows only.
  template <class IsGrain>
  std::vector<std::uint8_t> without_intruder(std::size_t rows, const IsGrain& is_grain) const {
    std::vector<std::uint8_t> keep(rows, 1);
    if (rank_ != 0)
      for (std::size_t k = 0; k < rows; ++k) keep[k] = is_grain(k);
    return keep;
  }
  // Every rank's kept rows of v (keep_rows), concatenated in rank order, in v: on every rank,
  // or on rank 0 alone (v empty elsewhere).
  template <class T>
  void gather(std::vector<T>& v, std::size_t stride, std::size_t rows, const std::vector<std::uint8_t>& keep,
              bool everywhere = true) const {
    keep_rows(v, stride, rows, keep);
    std::vector<T> all;
    if (everywhere) gather_(v, all);
    else gather_.at_root(v, all);
    v.swap(all);
  }

  // grains by id, then the intruder
  static std::vector<std::size_t> by_id(const std::vector<std::int64_t>& id, const std::vector<ParticleKind>& kind) {
    std::vector<std::size_t> order(id.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      const bool ga = kind[a] == ParticleKind::grain, gb = kind[b] == ParticleKind::grain;
      return ga != gb ? ga : id[a] < id[b];
    });
    return order;
  }

  std::unique_ptr<Engine> inner_;
  MPI_Comm comm_;
  mutable AllGather gather_;
  int rank_ = 0;
  BrickGeometry bricks_;
  double reach_ = 0;  // the ghosts' reach (m)
  std::unique_ptr<BrickDecomposition<Dim>> halo_;
};

}  // namespace

BrickGeometry bricks_for(const EngineConfig& c, int dimension, int ranks) {
  const double lo[2] = {c.box_lo[0], c.box_lo[1]}, hi[2] = {c.box_hi[0], c.box_hi[1]};
  const bool periodic[2] = {c.periodic[0], c.periodic[1]};
  return BrickGeometry::for_ranks(ranks, lo, hi, periodic, dimension == 3);
}

DecompositionCounts decomposition_counts(const Engine& e) {
  if (const auto* d2 = dynamic_cast<const DecomposedEngine<2>*>(&e)) return d2->counts();
  if (const auto* d3 = dynamic_cast<const DecomposedEngine<3>*>(&e)) return d3->counts();
  throw std::logic_error("decomposition_counts: not a decomposed engine");
}

double ghost_reach(const EngineConfig& c, double max_grain_radius) { return 2.0 * max_grain_radius + c.skin; }

BrickShare share_of(const EngineConfig& c, int dimension, double max_grain_radius, int rank, int ranks) {
  return BrickShare(bricks_for(c, dimension, ranks), rank, ghost_reach(c, max_grain_radius));
}

BrickShare share_of_rank(const EngineConfig& c, int dimension, double max_grain_radius, MPI_Comm comm) {
  int rank = 0, ranks = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &ranks);
  double rmax = 0;
  MPI_Allreduce(&max_grain_radius, &rmax, 1, MPI_DOUBLE, MPI_MAX, comm);
  return share_of(c, dimension, rmax, rank, ranks);
}

std::unique_ptr<Engine> decompose(std::unique_ptr<Engine> engine, const EngineConfig& config, MPI_Comm comm) {
  if (engine->dimension() == 2) return std::make_unique<DecomposedEngine<2>>(std::move(engine), config, comm);
  return std::make_unique<DecomposedEngine<3>>(std::move(engine), config, comm);
}

}  // namespace crater
