// sipline::Interval — closed real intervals on doubles with outward rounding.
//
// An Interval [a, b] (a <= b, both doubles, possibly infinite) stands for every real x with
// a <= x <= b. Every operation returns an interval that contains the exact result of the real
// operation applied to every pair of points of its arguments (inclusion property). Storage and
// the less frequent operations are Boost.Interval with sipline's rounding policy
// (rounding.hpp: round-to-nearest, then one ulp outward); the hot + - * apply the same rule
// inline on the bounds, with bit-identical results to Boost's. The elementary functions split the
// argument into monotonic pieces (sin/cos locate the extrema inside the argument rigorously, for
// any width and magnitude) and take each piece's end values from the calling thread's backend
// (elementary.hpp): libm widened by rounding::kLibmUlps (the default), or MPFR correctly rounded
// with directed rounding.
//
// Checking policy: an operation never returns a silently wrong bound. Building an empty interval
// (a > b), a NaN bound, division by an interval containing 0, log of an interval reaching 0 or
// below, sqrt of an interval with negative part, or an operation whose bound becomes NaN
// (inf - inf, 0 * inf) throws std::domain_error naming the operation and the operands.
#pragma once

#include <boost/numeric/interval.hpp>
#include <iosfwd>
#include <string>

#include "sipline/taylor/elementary.hpp"
#include "sipline/taylor/fwd.hpp"
#include "sipline/taylor/rounding.hpp"

namespace sipline {

// The taylor layer's private helpers (installed, not part of the API). They round with the public
// helpers of rounding.hpp.
namespace taylor::detail {
using namespace sipline::rounding;  // NOLINT(google-build-using-namespace)

// Boost.Interval checking policy: creating an empty interval or a NaN bound is an error.
struct CheckingThrow {
  // NOLINTBEGIN(readability-identifier-naming): names fixed by Boost.Interval.
  static double pos_inf() { return std::numeric_limits<double>::infinity(); }
  static double neg_inf() { return -std::numeric_limits<double>::infinity(); }
  [[noreturn]] static double nan();
  static bool is_nan(double x) { return x != x; }
  [[noreturn]] static double empty_lower();
  [[noreturn]] static double empty_upper();
  static bool is_empty(double l, double u) { return !(l <= u); }
  // NOLINTEND(readability-identifier-naming)
};
using BoostInterval = boost::numeric::interval<
    double, boost::numeric::interval_lib::policies<RoundNearestOutward, CheckingThrow>>;

[[noreturn]] void throwDomain(const std::string& what);
// The error of Interval(lo, hi) for !(lo <= hi): a NaN bound or an empty interval.
[[noreturn]] void throwBadBounds(double lo, double hi);
// The error of an operation `op` whose bound became NaN.
[[noreturn]] void throwNanBound(const char* op);
}  // namespace taylor::detail

class Interval {
 public:
  // The point 0.
  Interval() noexcept : v_(0.0, 0.0, true) {}
  // The point v (implicit, so generic code can mix doubles and intervals). NaN: domain_error.
  Interval(double v);  // NOLINT(google-explicit-constructor)
  // [lo, hi]. Requires lo <= hi and neither NaN, else domain_error.
  Interval(double lo, double hi) : v_(lo, hi, true) {
    if (!(lo <= hi)) taylor::detail::throwBadBounds(lo, hi);  // one comparison: false for NaN too
  }

  // The real line [-inf, +inf].
  static Interval whole() noexcept;

  double lower() const noexcept { return v_.lower(); }
  double upper() const noexcept { return v_.upper(); }
  // A double inside the interval (the midpoint rounded to nearest; 0 for the whole line).
  double mid() const noexcept;
  // An upper bound of the half-width.
  double rad() const noexcept;
  // An upper bound of max |x|.
  double mag() const noexcept {
    const double a = std::fabs(v_.lower()), b = std::fabs(v_.upper());
    return a < b ? b : a;  // bounds are never NaN: a plain max
  }

  Interval& operator+=(const Interval& y);
  Interval& operator-=(const Interval& y);
  Interval& operator*=(const Interval& y);
  Interval& operator/=(const Interval& y);

  const taylor::detail::BoostInterval& boost() const noexcept { return v_; }
  // Wraps a Boost result; checks that no bound became NaN (names `op` in the error).
  static Interval fromBoost(const taylor::detail::BoostInterval& v, const char* op);
  // [nextDown(lo), nextUp(hi)]: encloses exact bounds whose round-to-nearest values (one rounding
  // each) are lo <= hi. A NaN bound or lo > hi: domain_error.
  SIPLINE_HOT_INLINE static Interval outward(double lo, double hi) {
    if (!(lo <= hi)) taylor::detail::throwBadBounds(lo, hi);
    return {rounding::nextDown(lo), rounding::nextUp(hi), Unchecked{}};
  }

 private:
  struct Unchecked {};
  Interval(double lo, double hi, Unchecked) noexcept : v_(lo, hi, true) {}
  // [lo, hi] moved one ulp outward, for round-to-nearest results lo <= hi of the exact bounds;
  // domain_error naming `op` when a bound is NaN (then !(lo <= hi)).
  SIPLINE_HOT_INLINE static Interval outward(double lo, double hi, const char* op) {
    if (!(lo <= hi)) taylor::detail::throwNanBound(op);
    return {rounding::nextDown(lo), rounding::nextUp(hi), Unchecked{}};
  }
  double midSlow() const noexcept;  // mid() of an interval with an infinite bound
  friend Interval operator-(const Interval& x);
  friend Interval operator+(const Interval& x, const Interval& y);
  friend Interval operator-(const Interval& x, const Interval& y);
  friend Interval operator*(const Interval& x, const Interval& y);
  taylor::detail::BoostInterval v_;
};

// Accessors (free functions, as in Boost.Interval).
inline double lower(const Interval& x) noexcept { return x.lower(); }
inline double upper(const Interval& x) noexcept { return x.upper(); }
inline double mid(const Interval& x) noexcept { return x.mid(); }
inline double rad(const Interval& x) noexcept { return x.rad(); }
// Upper bound of b - a.
inline double width(const Interval& x) noexcept { return rounding::nextUp(x.upper() - x.lower()); }
// Upper bound of max |x|.
inline double mag(const Interval& x) noexcept { return x.mag(); }
// The smallest interval containing both.
Interval hull(const Interval& a, const Interval& b);
// The intersection; domain_error when it is empty.
Interval intersect(const Interval& a, const Interval& b);
// Is the real v inside x?
inline bool contains(const Interval& x, double v) noexcept {
  return x.lower() <= v && v <= x.upper();
}
// Is y a subset of x?
inline bool contains(const Interval& x, const Interval& y) noexcept {
  return x.lower() <= y.lower() && y.upper() <= x.upper();
}
inline bool containsZero(const Interval& x) noexcept {
  return x.lower() <= 0.0 && 0.0 <= x.upper();
}
// Exact equality of the bounds.
inline bool operator==(const Interval& a, const Interval& b) noexcept {
  return a.lower() == b.lower() && a.upper() == b.upper();
}
inline bool operator!=(const Interval& a, const Interval& b) noexcept { return !(a == b); }

// Arithmetic: the inclusion property holds for every operation.
Interval operator-(const Interval& x);
Interval operator+(const Interval& x, const Interval& y);
Interval operator-(const Interval& x, const Interval& y);
Interval operator*(const Interval& x, const Interval& y);
// domain_error when y contains 0.
Interval operator/(const Interval& x, const Interval& y);

// Elementary functions. Each comment states its domain; outside it, domain_error.
Interval abs(const Interval& x);
Interval square(const Interval& x);      // x^2 (a dependency-free square: [0, ...] for 0 in x)
Interval pow(const Interval& x, int n);  // integer power; n < 0 needs 0 not in x
// x^y for a double y: an integral y (as 2.0) is the integer power above, any other y the real
// power below (x > 0, or x >= 0 with y > 0); a NaN or infinite y is a domain_error. Without it
// pow(x, 2.5) would silently convert 2.5 to the int 2.
Interval pow(const Interval& x, double y);
Interval inv(const Interval& x);   // 1/x, 0 not in x
Interval sqrt(const Interval& x);  // x >= 0
Interval exp(const Interval& x);
Interval log(const Interval& x);  // x > 0
Interval sin(const Interval& x);
Interval cos(const Interval& x);
Interval tan(const Interval& x);  // no pole k pi + pi/2 inside x
Interval atan(const Interval& x);
// The angle of the point (x, y) in [-pi, pi] (C's atan2 convention, atan2(0, 0) = 0), over the
// box y x x. A box that crosses or touches the negative x axis from below (the branch cut), and
// so every box with the origin inside, gives [-pi, pi].
Interval atan2(const Interval& y, const Interval& x);
// x^y for real y: x > 0, or x >= 0 with y > 0.
Interval pow(const Interval& x, const Interval& y);
Interval asin(const Interval& x);  // x within [-1, 1]
Interval acos(const Interval& x);  // x within [-1, 1]
Interval sinh(const Interval& x);
Interval cosh(const Interval& x);
Interval tanh(const Interval& x);

// Enclosure of pi.
Interval pi();

std::ostream& operator<<(std::ostream& os, const Interval& x);
std::string toString(const Interval& x);

// ---- inline definitions of the hot arithmetic ----

inline Interval::Interval(double v) : v_(v, v, true) {
  if (v != v) taylor::detail::throwDomain("Interval: NaN value");
}

inline Interval Interval::fromBoost(const taylor::detail::BoostInterval& v, const char* op) {
  if (v.lower() != v.lower() || v.upper() != v.upper()) {
    taylor::detail::throwDomain(std::string("Interval: ") + op +
                                " produced a NaN bound (inf - inf or 0 * inf)");
  }
  return {v.lower(), v.upper(), Unchecked{}};
}

inline double Interval::mid() const noexcept {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double lo = lower(), hi = upper();
  if (!(-kInf < lo && hi < kInf)) return midSlow();
  // 0.5 lo + 0.5 hi lies in [lo, hi] except when halving a subnormal rounds: clamp.
  const double m = 0.5 * lo + 0.5 * hi;
  const double m_lo = m < lo ? lo : m;
  return m_lo > hi ? hi : m_lo;
}

inline double Interval::rad() const noexcept {
  const double m = mid();
  const double a = upper() - m, b = m - lower();
  return rounding::nextUp(a > b ? a : b);
}

// The hot arithmetic, inline on the bounds: each bound's round-to-nearest value moved one ulp
// outward (Interval::outward). Valid intervals have no NaN bound, so a NaN bound comes only from
// inf - inf (or 0 * inf) and throws.

// Exact: negation commutes with rounding.
SIPLINE_HOT_INLINE Interval operator-(const Interval& x) {
  return {-x.upper(), -x.lower(), Interval::Unchecked{}};
}
// [xl + yl, xu + yu].
SIPLINE_HOT_INLINE Interval operator+(const Interval& x, const Interval& y) {
  return Interval::outward(x.lower() + y.lower(), x.upper() + y.upper(), "addition");
}
// [xl - yu, xu - yl].
SIPLINE_HOT_INLINE Interval operator-(const Interval& x, const Interval& y) {
  return Interval::outward(x.lower() - y.upper(), x.upper() - y.lower(), "subtraction");
}
namespace taylor::detail {
// Boost.Interval's sign-case analysis (interval.cpp), for the cases the four-product rule leaves.
Interval multiplyCases(const Interval& x, const Interval& y);
}  // namespace taylor::detail
// The product's bounds are the min and max of the four corner products (x y is bilinear), and
// rounding to nearest is monotonic, so the min/max of the rounded corners are the rounded bounds:
// the bounds Boost's case analysis picks by sign. That analysis still takes the rare cases: a NaN
// corner (0 * inf; Boost never multiplies a zero bound by an infinite one), corners of both
// infinite signs or an overflowing corner (Boost gives its usual bounds), and all-zero corners (a
// factor [0, 0] gives Boost's exact [0, 0], not one ulp around 0).
SIPLINE_HOT_INLINE Interval operator*(const Interval& x, const Interval& y) {
  const double a = x.lower() * y.lower(), b = x.lower() * y.upper();
  const double c = x.upper() * y.lower(), d = x.upper() * y.upper();
  const double lo = rounding::minOf(rounding::minOf(a, b), rounding::minOf(c, d));
  const double hi = rounding::maxOf(rounding::maxOf(a, b), rounding::maxOf(c, d));
  // One test for the rare cases: q > 0 fails when the corners' sum is not finite or lo = hi = 0.
  const double sum = a + b + c + d;
  const double q = (std::fabs(lo) + std::fabs(hi)) + (sum - sum);
  if (!(q > 0.0)) return taylor::detail::multiplyCases(x, y);
  return {rounding::nextDown(lo), rounding::nextUp(hi), Interval::Unchecked{}};
}
SIPLINE_HOT_INLINE Interval& Interval::operator+=(const Interval& y) { return *this = *this + y; }
SIPLINE_HOT_INLINE Interval& Interval::operator-=(const Interval& y) { return *this = *this - y; }
SIPLINE_HOT_INLINE Interval& Interval::operator*=(const Interval& y) { return *this = *this * y; }
inline Interval& Interval::operator/=(const Interval& y) { return *this = *this / y; }

}  // namespace sipline
