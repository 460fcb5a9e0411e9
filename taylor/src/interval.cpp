// Elementary functions on sipline::Interval: monotonic pieces and rigorously located extrema, with
// the bounds at the pieces' ends from the calling thread's backend (elementary.hpp): libm widened
// outward, or MPFR with directed rounding. See interval.hpp for the contract.
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "elementary_impl.hpp"
#include "sipline/common/number_text.hpp"
#include "sipline/taylor/elementary.hpp"
#include "sipline/taylor/interval.hpp"

namespace sipline {

using common::numberText;

namespace taylor::detail {

void throwDomain(const std::string& what) { throw std::domain_error("sipline::" + what); }

void throwBadBounds(double lo, double hi) {
  if (lo != lo || hi != hi) throwDomain("Interval: NaN bound");
  throwDomain("Interval: empty interval [" + numberText(lo) + ", " + numberText(hi) +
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

// pi = 3.14159265358979323846..., the double nearest is below it.
constexpr double kPiLo = 3.141592653589793115997963468544185161590576171875;
constexpr double kPiHi = 3.141592653589793560087173318606801331043243408203125;

thread_local ElementaryBackend t_backend = ElementaryBackend::libm_4ulp;

bool useMpfr() noexcept { return t_backend == ElementaryBackend::mpfr; }

double libmValue(Elementary f, double v) {
  switch (f) {
    case Elementary::exp:
      return std::exp(v);
    case Elementary::log:
      return std::log(v);
    case Elementary::sqrt:
      return std::sqrt(v);
    case Elementary::sin:
      return std::sin(v);
    case Elementary::cos:
      return std::cos(v);
    case Elementary::tan:
      return std::tan(v);
    case Elementary::atan:
      return std::atan(v);
    case Elementary::asin:
      return std::asin(v);
    case Elementary::acos:
      return std::acos(v);
    case Elementary::sinh:
      return std::sinh(v);
    case Elementary::cosh:
      return std::cosh(v);
    case Elementary::tanh:
      return std::tanh(v);
  }
  return v;  // unreachable
}

// Ulps by which the libm backend widens f: sqrt is an IEEE basic operation (correctly rounded,
// one ulp), the others libm functions (kLibmUlps).
int libmUlps(Elementary f) { return f == Elementary::sqrt ? 1 : kLibmUlps; }

// A double <= f(v), resp. >= f(v), from the thread's backend.
double down(Elementary f, double v) {
  if (useMpfr()) return mpfrBound(f, v, false);
  return stepDown(libmValue(f, v), libmUlps(f));
}
double up(Elementary f, double v) {
  if (useMpfr()) return mpfrBound(f, v, true);
  return stepUp(libmValue(f, v), libmUlps(f));
}

// Both bounds of f(v): *lo <= f(v) <= *hi.
void bounds(Elementary f, double v, double* lo, double* hi) {
  if (useMpfr()) return mpfrBounds(f, v, lo, hi);
  const double m = libmValue(f, v);
  *lo = stepDown(m, libmUlps(f));
  *hi = stepUp(m, libmUlps(f));
}

// Both bounds of an increasing function f on [lo, hi], clamped to [fmin, fmax].
Interval increasing(const Interval& x, Elementary f, double fmin, double fmax) {
  const double lo = std::fmax(down(f, x.lower()), fmin);
  const double hi = std::fmin(up(f, x.upper()), fmax);
  return {lo, hi};
}

}  // namespace
}  // namespace taylor::detail

using taylor::detail::Elementary;
using taylor::detail::kPiHi;
using taylor::detail::kPiLo;

ElementaryBackend elementaryBackend() noexcept { return taylor::detail::t_backend; }

const char* elementaryBackendName(ElementaryBackend backend) noexcept {
  return backend == ElementaryBackend::mpfr ? "mpfr" : "libm+4ulp";
}

const char* elementaryBackendName() noexcept { return elementaryBackendName(elementaryBackend()); }

ScopedElementaryBackend::ScopedElementaryBackend(ElementaryBackend backend) noexcept
    : previous_(taylor::detail::t_backend) {
  taylor::detail::t_backend = backend;
}

ScopedElementaryBackend::~ScopedElementaryBackend() { taylor::detail::t_backend = previous_; }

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
      x.lower() == 0.0 ? 0.0 : std::fmax(0.0, taylor::detail::down(Elementary::sqrt, x.lower()));
  return {lo, taylor::detail::up(Elementary::sqrt, x.upper())};
}

Interval exp(const Interval& x) {
  return taylor::detail::increasing(x, Elementary::exp, 0.0, taylor::detail::kInf);
}

Interval log(const Interval& x) {
  if (!(x.lower() > 0.0)) {
    taylor::detail::throwDomain("Interval: log of " + toString(x) + ", which is not positive");
  }
  return taylor::detail::increasing(x, Elementary::log, -taylor::detail::kInf,
                                    taylor::detail::kInf);
}

Interval pi() { return {kPiLo, kPiHi}; }

namespace {

// Extremum search for arguments up to 2^40 in magnitude (both backends: it uses no libm function,
// only IEEE operations on a rigorous enclosure of pi). The extrema of cos are at m*pi (value
// (-1)^m), those of sin at (m + 1/2)*pi (value (-1)^m). Each candidate extremum near x is enclosed
// rigorously
// ((m + offset) * [pi]); when that enclosure meets x the extremum's value is taken as a bound.
// Sets *fmin / *fmax to -1 / 1 where an extremum may lie in [lo, hi]; false when the search would
// lose its precision (magnitudes above 2^40).
bool smallTrigExtrema(double lo, double hi, bool is_sin, double* fmin, double* fmax) {
  if (std::fmax(std::fabs(lo), std::fabs(hi)) > 0x1p40) return false;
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
        *fmax = 1.0;
      } else {
        *fmin = -1.0;
      }
    }
  }
  return true;
}

// Extremum search of the MPFR backend beyond 2^40, for any magnitude: the extrema are at the
// integers j = 2 x / pi with j = 1 (sin max), 3 (sin min), 0 (cos max), 2 (cos min) mod 4.
bool mpfrTrigExtrema(double lo, double hi, bool is_sin, double* fmin, double* fmax) {
  bool residue[4];
  if (!taylor::detail::mpfrQuarterTurns(lo, hi, residue)) return false;
  if (residue[is_sin ? 1 : 0]) *fmax = 1.0;
  if (residue[is_sin ? 3 : 2]) *fmin = -1.0;
  return true;
}

// sin or cos on x: the endpoint values, and -1 / 1 where an extremum may lie inside.
Interval trig(const Interval& x, bool is_sin) {
  const Elementary f = is_sin ? Elementary::sin : Elementary::cos;
  const double lo = x.lower(), hi = x.upper();
  const Interval unit(-1.0, 1.0);
  if (!std::isfinite(lo) || !std::isfinite(hi)) return unit;
  double flo_lo, flo_hi, fhi_lo, fhi_hi;  // bounds of f(lo) and f(hi)
  taylor::detail::bounds(f, lo, &flo_lo, &flo_hi);
  if (lo == hi) {
    fhi_lo = flo_lo;
    fhi_hi = flo_hi;
  } else {
    taylor::detail::bounds(f, hi, &fhi_lo, &fhi_hi);
  }
  double fmin = std::fmin(flo_lo, fhi_lo), fmax = std::fmax(flo_hi, fhi_hi);
  if (lo != hi) {
    if (hi - lo >= 6.28) return unit;  // a full period (2 pi < 6.2832)
    const bool found = smallTrigExtrema(lo, hi, is_sin, &fmin, &fmax) ||
                       (taylor::detail::useMpfr() && mpfrTrigExtrema(lo, hi, is_sin, &fmin, &fmax));
    if (!found) return unit;
  }
  return {std::fmax(fmin, -1.0), std::fmin(fmax, 1.0)};
}

// Does [lo, hi] possibly contain a pole k pi + pi/2 of tan?
bool mayHoldTanPole(double lo, double hi) {
  if (!std::isfinite(lo) || !std::isfinite(hi) || hi - lo >= 3.14) return true;
  if (std::fmax(std::fabs(lo), std::fabs(hi)) > 0x1p40) {
    if (!taylor::detail::useMpfr()) return true;
    bool residue[4];  // poles at odd j = 2 x / pi
    return !taylor::detail::mpfrQuarterTurns(lo, hi, residue) || residue[1] || residue[3];
  }
  const auto m0 = static_cast<long long>(std::floor(lo / kPiLo)) - 2;
  const auto m1 = static_cast<long long>(std::floor(hi / kPiLo)) + 2;
  for (long long m = m0; m <= m1; ++m) {
    const Interval pole = Interval(static_cast<double>(m) + 0.5) * pi();
    if (pole.upper() >= lo && pole.lower() <= hi) return true;
  }
  return false;
}

}  // namespace

Interval sin(const Interval& x) { return trig(x, true); }
Interval cos(const Interval& x) { return trig(x, false); }

Interval tan(const Interval& x) {
  if (mayHoldTanPole(x.lower(), x.upper())) {
    taylor::detail::throwDomain("Interval: tan of " + toString(x) + ", which may contain a pole");
  }
  return taylor::detail::increasing(x, Elementary::tan, -taylor::detail::kInf,
                                    taylor::detail::kInf);
}

Interval atan(const Interval& x) {
  const double half_pi = rounding::nextUp(0.5 * kPiHi);
  return taylor::detail::increasing(x, Elementary::atan, -half_pi, half_pi);
}

Interval atan2(const Interval& y, const Interval& x) {
  const Interval all(-kPiHi, kPiHi);
  // The branch cut (the negative x axis, where the angle jumps from -pi to pi) crossed or touched
  // from below, which includes every box with the origin inside: every angle in (-pi, pi] may
  // occur. A box that holds the origin on its boundary lies in a closed half-plane whose angles
  // its corners span.
  if (x.lower() < 0.0 && y.lower() < 0.0 && y.upper() >= 0.0) return all;
  // Elsewhere atan2 is continuous on the box (an angle seen from the origin), and the extreme
  // angles of a convex polygon that does not hold the origin inside are at its vertices. Zero
  // bounds count as +0 (atan2(-0, x < 0) would be -pi, not the pi of the y = 0 points); a corner
  // at the origin (atan2(0, 0) = 0) only widens the hull.
  const double ys[2] = {y.lower() + 0.0, y.upper() + 0.0};
  const double xs[2] = {x.lower() + 0.0, x.upper() + 0.0};
  double lo = taylor::detail::kInf, hi = -taylor::detail::kInf;
  for (const double yc : ys) {
    for (const double xc : xs) {
      if (taylor::detail::useMpfr()) {
        lo = std::fmin(lo, taylor::detail::mpfrAtan2(yc, xc, false));
        hi = std::fmax(hi, taylor::detail::mpfrAtan2(yc, xc, true));
      } else {
        const double v = std::atan2(yc, xc);
        lo = std::fmin(lo, rounding::stepDown(v, rounding::kLibmUlps));
        hi = std::fmax(hi, rounding::stepUp(v, rounding::kLibmUlps));
      }
    }
  }
  return {std::fmax(lo, -kPiHi), std::fmin(hi, kPiHi)};
}

Interval pow(const Interval& x, double y) {
  if (!std::isfinite(y)) {
    taylor::detail::throwDomain("Interval: pow(" + toString(x) + ", " + std::to_string(y) +
                                ") needs a finite exponent");
  }
  if (y == std::trunc(y) && std::fabs(y) <= 1.0e9) return pow(x, static_cast<int>(y));
  return pow(x, Interval(y));
}

Interval pow(const Interval& x, const Interval& y) {
  if (x.lower() < 0.0 || (x.lower() == 0.0 && !(y.lower() > 0.0))) {
    taylor::detail::throwDomain("Interval: pow(" + toString(x) + ", " + toString(y) +
                                ") needs x > 0, or x >= 0 with y > 0");
  }
  // x^y = exp(y log x) and y log x is bilinear in (y, log x): the extremes are at the corners.
  double lo = taylor::detail::kInf, hi = -taylor::detail::kInf;
  for (const double xc : {x.lower(), x.upper()}) {
    for (const double yc : {y.lower(), y.upper()}) {
      if (taylor::detail::useMpfr()) {
        lo = std::fmin(lo, taylor::detail::mpfrPow(xc, yc, false));
        hi = std::fmax(hi, taylor::detail::mpfrPow(xc, yc, true));
      } else {
        const double v = std::pow(xc, yc);
        lo = std::fmin(lo, rounding::stepDown(v, rounding::kLibmUlps));
        hi = std::fmax(hi, rounding::stepUp(v, rounding::kLibmUlps));
      }
    }
  }
  if (lo != lo || hi != hi) taylor::detail::throwNanBound("pow");
  return {std::fmax(lo, 0.0), hi};
}

Interval asin(const Interval& x) {
  if (x.lower() < -1.0 || x.upper() > 1.0) {
    taylor::detail::throwDomain("Interval: asin of " + toString(x) + ", which leaves [-1, 1]");
  }
  const double half_pi = rounding::nextUp(0.5 * kPiHi);
  return taylor::detail::increasing(x, Elementary::asin, -half_pi, half_pi);
}

Interval acos(const Interval& x) {
  if (x.lower() < -1.0 || x.upper() > 1.0) {
    taylor::detail::throwDomain("Interval: acos of " + toString(x) + ", which leaves [-1, 1]");
  }
  // Decreasing.
  const double lo = std::fmax(0.0, taylor::detail::down(Elementary::acos, x.upper()));
  const double hi = std::fmin(kPiHi, taylor::detail::up(Elementary::acos, x.lower()));
  return {lo, hi};
}

Interval sinh(const Interval& x) {
  return taylor::detail::increasing(x, Elementary::sinh, -taylor::detail::kInf,
                                    taylor::detail::kInf);
}

Interval cosh(const Interval& x) {
  const double a = std::fabs(x.lower()), b = std::fabs(x.upper());
  const double hi = taylor::detail::up(Elementary::cosh, std::fmax(a, b));
  const double lo = containsZero(x)
                        ? 1.0
                        : std::fmax(1.0, taylor::detail::down(Elementary::cosh, std::fmin(a, b)));
  return {lo, hi};
}

Interval tanh(const Interval& x) {
  return taylor::detail::increasing(x, Elementary::tanh, -1.0, 1.0);
}

std::ostream& operator<<(std::ostream& os, const Interval& x) { return os << toString(x); }

std::string toString(const Interval& x) {
  std::ostringstream s;
  s << std::setprecision(17) << '[' << x.lower() << ", " << x.upper() << ']';
  return s.str();
}

}  // namespace sipline
