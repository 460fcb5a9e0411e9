// Tensor Bernstein bounds of multivariate Taylor models: the polynomial part's values, computed
// in 200-bit MPFR at random points and at the corners of the box, lie in the bound at every
// depth; the bound tightens with depth; one variable agrees with the univariate bound.
#include <gtest/gtest.h>

#include <sipline/bspline/bernstein_n.hpp>

#include <random>
#include <string>

#include "test_util.hpp"

namespace sipline::test {
namespace {

// P(s) in MPFR for s in [-1, 1]^D (normalised coordinates).
template <class TM>
Mp polynomialAt(const TM& m, const std::array<double, TM::kVariables>& s) {
  Mp v(0.0);
  for (int k = 0; k < TM::kSize; ++k) {
    Mp term(m.coefficients()[k]);
    const auto& e = TM::exponents(k);
    for (int i = 0; i < TM::kVariables; ++i)
      for (int p = 0; p < e[i]; ++p) term = term * Mp(s[i]);
    v = v + term;
  }
  return v;
}

template <int N, int D>
TaylorModelN<N, D> randomPolynomial(std::mt19937& rng) {
  std::uniform_real_distribution<double> coef(-1.0, 1.0);
  typename TaylorModelN<N, D>::Coefficients c{};
  for (auto& v : c) v = coef(rng) * (1.0 + 0x1p-30);
  std::array<Interval, D> axes{};
  for (auto& a : axes) a = Interval(0.0, 1.0);
  return TaylorModelN<N, D>(c, Interval(-1e-3, 2e-3), BoxDomain<D>(axes));
}

template <int N, int D>
void checkContainment(int trials, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  long long checked = 0;
  for (int trial = 0; trial < trials; ++trial) {
    const auto m = randomPolynomial<N, D>(rng);
    double previous = INFINITY;
    for (const int depth : {0, 2, 5, 9}) {
      const BernsteinRangeN r = bernsteinRange(m, depth);
      EXPECT_LE(width(r.polynomial), previous * (1.0 + 1e-12) + 1e-300) << "depth " << depth;
      previous = width(r.polynomial);
      EXPECT_TRUE(contains(r.bound, r.polynomial + m.remainder()));
      for (int p = 0; p < 40 + (1 << D); ++p) {
        std::array<double, D> s{};
        for (int i = 0; i < D; ++i)
          s[i] = p < (1 << D) ? (((p >> i) & 1) != 0 ? 1.0 : -1.0) : unit(rng);
        const Mp v = polynomialAt(m, s);
        EXPECT_TRUE(insideMp(v, r.polynomial.lower(), r.polynomial.upper()))
            << "N=" << N << " D=" << D << " depth " << depth << " bound " << toString(r.polynomial);
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 100);
}

TEST(BernsteinN, EnclosesThePolynomialAtEveryDepth) {
  checkContainment<3, 1>(20, 1);
  checkContainment<10, 1>(20, 2);
  checkContainment<4, 2>(20, 3);
  checkContainment<10, 2>(10, 4);
  checkContainment<5, 3>(10, 5);
  checkContainment<4, 4>(5, 6);
}

TEST(BernsteinN, SharpWhereTheExtremesAreCorners) {
  // x + 2y - z on [0, 1]^3: linear, its extremes are corners, so the depth-0 bound is the exact
  // range [-1, 3] up to the conversion's rounding.
  const BoxDomain<3> box({Interval(0.0, 1.0), Interval(0.0, 1.0), Interval(0.0, 1.0)});
  using T = TaylorModelN<4, 3>;
  const T f = T::variable(0, box) + 2.0 * T::variable(1, box) - T::variable(2, box);
  const Interval b = bernsteinRange(f, 0).polynomial;
  EXPECT_NEAR(b.lower(), -1.0, 1e-13);
  EXPECT_NEAR(b.upper(), 3.0, 1e-13);
}

TEST(BernsteinN, TightensTheCheapBoundWithDepth) {
  // Rosenbrock 100 (y - x^2)^2 + (1 - x)^2 on [0, 1]^2: true range [0, 101].
  const BoxDomain<2> box({Interval(0.0, 1.0), Interval(0.0, 1.0)});
  using T = TaylorModelN<6, 2>;
  const T x = T::variable(0, box), y = T::variable(1, box);
  const T f = 100.0 * square(y - x * x) + square(1.0 - x);
  const double cheap = width(f.bound());
  const BernsteinRangeN d0 = bernsteinRange(f, 0), d8 = bernsteinRange(f, 8);
  EXPECT_LT(width(d0.bound), cheap);
  EXPECT_LE(width(d8.bound), width(d0.bound));
  EXPECT_LE(d8.bound.lower(), 0.0);
  EXPECT_GE(d8.bound.upper(), 101.0);
  EXPECT_LT(width(d8.bound), 101.0 * 1.05);  // within 5 % of the true width
  EXPECT_GT(d8.pieces, 1);
}

TEST(BernsteinN, OneVariableAgreesWithTheUnivariateBound) {
  std::mt19937 rng(9);
  for (int trial = 0; trial < 20; ++trial) {
    const auto m = randomPolynomial<8, 1>(rng);
    TaylorModel<8>::Coefficients c{};
    for (int k = 0; k <= 8; ++k) c[k] = m.coefficients()[k];
    const TaylorModel<8> u(c, m.remainder(), TimeDomain(Interval(0.0, 1.0)));
    const Interval a = bernsteinBound(m, 0), b = bernsteinBound(u, 0);
    EXPECT_NEAR(a.lower(), b.lower(), 1e-13);
    EXPECT_NEAR(a.upper(), b.upper(), 1e-13);
  }
}

TEST(BernsteinN, BadArgumentsAreRefused) {
  std::mt19937 rng(3);
  const auto m = randomPolynomial<3, 2>(rng);
  EXPECT_THROW(bernsteinRange(m, -1), std::invalid_argument);
  EXPECT_THROW(bernsteinRange(m, 61), std::invalid_argument);
  EXPECT_THROW(bernsteinRange(m, 2, 0), std::invalid_argument);
  EXPECT_EQ(bernsteinRange(m, 20, 1).pieces, 1);  // the piece budget holds
}

}  // namespace
}  // namespace sipline::test
