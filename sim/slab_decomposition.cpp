#include "sim/slab_decomposition.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace crater {

template <int Dim>
SlabDecomposition<Dim>::SlabDecomposition(MPI_Comm comm, double lo, double hi, bool periodic, double reach)
    : comm_(comm), lo_(lo), hi_(hi), len_(hi - lo), periodic_(periodic), reach_(reach), gather_(comm) {
  MPI_Comm_rank(comm_, &rank_);
  MPI_Comm_size(comm_, &ranks_);
  if (!(len_ > 0) || !(reach_ > 0)) throw std::invalid_argument("slab decomposition: the box and the reach must be positive");
  send_plan_.resize(static_cast<std::size_t>(ranks_));
  recv_plan_.resize(static_cast<std::size_t>(ranks_));
  send_buf_.resize(static_cast<std::size_t>(ranks_));
  recv_buf_.resize(static_cast<std::size_t>(ranks_));
  out_grains_.resize(static_cast<std::size_t>(ranks_));
  out_histories_.resize(static_cast<std::size_t>(ranks_));
}

template <int Dim>
double SlabDecomposition<Dim>::wrapped(double x) const {
  if (!periodic_) return std::clamp(x, lo_, hi_);
  if (x >= lo_ && x < hi_) return x;
  double u = x - len_ * std::floor((x - lo_) / len_);
  return u >= hi_ ? lo_ : u;
}

template <int Dim>
int SlabDecomposition<Dim>::owner_of(double x) const {
  const double u = wrapped(x);
  const int r = static_cast<int>((u - lo_) / len_ * ranks_);
  return std::clamp(r, 0, ranks_ - 1);
}

template <int Dim>
double SlabDecomposition<Dim>::distance_to_slab(double x, int r) const {
  const double a = lo_ + len_ * r / ranks_, b = r + 1 == ranks_ ? hi_ : lo_ + len_ * (r + 1) / ranks_;
  const double u = wrapped(x);
  if (u >= a && u < b) return 0.0;
  if (!periodic_) return u < a ? a - u : u - b;
  const double left = u < a ? a - u : a + len_ - u;   // from u up to the slab's start
  const double right = u >= b ? u - b : u + len_ - b;  // from the slab's end up to u
  return std::min(left, right);
}

template <int Dim>
std::size_t SlabDecomposition<Dim>::ghost_count() const {
  return owned_.size() - static_cast<std::size_t>(std::count(owned_.begin(), owned_.end(), std::uint8_t{1}));
}

template <int Dim>
void SlabDecomposition<Dim>::pack(std::vector<double>& out, const GrainState<Dim>& g, std::size_t i, bool owned) const {
  out.push_back(owned ? 1.0 : 0.0);
  out.push_back(static_cast<double>(g.id[i]));
  out.push_back(static_cast<double>(g.sort_cell[i]));
  out.push_back(g.radius[i]);
  out.push_back(g.mass[i]);
  out.push_back(g.dissipated[i]);
  for (int d = 0; d < Dim; ++d) out.push_back(g.x[d][i]);
  for (int d = 0; d < Dim; ++d) out.push_back(g.v[d][i]);
  for (int d = 0; d < Dim; ++d) out.push_back(g.f[d][i]);
  for (int d = 0; d < Dim; ++d) out.push_back(g.xref[d][i]);
  for (int d = 0; d < Dim; ++d) out.push_back(static_cast<double>(g.image[d][i]));
  for (int d = 0; d < Dim; ++d) out.push_back(g.xbuild[d][i]);
  for (int d = 0; d < R; ++d) out.push_back(g.w[d][i]);
  for (int d = 0; d < R; ++d) out.push_back(g.t[d][i]);
}

template <int Dim>
void SlabDecomposition<Dim>::all_to_all(const std::vector<std::vector<double>>& out, std::vector<double>& in,
                                        std::vector<int>& from) {
  const std::size_t p = static_cast<std::size_t>(ranks_);
  std::vector<int> send_count(p), recv_count(p), send_at(p, 0);
  for (std::size_t r = 0; r < p; ++r) {
    if (out[r].size() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
      throw std::runtime_error("slab decomposition: more than 2^31 values for one rank in one exchange");
    send_count[r] = static_cast<int>(out[r].size());
  }
  MPI_Alltoall(send_count.data(), 1, MPI_INT, recv_count.data(), 1, MPI_INT, comm_);
  std::vector<double> flat;
  for (std::size_t r = 0; r < p; ++r) {
    send_at[r] = static_cast<int>(flat.size());
    flat.insert(flat.end(), out[r].begin(), out[r].end());
  }
  from.assign(p + 1, 0);
  for (std::size_t r = 0; r < p; ++r) from[r + 1] = from[r] + recv_count[r];
  in.resize(static_cast<std::size_t>(from[p]));
  MPI_Alltoallv(flat.data(), send_count.data(), send_at.data(), MPI_DOUBLE, in.data(), recv_count.data(), from.data(),
                MPI_DOUBLE, comm_);
}

template <int Dim>
void SlabDecomposition<Dim>::exchange(GrainState<Dim>& g, std::vector<HistoryRecord>& histories) {
  const std::size_t n = g.size(), p = static_cast<std::size_t>(ranks_);
  // the first exchange: every rank holds every grain and keeps those of its slab
  if (first_) {
    owned_.assign(n, 0);
    for (std::size_t i = 0; i < n; ++i) owned_[i] = owner_of(g.x[0][i]) == rank_;
  }
  for (auto& o : out_grains_) o.clear();
  for (auto& o : out_histories_) o.clear();
  std::unordered_map<std::int64_t, int> new_owner;
  new_owner.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!owned_[i]) continue;
    const double x = g.x[0][i];
    const int o = owner_of(x);
    new_owner.emplace(g.id[i], o);
    pack(out_grains_[static_cast<std::size_t>(o)], g, i, true);
    for (int r = 0; r < ranks_; ++r)
      if (r != o && distance_to_slab(x, r) < reach_) pack(out_grains_[static_cast<std::size_t>(r)], g, i, false);
  }
  // a contact's history goes to the new owners of its grains that this rank owned (a pair
  // across two ranks comes from both, with the same bits)
  for (const HistoryRecord& h : histories) {
    const auto a = new_owner.find(h.a);
    const auto b = h.b >= 0 ? new_owner.find(h.b) : new_owner.end();
    const int da = a != new_owner.end() ? a->second : -1, db = b != new_owner.end() ? b->second : -1;
    const auto send = [&](int dest) {
      auto& o = out_histories_[static_cast<std::size_t>(dest)];
      o.push_back(static_cast<double>(h.a));
      o.push_back(static_cast<double>(h.b));
      for (int d = 0; d < Dim; ++d) o.push_back(h.shear[d]);
    };
    if (da >= 0) send(da);
    if (db >= 0 && db != da) send(db);
  }
  std::vector<int> from;
  all_to_all(out_grains_, in_grains_, from);
  if (!first_)
    for (int s = 0; s < ranks_; ++s)
      if (s != rank_)
        for (int k = from[static_cast<std::size_t>(s)]; k < from[static_cast<std::size_t>(s) + 1]; k += static_cast<int>(kRecord))
          arrivals_ += in_grains_[static_cast<std::size_t>(k)] != 0.0;
  first_ = false;
  all_to_all(out_histories_, in_histories_, from);

  // the new grains, in global order
  const std::size_t m = in_grains_.size() / kRecord;
  std::vector<std::uint32_t> order(m);
  std::iota(order.begin(), order.end(), 0u);
  const double* rec = in_grains_.data();
  const auto cell = [&](std::uint32_t k) { return static_cast<std::uint64_t>(rec[k * kRecord + 2]); };
  const auto id = [&](std::uint32_t k) { return static_cast<std::int64_t>(rec[k * kRecord + 1]); };
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return in_global_order(cell(a), id(a), cell(b), id(b)); });
  g.resize(m);
  owned_.assign(m, 0);
  for (std::size_t k = 0; k < m; ++k) {
    const double* q = rec + static_cast<std::size_t>(order[k]) * kRecord;
    owned_[k] = q[0] != 0.0;
    g.id[k] = static_cast<std::int64_t>(q[1]);
    g.sort_cell[k] = static_cast<std::uint64_t>(q[2]);
    g.radius[k] = q[3];
    g.mass[k] = q[4];
    g.dissipated[k] = q[5];
    q += 6;
    for (int d = 0; d < Dim; ++d) g.x[d][k] = q[d];
    for (int d = 0; d < Dim; ++d) g.v[d][k] = q[Dim + d];
    for (int d = 0; d < Dim; ++d) g.f[d][k] = q[2 * Dim + d];
    for (int d = 0; d < Dim; ++d) g.xref[d][k] = q[3 * Dim + d];
    for (int d = 0; d < Dim; ++d) g.image[d][k] = static_cast<std::int32_t>(q[4 * Dim + d]);
    for (int d = 0; d < Dim; ++d) g.xbuild[d][k] = q[5 * Dim + d];
    for (int d = 0; d < R; ++d) g.w[d][k] = q[6 * Dim + d];
    for (int d = 0; d < R; ++d) g.t[d][k] = q[6 * Dim + R + d];
  }
  histories.resize(in_histories_.size() / kHistory);
  for (std::size_t k = 0; k < histories.size(); ++k) {
    const double* q = in_histories_.data() + k * kHistory;
    histories[k].a = static_cast<std::int64_t>(q[0]);
    histories[k].b = static_cast<std::int64_t>(q[1]);
    for (int d = 0; d < Dim; ++d) histories[k].shear[d] = q[2 + d];
  }
  // refresh()'s plans, both ends from the same positions: the owner sends in its order, the
  // ghost's rank receives in its own, and both orders are the global one
  for (std::size_t r = 0; r < p; ++r) { send_plan_[r].clear(); recv_plan_[r].clear(); }
  for (std::size_t k = 0; k < m; ++k) {
    const double x = g.x[0][k];
    if (owned_[k]) {
      for (int r = 0; r < ranks_; ++r)
        if (r != rank_ && distance_to_slab(x, r) < reach_) send_plan_[static_cast<std::size_t>(r)].push_back(static_cast<std::uint32_t>(k));
    } else {
      recv_plan_[static_cast<std::size_t>(owner_of(x))].push_back(static_cast<std::uint32_t>(k));
    }
  }
}

template <int Dim>
double SlabDecomposition<Dim>::refresh(GrainState<Dim>& g) {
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
void SlabDecomposition<Dim>::gather_shares(std::vector<BodyShare>& shares) {
  gather_(shares, all_shares_);
  shares.swap(all_shares_);
  std::sort(shares.begin(), shares.end(),
            [](const BodyShare& a, const BodyShare& b) { return in_global_order(a.sort_cell, a.id, b.sort_cell, b.id); });
}

template <int Dim>
double SlabDecomposition<Dim>::max_over_ranks(double value) {
  double out = value;
  MPI_Allreduce(&value, &out, 1, MPI_DOUBLE, MPI_MAX, comm_);
  return out;
}

template class SlabDecomposition<2>;
template class SlabDecomposition<3>;

}  // namespace crater
