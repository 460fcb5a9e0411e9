// Direct tests of the Taylor models' building blocks (TaylorModel<N, M>::Access, taylor_model.hxx):
// the product of two models and its symmetric-remainder form used for powers, and the series
// combination of the intrinsics. Through the public API their rounding terms are masked by the
// interval width of the series coefficients; here each block's own contract is checked on inputs
// where floating-point rounding is the only error (exact operands, no truncation), against
// 200-bit MPFR evaluation:
//   mulSymmetric(x, y), mul(x, y)  enclose (P_x + R_x)(P_y + R_y) for every s in [-1, 1]
//   combine(p, F)                  encloses sum_k F_k (P_k + R_k) for point and interval F_k
//   polynomialBound()              encloses P(s) for every s in [-1, 1], also where the float
//                                  sums of the coefficients' magnitudes round down
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "mpfr_reference.hpp"

namespace sipline::test {
namespace {

template <int N>
using TM = TaylorModel<N, RemainderMode::rigorous>;
template <int N>
using Access = typename TM<N>::Access;

// P(s) exactly (200 bits) for the double s.
template <int N>
Mp poly(const TM<N>& m, double s) {
  Mp v(0.0);
  for (int k = N; k >= 0; --k) v = v * Mp(s) + Mp(m.coefficients()[static_cast<std::size_t>(k)]);
  return v;
}

// A model of degree <= deg with full-mantissa random coefficients of mixed signs and magnitudes
// (so that the products of coefficients round), remainder [-r, r].
template <int N>
TM<N> randomModel(Rng& rng, int deg, double r, const TimeDomain& dom) {
  typename TM<N>::Coefficients c{};
  for (int k = 0; k <= deg && k <= N; ++k) {
    c[static_cast<std::size_t>(k)] =
        randomSign(rng) * logUniform(rng, 1e-3, 10.0) * (1.0 + 0x1p-30);
  }
  return TM<N>(c, Interval(-r, r), dom);
}

// Checks that for s in the samples and every corner (r_x, r_y) of the remainders, the exact
// (P_x(s) + r_x)(P_y(s) + r_y) - P(s) lies in the product's remainder. The product is bilinear in
// (r_x, r_y), so the corners bound the set of values at each s.
template <int N, class Mul>
void checkProduct(const char* name, Mul mul, int deg_x, int deg_y, double rem) {
  Rng rng(N * 1000 + deg_x * 10 + deg_y);
  const TimeDomain dom(Interval(0.25, 0.75));
  Containment check(std::string("building blocks ") + name);
  for (int trial = 0; trial < 200; ++trial) {
    const TM<N> x = randomModel<N>(rng, deg_x, rem, dom), y = randomModel<N>(rng, deg_y, rem, dom);
    const TM<N> r = mul(x, y);
    for (const double s : samplePoints(rng, -1.0, 1.0, 12)) {
      const Mp px = poly<N>(x, s), py = poly<N>(y, s), pr = poly<N>(r, s);
      for (const double rx : {x.remainder().lower(), x.remainder().upper()}) {
        for (const double ry : {y.remainder().lower(), y.remainder().upper()}) {
          const Mp residual = (px + Mp(rx)) * (py + Mp(ry)) - pr;
          check.check(r.remainder(), residual, [&] {
            return std::string(name) + " N=" + std::to_string(N) + " at s = " + describe(s) +
                   " remainder " + toString(r.remainder());
          });
        }
      }
    }
  }
  EXPECT_EQ(check.misses(), 0) << name << " N=" << N;
  EXPECT_GT(check.checked(), 0);
}

template <int N>
void checkProducts() {
  const auto sym = [](const TM<N>& a, const TM<N>& b) { return Access<N>::mulSymmetric(a, b); };
  const auto full = [](const TM<N>& a, const TM<N>& b) { return Access<N>::mul(a, b); };
  // Degrees whose product fits in N: no truncation, exact operands — the rounding alone.
  checkProduct<N>("mulSymmetric", sym, N / 2, N - N / 2, 0.0);
  checkProduct<N>("mul", full, N / 2, N - N / 2, 0.0);
  // With truncation and remainders too.
  checkProduct<N>("mulSymmetric", sym, N, N, 1e-12);
  checkProduct<N>("mul", full, N, N, 1e-12);
}

TEST(BuildingBlocks, ProductsEncloseTheExactProduct) {
  checkProducts<2>();
  checkProducts<5>();
  checkProducts<10>();
}

// combine(p, F) against sum_k F_k (P_k(s) + R_k) in MPFR. With point F_k (rad 0) and exact p_k
// (remainder 0) the float sums' rounding is the only error.
template <int N>
void checkCombine(bool point_coefficients, double rem) {
  Rng rng(N * 7 + (point_coefficients ? 1 : 0));
  const TimeDomain dom(Interval(-2.0, -1.0));
  Containment check("building blocks combine");
  for (int trial = 0; trial < 200; ++trial) {
    std::array<TM<N>, N + 1> p;
    std::array<Interval, N + 1> f;
    for (int k = 0; k <= N; ++k) {
      p[static_cast<std::size_t>(k)] = randomModel<N>(rng, N, k == 0 ? 0.0 : rem, dom);
      const double m = randomSign(rng) * logUniform(rng, 1e-4, 3.0) * (1.0 + 0x1p-29);
      f[static_cast<std::size_t>(k)] =
          point_coefficients ? Interval(m) : Interval(m, rounding::stepUp(m, 1 + trial % 5));
    }
    const TM<N> r = Access<N>::combine(p, f, dom);
    for (const double s : samplePoints(rng, -1.0, 1.0, 10)) {
      // The exact sum at this s for each extreme choice of F_k and of R_k: sum_k F_k (P_k + R_k)
      // is affine in each, so its extremes over the box are reached at the per-term extremes.
      Mp lo(0.0), hi(0.0);
      for (int k = 0; k <= N; ++k) {
        const auto ks = static_cast<std::size_t>(k);
        const Mp pk = poly<N>(p[ks], s);
        Mp tmin(0.0), tmax(0.0);
        bool first = true;
        for (const double fv : {f[ks].lower(), f[ks].upper()}) {
          for (const double rv : {p[ks].remainder().lower(), p[ks].remainder().upper()}) {
            const Mp t = Mp(fv) * (pk + Mp(rv));
            tmin = first ? t : mpMin(tmin, t);
            tmax = first ? t : mpMax(tmax, t);
            first = false;
          }
        }
        lo += tmin;
        hi += tmax;
      }
      const Mp pr = poly<N>(r, s);
      for (const Mp& v : {lo, hi}) {
        check.check(r.remainder(), v - pr, [&] {
          return "combine N=" + std::to_string(N) + " at s = " + describe(s) + " remainder " +
                 toString(r.remainder());
        });
      }
    }
  }
  EXPECT_EQ(check.misses(), 0) << "combine N=" << N;
}

TEST(BuildingBlocks, CombineEnclosesTheSeries) {
  checkCombine<3>(true, 0.0);
  checkCombine<8>(true, 0.0);
  checkCombine<12>(true, 0.0);
  checkCombine<8>(false, 1e-13);
}

// Checks P(s) in m.polynomialBound() at s = -1, 0, 1 and random s, P evaluated in MPFR.
template <int N>
void checkPolynomialBound(Containment& check, Rng& rng, const TM<N>& m) {
  const Interval b = m.polynomialBound();
  std::vector<double> points = samplePoints(rng, -1.0, 1.0, 16);
  points.insert(points.end(), {-1.0, 0.0, 1.0});
  for (const double s : points) {
    check.check(b, poly<N>(m, s), [&] {
      return "polynomialBound N=" + std::to_string(N) + " at s = " + describe(s) + ": " +
             toString(b);
    });
  }
}

TEST(BuildingBlocks, PolynomialBoundEnclosesTheRangeWhereItsSumsRound) {
  const TimeDomain dom(Interval(0.0, 1.0));
  Containment check("building blocks polynomialBound");
  Rng rng(77);
  // c1 = +-1 and nine tiny terms 2^-54: each float addition to the running sum 1 rounds the term
  // away, so the float sums are 1 while P(1) = 1 + 9 2^-54 (P(-1) = -1 - 9 2^-54 for the
  // mirror). One outward ulp (2^-52 = 4 2^-54) does not cover it: only the sums' error bound does.
  for (const double sign : {1.0, -1.0}) {
    for (const double c0 : {0.0, 1.0, -3.0}) {
      TM<10>::Coefficients c{};
      c[0] = c0;
      c[1] = 1.0;
      for (std::size_t k = 2; k <= 10; ++k) c[k] = sign * 0x1p-54;
      checkPolynomialBound<10>(check, rng, TM<10>(c, Interval(0.0), dom));
    }
  }
  // Random full-mantissa coefficients of mixed signs and magnitudes 1e-18 .. 10.
  for (int trial = 0; trial < 300; ++trial) {
    TM<12>::Coefficients c{};
    for (auto& v : c) v = randomSign(rng) * logUniform(rng, 1e-18, 10.0) * (1.0 + 0x1p-30);
    checkPolynomialBound<12>(check, rng, TM<12>(c, Interval(0.0), dom));
  }
  EXPECT_EQ(check.misses(), 0);
  EXPECT_GT(check.checked(), 0);
}

}  // namespace
}  // namespace sipline::test
