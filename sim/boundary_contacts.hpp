#pragma once
// The grains' contacts with a boundary, the bottom wall or the intruder: one entry per grain
// within reach, listed at each rebuild of the grain lists, as structure of arrays, each
// touching contact's shear history carried through the rebuilds by grain id. The engine
// owns one for the walls and one for the intruder; each lists its own contacts from the
// grain state (build), the engine's force loops fill `out` and the gather adds it to the
// grains.
#include <cmath>
#include <cstdint>
#include <vector>

#include "sim/grain_state.hpp"
#include "sim/pair_history_table.hpp"

namespace crater {

template <int Dim>
struct BoundaryContacts {
  static constexpr int R = Dim == 2 ? 1 : 3;
  // A contact's result: force on the grain (N), torque factor (N, times -radius on the grain).
  struct Result {
    double f[Dim];
    double tor[R];
  };
  std::vector<std::uint32_t> grain;               // the grain of each entry (engine order)
  std::vector<std::uint8_t> touching, sliding;    // in contact; at the Coulomb limit
  std::vector<double> shear;                      // shear spring per entry (m; the history's size each)
  std::vector<Result> out;
  std::vector<double> fd;                         // ledger: the dashpot forces, 3 Dim per entry (N)
  std::size_t size() const { return grain.size(); }

  // The per-entry state of a new list of `grain`: open, no result, no dashpot forces yet.
  void reset_entries(bool ledger) {
    const std::size_t m = grain.size();
    touching.assign(m, 0);
    sliding.assign(m, 0);
    out.resize(m);
    if (ledger) fd.assign(m * 3 * Dim, 0.0);
  }
};

// Walls: which wall each entry touches: 0 the bottom, 1 + 2 d and 2 + 2 d the low and high
// side walls of a horizontal axis d that is not periodic.
template <int Dim>
struct WallContacts : BoundaryContacts<Dim> {
  static constexpr int V = Dim - 1;  // vertical axis
  std::vector<int> wall;

  // Lists the first n grains within their radius + skin (m) of a wall of the box [lo, hi]:
  // the bottom, and the side walls of the axes that are not periodic. A touching contact's
  // shear history (H components: 0 without friction) is found in `history` by the grain's
  // id and the wall's, -2 - wall.
  template <int H>
  void build(const GrainState<Dim>& g, std::size_t n, double skin, const double* lo, const double* hi, const bool* periodic,
             bool ledger, const PairHistoryTable<Dim>& history) {
    this->grain.clear();
    wall.clear();
    auto add = [&](std::size_t i, int w) {
      this->grain.push_back(static_cast<std::uint32_t>(i));
      wall.push_back(w);
    };
    for (std::size_t i = 0; i < n; ++i) {
      const double reach = g.radius[i] + skin;
      if (g.x[V][i] - lo[V] < reach) add(i, 0);
      for (int d = 0; d < V; ++d) {
        if (periodic[d]) continue;
        if (g.x[d][i] - lo[d] < reach) add(i, 1 + 2 * d);
        if (hi[d] - g.x[d][i] < reach) add(i, 2 + 2 * d);
      }
    }
    this->reset_entries(ledger);
    if constexpr (H > 0) {
      const std::size_t m = this->grain.size();
      this->shear.assign(m * H, 0.0);
      for (std::size_t e = 0; e < m; ++e)
        if (history.get(g.id[this->grain[e]], -2 - wall[e], &this->shear[e * H])) this->touching[e] = 1;
    }
  }
};

// The intruder: each entry's grain id (its history's key) and the periodic image of the
// intruder it meets (per axis, in box lengths).
template <int Dim>
struct IntruderContacts : BoundaryContacts<Dim> {
  std::vector<std::int64_t> grain_id;
  std::vector<std::int8_t> shift;

  // Lists the first n grains within their radius + the intruder's radius + skin (m) of the
  // intruder at x (m) or of its periodic images (box edges len along the periodic axes),
  // keeping the shear history (H components: 0 without friction) of every contact of the
  // list before that touches again; `id` is the intruder's.
  template <int H>
  void build(const GrainState<Dim>& g, std::size_t n, const double* x, double radius, std::int64_t id, double skin,
             const bool* periodic, const double* len, bool ledger) {
    if constexpr (H > 0) {
      PairHistoryTable<Dim> kept;
      kept.clear_and_reserve(this->grain.size());
      for (std::size_t e = 0; e < this->grain.size(); ++e)
        if (this->touching[e]) kept.put(grain_id[e], id, &this->shear[e * H]);
      list(g, n, x, radius, skin, periodic, len, ledger);
      this->shear.assign(this->grain.size() * H, 0.0);
      for (std::size_t e = 0; e < this->grain.size(); ++e)
        if (kept.get(g.id[this->grain[e]], id, &this->shear[e * H])) this->touching[e] = 1;
    } else {
      list(g, n, x, radius, skin, periodic, len, ledger);
    }
  }

 private:
  void list(const GrainState<Dim>& g, std::size_t n, const double* x, double radius, double skin, const bool* periodic,
            const double* len, bool ledger) {
    this->grain.clear();
    shift.clear();
    grain_id.clear();
    for (std::size_t i = 0; i < n; ++i) {
      double rsq = 0;
      std::int8_t sh[Dim];
      for (int d = 0; d < Dim; ++d) {
        double del = g.x[d][i] - x[d];
        sh[d] = 0;
        if (periodic[d]) {
          double k2 = std::nearbyint(del / len[d]);
          sh[d] = static_cast<std::int8_t>(k2);
          del = g.x[d][i] - (x[d] + k2 * len[d]);
        }
        rsq += del * del;
      }
      const double cut = g.radius[i] + radius + skin;
      if (rsq < cut * cut) {
        this->grain.push_back(static_cast<std::uint32_t>(i));
        grain_id.push_back(g.id[i]);
        for (int d = 0; d < Dim; ++d) shift.push_back(sh[d]);
      }
    }
    this->reset_entries(ledger);
  }
};

}  // namespace crater
