// The rows that depend on the parameters certified over a payload's offset box (private to sip;
// docs/method.md, section 9): for every t of each interval and every offset c in the box, with
// the other parameters (masses, scales) at given values. The rows are quadratic in c, so each is
// interpolated exactly from its Taylor models in t at ten offsets and lifted into a
// TaylorModelN<N, 4> in (t, s), s the offset normalised to [-1, 1]^3, which is bounded by the
// tensor Bernstein bound; the friction cone, quadratic in a wrench affine in c, at the box's eight
// corners (it is convex in c where Fz >= 0).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "certify/certify_interval.hpp"
#include "sipline/bspline/bernstein_n.hpp"
#include "sipline/sip/certify.hpp"
#include "sipline/sip/problem.hpp"
#include "sipline/taylor.hpp"

namespace sipline::sip::detail {

// Whether the problem has a payload with an offset box (its axes among uncertainParameters()).
bool hasOffsetBox(const Problem& p);

// The ten interpolation offsets in normalised coordinates s in {-1, 0, 1}^3: the centre, the
// ends of each axis, and the three faces' corners s_i = s_j = 1. A quadratic
//   G(s) = g0 + sum_i g_i s_i + sum_i g_ii s_i^2 + sum_{i<j} g_ij s_i s_j
// is determined by its values there (Q = G at the node):
//   g0 = Q0, g_i = (Q(+e_i) - Q(-e_i)) / 2, g_ii = (Q(+e_i) + Q(-e_i)) / 2 - Q0,
//   g_ij = Q(e_i + e_j) - Q(e_i) - Q(e_j) + Q0.
constexpr std::array<std::array<int, 3>, 10> kNodes = {{{0, 0, 0},
                                                        {1, 0, 0},
                                                        {-1, 0, 0},
                                                        {0, 1, 0},
                                                        {0, -1, 0},
                                                        {0, 0, 1},
                                                        {0, 0, -1},
                                                        {1, 1, 0},
                                                        {1, 0, 1},
                                                        {0, 1, 1}}};
inline int nodePlus(int i) { return 1 + 2 * i; }
inline int nodeMinus(int i) { return 2 + 2 * i; }
inline int nodePair(int i, int j) { return i == 0 ? 6 + j : 9; }  // (0,1) 7, (0,2) 8, (1,2) 9

// The quadratic's coefficient functions g_alpha(t) from the rows' models at the nodes, lifted
// into a model in (t, s): the coefficient of t^k s^alpha is g_alpha's k-th (the same normalised
// time), the terms of total degree above N go to the remainder (|t^k s^alpha| <= 1 on the box),
// and each g_alpha's remainder enters times the range of s^alpha. The TaylorModel arithmetic
// that forms g_alpha encloses the exact combinations (halving is exact, sums rounded into the
// remainder), so the lifted model encloses the row for every t in the box and every s in
// [-1, 1]^3.
template <int N>
TaylorModelN<N, 4> liftQuadratic(
    const std::array<const TaylorModel<N, RemainderMode::rigorous>*, 10>& q,
    const BoxDomain<4>& box) {
  using TM = TaylorModel<N, RemainderMode::rigorous>;
  using TMN = TaylorModelN<N, 4>;
  struct Term {
    TM g;
    std::array<int, 3> alpha;
  };
  std::vector<Term> terms;
  terms.push_back({*q[0], {0, 0, 0}});
  for (int i = 0; i < 3; ++i) {
    std::array<int, 3> a{0, 0, 0};
    a[static_cast<std::size_t>(i)] = 1;
    const TM& p = *q[static_cast<std::size_t>(nodePlus(i))];
    const TM& m = *q[static_cast<std::size_t>(nodeMinus(i))];
    terms.push_back({(p - m) * 0.5, a});
    a[static_cast<std::size_t>(i)] = 2;
    terms.push_back({(p + m) * 0.5 - *q[0], a});
  }
  for (int i = 0; i < 3; ++i) {
    for (int j = i + 1; j < 3; ++j) {
      std::array<int, 3> a{0, 0, 0};
      a[static_cast<std::size_t>(i)] = a[static_cast<std::size_t>(j)] = 1;
      terms.push_back({*q[static_cast<std::size_t>(nodePair(i, j))] -
                           *q[static_cast<std::size_t>(nodePlus(i))] -
                           *q[static_cast<std::size_t>(nodePlus(j))] + *q[0],
                       a});
    }
  }
  typename TMN::Coefficients c{};
  Interval rem(0.0);
  double truncated = 0.0;
  for (const Term& t : terms) {
    // The same normalised time, or the coefficients would be of another variable.
    if (t.g.domain().isSet() && !(t.g.domain() == box.axis(0)))
      throw std::logic_error("liftQuadratic: a row's model is not on the box's time axis");
    const int d = t.alpha[0] + t.alpha[1] + t.alpha[2];
    for (int k = 0; k <= N; ++k) {
      const double v = t.g.coefficients()[static_cast<std::size_t>(k)];
      if (k + d <= N) {
        c[static_cast<std::size_t>(TMN::indexOf({k, t.alpha[0], t.alpha[1], t.alpha[2]}))] = v;
      } else {
        truncated += std::fabs(v);
      }
    }
    Interval range(1.0);  // of s^alpha on [-1, 1]^3
    for (int a : t.alpha) {
      if (a == 1) range *= Interval(-1.0, 1.0);
      if (a == 2) range *= Interval(0.0, 1.0);
    }
    rem += t.g.remainder() * range;
  }
  const double e = rounding::errorBound(truncated);
  rem += Interval(-e, e);
  return TMN(c, rem, box);
}

// The dependent rows (Problem::dependsOnParameters) at parameter values `values` (one per
// uncertainParameters(); those of the offset's axes are ignored: the whole box is taken).
// results[i][r] for each dependent row r active on interval i (the others keep depth -1);
// witness_at[i][r]: for a violated row, the offset of its witness ("payload[F].offset.x=..., ...").
void certifyOnOffsetBox(const Problem& p, const Eigen::VectorXd& x, const CertifyOptions& options,
                        const std::vector<double>& values,
                        std::vector<std::vector<BoxResult>>* results,
                        std::vector<std::vector<std::string>>* witness_at);

// The tensor layout of degrees (N, 2, 2, 2): coefficient (j0, j1, j2, j3) at j0 + (N + 1) j1 +
// 3 (N + 1) j2 + 9 (N + 1) j3.
template <int N>
struct QuadraticLayout {
  static constexpr int kL = N + 1;
  static constexpr int kSize = kL * 27;
  static constexpr std::array<int, 4> kDegree = {N, 2, 2, 2};
  static constexpr std::array<int, 4> kStride = {1, kL, 3 * kL, 9 * kL};
};

// The lifted model's monomial coefficients in the (N, 2, 2, 2) layout, as intervals
// (std::logic_error for a degree above 2 in an offset variable).
template <int N>
std::vector<Interval> quadraticMonomials(const TaylorModelN<N, 4>& m) {
  using TMN = TaylorModelN<N, 4>;
  using L = QuadraticLayout<N>;
  std::vector<Interval> b(static_cast<std::size_t>(L::kSize), Interval(0.0));
  for (int k = 0; k < TMN::kSize; ++k) {
    const double c = m.coefficients()[static_cast<std::size_t>(k)];
    if (c == 0.0) continue;
    const auto& e = TMN::exponents(k);
    if (e[1] > 2 || e[2] > 2 || e[3] > 2)
      throw std::logic_error("quadraticBernsteinBound: degree above 2 in the offset");
    b[static_cast<std::size_t>(e[0] + L::kStride[1] * e[1] + L::kStride[2] * e[2] +
                               L::kStride[3] * e[3])] = Interval(c);
  }
  return b;
}

// Converts every line of `t` along `axis` with the (d + 1) x (d + 1) matrix `matrix`, d the
// axis' degree (monomial to Bernstein coefficients, in interval arithmetic).
template <int N>
void convertQuadraticAxis(std::vector<Interval>& t, int axis, const Interval* matrix) {
  using L = QuadraticLayout<N>;
  const int d = L::kDegree[static_cast<std::size_t>(axis)],
            st = L::kStride[static_cast<std::size_t>(axis)];
  std::array<Interval, N + 1> line{};
  for (int base = 0; base < L::kSize; ++base) {
    if ((base / st) % (d + 1) != 0) continue;  // not the first element of a line
    for (int k = 0; k <= d; ++k)
      line[static_cast<std::size_t>(k)] = t[static_cast<std::size_t>(base + k * st)];
    for (int j = 0; j <= d; ++j) {
      Interval sum(0.0);
      for (int k = 0; k <= d; ++k)
        sum += matrix[j * (d + 1) + k] * line[static_cast<std::size_t>(k)];
      t[static_cast<std::size_t>(base + j * st)] = sum;
    }
  }
}

// Halves the Bernstein coefficients `lower` along `axis` (de Casteljau at the midpoint, interval
// averages): `lower` becomes the lower half, the result is the upper one.
template <int N>
std::vector<Interval> halveQuadraticAxis(std::vector<Interval>& lower, int axis) {
  using L = QuadraticLayout<N>;
  std::vector<Interval> upper = lower;
  const int d = L::kDegree[static_cast<std::size_t>(axis)],
            st = L::kStride[static_cast<std::size_t>(axis)];
  const Interval half(0.5);
  std::array<Interval, N + 1> w{};
  for (int base = 0; base < L::kSize; ++base) {
    if ((base / st) % (d + 1) != 0) continue;
    for (int k = 0; k <= d; ++k)
      w[static_cast<std::size_t>(k)] = lower[static_cast<std::size_t>(base + k * st)];
    upper[static_cast<std::size_t>(base + d * st)] = w[static_cast<std::size_t>(d)];
    for (int level = 1; level <= d; ++level) {
      for (int k = 0; k + level <= d; ++k)
        w[static_cast<std::size_t>(k)] =
            (w[static_cast<std::size_t>(k)] + w[static_cast<std::size_t>(k + 1)]) * half;
      lower[static_cast<std::size_t>(base + level * st)] = w[0];
      upper[static_cast<std::size_t>(base + (d - level) * st)] =
          w[static_cast<std::size_t>(d - level)];
    }
  }
  return upper;
}

// Rigorous range of a lifted model over its box, from its tensor Bernstein coefficients of
// degrees (N, 2, 2, 2): the lifted model has degree <= 2 in each s_i (std::logic_error
// otherwise), so 27 (N + 1) coefficients suffice where bernsteinRange takes (N + 1)^4. The
// conversions are bernstein_n's enclosed exact matrices (orders N and 2) in interval arithmetic;
// then each axis is halved once (de Casteljau at the midpoint, interval averages): 16 pieces,
// whose coefficients' hull, plus the remainder, is the bound.
template <int N>
Interval quadraticBernsteinBound(const TaylorModelN<N, 4>& m) {
  std::vector<Interval> b = quadraticMonomials(m);
  convertQuadraticAxis<N>(b, 0, bspline::detail::bernsteinMatrixEnclosed<N>().data());
  for (int a = 1; a < 4; ++a)
    convertQuadraticAxis<N>(b, a, bspline::detail::bernsteinMatrixEnclosed<2>().data());
  std::vector<std::vector<Interval>> pieces{std::move(b)};
  for (int a = 0; a < 4; ++a) {
    const std::size_t count = pieces.size();
    for (std::size_t p = 0; p < count; ++p) pieces.push_back(halveQuadraticAxis<N>(pieces[p], a));
  }
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& p : pieces) {
    for (const Interval& v : p) {
      lo = std::min(lo, v.lower());
      hi = std::max(hi, v.upper());
    }
  }
  return Interval(lo, hi) + m.remainder();
}

}  // namespace sipline::sip::detail
