// Definitions of taylor_model.hpp (included at its bottom).
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <ostream>
#include <type_traits>
#include <utility>

namespace sipline {

namespace taylor::detail {
[[noreturn]] void throwDifferentDomains(const TimeDomain& a, const TimeDomain& b);
// "<type>: <function> of a model whose range <range> <why>" (type: TaylorModel, TaylorModelN).
[[noreturn]] void throwTaylorDomain(const char* type, const char* function, const Interval& range,
                                    const char* why);

// [-e, e] for a non-negative error bound e.
inline Interval symmetric(double e) { return {-e, e}; }

// The extents of sum_{k = first..last} c[k] s^k over s in [-1, 1]: it lies in [-dn, up] with
// up, dn float sums of non-negative terms (errorBound(.) of each bounds its exact sum). Odd powers
// take both signs, even powers keep the sign of their coefficient. Branch-free (max(v, 0) and
// max(v, 0) - v instead of a test on the sign); a NaN coefficient makes both sums NaN.
struct Extents {
  double up = 0.0, dn = 0.0;
};
template <std::size_t L>
Extents extents(const std::array<double, L>& c, std::size_t first, std::size_t last) {
  Extents e;
  for (std::size_t k = first; k <= last; ++k) {
    const double v = c[k];
    if (k % 2 == 1) {
      const double a = std::fabs(v);
      e.up += a;
      e.dn += a;
    } else {
      const double p = maxOf(v, 0.0);
      e.up += p;
      e.dn += p - v;  // max(-v, 0), exactly
    }
  }
  return e;
}

// Rigorous bound of sum_{k >= first} c[k] s^k over s in [-1, 1].
template <std::size_t L>
Interval powerSumBound(const std::array<double, L>& c, std::size_t first, std::size_t last) {
  const Extents e = extents(c, first, last);
  return {-errorBound(e.dn), errorBound(e.up)};
}

template <std::size_t L>
double sumAbs(const std::array<double, L>& c) {
  double s = 0.0;
  for (double v : c) s += std::fabs(v);
  return s;
}

// The range of P(s) = sum_k c[k] s^k over s in [-1, 1], c0 + [-dn, up] rounded outward (what
// polynomialBound() returns), and (rigorous callers) *abs_sum = sum_k |c[k]| as a float sum, in
// one pass over the coefficients.
template <std::size_t L>
Interval polynomialRange(const std::array<double, L>& c, double* abs_sum) {
  if constexpr (L == 1) {
    *abs_sum = std::fabs(c[0]);
    return Interval(c[0]);
  } else {
    double up = 0.0, dn = 0.0, abs = std::fabs(c[0]);  // abs: sumAbs(c), same order
    for (std::size_t k = 1; k < L; ++k) {
      const double v = c[k];
      const double a = std::fabs(v);
      if (k % 2 == 1) {
        up += a;
        dn += a;
      } else {
        const double p = maxOf(v, 0.0);
        up += p;
        dn += p - v;  // max(-v, 0), exactly
      }
      abs += a;
    }
    *abs_sum = abs;
    return Interval::outward(c[0] - errorBound(dn), c[0] + errorBound(up));
  }
}

// ---- the Bernstein range of a polynomial (tightPolynomialBound) ----
//
// With x = (s + 1) / 2 in [0, 1], P(s) = sum_k a_k s^k of degree <= N is
//     P = sum_j b_j C(N, j) x^j (1 - x)^(N - j),   b = B a,
//     B_jk = [ sum_i (-1)^(k-i) C(k, i) C(N-k, j-i) ] / C(N, j)       (exact rationals),
// and the basis is non-negative and sums to 1, so min_j b_j <= P(s) <= max_j b_j on [-1, 1]
// (the same conversion as bspline's bernstein.hpp, which the taylor layer may not include).
// Rigour: with B~ the entries rounded to nearest (|B~ - B| <= u |B|), the double mat-vec
// b~ = B~ a satisfies |b~_j - b_j| <= e0 = (N + 3) u sum_k colmax_k |a_k| (the products, the N + 1
// additions and the entries' own rounding, each relative u; colmax_k = max_j |B~_jk|). De
// Casteljau subdivision at the midpoint (averages, one rounding of relative size u each, of
// convex combinations) adds at most N u max_j |b~_j| per level of depth.

// The exact entry B_jk of order N as numerator / denominator (integers below 2^53, N <= 40).
std::pair<std::int64_t, std::int64_t> bernsteinEntry(int order, int j, int k);
// B~ by columns (transposed[k (N+1) + j] = B~_jk), the column maxima of |B~| and B enclosed
// (enclosed[j (N+1) + k] contains B_jk). Defined in taylor_model.cpp.
void fillBernsteinTable(int order, double* transposed, double* column_max, Interval* enclosed);

template <int N>
struct BernsteinTable {
  std::array<double, (N + 1) * (N + 1)> transposed;
  std::array<double, N + 1> column_max;
  std::array<Interval, (N + 1) * (N + 1)> enclosed;
};

// Built once per order, on first use (thread-safe static initialisation).
template <int N>
const BernsteinTable<N>& bernsteinTable() {
  static_assert(N >= 0 && N <= 40, "Bernstein order must be in [0, 40]");
  static const BernsteinTable<N> table = [] {
    BernsteinTable<N> t{};
    fillBernsteinTable(N, t.transposed.data(), t.column_max.data(), t.enclosed.data());
    return t;
  }();
  return table;
}

// de Casteljau at the midpoint: the Bernstein coefficients of the two halves of a piece.
template <std::size_t L>
void splitBernstein(const std::array<double, L>& b, std::array<double, L>* left,
                    std::array<double, L>* right) {
  constexpr std::size_t n = L - 1;
  std::array<double, L> w = b;
  (*left)[0] = w[0];
  (*right)[n] = w[n];
  for (std::size_t r = 1; r <= n; ++r) {
    for (std::size_t i = 0; i + r <= n; ++i) w[i] = (w[i] + w[i + 1]) * 0.5;
    (*left)[r] = w[0];
    (*right)[n - r] = w[n - r];
  }
}

// min/max of the coefficients of every piece after `depth` midpoint splits, pruned: a piece first
// records its end coefficients (values of P); when all its coefficients then lie within the
// extremes recorded so far, its sub-pieces' coefficients (convex combinations of its own) cannot
// move them, and it is not split. The result equals full subdivision to `depth`.
template <std::size_t L>
void subdivideBernstein(const std::array<double, L>& b, int depth, double* lo, double* hi) {
  double plo = b[0], phi = b[0];
  for (double v : b) {
    plo = minOf(plo, v);
    phi = maxOf(phi, v);
  }
  if (depth == 0) {
    *lo = minOf(*lo, plo);
    *hi = maxOf(*hi, phi);
    return;
  }
  *lo = minOf(*lo, minOf(b[0], b[L - 1]));
  *hi = maxOf(*hi, maxOf(b[0], b[L - 1]));
  if (plo >= *lo && phi <= *hi) return;
  std::array<double, L> left, right;
  splitBernstein(b, &left, &right);
  subdivideBernstein(left, depth - 1, lo, hi);
  subdivideBernstein(right, depth - 1, lo, hi);
}

// Rigorous range of P(s) = sum_k c[k] s^k over s in [-1, 1] from its Bernstein coefficients after
// at most `depth` (pruned) midpoint subdivisions. Cost: one (N+1)^2 mat-vec, plus N (N+1)/2
// averages per split (at most 2^depth - 1). The whole line if anything overflowed.
template <std::size_t L>
Interval bernsteinPolynomialRange(const std::array<double, L>& c, int depth) {
  if constexpr (L == 1) {
    return Interval(c[0]);
  } else {
    constexpr int n = static_cast<int>(L) - 1;
    const auto& t = bernsteinTable<n>();
    std::array<double, L> b{};
    double s = 0.0;
    for (std::size_t k = 0; k < L; ++k) {
      const double ak = c[k];
      s += t.column_max[k] * std::fabs(ak);
      const double* col = t.transposed.data() + k * L;
      for (std::size_t j = 0; j < L; ++j) b[j] += col[j] * ak;
    }
    double err = errorBound((n + 3) * kUnitRoundoff * s);
    double lo = b[0], hi = b[0];
    subdivideBernstein(b, depth, &lo, &hi);
    if (depth > 0) {
      double big = 0.0;
      for (double v : b) big = maxOf(big, std::fabs(v));
      err = errorBound(err + errorBound(depth * n * kUnitRoundoff * big));
    }
    const double l = nextDown(lo - err), h = nextUp(hi + err);
    if (!(l <= h)) return Interval::whole();
    return {l, h};
  }
}

// How many times wider than a lower estimate of the true range (the values of P at sample points)
// the cheap bound of an intrinsic's argument may be before the Bernstein range replaces it, and
// below which width (relative to 1 + |c0|) the argument counts as constant: its Lagrange term is
// then at rounding level whatever the bound, and a constant joint angle keeps its former model.
// Joint angles on a span are smooth, nearly monotone polynomials whose cheap bound is within 2x
// of their range (c1 s dominant): they keep the O(N) path; the Lagrange term grows like the bound
// to the power N + 1, so a bound 2x too wide already costs 2^(N+1) in it.
inline constexpr double kTightenRatio = 2.0;
inline constexpr double kConstantWidth = 0x1p-40;

// Whether the cheap bound p of h (h(0) = 0) is loose against the hull [lo, hi] of 0 and h's
// sampled values, for an argument with constant coefficient c0.
inline bool looseBound(const Interval& p, double lo, double hi, double c0) {
  const double w = p.upper() - p.lower();
  return !(w <= kTightenRatio * (hi - lo) || w <= kConstantWidth * (1.0 + std::fabs(c0)));
}
// Subdivision depth of the intrinsics' Bernstein range (univariate: at most 2^depth - 1 splits).
inline constexpr int kTightDepth = 3;

// full[i + j] += x[i] y[j] for all i, j: the untruncated product of two coefficient arrays.
// Each full[k] gets its terms in the order of increasing i, one rounding per product and per
// addition (what the (N + 2) u bound of the products counts). Vectorised on pairs of doubles
// (GCC/Clang vector extension; the same IEEE operations element-wise): the accumulators are the
// aligned pairs F[p] = (full[2p], full[2p + 1]), kept in registers (no store-to-load forwarding
// of overlapping unaligned pairs, which stalled), and y is read as aligned pairs too:
// (y[2q], y[2q + 1]) for an even i, (y[2q - 1], y[2q]) for an odd i, with y[-1] = y[L] = 0, so
// the padding only adds x[i] * 0 = 0 to an entry (or to the unused F[L - 1][1]). No test on zero
// x[i]: branch-free is faster even for the powers of a centred argument, whose leading zeros
// then add exact zeros. (A term 0 * inf is NaN, but an infinite or NaN coefficient makes its
// operand's sum |c| infinite or NaN, so the rigorous rounding term (N + 2) u A_x A_y of every
// product, and with it the remainder, is infinite or NaN (domain_error), never finite.)
template <std::size_t L>
void convolve(const std::array<double, L>& x, const std::array<double, L>& y,
              std::array<double, 2 * L - 1>& full) {
  using Pair = double __attribute__((vector_size(16)));
  constexpr std::size_t kQ0 = (L + 1) / 2, kQ1 = L / 2 + 1;
  const auto at = [&y](std::size_t j) { return j < L ? y[j] : 0.0; };  // j = -1 wraps: 0
  Pair y0[kQ0], y1[kQ1], f[L];
  for (std::size_t q = 0; q < kQ0; ++q) y0[q] = Pair{at(2 * q), at(2 * q + 1)};
  for (std::size_t q = 0; q < kQ1; ++q) y1[q] = Pair{at(2 * q - 1), at(2 * q)};
  for (std::size_t p = 0; p < L; ++p) f[p] = Pair{0.0, 0.0};
#pragma GCC unroll 41
  for (std::size_t i = 0; i < L; ++i) {  // unrolled: constant indices keep f in registers
    const double xi = x[i];
    const Pair xx = {xi, xi};
    const std::size_t m = i / 2;
    if (i % 2 == 0) {
      for (std::size_t q = 0; q < kQ0; ++q) f[m + q] += xx * y0[q];
    } else {
      for (std::size_t q = 0; q < kQ1; ++q) f[m + q] += xx * y1[q];
    }
  }
  for (std::size_t k = 0; k < 2 * L - 1; ++k) full[k] = f[k / 2][k % 2];
}

inline void checkFinite(double v, const char* op, const char* type = "TaylorModel") {
  if (v != v) taylor::detail::throwDomain(std::string(type) + ": NaN operand in " + op);
}
}  // namespace taylor::detail

inline Interval TimeDomain::normalize(const Interval& t) const {
  return (t - Interval(center_)) / Interval(half_);
}

// Private helpers shared by the operations.
template <int N, RemainderMode M>
struct TaylorModel<N, M>::Access {
  using TM = TaylorModel<N, M>;
  static constexpr bool kRem = M != RemainderMode::none;
  static constexpr bool kRound = M == RemainderMode::rigorous;
  static constexpr double kU = rounding::kUnitRoundoff;

  static const TimeDomain& merge(const TimeDomain& a, const TimeDomain& b) {
    if (!a.isSet()) return b;
    if (!b.isSet() || a == b) return a;
    taylor::detail::throwDifferentDomains(a, b);
  }

  // Rounding error of coefficients each computed with relative error <= f * u.
  static void addRounding(TM& r, double f) {
    if constexpr (kRound)
      r.rem_ +=
          taylor::detail::symmetric(rounding::errorBound(f * kU * taylor::detail::sumAbs(r.c_)));
  }

  // y times a model without domain (a constant a + S): (P + R)(a + S) = aP + R(a + S) + P S.
  static TM mulConstant(const TM& y, const TM& x) {
    TM r = y;
    const double a = x.c_[0];
    for (auto& v : r.c_) v *= a;
    if constexpr (kRem) {
      r.rem_ = y.rem_ * (Interval(a) + x.rem_) + y.polynomialBound() * x.rem_;
      addRounding(r, 1.0);
    }
    return r;
  }

  static TM mul(const TM& x, const TM& y) {
    if (!x.dom_.isSet()) return mulConstant(y, x);
    if (!y.dom_.isSet()) return mulConstant(x, y);
    if (!(x.dom_ == y.dom_)) taylor::detail::throwDifferentDomains(x.dom_, y.dom_);
    std::array<double, 2 * N + 1> full;
    taylor::detail::convolve(x.c_, y.c_, full);
    TM r;
    r.dom_ = x.dom_;
    for (int k = 0; k <= N; ++k) r.c_[k] = full[k];
    if constexpr (kRem) {
      // (P1 + R1)(P2 + R2) - [P1 P2]_{<=N} = [P1 P2]_{>N} + (P1 + R1) R2 + P2 R1, and with the
      // ranges B1, B2 of P1, P2 the cross terms lie in (B1 + R1) R2 + B2 R1: one interval product
      // fewer than B1 R2 + B2 R1 + R1 R2, and no wider (subdistributivity, up to rounding).
      double ax = 0.0, ay = 0.0;
      const Interval bx = taylor::detail::polynomialRange(x.c_, &ax);
      const Interval by = taylor::detail::polynomialRange(y.c_, &ay);
      // The truncated terms' extents and (rigorous) the rounding of every coefficient of the full
      // product, sum_k |err_k| <= (N + 2) u (sum|x_i|)(sum|y_j|), added as non-negative terms of
      // the same float sums: [-errorBound(dn + e), errorBound(up + e)].
      const taylor::detail::Extents t = taylor::detail::extents(full, N + 1, 2 * N);
      double e = 0.0;
      if constexpr (kRound) e = (N + 2) * kU * ax * ay;
      Interval rem(-rounding::errorBound(t.dn + e), rounding::errorBound(t.up + e));
      rem += (bx + x.rem_) * y.rem_;
      rem += by * x.rem_;
      r.rem_ = rem;
    }
    return r;
  }

  // sum_k F[k] p[k] with p[k] = h^k (p[0] = 1): the series of an intrinsic. One fused pass:
  // coefficients sum_k mid(F_k) p_k, and a symmetric remainder bounding
  //   sum_k |F_k - mid(F_k)| |P_k| + |F_k| |R_k|   (|P_k| <= sum_j |p_kj| on s in [-1, 1])
  // plus (rigorous) the rounding of the sums, <= (N + 2) u sum_k |mid F_k| sum_j |p_kj|.
  static TM combine(const std::array<TM, N + 1>& p, const std::array<Interval, N + 1>& f,
                    const TimeDomain& dom) {
    TM r;
    r.dom_ = dom;
    double spread = 0.0, rounding = 0.0;
    for (int k = 0; k <= N; ++k) {
      const double m = f[k].mid();
      const TM& pk = p[k];
      for (int j = 0; j <= N; ++j) r.c_[j] += m * pk.c_[j];
      if constexpr (kRem) {
        const double a = taylor::detail::sumAbs(pk.c_);
        spread += f[k].rad() * a + mag(f[k]) * mag(pk.rem_);
        if constexpr (kRound) rounding += std::fabs(m) * a;
      }
    }
    if constexpr (kRem) {
      double e = spread;
      if constexpr (kRound) e += (N + 2) * kU * rounding;
      r.rem_ = taylor::detail::symmetric(rounding::errorBound(e));
    }
    return r;
  }

  // x * y for two models on the same domain with a symmetric remainder computed in magnitudes
  // (no interval operations): |R| <= |trunc| + A_x |R_y| + A_y |R_x| + |R_x||R_y| + rounding,
  // A = sum |coefficients| >= max |P| on [-1, 1]. Used for the powers inside the intrinsics.
  static TM mulSymmetric(const TM& x, const TM& y) {
    std::array<double, 2 * N + 1> full;
    taylor::detail::convolve(x.c_, y.c_, full);
    TM r;
    r.dom_ = x.dom_;
    for (int k = 0; k <= N; ++k) r.c_[k] = full[k];
    if constexpr (kRem) {
      double trunc = 0.0;
      for (int k = N + 1; k <= 2 * N; ++k) trunc += std::fabs(full[k]);
      const double ax = taylor::detail::sumAbs(x.c_), ay = taylor::detail::sumAbs(y.c_);
      const double rx = mag(x.rem_), ry = mag(y.rem_);
      double e = trunc + ax * ry + ay * rx + rx * ry;
      if constexpr (kRound) e += (N + 2) * kU * ax * ay;
      r.rem_ = taylor::detail::symmetric(rounding::errorBound(e));
    }
    return r;
  }

  // Powers h^0..h^N of h (h^0 = 1 on h's domain).
  static std::array<TM, N + 1> powers(const TM& h) {
    std::array<TM, N + 1> p;
    p[0] = TM(1.0);
    p[0].dom_ = h.dom_;
    if constexpr (N >= 1) p[1] = h;
    if (!h.dom_.isSet()) {
      for (int k = 2; k <= N; ++k) p[k] = mul(p[k - 1], h);
      return p;
    }
    for (int k = 2; k <= N; ++k) {
      p[k] = (k % 2 == 0) ? mulSymmetric(p[k / 2], p[k / 2]) : mulSymmetric(p[k - 1], h);
    }
    return p;
  }

  static constexpr const char* kName = "TaylorModel";

  // Splits y into c0 + h and returns h; bh = B(h) + R and xi = c0 + bh (where the Lagrange term's
  // derivative is taken). B is the cheap polynomialBound() of h while it suffices; the Bernstein
  // range (tightPolynomialBound(), met with the cheap bound) replaces it when the cheap one fails
  // the intrinsic's domain test ok(xi), or when it is more than kTightenRatio times wider than the
  // hull of h(-1), h(0) = 0 and h(1), a lower estimate of h's true range (looseBound). The common
  // arguments (joint angles on a span: nearly monotone polynomials) keep the O(N) path; the
  // Bernstein range costs O(N^2) per split.
  template <class Ok>
  static TM center(const TM& y, Interval* bh, Interval* xi, Ok ok) {
    TM h = y;
    h.c_[0] = 0.0;
    Interval p = h.polynomialBound();
    *bh = p + h.rem_;
    *xi = Interval(y.c_[0]) + *bh;
    if constexpr (N >= 1) {
      double even = 0.0, odd = 0.0;  // h(1) = even + odd, h(-1) = even - odd
      for (int k = 1; k <= N; ++k) (k % 2 == 0 ? even : odd) += h.c_[k];
      const double a = even + odd, b = even - odd;
      const double lo = rounding::minOf(rounding::minOf(a, b), 0.0);
      const double hi = rounding::maxOf(rounding::maxOf(a, b), 0.0);
      if (!ok(*xi) || taylor::detail::looseBound(p, lo, hi, y.c_[0])) {
        p = intersect(p,
                      taylor::detail::bernsteinPolynomialRange(h.c_, taylor::detail::kTightDepth));
        *bh = p + h.rem_;
        *xi = Interval(y.c_[0]) + *bh;
      }
    }
    return h;
  }

  // The full series: sum_{k<=N} F_k h^k + remainder.
  static TM series(const TM& y, const TM& h, const std::array<Interval, N + 1>& f,
                   const Interval& remainder) {
    TM r = combine(powers(h), f, y.dom_);
    if constexpr (kRem) r.rem_ += remainder;
    return r;
  }

  // Widens the remainder only: the polynomial (and with it the model's c0) is unchanged.
  static void addToRemainder(TM& r, const Interval& term) { r.rem_ += term; }
};

// ---- construction ----

template <int N, RemainderMode M>
TaylorModel<N, M>::TaylorModel(double c) : c_{}, rem_(0.0) {
  taylor::detail::checkFinite(c, "construction");
  c_[0] = c;
}

template <int N, RemainderMode M>
TaylorModel<N, M>::TaylorModel(const Interval& c) : c_{}, rem_(0.0) {
  c_[0] = c.mid();
  if constexpr (M != RemainderMode::none) rem_ = c - Interval(c_[0]);
}

template <int N, RemainderMode M>
TaylorModel<N, M>::TaylorModel(const Coefficients& c, const Interval& remainder,
                               const TimeDomain& domain)
    : c_(c), rem_(M == RemainderMode::none ? Interval(0.0) : remainder), dom_(domain) {
  for (double v : c_) taylor::detail::checkFinite(v, "construction from coefficients");
}

template <int N, RemainderMode M>
TaylorModel<N, M> TaylorModel<N, M>::identity(const Interval& domain) {
  static_assert(N >= 1, "identity needs order >= 1");
  TaylorModel r;
  r.dom_ = TimeDomain(domain);
  r.c_[0] = r.dom_.center();
  r.c_[1] = r.dom_.halfWidth();
  return r;
}

template <int N, RemainderMode M>
TaylorModel<N, M> TaylorModel<N, M>::constant(double c, const Interval& domain) {
  TaylorModel r(c);
  r.dom_ = TimeDomain(domain);
  return r;
}

// ---- range, evaluation, calculus ----

template <int N, RemainderMode M>
Interval TaylorModel<N, M>::polynomialBound() const {
  double abs_sum;  // unused: the compiler drops its sum
  return taylor::detail::polynomialRange(c_, &abs_sum);
}

template <int N, RemainderMode M>
Interval TaylorModel<N, M>::tightPolynomialBound() const {
  return intersect(polynomialBound(),
                   taylor::detail::bernsteinPolynomialRange(c_, taylor::detail::kTightDepth));
}

template <int N, RemainderMode M>
Interval TaylorModel<N, M>::evaluate(double t) const {
  taylor::detail::checkFinite(t, "evaluate");
  if (!dom_.isSet()) return Interval(c_[0]) + rem_;
  if (t < dom_.lower() || t > dom_.upper()) {
    taylor::detail::throwDomain("TaylorModel::evaluate: t = " + std::to_string(t) +
                                " outside the domain " + toString(dom_.interval()));
  }
  const Interval s = dom_.normalize(Interval(t));
  Interval v(c_[N]);
  for (int k = N - 1; k >= 0; --k) v = v * s + Interval(c_[k]);
  return v + rem_;
}

template <int N, RemainderMode M>
Interval TaylorModel<N, M>::integral() const {
  if (!dom_.isSet())
    taylor::detail::throwDomain("TaylorModel::integral: constant without a time domain");
  const Interval s0 = dom_.normalize(Interval(dom_.lower()));
  const Interval s1 = dom_.normalize(Interval(dom_.upper()));
  Interval sum(0.0);
  Interval p0 = s0, p1 = s1;  // s^(k+1)
  for (int k = 0; k <= N; ++k) {
    sum += Interval(c_[k]) * (p1 - p0) / Interval(static_cast<double>(k + 1));
    p0 *= s0;
    p1 *= s1;
  }
  const Interval length = Interval(dom_.upper()) - Interval(dom_.lower());
  return sum * Interval(dom_.halfWidth()) + rem_ * length;
}

template <int N, RemainderMode M>
TaylorModel<N, M> TaylorModel<N, M>::derivative() const {
  TaylorModel r;
  if (!dom_.isSet()) return r;
  r.dom_ = dom_;
  for (int k = 1; k <= N; ++k) r.c_[k - 1] = (k * c_[k]) / dom_.halfWidth();
  Access::addRounding(r, 3.0);
  return r;
}

// ---- arithmetic ----

template <int N, RemainderMode M>
TaylorModel<N, M> TaylorModel<N, M>::operator-() const {
  TaylorModel r = *this;
  for (auto& v : r.c_) v = -v;
  r.rem_ = -rem_;
  return r;
}

template <int N, RemainderMode M>
TaylorModel<N, M>& TaylorModel<N, M>::operator+=(const TaylorModel& y) {
  dom_ = Access::merge(dom_, y.dom_);
  if (!y.dom_.isSet()) {  // a constant: only c0 moves
    c_[0] += y.c_[0];
    if constexpr (Access::kRem) rem_ += y.rem_;
    if constexpr (Access::kRound)
      rem_ += taylor::detail::symmetric(
          rounding::errorBound(rounding::kUnitRoundoff * std::fabs(c_[0])));
    return *this;
  }
  for (int k = 0; k <= N; ++k) c_[k] += y.c_[k];
  if constexpr (Access::kRem) rem_ += y.rem_;
  Access::addRounding(*this, 1.0);
  return *this;
}

template <int N, RemainderMode M>
TaylorModel<N, M>& TaylorModel<N, M>::operator-=(const TaylorModel& y) {
  return *this += -y;
}

template <int N, RemainderMode M>
TaylorModel<N, M>& TaylorModel<N, M>::operator*=(const TaylorModel& y) {
  return *this = Access::mul(*this, y);
}

template <int N, RemainderMode M>
TaylorModel<N, M>& TaylorModel<N, M>::operator/=(const TaylorModel& y) {
  return *this = Access::mul(*this, inv(y));
}

template <int N, RemainderMode M>
TaylorModel<N, M>& TaylorModel<N, M>::operator+=(double y) {
  taylor::detail::checkFinite(y, "addition");
  c_[0] += y;
  if constexpr (Access::kRound)
    rem_ +=
        taylor::detail::symmetric(rounding::errorBound(rounding::kUnitRoundoff * std::fabs(c_[0])));
  return *this;
}

template <int N, RemainderMode M>
TaylorModel<N, M>& TaylorModel<N, M>::operator-=(double y) {
  return *this += -y;
}

template <int N, RemainderMode M>
TaylorModel<N, M>& TaylorModel<N, M>::operator*=(double y) {
  taylor::detail::checkFinite(y, "multiplication");
  for (auto& v : c_) v *= y;
  if constexpr (Access::kRem) rem_ *= Interval(y);
  Access::addRounding(*this, 1.0);
  return *this;
}

template <int N, RemainderMode M>
TaylorModel<N, M>& TaylorModel<N, M>::operator/=(double y) {
  taylor::detail::checkFinite(y, "division");
  if (y == 0.0) taylor::detail::throwDomain("TaylorModel: division by the double 0");
  for (auto& v : c_) v /= y;
  if constexpr (Access::kRem) rem_ /= Interval(y);
  Access::addRounding(*this, 1.0);
  return *this;
}

template <int N, RemainderMode M>
TaylorModel<N, M>& TaylorModel<N, M>::operator+=(const Interval& y) {
  const double m = y.mid();
  c_[0] += m;
  if constexpr (Access::kRem) rem_ += y - Interval(m);
  if constexpr (Access::kRound)
    rem_ +=
        taylor::detail::symmetric(rounding::errorBound(rounding::kUnitRoundoff * std::fabs(c_[0])));
  return *this;
}

template <int N, RemainderMode M>
TaylorModel<N, M>& TaylorModel<N, M>::operator-=(const Interval& y) {
  return *this += -y;
}

template <int N, RemainderMode M>
TaylorModel<N, M>& TaylorModel<N, M>::operator*=(const Interval& y) {
  // (P + R) y = P m + [P (y - m) + R y],  m = mid(y).
  const double m = y.mid();
  Interval spread(0.0);
  if constexpr (Access::kRem) spread = polynomialBound() * (y - Interval(m));
  for (auto& v : c_) v *= m;
  if constexpr (Access::kRem) rem_ = rem_ * y + spread;
  Access::addRounding(*this, 1.0);
  return *this;
}

template <int N, RemainderMode M>
TaylorModel<N, M> operator*(const TaylorModel<N, M>& x, const TaylorModel<N, M>& y) {
  return TaylorModel<N, M>::Access::mul(x, y);
}

template <int N, RemainderMode M>
TaylorModel<N, M> operator/(const TaylorModel<N, M>& x, const TaylorModel<N, M>& y) {
  return TaylorModel<N, M>::Access::mul(x, inv(y));
}

template <int N, RemainderMode M>
TaylorModel<N, M> operator/(double x, const TaylorModel<N, M>& y) {
  return inv(y) * x;
}

template <int N, RemainderMode M>
TaylorModel<N, M> operator/(const TaylorModel<N, M>& x, const Interval& y) {
  return x * inv(y);
}

template <int N, RemainderMode M>
TaylorModel<N, M> operator/(const Interval& x, const TaylorModel<N, M>& y) {
  return inv(y) * x;
}

// ---- intrinsics ----

template <int N, RemainderMode M>
TaylorModel<N, M> square(const TaylorModel<N, M>& x) {
  return x * x;
}

template <int N, RemainderMode M>
TaylorModel<N, M> pow(const TaylorModel<N, M>& x, int n) {
  // x^n by squaring, for the magnitude m = |n| (unsigned: n = INT_MIN has no int negation).
  const auto power = [](const TaylorModel<N, M>& y, unsigned m) {
    TaylorModel<N, M> result(1.0), base = y;
    result += 0.0 * y;  // takes y's domain
    while (m > 0) {
      if (m & 1u) result *= base;
      m >>= 1;
      if (m > 0) base *= base;
    }
    return result;
  };
  // x^-m = (1/x)^m: inverting first needs only x's range to avoid 0 (the enclosure of x^m is
  // wider and can reach 0 where x's does not).
  if (n < 0) return power(inv(x), 0u - static_cast<unsigned>(n));
  return power(x, static_cast<unsigned>(n));
}

namespace taylor::detail {
// The Lagrange term f^(N+1)(xi)/(N+1)! h^(N+1) for h in bh, xi between c0 and c0 + h. The two
// signs of h are bounded apart (xi in c0 + [h_lo, 0], resp. c0 + [0, h_hi]), which keeps h and
// xi coupled: derivative(xiRange) encloses f^(N+1)(xi)/(N+1)! over xiRange.
template <int N, class Derivative>
Interval lagrangeTerm(double c0, const Interval& bh, Derivative derivative) {
  Interval r(0.0);
  bool any = false;
  const auto side = [&](const Interval& hs) {
    const Interval xi = Interval(c0) + hull(Interval(0.0), hs);
    const Interval term = derivative(xi) * pow(hs, N + 1);
    r = any ? hull(r, term) : term;
    any = true;
  };
  if (bh.lower() < 0.0) side(Interval(bh.lower(), std::fmin(bh.upper(), 0.0)));
  if (bh.upper() > 0.0) side(Interval(std::fmax(bh.lower(), 0.0), bh.upper()));
  return r;
}

// Domain tests of the intrinsics' argument range xi (Access::center).
inline bool anywhere(const Interval&) { return true; }
inline bool awayFromZero(const Interval& xi) { return !containsZero(xi); }
inline bool positive(const Interval& xi) { return xi.lower() > 0.0; }

// The intrinsics' series, written once for both model types (TaylorModel<N, M> and
// TaylorModelN<N, D, M>): each splits x into c0 + h (Access::center), takes the series
// coefficients F_k as intervals around c0 and a remainder bound for h in B(h), and sums
// F_k h^k with the type's own powers and combine (Access::series). TM::kOrder is N.

// 1/(c0 + h) = sum_k (-1)^k h^k / c0^(k+1);  remainder (-h)^(N+1) / (c0^(N+1) (c0 + h)).
template <class TM>
TM seriesInv(const TM& x) {
  using A = typename TM::Access;
  constexpr int N = TM::kOrder;
  Interval bh, xi;
  const auto h = A::center(x, &bh, &xi, awayFromZero);
  if (containsZero(xi)) throwTaylorDomain(A::kName, "inv", xi, "contains 0");
  const Interval ic = inv(Interval(x.coefficients()[0]));
  std::array<Interval, N + 1> f;
  f[0] = ic;
  for (int k = 1; k <= N; ++k) f[k] = -(f[k - 1] * ic);
  // Exact remainder: 1/(c0 + h) - sum_{k<=N} (-h)^k / c0^(k+1) = (-h)^(N+1) / (c0^(N+1) (c0 + h)).
  Interval rem(0.0);
  if constexpr (A::kRem) rem = pow(-bh, N + 1) * pow(ic, N + 1) * inv(xi);
  return A::series(x, h, f, rem);
}

// sqrt(c0 + h) = sum_k binom(1/2, k) c0^(1/2 - k) h^k;  Lagrange: binom(1/2, N+1) xi^(1/2-N-1).
template <class TM>
TM seriesSqrt(const TM& x) {
  using A = typename TM::Access;
  constexpr int N = TM::kOrder;
  Interval bh, xi;
  const auto h = A::center(x, &bh, &xi, positive);
  if (!(xi.lower() > 0.0)) throwTaylorDomain(A::kName, "sqrt", xi, "is not positive");
  const Interval c0(x.coefficients()[0]);
  const Interval ic = inv(c0);
  std::array<Interval, N + 1> f;
  Interval binom(1.0), power = sqrt(c0);
  for (int k = 0; k <= N; ++k) {
    f[k] = binom * power;
    binom = binom * Interval(0.5 - k) / Interval(static_cast<double>(k + 1));
    power = power * ic;
  }
  Interval rem(0.0);
  if constexpr (A::kRem) {
    rem = lagrangeTerm<N>(x.coefficients()[0], bh,
                          [&](const Interval& z) { return binom * sqrt(z) * pow(inv(z), N + 1); });
  }
  return A::series(x, h, f, rem);
}

// exp(c0 + h) = exp(c0) sum_k h^k / k!;  Lagrange: exp(xi) / (N+1)!.
template <class TM>
TM seriesExp(const TM& x) {
  using A = typename TM::Access;
  constexpr int N = TM::kOrder;
  Interval bh, xi;
  const auto h = A::center(x, &bh, &xi, anywhere);
  const Interval e = exp(Interval(x.coefficients()[0]));
  std::array<Interval, N + 1> f;
  for (int k = 0; k <= N; ++k) f[k] = e * inverseFactorial(k);
  Interval rem(0.0);
  if constexpr (A::kRem) {
    rem = lagrangeTerm<N>(x.coefficients()[0], bh,
                          [](const Interval& z) { return exp(z) * inverseFactorial(N + 1); });
  }
  return A::series(x, h, f, rem);
}

// log(c0 + h) = log(c0) + sum_{k>=1} (-1)^(k+1) h^k / (k c0^k);  remainder in integral form.
template <class TM>
TM seriesLog(const TM& x) {
  using A = typename TM::Access;
  constexpr int N = TM::kOrder;
  Interval bh, xi;
  const auto h = A::center(x, &bh, &xi, positive);
  if (!(xi.lower() > 0.0)) throwTaylorDomain(A::kName, "log", xi, "is not positive");
  const Interval c0(x.coefficients()[0]);
  const Interval ic = inv(c0);
  std::array<Interval, N + 1> f;
  f[0] = log(c0);
  Interval power(1.0);
  for (int k = 1; k <= N; ++k) {
    power = power * ic;
    f[k] = (k % 2 == 1 ? 1.0 : -1.0) * power / Interval(static_cast<double>(k));
  }
  // Integral form with u = h / c0: log(1 + u) - sum_{k<=N} (-1)^(k+1) u^k / k
  //   = (-1)^N int_0^u t^N / (1 + t) dt, in (-1)^N [0, u^(N+1)/(N+1)] for u >= 0 and in
  //   [-|u|^(N+1) / ((N+1)(1+u)), 0] for u < 0.
  Interval rem(0.0);
  if constexpr (A::kRem) {
    const Interval u = bh * ic;
    const Interval n1(static_cast<double>(N + 1));
    bool any = false;
    if (u.upper() > 0.0) {
      const double b = (pow(Interval(u.upper()), N + 1) / n1).upper();
      rem = N % 2 == 0 ? Interval(0.0, b) : Interval(-b, 0.0);
      any = true;
    }
    if (u.lower() < 0.0) {
      const Interval d = Interval(1.0) + Interval(u.lower());
      if (!(d.lower() > 0.0)) throwTaylorDomain(A::kName, "log", xi, "is not positive");
      const double b = (pow(Interval(-u.lower()), N + 1) / (n1 * d)).upper();
      const Interval side(-b, 0.0);
      rem = any ? hull(rem, side) : side;
    }
  }
  return A::series(x, h, f, rem);
}

// The k-th derivative of sin (phase 0) or cos (phase 1) from enclosures of sin and cos:
// sin^(k) = sin(. + k pi/2).
inline Interval trigDerivative(int k, int phase, const Interval& s, const Interval& c) {
  switch ((k + phase) % 4) {
    case 0:
      return s;
    case 1:
      return c;
    case 2:
      return -s;
    default:
      return -c;
  }
}

// Enclosures of sin and cos on xi = c0 + B(h) (the Lagrange term's derivative bound), given
// sc0, cc0 enclosing sin c0 and cos c0. For a narrow B(h) (|h| <= 1/8) without a further
// elementary-function call: sin(c0 + h) = sin c0 + cos c0 h - sin(z) h^2/2 for some z, |sin z| <= 1
// (cos(c0 + h) = cos c0 - sin c0 h - cos(z) h^2/2), within [-1, 1]; the bound is at most
// |B(h)|^2 wider than sin(xi)'s, and enters the remainder times |B(h)|^(N+1)/(N+1)!. Wider: the
// interval sin and cos of xi.
inline void trigOnRange(const Interval& sc0, const Interval& cc0, const Interval& bh,
                        const Interval& xi, Interval* sxi, Interval* cxi) {
  if (bh.lower() >= -0.125 && bh.upper() <= 0.125) {
    const double q = (square(bh) * Interval(0.5)).upper();  // >= h^2/2 on B(h)
    const Interval quad(-q, q), unit(-1.0, 1.0);
    *sxi = intersect(sc0 + cc0 * bh + quad, unit);
    *cxi = intersect(cc0 - sc0 * bh + quad, unit);
    return;
  }
  *sxi = sin(xi);
  *cxi = cos(xi);
}

// sin(c0 + h) = sum_k sin^(k)(c0)/k! h^k;  Lagrange: sin^(N+1)(xi)/(N+1)!  (likewise cos).
template <class TM>
void seriesSinCos(const TM& x, TM* s, TM* c) {
  using A = typename TM::Access;
  constexpr int N = TM::kOrder;
  Interval bh, xi;
  const auto h = A::center(x, &bh, &xi, anywhere);
  const Interval c0(x.coefficients()[0]);
  const Interval sc0 = sin(c0), cc0 = cos(c0);
  std::array<Interval, N + 1> fs, fc;
  for (int k = 0; k <= N; ++k) {
    fs[k] = trigDerivative(k, 0, sc0, cc0) * inverseFactorial(k);
    fc[k] = trigDerivative(k, 1, sc0, cc0) * inverseFactorial(k);
  }
  const auto p = A::powers(h);
  if (s != nullptr) *s = A::combine(p, fs, x.domain());
  if (c != nullptr) *c = A::combine(p, fc, x.domain());
  if constexpr (A::kRem) {
    // Lagrange term with sin and cos of xi = c0 + B(h) computed once for both functions.
    Interval sxi, cxi;
    trigOnRange(sc0, cc0, bh, xi, &sxi, &cxi);
    const Interval hn = pow(bh, N + 1) * inverseFactorial(N + 1);
    // Into the remainders only: the polynomial part stays the truncated series (the same in
    // every remainder mode), which the objective and the optimiser's coefficients rely on.
    if (s != nullptr) A::addToRemainder(*s, trigDerivative(N + 1, 0, sxi, cxi) * hn);
    if (c != nullptr) A::addToRemainder(*c, trigDerivative(N + 1, 1, sxi, cxi) * hn);
  }
}

// sinh(c0 + h) = sum_k sinh^(k)(c0)/k! h^k (sinh^(k) = sinh for even k, cosh for odd; cosh the
// other way round);  Lagrange: the (N+1)-th derivative at xi over (N+1)!.
template <class TM>
TM seriesHyperbolic(const TM& x, int phase) {  // phase 0: sinh, 1: cosh
  using A = typename TM::Access;
  constexpr int N = TM::kOrder;
  Interval bh, xi;
  const auto h = A::center(x, &bh, &xi, anywhere);
  const Interval c0(x.coefficients()[0]);
  const Interval sh = sinh(c0), ch = cosh(c0);
  std::array<Interval, N + 1> f;
  for (int k = 0; k <= N; ++k) f[k] = ((k + phase) % 2 == 0 ? sh : ch) * inverseFactorial(k);
  Interval rem(0.0);
  if constexpr (A::kRem) {
    rem = lagrangeTerm<N>(x.coefficients()[0], bh, [phase](const Interval& z) {
      return ((N + 1 + phase) % 2 == 0 ? sinh(z) : cosh(z)) * inverseFactorial(N + 1);
    });
  }
  return A::series(x, h, f, rem);
}

// The Taylor coefficients a_k = f^(k)(z)/k!, k = 0..n, of atan, asin (sign +1) or acos (sign -1)
// and tan at z, for an interval z: each is an arithmetic expression in z, so its interval
// evaluation encloses a_k(z') for every z' in z (what the Lagrange terms need).
// atan' = g = 1/(1 + z^2): (1 + z^2 + 2 z h + h^2) G(h) = 1, so G_0 = 1/(1 + z^2),
//   G_k = -(2 z G_{k-1} + G_{k-2}) G_0;  a_0 = atan(z), a_k = G_{k-1}/k.
template <int n>
std::array<Interval, n + 1> atanCoefficients(const Interval& z) {
  std::array<Interval, n + 1> a;
  a[0] = atan(z);
  if constexpr (n >= 1) {
    const Interval g0 = inv(Interval(1.0) + square(z)), twice = Interval(2.0) * z;
    Interval gm2(0.0), gm1 = g0;  // G_{k-2}, G_{k-1}
    a[1] = g0;
    for (int k = 2; k <= n; ++k) {
      const Interval g = -((twice * gm1 + gm2) * g0);
      a[k] = g / Interval(static_cast<double>(k));
      gm2 = gm1;
      gm1 = g;
    }
  }
  return a;
}
// asin' = g = (1 - z^2)^(-1/2), (1 - z^2) g' = z g: G_0 = 1/sqrt(1 - z^2),
//   G_{k+1} = ((2k + 1) z G_k + k G_{k-1}) / ((k + 1)(1 - z^2));  a_k = sign G_{k-1}/k (k >= 1),
//   a_0 = asin(z) or acos(z). Needs z within (-1, 1).
template <int n>
std::array<Interval, n + 1> arcsinCoefficients(const Interval& z, int sign) {
  std::array<Interval, n + 1> a;
  a[0] = sign > 0 ? asin(z) : acos(z);
  if constexpr (n >= 1) {
    const Interval d = Interval(1.0) - square(z);  // > 0 on (-1, 1)
    const Interval id = inv(d), sg(static_cast<double>(sign));
    Interval gm1(0.0), g = inv(sqrt(d));  // G_{k-1}, G_k
    a[1] = sg * g;
    for (int k = 0; k + 2 <= n; ++k) {
      const Interval next =
          (Interval(2.0 * k + 1.0) * z * g + Interval(static_cast<double>(k)) * gm1) * id /
          Interval(static_cast<double>(k + 1));
      gm1 = g;
      g = next;
      a[k + 2] = sg * g / Interval(static_cast<double>(k + 2));
    }
  }
  return a;
}
// tan' = 1 + tan^2: (k + 1) T_{k+1} = [k = 0] + sum_{i=0}^{k} T_i T_{k-i},  T_0 = tan(z).
template <int n>
std::array<Interval, n + 1> tanCoefficients(const Interval& z) {
  std::array<Interval, n + 1> a;
  a[0] = tan(z);
  for (int k = 0; k + 1 <= n; ++k) {
    Interval acc(k == 0 ? 1.0 : 0.0);
    for (int i = 0; i <= k / 2; ++i) {
      const Interval term = i == k - i ? square(a[i]) : Interval(2.0) * (a[i] * a[k - i]);
      acc += term;
    }
    a[k + 1] = acc / Interval(static_cast<double>(k + 1));
  }
  return a;
}

// Domain tests of asin/acos (xi within (-1, 1)) and tan (no pole in xi: cos(xi) avoids 0).
inline bool insideUnit(const Interval& xi) { return xi.lower() > -1.0 && xi.upper() < 1.0; }
inline bool noTanPole(const Interval& xi) { return !containsZero(cos(xi)); }

// f(c0 + h) = sum_k a_k(c0) h^k + a_{N+1}(xi) h^(N+1) for the coefficient generator `coeffs`
// (atanCoefficients, ...): the series around c0 and the Lagrange term from the same recurrence.
template <class TM, class Coeffs>
TM seriesFromCoefficients(const TM& x, const Interval& bh, const TM& h, Coeffs coeffs) {
  using A = typename TM::Access;
  constexpr int N = TM::kOrder;
  const auto c = coeffs(Interval(x.coefficients()[0]), std::integral_constant<int, N>{});
  std::array<Interval, N + 1> f;
  for (int k = 0; k <= N; ++k) f[k] = c[k];
  Interval rem(0.0);
  if constexpr (A::kRem) {
    rem = lagrangeTerm<N>(x.coefficients()[0], bh, [&](const Interval& z) {
      return coeffs(z, std::integral_constant<int, N + 1>{})[N + 1];
    });
  }
  return A::series(x, h, f, rem);
}

// atan(c0 + h): no domain restriction.
template <class TM>
TM seriesAtan(const TM& x) {
  using A = typename TM::Access;
  Interval bh, xi;
  const auto h = A::center(x, &bh, &xi, anywhere);
  return seriesFromCoefficients(
      x, bh, h, [](const Interval& z, auto n) { return atanCoefficients<decltype(n)::value>(z); });
}

// asin (sign +1) or acos (sign -1) of c0 + h: the range must lie inside (-1, 1) (the derivatives
// are unbounded at +-1).
template <class TM>
TM seriesArcsin(const TM& x, int sign) {
  using A = typename TM::Access;
  Interval bh, xi;
  const auto h = A::center(x, &bh, &xi, insideUnit);
  if (!insideUnit(xi))
    throwTaylorDomain(A::kName, sign > 0 ? "asin" : "acos", xi, "is not inside (-1, 1)");
  return seriesFromCoefficients(x, bh, h, [sign](const Interval& z, auto n) {
    return arcsinCoefficients<decltype(n)::value>(z, sign);
  });
}

// tan(c0 + h): the range must hold no pole k pi + pi/2.
template <class TM>
TM seriesTan(const TM& x) {
  using A = typename TM::Access;
  Interval bh, xi;
  const auto h = A::center(x, &bh, &xi, noTanPole);
  if (!noTanPole(xi)) throwTaylorDomain(A::kName, "tan", xi, "may hold a pole k pi + pi/2");
  return seriesFromCoefficients(
      x, bh, h, [](const Interval& z, auto n) { return tanCoefficients<decltype(n)::value>(z); });
}

// atan2(y, x) from the ranges of x and y (tightBound()):  x > 0: atan(y/x);  y > 0:
// pi/2 - atan(x/y);  y < 0: -pi/2 - atan(x/y). (x < 0 with y's range holding 0 would need y >= 0
// proven, which an outward-rounded range never gives: refused.) The branch depends on the
// remainders too, so near a branch boundary the polynomial part may differ between modes.
template <class TM>
TM seriesAtan2(const TM& y, const TM& x) {
  using A = typename TM::Access;
  const Interval bx = x.tightBound(), by = y.tightBound();
  const Interval half_pi = pi() * Interval(0.5);
  if (bx.lower() > 0.0) return seriesAtan(y / x);
  if (by.lower() > 0.0) {
    TM r = -seriesAtan(x / y);
    return r += half_pi;
  }
  if (by.upper() < 0.0) {
    TM r = -seriesAtan(x / y);
    return r -= half_pi;
  }
  throwDomain(std::string(A::kName) + ": atan2 of models whose ranges y in " + toString(by) +
              ", x in " + toString(bx) +
              " may hold the origin or cross the branch cut (x < 0, y = 0)");
}
}  // namespace taylor::detail

template <int N, RemainderMode M>
TaylorModel<N, M> tan(const TaylorModel<N, M>& x) {
  return taylor::detail::seriesTan(x);
}

template <int N, RemainderMode M>
TaylorModel<N, M> atan(const TaylorModel<N, M>& x) {
  return taylor::detail::seriesAtan(x);
}

template <int N, RemainderMode M>
TaylorModel<N, M> asin(const TaylorModel<N, M>& x) {
  return taylor::detail::seriesArcsin(x, 1);
}

template <int N, RemainderMode M>
TaylorModel<N, M> acos(const TaylorModel<N, M>& x) {
  return taylor::detail::seriesArcsin(x, -1);
}

template <int N, RemainderMode M>
TaylorModel<N, M> sinh(const TaylorModel<N, M>& x) {
  return taylor::detail::seriesHyperbolic(x, 0);
}

template <int N, RemainderMode M>
TaylorModel<N, M> cosh(const TaylorModel<N, M>& x) {
  return taylor::detail::seriesHyperbolic(x, 1);
}

template <int N, RemainderMode M>
TaylorModel<N, M> atan2(const TaylorModel<N, M>& y, const TaylorModel<N, M>& x) {
  return taylor::detail::seriesAtan2(y, x);
}

template <int N, RemainderMode M>
TaylorModel<N, M> inv(const TaylorModel<N, M>& x) {
  return taylor::detail::seriesInv(x);
}

template <int N, RemainderMode M>
TaylorModel<N, M> sqrt(const TaylorModel<N, M>& x) {
  return taylor::detail::seriesSqrt(x);
}

template <int N, RemainderMode M>
TaylorModel<N, M> exp(const TaylorModel<N, M>& x) {
  return taylor::detail::seriesExp(x);
}

template <int N, RemainderMode M>
TaylorModel<N, M> log(const TaylorModel<N, M>& x) {
  return taylor::detail::seriesLog(x);
}

template <int N, RemainderMode M>
void sincos(const TaylorModel<N, M>& x, TaylorModel<N, M>* s, TaylorModel<N, M>* c) {
  taylor::detail::seriesSinCos(x, s, c);
}

template <int N, RemainderMode M>
TaylorModel<N, M> sin(const TaylorModel<N, M>& x) {
  TaylorModel<N, M> s;
  sincos(x, &s, static_cast<TaylorModel<N, M>*>(nullptr));
  return s;
}

template <int N, RemainderMode M>
TaylorModel<N, M> cos(const TaylorModel<N, M>& x) {
  TaylorModel<N, M> c;
  sincos(x, static_cast<TaylorModel<N, M>*>(nullptr), &c);
  return c;
}

template <int N, RemainderMode M>
std::ostream& operator<<(std::ostream& os, const TaylorModel<N, M>& x) {
  os << "TaylorModel<" << N << ">{";
  for (int k = 0; k <= N; ++k) os << (k ? ", " : "") << x.coefficients()[k];
  os << " | R = " << x.remainder();
  if (x.domain().isSet()) os << " on " << x.domain().interval();
  return os << '}';
}

}  // namespace sipline
