#pragma once
// MPI domain decomposition of the grains into slabs along x (grain_halo.hpp has what the
// engine asks of it). Rank r owns the grains whose x (wrapped into a periodic box) lies in
// [lo + r L / P, lo + (r + 1) L / P) at the last list build, and holds as ghosts every other
// grain within `reach` (2 r_max + skin, m: every grain a list entry of its own can name) of
// that slab. Ownership changes only at list builds, where each rank sends each of its owned
// grains, whole, to its new owner and to every rank it is a ghost of, with the histories of
// its contacts (as LAMMPS's fix neigh/history moves them in pack_exchange); between builds
// the owners send the ghosts' positions, velocities and spins once a step.
//
// The engine evaluates on each rank every contact of an owned grain with the same numbers
// and in the same order as on one rank (the grain order is global, grain_halo.hpp), and the
// intruder's force is summed over every rank's shares in that order, so a run over any
// number of ranks is bitwise the run on one (tests/mpi/slab_decomposition_test.cpp).
#include <mpi.h>

#include <cstdint>
#include <vector>

#include "sim/grain_halo.hpp"
#include "sim/mpi_all_gather.hpp"
#include "sim/slab_geometry.hpp"

namespace crater {

template <int Dim>
class SlabDecomposition final : public GrainHalo<Dim> {
 public:
  // comm: the run's ranks; [lo, hi) the box along x (m), periodic or not; reach in m.
  SlabDecomposition(MPI_Comm comm, double lo, double hi, bool periodic, double reach);

  const std::vector<std::uint8_t>& owned() const override { return owned_; }
  void exchange(GrainState<Dim>& g, std::vector<HistoryRecord>& histories) override;
  double refresh(GrainState<Dim>& g) override;
  void gather_shares(std::vector<BodyShare>& shares) override;
  double max_over_ranks(double value) override;
  bool counts_body() const override { return rank_ == 0; }

  int rank() const { return rank_; }
  int ranks() const { return ranks_; }
  // The rank owning a grain at x (m), and the distance (m) from x to rank r's slab.
  int owner_of(double x) const { return slabs_.owner_of(x); }
  double distance_to_slab(double x, int r) const { return slabs_.distance_to_slab(x, r); }
  std::size_t ghost_count() const;
  // grains that came to this rank from another one's ownership, over all exchanges
  std::int64_t arrivals() const { return arrivals_; }

 private:
  static constexpr int R = Dim == 2 ? 1 : 3;
  // a grain on the wire: role (1 owned by the receiver, 0 a ghost), id, sort_cell, radius,
  // mass, dissipated, x, v, f, xref, image, xbuild, spin, torque
  static constexpr std::size_t kRecord = 6 + 6 * Dim + 2 * R;
  static constexpr std::size_t kHistory = 2 + Dim;
  static constexpr std::size_t kGhost = 2 * Dim + R;  // refresh(): x, v, spin

  // grain i's record at out (kRecord values)
  void pack(double* out, const GrainState<Dim>& g, std::size_t i, bool owned) const;
  // MPI_Alltoallv of `out`, count[r] values for rank r in rank order; returns the received
  // values, concatenated, with each source's offset in `from`
  void all_to_all(const std::vector<double>& out, const std::vector<int>& count, std::vector<double>& in, std::vector<int>& from);

  MPI_Comm comm_;
  int rank_ = 0, ranks_ = 1;
  SlabGeometry slabs_;
  double reach_;
  std::vector<std::uint8_t> owned_;
  std::int64_t arrivals_ = 0;
  bool first_ = true;
  // refresh(): per rank, the owned grains it holds as ghosts (local indices, in order), and
  // this rank's ghosts that rank owns
  std::vector<std::vector<std::uint32_t>> send_plan_, recv_plan_;
  std::vector<std::vector<double>> send_buf_, recv_buf_;
  std::vector<MPI_Request> requests_;
  std::vector<double> out_grains_, out_history_flat_;  // exchange(): what travels, in rank order
  std::vector<std::vector<double>> out_histories_;
  std::vector<double> in_grains_, in_histories_;
  AllGather gather_;                     // gather_shares()
  std::vector<BodyShare> all_shares_;
};

}  // namespace crater
