// Implementation of sipline::TaylorModelN (included by taylor_model_n.hpp).
#pragma once

#include <cmath>
#include <limits>
#include <ostream>
#include <stdexcept>

#include "sipline/taylor/rounding.hpp"

namespace sipline {

// ---- the box ----

template <int D>
BoxDomain<D>::BoxDomain(const std::array<Interval, D>& axes) : set_(true) {
  for (int i = 0; i < D; ++i) axes_[static_cast<std::size_t>(i)] = TimeDomain(axes[i]);
}

template <int D>
std::array<Interval, D> BoxDomain<D>::intervals() const {
  std::array<Interval, D> r{};
  for (int i = 0; i < D; ++i) r[i] = axes_[i].interval();
  return r;
}

template <int D>
bool BoxDomain<D>::contains(const std::array<double, D>& x) const {
  for (int i = 0; i < D; ++i) {
    if (!(x[i] >= axes_[i].lower() && x[i] <= axes_[i].upper())) return false;
  }
  return true;
}

template <int D>
bool BoxDomain<D>::contains(const std::array<Interval, D>& x) const {
  for (int i = 0; i < D; ++i) {
    if (!(x[i].lower() >= axes_[i].lower() && x[i].upper() <= axes_[i].upper())) return false;
  }
  return true;
}

// ---- the monomial table ----

namespace taylor::detail {
template <int N, int D>
const MonomialTable<N, D>& MonomialTable<N, D>::get() {
  static const MonomialTable table = [] {
    MonomialTable t;
    // Graded lexicographic: by degree, then by decreasing exponent of x_1, x_2, ...
    for (int deg = 0; deg <= N; ++deg) {
      std::array<int, D> a{};
      a[0] = deg;
      while (true) {
        t.exponents.push_back(a);
        t.degree.push_back(deg);
        unsigned odd = 0;
        for (int i = 0; i < D; ++i)
          odd |= static_cast<unsigned>(a[static_cast<std::size_t>(i)] % 2) << i;
        t.parity.push_back(odd);
        // Next composition of deg into D parts in lexicographically decreasing order.
        int j = D - 2;
        while (j >= 0 && a[static_cast<std::size_t>(j)] == 0) --j;
        if (j < 0) break;
        --a[static_cast<std::size_t>(j)];
        int rest = 0;
        for (int m = j + 1; m < D; ++m) rest += a[static_cast<std::size_t>(m)];
        for (int m = j + 1; m < D; ++m) a[static_cast<std::size_t>(m)] = 0;
        a[static_cast<std::size_t>(j + 1)] = rest + 1;
      }
    }
    int codes = 1;
    for (int i = 0; i < D; ++i) codes *= N + 1;
    t.index.assign(static_cast<std::size_t>(codes), -1);
    const auto code = [](const std::array<int, D>& a) {
      int c = 0;
      for (int i = 0; i < D; ++i) c = c * (N + 1) + a[static_cast<std::size_t>(i)];
      return c;
    };
    for (int k = 0; k < static_cast<int>(t.exponents.size()); ++k)
      t.index[static_cast<std::size_t>(code(t.exponents[static_cast<std::size_t>(k)]))] = k;
    std::vector<std::vector<Pair>> groups(t.exponents.size());
    for (int i = 0; i < kSize; ++i) {
      for (int j = 0; j < kSize; ++j) {
        if (t.degree[static_cast<std::size_t>(i)] + t.degree[static_cast<std::size_t>(j)] > N)
          continue;
        std::array<int, D> a{};
        for (int m = 0; m < D; ++m) {
          a[static_cast<std::size_t>(m)] = t.exponents[static_cast<std::size_t>(i)][m] +
                                           t.exponents[static_cast<std::size_t>(j)][m];
        }
        const int k = t.index[static_cast<std::size_t>(code(a))];
        groups[static_cast<std::size_t>(k)].push_back(
            {static_cast<std::uint16_t>(i), static_cast<std::uint16_t>(j)});
      }
    }
    t.first.push_back(0);
    for (const auto& g : groups) {
      t.pairs.insert(t.pairs.end(), g.begin(), g.end());
      t.first.push_back(static_cast<int>(t.pairs.size()));
      t.max_terms =
          static_cast<int>(g.size()) > t.max_terms ? static_cast<int>(g.size()) : t.max_terms;
    }
    return t;
  }();
  return table;
}

template <int N, int D>
int MonomialTable<N, D>::indexOf(const std::array<int, D>& alpha) const {
  int c = 0, deg = 0;
  for (int i = 0; i < D; ++i) {
    const int a = alpha[static_cast<std::size_t>(i)];
    if (a < 0 || a > N) throw std::out_of_range("TaylorModelN: exponent outside [0, N]");
    deg += a;
    c = c * (N + 1) + a;
  }
  if (deg > N) throw std::out_of_range("TaylorModelN: total degree above N");
  return index[static_cast<std::size_t>(c)];
}

// Whether monomial alpha is even in every variable (then s^alpha >= 0 on [-1, 1]^D).
template <int D>
bool allEven(const std::array<int, D>& alpha) {
  for (int a : alpha)
    if (a % 2 != 0) return false;
  return true;
}

// ---- the tensor Bernstein range of a multivariate polynomial (tightPolynomialBound) ----
//
// A polynomial of total degree <= N in s in [-1, 1]^D is of degree <= N in each variable, so it
// has tensor-product Bernstein coefficients b_J, J in {0..N}^D (the univariate conversion B of
// taylor_model.hxx along each axis in turn). The tensor basis is non-negative and sums to 1, so
// min_J b_J <= P(s) <= max_J b_J on the box; the corner coefficients are P's values at the
// corners. The conversion and the splits run in interval arithmetic (B's entries enclosed), so
// each b_J encloses its exact value. A piece is split (along its least-split axis) only while its
// coefficients reach beyond the corner values seen so far.
template <int N, int D>
struct BernsteinTensorN {
  static constexpr int kLine = N + 1;
  static constexpr long long sizeLL() {
    long long s = 1;
    for (int i = 0; i < D; ++i) s *= kLine;
    return s;
  }
  static constexpr int stride(int axis) {
    int s = 1;
    for (int i = 0; i < axis; ++i) s *= kLine;
    return s;
  }
  std::vector<Interval> b;
  std::array<int, D> splits{};

  void extremes(double* lo, double* hi) const {
    double l = b[0].lower(), h = b[0].upper();
    for (const Interval& v : b) {
      l = minOf(l, v.lower());
      h = maxOf(h, v.upper());
    }
    *lo = l;
    *hi = h;
  }
  // min over the corners of the upper ends (>= min P) and max of the lower ends (<= max P).
  void corners(double* lo_inner, double* hi_inner) const {
    double l = b[0].upper(), h = b[0].lower();
    for (int c = 0; c < (1 << D); ++c) {
      int idx = 0;
      for (int i = 0; i < D; ++i) idx += ((c >> i) & 1) * N * stride(i);
      l = minOf(l, b[static_cast<std::size_t>(idx)].upper());
      h = maxOf(h, b[static_cast<std::size_t>(idx)].lower());
    }
    *lo_inner = l;
    *hi_inner = h;
  }
  // B along `axis` on every line.
  void convert(int axis, const std::array<Interval, (N + 1) * (N + 1)>& m) {
    const int st = stride(axis), size = static_cast<int>(b.size());
    std::array<Interval, N + 1> line{};
    for (int base = 0; base < size; ++base) {
      if ((base / st) % (N + 1) != 0) continue;  // not the first element of a line
      for (int k = 0; k <= N; ++k) line[k] = b[static_cast<std::size_t>(base + k * st)];
      for (int j = 0; j <= N; ++j) {
        Interval acc(0.0);
        for (int k = 0; k <= N; ++k) acc += m[static_cast<std::size_t>(j * (N + 1) + k)] * line[k];
        b[static_cast<std::size_t>(base + j * st)] = acc;
      }
    }
  }
  // de Casteljau at the midpoint of `axis`: *this becomes the lower half, the result the upper.
  BernsteinTensorN split(int axis) {
    BernsteinTensorN upper = *this;
    const int st = stride(axis), size = static_cast<int>(b.size());
    std::array<Interval, N + 1> w{};
    const Interval half(0.5);
    for (int base = 0; base < size; ++base) {
      if ((base / st) % (N + 1) != 0) continue;
      for (int k = 0; k <= N; ++k) w[k] = b[static_cast<std::size_t>(base + k * st)];
      upper.b[static_cast<std::size_t>(base + N * st)] = w[N];
      for (int level = 1; level <= N; ++level) {
        for (int k = 0; k + level <= N; ++k) w[k] = (w[k] + w[k + 1]) * half;
        b[static_cast<std::size_t>(base + level * st)] = w[0];
        upper.b[static_cast<std::size_t>(base + (N - level) * st)] = w[N - level];
      }
    }
    ++splits[static_cast<std::size_t>(axis)];
    upper.splits = splits;
    return upper;
  }
};

// Tensor sizes above this keep the cheap bound (the conversion would cost more than it saves).
inline constexpr long long kMaxTensorCoefficients = 1 << 15;

// Rigorous range of the polynomial with coefficients c (graded lexicographic, exponents in
// `table`) over [-1, 1]^D: tensor Bernstein coefficients after at most `depth` splits per piece
// and `max_pieces` leaves; or the whole line when the tensor is too large or anything overflowed.
template <int N, int D, class Table, std::size_t K>
Interval tensorBernsteinRange(const std::array<double, K>& c, const Table& table, int depth,
                              int max_pieces) {
  using Tensor = BernsteinTensorN<N, D>;
  if constexpr (Tensor::sizeLL() > kMaxTensorCoefficients) {
    return Interval::whole();
  } else {
    Tensor t;
    t.b.assign(static_cast<std::size_t>(Tensor::sizeLL()), Interval(0.0));
    for (std::size_t k = 0; k < K; ++k) {
      int idx = 0;
      for (int i = 0; i < D; ++i)
        idx += table.exponents[k][static_cast<std::size_t>(i)] * Tensor::stride(i);
      t.b[static_cast<std::size_t>(idx)] = Interval(c[k]);
    }
    const auto& m = bernsteinTable<N>().enclosed;
    for (int axis = 0; axis < D; ++axis) t.convert(axis, m);
    double inner_lo = 0.0, inner_hi = 0.0;
    t.corners(&inner_lo, &inner_hi);
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    int leaves = 0, open = 1;
    std::vector<Tensor> stack;
    stack.push_back(std::move(t));
    while (!stack.empty()) {
      Tensor p = std::move(stack.back());
      stack.pop_back();
      --open;
      double plo = 0.0, phi = 0.0;
      p.extremes(&plo, &phi);
      int used = 0;
      for (int sp : p.splits) used += sp;
      if ((plo >= inner_lo && phi <= inner_hi) || used >= depth || leaves + open + 2 > max_pieces) {
        lo = minOf(lo, plo);
        hi = maxOf(hi, phi);
        ++leaves;
        continue;
      }
      int axis = 0;
      for (int i = 1; i < D; ++i)
        if (p.splits[static_cast<std::size_t>(i)] < p.splits[static_cast<std::size_t>(axis)])
          axis = i;
      Tensor q = p.split(axis);
      for (const Tensor* piece : {&p, &q}) {
        double cl = 0.0, ch = 0.0;
        piece->corners(&cl, &ch);
        inner_lo = minOf(inner_lo, cl);
        inner_hi = maxOf(inner_hi, ch);
      }
      stack.push_back(std::move(q));
      stack.push_back(std::move(p));
      open += 2;
    }
    if (!(lo <= hi)) return Interval::whole();
    return {lo, hi};
  }
}

template <int D>
[[noreturn]] void throwDifferentBoxes() {
  throwDomain("TaylorModelN: operands on different boxes");
}
}  // namespace taylor::detail

// ---- private helpers ----

template <int N, int D, RemainderMode M>
struct TaylorModelN<N, D, M>::Access {
  using TM = TaylorModelN<N, D, M>;
  using Table = taylor::detail::MonomialTable<N, D>;
  static constexpr bool kRem = M != RemainderMode::none;
  static constexpr bool kRound = M == RemainderMode::rigorous;
  static constexpr double kU = rounding::kUnitRoundoff;

  static const BoxDomain<D>& merge(const BoxDomain<D>& a, const BoxDomain<D>& b) {
    if (!a.isSet()) return b;
    if (!b.isSet() || a == b) return a;
    taylor::detail::throwDifferentBoxes<D>();
  }

  static double sumAbs(const Coefficients& c) {
    double s = 0.0;
    for (double v : c) s += std::fabs(v);
    return s;
  }

  // Rounding error of coefficients each computed with relative error <= f * u.
  static void addRounding(TM& r, double f) {
    if constexpr (kRound)
      r.rem_ += taylor::detail::symmetric(rounding::errorBound(f * kU * sumAbs(r.c_)));
  }

  // The extents of sum_{k >= 1} c_k s^alpha_k over the box: [-dn, up], float sums of
  // non-negative terms (errorBound of each bounds its exact sum).
  static void extents(const Coefficients& c, double* up, double* dn) {
    const Table& t = Table::get();
    double u = 0.0, d = 0.0;
    for (int k = 1; k < kSize; ++k) {
      const double v = c[static_cast<std::size_t>(k)];
      if (taylor::detail::allEven<D>(t.exponents[static_cast<std::size_t>(k)])) {
        u += rounding::maxOf(v, 0.0);
        d += rounding::maxOf(v, 0.0) - v;  // max(-v, 0), exactly
      } else {
        u += std::fabs(v);
        d += std::fabs(v);
      }
    }
    *up = u;
    *dn = d;
  }

  // y times a model without domain (a constant a + S).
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

  // (P1 + R1)(P2 + R2) = [P1 P2]_{<=N} + [P1 P2]_{>N} + (B1 + R1) R2 + B2 R1. The truncated
  // part is bounded by sum_{d + e > N} X_d Y_e with X_d = sum of |x_i| over the monomials of
  // degree d (|s^alpha| <= 1 on the box); each kept coefficient is a float sum of at most
  // max_terms products: its rounding is <= (max_terms + 1) u times the sum of their magnitudes,
  // and those sums over all coefficients are <= A_x A_y (A = sum of |coefficients|).
  static TM mul(const TM& x, const TM& y) {
    if (!x.dom_.isSet()) return mulConstant(y, x);
    if (!y.dom_.isSet()) return mulConstant(x, y);
    if (!(x.dom_ == y.dom_)) taylor::detail::throwDifferentBoxes<D>();
    const Table& t = Table::get();
    TM r;
    r.dom_ = x.dom_;
    const auto* pair = t.pairs.data();
    for (int k = 0; k < kSize; ++k) {
      double acc = 0.0;  // the products in increasing i, as the univariate convolution
      const auto* end = t.pairs.data() + t.first[static_cast<std::size_t>(k) + 1];
      for (; pair != end; ++pair) acc += x.c_[pair->i] * y.c_[pair->j];
      r.c_[static_cast<std::size_t>(k)] = acc;
    }
    if constexpr (kRem) {
      std::array<double, N + 1> xd{}, yd{};
      for (int k = 0; k < kSize; ++k) {
        xd[static_cast<std::size_t>(t.degree[static_cast<std::size_t>(k)])] +=
            std::fabs(x.c_[static_cast<std::size_t>(k)]);
        yd[static_cast<std::size_t>(t.degree[static_cast<std::size_t>(k)])] +=
            std::fabs(y.c_[static_cast<std::size_t>(k)]);
      }
      double e = 0.0;
      for (int d = 1; d <= N; ++d) {
        for (int g = N + 1 - d; g <= N; ++g)
          e += xd[static_cast<std::size_t>(d)] * yd[static_cast<std::size_t>(g)];
      }
      if constexpr (kRound) e += (t.max_terms + 1) * kU * sumAbs(x.c_) * sumAbs(y.c_);
      Interval rem = taylor::detail::symmetric(rounding::errorBound(e));
      rem += (x.polynomialBound() + x.rem_) * y.rem_;
      rem += y.polynomialBound() * x.rem_;
      r.rem_ = rem;
    }
    return r;
  }

  // sum_k F[k] p[k] (p[0] = 1): the series of an intrinsic, as the univariate combine().
  static TM combine(const std::array<TM, N + 1>& p, const std::array<Interval, N + 1>& f,
                    const BoxDomain<D>& dom) {
    TM r;
    r.dom_ = dom;
    double spread = 0.0, rounding = 0.0;
    for (int k = 0; k <= N; ++k) {
      const double m = f[static_cast<std::size_t>(k)].mid();
      const TM& pk = p[static_cast<std::size_t>(k)];
      for (int j = 0; j < kSize; ++j)
        r.c_[static_cast<std::size_t>(j)] += m * pk.c_[static_cast<std::size_t>(j)];
      if constexpr (kRem) {
        const double a = sumAbs(pk.c_);
        spread += f[static_cast<std::size_t>(k)].rad() * a +
                  mag(f[static_cast<std::size_t>(k)]) * mag(pk.rem_);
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

  // Powers h^0..h^N of h (h^0 = 1 on h's box).
  static std::array<TM, N + 1> powers(const TM& h) {
    std::array<TM, N + 1> p;
    p[0] = TM(1.0);
    p[0].dom_ = h.dom_;
    if constexpr (N >= 1) p[1] = h;
    for (int k = 2; k <= N; ++k) {
      p[static_cast<std::size_t>(k)] =
          (k % 2 == 0) ? mul(p[static_cast<std::size_t>(k / 2)], p[static_cast<std::size_t>(k / 2)])
                       : mul(p[static_cast<std::size_t>(k - 1)], h);
    }
    return p;
  }

  static constexpr const char* kName = "TaylorModelN";

  // Splits y into c0 + h; bh = B(h) + R, xi = c0 + bh. As the univariate center(): the cheap
  // polynomialBound() while it suffices, the tensor Bernstein range (tightPolynomialBound()) when
  // the cheap one fails ok(xi) or is more than kTightenRatio times wider than the hull of 0 and h
  // at the box's 2^D corners (a Walsh-Hadamard transform of the coefficients summed by parity:
  // kSize + D 2^D additions).
  template <class Ok>
  static TM center(const TM& y, Interval* bh, Interval* xi, Ok ok) {
    TM h = y;
    h.c_[0] = 0.0;
    Interval p = h.polynomialBound();
    *bh = p + h.rem_;
    *xi = Interval(y.c_[0]) + *bh;
    if constexpr (N >= 1) {
      const Table& t = Table::get();
      std::array<double, (1u << D)> v{};
      for (int k = 1; k < kSize; ++k)
        v[t.parity[static_cast<std::size_t>(k)]] += h.c_[static_cast<std::size_t>(k)];
      for (unsigned bit = 1; bit < (1u << D); bit <<= 1) {
        for (unsigned m = 0; m < (1u << D); ++m) {
          if ((m & bit) != 0) continue;
          const double a = v[m], b = v[m | bit];
          v[m] = a + b;
          v[m | bit] = a - b;
        }
      }
      double lo = 0.0, hi = 0.0;  // h at the corners (v[m]: the corner with s_i = -1 for m's bits)
      for (double c : v) {
        lo = rounding::minOf(lo, c);
        hi = rounding::maxOf(hi, c);
      }
      if (!ok(*xi) || taylor::detail::looseBound(p, lo, hi, y.c_[0])) {
        p = h.tightPolynomialBound();
        *bh = p + h.rem_;
        *xi = Interval(y.c_[0]) + *bh;
      }
    }
    return h;
  }

  static TM series(const TM& y, const TM& h, const std::array<Interval, N + 1>& f,
                   const Interval& remainder) {
    TM r = combine(powers(h), f, y.dom_);
    if constexpr (kRem) r.rem_ += remainder;
    return r;
  }

  static void addToRemainder(TM& r, const Interval& term) { r.rem_ += term; }

  // Enclosures of s_i^e, e = 0..N, for s_i in the normalised range of x_i.
  static std::array<std::array<Interval, N + 1>, D> powerTable(const BoxDomain<D>& dom,
                                                               const Box& x) {
    std::array<std::array<Interval, N + 1>, D> pw{};
    for (int i = 0; i < D; ++i) {
      const Interval s =
          intersect(dom.axis(i).normalize(x[static_cast<std::size_t>(i)]), Interval(-1.0, 1.0));
      pw[static_cast<std::size_t>(i)][0] = Interval(1.0);
      for (int e = 1; e <= N; ++e)
        pw[static_cast<std::size_t>(i)][static_cast<std::size_t>(e)] = pow(s, e);
    }
    return pw;
  }

  static Interval evaluate(const TM& m, const Box& x) {
    if (!m.dom_.isSet()) return Interval(m.c_[0]) + m.rem_;
    if (!m.dom_.contains(x)) taylor::detail::throwDomain("TaylorModelN::evaluate: outside the box");
    const Table& t = Table::get();
    const auto pw = powerTable(m.dom_, x);
    Interval v(0.0);
    for (int k = 0; k < kSize; ++k) {
      Interval term(m.c_[static_cast<std::size_t>(k)]);
      for (int i = 0; i < D; ++i) {
        const int e = t.exponents[static_cast<std::size_t>(k)][static_cast<std::size_t>(i)];
        if (e > 0) term *= pw[static_cast<std::size_t>(i)][static_cast<std::size_t>(e)];
      }
      v += term;
    }
    return v + m.rem_;
  }
};

// ---- construction ----

template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M>::TaylorModelN(double c) : c_{}, rem_(0.0) {
  taylor::detail::checkFinite(c, "construction", "TaylorModelN");
  c_[0] = c;
}

template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M>::TaylorModelN(const Interval& c) : c_{}, rem_(0.0) {
  c_[0] = c.mid();
  if constexpr (M != RemainderMode::none) rem_ = c - Interval(c_[0]);
}

template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M>::TaylorModelN(const Coefficients& c, const Interval& remainder,
                                    const BoxDomain<D>& domain)
    : c_(c), rem_(M == RemainderMode::none ? Interval(0.0) : remainder), dom_(domain) {
  for (double v : c_)
    taylor::detail::checkFinite(v, "construction from coefficients", "TaylorModelN");
}

template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M> TaylorModelN<N, D, M>::variable(int i, const BoxDomain<D>& domain) {
  static_assert(N >= 1, "variable needs order >= 1");
  if (i < 0 || i >= D) throw std::out_of_range("TaylorModelN::variable: no such variable");
  if (!domain.isSet()) taylor::detail::throwDomain("TaylorModelN::variable: no box");
  TaylorModelN r;
  r.dom_ = domain;
  r.c_[0] = domain.axis(i).center();
  r.c_[static_cast<std::size_t>(1 + i)] = domain.axis(i).halfWidth();  // degree 1: x_1 .. x_D
  return r;
}

template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M> TaylorModelN<N, D, M>::constant(double c, const BoxDomain<D>& domain) {
  TaylorModelN r(c);
  r.dom_ = domain;
  return r;
}

template <int N, int D, RemainderMode M>
const typename TaylorModelN<N, D, M>::Exponents& TaylorModelN<N, D, M>::exponents(int k) {
  return Access::Table::get().exponents.at(static_cast<std::size_t>(k));
}

template <int N, int D, RemainderMode M>
int TaylorModelN<N, D, M>::indexOf(const Exponents& alpha) {
  return Access::Table::get().indexOf(alpha);
}

// ---- range, evaluation, calculus ----

template <int N, int D, RemainderMode M>
Interval TaylorModelN<N, D, M>::polynomialBound() const {
  double up = 0.0, dn = 0.0;
  Access::extents(c_, &up, &dn);
  return Interval::outward(c_[0] - rounding::errorBound(dn), c_[0] + rounding::errorBound(up));
}

template <int N, int D, RemainderMode M>
Interval TaylorModelN<N, D, M>::tightPolynomialBound() const {
  return intersect(polynomialBound(),
                   taylor::detail::tensorBernsteinRange<N, D>(c_, Access::Table::get(), 2 * D, 16));
}

template <int N, int D, RemainderMode M>
Interval TaylorModelN<N, D, M>::evaluate(const Point& x) const {
  Box b{};
  for (int i = 0; i < D; ++i) {
    taylor::detail::checkFinite(x[static_cast<std::size_t>(i)], "evaluate", "TaylorModelN");
    b[static_cast<std::size_t>(i)] = Interval(x[static_cast<std::size_t>(i)]);
  }
  return Access::evaluate(*this, b);
}

template <int N, int D, RemainderMode M>
Interval TaylorModelN<N, D, M>::evaluate(const Box& x) const {
  return Access::evaluate(*this, x);
}

template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M> TaylorModelN<N, D, M>::derivative(int i) const {
  if (i < 0 || i >= D) throw std::out_of_range("TaylorModelN::derivative: no such variable");
  TaylorModelN r;
  if (!dom_.isSet()) return r;
  r.dom_ = dom_;
  const auto& t = Access::Table::get();
  const double h = dom_.axis(i).halfWidth();
  for (int k = 0; k < kSize; ++k) {
    Exponents a = t.exponents[static_cast<std::size_t>(k)];
    const int e = a[static_cast<std::size_t>(i)];
    if (e == 0) continue;
    --a[static_cast<std::size_t>(i)];
    r.c_[static_cast<std::size_t>(t.indexOf(a))] = (e * c_[static_cast<std::size_t>(k)]) / h;
  }
  Access::addRounding(r, 3.0);
  return r;
}

template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M> TaylorModelN<N, D, M>::integral(int i) const {
  if (i < 0 || i >= D) throw std::out_of_range("TaylorModelN::integral: no such variable");
  if (!dom_.isSet()) taylor::detail::throwDomain("TaylorModelN::integral: constant without a box");
  const auto& t = Access::Table::get();
  const TimeDomain& ax = dom_.axis(i);
  const Interval s0 = ax.normalize(Interval(ax.lower())), s1 = ax.normalize(Interval(ax.upper()));
  // int_{x_i} s_i^e dx_i = r_i (s1^(e+1) - s0^(e+1)) / (e + 1), enclosed.
  std::array<Interval, N + 1> w{};
  Interval p0 = s0, p1 = s1;
  for (int e = 0; e <= N; ++e) {
    w[static_cast<std::size_t>(e)] =
        Interval(ax.halfWidth()) * (p1 - p0) / Interval(static_cast<double>(e + 1));
    p0 *= s0;
    p1 *= s1;
  }
  std::array<Interval, kSize> sums{};
  for (auto& v : sums) v = Interval(0.0);
  for (int k = 0; k < kSize; ++k) {
    Exponents a = t.exponents[static_cast<std::size_t>(k)];
    const int e = a[static_cast<std::size_t>(i)];
    a[static_cast<std::size_t>(i)] = 0;
    sums[static_cast<std::size_t>(t.indexOf(a))] +=
        Interval(c_[static_cast<std::size_t>(k)]) * w[static_cast<std::size_t>(e)];
  }
  TaylorModelN r;
  r.dom_ = dom_;
  // Each coefficient is the midpoint of its enclosure; the rest multiplies a monomial bounded by
  // 1 on the box and goes to the remainder, with the remainder integrated over x_i's length.
  double spread = 0.0;
  for (int k = 0; k < kSize; ++k) {
    const Interval& s = sums[static_cast<std::size_t>(k)];
    r.c_[static_cast<std::size_t>(k)] = s.mid();
    spread += mag(s - Interval(s.mid()));
  }
  const Interval length = Interval(ax.upper()) - Interval(ax.lower());
  if constexpr (Access::kRem) {
    r.rem_ = rem_ * length;
    if constexpr (Access::kRound) r.rem_ += taylor::detail::symmetric(rounding::errorBound(spread));
  }
  return r;
}

template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M> TaylorModelN<N, D, M>::substitute(int i, const TaylorModelN& g) const {
  if (i < 0 || i >= D) throw std::out_of_range("TaylorModelN::substitute: no such variable");
  if (!dom_.isSet()) return *this;
  const BoxDomain<D>& box = Access::merge(dom_, g.dom_);
  const TimeDomain& ax = box.axis(i);
  const Interval range = g.bound();
  if (!(range.lower() >= ax.lower() && range.upper() <= ax.upper())) {
    taylor::detail::throwDomain("TaylorModelN::substitute: the model's range " + toString(range) +
                                " leaves the variable's interval " + toString(ax.interval()));
  }
  // s_i = (g - c_i) / r_i, then Horner in s_i over the parts Q_e of P of degree e in s_i.
  TaylorModelN s = g;
  s.dom_ = box;
  s -= ax.center();
  s *= inv(Interval(ax.halfWidth()));
  const auto& t = Access::Table::get();
  std::array<TaylorModelN, N + 1> q;
  for (auto& m : q) m = TaylorModelN::constant(0.0, box);
  for (int k = 0; k < kSize; ++k) {
    Exponents a = t.exponents[static_cast<std::size_t>(k)];
    const int e = a[static_cast<std::size_t>(i)];
    a[static_cast<std::size_t>(i)] = 0;
    q[static_cast<std::size_t>(e)].c_[static_cast<std::size_t>(t.indexOf(a))] =
        c_[static_cast<std::size_t>(k)];  // exact: a copy
  }
  TaylorModelN r = q[N];
  for (int e = N - 1; e >= 0; --e) r = Access::mul(r, s) + q[static_cast<std::size_t>(e)];
  if constexpr (Access::kRem) r.rem_ += rem_;
  return r;
}

// ---- arithmetic ----

template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M> TaylorModelN<N, D, M>::operator-() const {
  TaylorModelN r = *this;
  for (auto& v : r.c_) v = -v;
  r.rem_ = -rem_;
  return r;
}

template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M>& TaylorModelN<N, D, M>::operator+=(const TaylorModelN& y) {
  const bool constant = !y.dom_.isSet();
  dom_ = Access::merge(dom_, y.dom_);
  if (constant) {
    c_[0] += y.c_[0];
    if constexpr (Access::kRem) rem_ += y.rem_;
    if constexpr (Access::kRound)
      rem_ += taylor::detail::symmetric(
          rounding::errorBound(rounding::kUnitRoundoff * std::fabs(c_[0])));
    return *this;
  }
  for (int k = 0; k < kSize; ++k)
    c_[static_cast<std::size_t>(k)] += y.c_[static_cast<std::size_t>(k)];
  if constexpr (Access::kRem) rem_ += y.rem_;
  Access::addRounding(*this, 1.0);
  return *this;
}

template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M>& TaylorModelN<N, D, M>::operator-=(const TaylorModelN& y) {
  return *this += -y;
}

template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M>& TaylorModelN<N, D, M>::operator*=(const TaylorModelN& y) {
  return *this = Access::mul(*this, y);
}

template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M>& TaylorModelN<N, D, M>::operator/=(const TaylorModelN& y) {
  return *this = Access::mul(*this, inv(y));
}

template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M>& TaylorModelN<N, D, M>::operator+=(double y) {
  taylor::detail::checkFinite(y, "addition", "TaylorModelN");
  c_[0] += y;
  if constexpr (Access::kRound)
    rem_ +=
        taylor::detail::symmetric(rounding::errorBound(rounding::kUnitRoundoff * std::fabs(c_[0])));
  return *this;
}

template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M>& TaylorModelN<N, D, M>::operator-=(double y) {
  return *this += -y;
}

template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M>& TaylorModelN<N, D, M>::operator*=(double y) {
  taylor::detail::checkFinite(y, "multiplication", "TaylorModelN");
  for (auto& v : c_) v *= y;
  if constexpr (Access::kRem) rem_ *= Interval(y);
  Access::addRounding(*this, 1.0);
  return *this;
}

template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M>& TaylorModelN<N, D, M>::operator/=(double y) {
  taylor::detail::checkFinite(y, "division", "TaylorModelN");
  if (y == 0.0) taylor::detail::throwDomain("TaylorModelN: division by the double 0");
  for (auto& v : c_) v /= y;
  if constexpr (Access::kRem) rem_ /= Interval(y);
  Access::addRounding(*this, 1.0);
  return *this;
}

template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M>& TaylorModelN<N, D, M>::operator+=(const Interval& y) {
  const double m = y.mid();
  c_[0] += m;
  if constexpr (Access::kRem) rem_ += y - Interval(m);
  if constexpr (Access::kRound)
    rem_ +=
        taylor::detail::symmetric(rounding::errorBound(rounding::kUnitRoundoff * std::fabs(c_[0])));
  return *this;
}

template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M>& TaylorModelN<N, D, M>::operator-=(const Interval& y) {
  return *this += -y;
}

template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M>& TaylorModelN<N, D, M>::operator*=(const Interval& y) {
  const double m = y.mid();
  Interval spread(0.0);
  if constexpr (Access::kRem) spread = polynomialBound() * (y - Interval(m));
  for (auto& v : c_) v *= m;
  if constexpr (Access::kRem) rem_ = rem_ * y + spread;
  Access::addRounding(*this, 1.0);
  return *this;
}

template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M> operator*(const TaylorModelN<N, D, M>& x, const TaylorModelN<N, D, M>& y) {
  return TaylorModelN<N, D, M>::Access::mul(x, y);
}

template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M> operator/(const TaylorModelN<N, D, M>& x, const TaylorModelN<N, D, M>& y) {
  return TaylorModelN<N, D, M>::Access::mul(x, inv(y));
}

template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M> operator/(double x, const TaylorModelN<N, D, M>& y) {
  return inv(y) * x;
}

// ---- intrinsics (the univariate series and remainders, taylor_model.hxx) ----

template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M> square(const TaylorModelN<N, D, M>& x) {
  return x * x;
}

template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M> pow(const TaylorModelN<N, D, M>& x, int n) {
  const auto power = [](const TaylorModelN<N, D, M>& y, unsigned m) {
    TaylorModelN<N, D, M> result(1.0), base = y;
    result += 0.0 * y;  // takes y's box
    while (m > 0) {
      if (m & 1u) result *= base;
      m >>= 1;
      if (m > 0) base *= base;
    }
    return result;
  };
  if (n < 0) return power(inv(x), 0u - static_cast<unsigned>(n));
  return power(x, static_cast<unsigned>(n));
}

template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M> inv(const TaylorModelN<N, D, M>& x) {
  return taylor::detail::seriesInv(x);
}

template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M> sqrt(const TaylorModelN<N, D, M>& x) {
  return taylor::detail::seriesSqrt(x);
}

template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M> exp(const TaylorModelN<N, D, M>& x) {
  return taylor::detail::seriesExp(x);
}

template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M> log(const TaylorModelN<N, D, M>& x) {
  return taylor::detail::seriesLog(x);
}

template <int N, int D, RemainderMode M>
void sincos(const TaylorModelN<N, D, M>& x, TaylorModelN<N, D, M>* s, TaylorModelN<N, D, M>* c) {
  taylor::detail::seriesSinCos(x, s, c);
}

template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M> sin(const TaylorModelN<N, D, M>& x) {
  TaylorModelN<N, D, M> s;
  sincos(x, &s, static_cast<TaylorModelN<N, D, M>*>(nullptr));
  return s;
}

template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M> cos(const TaylorModelN<N, D, M>& x) {
  TaylorModelN<N, D, M> c;
  sincos(x, static_cast<TaylorModelN<N, D, M>*>(nullptr), &c);
  return c;
}

template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M> tan(const TaylorModelN<N, D, M>& x) {
  return taylor::detail::seriesTan(x);
}

template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M> atan(const TaylorModelN<N, D, M>& x) {
  return taylor::detail::seriesAtan(x);
}

template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M> asin(const TaylorModelN<N, D, M>& x) {
  return taylor::detail::seriesArcsin(x, 1);
}

template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M> acos(const TaylorModelN<N, D, M>& x) {
  return taylor::detail::seriesArcsin(x, -1);
}

template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M> sinh(const TaylorModelN<N, D, M>& x) {
  return taylor::detail::seriesHyperbolic(x, 0);
}

template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M> cosh(const TaylorModelN<N, D, M>& x) {
  return taylor::detail::seriesHyperbolic(x, 1);
}

template <int N, int D, RemainderMode M>
TaylorModelN<N, D, M> atan2(const TaylorModelN<N, D, M>& y, const TaylorModelN<N, D, M>& x) {
  return taylor::detail::seriesAtan2(y, x);
}

template <int N, int D, RemainderMode M>
std::ostream& operator<<(std::ostream& os, const TaylorModelN<N, D, M>& x) {
  os << "TaylorModelN<" << N << ", " << D << ">{";
  for (int k = 0; k < TaylorModelN<N, D, M>::kSize; ++k)
    os << (k ? ", " : "") << x.coefficients()[k];
  return os << " | R = " << x.remainder() << '}';
}

}  // namespace sipline
