// Tests of the Eigen support (eigen.hpp): Interval and TaylorModel<10> as matrix scalars. The
// products of 3x3 matrices and vectors must enclose the same products computed in MPFR from the
// entries' true values.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <sstream>
#include <string>

#include "mpfr_reference.hpp"

namespace sipline::test {
namespace {

using TM = TaylorModel<10>;
using TMatrix = Eigen::Matrix<TM, 3, 3>;
using TVector = Eigen::Matrix<TM, 3, 1>;
using IMatrix = Eigen::Matrix<Interval, 3, 3>;
using IVector = Eigen::Matrix<Interval, 3, 1>;

// Entry (i, j) of a random matrix function of t: a sin(b t + c), a exp(b t) + c or
// a t cos(b t) + c, depending on the parameters' form.
struct EntryFunction {
  int form;
  double a, b, c;
  template <class T>
  T operator()(const T& t) const {
    switch (form) {
      case 0:
        return a * sin(b * t + c);
      case 1:
        return a * exp(b * t) + c;
      default:
        return a * t * cos(b * t) + c;
    }
  }
};

EntryFunction randomEntry(Rng& rng) {
  return {static_cast<int>(rng() % 3), uniform(rng, -2.0, 2.0), uniform(rng, -1.0, 1.0),
          uniform(rng, -2.0, 2.0)};
}

using Functions = std::array<std::array<EntryFunction, 3>, 3>;

Functions randomFunctions(Rng& rng) {
  Functions f;
  for (auto& row : f) {
    for (auto& e : row) e = randomEntry(rng);
  }
  return f;
}

TMatrix modelMatrix(const Functions& f, const TM& x) {
  TMatrix m;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j)
      m(i, j) = f[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)](x);
  }
  return m;
}

std::array<std::array<Mp, 3>, 3> mpMatrix(const Functions& f, const Mp& t) {
  std::array<std::array<Mp, 3>, 3> m;
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) m[i][j] = f[i][j](t);
  }
  return m;
}

TEST(Eigen, TaylorModelMatrixProductsEncloseTheTrueProducts) {
  Rng rng(91);
  Containment check("rigorous");
  Containment residual_check("rigorous (exact residual)");
  for (int d = 0; d < 16; ++d) {
    const Interval dom = randomDomain(rng, d % 2 == 0 ? Width::narrow : Width::wide);
    const TM x = TM::identity(dom);
    const Functions fa = randomFunctions(rng), fb = randomFunctions(rng);
    const TMatrix a = modelMatrix(fa, x), b = modelMatrix(fb, x);
    TVector v;
    for (int k = 0; k < 3; ++k) v(k) = fb[static_cast<std::size_t>(k)][0](x) * x;  // b_k0(t) t

    const TVector av = a * v;
    const TMatrix ab = a * b;
    const TMatrix sum = a + 2.0 * b - b * 0.5;
    const TVector abv = (a * b) * v;
    const TM trace = ab.trace();
    for (int i = 0; i < 3; ++i) {
      EXPECT_TRUE(av(i).domain() == x.domain());
      for (int j = 0; j < 3; ++j) EXPECT_TRUE(ab(i, j).domain() == x.domain());
    }

    for (double t : samplePoints(rng, dom.lower(), dom.upper(), 64)) {
      const Mp mt(t);
      const auto ma = mpMatrix(fa, mt), mb = mpMatrix(fb, mt);
      std::array<Mp, 3> mv;
      for (std::size_t k = 0; k < 3; ++k) mv[k] = mb[k][0] * mt;
      const std::string where = "on " + toString(dom) + " at t = " + describe(t);
      Mp mtrace(0.0);
      std::array<std::array<Mp, 3>, 3> mab;
      for (std::size_t i = 0; i < 3; ++i) {
        for (std::size_t j = 0; j < 3; ++j) {
          Mp s(0.0);
          for (std::size_t k = 0; k < 3; ++k) s += ma[i][k] * mb[k][j];
          mab[i][j] = s;
          const auto ii = static_cast<int>(i), jj = static_cast<int>(j);
          const auto what = [&] {
            return "(A B)(" + std::to_string(i) + "," + std::to_string(j) + ") " + where;
          };
          check.check(evaluate(ab(ii, jj), t), s, what);
          checkModelResidual(residual_check, ab(ii, jj), t, s, what);
          check.check(evaluate(sum(ii, jj), t), ma[i][j] + 2.0 * mb[i][j] - mb[i][j] * 0.5,
                      [&] { return "A + 2B - B/2 " + where; });
        }
        mtrace += mab[i][i];
      }
      for (std::size_t i = 0; i < 3; ++i) {
        Mp s(0.0), s2(0.0);
        for (std::size_t k = 0; k < 3; ++k) {
          s += ma[i][k] * mv[k];
          s2 += mab[i][k] * mv[k];
        }
        const auto ii = static_cast<int>(i);
        check.check(evaluate(av(ii), t), s,
                    [&] { return "(A v)(" + std::to_string(i) + ") " + where; });
        checkModelResidual(residual_check, av(ii), t, s, [&] { return "(A v) " + where; });
        checkModelResidual(residual_check, abv(ii), t, s2, [&] { return "(A B) v " + where; });
        check.check(evaluate(abv(ii), t), s2, [&] { return "(A B) v " + where; });
      }
      check.check(evaluate(trace, t), mtrace, [&] { return "trace(A B) " + where; });
    }
  }
  EXPECT_EQ(check.misses(), 0);
  EXPECT_EQ(residual_check.misses(), 0);
  EXPECT_GE(check.checked(), 16 * 64 * 25);
}

// Eigen's own constructions use Scalar(0) / Scalar(1): constants that adopt the domain.
TEST(Eigen, ZeroAndIdentityAdoptTheDomain) {
  const TM x = TM::identity(Interval(0.0, 1.0));
  TMatrix a = TMatrix::Identity();
  a(0, 1) = x;
  TVector v = TVector::Zero();
  v(1) = sin(x);
  const TVector r = a * v;
  EXPECT_TRUE(r(0).domain() == x.domain());
  EXPECT_TRUE(inside(evaluate(r(0), 0.5), Mp(0.5) * sin(Mp(0.5))));
  EXPECT_TRUE(inside(evaluate(r(1), 0.5), sin(Mp(0.5))));
  EXPECT_TRUE(contains(evaluate(r(2), 0.5), 0.0));
  EXPECT_EQ(Eigen::NumTraits<TM>::epsilon().coefficient(0), std::numeric_limits<double>::epsilon());
}

TEST(Eigen, IntervalMatrixProductsEncloseTheTrueProducts) {
  Rng rng(92);
  Containment check("rigorous");
  for (int n = 0; n < 200; ++n) {
    IMatrix a, b;
    IVector v;
    const auto entry = [&] {
      const double c = uniform(rng, -3.0, 3.0);
      const double w = rng() % 4 == 0 ? 0.0 : logUniform(rng, 1e-12, 0.5);
      return Interval(c, c + w);
    };
    for (int i = 0; i < 3; ++i) {
      v(i) = entry();
      for (int j = 0; j < 3; ++j) {
        a(i, j) = entry();
        b(i, j) = entry();
      }
    }
    const IMatrix ab = a * b;
    const IVector av = a * v;
    const IMatrix scaled = 2.0 * a - b * 0.25;
    for (int s = 0; s < 8; ++s) {
      // One real point of every entry (the first two samples are the lower and upper ends).
      std::array<std::array<Mp, 3>, 3> pa, pb;
      std::array<Mp, 3> pv;
      for (int i = 0; i < 3; ++i) {
        pv[static_cast<std::size_t>(i)] = Mp(pointOf(v(i), s + i, rng));
        for (int j = 0; j < 3; ++j) {
          pa[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] =
              Mp(pointOf(a(i, j), s + j, rng));
          pb[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] =
              Mp(pointOf(b(i, j), s + i + j, rng));
        }
      }
      for (std::size_t i = 0; i < 3; ++i) {
        Mp sv(0.0);
        for (std::size_t k = 0; k < 3; ++k) sv += pa[i][k] * pv[k];
        check.check(av(static_cast<int>(i)), sv,
                    [&] { return "(A v)(" + std::to_string(i) + ")"; });
        for (std::size_t j = 0; j < 3; ++j) {
          Mp sm(0.0);
          for (std::size_t k = 0; k < 3; ++k) sm += pa[i][k] * pb[k][j];
          const auto ii = static_cast<int>(i), jj = static_cast<int>(j);
          check.check(ab(ii, jj), sm,
                      [&] { return "(A B)(" + std::to_string(i) + "," + std::to_string(j) + ")"; });
          check.check(scaled(ii, jj), 2.0 * pa[i][j] - pb[i][j] * 0.25, [&] { return "2A - B/4"; });
        }
      }
    }
  }
  EXPECT_EQ(check.misses(), 0);
  EXPECT_GE(check.checked(), 200 * 8 * 21);
  // Tight for point matrices: each entry a few ulps wide.
  IMatrix p = IMatrix::Identity() * 3.0;
  p(0, 1) = Interval(0.1);
  const IMatrix q = p * p;
  EXPECT_TRUE(inside(q(0, 1), Mp(0.6)));
  EXPECT_LT(width(q(0, 1)), 1e-15);
}

}  // namespace
}  // namespace sipline::test
