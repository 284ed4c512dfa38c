#pragma once
// The grains' integration, LAMMPS's fix nve/sphere (and fix enforce2d in 2D): velocity
// Verlet, a half kick and the drift in one pass over the grains, the second half kick after
// the forces, each grain's spin kicked by its torque over I = inertia_factor m r^2. It owns
// the kick factors dt/(2m) and dt/(2 I) of the current grain order; the engine hands it the
// grains' arrays (GrainState) and the box the grains must stay in.
#include <algorithm>
#include <cstddef>
#include <vector>

#include "sim/grain_state.hpp"

namespace crater {

template <int Dim>
class SphereIntegrator {
 public:
  static constexpr int R = GrainState<Dim>::R;
  static constexpr int V = Dim - 1;  // vertical axis

  // The box a grain's centre must stay in, widened by its radius (infinite along periodic
  // axes and above the open top).
  struct BoxBounds {
    double lo[3], hi[3];
    bool outside(int d, double x, double r) const { return (x < lo[d] - r) | (x > hi[d] + r); }
  };

  // dt (s), I / (m r^2), g (m/s^2, along -V).
  void configure(double dt, double inertia_factor, double gravity) {
    dt_ = dt;
    inertia_factor_ = inertia_factor;
    gravity_ = gravity;
    kicks_valid_ = false;
  }
  // The grains were resized or re-sorted: the kick factors are recomputed before the next kick.
  void invalidate() { kicks_valid_ = false; }

  // kick_and_drift and kick below with their template arguments chosen at run time, once a
  // call (the loops carry no branch for them).
  double kick_and_drift(GrainState<Dim>& g, const BoxBounds& box, bool parallel, bool pending_kick, bool gravity,
                        int& left_box_out) {
    if (!pending_kick) return kick_and_drift<false, false>(g, box, parallel, left_box_out);
    return gravity ? kick_and_drift<true, true>(g, box, parallel, left_box_out)
                   : kick_and_drift<true, false>(g, box, parallel, left_box_out);
  }
  void kick(GrainState<Dim>& g, bool parallel, bool gravity) {
    if (gravity) kick<true>(g, parallel);
    else kick<false>(g, parallel);
  }

  // The grains' first half kick and drift, with the box test folded in (left_box set if a
  // grain is outside `box`); returns the largest squared displacement since the last
  // list build (NaN or infinite if the state is bad). Named per-axis pointers and
  // straight-line axes (as in pair_lanes) so that GCC vectorises the loop; firstprivate,
  // as shared pointers would be reloaded from the thread's frame every grain.
  //
  // PendingKick: the last step's second half kick (second_half_kick, with Gravity its
  // gravity) first, in the same loop: the same operations on each grain in the same
  // order, so bitwise the same as two loops, with one pass over the grains' arrays and one
  // parallel region less per step.
  template <bool PendingKick, bool Gravity>
  double kick_and_drift(GrainState<Dim>& g, const BoxBounds& box, bool parallel, int& left_box_out) {
    refresh_kick_factors(g);
    const double dt = dt_;
    const double* kick_v = kick_v_.data();
    const double* kick_w = kick_w_.data();
    constexpr int D1 = Dim > 1 ? 1 : 0, D2 = Dim > 2 ? 2 : 0, R1 = R > 1 ? 1 : 0, R2 = R > 2 ? 2 : 0;
    double *x0 = g.x[0].data(), *x1 = g.x[D1].data(), *x2 = g.x[D2].data();
    double *v0 = g.v[0].data(), *v1 = g.v[D1].data(), *v2 = g.v[D2].data();
    double *w0 = g.w[0].data(), *w1 = g.w[R1].data(), *w2 = g.w[R2].data();
    double *f0 = g.f[0].data(), *f1 = g.f[D1].data(), *f2 = g.f[D2].data();
    const double *t0 = g.t[0].data(), *t1 = g.t[R1].data(), *t2 = g.t[R2].data();
    const double *b0 = g.xbuild[0].data(), *b1 = g.xbuild[D1].data(), *b2 = g.xbuild[D2].data();
    const double* rad = g.radius.data();
    const std::size_t n = g.size();
    const double* mass = g.mass.data();
    const double gacc = -gravity_;
    double maxdisp2 = 0;
    int left_box = 0;
#pragma omp parallel for simd schedule(static) reduction(max : maxdisp2, left_box) if (parallel) \
    firstprivate(x0, x1, x2, v0, v1, v2, w0, w1, w2, f0, f1, f2, t0, t1, t2, b0, b1, b2, rad, kick_v, kick_w, box, dt, \
                 mass, gacc)
    for (std::size_t i = 0; i < n; ++i) {
      const double dtfm = kick_v[i];
      const double r = rad[i];
      if constexpr (PendingKick)
        second_half_kick<Gravity>(i, f0, f1, f2, v0, v1, v2, w0, w1, w2, t0, t1, t2, dtfm, kick_w[i], mass[i] * gacc);
      v0[i] += dtfm * f0[i];
      x0[i] += dt * v0[i];
      const double u0 = x0[i] - b0[i];
      double disp2 = 0;
      disp2 += u0 * u0;
      int out = box.outside(0, x0[i], r);
      v1[i] += dtfm * f1[i];
      x1[i] += dt * v1[i];
      const double u1 = x1[i] - b1[i];
      disp2 += u1 * u1;
      out |= box.outside(D1, x1[i], r);
      if constexpr (Dim == 3) {
        v2[i] += dtfm * f2[i];
        x2[i] += dt * v2[i];
        const double u2 = x2[i] - b2[i];
        disp2 += u2 * u2;
        out |= box.outside(D2, x2[i], r);
      }
      left_box = std::max(left_box, out);
      const double dtirotate = kick_w[i];
      w0[i] += dtirotate * t0[i];
      if constexpr (R == 3) { w1[i] += dtirotate * t1[i]; w2[i] += dtirotate * t2[i]; }
      maxdisp2 = std::max(maxdisp2, disp2);
    }
    left_box_out = left_box;
    return maxdisp2;
  }

  // The grains' second half kick (vectorised as kick_and_drift); with Gravity, first the
  // gravity compute_forces left out (defer_gravity), f += m * (-g) along the vertical, the
  // same operation in the same order (after every contact force).
  template <bool Gravity>
  void kick(GrainState<Dim>& g, bool parallel) {
    refresh_kick_factors(g);  // stale if the grains were re-sorted since the first half
    const double* kick_v = kick_v_.data();
    const double* kick_w = kick_w_.data();
    constexpr int D1 = Dim > 1 ? 1 : 0, D2 = Dim > 2 ? 2 : 0, R1 = R > 1 ? 1 : 0, R2 = R > 2 ? 2 : 0;
    double *v0 = g.v[0].data(), *v1 = g.v[D1].data(), *v2 = g.v[D2].data();
    double *w0 = g.w[0].data(), *w1 = g.w[R1].data(), *w2 = g.w[R2].data();
    double *f0 = g.f[0].data(), *f1 = g.f[D1].data(), *f2 = g.f[D2].data();
    const double *t0 = g.t[0].data(), *t1 = g.t[R1].data(), *t2 = g.t[R2].data();
    const double* mass = g.mass.data();
    const double gacc = -gravity_;
    const std::size_t n = g.size();
#pragma omp parallel for simd schedule(static) if (parallel) \
    firstprivate(v0, v1, v2, w0, w1, w2, f0, f1, f2, t0, t1, t2, kick_v, kick_w, mass, gacc)
    for (std::size_t i = 0; i < n; ++i)
      second_half_kick<Gravity>(i, f0, f1, f2, v0, v1, v2, w0, w1, w2, t0, t1, t2, kick_v[i], kick_w[i], mass[i] * gacc);
  }
  // Grain i's second half kick, with Gravity its weight mg (N, along the vertical) added to
  // its force first (fix gravity after every contact force), on the per-axis pointers of
  // kick() and kick_and_drift (f2, v2, w1, w2 are not touched when the axis is absent).
  template <bool Gravity>
  [[gnu::always_inline]] static inline void second_half_kick(std::size_t i, double* f0, double* f1, double* f2, double* v0,
                                                             double* v1, double* v2, double* w0, double* w1, double* w2,
                                                             const double* t0, const double* t1, const double* t2,
                                                             double dtfm, double dtirotate, double mg) {
    double fa[3] = {f0[i], f1[i], Dim == 3 ? f2[i] : 0.0};
    if constexpr (Gravity) {
      fa[V] += mg;
      if constexpr (V == 1) f1[i] = fa[1];
      else f2[i] = fa[2];
    }
    v0[i] += dtfm * fa[0];
    v1[i] += dtfm * fa[1];
    if constexpr (Dim == 3) v2[i] += dtfm * fa[2];
    w0[i] += dtirotate * t0[i];
    if constexpr (R == 3) { w1[i] += dtirotate * t1[i]; w2[i] += dtirotate * t2[i]; }
  }

  // Each grain's half-step kicks, dtf/m (s/kg) and dtf/(I_factor r^2 m) (s/(kg m^2)): the
  // quotients LAMMPS's fix nve/sphere divides out every step, computed as it computes them
  // (so bitwise the same) but once per grain order: two divisions per grain and half-step
  // were a tenth of a 2D step. Stale after the grains are resized or re-sorted: invalidate().
  void refresh_kick_factors(const GrainState<Dim>& g) {
    if (kicks_valid_) return;
    const std::size_t n = g.size();
    const double dtf = 0.5 * dt_;
    const double dtfrotate = dtf / inertia_factor_;
    kick_v_.resize(n);
    kick_w_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      kick_v_[i] = dtf / g.mass[i];
      kick_w_[i] = dtfrotate / (g.radius[i] * g.radius[i] * g.mass[i]);
    }
    kicks_valid_ = true;
  }

 private:
  double dt_ = 0, inertia_factor_ = 0.4, gravity_ = 0;
  std::vector<double> kick_v_, kick_w_;  // refresh_kick_factors()
  bool kicks_valid_ = false;
};

}  // namespace crater
