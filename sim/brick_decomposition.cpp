#include "sim/brick_decomposition.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace crater {

template <int Dim>
BrickDecomposition<Dim>::BrickDecomposition(MPI_Comm comm, const BrickGeometry& bricks, double reach)
    : comm_(comm), bricks_(bricks), reach_(reach), gather_(comm) {
  MPI_Comm_rank(comm_, &rank_);
  MPI_Comm_size(comm_, &ranks_);
  if (bricks_.ranks() != ranks_) throw std::invalid_argument("brick decomposition: as many bricks as ranks");
  if (!(bricks_.length(0) > 0) || !(bricks_.length(1) > 0) || !(reach_ > 0)) throw std::invalid_argument("brick decomposition: the box and the reach must be positive");
  send_plan_.resize(static_cast<std::size_t>(ranks_));
  recv_plan_.resize(static_cast<std::size_t>(ranks_));
  send_buf_.resize(static_cast<std::size_t>(ranks_));
  recv_buf_.resize(static_cast<std::size_t>(ranks_));
  out_histories_.resize(static_cast<std::size_t>(ranks_));
}

template <int Dim>
std::size_t BrickDecomposition<Dim>::ghost_count() const {
  return owned_.size() - static_cast<std::size_t>(std::count(owned_.begin(), owned_.end(), std::uint8_t{1}));
}

template <int Dim>
void BrickDecomposition<Dim>::pack(double* out, const GrainState<Dim>& g, std::size_t i, bool owned) const {
  *out++ = owned ? 1.0 : 0.0;
  *out++ = static_cast<double>(g.id[i]);
  *out++ = static_cast<double>(g.sort_cell[i]);
  *out++ = g.radius[i];
  *out++ = g.mass[i];
  *out++ = g.dissipated[i];
  for (int d = 0; d < Dim; ++d) *out++ = g.x[d][i];
  for (int d = 0; d < Dim; ++d) *out++ = g.v[d][i];
  for (int d = 0; d < Dim; ++d) *out++ = g.f[d][i];
  for (int d = 0; d < Dim; ++d) *out++ = g.xref[d][i];
  for (int d = 0; d < Dim; ++d) *out++ = static_cast<double>(g.image[d][i]);
  for (int d = 0; d < Dim; ++d) *out++ = g.xbuild[d][i];
  for (int d = 0; d < R; ++d) *out++ = g.w[d][i];
  for (int d = 0; d < R; ++d) *out++ = g.t[d][i];
}

template <int Dim>
void BrickDecomposition<Dim>::all_to_all(const std::vector<double>& out, const std::vector<int>& count, std::vector<double>& in,
                                        std::vector<int>& from) {
  const std::size_t p = static_cast<std::size_t>(ranks_);
  std::vector<int> recv_count(p), send_at(p + 1, 0);
  for (std::size_t r = 0; r < p; ++r) send_at[r + 1] = send_at[r] + count[r];
  MPI_Alltoall(count.data(), 1, MPI_INT, recv_count.data(), 1, MPI_INT, comm_);
  from.assign(p + 1, 0);
  for (std::size_t r = 0; r < p; ++r) from[r + 1] = from[r] + recv_count[r];
  in.resize(static_cast<std::size_t>(from[p]));
  MPI_Alltoallv(out.data(), count.data(), send_at.data(), MPI_DOUBLE, in.data(), recv_count.data(), from.data(), MPI_DOUBLE,
                comm_);
}

template <int Dim>
void BrickDecomposition<Dim>::exchange(GrainState<Dim>& g, std::vector<HistoryRecord>& histories) {
  const std::size_t n = g.size(), p = static_cast<std::size_t>(ranks_);
  // the first exchange: every rank holds every grain, or its share (brick_share.hpp), and
  // keeps those of its brick
  if (first_) {
    owned_.assign(n, 0);
    for (std::size_t i = 0; i < n; ++i) owned_[i] = owner_of(g.x[0][i], y_of(g, i)) == rank_;
  }
  // Each owned grain goes whole to its new owner and to every rank it is a ghost of; one
  // that stays on this rank, owned or as a ghost, stays in place (only the others travel).
  // Counted first, then packed, into one buffer in rank order.
  std::vector<std::int8_t> stays(n, -1);  // -1 leaves this rank, 1 stays owned, 0 stays a ghost
  std::vector<int> count(p, 0);
  std::unordered_map<std::int64_t, int> new_owner;
  new_owner.reserve(n);
  const auto destinations = [&](std::size_t i, auto&& visit) {  // (rank, owned there) of an owned grain other than this rank
    const double x = g.x[0][i], y = y_of(g, i);
    const int o = owner_of(x, y);
    if (o != rank_) visit(o, true);
    for (int r = 0; r < ranks_; ++r)
      if (r != o && r != rank_ && distance_to_brick(x, y, r) < reach_) visit(r, false);
    return o;
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (!owned_[i]) continue;
    const int o = destinations(i, [&](int r, bool) { count[static_cast<std::size_t>(r)] += static_cast<int>(kRecord); });
    new_owner.emplace(g.id[i], o);
    stays[i] = o == rank_ ? 1 : distance_to_brick(g.x[0][i], y_of(g, i), rank_) < reach_ ? 0 : -1;
  }
  std::vector<int> at(p + 1, 0);
  for (std::size_t r = 0; r < p; ++r) at[r + 1] = at[r] + count[r];
  out_grains_.resize(static_cast<std::size_t>(at[p]));
  for (std::size_t i = 0; i < n; ++i)
    if (owned_[i])
      destinations(i, [&](int r, bool owned) { pack(out_grains_.data() + at[static_cast<std::size_t>(r)], g, i, owned); at[static_cast<std::size_t>(r)] += static_cast<int>(kRecord); });
  // a contact's history goes to the new owners of its grains that this rank owned (a pair
  // across two ranks comes from both, with the same bits); those owned here stay
  std::vector<HistoryRecord> kept_histories;
  for (auto& o : out_histories_) o.clear();
  for (const HistoryRecord& h : histories) {
    const auto a = new_owner.find(h.a);
    const auto b = h.b >= 0 ? new_owner.find(h.b) : new_owner.end();
    const int da = a != new_owner.end() ? a->second : -1, db = b != new_owner.end() ? b->second : -1;
    const auto send = [&](int dest) {
      if (dest == rank_) { kept_histories.push_back(h); return; }
      auto& o = out_histories_[static_cast<std::size_t>(dest)];
      o.push_back(static_cast<double>(h.a));
      o.push_back(static_cast<double>(h.b));
      for (int d = 0; d < Dim; ++d) o.push_back(h.shear[d]);
    };
    if (da >= 0) send(da);
    if (db >= 0 && db != da) send(db);
  }
  std::vector<int> from;
  all_to_all(out_grains_, count, in_grains_, from);
  if (!first_)
    for (std::size_t k = 0; k < in_grains_.size(); k += kRecord) arrivals_ += in_grains_[k] != 0.0;
  first_ = false;
  std::vector<int> history_count(p);
  out_history_flat_.clear();
  for (std::size_t r = 0; r < p; ++r) {
    history_count[r] = static_cast<int>(out_histories_[r].size());
    out_history_flat_.insert(out_history_flat_.end(), out_histories_[r].begin(), out_histories_[r].end());
  }
  all_to_all(out_history_flat_, history_count, in_histories_, from);

  // the new grains in global order: those that stayed (rows of g) and those that came
  // (records), each sorted by (sort_cell, id), then merged
  const double* rec = in_grains_.data();
  const std::size_t came = in_grains_.size() / kRecord;
  std::vector<std::uint32_t> stayed;
  for (std::size_t i = 0; i < n; ++i)
    if (stays[i] >= 0) stayed.push_back(static_cast<std::uint32_t>(i));
  // (a spatial sort gives the grains new keys and leaves their order to this exchange)
  std::sort(stayed.begin(), stayed.end(),
            [&](std::uint32_t a, std::uint32_t b) { return in_global_order(g.sort_cell[a], g.id[a], g.sort_cell[b], g.id[b]); });
  std::vector<std::uint32_t> arrived(came);
  std::iota(arrived.begin(), arrived.end(), 0u);
  const auto cell = [&](std::uint32_t k) { return static_cast<std::uint64_t>(rec[k * kRecord + 2]); };
  const auto id = [&](std::uint32_t k) { return static_cast<std::int64_t>(rec[k * kRecord + 1]); };
  std::sort(arrived.begin(), arrived.end(), [&](std::uint32_t a, std::uint32_t b) { return in_global_order(cell(a), id(a), cell(b), id(b)); });
  const std::size_t m = stayed.size() + came;
  GrainState<Dim> next;
  next.resize(m);
  owned_.assign(m, 0);
  std::size_t si = 0, ai = 0;
  for (std::size_t k = 0; k < m; ++k) {
    const bool local = ai == came || (si < stayed.size() && in_global_order(g.sort_cell[stayed[si]], g.id[stayed[si]], cell(arrived[ai]), id(arrived[ai])));
    if (local) {
      const std::size_t i = stayed[si++];
      owned_[k] = stays[i] == 1;
      next.id[k] = g.id[i]; next.sort_cell[k] = g.sort_cell[i]; next.radius[k] = g.radius[i]; next.mass[k] = g.mass[i];
      next.dissipated[k] = g.dissipated[i];
      for (int d = 0; d < Dim; ++d) {
        next.x[d][k] = g.x[d][i]; next.v[d][k] = g.v[d][i]; next.f[d][k] = g.f[d][i]; next.xref[d][k] = g.xref[d][i];
        next.image[d][k] = g.image[d][i]; next.xbuild[d][k] = g.xbuild[d][i];
      }
      for (int d = 0; d < R; ++d) { next.w[d][k] = g.w[d][i]; next.t[d][k] = g.t[d][i]; }
      continue;
    }
    const double* q = rec + static_cast<std::size_t>(arrived[ai++]) * kRecord;
    owned_[k] = q[0] != 0.0;
    next.id[k] = static_cast<std::int64_t>(q[1]);
    next.sort_cell[k] = static_cast<std::uint64_t>(q[2]);
    next.radius[k] = q[3];
    next.mass[k] = q[4];
    next.dissipated[k] = q[5];
    q += 6;
    for (int d = 0; d < Dim; ++d) next.x[d][k] = q[d];
    for (int d = 0; d < Dim; ++d) next.v[d][k] = q[Dim + d];
    for (int d = 0; d < Dim; ++d) next.f[d][k] = q[2 * Dim + d];
    for (int d = 0; d < Dim; ++d) next.xref[d][k] = q[3 * Dim + d];
    for (int d = 0; d < Dim; ++d) next.image[d][k] = static_cast<std::int32_t>(q[4 * Dim + d]);
    for (int d = 0; d < Dim; ++d) next.xbuild[d][k] = q[5 * Dim + d];
    for (int d = 0; d < R; ++d) next.w[d][k] = q[6 * Dim + d];
    for (int d = 0; d < R; ++d) next.t[d][k] = q[6 * Dim + R + d];
  }
  g = std::move(next);
  histories = std::move(kept_histories);
  for (std::size_t k = 0; k < in_histories_.size() / kHistory; ++k) {
    const double* q = in_histories_.data() + k * kHistory;
    HistoryRecord h;
    h.a = static_cast<std::int64_t>(q[0]);
    h.b = static_cast<std::int64_t>(q[1]);
    for (int d = 0; d < Dim; ++d) h.shear[d] = q[2 + d];
    histories.push_back(h);
  }
  // refresh()'s plans, both ends from the same positions: the owner sends in its order, the
  // ghost's rank receives in its own, and both orders are the global one
  for (std::size_t r = 0; r < p; ++r) { send_plan_[r].clear(); recv_plan_[r].clear(); }
  for (std::size_t k = 0; k < m; ++k) {
    const double x = g.x[0][k], y = y_of(g, k);
    if (owned_[k]) {
      for (int r = 0; r < ranks_; ++r)
        if (r != rank_ && distance_to_brick(x, y, r) < reach_) send_plan_[static_cast<std::size_t>(r)].push_back(static_cast<std::uint32_t>(k));
    } else {
      recv_plan_[static_cast<std::size_t>(owner_of(x, y))].push_back(static_cast<std::uint32_t>(k));
    }
  }
}

template <int Dim>
double BrickDecomposition<Dim>::refresh(GrainState<Dim>& g) {
  const std::size_t p = static_cast<std::size_t>(ranks_);
  requests_.clear();
  for (std::size_t s = 0; s < p; ++s) {
    if (recv_plan_[s].empty()) continue;
    recv_buf_[s].resize(recv_plan_[s].size() * kGhost);
    requests_.emplace_back();
    MPI_Irecv(recv_buf_[s].data(), static_cast<int>(recv_buf_[s].size()), MPI_DOUBLE, static_cast<int>(s), 1, comm_, &requests_.back());
  }
  for (std::size_t r = 0; r < p; ++r) {
    if (send_plan_[r].empty()) continue;
    auto& b = send_buf_[r];
    b.resize(send_plan_[r].size() * kGhost);
    std::size_t at = 0;
    for (std::uint32_t i : send_plan_[r]) {
      for (int d = 0; d < Dim; ++d) b[at++] = g.x[d][i];
      for (int d = 0; d < Dim; ++d) b[at++] = g.v[d][i];
      for (int d = 0; d < R; ++d) b[at++] = g.w[d][i];
    }
    requests_.emplace_back();
    MPI_Isend(b.data(), static_cast<int>(b.size()), MPI_DOUBLE, static_cast<int>(r), 1, comm_, &requests_.back());
  }
  // the owned grains' largest displacement since the list build, as the integrator's
  // (sphere_integrator.hpp) while the messages travel
  double maxdisp2 = 0;
  for (std::size_t i = 0; i < g.size(); ++i) {
    if (!owned_[i]) continue;
    double disp2 = 0;
    for (int d = 0; d < Dim; ++d) {
      const double u = g.x[d][i] - g.xbuild[d][i];
      disp2 += u * u;
    }
    maxdisp2 = std::max(maxdisp2, disp2);
  }
  MPI_Waitall(static_cast<int>(requests_.size()), requests_.data(), MPI_STATUSES_IGNORE);
  for (std::size_t s = 0; s < p; ++s) {
    std::size_t at = 0;
    const auto& b = recv_buf_[s];
    for (std::uint32_t i : recv_plan_[s]) {
      for (int d = 0; d < Dim; ++d) g.x[d][i] = b[at++];
      for (int d = 0; d < Dim; ++d) g.v[d][i] = b[at++];
      for (int d = 0; d < R; ++d) g.w[d][i] = b[at++];
    }
  }
  return max_over_ranks(maxdisp2);
}

template <int Dim>
void BrickDecomposition<Dim>::gather_shares(std::vector<BodyShare>& shares) {
  gather_(shares, all_shares_);
  shares.swap(all_shares_);
  std::sort(shares.begin(), shares.end(),
            [](const BodyShare& a, const BodyShare& b) { return in_global_order(a.sort_cell, a.id, b.sort_cell, b.id); });
}

template <int Dim>
double BrickDecomposition<Dim>::max_over_ranks(double value) {
  double out = value;
  MPI_Allreduce(&value, &out, 1, MPI_DOUBLE, MPI_MAX, comm_);
  return out;
}

template class BrickDecomposition<2>;
template class BrickDecomposition<3>;

}  // namespace crater
