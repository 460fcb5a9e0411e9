// sipline::rounding — outward rounding of double bounds without changing the FPU rounding mode.
//
// Public: the layers above taylor (bspline's Bernstein bounds, span models) round their own
// bounds with these helpers, so that one place decides how a bound is rounded.
//
// Every bound sipline computes is first computed in the default round-to-nearest mode and then
// moved outward: by one ulp for the IEEE-754 basic operations (whose round-to-nearest result is
// within half an ulp of the exact value), and by kLibmUlps for libm's transcendental functions
// (glibc documents at most 1-2 ulp for exp, log, sin, cos, atan, sinh, ... on x86-64). This is
// the one place that decides how a bound is rounded. It does not depend on -frounding-math,
// cannot be undone by constant folding (folding also rounds to nearest) and costs no mode switch.
//
// Preconditions, checked at compile time where possible: IEEE binary64 doubles, SSE2 arithmetic
// (no x87 excess precision), no -ffast-math, no FMA contraction (-ffp-contract=off, which the
// sipline::taylor target sets for its consumers), and the rounding mode left at round-to-nearest.
#pragma once

#include <bit>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <limits>

#if defined(__FAST_MATH__)
#error "sipline's rigorous arithmetic is incompatible with -ffast-math"
#endif
#if defined(__FLT_EVAL_METHOD__) && __FLT_EVAL_METHOD__ != 0
#error "sipline needs FLT_EVAL_METHOD == 0 (SSE2 doubles, no x87 excess precision)"
#endif
static_assert(std::numeric_limits<double>::is_iec559, "sipline needs IEEE-754 doubles");

// Forces inlining of the few tiny hot operations (bound rounding, interval + - *) into the
// Taylor-model loops, where the compiler's size heuristics would otherwise emit calls.
#if defined(__GNUC__)
#define SIPLINE_HOT_INLINE [[gnu::always_inline]] inline
#else
#define SIPLINE_HOT_INLINE inline
#endif

namespace sipline::rounding {

// Unit roundoff of round-to-nearest binary64.
inline constexpr double kUnitRoundoff = 0x1p-53;
// Ulps by which a libm result is widened on each side (twice glibc's documented worst case).
inline constexpr int kLibmUlps = 4;
// An absolute slack that dominates any accumulation of underflow errors (each at most half the
// smallest subnormal) in the error sums of a Taylor-model operation, and is still negligible.
inline constexpr double kTiny = 0x1p-1000;
// Relative inflation applied to a floating-point sum of non-negative error terms so that it is an
// upper bound of the exact sum: covers (1 + u)^n for any n below 2^12 terms.
inline constexpr double kSumInflation = 1.0 + 0x1p-40;

// The next double above x (x itself for +inf and NaN). Branch-free: on the sign-magnitude bit
// pattern one step up is +1 for x >= +0 and -1 for x < 0; x + 0.0 turns -0 into +0 (round to
// nearest), whose successor is the smallest subnormal; -inf steps to -DBL_MAX.
SIPLINE_HOT_INLINE double nextUp(double x) noexcept {
  const auto bits = std::bit_cast<std::int64_t>(x + 0.0);
  const double up = std::bit_cast<double>(bits + (bits >= 0 ? 1 : -1));
  return x < std::numeric_limits<double>::infinity() ? up : x;  // +inf or NaN: unchanged
}

// min and max of two non-NaN doubles, in the form compilers map to minsd/maxsd (no branch).
SIPLINE_HOT_INLINE double minOf(double a, double b) noexcept { return b < a ? b : a; }
SIPLINE_HOT_INLINE double maxOf(double a, double b) noexcept { return a < b ? b : a; }

// The next double below x (x itself for -inf and NaN).
SIPLINE_HOT_INLINE double nextDown(double x) noexcept { return -nextUp(-x); }

inline double stepUp(double x, int ulps) noexcept {
  for (int i = 0; i < ulps; ++i) x = nextUp(x);
  return x;
}
inline double stepDown(double x, int ulps) noexcept {
  for (int i = 0; i < ulps; ++i) x = nextDown(x);
  return x;
}

// An upper bound of the exact sum of non-negative error terms whose floating-point sum is s
// (at most a few thousand terms): inflation for the additions' rounding, plus underflow slack.
inline double errorBound(double s) noexcept { return s * kSumInflation + kTiny; }

// Boost.Interval rounding policy: round-to-nearest then one ulp outward. Only the arithmetic
// members are used; sipline implements the transcendental functions itself (interval.cpp).
struct RoundNearestOutward {
  void init() {}
  template <class U>
  double conv_down(const U& v) {  // NOLINT(readability-identifier-naming): Boost's interface
    return static_cast<double>(v);
  }
  template <class U>
  double conv_up(const U& v) {  // NOLINT(readability-identifier-naming)
    return static_cast<double>(v);
  }
  // NOLINTBEGIN(readability-identifier-naming): names fixed by Boost.Interval.
  double add_down(double x, double y) { return nextDown(x + y); }
  double add_up(double x, double y) { return nextUp(x + y); }
  double sub_down(double x, double y) { return nextDown(x - y); }
  double sub_up(double x, double y) { return nextUp(x - y); }
  double mul_down(double x, double y) { return nextDown(x * y); }
  double mul_up(double x, double y) { return nextUp(x * y); }
  double div_down(double x, double y) { return nextDown(x / y); }
  double div_up(double x, double y) { return nextUp(x / y); }
  double median(double x, double y) { return 0.5 * x + 0.5 * y; }
  double sqrt_down(double x) { return x <= 0.0 ? 0.0 : nextDown(std::sqrt(x)); }
  double sqrt_up(double x) { return nextUp(std::sqrt(x)); }
  double int_down(double x) { return std::floor(x); }
  double int_up(double x) { return std::ceil(x); }
  // NOLINTEND(readability-identifier-naming)
  // Boost's save_state<> protocol: nothing to save, the mode is never changed.
  using unprotected_rounding = RoundNearestOutward;  // NOLINT(readability-identifier-naming)
};

}  // namespace sipline::rounding
