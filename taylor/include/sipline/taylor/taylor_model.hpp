// sipline::TaylorModel<N, M> — univariate Taylor models in time.
//
// A Taylor model of order N on a time domain D = [t0, t1] is a pair (P, R): a polynomial P of
// degree <= N in the normalised variable s = (t - c) / r in [-1, 1] (c, r: TimeDomain's centre and
// half-width, [t0, t1] within [c - r, c + r]) and an interval remainder R. It *encloses* a
// function f on D when
//     f(t) in P(s(t)) + R   for every t in D.
// Every operation maps enclosures of its arguments to an enclosure of the result:
//   sum        (P1 + R1) + (P2 + R2) = (P1 + P2) + (R1 + R2)
//   product    (P1 + R1)(P2 + R2)    = [P1 P2]_{<=N} + B([P1 P2]_{>N}) + B(P1) R2 + B(P2) R1 + R1
//   R2 intrinsic  f(c0 + h) = sum_{k<=N} f^(k)(c0)/k! h^k + f^(N+1)(c0 + B(h))/(N+1)! B(h)^(N+1)
// with B(.) a rigorous range bound over s in [-1, 1] and c0 the constant coefficient of the
// argument (Lagrange remainder). The remainder mode M decides what R accounts for:
//   none       R = 0 always: the polynomial arithmetic of the paper's fast mode (no guarantee);
//   truncation R bounds truncation and Lagrange terms, not floating-point rounding;
//   rigorous   R also bounds every rounding error of the coefficient arithmetic (each is at most
//              u = 2^-53 times the magnitude it is computed from), so the enclosure is a proof.
//
// Domains: a model built from a plain number (`TaylorModel(2.0)`, generic code's `Scalar(0)`)
// is a constant with no domain yet; it takes on the domain of the model it meets. Combining two
// models on different domains is an error (std::domain_error). Storage is N+1 doubles, a
// remainder and the domain: no heap allocation.
#pragma once

#include <array>
#include <iosfwd>
#include <string>

#include "sipline/taylor/fwd.hpp"
#include "sipline/taylor/interval.hpp"

namespace sipline {

// The time domain [t0, t1] of a Taylor model and its affine map to s in [-1, 1].
class TimeDomain {
 public:
  // No domain: the domain of a plain constant.
  TimeDomain() noexcept = default;
  // [t0, t1] with t0 < t1, both finite; else std::domain_error.
  explicit TimeDomain(const Interval& t);

  bool isSet() const noexcept { return set_; }
  double lower() const noexcept { return lo_; }
  double upper() const noexcept { return hi_; }
  Interval interval() const { return {lo_, hi_}; }
  // Centre c and half-width r of the normalisation, [t0, t1] within [c - r, c + r].
  double center() const noexcept { return center_; }
  double halfWidth() const noexcept { return half_; }
  // Enclosure of s(t) = (t - c) / r.
  Interval normalize(const Interval& t) const;

  friend bool operator==(const TimeDomain& a, const TimeDomain& b) noexcept {
    return a.set_ == b.set_ && a.lo_ == b.lo_ && a.hi_ == b.hi_;
  }

 private:
  double lo_ = 0.0, hi_ = 0.0, center_ = 0.0, half_ = 1.0;
  bool set_ = false;
};

template <int N, RemainderMode M>
class TaylorModel {
  static_assert(N >= 0 && N <= 40, "TaylorModel order must be in [0, 40]");

 public:
  static constexpr int kOrder = N;
  static constexpr RemainderMode kMode = M;
  using Coefficients = std::array<double, N + 1>;

  // The constant 0 without domain.
  TaylorModel() noexcept : c_{}, rem_(0.0) {}
  // The constant c without domain (implicit, for generic code). NaN: domain_error.
  TaylorModel(double c);  // NOLINT(google-explicit-constructor)
  // A constant interval without domain: its midpoint, the rest in the remainder (mode none:
  // the midpoint only).
  explicit TaylorModel(const Interval& c);
  // From coefficients in s (c[k] multiplies s^k), a remainder and a domain.
  TaylorModel(const Coefficients& c, const Interval& remainder, const TimeDomain& domain);

  // t itself on [t0, t1]: c0 = centre, c1 = half-width, exact.
  static TaylorModel identity(const Interval& domain);
  // The constant c on [t0, t1].
  static TaylorModel constant(double c, const Interval& domain);

  const Coefficients& coefficients() const noexcept { return c_; }
  double coefficient(int k) const { return c_.at(static_cast<std::size_t>(k)); }
  const Interval& remainder() const noexcept { return rem_; }
  const TimeDomain& domain() const noexcept { return dom_; }

  // Rigorous range of the polynomial part over s in [-1, 1] (cheap: c0 plus the coefficients'
  // magnitudes, even powers one-sided).
  Interval polynomialBound() const;
  // polynomialBound() + remainder().
  Interval bound() const { return polynomialBound() + rem_; }
  // Tighter rigorous range of the polynomial part over s in [-1, 1]: its Bernstein coefficients
  // (the basis of x = (s + 1)/2 of degree N, computed in double with a proven error bound and
  // rounded outward) after at most 3 pruned de Casteljau midpoint splits, met with
  // polynomialBound(). Cost: an (N+1)^2 mat-vec plus N (N+1)/2 averages per split (at most 7).
  // What the intrinsics fall back on when the cheap bound fails their domain or is loose;
  // bspline's bernsteinRange offers deeper subdivision and the extremes' locations.
  Interval tightPolynomialBound() const;
  // tightPolynomialBound() + remainder().
  Interval tightBound() const { return tightPolynomialBound() + rem_; }
  // Enclosure of f(t); t must lie in the domain (any t for a model without domain).
  Interval evaluate(double t) const;
  // Enclosure of the integral of f over the whole domain (needs a domain).
  Interval integral() const;
  // d/dt of the polynomial part, as a model of the same order (top coefficient 0). It does NOT
  // enclose f' (a remainder says nothing about a derivative): its remainder holds only the
  // rounding of the differentiation (mode rigorous), so it encloses P'(s(t)) exactly.
  TaylorModel derivative() const;

  TaylorModel operator-() const;
  const TaylorModel& operator+() const noexcept { return *this; }
  TaylorModel& operator+=(const TaylorModel& y);
  TaylorModel& operator-=(const TaylorModel& y);
  TaylorModel& operator*=(const TaylorModel& y);
  TaylorModel& operator/=(const TaylorModel& y);
  TaylorModel& operator+=(double y);
  TaylorModel& operator-=(double y);
  TaylorModel& operator*=(double y);
  TaylorModel& operator/=(double y);
  TaylorModel& operator+=(const Interval& y);
  TaylorModel& operator-=(const Interval& y);
  TaylorModel& operator*=(const Interval& y);

  // Implementation access for the free functions of this header.
  struct Access;

 private:
  Coefficients c_;
  Interval rem_;
  TimeDomain dom_;
};

// ---- free functions (ADL), each with its rule ----
template <int N, RemainderMode M>
Interval bound(const TaylorModel<N, M>& x) {
  return x.bound();
}
template <int N, RemainderMode M>
Interval evaluate(const TaylorModel<N, M>& x, double t) {
  return x.evaluate(t);
}
template <int N, RemainderMode M>
Interval integral(const TaylorModel<N, M>& x) {
  return x.integral();
}
template <int N, RemainderMode M>
TaylorModel<N, M> derivative(const TaylorModel<N, M>& x) {
  return x.derivative();
}

template <int N, RemainderMode M>
TaylorModel<N, M> operator+(TaylorModel<N, M> x, const TaylorModel<N, M>& y) {
  return x += y;
}
template <int N, RemainderMode M>
TaylorModel<N, M> operator-(TaylorModel<N, M> x, const TaylorModel<N, M>& y) {
  return x -= y;
}
template <int N, RemainderMode M>
TaylorModel<N, M> operator*(const TaylorModel<N, M>& x, const TaylorModel<N, M>& y);
template <int N, RemainderMode M>
TaylorModel<N, M> operator/(const TaylorModel<N, M>& x, const TaylorModel<N, M>& y);
template <int N, RemainderMode M>
TaylorModel<N, M> operator+(TaylorModel<N, M> x, double y) {
  return x += y;
}
template <int N, RemainderMode M>
TaylorModel<N, M> operator+(double x, TaylorModel<N, M> y) {
  return y += x;
}
template <int N, RemainderMode M>
TaylorModel<N, M> operator-(TaylorModel<N, M> x, double y) {
  return x -= y;
}
template <int N, RemainderMode M>
TaylorModel<N, M> operator-(double x, const TaylorModel<N, M>& y) {
  auto r = -y;
  return r += x;
}
template <int N, RemainderMode M>
TaylorModel<N, M> operator*(TaylorModel<N, M> x, double y) {
  return x *= y;
}
template <int N, RemainderMode M>
TaylorModel<N, M> operator*(double x, TaylorModel<N, M> y) {
  return y *= x;
}
template <int N, RemainderMode M>
TaylorModel<N, M> operator/(TaylorModel<N, M> x, double y) {
  return x /= y;
}
template <int N, RemainderMode M>
TaylorModel<N, M> operator/(double x, const TaylorModel<N, M>& y);
template <int N, RemainderMode M>
TaylorModel<N, M> operator+(TaylorModel<N, M> x, const Interval& y) {
  return x += y;
}
template <int N, RemainderMode M>
TaylorModel<N, M> operator+(const Interval& x, TaylorModel<N, M> y) {
  return y += x;
}
template <int N, RemainderMode M>
TaylorModel<N, M> operator-(TaylorModel<N, M> x, const Interval& y) {
  return x -= y;
}
template <int N, RemainderMode M>
TaylorModel<N, M> operator-(const Interval& x, const TaylorModel<N, M>& y) {
  auto r = -y;
  return r += x;
}
template <int N, RemainderMode M>
TaylorModel<N, M> operator*(TaylorModel<N, M> x, const Interval& y) {
  return x *= y;
}
template <int N, RemainderMode M>
TaylorModel<N, M> operator*(const Interval& x, TaylorModel<N, M> y) {
  return y *= x;
}
template <int N, RemainderMode M>
TaylorModel<N, M> operator/(const TaylorModel<N, M>& x, const Interval& y);
template <int N, RemainderMode M>
TaylorModel<N, M> operator/(const Interval& x, const TaylorModel<N, M>& y);

// Intrinsics: Taylor series around the argument's constant coefficient c0 with a Lagrange
// remainder over c0 + B(h). Their domains: inv, log and sqrt need the argument's bound to be
// away from 0 (inv) or positive (log, sqrt) — else std::domain_error naming the bound. B(h) is
// the cheap polynomialBound() while it passes the domain test and is within 2x of h's sampled
// range (h at s = -1, 0, 1), else the Bernstein range tightPolynomialBound() (Access::center).
template <int N, RemainderMode M>
TaylorModel<N, M> square(const TaylorModel<N, M>& x);
template <int N, RemainderMode M>
TaylorModel<N, M> pow(const TaylorModel<N, M>& x, int n);
// No real power of a Taylor model: without this, pow(x, 2.5) would silently call pow(x, 2).
template <int N, RemainderMode M>
TaylorModel<N, M> pow(const TaylorModel<N, M>& x, double y) = delete;
template <int N, RemainderMode M>
TaylorModel<N, M> inv(const TaylorModel<N, M>& x);
template <int N, RemainderMode M>
TaylorModel<N, M> sqrt(const TaylorModel<N, M>& x);
template <int N, RemainderMode M>
TaylorModel<N, M> exp(const TaylorModel<N, M>& x);
template <int N, RemainderMode M>
TaylorModel<N, M> log(const TaylorModel<N, M>& x);
template <int N, RemainderMode M>
TaylorModel<N, M> sin(const TaylorModel<N, M>& x);
template <int N, RemainderMode M>
TaylorModel<N, M> cos(const TaylorModel<N, M>& x);
// sin and cos together (one set of powers of the argument): the cost of about one of them.
template <int N, RemainderMode M>
void sincos(const TaylorModel<N, M>& x, TaylorModel<N, M>* s, TaylorModel<N, M>* c);

// The other functions Interval has, by the same rule (series around c0, Lagrange remainder whose
// derivative is enclosed from the series' own recurrence over xi), on TaylorModel and
// TaylorModelN alike:
//   tan         tan' = 1 + tan^2; the range must hold no pole k pi + pi/2 (cos of it avoids 0);
//   atan        atan' = 1/(1 + x^2);
//   asin, acos  asin' = -acos' = (1 - x^2)^(-1/2); the range must lie inside (-1, 1);
//   sinh, cosh  each the other's derivative;
//   atan2(y, x) the angle of (x, y) in [-pi, pi] (C's convention) from the ranges (tightBound):
//               x > 0: atan(y/x); y > 0: pi/2 - atan(x/y); y < 0: -pi/2 - atan(x/y);
//               anything else (the origin, or x < 0 with y's range holding 0: the branch
//               cut) is refused.
// Outside its domain each is a std::domain_error naming the type, the function and the range.
template <int N, RemainderMode M>
TaylorModel<N, M> tan(const TaylorModel<N, M>& x);
template <int N, RemainderMode M>
TaylorModel<N, M> atan(const TaylorModel<N, M>& x);
template <int N, RemainderMode M>
TaylorModel<N, M> asin(const TaylorModel<N, M>& x);
template <int N, RemainderMode M>
TaylorModel<N, M> acos(const TaylorModel<N, M>& x);
template <int N, RemainderMode M>
TaylorModel<N, M> sinh(const TaylorModel<N, M>& x);
template <int N, RemainderMode M>
TaylorModel<N, M> cosh(const TaylorModel<N, M>& x);
template <int N, RemainderMode M>
TaylorModel<N, M> atan2(const TaylorModel<N, M>& y, const TaylorModel<N, M>& x);

template <int N, RemainderMode M>
std::ostream& operator<<(std::ostream& os, const TaylorModel<N, M>& x);

// 1/k! enclosed, for 0 <= k <= 64.
const Interval& inverseFactorial(int k);

}  // namespace sipline

#include "sipline/taylor/taylor_model.hxx"
