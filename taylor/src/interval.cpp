// Elementary functions on sipline::Interval: libm results widened outward, monotonic pieces and
// rigorously located extrema. See interval.hpp for the contract.
#include <cmath>
#include <iomanip>
#include <limits>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "sipline/taylor/interval.hpp"

namespace sipline {

namespace taylor::detail {

void throwDomain(const std::string& what) { throw std::domain_error("sipline::" + what); }

void throwBadBounds(double lo, double hi) {
  if (lo != lo || hi != hi) throwDomain("Interval: NaN bound");
  throwDomain("Interval: empty interval [" + std::to_string(lo) + ", " + std::to_string(hi) +
              "] (lower > upper)");
}

void throwNanBound(const char* op) {
  throwDomain(std::string("Interval: ") + op + " produced a NaN bound (inf - inf or 0 * inf)");
}

Interval multiplyCases(const Interval& x, const Interval& y) {
  return Interval::fromBoost(x.boost() * y.boost(), "multiplication");
}

double CheckingThrow::nan() { throwDomain("Interval: NaN bound"); }
double CheckingThrow::empty_lower() { throwDomain("Interval: empty interval (lower > upper)"); }
double CheckingThrow::empty_upper() { throwDomain("Interval: empty interval (lower > upper)"); }

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// libm's f(x), moved kLibmUlps outward.
double libmDown(double v) { return stepDown(v, kLibmUlps); }
double libmUp(double v) { return stepUp(v, kLibmUlps); }

// Both bounds of an increasing function f on [lo, hi], widened, clamped to [fmin, fmax].
template <class F>
Interval increasing(const Interval& x, F f, double fmin, double fmax) {
  const double lo = std::fmax(libmDown(f(x.lower())), fmin);
  const double hi = std::fmin(libmUp(f(x.upper())), fmax);
  return {lo, hi};
}

// pi = 3.14159265358979323846..., the double nearest is below it.
constexpr double kPiLo = 3.141592653589793115997963468544185161590576171875;
constexpr double kPiHi = 3.141592653589793560087173318606801331043243408203125;

}  // namespace
}  // namespace taylor::detail

using taylor::detail::kPiHi;
using taylor::detail::kPiLo;

Interval Interval::whole() noexcept {
  return {-taylor::detail::kInf, taylor::detail::kInf, Unchecked{}};
}

double Interval::midSlow() const noexcept {
  const double lo = lower(), hi = upper();
  if (lo == -taylor::detail::kInf && hi == taylor::detail::kInf) return 0.0;
  if (lo == -taylor::detail::kInf) return hi > 0.0 ? 0.0 : hi;
  return lo < 0.0 ? 0.0 : lo;  // hi == +inf
}

Interval hull(const Interval& a, const Interval& b) {
  return {std::fmin(a.lower(), b.lower()), std::fmax(a.upper(), b.upper())};
}

Interval intersect(const Interval& a, const Interval& b) {
  const double lo = std::fmax(a.lower(), b.lower());
  const double hi = std::fmin(a.upper(), b.upper());
  if (!(lo <= hi)) {
    taylor::detail::throwDomain("intersect: " + toString(a) + " and " + toString(b) +
                                " are disjoint");
  }
  return {lo, hi};
}

Interval operator/(const Interval& x, const Interval& y) {
  if (containsZero(y)) {
    taylor::detail::throwDomain("Interval: division by " + toString(y) + ", which contains 0");
  }
  return Interval::fromBoost(x.boost() / y.boost(), "division");
}

Interval abs(const Interval& x) {
  return Interval::fromBoost(boost::numeric::abs(x.boost()), "abs");
}

Interval square(const Interval& x) {
  return Interval::fromBoost(boost::numeric::square(x.boost()), "square");
}

Interval pow(const Interval& x, int n) {
  if (n == 0) return Interval(1.0);
  if (n < 0) {
    if (containsZero(x)) {
      taylor::detail::throwDomain("Interval: pow(" + toString(x) + ", " + std::to_string(n) +
                                  ") of an interval containing 0");
    }
    return inv(pow(x, -n));
  }
  return Interval::fromBoost(boost::numeric::pow(x.boost(), n), "pow");
}

Interval inv(const Interval& x) { return Interval(1.0) / x; }

Interval sqrt(const Interval& x) {
  if (x.lower() < 0.0) {
    taylor::detail::throwDomain("Interval: sqrt of " + toString(x) + ", which has a negative part");
  }
  const double lo =
      x.lower() == 0.0 ? 0.0 : std::fmax(0.0, rounding::nextDown(std::sqrt(x.lower())));
  return {lo, rounding::nextUp(std::sqrt(x.upper()))};
}

Interval exp(const Interval& x) {
  return taylor::detail::increasing(
      x, [](double v) { return std::exp(v); }, 0.0, taylor::detail::kInf);
}

Interval log(const Interval& x) {
  if (!(x.lower() > 0.0)) {
    taylor::detail::throwDomain("Interval: log of " + toString(x) + ", which is not positive");
  }
  return taylor::detail::increasing(
      x, [](double v) { return std::log(v); }, -taylor::detail::kInf, taylor::detail::kInf);
}

Interval pi() { return {kPiLo, kPiHi}; }

namespace {

// sin or cos on x. The extrema of cos are at m*pi (value (-1)^m), those of sin at (m + 1/2)*pi
// (value (-1)^m). Each candidate extremum near x is enclosed rigorously ((m + offset) * [pi]);
// when that enclosure meets x the extremum's value is taken as a bound. Endpoint values come from
// libm on the original (unreduced) endpoints: glibc reduces arguments exactly.
Interval trig(const Interval& x, bool is_sin) {
  const auto f = [is_sin](double v) { return is_sin ? std::sin(v) : std::cos(v); };
  const double lo = x.lower(), hi = x.upper();
  const Interval unit(-1.0, 1.0);
  if (!std::isfinite(lo) || !std::isfinite(hi)) return unit;
  if (lo == hi) {
    const double v = f(lo);
    return {std::fmax(-1.0, taylor::detail::libmDown(v)),
            std::fmin(1.0, taylor::detail::libmUp(v))};
  }
  // A full period, or magnitudes where the candidate search below would lose its precision.
  if (hi - lo >= 6.28 || std::fmax(std::fabs(lo), std::fabs(hi)) > 0x1p40) return unit;
  double fmin = std::fmin(taylor::detail::libmDown(f(lo)), taylor::detail::libmDown(f(hi)));
  double fmax = std::fmax(taylor::detail::libmUp(f(lo)), taylor::detail::libmUp(f(hi)));
  const double offset = is_sin ? 0.5 : 0.0;
  const auto m0 = static_cast<long long>(std::floor(lo / kPiLo - offset)) - 1;
  const auto m1 = static_cast<long long>(std::floor(hi / kPiLo - offset)) + 1;
  for (long long m = m0; m <= m1; ++m) {
    // Enclosure [e_lo, e_hi] of (m + offset) * pi (m + offset is exact below 2^51).
    const double k = static_cast<double>(m) + offset;
    const double e_lo = k >= 0.0 ? rounding::nextDown(k * kPiLo) : rounding::nextDown(k * kPiHi);
    const double e_hi = k >= 0.0 ? rounding::nextUp(k * kPiHi) : rounding::nextUp(k * kPiLo);
    if (e_hi >= lo && e_lo <= hi) {
      if (m % 2 == 0) {
        fmax = 1.0;
      } else {
        fmin = -1.0;
      }
    }
  }
  return {std::fmax(fmin, -1.0), std::fmin(fmax, 1.0)};
}

}  // namespace

Interval sin(const Interval& x) { return trig(x, true); }
Interval cos(const Interval& x) { return trig(x, false); }

Interval tan(const Interval& x) {
  const double lo = x.lower(), hi = x.upper();
  if (!std::isfinite(lo) || !std::isfinite(hi) || hi - lo >= 3.14 ||
      std::fmax(std::fabs(lo), std::fabs(hi)) > 0x1p40) {
    taylor::detail::throwDomain("Interval: tan of " + toString(x) + ", which may contain a pole");
  }
  const auto m0 = static_cast<long long>(std::floor(lo / kPiLo)) - 2;
  const auto m1 = static_cast<long long>(std::floor(hi / kPiLo)) + 2;
  for (long long m = m0; m <= m1; ++m) {
    const Interval pole = Interval(static_cast<double>(m) + 0.5) * pi();
    if (pole.upper() >= lo && pole.lower() <= hi) {
      taylor::detail::throwDomain("Interval: tan of " + toString(x) + ", which may contain a pole");
    }
  }
  return taylor::detail::increasing(
      x, [](double v) { return std::tan(v); }, -taylor::detail::kInf, taylor::detail::kInf);
}

Interval atan(const Interval& x) {
  const double half_pi = rounding::nextUp(0.5 * kPiHi);
  return taylor::detail::increasing(
      x, [](double v) { return std::atan(v); }, -half_pi, half_pi);
}

Interval asin(const Interval& x) {
  if (x.lower() < -1.0 || x.upper() > 1.0) {
    taylor::detail::throwDomain("Interval: asin of " + toString(x) + ", which leaves [-1, 1]");
  }
  const double half_pi = rounding::nextUp(0.5 * kPiHi);
  return taylor::detail::increasing(
      x, [](double v) { return std::asin(v); }, -half_pi, half_pi);
}

Interval acos(const Interval& x) {
  if (x.lower() < -1.0 || x.upper() > 1.0) {
    taylor::detail::throwDomain("Interval: acos of " + toString(x) + ", which leaves [-1, 1]");
  }
  // Decreasing.
  const double lo = std::fmax(0.0, taylor::detail::libmDown(std::acos(x.upper())));
  const double hi = std::fmin(kPiHi, taylor::detail::libmUp(std::acos(x.lower())));
  return {lo, hi};
}

Interval sinh(const Interval& x) {
  return taylor::detail::increasing(
      x, [](double v) { return std::sinh(v); }, -taylor::detail::kInf, taylor::detail::kInf);
}

Interval cosh(const Interval& x) {
  const double a = std::fabs(x.lower()), b = std::fabs(x.upper());
  const double hi = taylor::detail::libmUp(std::cosh(std::fmax(a, b)));
  const double lo =
      containsZero(x) ? 1.0 : std::fmax(1.0, taylor::detail::libmDown(std::cosh(std::fmin(a, b))));
  return {lo, hi};
}

Interval tanh(const Interval& x) {
  return taylor::detail::increasing(
      x, [](double v) { return std::tanh(v); }, -1.0, 1.0);
}

std::ostream& operator<<(std::ostream& os, const Interval& x) { return os << toString(x); }

std::string toString(const Interval& x) {
  std::ostringstream s;
  s << std::setprecision(17) << '[' << x.lower() << ", " << x.upper() << ']';
  return s.str();
}

}  // namespace sipline
