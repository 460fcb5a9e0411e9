// BSpline: validation, de Boor evaluation, basis functions, derivative splines.
#include "sipline/bspline/bspline.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <string>

#include "sipline/bspline/detail/check.hpp"

namespace sipline {

namespace bspline::detail {
void checkDuration(const char* function, double duration) {
  if (!(duration > 0.0) || !std::isfinite(duration)) {
    throwInvalidArgument(function, "duration", "T > 0 and finite", numberText(duration));
  }
}
}  // namespace bspline::detail

namespace {

void checkControlPoints(const char* function, const Eigen::MatrixXd& p) {
  for (Eigen::Index j = 0; j < p.rows(); ++j) {
    for (Eigen::Index i = 0; i < p.cols(); ++i) {
      if (!std::isfinite(p(j, i))) {
        bspline::detail::throwInvalidArgument(function, "control_points", "finite values",
                                              bspline::detail::numberText(p(j, i)) + " at (joint " +
                                                  std::to_string(j) + ", point " +
                                                  std::to_string(i) + ")");
      }
    }
  }
}

}  // namespace

Eigen::VectorXd BSpline::uniformKnots(int order, int num_control_points) {
  const char* fn = "sipline::BSpline::uniformKnots";
  if (order < 1)
    bspline::detail::throwInvalidArgument(fn, "order", "K >= 1", std::to_string(order));
  if (num_control_points < order) {
    bspline::detail::throwInvalidArgument(fn, "num_control_points",
                                          "at least order = " + std::to_string(order),
                                          std::to_string(num_control_points));
  }
  const int m = num_control_points, k = order;
  Eigen::VectorXd u(m + k);
  const int interior = m - k;
  for (int i = 0; i < k; ++i) {
    u[i] = 0.0;
    u[m + i] = 1.0;
  }
  for (int i = 1; i <= interior; ++i) {
    u[k - 1 + i] = static_cast<double>(i) / static_cast<double>(interior + 1);
  }
  return u;
}

BSpline::BSpline(int order, Eigen::MatrixXd control_points)
    : order_(order), control_points_(std::move(control_points)) {
  const char* fn = "sipline::BSpline";
  if (order_ < 1)
    bspline::detail::throwInvalidArgument(fn, "order", "K >= 1", std::to_string(order_));
  if (control_points_.cols() < order_) {
    bspline::detail::throwInvalidArgument(
        fn, "control_points",
        "at least order = " + std::to_string(order_) + " control points (columns)",
        std::to_string(control_points_.cols()));
  }
  knots_ = uniformKnots(order_, static_cast<int>(control_points_.cols()));
  validate(fn);
}

BSpline::BSpline(int order, Eigen::VectorXd knots, Eigen::MatrixXd control_points)
    : order_(order), knots_(std::move(knots)), control_points_(std::move(control_points)) {
  validate("sipline::BSpline");
}

void BSpline::validate(const char* fn) {
  const int k = order_;
  if (k < 1) bspline::detail::throwInvalidArgument(fn, "order", "K >= 1", std::to_string(k));
  const auto m = static_cast<int>(control_points_.cols());
  if (m < k) {
    bspline::detail::throwInvalidArgument(
        fn, "control_points", "at least order = " + std::to_string(k) + " control points (columns)",
        std::to_string(m));
  }
  if (control_points_.rows() < 1) {
    bspline::detail::throwInvalidArgument(fn, "control_points", "at least one joint (row)",
                                          "0 rows");
  }
  checkControlPoints(fn, control_points_);
  if (knots_.size() != m + k) {
    bspline::detail::throwInvalidArgument(
        fn, "knots", "m + K = " + std::to_string(m + k) + " knots (m control points, order K)",
        std::to_string(knots_.size()));
  }
  for (int i = 0; i < m + k; ++i) {
    if (!std::isfinite(knots_[i])) {
      bspline::detail::throwInvalidArgument(
          fn, "knots", "finite values",
          bspline::detail::numberText(knots_[i]) + " at index " + std::to_string(i));
    }
    if (i > 0 && knots_[i] < knots_[i - 1]) {
      bspline::detail::throwInvalidArgument(
          fn, "knots", "a non-decreasing vector",
          "knots[" + std::to_string(i - 1) + "] = " + bspline::detail::numberText(knots_[i - 1]) +
              " > knots[" + std::to_string(i) + "] = " + bspline::detail::numberText(knots_[i]));
    }
  }
  for (int i = 0; i < k; ++i) {
    if (knots_[i] != 0.0 || knots_[m + i] != 1.0) {
      const int bad = knots_[i] != 0.0 ? i : m + i;
      bspline::detail::throwInvalidArgument(
          fn, "knots",
          "a clamped vector on [0, 1] (first K = " + std::to_string(k) +
              " knots 0, last K knots 1)",
          "knots[" + std::to_string(bad) + "] = " + bspline::detail::numberText(knots_[bad]));
    }
  }
  // The ends have multiplicity exactly K (so S(0) = p_0, S(1) = p_{m-1}); interior knots may
  // repeat.
  if (!(knots_[k] > 0.0) || !(knots_[m - 1] < 1.0)) {
    const int bad = !(knots_[k] > 0.0) ? k : m - 1;
    bspline::detail::throwInvalidArgument(
        fn, "knots", "end knots of multiplicity exactly K = " + std::to_string(k),
        "knots[" + std::to_string(bad) + "] = " + bspline::detail::numberText(knots_[bad]));
  }
  spans_.clear();
  for (int mu = k - 1; mu <= m - 1; ++mu) {
    if (knots_[mu] < knots_[mu + 1]) spans_.push_back(mu);
  }
  assert(!spans_.empty());
}

void BSpline::setControlPoints(const Eigen::MatrixXd& control_points) {
  const char* fn = "sipline::BSpline::setControlPoints";
  if (control_points.rows() != control_points_.rows() ||
      control_points.cols() != control_points_.cols()) {
    bspline::detail::throwInvalidArgument(
        fn, "control_points",
        std::to_string(control_points_.rows()) + " x " + std::to_string(control_points_.cols()),
        std::to_string(control_points.rows()) + " x " + std::to_string(control_points.cols()));
  }
  checkControlPoints(fn, control_points);
  control_points_ = control_points;
}

int BSpline::spanKnotIndex(int span) const {
  if (span < 0 || span >= numSpans()) {
    bspline::detail::throwInvalidArgument("sipline::BSpline::spanKnotIndex", "span",
                                          "0 <= span < " + std::to_string(numSpans()),
                                          std::to_string(span));
  }
  return spans_[static_cast<std::size_t>(span)];
}

std::pair<double, double> BSpline::spanParameterInterval(int span) const {
  const int mu = spanKnotIndex(span);
  return {knots_[mu], knots_[mu + 1]};
}

std::pair<double, double> BSpline::spanTimeInterval(int span, double duration) const {
  bspline::detail::checkDuration("sipline::BSpline::spanTimeInterval", duration);
  const auto [a, b] = spanParameterInterval(span);
  return {a * duration, b * duration};
}

int BSpline::findSpan(double u) const {
  if (!(u >= 0.0 && u <= 1.0)) {
    bspline::detail::throwInvalidArgument("sipline::BSpline::findSpan", "u", "a value in [0, 1]",
                                          bspline::detail::numberText(u));
  }
  // The last span whose left knot is <= u.
  const auto it = std::upper_bound(spans_.begin(), spans_.end(), u,
                                   [this](double v, int mu) { return v < knots_[mu]; });
  return std::max(0, static_cast<int>(it - spans_.begin()) - 1);
}

Eigen::VectorXd BSpline::basisFunctions(double u, int* first) const {
  const int mu = spans_[static_cast<std::size_t>(findSpan(u))];
  const int k = order_;
  // The NURBS Book, algorithm A2.2 (triangular Cox-de Boor), degree k - 1.
  Eigen::VectorXd n = Eigen::VectorXd::Zero(k);
  Eigen::VectorXd left(k), right(k);
  n[0] = 1.0;
  for (int r = 1; r < k; ++r) {
    left[r] = u - knots_[mu + 1 - r];
    right[r] = knots_[mu + r] - u;
    double saved = 0.0;
    for (int i = 0; i < r; ++i) {
      const double t = n[i] / (right[i + 1] + left[r - i]);
      n[i] = saved + right[i + 1] * t;
      saved = left[r - i] * t;
    }
    n[r] = saved;
  }
  if (first != nullptr) *first = mu - k + 1;
  return n;
}

Eigen::VectorXd BSpline::evaluate(double u, int derivative_order) const {
  const char* fn = "sipline::BSpline::evaluate";
  if (derivative_order < 0) {
    bspline::detail::throwInvalidArgument(fn, "derivative_order", ">= 0",
                                          std::to_string(derivative_order));
  }
  if (!(u >= 0.0 && u <= 1.0)) {
    bspline::detail::throwInvalidArgument(fn, "u", "a value in [0, 1]",
                                          bspline::detail::numberText(u));
  }
  const int k = order_;
  const int d = derivative_order;
  if (d >= k) return Eigen::VectorXd::Zero(numJoints());
  const int mu = spans_[static_cast<std::size_t>(findSpan(u))];
  const int first = mu - k + 1;
  // Local control points p_first .. p_mu (one column each), then d difference levels:
  // p^(l)_i = (K - l) (p^(l-1)_{i+1} - p^(l-1)_i) / (u_{i+K} - u_{i+l}), i = first .. mu - l.
  Eigen::MatrixXd w = control_points_.middleCols(first, k);
  for (int l = 1; l <= d; ++l) {
    for (int a = 0; a < k - l; ++a) {
      const int i = first + a;
      const double du = knots_[i + k] - knots_[i + l];
      w.col(a) = (static_cast<double>(k - l) / du) * (w.col(a + 1) - w.col(a));
    }
  }
  // de Boor on the level-d spline: order kd = K - d, knots ubar_j = u_{j+d}, span mu - d,
  // control points (level-d indices) first .. mu - d, stored in columns 0 .. kd - 1.
  const int kd = k - d;
  for (int r = 1; r < kd; ++r) {
    for (int a = kd - 1; a >= r; --a) {
      const int i = first + a;  // level-d index
      const double lo = knots_[i + d], hi = knots_[i + kd - r + d];
      const double alpha = (u - lo) / (hi - lo);
      w.col(a) = (1.0 - alpha) * w.col(a - 1) + alpha * w.col(a);
    }
  }
  return w.col(kd - 1);
}

Eigen::VectorXd BSpline::evaluateAtTime(double t, double duration, int derivative_order) const {
  const char* fn = "sipline::BSpline::evaluateAtTime";
  bspline::detail::checkDuration(fn, duration);
  // t up to 4 ulps past T (as t = T i / n may round) is read as T.
  const double slack = 4.0 * std::numeric_limits<double>::epsilon() * duration;
  if (!(t >= 0.0 && t <= duration + slack)) {
    bspline::detail::throwInvalidArgument(
        fn, "t", "a time in [0, T = " + bspline::detail::numberText(duration) + "]",
        bspline::detail::numberText(t));
  }
  const double u = std::min(1.0, t / duration);
  return evaluate(u, derivative_order) / std::pow(duration, derivative_order);
}

BSpline BSpline::derivative() const {
  if (order_ < 2) {
    bspline::detail::throwInvalidArgument("sipline::BSpline::derivative", "order",
                                          "K >= 2 (the derivative has order K - 1)",
                                          std::to_string(order_));
  }
  const int k = order_, m = numControlPoints();
  Eigen::MatrixXd r(numJoints(), m - 1);
  for (int i = 0; i < m - 1; ++i) {
    const double du = knots_[i + k] - knots_[i + 1];
    if (du > 0.0) {
      r.col(i) =
          (static_cast<double>(k - 1) / du) * (control_points_.col(i + 1) - control_points_.col(i));
    } else {
      r.col(i).setZero();
    }
  }
  return BSpline(k - 1, knots_.segment(1, m + k - 2), std::move(r));
}

}  // namespace sipline
