#pragma once
// SIMD lanes for the face kernels (issue 12, "vectorise across cells"): a kernel written once over a
// value type T runs with T = double (one face: the tail of a line, the tests, a GPU thread later) and
// with T = Lanes, consecutive faces of an i-line in the lanes of one register (2 with SSE2, 4 with AVX2,
// 8 with AVX-512: std::experimental::simd's native width for the build's target). Branches become
// selects; every lane does the scalar path's operations in the same order, so the two agree to the bit
// when the compiler contracts neither into fused multiply-adds.

#include <cmath>
#if defined(__AVX512F__)
#include <immintrin.h>
#endif
#include <experimental/simd>
#include <type_traits>

namespace freeflight::flow {

namespace stdx = std::experimental;
using Lanes = stdx::native_simd<double>;

// The scalar and the lane forms of what the generic kernels use beside + - * /.
inline double select(bool m, double a, double b) { return m ? a : b; }
inline Lanes select(const Lanes::mask_type& m, const Lanes& a, const Lanes& b) {
  Lanes r = b;
  stdx::where(m, r) = a;
  return r;
}
inline double sqrt_of(double x) { return std::sqrt(x); }
#if defined(__AVX512F__) && defined(__GNUC__) && !defined(__clang__) && __GNUC__ < 13
// GCC 12's _mm512_sqrt_pd, which stdx::sqrt calls on 8 lanes, merges into _mm512_undefined_pd() and
// then warns that it is used uninitialised (GCC bug 105593, fixed in 13). The masked form with every lane
// selected is the same instruction, merging into x.
inline Lanes sqrt_of(const Lanes& x) {
  if constexpr (Lanes::size() == 8) {
    const __m512d v = static_cast<__m512d>(x);
    return Lanes(_mm512_mask_sqrt_pd(v, __mmask8(0xFF), v));
  } else {
    return stdx::sqrt(x);
  }
}
#else
inline Lanes sqrt_of(const Lanes& x) { return stdx::sqrt(x); }
#endif
inline double abs_of(double x) { return std::abs(x); }
inline Lanes abs_of(const Lanes& x) { return stdx::abs(x); }
inline double min_of(double a, double b) { return a < b ? a : b; }
inline Lanes min_of(const Lanes& a, const Lanes& b) { return select(a < b, a, b); }
inline double max_of(double a, double b) { return a > b ? a : b; }
inline Lanes max_of(const Lanes& a, const Lanes& b) { return select(a > b, a, b); }
// Whether any lane's condition holds.
inline bool any_lane(bool m) { return m; }
inline bool any_lane(const Lanes::mask_type& m) { return stdx::any_of(m); }

template <class T>
T load_lanes(const double* p);
template <>
inline double load_lanes<double>(const double* p) {
  return *p;
}
template <>
inline Lanes load_lanes<Lanes>(const double* p) {
  return Lanes(p, stdx::element_aligned);
}
inline void store_lanes(double* p, double v) { *p = v; }
inline void store_lanes(double* p, const Lanes& v) { v.copy_to(p, stdx::element_aligned); }

// Lane l of a value (the value itself for one face).
inline double lane_of(double x, int) { return x; }
inline double lane_of(const Lanes& x, int l) { return x[l]; }

// How many faces one T holds.
template <class T>
constexpr int lane_count() {
  if constexpr (std::is_same_v<T, double>)
    return 1;
  else
    return int(T::size());
}

}  // namespace freeflight::flow
