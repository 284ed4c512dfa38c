#pragma once
// W doubles as one value (GCC's vector extensions), for the contact kernel written W lanes
// at a time by hand (EngineImpl::pair_kernel, sim/granular_contact_lanes.hpp) and the
// one-thread 3D additions (four lanes). The kernel runs kKernelLanes lanes: 8, one AVX-512
// register, where the CPU has AVX-512; otherwise 4, one AVX register (two SSE2 ones without
// AVX). Every operation is the IEEE one, lane by lane, so a kernel written with these
// rounds exactly as the same expressions on single doubles, at either width.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <utility>
#ifdef __AVX512F__
#include <immintrin.h>
#endif

namespace crater::lanes {

typedef double V2 __attribute__((vector_size(16)));
typedef double V4 __attribute__((vector_size(32)));
// a comparison's result: all bits set in a lane where it holds, else 0
typedef std::int64_t Mask4 __attribute__((vector_size(32)));
#ifdef __AVX512F__
typedef double V8 __attribute__((vector_size(64)));
typedef std::int64_t Mask8 __attribute__((vector_size(64)));
inline constexpr int kKernelLanes = 8;
#else
inline constexpr int kKernelLanes = 4;
#endif

// {a, b}[m[0]], ..., {a, b}[m[W-1]] (lanes of a, then of b). In functions of their own
// because __builtin_shuffle does not take a template's dependent vector types; the masks
// below are constants once inlined, so each is one permute instruction (or a few on AVX2).
// Clang (the sanitizer and fuzzing builds, scripts/sanitize.sh) has no __builtin_shuffle
// with a mask vector: lane by lane there, the same values.
#ifdef __clang__
template <class Vec, class Mask, int W>
[[gnu::always_inline]] inline Vec shuffle_lanes(Vec a, Vec b, Mask m) {
  Vec out;
  for (int l = 0; l < W; ++l) out[l] = m[l] < W ? a[m[l]] : b[m[l] - W];
  return out;
}
[[gnu::always_inline]] inline V4 shuffle(V4 a, V4 b, Mask4 m) { return shuffle_lanes<V4, Mask4, 4>(a, b, m); }
#ifdef __AVX512F__
[[gnu::always_inline]] inline V8 shuffle(V8 a, V8 b, Mask8 m) { return shuffle_lanes<V8, Mask8, 8>(a, b, m); }
#endif
#else
[[gnu::always_inline]] inline V4 shuffle(V4 a, V4 b, Mask4 m) { return __builtin_shuffle(a, b, m); }
#ifdef __AVX512F__
[[gnu::always_inline]] inline V8 shuffle(V8 a, V8 b, Mask8 m) { return __builtin_shuffle(a, b, m); }
#endif
#endif

// a vector of any of these types from p[0 ..), and back (no alignment asked)
template <class Vec>
inline Vec load_as(const double* p) {
  Vec v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
template <class Vec>
inline void store_as(double* p, Vec v) {
  std::memcpy(p, &v, sizeof v);
}

template <int W>
struct Types;
template <>
struct Types<4> {
  using V = V4;
  using Mask = Mask4;
};
#ifdef __AVX512F__
template <>
struct Types<8> {
  using V = V8;
  using Mask = Mask8;
};
#endif

template <int W>
struct Lanes {
  using V = typename Types<W>::V;
  using Mask = typename Types<W>::Mask;
  static constexpr int width = W;

  // {f(0), ..., f(W-1)}, for vectors of any lane type
  template <class Vec, class F, std::size_t... L>
  [[gnu::always_inline]] static Vec make(F f, std::index_sequence<L...>) {
    return Vec{f(static_cast<int>(L))...};
  }
  template <class Vec = V, class F>
  [[gnu::always_inline]] static Vec make(F f) {
    return make<Vec>(f, std::make_index_sequence<W>{});
  }

  static V splat(double a) {
    return make([a](int) { return a; });
  }
  static V load(const double* p) { return load_as<V>(p); }
  static void store(double* p, V v) { store_as(p, v); }

  // a[idx[0]], ..., a[idx[W-1]]
  template <class Index>
  [[gnu::always_inline]] static V gather(const double* a, const Index* idx) {
    return make([a, idx](int l) { return a[idx[l]]; });
  }

  static bool any(Mask m) {
    if constexpr (W == 4) {
#ifdef __AVX__
      return __builtin_ia32_movmskpd256(reinterpret_cast<V>(m)) != 0;
#else
      return (m[0] | m[1] | m[2] | m[3]) != 0;
#endif
    } else {
#ifdef __AVX512F__
      const __m512i mi = reinterpret_cast<__m512i>(m);
      return _mm512_test_epi64_mask(mi, mi) != 0;
#endif
    }
  }

  static V sqrt(V x) {
    if constexpr (W == 4) {
#ifdef __AVX__
      return __builtin_ia32_sqrtpd256(x);
#else
      return make([x](int l) { return std::sqrt(x[l]); });
#endif
    } else {
#ifdef __AVX512F__
#ifdef __clang__
      return reinterpret_cast<V>(_mm512_sqrt_pd(reinterpret_cast<__m512d>(x)));
#else
      // (_mm512_sqrt_pd's undefined pass-through makes GCC 12 warn; every lane is written)
      return __builtin_ia32_sqrtpd512_mask(x, x, static_cast<__mmask8>(-1), _MM_FROUND_CUR_DIRECTION);
#endif
#endif
    }
  }

  static V abs(V x) {
    const Mask no_sign = make<Mask>([](int) { return INT64_MAX; });
    return reinterpret_cast<V>(reinterpret_cast<Mask>(x) & no_sign);
  }

  // W records of N doubles, p[0 .. W N), as N values, one per component: c[d][l] =
  // p[N l + d]; and back (N = 2, 3). Lane l of component d is element s = N l + d of the
  // N loaded vectors taken as one sequence; for N = 3 the first two vectors' elements are
  // picked first, then the third's.
  template <int N>
  static void load_records(const double* p, V* c) {
    static_assert(N == 2 || N == 3);
    if constexpr (N == 3) {
      const V a = load(p), b = load(p + W), e = load(p + 2 * W);
      for (int d = 0; d < 3; ++d) {
        const Mask from_ab = make<Mask>([d](int l) { return 3 * l + d < 2 * W ? 3 * l + d : 0; });
        const Mask with_e = make<Mask>([d](int l) { return 3 * l + d < 2 * W ? l : 3 * l + d - W; });
        c[d] = shuffle(shuffle(a, b, from_ab), e, with_e);
      }
    } else {
      const V a = load(p), b = load(p + W);
      for (int d = 0; d < 2; ++d) c[d] = shuffle(a, b, make<Mask>([d](int l) { return 2 * l + d; }));
    }
  }
  // Element m of stored vector s is p[s W + m] = c[d][l] with s W + m = N l + d.
  template <int N>
  static void store_records(double* p, const V* c) {
    static_assert(N == 2 || N == 3);
    for (int s = 0; s < N; ++s) {
      const Mask from_01 = make<Mask>([s](int m) {
        const int q = s * W + m, d = q % N, l = q / N;
        return d < 2 ? d * W + l : 0;
      });
      V out = shuffle(c[0], c[1], from_01);
      if constexpr (N == 3) {
        const Mask with_2 = make<Mask>([s](int m) {
          const int q = s * W + m, d = q % N, l = q / N;
          return d < 2 ? m : W + l;
        });
        out = shuffle(out, c[2], with_2);
      }
      store(p + s * W, out);
    }
  }
};

// r[l] = {a[l], b[l], c[l], d[l]}
inline void transpose(V4 a, V4 b, V4 c, V4 d, V4* r) {
  const V4 ab02 = shuffle(a, b, Mask4{0, 4, 2, 6}), ab13 = shuffle(a, b, Mask4{1, 5, 3, 7});
  const V4 cd02 = shuffle(c, d, Mask4{0, 4, 2, 6}), cd13 = shuffle(c, d, Mask4{1, 5, 3, 7});
  r[0] = shuffle(ab02, cd02, Mask4{0, 1, 4, 5});
  r[1] = shuffle(ab13, cd13, Mask4{0, 1, 4, 5});
  r[2] = shuffle(ab02, cd02, Mask4{2, 3, 6, 7});
  r[3] = shuffle(ab13, cd13, Mask4{2, 3, 6, 7});
}

}  // namespace crater::lanes

namespace crater {

// std::sqrt, and the same lane by lane: for arithmetic written once for single doubles and
// for lanes (HertzContact::pair_scale)
inline double square_root(double x) { return std::sqrt(x); }
inline lanes::V4 square_root(lanes::V4 x) { return lanes::Lanes<4>::sqrt(x); }
#ifdef __AVX512F__
inline lanes::V8 square_root(lanes::V8 x) { return lanes::Lanes<8>::sqrt(x); }
#endif

}  // namespace crater
