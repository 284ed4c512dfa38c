#include "sim/random_packing.hpp"

#include "sim/fixed_order_sum.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>

namespace crater {

double packing_fraction_of(const PackingRegion& g, const std::vector<double>& radius) {
  double solid = 0;
  for (double r : radius) solid += g.dimension == 2 ? M_PI * r * r : 4.0 / 3.0 * M_PI * r * r * r;
  return solid / (g.dimension == 2 ? g.width * g.height : g.width * g.depth * g.height);
}

namespace {

// The largest overlap is taken over blocks of grains (a max is exact in any order).
constexpr std::size_t kBlock = 4096;
// Below this many grains one thread is faster than the cost of starting the others.
constexpr std::size_t kParallelMin = 16384;

// The soft-sphere system: positions, radii at the current scale, velocities of the FIRE
// dynamics (unit mass, unit stiffness: the force is the overlap, in m), and a full Verlet
// list (each grain lists all its neighbours, so each sums its own force in list order).
template <int Dim>
class SoftSpheres {
  static constexpr int v_ = Dim - 1;  // the vertical axis

 public:
  SoftSpheres(const PackingRegion& g, const std::vector<double>& radius) : g_(g), r0_(radius), n_(radius.size()) {
    x_.assign(3 * n_, 0.0);
    vel_.assign(3 * n_, 0.0);
    f_.assign(3 * n_, 0.0);
    r_ = r0_;
    x_built_.assign(3 * n_, 0.0);
    r_min_ = *std::min_element(r0_.begin(), r0_.end());
    r_max_ = *std::max_element(r0_.begin(), r0_.end());
    skin_ = 0.4 * r_min_;
    len_ = {g.width, Dim == 3 ? g.depth : 0.0, 0.0};
    periodic_ = {g.periodic_x, Dim == 3 && g.periodic_y, false};
    for (int d = 0; d < 3; ++d) half_[d] = 0.5 * len_[d];
    original_.resize(n_);
    for (std::size_t k = 0; k < n_; ++k) original_[k] = static_cast<std::uint32_t>(k);
  }

  void place_randomly(std::uint64_t seed, double scale) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (std::size_t i = 0; i < n_; ++i) {
      const double r = scale * r0_[i];
      for (int d = 0; d < Dim; ++d) {
        // a periodic axis takes any centre; a wall, the bottom and the lid keep it r away
        const double extent = d == v_ ? g_.height : len_[d];
        const double lo = d != v_ && periodic_[d] ? 0.0 : r, hi = d != v_ && periodic_[d] ? extent : extent - r;
        x_[3 * i + d] = lo + u(rng) * (hi - lo);
      }
    }
  }

  void set_scale(double s) {
    for (std::size_t i = 0; i < n_; ++i) r_[i] = s * r0_[i];
    scale_ = s;
    sort_spatially();
    build_list();
  }

  // Positions in the order the grains were given (3 per grain).
  std::vector<double> positions() const {
    std::vector<double> out(3 * n_);
    for (std::size_t k = 0; k < n_; ++k)
      for (int d = 0; d < 3; ++d) out[3 * original_[k] + d] = x_[3 * k + d];
    return out;
  }

  std::size_t size() const { return n_; }
  double r_min() const { return r_min_ * scale_; }

  // Forces from the overlaps; returns the largest overlap (m, <= 0 when none).
  double compute_forces() {
    if (needs_rebuild()) build_list();
    const std::size_t nb = (n_ + kBlock - 1) / kBlock;
    block_max_.assign(nb, -1e300);
#pragma omp parallel for schedule(static) if (n_ > kParallelMin)
    for (std::size_t b = 0; b < nb; ++b) {
      double worst = -1e300;
      const std::size_t end = std::min(n_, (b + 1) * kBlock);
      for (std::size_t i = b * kBlock; i < end; ++i) {
        double fi[Dim] = {};
        double xi[Dim];
        for (int d = 0; d < Dim; ++d) xi[d] = x_[3 * i + d];
        const double ri = r_[i];
        for (std::uint32_t k = start_[i]; k < start_[i + 1]; ++k) {
          const std::uint32_t j = list_[k];
          double dx[Dim], d2 = 0;
          for (int d = 0; d < Dim; ++d) {
            dx[d] = separation(d, xi[d] - x_[3 * j + d]);
            d2 += dx[d] * dx[d];
          }
          const double rs = ri + r_[j];
          if (d2 >= rs * rs) continue;
          const double dist = std::sqrt(d2);
          const double ov = rs - dist;
          worst = std::max(worst, ov);
          const double s = dist > 0 ? ov / dist : 0.0;
          for (int d = 0; d < Dim; ++d) fi[d] += s * dx[d];
        }
        // bottom wall, lid, and side walls where the box is not periodic
        for (int d = 0; d < Dim; ++d) {
          if (d != v_ && periodic_[d]) continue;
          const double hi = d == v_ ? g_.height : len_[d];
          const double a = ri - xi[d], c = xi[d] + ri - hi;
          if (a > 0) fi[d] += a;
          if (c > 0) fi[d] -= c;
          worst = std::max(worst, std::max(a, c));
        }
        for (int d = 0; d < Dim; ++d) f_[3 * i + d] = fi[d];
      }
      block_max_[b] = worst;
    }
    return *std::max_element(block_max_.begin(), block_max_.end());
  }

  // F.v, |F|^2, |v|^2 in fixed order.
  std::array<double, 3> powers() {
    return fixed_order_sum<3>(n_, n_ > kParallelMin, block_sums_, [&](std::size_t i, double* s) {
      for (int d = 0; d < Dim; ++d) {
        const double f = f_[3 * i + d], v = vel_[3 * i + d];
        s[0] += f * v;
        s[1] += f * f;
        s[2] += v * v;
      }
    });
  }

  void stop() { std::fill(vel_.begin(), vel_.end(), 0.0); }

  // FIRE's velocity mixing, then a semi-implicit Euler step of unit mass.
  void mix_and_move(double alpha, double fnorm, double vnorm, double dt) {
    const double c = fnorm > 0 ? alpha * vnorm / fnorm : 0.0;
    const std::size_t m = 3 * n_;
#pragma omp parallel for schedule(static) if (n_ > kParallelMin)
    for (std::size_t k = 0; k < m; ++k) {
      const double v = (1.0 - alpha) * vel_[k] + c * f_[k] + dt * f_[k];
      vel_[k] = v;
      x_[k] += dt * v;
    }
#pragma omp parallel for schedule(static) if (n_ > kParallelMin)
    for (std::size_t i = 0; i < n_; ++i)
      for (int d = 0; d < 2; ++d)
        if (periodic_[d]) {
          double& xd = x_[3 * i + d];
          xd -= len_[d] * std::floor(xd / len_[d]);
          if (xd >= len_[d]) xd -= len_[d];
        }
  }

 private:
  // Grains reordered along the vertical, then x, in slabs of two diameters: neighbours in
  // space become neighbours in memory (the packing's positions are random at first).
  void sort_spatially() {
    const double slab = 4.0 * r_max_;
    std::vector<std::uint32_t> order(n_);
    std::vector<std::int64_t> key(n_);
    for (std::size_t k = 0; k < n_; ++k) {
      order[k] = static_cast<std::uint32_t>(k);
      std::int64_t c = 0;
      for (int d = Dim - 1; d >= 0; --d) c = c * 1000003 + static_cast<std::int64_t>(x_[3 * k + d] / slab);
      key[k] = c;
    }
    std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return key[a] < key[b]; });
    auto permute = [&](std::vector<double>& a, int stride) {
      std::vector<double> out(a.size());
      for (std::size_t k = 0; k < n_; ++k)
        for (int c = 0; c < stride; ++c) out[stride * k + c] = a[stride * order[k] + c];
      a.swap(out);
    };
    permute(x_, 3);
    permute(vel_, 3);
    permute(r0_, 1);
    permute(r_, 1);
    std::vector<std::uint32_t> orig(n_);
    for (std::size_t k = 0; k < n_; ++k) orig[k] = original_[order[k]];
    original_.swap(orig);
  }

  // A separation along axis d brought to its nearest periodic image (|d| < one length).
  double separation(int d, double dx) const {
    if (d != v_ && periodic_[d]) {
      if (dx > half_[d]) dx -= len_[d];
      else if (dx < -half_[d]) dx += len_[d];
    }
    return dx;
  }

  bool needs_rebuild() const {
    double worst = 0;
    for (std::size_t i = 0; i < n_; ++i) {
      double d2 = 0;
      for (int d = 0; d < Dim; ++d) {
        const double dx = separation(d, x_[3 * i + d] - x_built_[3 * i + d]);
        d2 += dx * dx;
      }
      worst = std::max(worst, d2);
    }
    return 4.0 * worst > skin_ * skin_;
  }

  void build_list() {
    constexpr int dim = Dim;
    const double reach = 2.0 * r_max_ * scale_ + skin_;
    const double ext[3] = {g_.width, dim == 3 ? g_.depth : 0.0, g_.height};
    int nc[3] = {1, 1, 1};
    for (int d = 0; d < dim; ++d) nc[d] = std::max(1, static_cast<int>(ext[d == v_ ? 2 : d] / reach));
    auto cell_of = [&](std::size_t i, int d) {
      const double e = ext[d == v_ ? 2 : d];
      return std::clamp(static_cast<int>(x_[3 * i + d] / e * nc[d]), 0, nc[d] - 1);
    };
    const std::size_t cells = static_cast<std::size_t>(nc[0]) * nc[1] * nc[2];
    std::vector<std::uint32_t> cstart(cells + 1, 0), order(n_);
    std::vector<std::uint32_t> cell(n_);
    for (std::size_t i = 0; i < n_; ++i) {
      int c[3] = {0, 0, 0};
      for (int d = 0; d < dim; ++d) c[d] = cell_of(i, d);
      cell[i] = static_cast<std::uint32_t>((c[2] * nc[1] + c[1]) * nc[0] + c[0]);
      ++cstart[cell[i] + 1];
    }
    for (std::size_t c = 0; c < cells; ++c) cstart[c + 1] += cstart[c];
    {
      std::vector<std::uint32_t> fill(cstart.begin(), cstart.end() - 1);
      for (std::size_t i = 0; i < n_; ++i) order[fill[cell[i]]++] = static_cast<std::uint32_t>(i);
    }
    // neighbour cell offsets along each axis, without repeats when an axis has < 3 cells
    auto offsets = [&](int d) {
      std::vector<int> o;
      if (d >= dim) return std::vector<int>{0};
      const bool per = periodic_[d] && d != v_;
      for (int k = -1; k <= 1; ++k) {
        if (per && nc[d] < 3 && k != 0 && (nc[d] == 1 || k == 1)) continue;
        o.push_back(k);
      }
      return o;
    };
    const std::vector<int> ox = offsets(0), oy = offsets(1), oz = dim == 3 ? offsets(2) : std::vector<int>{0};
    // in 2D the vertical is axis 1: offsets(1) handled it as non-periodic
    lists_.resize(n_);
#pragma omp parallel for schedule(dynamic, 256) if (n_ > kParallelMin)
    for (std::size_t i = 0; i < n_; ++i) {
      auto& out = lists_[i];
      out.clear();
      int c[3] = {0, 0, 0};
      for (int d = 0; d < dim; ++d) c[d] = cell_of(i, d);
      for (int a : oz)
        for (int b : oy)
          for (int e : ox) {
            int q[3] = {c[0] + e, c[1] + b, c[2] + a};
            bool skip = false;
            for (int d = 0; d < 3; ++d) {
              if (q[d] < 0 || q[d] >= nc[d]) {
                if (d < dim && periodic_[d] && d != v_) q[d] = (q[d] + nc[d]) % nc[d];
                else skip = true;
              }
            }
            if (skip) continue;
            const std::size_t qc = static_cast<std::size_t>((q[2] * nc[1] + q[1]) * nc[0] + q[0]);
            for (std::uint32_t k = cstart[qc]; k < cstart[qc + 1]; ++k) {
              const std::uint32_t j = order[k];
              if (j == i) continue;
              double d2 = 0;
              for (int d = 0; d < dim; ++d) {
                const double dx = separation(d, x_[3 * i + d] - x_[3 * j + d]);
                d2 += dx * dx;
              }
              const double cut = r_[i] + r_[j] + skin_;
              if (d2 < cut * cut) out.push_back(j);
            }
          }
      std::sort(out.begin(), out.end());
    }
    start_.assign(n_ + 1, 0);
    for (std::size_t i = 0; i < n_; ++i) start_[i + 1] = start_[i] + static_cast<std::uint32_t>(lists_[i].size());
    list_.resize(start_[n_]);
    for (std::size_t i = 0; i < n_; ++i) std::copy(lists_[i].begin(), lists_[i].end(), list_.begin() + start_[i]);
    x_built_ = x_;
  }

  PackingRegion g_;
  std::vector<double> r0_, r_;
  std::size_t n_;
  double scale_ = 1, r_min_ = 0, r_max_ = 0, skin_ = 0;
  std::array<double, 3> len_{}, half_{};
  std::array<bool, 3> periodic_{};
  std::vector<double> x_, vel_, f_, x_built_;
  std::vector<std::vector<std::uint32_t>> lists_;
  std::vector<std::uint32_t> start_, list_;
  std::vector<double> block_max_, block_sums_;
  std::vector<std::uint32_t> original_;  // original_[k]: the given index of grain k
};

template <int Dim>
RandomPacking pack(const PackingRegion& g, const std::vector<double>& radius, const RandomPackingOptions& o) {
  SoftSpheres<Dim> sys(g, radius);
  sys.place_randomly(o.seed, o.start_scale);
  RandomPacking out;
  // The last stage minimises at radii inflated by kInflation and stops once no inflated
  // overlap exceeds half of kInflation R_min: the grains at their own radii then have gaps
  // of at least 1.5e-4 R_min, so the packing hands on no elastic energy at all (stopping at
  // exactly zero overlap would take ten times the iterations).
  constexpr double kInflation = 1e-4;
  // FIRE (Bitzek et al. 2006), its usual constants; time in units of sqrt(mass/stiffness),
  // dt at most 0.5: a grain with six contacts oscillates at sqrt(12), and the Euler step
  // is stable below 2/sqrt(12) = 0.58 (measured: dt_max 0.4 to 0.7 converge in the fewest
  // iterations, 1.0 takes three times as many).
  constexpr double kDt0 = 0.1, kDtMax = 0.5, kAlpha0 = 0.1, kFInc = 1.1, kFDec = 0.5, kFAlpha = 0.99;
  constexpr int kNMin = 5;
  const int stages = std::max(1, o.growth_stages);
  for (int st = 0; st <= stages; ++st) {
    const bool last = st == stages;
    const double scale = last ? 1.0 + kInflation : o.start_scale + (1.0 - o.start_scale) * st / stages;
    sys.set_scale(scale);
    // intermediate stages only take the worst overlaps out before the radii grow again
    const double goal = last ? 0.5 * kInflation * sys.r_min() : 0.02 * sys.r_min();
    const std::int64_t stage_cap = last ? o.max_iterations : std::max<std::int64_t>(1, o.max_iterations / (4 * stages));
    sys.stop();
    double dt = kDt0, alpha = kAlpha0;
    int positive = 0;
    double worst = 0;
    std::int64_t it = 0;
    for (; it < stage_cap; ++it) {
      worst = sys.compute_forces();
      if (worst <= goal) break;
      const auto [p, ff, vv] = sys.powers();
      if (p > 0) {
        if (++positive > kNMin) {
          dt = std::min(dt * kFInc, kDtMax);
          alpha *= kFAlpha;
        }
      } else {
        positive = 0;
        dt *= kFDec;
        alpha = kAlpha0;
        sys.stop();
      }
      sys.mix_and_move(p > 0 ? alpha : 0.0, std::sqrt(ff), std::sqrt(vv), dt);
      if (o.report && o.report_every > 0 && (out.iterations + it + 1) % o.report_every == 0) {
        char b[200];
        std::snprintf(b, sizeof b, "pack: stage %d/%d (radii x %.6g), %lld iterations, largest overlap %.3g of R_min", st,
                      stages, scale, static_cast<long long>(out.iterations + it + 1), worst / sys.r_min());
        o.report(b);
      }
    }
    out.iterations += it;
    if (last) {
      out.converged = worst <= goal;
      // overlap at the grains' own radii: the inflated one less the inflation of the pair
      out.largest_overlap = std::max(0.0, worst - 2.0 * kInflation * *std::min_element(radius.begin(), radius.end()));
    }
    if (o.report) {
      char b[200];
      std::snprintf(b, sizeof b, "pack: stage %d/%d (radii x %.6g) done after %lld iterations, largest overlap %.3g of R_min", st,
                    stages, scale, static_cast<long long>(out.iterations), worst / sys.r_min());
      o.report(b);
    }
  }
  out.position = sys.positions();
  return out;
}

}  // namespace

RandomPacking random_packing(const PackingRegion& g, const std::vector<double>& radius, const RandomPackingOptions& o) {
  if (radius.empty()) return {};
  const double r_max = *std::max_element(radius.begin(), radius.end());
  if (2 * r_max >= g.height || 2 * r_max >= g.width || (g.dimension == 3 && 2 * r_max >= g.depth))
    throw std::invalid_argument("a grain of diameter " + std::to_string(2 * r_max) + " m does not fit the packing region");
  return g.dimension == 2 ? pack<2>(g, radius, o) : pack<3>(g, radius, o);
}

}  // namespace crater
