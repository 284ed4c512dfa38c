#pragma once
// The grains' state, structure of arrays: one contiguous array per component, so that the
// integration and the pair loop stream them and vectorise (docs/engine.md). Index i is the
// engine's current order, cell order after each spatial sort; `id` maps back to the input.
// The engine owns one; the pair list, the history and the integrator read and write it.
#include <array>
#include <cstdint>
#include <vector>

namespace crater {

template <int Dim>
struct GrainState {
  static constexpr int R = Dim == 2 ? 1 : 3;  // spin components: z in 2D

  std::array<std::vector<double>, Dim> x, v, f;  // position (m), velocity (m/s), force (N)
  std::array<std::vector<double>, Dim> xbuild;   // position at the last list build (m)
  std::array<std::vector<double>, Dim> xref;     // reference for displacements (m, unwrapped)
  std::array<std::vector<std::int32_t>, Dim> image;  // periodic images crossed per axis
  std::array<std::vector<double>, R> w, t;       // spin (rad/s), torque (N m)
  std::vector<double> radius, mass;              // m, kg
  std::vector<double> dissipated;                // J dissipated in the grain's contacts (ledger map)
  std::vector<std::int64_t> id;
  // the grain's cell in the spatial sort's grid at the last sort: with the id, its place in
  // the engine's order (sorted by (sort_cell, id)), the same on every rank of a decomposed run
  std::vector<std::uint64_t> sort_cell;

  std::size_t size() const { return radius.size(); }

  // n grains, every value zero.
  void resize(std::size_t n) {
    for (int d = 0; d < Dim; ++d) {
      x[d].assign(n, 0); v[d].assign(n, 0); f[d].assign(n, 0); xbuild[d].assign(n, 0); xref[d].assign(n, 0);
      image[d].assign(n, 0);
    }
    for (int d = 0; d < R; ++d) { w[d].assign(n, 0); t[d].assign(n, 0); }
    radius.assign(n, 0); mass.assign(n, 0); id.assign(n, 0); dissipated.assign(n, 0); sort_cell.assign(n, 0);
  }

  // Grain k of this state becomes grain i of `from`, every array with it (xbuild too).
  void copy_row(std::size_t k, const GrainState& from, std::size_t i) {
    for (int d = 0; d < Dim; ++d) {
      x[d][k] = from.x[d][i]; v[d][k] = from.v[d][i]; f[d][k] = from.f[d][i]; xbuild[d][k] = from.xbuild[d][i];
      xref[d][k] = from.xref[d][i]; image[d][k] = from.image[d][i];
    }
    for (int d = 0; d < R; ++d) { w[d][k] = from.w[d][i]; t[d][k] = from.t[d][i]; }
    radius[k] = from.radius[i]; mass[k] = from.mass[i]; dissipated[k] = from.dissipated[i]; id[k] = from.id[i];
    sort_cell[k] = from.sort_cell[i];
  }

  // Grain k of the new order is grain order[k] of the old. xbuild is left as it is: a new
  // order means new lists, which set it.
  void permute(const std::vector<std::uint32_t>& order) {
    auto perm = [&](auto& arr) {
      using T = typename std::decay_t<decltype(arr)>::value_type;
      std::vector<T> tmp(arr.size());
      for (std::size_t k = 0; k < order.size(); ++k) tmp[k] = arr[order[k]];
      arr.swap(tmp);
    };
    for (int d = 0; d < Dim; ++d) { perm(x[d]); perm(v[d]); perm(f[d]); perm(xref[d]); perm(image[d]); }
    for (int d = 0; d < R; ++d) { perm(w[d]); perm(t[d]); }
    perm(radius); perm(mass); perm(id); perm(dissipated); perm(sort_cell);
  }
};

}  // namespace crater
