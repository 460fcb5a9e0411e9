// Span polynomials of a B-spline trajectory as Taylor models in time: q, q', q'' of every joint
// on one knot span (or a sub-interval of it), from basis models shared by all joints.
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

#include "sipline/bspline/bspline.hpp"
#include "sipline/taylor/taylor_model.hpp"

namespace sipline {

// q, q', q'' of every joint on one time domain: q[j], v[j], a[j] for joint j (rad, rad/s,
// rad/s^2 or m, m/s, m/s^2).
template <int N, RemainderMode M = RemainderMode::rigorous>
struct SpanModels {
  using Model = TaylorModel<N, M>;
  std::vector<Model> q, v, a;
};

// The basis functions of one knot span as Taylor models in time.
//
// On span j = [u_mu, u_{mu+1}] only N_{f,K} .. N_{mu,K} (f = mu - K + 1) are non-zero, and they
// are polynomials of degree K - 1 in u that do not depend on the joint. With u = t / T on a time
// domain D = [ta, tb] inside [u_mu T, u_{mu+1} T], this class computes, once,
//
//     B_i(t) = N_{f+i,K}(t/T),   B'_i(t) = N'_{f+i,K}(t/T) / T,   B''_i(t) = N''_{f+i,K}(t/T) / T^2
//
// (i = 0 .. K-1) as TaylorModel<N, M> on D: the Cox-de Boor recursion run in Taylor-model
// arithmetic on u = identity(D) * [1/T] (an Interval, so rigorous), and the derivatives from the
// order K-1 and K-2 levels of the same recursion (the bases of the derivative splines,
// eq. 8-9) with N'_{i,k} = (k-1) [N_{i,k-1}/(u_{i+k-1} - u_i) - N_{i+1,k-1}/(u_{i+k} - u_{i+1})],
// every knot factor an Interval. Then each joint costs a linear combination of K models with
// double weights (its control points p_{f..mu}, which are exact), for q, q' and q'':
//
//     q(t) = sum_i p_{f+i} B_i(t),  q'(t) = sum_i p_{f+i} B'_i(t),  q''(t) = sum_i p_{f+i} B''_i(t)
//
// (Writing q' with the derivative spline's control points r_i would add their rounding; folding
// the difference quotient into B'_i keeps the weights exact.)
//
// Remainder: in mode rigorous, with N >= K - 1, the remainders hold only floating-point rounding
// (the pieces are exact polynomials); with N < K - 1 the truncated terms go to the remainder too.
// The combination bounds the basis remainders and its own rounding by one symmetric term
// sum_i |p_{f+i}| (mag(R_i) + (K + 1) u sum_k |b_ik|). Mode truncation drops the rounding terms,
// mode none keeps the polynomial only (no guarantee).
//
// Domain and knots: the models enclose the span's polynomial piece on D. The span's own time
// interval is [u_mu T, u_{mu+1} T] with the products rounded to nearest (spanTimeInterval), so
// adjacent spans share their rounded end point; within that sub-ulp rounding gap the piece of the
// neighbour span, which agrees with this one to order K - 2 at a simple knot, is the true value.
template <int N, RemainderMode M = RemainderMode::rigorous>
class SpanBasis {
  static_assert(N >= 1, "SpanBasis needs Taylor models of order >= 1");

 public:
  using Model = TaylorModel<N, M>;
  // Highest time derivative computed (q''', for the torque derivative d tau / dt).
  static constexpr int kMaxDerivative = 3;

  // Span `span` in [0, spline.numSpans()) of the spline (only its order and knots are used),
  // motion duration T > 0 (s), on the whole span's time interval spanTimeInterval(span, T).
  SpanBasis(const BSpline& spline, int span, double duration);
  // Same on the sub-interval `time` = [ta, tb] (s), ta < tb, inside the span's time interval
  // (up to 4 ulps of rounding); else std::invalid_argument.
  SpanBasis(const BSpline& spline, int span, double duration, const Interval& time);

  int span() const noexcept { return span_; }
  int order() const noexcept { return order_; }
  double duration() const noexcept { return duration_; }
  // Index f = mu - K + 1 of the first control point acting on the span.
  int firstControlPoint() const noexcept { return first_; }
  // The time domain [ta, tb] (s).
  const Interval& time() const noexcept { return time_; }

  // The K models d^d/dt^d N_{f+i,K}(t / T), i = 0 .. K-1, on the time domain (units 1/s^d).
  // derivative_order in [0, kMaxDerivative], else std::invalid_argument.
  const std::vector<Model>& basis(int derivative_order) const;

  // sum_i p(joint, f + i) basis(derivative_order)[i]: the d-th time derivative of one joint's
  // trajectory. control_points: n x m with m = the spline's number of control points (only
  // columns f .. f + K - 1 are read); joint in [0, n).
  Model combine(int derivative_order, const Eigen::MatrixXd& control_points, int joint) const;

  // q, v, a of every joint (out->q.size() == n, ...), reusing out's storage.
  // control_points: n x m, m >= f + K.
  void evaluate(const Eigen::MatrixXd& control_points, SpanModels<N, M>* out) const;

 private:
  void build(const BSpline& spline);

  int span_, order_, first_;
  double duration_;
  Interval time_;
  std::array<std::vector<Model>, kMaxDerivative + 1> basis_;
  // Per basis model: mag(R_i) + (K + 1) u sum_k |b_ik| (the combination's error weight).
  std::array<std::vector<double>, kMaxDerivative + 1> weight_;
};

// q, q', q'' of every joint of `spline` on span `span` for duration T (s): a SpanBasis
// evaluated on the spline's control points.
template <int N, RemainderMode M = RemainderMode::rigorous>
SpanModels<N, M> spanModels(const BSpline& spline, int span, double duration);
// Same on the sub-interval `time` of the span (see SpanBasis).
template <int N, RemainderMode M = RemainderMode::rigorous>
SpanModels<N, M> spanModels(const BSpline& spline, int span, double duration, const Interval& time);

}  // namespace sipline

#include "sipline/bspline/span_models.hxx"
