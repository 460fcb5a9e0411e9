// Tests of bspline/span_models.hpp: span Taylor models contain the spline (MPFR and double
// evaluation) on whole spans and sub-intervals, their derivatives match, remainders are rounding.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include <sipline/bspline.hpp>

#include "test_util.hpp"

namespace sipline {
namespace {

using test::Mp;

// Checks q, q', q'' models of every joint against MPFR (strict containment) and the double
// evaluation (within `tol` of the enclosure) at `samples` points of the model's domain.
template <int N, RemainderMode M>
void checkContainment(const BSpline& s, double total, const SpanModels<N, M>& models,
                      const Interval& time, int samples, std::mt19937& rng, bool strict) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int it = 0; it < samples; ++it) {
    double t = time.lower() + (time.upper() - time.lower()) * unit(rng);
    // The end points are knots when the domain is a whole span: there the derivatives of order
    // >= K - 1 (or lower, at repeated knots) jump, and t / T may round into the neighbour span.
    const bool end = it < 2;
    if (it == 0) t = time.lower();
    if (it == 1) t = time.upper();
    const Mp u = Mp(t) / Mp(total);  // exact quotient to 256 bits
    for (int j = 0; j < s.numJoints(); ++j) {
      for (int d = 0; d <= (end ? 0 : 2); ++d) {
        const auto& model = d == 0 ? models.q[j] : d == 1 ? models.v[j] : models.a[j];
        const Interval enc = model.evaluate(t);
        Mp ref = test::mpEvaluate(s, j, u, d);
        Mp scale(1.0);
        for (int l = 0; l < d; ++l) scale = scale * Mp(total);
        ref = ref / scale;
        if (strict) {
          EXPECT_TRUE(test::insideMp(ref, enc.lower(), enc.upper()))
              << "joint " << j << " d=" << d << " t=" << t << " ref=" << ref.toDouble()
              << " enc=" << enc;
        }
        const double dbl = s.evaluateAtTime(std::fmin(t, total), total, d)[j];
        const double tol = 1e-9 * (1.0 + std::fabs(dbl));
        EXPECT_GE(dbl, enc.lower() - tol);
        EXPECT_LE(dbl, enc.upper() + tol);
      }
    }
  }
}

TEST(SpanModels, ContainTheSplineOnEverySpan) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> dur(0.3, 6.0);
  const struct {
    int k, m;
    bool uniform;
  } shapes[] = {{5, 14, true}, {5, 14, false}, {4, 8, false}, {3, 6, true}, {6, 10, false}};
  for (const auto& sh : shapes) {
    const BSpline s = test::randomSpline(rng, sh.k, sh.m, 3, sh.uniform);
    const double total = dur(rng);
    for (int j = 0; j < s.numSpans(); ++j) {
      const auto models = spanModels<10>(s, j, total);
      const auto [ta, tb] = s.spanTimeInterval(j, total);
      checkContainment(s, total, models, Interval(ta, tb), 100, rng, true);
    }
  }
}

TEST(SpanModels, ContainTheSplineOnSubIntervals) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const BSpline s = test::randomSpline(rng, 5, 14, 4, false);
  const double total = 3.7;
  for (int j = 0; j < s.numSpans(); ++j) {
    const auto [ta, tb] = s.spanTimeInterval(j, total);
    for (int rep = 0; rep < 4; ++rep) {
      double a = ta + (tb - ta) * unit(rng), b = ta + (tb - ta) * unit(rng);
      if (a > b) std::swap(a, b);
      if (!(a < b)) continue;
      const Interval sub(a, b);
      checkContainment(s, total, spanModels<6>(s, j, total, sub), sub, 40, rng, true);
      // Order below the degree: truncation goes to the remainder, still rigorous.
      checkContainment(s, total, spanModels<2>(s, j, total, sub), sub, 40, rng, true);
    }
  }
}

TEST(SpanModels, RemainderIsOnlyRounding) {
  std::mt19937 rng(13);
  const BSpline s = test::randomSpline(rng, 5, 14, 5, true);
  for (int j = 0; j < s.numSpans(); ++j) {
    const auto rig = spanModels<5>(s, j, 2.0);
    const auto none = spanModels<5, RemainderMode::none>(s, j, 2.0);
    for (int i = 0; i < 5; ++i) {
      // A few hundred ulps of the control points' magnitude (|p| <= 2, 1/T, 1/du factors).
      EXPECT_LT(width(rig.q[i].remainder()), 1e-12);
      EXPECT_LT(width(rig.v[i].remainder()), 1e-11);
      EXPECT_LT(width(rig.a[i].remainder()), 1e-10);
      EXPECT_EQ(none.q[i].remainder(), Interval(0.0));
      for (int k = 0; k <= 5; ++k) {
        EXPECT_NEAR(rig.q[i].coefficient(k), none.q[i].coefficient(k), 1e-13);
      }
    }
  }
}

TEST(SpanModels, DerivativesMatchDifferentiatedSpanPolynomials) {
  std::mt19937 rng(14);
  const BSpline s = test::randomSpline(rng, 5, 14, 3, false);
  const double total = 1.7;
  for (int j = 0; j < s.numSpans(); ++j) {
    const auto m = spanModels<8>(s, j, total);
    for (int i = 0; i < 3; ++i) {
      const auto dq = m.q[i].derivative();
      const auto dv = m.v[i].derivative();
      for (int k = 0; k <= 8; ++k) {
        EXPECT_NEAR(dq.coefficient(k), m.v[i].coefficient(k),
                    1e-9 * (1 + std::fabs(m.v[i].coefficient(k))));
        EXPECT_NEAR(dv.coefficient(k), m.a[i].coefficient(k),
                    1e-8 * (1 + std::fabs(m.a[i].coefficient(k))));
      }
    }
  }
}

TEST(SpanModels, BasisIsSharedAndSumsToOne) {
  std::mt19937 rng(15);
  const BSpline s = test::randomSpline(rng, 5, 14, 30, true);
  const SpanBasis<10> basis(s, 3, 2.0);
  EXPECT_EQ(basis.firstControlPoint(), 3);
  EXPECT_EQ(basis.basis(0).size(), 5u);
  // sum_i B_i = 1, and the sums of the derivative bases vanish.
  for (int d = 0; d <= SpanBasis<10>::kMaxDerivative; ++d) {
    TaylorModel<10> sum = TaylorModel<10>::constant(0.0, basis.time());
    for (const auto& b : basis.basis(d)) sum += b;
    EXPECT_TRUE(contains(sum.bound(), d == 0 ? 1.0 : 0.0));
    EXPECT_LT(width(sum.bound()), 1e-12 * std::pow(25.0, d));  // basis scale (K / (du T))^d
  }
  SpanModels<10> out;
  basis.evaluate(s.controlPoints(), &out);
  ASSERT_EQ(out.q.size(), 30u);
  for (int j = 0; j < 30; ++j) {
    const auto q = basis.combine(0, s.controlPoints(), j);
    EXPECT_EQ(q.coefficients(), out.q[j].coefficients());
    EXPECT_EQ(q.remainder(), out.q[j].remainder());
  }
  EXPECT_THROW(basis.basis(SpanBasis<10>::kMaxDerivative + 1), std::invalid_argument);
  EXPECT_THROW(basis.basis(-1), std::invalid_argument);
  EXPECT_THROW(basis.combine(0, s.controlPoints(), 30), std::invalid_argument);
}

TEST(SpanModels, HigherDerivativeBasesContainTheSpline) {
  // combine(d, ...) for every d up to kMaxDerivative against MPFR, on sub-intervals.
  std::mt19937 rng(18);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const BSpline s = test::randomSpline(rng, 5, 14, 2, false);
  const double total = 2.3;
  for (int j = 0; j < s.numSpans(); ++j) {
    const auto [ta, tb] = s.spanTimeInterval(j, total);
    const Interval sub(ta + 0.25 * (tb - ta), tb - 0.25 * (tb - ta));
    const SpanBasis<7> basis(s, j, total, sub);
    for (int d = 0; d <= SpanBasis<7>::kMaxDerivative; ++d) {
      for (int joint = 0; joint < 2; ++joint) {
        const auto model = basis.combine(d, s.controlPoints(), joint);
        for (int it = 0; it < 30; ++it) {
          const double t = sub.lower() + (sub.upper() - sub.lower()) * unit(rng);
          Mp ref = test::mpEvaluate(s, joint, Mp(t) / Mp(total), d);
          for (int l = 0; l < d; ++l) ref = ref / Mp(total);
          const Interval enc = model.evaluate(t);
          EXPECT_TRUE(test::insideMp(ref, enc.lower(), enc.upper())) << "d=" << d << " t=" << t;
        }
      }
    }
  }
}

TEST(SpanModels, LowOrderSplines) {
  std::mt19937 rng(16);
  for (int k : {1, 2}) {
    const BSpline s = test::randomSpline(rng, k, 5, 2, true);
    for (int j = 0; j < s.numSpans(); ++j) {
      const auto m = spanModels<3>(s, j, 1.5);
      const auto [ta, tb] = s.spanTimeInterval(j, 1.5);
      const double tm = 0.5 * (ta + tb);
      EXPECT_TRUE(contains(m.a[0].evaluate(tm), 0.0));
      if (k == 1) {
        EXPECT_TRUE(contains(m.v[0].evaluate(tm), 0.0));
      }
      EXPECT_NEAR(m.q[1].evaluate(tm).mid(), s.evaluateAtTime(tm, 1.5)[1], 1e-14);
    }
  }
}

TEST(SpanModels, BadInput) {
  std::mt19937 rng(17);
  const BSpline s = test::randomSpline(rng, 5, 14, 2, true);
  EXPECT_THROW((SpanBasis<5>(s, 0, 0.0)), std::invalid_argument);
  EXPECT_THROW((SpanBasis<5>(s, 0, -2.0)), std::invalid_argument);
  EXPECT_THROW((SpanBasis<5>(s, 10, 2.0)), std::invalid_argument);
  EXPECT_THROW((SpanBasis<5>(s, 0, 2.0, Interval(0.1, 0.5))),
               std::invalid_argument);  // leaves span 0
  EXPECT_NO_THROW((SpanBasis<5>(s, 0, 2.0, Interval(0.05, 0.1))));
}

}  // namespace
}  // namespace sipline
