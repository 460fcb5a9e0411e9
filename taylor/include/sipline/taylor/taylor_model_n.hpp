// sipline::TaylorModelN<N, D, M> — Taylor models in D variables.
//
// A Taylor model of order N on a box X = [a_1, b_1] x ... x [a_D, b_D] is a pair (P, R): a
// polynomial P of total degree <= N in the normalised variables s_i = (x_i - c_i) / r_i in
// [-1, 1] (c_i, r_i: the centre and half-width of axis i, as TimeDomain has them) and an interval
// remainder R. It encloses f on X when f(x) in P(s(x)) + R for every x in X. The operations follow
// the univariate rules of taylor_model.hpp (sum, product with the truncated terms and the
// remainders' cross terms in R, intrinsics as series around the constant coefficient with a
// Lagrange remainder), with the same three remainder modes (none, truncation, rigorous).
//
// Storage: the C(N + D, D) coefficients of the monomials s^alpha, |alpha| <= N, in one dense
// array in graded lexicographic order (degree 0, then the D monomials of degree 1, ...). Dense,
// because for D <= 4 and N <= 10 most coefficients of a product or an intrinsic are non-zero
// (sparse maps would pay an index and a branch per term for nothing), and the product is one pass
// over a precomputed list of the (i, j) -> k index triples with |alpha_i| + |alpha_j| <= N,
// built once per (N, D): no exponent arithmetic in the inner loop. Rounding bounds: a product
// coefficient is a float sum of at most kMaxTerms products; every bound is the univariate one with
// N + 2 replaced by kMaxTerms + 1.
//
// A model built from a plain number is a constant with no domain yet; it takes the domain of the
// model it meets. Combining models on different boxes is a std::domain_error.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <limits>
#include <string>
#include <vector>

#include "sipline/taylor/fwd.hpp"
#include "sipline/taylor/interval.hpp"
#include "sipline/taylor/taylor_model.hpp"  // TimeDomain, inverseFactorial

namespace sipline {

// The box X of a multivariate model: one TimeDomain (interval and its map to [-1, 1]) per axis.
template <int D>
class BoxDomain {
 public:
  // No domain: the domain of a plain constant.
  BoxDomain() noexcept = default;
  // One non-empty finite interval per axis (lo < hi); else std::domain_error.
  explicit BoxDomain(const std::array<Interval, D>& axes);

  bool isSet() const noexcept { return set_; }
  const TimeDomain& axis(int i) const { return axes_.at(static_cast<std::size_t>(i)); }
  std::array<Interval, D> intervals() const;
  // Whether the point (or box) x lies in the domain.
  bool contains(const std::array<double, D>& x) const;
  bool contains(const std::array<Interval, D>& x) const;

  friend bool operator==(const BoxDomain& a, const BoxDomain& b) noexcept {
    return a.set_ == b.set_ && a.axes_ == b.axes_;
  }

 private:
  std::array<TimeDomain, D> axes_{};
  bool set_ = false;
};

namespace taylor::detail {
constexpr int binomial(int n, int k) {
  long long r = 1;
  for (int i = 1; i <= k; ++i) r = r * (n - k + i) / i;
  return static_cast<int>(r);
}

// The monomials of total degree <= N in D variables in graded lexicographic order, and the
// product's index triples. Built once per (N, D), on first use (thread-safe static).
template <int N, int D>
struct MonomialTable {
  static constexpr int kSize = binomial(N + D, D);
  std::vector<std::array<int, D>> exponents;  // exponents[k]: alpha of monomial k
  std::vector<int> degree;                    // |alpha|
  std::vector<unsigned> parity;               // bit i set when alpha_i is odd
  std::vector<int> index;                     // mixed-radix (N + 1)^D code -> k, or -1
  // Every (i, j) with degree[i] + degree[j] <= N, grouped by their product's monomial k (in
  // increasing k, and increasing i within a group): group k is pairs[first[k] .. first[k + 1]).
  struct Pair {
    std::uint16_t i, j;
  };
  std::vector<Pair> pairs;
  std::vector<int> first;
  int max_terms = 0;  // the most products summed into one coefficient

  static const MonomialTable& get();
  int indexOf(const std::array<int, D>& alpha) const;
};
}  // namespace taylor::detail

template <int N, int D, RemainderMode M = RemainderMode::rigorous>
class TaylorModelN {
  static_assert(D >= 1 && D <= 8, "TaylorModelN: 1 to 8 variables");
  static_assert(N >= 0 && N <= 20, "TaylorModelN: order 0 to 20");
  // The rigorous error sums (kSumInflation) cover chains of fewer than 2^12 roundings: a sum over
  // all coefficients plus a few products of such sums.
  static_assert(taylor::detail::binomial(N + D, D) <= 1800, "TaylorModelN: too many monomials");

 public:
  static constexpr int kOrder = N;
  static constexpr int kVariables = D;
  static constexpr RemainderMode kMode = M;
  static constexpr int kSize = taylor::detail::binomial(N + D, D);
  using Coefficients = std::array<double, kSize>;
  using Exponents = std::array<int, D>;
  using Point = std::array<double, D>;
  using Box = std::array<Interval, D>;

  // The constant 0 without domain.
  TaylorModelN() noexcept : c_{}, rem_(0.0) {}
  // The constant c without domain (implicit, for generic code). NaN: domain_error.
  TaylorModelN(double c);  // NOLINT(google-explicit-constructor)
  // A constant interval without domain: its midpoint, the rest in the remainder.
  explicit TaylorModelN(const Interval& c);
  // From coefficients (graded lexicographic order, see exponents()), a remainder and a box.
  TaylorModelN(const Coefficients& c, const Interval& remainder, const BoxDomain<D>& domain);

  // The variable x_i itself on the box: c_i + r_i s_i, exact.
  static TaylorModelN variable(int i, const BoxDomain<D>& domain);
  // The constant c on the box.
  static TaylorModelN constant(double c, const BoxDomain<D>& domain);

  // The exponents of monomial k, and the index of the monomial with exponents alpha (|alpha| <= N,
  // else std::out_of_range).
  static const Exponents& exponents(int k);
  static int indexOf(const Exponents& alpha);

  const Coefficients& coefficients() const noexcept { return c_; }
  double coefficient(const Exponents& alpha) const { return c_[indexOf(alpha)]; }
  const Interval& remainder() const noexcept { return rem_; }
  const BoxDomain<D>& domain() const noexcept { return dom_; }

  // Rigorous range of P over s in [-1, 1]^D, cheap: c0 plus the coefficients' magnitudes, the
  // monomials even in every variable one-sided (they are >= 0 on the box).
  Interval polynomialBound() const;
  // polynomialBound() + remainder().
  Interval bound() const { return polynomialBound() + rem_; }
  // Tighter rigorous range of P over the box: its tensor-product Bernstein coefficients (degree N
  // in each variable, converted in interval arithmetic from B's exact rational entries, so each
  // encloses the exact coefficient) after at most 2 pruned midpoint splits per variable (the
  // widest piece first, 16 pieces at most), met with polynomialBound(). Cost: D (N+1)^(D+1)
  // interval multiply-adds, plus (N+1)^(D-1) N (N+1)/2 interval averages per split. For
  // (N+1)^D > 2^15 coefficients it is polynomialBound(). What the intrinsics fall back on when
  // the cheap bound fails their domain or is loose; bspline's bernsteinRange (bernstein_n.hpp)
  // offers deeper subdivision.
  Interval tightPolynomialBound() const;
  // tightPolynomialBound() + remainder().
  Interval tightBound() const { return tightPolynomialBound() + rem_; }
  // Enclosure of f(x) at a point of the box, or of f over a sub-box: the natural interval
  // extension of the monomial form (each variable's powers enclosed once, even powers
  // non-negative) plus the remainder. Outside the box: std::domain_error.
  Interval evaluate(const Point& x) const;
  Interval evaluate(const Box& x) const;

  // d/dx_i of the polynomial part (a model of the same order). Like the univariate derivative(),
  // it does NOT enclose df/dx_i: its remainder holds only the rounding of the differentiation.
  TaylorModelN derivative(int i) const;
  // The integral of f over x_i's whole interval, as a model in the other variables (x_i absent):
  // encloses the integral for every value of the other variables in the box.
  TaylorModelN integral(int i) const;
  // f with x_i replaced by g (a model on the same box whose range lies in x_i's interval, else
  // std::domain_error): encloses f(x_1, .., g(x), .., x_D) on the box.
  TaylorModelN substitute(int i, const TaylorModelN& g) const;

  TaylorModelN operator-() const;
  const TaylorModelN& operator+() const noexcept { return *this; }
  TaylorModelN& operator+=(const TaylorModelN& y);
  TaylorModelN& operator-=(const TaylorModelN& y);
  TaylorModelN& operator*=(const TaylorModelN& y);
  TaylorModelN& operator/=(const TaylorModelN& y);
  TaylorModelN& operator+=(double y);
  TaylorModelN& operator-=(double y);
  TaylorModelN& operator*=(double y);
  TaylorModelN& operator/=(double y);
  TaylorModelN& operator+=(const Interval& y);
  TaylorModelN& operator-=(const Interval& y);
  TaylorModelN& operator*=(const Interval& y);

  // Implementation access for the free functions of this header.
  struct Access;

 private:
  Coefficients c_;
  Interval rem_;
  BoxDomain<D> dom_;
};

template <int N, int D, RemainderMode M>
Interval bound(const TaylorModelN<N, D, M>& x) {
  return x.bound();
}

template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M> operator+(TaylorModelN<N, D, M> x, const TaylorModelN<N, D, M>& y) {
  return x += y;
}
template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M> operator-(TaylorModelN<N, D, M> x, const TaylorModelN<N, D, M>& y) {
  return x -= y;
}
template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M> operator*(const TaylorModelN<N, D, M>& x, const TaylorModelN<N, D, M>& y);
template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M> operator/(const TaylorModelN<N, D, M>& x, const TaylorModelN<N, D, M>& y);
template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M> operator+(TaylorModelN<N, D, M> x, double y) {
  return x += y;
}
template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M> operator+(double x, TaylorModelN<N, D, M> y) {
  return y += x;
}
template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M> operator-(TaylorModelN<N, D, M> x, double y) {
  return x -= y;
}
template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M> operator-(double x, const TaylorModelN<N, D, M>& y) {
  auto r = -y;
  return r += x;
}
template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M> operator*(TaylorModelN<N, D, M> x, double y) {
  return x *= y;
}
template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M> operator*(double x, TaylorModelN<N, D, M> y) {
  return y *= x;
}
template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M> operator/(TaylorModelN<N, D, M> x, double y) {
  return x /= y;
}
template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M> operator/(double x, const TaylorModelN<N, D, M>& y);
template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M> operator+(TaylorModelN<N, D, M> x, const Interval& y) {
  return x += y;
}
template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M> operator+(const Interval& x, TaylorModelN<N, D, M> y) {
  return y += x;
}
template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M> operator-(TaylorModelN<N, D, M> x, const Interval& y) {
  return x -= y;
}
template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M> operator*(TaylorModelN<N, D, M> x, const Interval& y) {
  return x *= y;
}
template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M> operator*(const Interval& x, TaylorModelN<N, D, M> y) {
  return y *= x;
}

// Intrinsics, with the univariate rules and domains (inv: the argument's bound must avoid 0;
// sqrt, log: positive), and the same choice of the argument's range: the cheap bound while it
// passes the domain test and is within 2x of h's values at the box's corners, else the tensor
// Bernstein range tightPolynomialBound().
template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M> square(const TaylorModelN<N, D, M>& x);
template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M> pow(const TaylorModelN<N, D, M>& x, int n);
template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M> pow(const TaylorModelN<N, D, M>& x, double y) = delete;
template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M> inv(const TaylorModelN<N, D, M>& x);
template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M> sqrt(const TaylorModelN<N, D, M>& x);
template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M> exp(const TaylorModelN<N, D, M>& x);
template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M> log(const TaylorModelN<N, D, M>& x);
template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M> sin(const TaylorModelN<N, D, M>& x);
template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M> cos(const TaylorModelN<N, D, M>& x);
template <int N, int D, RemainderMode M>
void sincos(const TaylorModelN<N, D, M>& x, TaylorModelN<N, D, M>* s, TaylorModelN<N, D, M>* c);
// The other functions Interval has (tan, atan, asin, acos, sinh, cosh, atan2), with the rules and
// domains of taylor_model.hpp; outside its domain each is a std::domain_error naming TaylorModelN,
// the function and the range.
template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M> tan(const TaylorModelN<N, D, M>& x);
template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M> atan(const TaylorModelN<N, D, M>& x);
template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M> asin(const TaylorModelN<N, D, M>& x);
template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M> acos(const TaylorModelN<N, D, M>& x);
template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M> sinh(const TaylorModelN<N, D, M>& x);
template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M> cosh(const TaylorModelN<N, D, M>& x);
// The angle of (x, y) in [-pi, pi] (C's convention), for models on the same box, from their
// ranges (tightBound()):  x > 0: atan(y/x);  y > 0: pi/2 - atan(x/y);  y < 0: -pi/2 - atan(x/y);
// x < 0 and y >= 0: pi + atan(y/x). A box whose ranges allow none of these (the origin, or the
// branch cut x < 0, y = 0 crossed) is a std::domain_error.
template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M> atan2(const TaylorModelN<N, D, M>& y, const TaylorModelN<N, D, M>& x);

template <int N, int D, RemainderMode M>
std::ostream& operator<<(std::ostream& os, const TaylorModelN<N, D, M>& x);

}  // namespace sipline

namespace Eigen {
// TaylorModelN as an Eigen matrix scalar, like TaylorModel (sipline/taylor/eigen.hpp).
template <int N, int D, sipline::RemainderMode M>
struct NumTraits<sipline::TaylorModelN<N, D, M>> : GenericNumTraits<double> {
  using Real = sipline::TaylorModelN<N, D, M>;
  using NonInteger = Real;
  using Nested = Real;
  using Literal = Real;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = Real::kSize + 4,
    AddCost = 2 * Real::kSize,
    MulCost = Real::kSize * Real::kSize
  };
  static Real epsilon() { return Real(std::numeric_limits<double>::epsilon()); }
  static Real dummy_precision() { return Real(1e-12); }
  static Real highest() { return Real(std::numeric_limits<double>::max()); }
  static Real lowest() { return Real(std::numeric_limits<double>::lowest()); }
  static int digits10() { return std::numeric_limits<double>::digits10; }
};
template <int N, int D, sipline::RemainderMode M, typename BinaryOp>
struct ScalarBinaryOpTraits<sipline::TaylorModelN<N, D, M>, double, BinaryOp> {
  using ReturnType = sipline::TaylorModelN<N, D, M>;
};
template <int N, int D, sipline::RemainderMode M, typename BinaryOp>
struct ScalarBinaryOpTraits<double, sipline::TaylorModelN<N, D, M>, BinaryOp> {
  using ReturnType = sipline::TaylorModelN<N, D, M>;
};
}  // namespace Eigen

#include "sipline/taylor/taylor_model_n.hxx"
