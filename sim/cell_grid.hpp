#pragma once
// The neighbour search's cell grid (docs/engine.md, "Data layout and neighbour search"): the
// box cut into cells of edge at least 2 r_max + skin, the grains binned into them in grain
// order at each list build, and the scan that lists grain i's partners j > i within
// radsum + skin. A second, coarser grid (a run's skin) gives each grain its key for the
// spatial sort. The engine's pair list rebins it at each build (engine_impl.hpp); the grid
// reads the grain state and owns only its cells.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "sim/grain_state.hpp"
#include "sim/minimum_image.hpp"
#include "sim/scene.hpp"

namespace crater {

template <int Dim>
class CellGrid {
  static constexpr int V = Dim - 1;  // vertical axis
  // neighbours(): candidates tested per vectorised pass
  static constexpr std::size_t kCandidates = 512;

 public:
  // Grain indices of the lists' entries: 8 bytes, the width of the lane loop's doubles.
  using Index = std::uint64_t;

  // The box: its lower corner, its edges (m) and which axes are periodic (never the vertical).
  void set_box(const double* lo, const double* len, const bool* periodic) {
    for (int d = 0; d < Dim; ++d) {
      lo_[d] = lo[d];
      len_[d] = len[d];
      periodic_[d] = periodic[d];
    }
    total_ = 0;
  }

  // Sizes both grids for grains of radius at most max_radius: the lists' (skin) and the
  // sort's (sort_skin). A periodic axis needs 3 cells (an image is then one box length away).
  void setup(double max_radius, double skin, double sort_skin) {
    grid_of(max_radius, skin, ncell_, cell_size_);
    grid_of(max_radius, sort_skin, sort_ncell_, sort_cell_size_);
    for (int d = 0; d < Dim; ++d)
      if (periodic_[d] && ncell_[d] < 3)
        throw InputError("the periodic box is narrower than 3 cells of (largest diameter + skin) along " +
                         std::string(1, "xyz"[d]) + "; widen the box");
    image_.set(periodic_, len_);
    total_ = 1;
    for (int d = 0; d < Dim; ++d) total_ *= static_cast<std::size_t>(ncell_[d]);
  }
  bool ready() const { return total_ != 0; }
  const MinimumImage<Dim>& image() const { return image_; }

  // Grain i's cell in the sort's grid, numbered with the vertical slowest.
  std::size_t sort_key(const GrainState<Dim>& g, std::size_t i) const { return cell_number(g, i, sort_ncell_, sort_cell_size_); }

  // Bins the first n grains. Only the layers of cells up to one above the highest grain are
  // kept (the vertical is the slowest index, so they are a prefix): a tall box is mostly
  // empty above the bed, and clearing and summing all its cells was a third of a 3D rebuild.
  void bin(const GrainState<Dim>& g, std::size_t n) {
    cell_of_.resize(n);
    std::size_t top = 0;
    for (std::size_t i = 0; i < n; ++i) { cell_of_[i] = cell_number(g, i, ncell_, cell_size_); top = std::max(top, cell_of_[i]); }
    const std::size_t layer = total_ / static_cast<std::size_t>(ncell_[V]);
    const std::size_t layers = std::min(static_cast<std::size_t>(ncell_[V]), top / layer + 2);
    const std::size_t nc = n == 0 ? 0 : layers * layer;
    cell_start_.assign(nc + 1, 0);
    for (std::size_t i = 0; i < n; ++i) ++cell_start_[cell_of_[i] + 1];
    for (std::size_t c = 0; c < nc; ++c) cell_start_[c + 1] += cell_start_[c];
    cell_items_.resize(n);
    cell_fill_.assign(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) cell_items_[cell_fill_[cell_of_[i]]++] = static_cast<std::uint32_t>(i);
    used_layers_ = static_cast<int>(layers);
    // each cell's items are ascending (binned in grain order): its last is its largest
    cell_last_.resize(nc);
    for (std::size_t c = 0; c < nc; ++c)
      cell_last_[c] = cell_start_[c + 1] > cell_start_[c] ? cell_items_[cell_start_[c + 1] - 1] : 0;
  }

  // Writes the neighbours j > i of grain i within radsum + skin into buf_j from position
  // `count` on (growing it as needed); returns the new count. The three cells along x are
  // one run of cell items (consecutive cells) unless they wrap, so 9 runs are scanned in 3D
  // instead of 27 cells, and a run whose largest grain index is below i is skipped whole;
  // each candidate is tested and appended without a branch (j > i and the distance test are
  // each about even odds: as branches they mispredicted about once per candidate). The
  // rows come out in scan order: the pair list sorts them.
  std::size_t neighbours(const GrainState<Dim>& g, std::size_t i, double skin, std::vector<Index>& buf_j, std::size_t count) const {
    int ci[Dim];
    for (int d = 0; d < Dim; ++d) ci[d] = cell_index(d, g.x[d][i], cell_size_[d], ncell_[d]);
    // runs [cell_start_[first], cell_start_[last + 1]) of cell items
    std::size_t run_lo[18], run_hi[18];
    int runs = 0;
    std::size_t total = 0;
    const int n0 = ncell_[0];
    const std::uint32_t* last = cell_last_.data();
    auto add_run = [&](std::size_t base, int c_first, int c_last) {
      // a run whose grains all come before i holds no partner j > i (below i's layer of
      // cells, about half the runs, as the grains are sorted by cell)
      std::uint32_t top = 0;
      for (int c = c_first; c <= c_last; ++c) top = std::max(top, last[base + static_cast<std::size_t>(c)]);
      if (top <= i) return;
      const std::size_t lo = cell_start_[base + static_cast<std::size_t>(c_first)];
      const std::size_t hi = cell_start_[base + static_cast<std::size_t>(c_last) + 1];
      run_lo[runs] = lo; run_hi[runs] = hi; ++runs;
      total += hi - lo;
    };
    constexpr int outer = Dim == 2 ? 3 : 9;
    for (int k = 0; k < outer; ++k) {
      // the outer axes' cells (y and the vertical in 3D, the vertical in 2D)
      int kk = k;
      bool skip = false;
      std::size_t base = 0;
      int cc[Dim];
      for (int d = 1; d < Dim; ++d) {
        int c = ci[d] + (kk % 3 - 1);
        kk /= 3;
        if (periodic_[d]) { if (c < 0) c += ncell_[d]; else if (c >= ncell_[d]) c -= ncell_[d]; }
        else if (c < 0 || c >= (d == V ? used_layers_ : ncell_[d])) { skip = true; break; }
        cc[d] = c;
      }
      if (skip) continue;
      for (int d = Dim - 1; d >= 1; --d) base = base * static_cast<std::size_t>(ncell_[d]) + static_cast<std::size_t>(cc[d]);
      base *= static_cast<std::size_t>(n0);
      const int a = ci[0] - 1, z = ci[0] + 1;
      if (!periodic_[0]) add_run(base, std::max(a, 0), std::min(z, n0 - 1));
      else if (a < 0) { add_run(base, n0 - 1, n0 - 1); add_run(base, 0, z); }
      else if (z >= n0) { add_run(base, a, n0 - 1); add_run(base, 0, 0); }
      else add_run(base, a, z);
    }
    if (buf_j.size() < count + total) {
      const std::size_t want = std::max(2 * buf_j.size(), count + total + 1024);
      buf_j.resize(want);
    }
    constexpr int D1 = Dim > 1 ? 1 : 0, D2 = Dim > 2 ? 2 : 0;
    const double* x0 = g.x[0].data(); const double* x1 = g.x[D1].data(); const double* x2 = g.x[D2].data();
    const double* rad = g.radius.data();
    const std::uint32_t* items = cell_items_.data();
    const double ri = rad[i];
    Index* out_j = buf_j.data();
    const std::uint32_t self = static_cast<std::uint32_t>(i);
    // The candidates copied after the row so far, then in batches of kCandidates: tested in
    // one vectorised loop, and compacted in place (a write never passes the read).
    Index* cand = out_j + count;
    std::size_t k = 0;
    for (int r = 0; r < runs; ++r)
      for (std::size_t s = run_lo[r]; s < run_hi[r]; ++s) cand[k++] = items[s];
    Index take[kCandidates];
    const double h0 = image_.half[0], l0 = image_.len[0], h1 = image_.half[D1], l1 = image_.len[D1];
    for (std::size_t c0 = 0; c0 < total; c0 += kCandidates) {
      const std::size_t c1 = std::min(total, c0 + kCandidates);
#pragma GCC ivdep
      for (std::size_t c = c0; c < c1; ++c) {
        const Index j = cand[c];
        double del[Dim];  // LAMMPS's minimum image, as in the pair loop
        lane_del<Dim>(x0, x1, x2, static_cast<Index>(i), j, h0, l0, h1, l1, del);
        const double cut = ri + rad[j] + skin;
        take[c - c0] = (j > self) & (squared_length<Dim>(del) < cut * cut);
      }
      for (std::size_t c = c0; c < c1; ++c) {
        out_j[count] = cand[c];
        count += take[c - c0];
      }
    }
    return count;
  }

 private:
  // Cell index along d of coordinate x (periodic axes wrap, others clamp), in a grid of n
  // cells of size `size` (the lists' grid, or the sort's).
  int cell_index(int d, double x, double size, int n) const {
    int c = static_cast<int>(std::floor((x - lo_[d]) / size));
    if (periodic_[d]) {
      // grains stray at most a little outside the box between sorts: one wrap, without the
      // integer division of % (a third of the time of binning the 3D bed)
      if (c < 0) c += n;
      else if (c >= n) c -= n;
      if (c < 0 || c >= n) { c %= n; if (c < 0) c += n; }
    } else {
      c = std::clamp(c, 0, n - 1);
    }
    return c;
  }

  // cells of edge at least 2 r_max + skin along each axis: n and size
  void grid_of(double max_radius, double skin, int* n, double* size) const {
    const double want = 2.0 * max_radius + skin;
    for (int d = 0; d < Dim; ++d) {
      n[d] = std::max(1, static_cast<int>(std::floor(len_[d] / want)));
      size[d] = len_[d] / n[d];
    }
  }

  // grain i's cell, numbered with the vertical slowest
  std::size_t cell_number(const GrainState<Dim>& g, std::size_t i, const int* n, const double* size) const {
    std::size_t c = 0;
    for (int d = Dim - 1; d >= 0; --d)
      c = c * static_cast<std::size_t>(n[d]) + static_cast<std::size_t>(cell_index(d, g.x[d][i], size[d], n[d]));
    return c;
  }

  double lo_[Dim]{}, len_[Dim]{};
  bool periodic_[Dim]{};
  int ncell_[Dim]{};
  double cell_size_[Dim]{};
  int sort_ncell_[Dim]{};  // the spatial sort's grid
  double sort_cell_size_[Dim]{};
  MinimumImage<Dim> image_;
  std::size_t total_ = 0;  // cells of the lists' grid (0: not set up)
  std::vector<std::size_t> cell_start_, cell_of_, cell_fill_;
  std::vector<std::uint32_t> cell_last_;  // each binned cell's largest grain index (0 if empty)
  int used_layers_ = 0;                   // vertical layers of cells binned by bin()
  std::vector<std::uint32_t> cell_items_;
};

}  // namespace crater
