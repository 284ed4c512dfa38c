#pragma once
// Separations of two grains in a box periodic along some horizontal axes, as LAMMPS forms
// them (delx = xtmp - x[j], the ghost x[j] = x + pbc * prd): the partner's periodic image is
// worked out again wherever it is needed instead of being stored with a list entry (24 bytes
// per entry that the pair loop streamed from memory). A partner is within radsum + skin, a
// few diameters, and the box is at least three cells wide, so the separation is nowhere near
// half the box and the shift is the same for a list's whole life. The cell grid, the pair
// loop and the lane loops use the same functions on the same numbers, so that they agree to
// the bit on which entries touch.
#include <cstdint>
#include <limits>

namespace crater {

// The shift added to x_j at separation u = x_i - x_j along one axis: 0 or one box length
// (coordinates stray at most a little outside the box between sorts). T: double, or lanes
// of them (the pair kernel).
template <class T>
[[gnu::always_inline]] inline T image_shift(T u, T half, T len) {
  return u > half ? len : (u < -half ? -len : T{});
}

// |del|^2, left to right. (From the first square rather than from 0: squares are never -0,
// so 0 + s is s, bitwise.)
template <int Dim, class T>
[[gnu::always_inline]] inline T squared_length(const T* del) {
  T s = del[0] * del[0];
  for (int d = 1; d < Dim; ++d) s = s + del[d] * del[d];
  return s;
}

// Each axis's bounds of image_shift: half the box and its length along a periodic axis; an
// open axis never shifts (half infinite, length 0, and x_j + 0 is x_j).
template <int Dim>
struct MinimumImage {
  double half[Dim]{}, len[Dim]{};

  void set(const bool* periodic, const double* box_len) {
    for (int d = 0; d < Dim; ++d) {
      half[d] = periodic[d] ? 0.5 * box_len[d] : std::numeric_limits<double>::infinity();
      len[d] = periodic[d] ? box_len[d] : 0.0;
    }
  }
  double shift(int d, double u) const { return image_shift<double>(u, half[d], len[d]); }
};

// del = r_i - r_j of grains i and j in a loop that must stay vectorised, from the per-axis
// position arrays and image_shift's bounds of the two horizontal axes (the vertical, the
// last axis, is never periodic): plain pointers and values as arguments.
template <int Dim, class Index>
[[gnu::always_inline]] inline void lane_del(const double* x0, const double* x1, const double* x2, Index i, Index j, double h0,
                                            double l0, double h1, double l1, double* del) {
  del[0] = x0[i] - (x0[j] + image_shift(x0[i] - x0[j], h0, l0));
  if constexpr (Dim == 3) {
    del[1] = x1[i] - (x1[j] + image_shift(x1[i] - x1[j], h1, l1));
    del[2] = x2[i] - x2[j];
  } else {
    (void)x2; (void)h1; (void)l1;
    del[1] = x1[i] - x1[j];
  }
}

}  // namespace crater
