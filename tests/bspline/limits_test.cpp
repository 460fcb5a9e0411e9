// Tests of bspline/limits.hpp: convex-hull limits hold under dense sampling, gradients match
// finite differences, vanishing rows are dropped, the bounds are sufficient but not necessary.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include <sipline/bspline.hpp>

namespace sipline {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TrajectoryLimits limitsOf(int n, double q, double v, double a) {
  return TrajectoryLimits::symmetric(
      Eigen::VectorXd::Constant(n, -q), Eigen::VectorXd::Constant(n, q),
      Eigen::VectorXd::Constant(n, v), Eigen::VectorXd::Constant(n, a));
}

TEST(Limits, DerivativeOperatorGivesTheDerivativeSplines) {
  std::mt19937 rng(41);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Eigen::MatrixXd p(2, 9);
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 9; ++i) p(j, i) = unit(rng);
  Eigen::VectorXd kn = BSpline::uniformKnots(4, 9);
  kn[5] = 0.45;  // non-uniform
  const BSpline s(4, kn, p);
  const BSpline d1 = s.derivative(), d2 = d1.derivative();
  EXPECT_LT((p * derivativeOperator(s, 1).transpose() - d1.controlPoints()).norm(), 1e-13);
  EXPECT_LT((p * derivativeOperator(s, 2).transpose() - d2.controlPoints()).norm(), 1e-12);
  EXPECT_EQ(derivativeOperator(s, 0), Eigen::MatrixXd::Identity(9, 9));
  EXPECT_THROW(derivativeOperator(s, 4), std::invalid_argument);
}

TEST(Limits, ConvexHullPositionUnderDenseSampling) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int rep = 0; rep < 20; ++rep) {
    const int n = 3, m = 14;
    Eigen::VectorXd lo(n), hi(n);
    lo << -1.0, 0.2, -3.0;
    hi << 1.0, 0.9, -2.5;
    Eigen::MatrixXd p(n, m);
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < m; ++i) {
        // Half of the points on the limits (bang-bang), the rest inside.
        const double r = unit(rng);
        p(j, i) = r < 0.25 ? lo[j] : r < 0.5 ? hi[j] : lo[j] + (hi[j] - lo[j]) * unit(rng);
      }
    }
    const BSpline s(5, p);
    const double t_total = 0.2 + 5.0 * unit(rng);
    for (int it = 0; it <= 10000; ++it) {
      const Eigen::VectorXd q =
          s.evaluateAtTime(std::min(t_total, t_total * it / 10000.0), t_total);
      for (int j = 0; j < n; ++j) {
        ASSERT_GE(q[j], lo[j] - 1e-14);
        ASSERT_LE(q[j], hi[j] + 1e-14);
      }
    }
  }
}

TEST(Limits, ConvexHullVelocityAccelerationUnderDenseSampling) {
  std::mt19937 rng(43);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int n = 2, m = 14, k = 5;
  const RestParameterization param(n, m, k);
  const TrajectoryLimits lim = limitsOf(n, 2.0, 1.5, 4.0);
  const LimitConstraints con(k, BSpline::uniformKnots(k, m), param, lim);
  int feasible = 0;
  for (int rep = 0; rep < 400 && feasible < 25; ++rep) {
    Eigen::VectorXd x(param.size());
    // Smooth-ish random motions: small steps between consecutive free points.
    for (int j = 0; j < n; ++j) {
      double v = 2.0 * unit(rng) - 1.0;
      for (int i = 0; i < param.freePerJoint(); ++i) {
        v += 0.3 * (2.0 * unit(rng) - 1.0);
        x[j * param.freePerJoint() + i] = std::clamp(v, -2.0, 2.0);
      }
    }
    x[param.durationIndex()] = 0.5 + 4.5 * unit(rng);
    const Eigen::VectorXd g = con.evaluate(x);
    if (g.maxCoeff() > 0.0) continue;  // infeasible for the sufficient conditions
    ++feasible;
    const BSpline s(k, param.controlPoints(x));
    const double t_total = param.duration(x);
    for (int it = 0; it <= 10000; ++it) {
      const double t = std::min(t_total, t_total * it / 10000.0);
      const Eigen::VectorXd q = s.evaluateAtTime(t, t_total, 0);
      const Eigen::VectorXd v = s.evaluateAtTime(t, t_total, 1);
      const Eigen::VectorXd a = s.evaluateAtTime(t, t_total, 2);
      for (int j = 0; j < n; ++j) {
        ASSERT_LE(std::fabs(q[j]), 2.0 + 1e-12);
        ASSERT_LE(std::fabs(v[j]), 1.5 + 1e-12) << "t=" << t;
        ASSERT_LE(std::fabs(a[j]), 4.0 + 1e-12) << "t=" << t;
      }
    }
  }
  EXPECT_GE(feasible, 10);
}

TEST(Limits, TightestLimitsFromTheControlPointsHoldEverywhere) {
  // Limits equal to the extreme derivative control points / T^d: g <= 0 at the rounding level,
  // and the sampled trajectory stays inside, for random T.
  std::mt19937 rng(44);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int rep = 0; rep < 20; ++rep) {
    const int n = 3, m = 12, k = 5;
    const RestParameterization param(n, m, k);
    Eigen::VectorXd x(param.size());
    for (int i = 0; i < x.size(); ++i) x[i] = unit(rng);
    x[param.durationIndex()] = 0.3 + 3.0 * std::fabs(unit(rng));
    const double t_total = param.duration(x);
    const BSpline s(k, param.controlPoints(x));
    const Eigen::MatrixXd r = s.derivative().controlPoints() / t_total;
    const Eigen::MatrixXd acc = s.derivative().derivative().controlPoints() / (t_total * t_total);
    TrajectoryLimits lim = limitsOf(n, kInf, 0.0, 0.0);
    lim.velocity_lower = r.rowwise().minCoeff();
    lim.velocity_upper = r.rowwise().maxCoeff();
    lim.acceleration_lower = acc.rowwise().minCoeff();
    lim.acceleration_upper = acc.rowwise().maxCoeff();
    const LimitConstraints con(k, s.knots(), param, lim);
    EXPECT_LE(con.evaluate(x).maxCoeff(), 1e-12);
    for (int it = 0; it <= 10000; ++it) {
      const double t = std::min(t_total, t_total * it / 10000.0);
      const Eigen::VectorXd v = s.evaluateAtTime(t, t_total, 1);
      const Eigen::VectorXd a = s.evaluateAtTime(t, t_total, 2);
      for (int j = 0; j < n; ++j) {
        ASSERT_GE(v[j], lim.velocity_lower[j] - 1e-12);
        ASSERT_LE(v[j], lim.velocity_upper[j] + 1e-12);
        ASSERT_GE(a[j], lim.acceleration_lower[j] - 1e-11);
        ASSERT_LE(a[j], lim.acceleration_upper[j] + 1e-11);
      }
    }
  }
}

TEST(Limits, JacobianMatchesFiniteDifferences) {
  std::mt19937 rng(45);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (bool fixed : {false, true}) {
    std::optional<Eigen::VectorXd> start;
    if (fixed) start = Eigen::Vector2d(0.2, -0.4);
    const RestParameterization param(2, 14, 5, 2, start);
    TrajectoryLimits lim = limitsOf(2, 1.0, 1.2, 3.0);
    lim.velocity_lower[1] = -0.5;  // asymmetric
    const LimitConstraints con(5, BSpline::uniformKnots(5, 14), param, lim);
    Eigen::VectorXd x(param.size());
    for (int i = 0; i < x.size(); ++i) x[i] = unit(rng);
    x[param.durationIndex()] = 1.7;
    Eigen::MatrixXd jac;
    const Eigen::VectorXd g = con.evaluate(x, &jac);
    ASSERT_EQ(jac.rows(), con.size());
    ASSERT_EQ(jac.cols(), param.size());
    const double h = 1e-6;
    for (int c = 0; c < x.size(); ++c) {
      Eigen::VectorXd xp = x, xm = x;
      xp[c] += h;
      xm[c] -= h;
      const Eigen::VectorXd fd = (con.evaluate(xp) - con.evaluate(xm)) / (2 * h);
      EXPECT_LT((fd - jac.col(c)).norm(), 1e-6 * (1 + jac.col(c).norm())) << "column " << c;
    }
    // The velocity rows are linear in (p, T): g = D1 p - v T, checked on one row.
    for (int r = 0; r < con.size(); ++r) {
      const auto& row = con.rows()[static_cast<std::size_t>(r)];
      if (row.derivative == 1 && row.upper) {
        const Eigen::MatrixXd d1 = derivativeOperator(5, BSpline::uniformKnots(5, 14), 1);
        const Eigen::VectorXd p = param.controlPoints(x).row(row.joint).transpose();
        EXPECT_NEAR(g[r], d1.row(row.index).dot(p) - lim.velocity_upper[row.joint] * 1.7, 1e-13);
        break;
      }
    }
  }
}

TEST(Limits, VanishingRowsAreDroppedAndBoundsCoverPositions) {
  const int n = 2, m = 14, k = 5;
  const RestParameterization param(n, m, k);
  const LimitConstraints con(k, BSpline::uniformKnots(k, m), param, limitsOf(n, 1.0, 1.0, 1.0));
  // Velocity: r_0, r_1, r_11, r_12 vanish (p_0 = p_1 = p_2, ...): 9 rows x 2 sides; acceleration:
  // s_0 and s_11 vanish: 10 x 2. Per joint 38.
  EXPECT_EQ(con.size(), n * 38);
  for (const auto& row : con.rows()) {
    const int first = row.derivative == 1 ? 2 : 1;
    EXPECT_TRUE(row.index >= first && row.index <= 10) << row.derivative << " " << row.index;
  }
  Eigen::VectorXd lo, hi;
  con.bounds(0.5, 3.0, &lo, &hi);
  EXPECT_EQ(lo.size(), param.size());
  EXPECT_EQ(lo[0], -1.0);
  EXPECT_EQ(hi[param.size() - 2], 1.0);
  EXPECT_EQ(lo[param.durationIndex()], 0.5);
  EXPECT_EQ(hi[param.durationIndex()], 3.0);
  // Infinite limits give no rows.
  const LimitConstraints none(k, BSpline::uniformKnots(k, m), param, limitsOf(n, kInf, kInf, kInf));
  EXPECT_EQ(none.size(), 0);
}

TEST(Limits, SufficientButNotNecessary) {
  static_assert(LimitConstraints::kSufficientNotNecessary);
  // Quadratic Bezier with p = (0, 1.1, 0): the curve peaks at 0.55, inside [-1, 1], although its
  // middle control point is outside, so the box bounds exclude a feasible motion.
  Eigen::MatrixXd p(1, 3);
  p << 0.0, 1.1, 0.0;
  const BSpline s(3, p);
  double peak = 0.0;
  for (int it = 0; it <= 1000; ++it) peak = std::max(peak, s.evaluate(it / 1000.0)[0]);
  EXPECT_NEAR(peak, 0.55, 1e-12);
  const RestParameterization param(1, 3, 3, 0);
  const LimitConstraints con(3, s.knots(), param, limitsOf(1, 1.0, kInf, kInf));
  Eigen::VectorXd lo, hi;
  con.bounds(1.0, 1.0, &lo, &hi);
  const Eigen::VectorXd x = param.decisionVector(p, 1.0);
  EXPECT_GT(x[param.decisionIndex(0, 1)], hi[param.decisionIndex(0, 1)]);
}

TEST(Limits, BadInput) {
  const RestParameterization param(2, 14, 5);
  const Eigen::VectorXd kn = BSpline::uniformKnots(5, 14);
  TrajectoryLimits lim = limitsOf(2, 1.0, 1.0, 1.0);
  EXPECT_THROW(LimitConstraints(4, BSpline::uniformKnots(4, 14), param, lim),
               std::invalid_argument);
  EXPECT_THROW(LimitConstraints(5, kn.head(18), param, lim), std::invalid_argument);
  TrajectoryLimits bad = lim;
  bad.velocity_lower[1] = 2.0;  // lower > upper
  EXPECT_THROW(LimitConstraints(5, kn, param, bad), std::invalid_argument);
  bad = lim;
  bad.acceleration_upper[0] = std::nan("");
  EXPECT_THROW(LimitConstraints(5, kn, param, bad), std::invalid_argument);
  bad = lim;
  bad.position_lower.resize(3);
  EXPECT_THROW(LimitConstraints(5, kn, param, bad), std::invalid_argument);
  const RestParameterization fixed(2, 14, 5, 2, Eigen::Vector2d(0.0, 1.5));  // start outside
  EXPECT_THROW(LimitConstraints(5, kn, fixed, lim), std::invalid_argument);
  const LimitConstraints con(5, kn, param, lim);
  Eigen::VectorXd lo, hi;
  EXPECT_THROW(con.bounds(0.0, 1.0, &lo, &hi), std::invalid_argument);
  EXPECT_THROW(con.bounds(2.0, 1.0, &lo, &hi), std::invalid_argument);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(param.size());
  EXPECT_THROW(con.evaluate(x), std::invalid_argument);  // T = 0
  EXPECT_THROW(con.evaluate(Eigen::VectorXd::Ones(3)), std::invalid_argument);
}

}  // namespace
}  // namespace sipline
