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
template <class Pack>
void BrickDecomposition<Dim>::pack_by_rank(const std::vector<Send>& sends, std::size_t record, std::vector<int>& count,
                                           std::vector<double>& out, const Pack& pack) const {
  const std::size_t p = static_cast<std::size_t>(ranks_);
  count.assign(p, 0);
  for (const Send& s : sends) count[static_cast<std::size_t>(s.rank)] += static_cast<int>(record);
  std::vector<std::size_t> at(p + 1, 0);
  for (std::size_t r = 0; r < p; ++r) at[r + 1] = at[r] + static_cast<std::size_t>(count[r]);
  out.resize(at[p]);
  for (const Send& s : sends) {
    pack(s, out.data() + at[static_cast<std::size_t>(s.rank)]);
    at[static_cast<std::size_t>(s.rank)] += record;
  }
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
  std::vector<std::int8_t> stays(n, -1);  // -1 leaves this rank, 1 stays owned, 0 stays a ghost
  std::unordered_map<std::int64_t, int> new_owner;
  new_owner.reserve(n);
  grain_sends_.clear();
  for (std::size_t i = 0; i < n; ++i) {
    if (!owned_[i]) continue;
    const double x = g.x[0][i], y = y_of(g, i);
    const int o = owner_of(x, y);
    const auto item = static_cast<std::uint32_t>(i);
    if (o != rank_) grain_sends_.push_back({item, o, true});
    bool near = false;  // (this rank's brick within reach: a ghost here if it leaves)
    bricks_.for_each_brick_within(x, y, reach_, [&](int r) {
      if (r == rank_) near = true;
      else if (r != o) grain_sends_.push_back({item, r, false});
    });
    new_owner.emplace(g.id[i], o);
    stays[i] = o == rank_ ? 1 : near ? 0 : -1;
  }
  std::vector<int> count, history_count;
  pack_by_rank(grain_sends_, kRecord, count, out_grains_, [&](const Send& s, double* out) { pack(out, g, s.item, s.owned); });
  // a contact's history goes to the new owners of its grains that this rank owned (a pair
  // across two ranks comes from both, with the same bits); those owned here stay
  std::vector<HistoryRecord> kept_histories;
  history_sends_.clear();
  for (std::size_t k = 0; k < histories.size(); ++k) {
    const HistoryRecord& h = histories[k];
    const auto a = new_owner.find(h.a);
    const auto b = h.b >= 0 ? new_owner.find(h.b) : new_owner.end();
    const int da = a != new_owner.end() ? a->second : -1, db = b != new_owner.end() ? b->second : -1;
    for (const int dest : {da, db != da ? db : -1}) {
      if (dest == rank_) kept_histories.push_back(h);
      else if (dest >= 0) history_sends_.push_back({static_cast<std::uint32_t>(k), dest, false});
    }
  }
  pack_by_rank(history_sends_, kHistory, history_count, out_histories_, [&](const Send& s, double* out) {
    const HistoryRecord& h = histories[s.item];
    out[0] = static_cast<double>(h.a);
    out[1] = static_cast<double>(h.b);
    for (int d = 0; d < Dim; ++d) out[2 + d] = h.shear[d];
  });
  std::vector<int> from;
  all_to_all(out_grains_, count, in_grains_, from);
  if (!first_)
    for (std::size_t k = 0; k < in_grains_.size(); k += kRecord) arrivals_ += in_grains_[k] != 0.0;
  first_ = false;
  all_to_all(out_histories_, history_count, in_histories_, from);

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
      next.copy_row(k, g, i);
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
    const auto item = static_cast<std::uint32_t>(k);
    if (owned_[k])
      bricks_.for_each_brick_within(x, y, reach_, [&](int r) {
        if (r != rank_) send_plan_[static_cast<std::size_t>(r)].push_back(item);
      });
    else
      recv_plan_[static_cast<std::size_t>(owner_of(x, y))].push_back(item);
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
