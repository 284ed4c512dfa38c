#pragma once
// MPI domain decomposition of the grains into bricks over the horizontal axes (slabs along x
// in 2D; brick_geometry.hpp; grain_halo.hpp has what the engine asks of it). Rank r owns the
// grains whose horizontal position (wrapped into a periodic box) lies in its brick at the last
// list build, and holds as ghosts every other grain within `reach` (2 r_max + skin, m: every
// grain a list entry of its own can name) of that brick. Ownership changes only at list
// builds, where each rank sends each of its owned grains that leaves it, whole, to its new
// owner and to every other rank it is a ghost of, with the histories of its contacts (as
// LAMMPS's fix neigh/history moves them in pack_exchange); between builds the owners send the
// ghosts' positions, velocities and spins once a step.
//
// The engine evaluates on each rank every contact of an owned grain with the same numbers
// and in the same order as on one rank (the grain order is global, grain_halo.hpp), and the
// intruder's force is summed over every rank's shares in that order, so a run over any
// number of ranks is bitwise the run on one (tests/mpi/brick_decomposition_test.cpp).
#include <mpi.h>

#include <cstdint>
#include <vector>

#include "sim/grain_halo.hpp"
#include "sim/mpi_all_gather.hpp"
#include "sim/brick_geometry.hpp"

namespace crater {

template <int Dim>
class BrickDecomposition final : public GrainHalo<Dim> {
 public:
  // comm: the run's ranks, as many as `bricks` has; reach in m.
  BrickDecomposition(MPI_Comm comm, const BrickGeometry& bricks, double reach);

  const std::vector<std::uint8_t>& owned() const override { return owned_; }
  void exchange(GrainState<Dim>& g, std::vector<HistoryRecord>& histories) override;
  double refresh(GrainState<Dim>& g) override;
  void gather_shares(std::vector<BodyShare>& shares) override;
  double max_over_ranks(double value) override;
  bool counts_body() const override { return rank_ == 0; }

  int rank() const { return rank_; }
  int ranks() const { return ranks_; }
  // The rank owning a grain at (x, y) (m; y ignored in 2D), and the distance (m) from it to
  // rank r's brick.
  int owner_of(double x, double y) const { return bricks_.owner_of(x, y); }
  double distance_to_brick(double x, double y, int r) const { return bricks_.distance_to_brick(x, y, r); }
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

  // grain i's horizontal coordinate across x (y in 3D; in 2D, where y is the vertical, 0)
  static double y_of(const GrainState<Dim>& g, std::size_t i) { return Dim == 3 ? g.x[1][i] : 0.0; }
  // grain i's record at out (kRecord values)
  void pack(double* out, const GrainState<Dim>& g, std::size_t i, bool owned) const;
  // an item (a grain, a history) for a rank, as a ghost or owned there
  struct Send {
    std::uint32_t item;
    int rank;
    bool owned;
  };
  // `out`: every item of `sends` packed (pack(send, at): `record` values), the items for each
  // rank together in rank order and in the order of `sends`; count[r] values for rank r
  template <class Pack>
  void pack_by_rank(const std::vector<Send>& sends, std::size_t record, std::vector<int>& count, std::vector<double>& out,
                    const Pack& pack) const;
  // MPI_Alltoallv of `out`, count[r] values for rank r in rank order; returns the received
  // values, concatenated, with each source's offset in `from`
  void all_to_all(const std::vector<double>& out, const std::vector<int>& count, std::vector<double>& in, std::vector<int>& from);

  MPI_Comm comm_;
  int rank_ = 0, ranks_ = 1;
  BrickGeometry bricks_;
  double reach_;
  std::vector<std::uint8_t> owned_;
  std::int64_t arrivals_ = 0;
  bool first_ = true;
  // refresh(): per rank, the owned grains it holds as ghosts (local indices, in order), and
  // this rank's ghosts that rank owns
  std::vector<std::vector<std::uint32_t>> send_plan_, recv_plan_;
  std::vector<std::vector<double>> send_buf_, recv_buf_;
  std::vector<MPI_Request> requests_;
  std::vector<Send> grain_sends_, history_sends_;   // exchange(): what travels where
  std::vector<double> out_grains_, out_histories_;  // ... packed, in rank order
  std::vector<double> in_grains_, in_histories_;
  AllGather gather_;                     // gather_shares()
  std::vector<BodyShare> all_shares_;
};

}  // namespace crater
