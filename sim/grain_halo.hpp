#pragma once
// What the engine sees of a domain decomposition (brick_decomposition.hpp): each rank keeps
// the grains it owns and, as ghosts, copies of the other ranks' grains within reach of its
// own, so that every contact of an owned grain is evaluated on its rank exactly as in a run
// on one rank. The engine calls the halo at three points: every list build (grains move to
// their new owners with their contact histories and the ghosts are chosen again), every step
// after the drift (the ghosts' positions, velocities and spins from their owners), and every
// force evaluation with an intruder (its contact forces summed over all ranks).
//
// Order: a rank's grains are kept in the engine's global order, by (sort_cell, id) (the
// spatial sort's cell at the last sort, then the id), so that any rank's list rows, sorted
// by partner, and every grain's sum over its entries run in the order of a run on one rank.
#include <cstdint>
#include <vector>

#include "sim/grain_state.hpp"

namespace crater {

// The global order: by sort cell, then by id.
inline bool in_global_order(std::uint64_t cell_a, std::int64_t id_a, std::uint64_t cell_b, std::int64_t id_b) {
  return cell_a != cell_b ? cell_a < cell_b : id_a < id_b;
}

// A contact's shear history (m, seen from grain a) as it travels with its grains; b is the
// partner grain's id, -2 - wall for a wall, or the intruder's id.
struct HistoryRecord {
  std::int64_t a = 0, b = 0;
  double shear[3] = {0, 0, 0};
};

// One grain's contact with the intruder or the bottom wall: its force on the grain (N) and
// torque factor (N, times -radius on each body), with the grain's place in the global order.
struct BodyShare {
  std::uint64_t sort_cell = 0;
  std::int64_t id = 0;
  double f[3] = {0, 0, 0};
  double tor[3] = {0, 0, 0};
};

class GrainHaloBase {
 public:
  virtual ~GrainHaloBase() = default;
};

template <int Dim>
class GrainHalo : public GrainHaloBase {
 public:
  // 1 for each grain of the engine's order that this rank integrates, 0 for a ghost.
  virtual const std::vector<std::uint8_t>& owned() const = 0;
  // At a list build. `g`: the rank's grains (owned and ghosts) and `histories`: every contact
  // history they carry. Returns in `g` the rank's new grains in global order and in
  // `histories` the histories of the contacts of its new owned grains.
  virtual void exchange(GrainState<Dim>& g, std::vector<HistoryRecord>& histories) = 0;
  // After each drift: the ghosts' x, v and spin from their owners. Returns the largest
  // |x - xbuild|^2 of any rank's owned grain (m^2), as the integrator works it out.
  virtual double refresh(GrainState<Dim>& g) = 0;
  // Every rank's shares of the intruder's (or the wall's) contact forces, in global order
  // (replaces `shares`).
  virtual void gather_shares(std::vector<BodyShare>& shares) = 0;
  virtual double max_over_ranks(double value) = 0;
  // Whether this rank counts the intruder's own terms in sums over ranks (one rank does).
  virtual bool counts_body() const = 0;
};

}  // namespace crater
