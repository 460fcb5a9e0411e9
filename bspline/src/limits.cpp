// Limit constraints without sampling: derivative operators, box bounds, velocity/acceleration rows.
#include "sipline/bspline/limits.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "sipline/bspline/detail/check.hpp"

namespace sipline {

namespace {

void checkLimitPair(const char* fn, const char* name, const Eigen::VectorXd& lo,
                    const Eigen::VectorXd& hi, int n) {
  if (lo.size() != n || hi.size() != n) {
    bspline::detail::throwInvalidArgument(
        fn, name, std::to_string(n) + " values (one per joint)",
        std::to_string(lo.size()) + " lower and " + std::to_string(hi.size()) + " upper values");
  }
  for (int j = 0; j < n; ++j) {
    if (std::isnan(lo[j]) || std::isnan(hi[j]) || !(lo[j] <= hi[j])) {
      bspline::detail::throwInvalidArgument(
          fn, name, "lower <= upper, no NaN",
          std::string("[").append(bspline::detail::numberText(lo[j])) + ", " +
              bspline::detail::numberText(hi[j]) + "] at joint " + std::to_string(j));
    }
  }
}

}  // namespace

TrajectoryLimits TrajectoryLimits::symmetric(const Eigen::VectorXd& position_lower,
                                             const Eigen::VectorXd& position_upper,
                                             const Eigen::VectorXd& velocity_max,
                                             const Eigen::VectorXd& acceleration_max) {
  return {position_lower, position_upper,    -velocity_max,
          velocity_max,   -acceleration_max, acceleration_max};
}

Eigen::MatrixXd derivativeOperator(int order, const Eigen::VectorXd& knots, int derivative_order) {
  const char* fn = "sipline::derivativeOperator";
  if (order < 1)
    bspline::detail::throwInvalidArgument(fn, "order", "K >= 1", std::to_string(order));
  const auto m = static_cast<int>(knots.size()) - order;
  // Validates the knots as BSpline does.
  const BSpline structure(order, knots, Eigen::MatrixXd::Zero(1, std::max(m, 0)));
  if (derivative_order < 0 || derivative_order > order - 1) {
    bspline::detail::throwInvalidArgument(fn, "derivative_order",
                                          "0 <= d <= order - 1 = " + std::to_string(order - 1),
                                          std::to_string(derivative_order));
  }
  Eigen::MatrixXd d = Eigen::MatrixXd::Identity(m, m);
  for (int l = 1; l <= derivative_order; ++l) {
    // Level l - 1 has order K - l + 1, m - l + 1 points, knots u_{l-1} ..; level l's point i is
    // (K - l) (p_{i+1} - p_i) / (u_{i+K} - u_{i+l}).
    const int rows = m - l;
    Eigen::MatrixXd step = Eigen::MatrixXd::Zero(rows, rows + 1);
    for (int i = 0; i < rows; ++i) {
      const double du = knots[i + order] - knots[i + l];
      if (du > 0.0) {
        const double f = static_cast<double>(order - l) / du;
        step(i, i) = -f;
        step(i, i + 1) = f;
      }
    }
    d = step * d;
  }
  return d;
}

Eigen::MatrixXd derivativeOperator(const BSpline& spline, int derivative_order) {
  return derivativeOperator(spline.order(), spline.knots(), derivative_order);
}

LimitConstraints::LimitConstraints(int order, const Eigen::VectorXd& knots,
                                   const RestParameterization& parameterization,
                                   const TrajectoryLimits& limits)
    : param_(parameterization) {
  const char* fn = "sipline::LimitConstraints";
  const int n = param_.numJoints(), m = param_.numControlPoints();
  if (order != param_.order()) {
    bspline::detail::throwInvalidArgument(
        fn, "order", "the parameterisation's order " + std::to_string(param_.order()),
        std::to_string(order));
  }
  if (knots.size() != m + order) {
    bspline::detail::throwInvalidArgument(
        fn, "knots", std::to_string(m + order) + " knots (m + K of the parameterisation)",
        std::to_string(knots.size()));
  }
  checkLimitPair(fn, "limits.position", limits.position_lower, limits.position_upper, n);
  checkLimitPair(fn, "limits.velocity", limits.velocity_lower, limits.velocity_upper, n);
  checkLimitPair(fn, "limits.acceleration", limits.acceleration_lower, limits.acceleration_upper,
                 n);
  q_lo_ = limits.position_lower;
  q_hi_ = limits.position_upper;
  if (param_.hasFixedStart()) {
    const Eigen::VectorXd start = param_.offset().segment(0, n * m);
    for (int j = 0; j < n; ++j) {
      const double s = start[j * m];
      if (!(q_lo_[j] <= s && s <= q_hi_[j])) {
        bspline::detail::throwInvalidArgument(
            fn, "limits.position", "the fixed start posture inside the position limits",
            "start " + bspline::detail::numberText(s) + " at joint " + std::to_string(j) +
                " outside [" + bspline::detail::numberText(q_lo_[j]) + ", " +
                bspline::detail::numberText(q_hi_[j]) + "]");
      }
    }
  }
  const Eigen::VectorXd offset = param_.offset();
  const int nx = param_.size();
  for (int d = 1; d <= 2 && d <= order - 1; ++d) {
    const Eigen::MatrixXd op = derivativeOperator(order, knots, d);
    const Eigen::VectorXd& lo = d == 1 ? limits.velocity_lower : limits.acceleration_lower;
    const Eigen::VectorXd& hi = d == 1 ? limits.velocity_upper : limits.acceleration_upper;
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < op.rows(); ++i) {
        Eigen::VectorXd a = Eigen::VectorXd::Zero(nx);
        double c = 0.0;
        for (int pt = 0; pt < m; ++pt) {
          const double w = op(i, pt);
          if (w == 0.0) continue;
          const int k = param_.decisionIndex(j, pt);
          if (k >= 0) {
            a[k] += w;
          } else {
            c += w * offset[j * m + pt];
          }
        }
        const bool zero = (a.array() == 0.0).all() && c == 0.0;
        for (int side = 0; side < 2; ++side) {
          const bool upper = side == 1;
          const double limit = upper ? hi[j] : lo[j];
          if (std::isinf(limit) && (upper ? limit > 0.0 : limit < 0.0)) continue;  // no limit
          if (zero && (upper ? limit >= 0.0 : limit <= 0.0)) continue;  // holds for every T
          rows_.push_back({j, d, i, upper});
          linear_.push_back({a, c, limit, upper ? 1.0 : -1.0, d});
        }
      }
    }
  }
}

void LimitConstraints::bounds(double duration_lower, double duration_upper, Eigen::VectorXd* lower,
                              Eigen::VectorXd* upper) const {
  const char* fn = "sipline::LimitConstraints::bounds";
  if (!(duration_lower > 0.0) || !(duration_lower <= duration_upper) ||
      std::isnan(duration_upper)) {
    bspline::detail::throwInvalidArgument(fn, "duration_lower / duration_upper",
                                          "0 < duration_lower <= duration_upper",
                                          bspline::detail::numberText(duration_lower) + " / " +
                                              bspline::detail::numberText(duration_upper));
  }
  const int nx = param_.size();
  lower->setConstant(nx, -std::numeric_limits<double>::infinity());
  upper->setConstant(nx, std::numeric_limits<double>::infinity());
  for (int j = 0; j < param_.numJoints(); ++j) {
    for (int i = 0; i < param_.numControlPoints(); ++i) {
      const int k = param_.decisionIndex(j, i);
      if (k < 0) continue;
      (*lower)[k] = q_lo_[j];
      (*upper)[k] = q_hi_[j];
    }
  }
  (*lower)[param_.durationIndex()] = duration_lower;
  (*upper)[param_.durationIndex()] = duration_upper;
}

Eigen::VectorXd LimitConstraints::evaluate(const Eigen::VectorXd& x,
                                           Eigen::MatrixXd* jacobian) const {
  const char* fn = "sipline::LimitConstraints::evaluate";
  if (x.size() != param_.size()) {
    bspline::detail::throwInvalidArgument(fn, "x", std::to_string(param_.size()) + " entries",
                                          std::to_string(x.size()));
  }
  const double t = x[param_.durationIndex()];
  bspline::detail::checkDuration(fn, t);
  Eigen::VectorXd g(size());
  if (jacobian != nullptr) jacobian->setZero(size(), x.size());
  for (int r = 0; r < size(); ++r) {
    const Linear& l = linear_[static_cast<std::size_t>(r)];
    const double tp = l.power == 1 ? t : t * t;
    g[r] = l.sign * (l.a.dot(x) + l.c) - l.sign * l.limit * tp;
    if (jacobian != nullptr) {
      jacobian->row(r) = l.sign * l.a.transpose();
      const double dtp = l.power == 1 ? 1.0 : 2.0 * t;
      (*jacobian)(r, param_.durationIndex()) = -l.sign * l.limit * dtp;
    }
  }
  return g;
}

}  // namespace sipline
