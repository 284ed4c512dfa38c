#pragma once
// The part of a run's particles one rank of a brick decomposition starts with
// (brick_decomposition.hpp): the grains within `reach` (m) of its brick, the ones it will own
// and the ones it will hold as ghosts, and the intruder, which every rank holds. A rank
// builds (and sets up) or restores its engine from its share alone, so no rank ever holds the
// engine of the whole run: every contact of a grain it owns is among its share, so its
// forces and the histories of its contacts are those of the whole run, and the first
// exchange of the decomposition sorts out who owns what.
#include <cstdint>
#include <vector>

#include "sim/checkpoint_state.hpp"
#include "sim/particle_init.hpp"
#include "sim/brick_geometry.hpp"

namespace crater {

// The largest grain radius (m) of a bed or a state (0 without grains).
double max_grain_radius(const ParticleInit& bed);
double max_grain_radius(const CheckpointState& state);

class BrickShare {
 public:
  BrickShare(const BrickGeometry& bricks, int rank, double reach) : bricks_(bricks), rank_(rank), reach_(reach) {}

  // Whether a grain at (x, y) (m; y ignored in 2D, where the bricks are slabs along x) is in the share.
  bool holds(double x, double y) const { return bricks_.distance_to_brick(x, y, rank_) < reach_; }
  void keep(ParticleInit& bed) const;
  // Also the grains' keys in the whole run's order (sort_cell: their places in it, if the
  // state does not hold them), which the share's own places would not be.
  void keep(CheckpointState& state) const;

 private:
  BrickGeometry bricks_;
  int rank_;
  double reach_;
};

}  // namespace crater
