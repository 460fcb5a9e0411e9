// sipline::Interval — closed real intervals on doubles with outward rounding.
//
// An Interval [a, b] (a <= b, both doubles, possibly infinite) stands for every real x with
// a <= x <= b. Every operation returns an interval that contains the exact result of the real
// operation applied to every pair of points of its arguments (inclusion property). Arithmetic is
// Boost.Interval with sipline's rounding policy (detail/rounding.hpp: round-to-nearest, then one
// ulp outward); the elementary functions widen libm's results outward by detail::kLibmUlps and
// split the argument into monotonic pieces (sin/cos locate the extrema inside the argument
// rigorously, for any width and magnitude).
//
// Checking policy: an operation never returns a silently wrong bound. Building an empty interval
// (a > b), a NaN bound, division by an interval containing 0, log of an interval reaching 0 or
// below, sqrt of an interval with negative part, or an operation whose bound becomes NaN
// (inf - inf, 0 * inf) throws std::domain_error naming the operation and the operands.
#pragma once

#include <boost/numeric/interval.hpp>
#include <iosfwd>
#include <string>

#include "sipline/taylor/detail/rounding.hpp"
#include "sipline/taylor/fwd.hpp"

namespace sipline {

namespace detail {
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
}  // namespace detail

class Interval {
 public:
  // The point 0.
  Interval() noexcept : v_(0.0, 0.0, true) {}
  // The point v (implicit, so generic code can mix doubles and intervals). NaN: domain_error.
  Interval(double v);  // NOLINT(google-explicit-constructor)
  // [lo, hi]. Requires lo <= hi and neither NaN, else domain_error.
  Interval(double lo, double hi);

  // The real line [-inf, +inf].
  static Interval whole() noexcept;

  double lower() const noexcept { return v_.lower(); }
  double upper() const noexcept { return v_.upper(); }
  // A double inside the interval (the midpoint rounded to nearest; 0 for the whole line).
  double mid() const noexcept;
  // An upper bound of the half-width.
  double rad() const noexcept;

  Interval& operator+=(const Interval& y);
  Interval& operator-=(const Interval& y);
  Interval& operator*=(const Interval& y);
  Interval& operator/=(const Interval& y);

  const detail::BoostInterval& boost() const noexcept { return v_; }
  // Wraps a Boost result; checks that no bound became NaN (names `op` in the error).
  static Interval fromBoost(const detail::BoostInterval& v, const char* op);

 private:
  struct Unchecked {};
  Interval(double lo, double hi, Unchecked) noexcept : v_(lo, hi, true) {}
  detail::BoostInterval v_;
};

// Accessors (free functions, as in Boost.Interval).
inline double lower(const Interval& x) noexcept { return x.lower(); }
inline double upper(const Interval& x) noexcept { return x.upper(); }
inline double mid(const Interval& x) noexcept { return x.mid(); }
inline double rad(const Interval& x) noexcept { return x.rad(); }
// Upper bound of b - a.
inline double width(const Interval& x) noexcept {
  return detail::nextUp(x.upper() - x.lower());
}
// Upper bound of max |x|.
inline double mag(const Interval& x) noexcept {
  return std::fmax(std::fabs(x.lower()), std::fabs(x.upper()));
}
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
inline bool containsZero(const Interval& x) noexcept { return x.lower() <= 0.0 && 0.0 <= x.upper(); }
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
Interval square(const Interval& x);  // x^2 (a dependency-free square: [0, ...] for 0 in x)
Interval pow(const Interval& x, int n);  // integer power; n < 0 needs 0 not in x
Interval inv(const Interval& x);     // 1/x, 0 not in x
Interval sqrt(const Interval& x);    // x >= 0
Interval exp(const Interval& x);
Interval log(const Interval& x);     // x > 0
Interval sin(const Interval& x);
Interval cos(const Interval& x);
Interval tan(const Interval& x);     // no pole k pi + pi/2 inside x
Interval atan(const Interval& x);
Interval asin(const Interval& x);    // x within [-1, 1]
Interval acos(const Interval& x);    // x within [-1, 1]
Interval sinh(const Interval& x);
Interval cosh(const Interval& x);
Interval tanh(const Interval& x);

// Enclosure of pi.
Interval pi();

std::ostream& operator<<(std::ostream& os, const Interval& x);
std::string toString(const Interval& x);

// ---- inline definitions of the hot arithmetic ----

inline Interval::Interval(double v) : v_(v, v, true) {
  if (v != v) detail::throwDomain("Interval: NaN value");
}

inline Interval Interval::fromBoost(const detail::BoostInterval& v, const char* op) {
  if (v.lower() != v.lower() || v.upper() != v.upper()) {
    detail::throwDomain(std::string("Interval: ") + op + " produced a NaN bound (inf - inf or 0 * inf)");
  }
  return {v.lower(), v.upper(), Unchecked{}};
}

inline Interval operator-(const Interval& x) { return Interval::fromBoost(-x.boost(), "negation"); }
inline Interval operator+(const Interval& x, const Interval& y) {
  return Interval::fromBoost(x.boost() + y.boost(), "addition");
}
inline Interval operator-(const Interval& x, const Interval& y) {
  return Interval::fromBoost(x.boost() - y.boost(), "subtraction");
}
inline Interval operator*(const Interval& x, const Interval& y) {
  return Interval::fromBoost(x.boost() * y.boost(), "multiplication");
}
inline Interval& Interval::operator+=(const Interval& y) { return *this = *this + y; }
inline Interval& Interval::operator-=(const Interval& y) { return *this = *this - y; }
inline Interval& Interval::operator*=(const Interval& y) { return *this = *this * y; }
inline Interval& Interval::operator/=(const Interval& y) { return *this = *this / y; }

}  // namespace sipline
