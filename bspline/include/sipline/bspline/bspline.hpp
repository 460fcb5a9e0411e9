// sipline::BSpline — clamped B-spline joint trajectories on normalised time, with de Boor
// evaluation, derivative splines and time scaling.
#pragma once

#include <Eigen/Core>
#include <utility>
#include <vector>

namespace sipline {

// A clamped B-spline of order K (degree K - 1) with m control points, one row per joint:
//
//     S(u) = sum_{i=0}^{m-1} N_{i,K}(u) p_i,     u in [0, 1],   p_i in R^n (n joints),
//
// on the knot vector u_0 <= ... <= u_{m+K-1} (m + K knots), clamped on [0, 1]: the first K
// knots are 0 and the last K are 1. The basis functions follow the Cox-de Boor recursion
//
//     N_{i,1}(u) = 1 if u_i <= u < u_{i+1} else 0,
//     N_{i,k}(u) = (u - u_i)/(u_{i+k-1} - u_i) N_{i,k-1}(u)
//                + (u_{i+k} - u)/(u_{i+k} - u_{i+1}) N_{i+1,k-1}(u)        (0/0 := 0),
//
// they are non-negative and sum to 1 on [0, 1] (partition of unity), so S(u) stays in the convex
// hull of the control points (paper, eq. 5-7). Only N_{mu-K+1,K} .. N_{mu,K} are non-zero on the
// knot span [u_mu, u_{mu+1}). Spans are right-continuous; the last non-empty span is closed at 1.
//
// Derivative (paper, eq. 8-9, written for order K = degree + 1):
//     S'(u) = sum_{i=0}^{m-2} N_{i+1,K-1}(u) r_i,
//     r_i = (K-1) (p_{i+1} - p_i) / (u_{i+K} - u_{i+1})
// (r_i := 0 when the denominator is 0). derivative() returns this spline: order K - 1, knots
// u_1 .. u_{m+K-2}, m - 1 control points. It is repeatable down to order 1.
//
// Time scaling: a motion of duration T (seconds) is q(t) = S(t / T), so
//     q'(t) = S'(u) / T,   q''(t) = S''(u) / T^2,   u = t / T.
// evaluate() works in u; evaluateAtTime() applies the scaling.
//
// Non-empty knot spans are numbered j = 0 .. numSpans() - 1 from left to right; span j is
// [u_mu, u_{mu+1}] with mu = spanKnotIndex(j). With uniform knots there are m - K + 1 spans
// (paper: K = 5, m = 14, 10 spans).
class BSpline {
 public:
  // Uniform clamped knots: K zeros, the m - K interior knots i / (m - K + 1), K ones.
  // order >= 1 and control_points with at least `order` columns, at least one row, all finite;
  // else std::invalid_argument.
  BSpline(int order, Eigen::MatrixXd control_points);
  // Explicit knots: size m + K, non-decreasing, finite, clamped on [0, 1] (exactly K zeros and
  // K ones at the ends); else std::invalid_argument. Interior knots may repeat: multiplicity k
  // leaves S of class C^(K-1-k) there (k >= K: discontinuous, and derivative() is the
  // piecewise derivative).
  BSpline(int order, Eigen::VectorXd knots, Eigen::MatrixXd control_points);

  // The uniform clamped knot vector of order K with m control points (size m + K).
  // Preconditions as for the constructor (order >= 1, m >= order).
  static Eigen::VectorXd uniformKnots(int order, int num_control_points);

  int order() const noexcept { return order_; }
  int degree() const noexcept { return order_ - 1; }
  int numJoints() const noexcept { return static_cast<int>(control_points_.rows()); }
  int numControlPoints() const noexcept { return static_cast<int>(control_points_.cols()); }
  // u_0 .. u_{m+K-1}.
  const Eigen::VectorXd& knots() const noexcept { return knots_; }
  // n x m: row = joint, column = control point (units of the joint: rad or m).
  const Eigen::MatrixXd& controlPoints() const noexcept { return control_points_; }
  // Replaces the control points (same n x m shape, finite); else std::invalid_argument.
  void setControlPoints(const Eigen::MatrixXd& control_points);

  // Number of non-empty knot spans.
  int numSpans() const noexcept { return static_cast<int>(spans_.size()); }
  // Knot index mu of span j (K - 1 <= mu <= m - 1, u_mu < u_{mu+1}); j in [0, numSpans()).
  int spanKnotIndex(int span) const;
  // Index of the first of the K control points acting on span j: mu - K + 1.
  int spanFirstControlPoint(int span) const { return spanKnotIndex(span) - order_ + 1; }
  // [u_mu, u_{mu+1}] of span j, in normalised time.
  std::pair<double, double> spanParameterInterval(int span) const;
  // [u_mu T, u_{mu+1} T] of span j in seconds (products rounded to nearest). T > 0.
  std::pair<double, double> spanTimeInterval(int span, double duration) const;
  // The span containing u in [0, 1] (u_mu <= u < u_{mu+1}; u = 1 in the last span).
  int findSpan(double u) const;

  // d-th derivative d^d S / du^d at u in [0, 1] (n values, one per joint), by de Boor's
  // algorithm on the derivative control points of the span. d >= 0; d >= K gives zeros.
  Eigen::VectorXd evaluate(double u, int derivative_order = 0) const;
  // d-th time derivative of q(t) = S(t / T) at t in [0, T]: S^(d)(t / T) / T^d (units/s^d).
  // T > 0; t up to 4 ulps past T counts as T; else std::invalid_argument.
  Eigen::VectorXd evaluateAtTime(double t, double duration, int derivative_order = 0) const;

  // The K basis functions non-zero at u: values N_{first+i,K}(u), i = 0 .. K-1, and `first`
  // (= mu - K + 1). u in [0, 1].
  Eigen::VectorXd basisFunctions(double u, int* first) const;

  // The derivative spline S' (order K - 1, m - 1 control points, knots u_1 .. u_{m+K-2}),
  // in units per unit of u (divide by T for time). Needs order >= 2, else std::invalid_argument.
  BSpline derivative() const;

 private:
  void validate(const char* function);
  int order_;
  Eigen::VectorXd knots_;
  Eigen::MatrixXd control_points_;
  std::vector<int> spans_;  // knot index mu of each non-empty span
};

namespace bspline::detail {
// Checks T > 0 and finite (argument name "duration"), else std::invalid_argument.
void checkDuration(const char* function, double duration);
}  // namespace bspline::detail

}  // namespace sipline
