#pragma once
// Four doubles as one value (GCC's vector extensions: one AVX register where the CPU has
// AVX, two SSE2 registers otherwise), for the contact kernel written four lanes at a time
// by hand (EngineImpl::pair_lanes4). Every operation is the IEEE one, lane by lane, so a
// kernel written with these rounds exactly as the same expressions on single doubles.
#include <cmath>
#include <cstdint>
#include <cstring>

namespace crater::four_lanes {

typedef double V __attribute__((vector_size(32)));
// a comparison's result: all bits set in a lane where it holds, else 0
typedef std::int64_t Mask __attribute__((vector_size(32)));

inline V splat(double a) { return V{a, a, a, a}; }

typedef double V2 __attribute__((vector_size(16)));  // two lanes
inline V2 load2(const double* p) {
  V2 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void store2(double* p, V2 v) { std::memcpy(p, &v, sizeof v); }

inline V load(const double* p) {
  V v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void store(double* p, V v) { std::memcpy(p, &v, sizeof v); }

// a[idx[0]], ..., a[idx[3]]
template <class Index>
[[gnu::always_inline]] inline V gather(const double* a, const Index* idx) {
  return V{a[idx[0]], a[idx[1]], a[idx[2]], a[idx[3]]};
}

inline V select(Mask m, V a, V b) { return m ? a : b; }

inline bool any(Mask m) {
#ifdef __AVX__
  return __builtin_ia32_movmskpd256(reinterpret_cast<V>(m)) != 0;
#else
  return (m[0] | m[1] | m[2] | m[3]) != 0;
#endif
}

inline V sqrt(V x) {
#ifdef __AVX__
  return __builtin_ia32_sqrtpd256(x);
#else
  return V{std::sqrt(x[0]), std::sqrt(x[1]), std::sqrt(x[2]), std::sqrt(x[3])};
#endif
}

inline V abs(V x) {
  const Mask no_sign = {INT64_MAX, INT64_MAX, INT64_MAX, INT64_MAX};
  return reinterpret_cast<V>(reinterpret_cast<Mask>(x) & no_sign);
}

// r[l] = {a[l], b[l], c[l], d[l]}
inline void transpose(V a, V b, V c, V d, V* r) {
  const V ab02 = __builtin_shuffle(a, b, Mask{0, 4, 2, 6}), ab13 = __builtin_shuffle(a, b, Mask{1, 5, 3, 7});
  const V cd02 = __builtin_shuffle(c, d, Mask{0, 4, 2, 6}), cd13 = __builtin_shuffle(c, d, Mask{1, 5, 3, 7});
  r[0] = __builtin_shuffle(ab02, cd02, Mask{0, 1, 4, 5});
  r[1] = __builtin_shuffle(ab13, cd13, Mask{0, 1, 4, 5});
  r[2] = __builtin_shuffle(ab02, cd02, Mask{2, 3, 6, 7});
  r[3] = __builtin_shuffle(ab13, cd13, Mask{2, 3, 6, 7});
}

// Four records of N doubles, p[0 .. 4N), as N values, one per component: c[d][l] =
// p[N l + d]; and back (N = 2, 3).
template <int N>
inline void load_records(const double* p, V* c) {
  static_assert(N == 2 || N == 3);
  if constexpr (N == 3) {
    const V a = load(p), b = load(p + 4), d = load(p + 8);  // x0 y0 z0 x1 | y1 z1 x2 y2 | z2 x3 y3 z3
    c[0] = __builtin_shuffle(__builtin_shuffle(a, b, Mask{0, 3, 6, 7}), d, Mask{0, 1, 2, 5});
    c[1] = __builtin_shuffle(__builtin_shuffle(a, b, Mask{1, 4, 7, 7}), d, Mask{0, 1, 2, 6});
    c[2] = __builtin_shuffle(__builtin_shuffle(a, b, Mask{2, 5, 5, 5}), d, Mask{0, 1, 4, 7});
  } else {
    const V a = load(p), b = load(p + 4);  // x0 y0 x1 y1 | x2 y2 x3 y3
    c[0] = __builtin_shuffle(a, b, Mask{0, 2, 4, 6});
    c[1] = __builtin_shuffle(a, b, Mask{1, 3, 5, 7});
  }
}
template <int N>
inline void store_records(double* p, const V* c) {
  static_assert(N == 2 || N == 3);
  if constexpr (N == 3) {
    const V xy = __builtin_shuffle(c[0], c[1], Mask{0, 4, 1, 5});  // x0 y0 x1 y1
    const V zx = __builtin_shuffle(c[2], c[0], Mask{0, 1, 6, 7});  // z0 z1 x2 x3
    const V yz = __builtin_shuffle(c[1], c[2], Mask{2, 6, 3, 7});  // y2 z2 y3 z3
    store(p, __builtin_shuffle(xy, zx, Mask{0, 1, 4, 2}));                                          // x0 y0 z0 x1
    store(p + 4, __builtin_shuffle(__builtin_shuffle(xy, zx, Mask{3, 5, 6, 6}), yz, Mask{0, 1, 2, 4}));  // y1 z1 x2 y2
    store(p + 8, __builtin_shuffle(yz, zx, Mask{1, 7, 2, 3}));                                      // z2 x3 y3 z3
  } else {
    store(p, __builtin_shuffle(c[0], c[1], Mask{0, 4, 1, 5}));
    store(p + 4, __builtin_shuffle(c[0], c[1], Mask{2, 6, 3, 7}));
  }
}

}  // namespace crater::four_lanes

namespace crater {

// std::sqrt, and the same lane by lane: for arithmetic written once for single doubles and
// for four lanes (HertzContact::pair_scale)
inline double square_root(double x) { return std::sqrt(x); }
inline four_lanes::V square_root(four_lanes::V x) { return four_lanes::sqrt(x); }

}  // namespace crater
