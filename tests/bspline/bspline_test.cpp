// Tests of bspline/bspline.hpp: de Boor against a naive Cox-de Boor recursion, partition of
// unity, derivative splines against finite differences, time scaling, bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include <sipline/bspline.hpp>

#include "test_util.hpp"

namespace sipline {
namespace {

using test::naiveBasis;
using test::randomSpline;

// Every (order, number of control points, uniform?) combination the tests sweep.
struct Shape {
  int k, m;
  bool uniform;
};
const Shape kShapes[] = {{1, 4, true},   {2, 5, false},  {3, 7, false},
                         {4, 4, true},   {4, 9, false},  {5, 14, true},
                         {5, 14, false}, {6, 11, false}, {8, 12, false}};

TEST(BSpline, UniformKnotsOfThePaper) {
  const Eigen::VectorXd u = BSpline::uniformKnots(5, 14);
  ASSERT_EQ(u.size(), 19);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(u[i], 0.0);
    EXPECT_EQ(u[14 + i], 1.0);
  }
  for (int i = 1; i <= 9; ++i) EXPECT_DOUBLE_EQ(u[4 + i], i / 10.0);
  const BSpline s(5, Eigen::MatrixXd::Zero(3, 14));
  EXPECT_EQ(s.numSpans(), 10);
  EXPECT_EQ(s.degree(), 4);
  EXPECT_EQ(s.spanKnotIndex(0), 4);
  EXPECT_EQ(s.spanFirstControlPoint(9), 9);
  const auto [t0, t1] = s.spanTimeInterval(9, 2.0);
  EXPECT_DOUBLE_EQ(t0, 1.8);
  EXPECT_EQ(t1, 2.0);
}

TEST(BSpline, DeBoorMatchesNaiveCoxDeBoor) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const Shape& sh : kShapes) {
    for (int rep = 0; rep < 5; ++rep) {
      const BSpline s = randomSpline(rng, sh.k, sh.m, 3, sh.uniform);
      const int last = test::lastSpan(s);
      for (int it = 0; it < 200; ++it) {
        const double u = it == 0 ? 0.0 : it == 1 ? 1.0 : unit(rng);
        const Eigen::VectorXd v = s.evaluate(u);
        for (int j = 0; j < 3; ++j) {
          double ref = 0.0;
          for (int i = 0; i < sh.m; ++i)
            ref += s.controlPoints()(j, i) * naiveBasis<double>(s.knots(), i, sh.k, u, last);
          EXPECT_NEAR(v[j], ref, 1e-13) << "K=" << sh.k << " u=" << u;
        }
        // The basis functions agree with the naive ones too.
        int first = 0;
        const Eigen::VectorXd b = s.basisFunctions(u, &first);
        for (int i = 0; i < sh.k; ++i) {
          EXPECT_NEAR(b[i], naiveBasis<double>(s.knots(), first + i, sh.k, u, last), 1e-14);
        }
      }
    }
  }
}

TEST(BSpline, PartitionOfUnityAndNonNegativity) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const Shape& sh : kShapes) {
    const BSpline s = randomSpline(rng, sh.k, sh.m, 1, sh.uniform);
    const int last = test::lastSpan(s);
    for (int it = 0; it < 500; ++it) {
      const double u = it == 0 ? 0.0 : it == 1 ? 1.0 : unit(rng);
      int first = 0;
      const Eigen::VectorXd b = s.basisFunctions(u, &first);
      EXPECT_NEAR(b.sum(), 1.0, 1e-14);
      EXPECT_GE(b.minCoeff(), 0.0);
      double naive_sum = 0.0;
      for (int i = 0; i < sh.m; ++i) naive_sum += naiveBasis<double>(s.knots(), i, sh.k, u, last);
      EXPECT_NEAR(naive_sum, 1.0, 1e-14);
    }
  }
}

TEST(BSpline, ClampedEndsInterpolate) {
  std::mt19937 rng(3);
  for (const Shape& sh : kShapes) {
    const BSpline s = randomSpline(rng, sh.k, sh.m, 2, sh.uniform);
    EXPECT_LT((s.evaluate(0.0) - s.controlPoints().col(0)).norm(), 1e-15);
    EXPECT_LT((s.evaluate(1.0) - s.controlPoints().col(sh.m - 1)).norm(), 1e-15);
  }
}

TEST(BSpline, DerivativesMatchFiniteDifferences) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const Shape& sh : kShapes) {
    if (sh.k < 3) continue;  // S' of a piecewise-linear spline jumps at the knots
    const BSpline s = randomSpline(rng, sh.k, sh.m, 2, sh.uniform);
    const double h = 1e-5;
    for (int it = 0; it < 100; ++it) {
      const double u = 0.01 + 0.98 * unit(rng);
      // Stay one step away from the knots: the pieces differ in derivative order K - 1.
      bool near_knot = false;
      for (int i = 0; i < s.knots().size(); ++i) near_knot |= std::fabs(s.knots()[i] - u) < 2 * h;
      if (near_knot) continue;
      const Eigen::VectorXd fd1 = (s.evaluate(u + h) - s.evaluate(u - h)) / (2 * h);
      const Eigen::VectorXd d1 = s.evaluate(u, 1);
      EXPECT_LT((fd1 - d1).norm(), 1e-6 * (1.0 + d1.norm())) << "K=" << sh.k;
      const Eigen::VectorXd fd2 = (s.evaluate(u + h, 1) - s.evaluate(u - h, 1)) / (2 * h);
      const Eigen::VectorXd d2 = s.evaluate(u, 2);
      EXPECT_LT((fd2 - d2).norm(), 1e-5 * (1.0 + d2.norm())) << "K=" << sh.k;
    }
  }
}

TEST(BSpline, DerivativeSplineIsRepeatable) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const Shape& sh : kShapes) {
    const BSpline s = randomSpline(rng, sh.k, sh.m, 3, sh.uniform);
    BSpline d = s;
    for (int level = 1; level < sh.k; ++level) {
      d = d.derivative();
      EXPECT_EQ(d.order(), sh.k - level);
      EXPECT_EQ(d.numControlPoints(), sh.m - level);
      EXPECT_EQ(d.knots(), s.knots().segment(level, sh.m + sh.k - 2 * level));
      for (int it = 0; it < 50; ++it) {
        const double u = it == 0 ? 0.0 : it == 1 ? 1.0 : unit(rng);
        const Eigen::VectorXd a = d.evaluate(u), b = s.evaluate(u, level);
        EXPECT_LT((a - b).norm(), 1e-9 * (1.0 + b.norm())) << "K=" << sh.k << " level " << level;
      }
    }
    EXPECT_THROW(d.derivative(), std::invalid_argument);  // order 1
    EXPECT_EQ(s.evaluate(0.5, sh.k), Eigen::VectorXd::Zero(3));
  }
}

TEST(BSpline, DerivativeControlPointsFollowEquation9) {
  std::mt19937 rng(6);
  const BSpline s = randomSpline(rng, 5, 14, 2, false);
  const BSpline d = s.derivative();
  for (int i = 0; i < 13; ++i) {
    const double du = s.knots()[i + 5] - s.knots()[i + 1];
    const Eigen::VectorXd r = 4.0 * (s.controlPoints().col(i + 1) - s.controlPoints().col(i)) / du;
    EXPECT_LT((d.controlPoints().col(i) - r).norm(), 1e-15 * (1 + r.norm()));
  }
}

TEST(BSpline, TimeScaling) {
  std::mt19937 rng(7);
  const BSpline s = randomSpline(rng, 5, 14, 2, true);
  const double t_total = 2.5;
  for (double t : {0.0, 0.3, 1.25, 2.5}) {
    for (int d = 0; d <= 3; ++d) {
      const Eigen::VectorXd a = s.evaluateAtTime(t, t_total, d);
      const Eigen::VectorXd b = s.evaluate(t / t_total, d) / std::pow(t_total, d);
      EXPECT_LT((a - b).norm(), 1e-12 * (1 + b.norm()));
    }
  }
}

// Expects std::invalid_argument whose message names `argument` and says expected/got.
template <class F>
void expectInvalid(F f, const std::string& argument) {
  try {
    f();
    ADD_FAILURE() << "no exception for " << argument;
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("'" + argument + "'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("expected"), std::string::npos) << msg;
    EXPECT_NE(msg.find("got"), std::string::npos) << msg;
  }
}

TEST(BSpline, BadInput) {
  const Eigen::MatrixXd p = Eigen::MatrixXd::Zero(2, 6);
  expectInvalid([&] { BSpline(0, p); }, "order");
  expectInvalid([&] { BSpline(-3, p); }, "order");
  expectInvalid([&] { BSpline(7, p); }, "control_points");  // fewer control points than K
  expectInvalid([&] { BSpline(3, Eigen::MatrixXd::Zero(0, 6)); }, "control_points");
  Eigen::MatrixXd nan_p = p;
  nan_p(1, 3) = std::nan("");
  expectInvalid([&] { BSpline(3, nan_p); }, "control_points");
  Eigen::VectorXd kn = BSpline::uniformKnots(3, 6);
  EXPECT_NO_THROW(BSpline(3, kn, p));
  Eigen::VectorXd decreasing = kn;
  decreasing[3] = 0.6;
  decreasing[4] = 0.4;
  expectInvalid([&] { BSpline(3, decreasing, p); }, "knots");
  Eigen::VectorXd nan_k = kn;
  nan_k[4] = std::nan("");
  expectInvalid([&] { BSpline(3, nan_k, p); }, "knots");
  expectInvalid([&] { BSpline(3, kn.head(8), p); }, "knots");  // wrong size
  Eigen::VectorXd unclamped = kn;
  unclamped[0] = -0.1;
  expectInvalid([&] { BSpline(3, unclamped, p); }, "knots");
  Eigen::VectorXd extra_zero = kn;
  extra_zero[3] = 0.0;  // four zeros for order 3
  expectInvalid([&] { BSpline(3, extra_zero, p); }, "knots");

  const BSpline s(3, p);
  expectInvalid([&] { s.evaluateAtTime(0.1, 0.0); }, "duration");
  expectInvalid([&] { s.evaluateAtTime(0.1, -1.0); }, "duration");
  expectInvalid([&] { s.evaluateAtTime(0.1, std::nan("")); }, "duration");
  expectInvalid([&] { s.evaluateAtTime(2.0, 1.0); }, "t");
  expectInvalid([&] { s.evaluate(1.5); }, "u");
  expectInvalid([&] { s.evaluate(std::nan("")); }, "u");
  expectInvalid([&] { s.evaluate(0.5, -1); }, "derivative_order");
  expectInvalid([&] { s.spanKnotIndex(4); }, "span");
  expectInvalid([&] { s.spanTimeInterval(0, 0.0); }, "duration");
  BSpline mutable_s = s;
  expectInvalid([&] { mutable_s.setControlPoints(Eigen::MatrixXd::Zero(2, 5)); }, "control_points");
  expectInvalid([&] { mutable_s.setControlPoints(nan_p); }, "control_points");
  expectInvalid([&] { BSpline(1, Eigen::MatrixXd::Zero(1, 3)).derivative(); }, "order");
}

TEST(BSpline, MessageSaysExpectedAndGot) {
  try {
    BSpline(0, Eigen::MatrixXd::Zero(1, 3));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "sipline::BSpline: argument 'order': expected K >= 1, got 0");
  }
}

}  // namespace
}  // namespace sipline
