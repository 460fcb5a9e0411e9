// Tests of bspline/parameterization.hpp: X <-> control points, rest at both ends, Jacobian.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <random>
#include <stdexcept>

#include <sipline/bspline.hpp>

namespace sipline {
namespace {

Eigen::VectorXd randomX(std::mt19937& rng, int size) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Eigen::VectorXd x(size);
  for (int i = 0; i < size; ++i) x[i] = unit(rng);
  x[size - 1] = 1.0 + std::fabs(x[size - 1]);
  return x;
}

TEST(RestParameterization, PaperLayout) {
  const RestParameterization p(6, 14, 5);
  EXPECT_EQ(p.freePerJoint(), 10);  // p_0, p_3 .. p_10, p_13
  EXPECT_EQ(p.size(), 61);
  EXPECT_EQ(p.decisionIndex(0, 0), 0);
  EXPECT_EQ(p.decisionIndex(0, 2), 0);
  EXPECT_EQ(p.decisionIndex(0, 3), 1);
  EXPECT_EQ(p.decisionIndex(0, 10), 8);
  EXPECT_EQ(p.decisionIndex(0, 11), 9);
  EXPECT_EQ(p.decisionIndex(1, 0), 10);
  const RestParameterization fixed(6, 14, 5, 2, Eigen::VectorXd::Constant(6, 0.3));
  EXPECT_EQ(fixed.freePerJoint(), 9);
  EXPECT_EQ(fixed.decisionIndex(2, 1), -1);
  EXPECT_EQ(fixed.decisionIndex(0, 3), 0);
}

TEST(RestParameterization, RoundTripAndRestAtBothEnds) {
  std::mt19937 rng(31);
  for (int k : {3, 4, 5, 6}) {
    for (int d = 0; d <= std::min(3, k - 1); ++d) {
      for (bool fixed : {false, true}) {
        const int n = 3, m = std::max(k, 2 * d + 2) + 3;
        std::optional<Eigen::VectorXd> start;
        if (fixed) start = Eigen::Vector3d(0.1, -0.2, 0.3);
        const RestParameterization p(n, m, k, d, start);
        const Eigen::VectorXd x = randomX(rng, p.size());
        const Eigen::MatrixXd cp = p.controlPoints(x);
        EXPECT_EQ(p.decisionVector(cp, p.duration(x)), x);
        const BSpline s(k, cp);
        const double t_total = p.duration(x);
        for (int order = 1; order <= d; ++order) {
          EXPECT_LT(s.evaluateAtTime(0.0, t_total, order).norm(), 1e-12) << "K=" << k << " d=" << d;
          EXPECT_LT(s.evaluateAtTime(t_total, t_total, order).norm(), 1e-12);
        }
        if (d + 1 < k) {  // the next derivative is free: not zero in general
          EXPECT_GT(s.evaluateAtTime(0.0, t_total, d + 1).norm(), 1e-6);
        }
        if (fixed) {
          EXPECT_LT((s.evaluate(0.0) - *start).norm(), 1e-15);
        }
        // [vec(P); T] = J X + c.
        Eigen::VectorXd full(n * m + 1);
        for (int j = 0; j < n; ++j)
          for (int i = 0; i < m; ++i) full[j * m + i] = cp(j, i);
        full[n * m] = t_total;
        EXPECT_LT((p.jacobian() * x + p.offset() - full).norm(), 1e-15);
        EXPECT_LT((p.jacobianDense() * x + p.offset() - full).norm(), 1e-15);
      }
    }
  }
}

TEST(RestParameterization, BadInput) {
  EXPECT_THROW(RestParameterization(0, 14, 5), std::invalid_argument);
  EXPECT_THROW(RestParameterization(2, 14, 0), std::invalid_argument);
  EXPECT_THROW(RestParameterization(2, 14, 5, 5), std::invalid_argument);  // d > K - 1
  EXPECT_THROW(RestParameterization(2, 5, 5, 2), std::invalid_argument);   // m < 2 d + 2
  EXPECT_THROW(RestParameterization(2, 4, 5, 1), std::invalid_argument);   // m < K
  EXPECT_THROW(RestParameterization(2, 14, 5, 2, Eigen::VectorXd::Zero(3)), std::invalid_argument);
  const RestParameterization p(2, 14, 5);
  EXPECT_THROW(p.controlPoints(Eigen::VectorXd::Zero(5)), std::invalid_argument);
  Eigen::VectorXd x = Eigen::VectorXd::Ones(p.size());
  x[3] = std::nan("");
  EXPECT_THROW(p.controlPoints(x), std::invalid_argument);
  Eigen::MatrixXd cp = p.controlPoints(Eigen::VectorXd::Ones(p.size()));
  cp(1, 1) = 0.5;  // breaks p_0 = p_1
  EXPECT_THROW(p.decisionVector(cp, 1.0), std::invalid_argument);
  cp(1, 1) = 1.0;
  EXPECT_NO_THROW(p.decisionVector(cp, 1.0));
  EXPECT_THROW(p.decisionVector(cp, 0.0), std::invalid_argument);
  EXPECT_THROW(p.decisionVector(cp.leftCols(13), 1.0), std::invalid_argument);
  EXPECT_THROW(p.decisionIndex(2, 0), std::invalid_argument);
}

}  // namespace
}  // namespace sipline
