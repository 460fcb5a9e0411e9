// docs/api.md, section sipline::bspline (copied verbatim between the markers).
// [example-begin bspline]
#include <gtest/gtest.h>

#include <cmath>
#include <sipline/bspline.hpp>

TEST(DocsExamples, BSpline) {
  using sipline::BSpline;
  using sipline::Interval;

  // One joint, order K = 5, 8 control points, uniform clamped knots: 4 knot spans on u in [0, 1].
  // Rest at both ends: the first and last three control points are equal.
  Eigen::MatrixXd p(1, 8);
  p << 0.0, 0.0, 0.0, 0.3, 0.8, 1.0, 1.0, 1.0;  // rad
  const BSpline spline(5, p);
  EXPECT_EQ(spline.numSpans(), 4);
  const double duration = 2.0;  // T [s]; q(t) = S(t / T)

  // Convex hull: every control point in [0, 1] rad, so q(t) in [0, 1] for all t.
  // Derivative spline: r_i = (K-1) (p_{i+1} - p_i) / (u_{i+K} - u_{i+1}), q'(t) = S'(t/T) / T,
  // so max |r_i| / T bounds |q'(t)| everywhere.
  const BSpline velocity = spline.derivative();
  const double vmax = velocity.controlPoints().cwiseAbs().maxCoeff() / duration;  // rad/s
  for (int k = 0; k <= 200; ++k) {
    const double t = duration * k / 200.0;
    const double q = spline.evaluateAtTime(t, duration)[0];
    const double v = spline.evaluateAtTime(t, duration, 1)[0];
    EXPECT_GE(q, 0.0);
    EXPECT_LE(q, 1.0);
    EXPECT_LE(std::abs(v), vmax);
  }

  // q, q', q'' on knot span 1 as order-10 Taylor models in time, and the Bernstein range bound
  // of q'' (paper, eq. 13-16) after 2 rounds of de Casteljau subdivision.
  const auto span = sipline::spanModels<10>(spline, 1, duration);
  const Interval acc = sipline::bernsteinBound(span.a[0], 2);  // rad/s^2
  const auto [t0, t1] = spline.spanTimeInterval(1, duration);
  for (int k = 0; k <= 50; ++k) {
    const double t = t0 + (t1 - t0) * k / 50.0;
    EXPECT_TRUE(contains(acc, spline.evaluateAtTime(t, duration, 2)[0]));
  }
}
// [example-end]
