// RestParameterization: decision vector <-> control points with rest at both ends.
#include "sipline/bspline/parameterization.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "sipline/bspline/detail/check.hpp"

namespace sipline {

namespace {
constexpr const char* kClass = "sipline::RestParameterization";
}

RestParameterization::RestParameterization(int num_joints, int num_control_points, int order,
                                           int rest_derivatives,
                                           std::optional<Eigen::VectorXd> start_posture)
    : num_joints_(num_joints),
      num_points_(num_control_points),
      order_(order),
      rest_(rest_derivatives),
      free_per_joint_(0),
      start_(std::move(start_posture)) {
  using bspline::detail::throwInvalidArgument;
  if (num_joints < 1)
    throwInvalidArgument(kClass, "num_joints", ">= 1", std::to_string(num_joints));
  if (order < 1) throwInvalidArgument(kClass, "order", "K >= 1", std::to_string(order));
  if (rest_derivatives < 0 || rest_derivatives > order - 1) {
    throwInvalidArgument(kClass, "rest_derivatives",
                         "0 <= d <= order - 1 = " + std::to_string(order - 1),
                         std::to_string(rest_derivatives));
  }
  const int min_points = std::max(order, 2 * rest_derivatives + 2);
  if (num_control_points < min_points) {
    throwInvalidArgument(kClass, "num_control_points",
                         ">= max(order, 2 rest_derivatives + 2) = " + std::to_string(min_points),
                         std::to_string(num_control_points));
  }
  if (start_) {
    if (start_->size() != num_joints) {
      throwInvalidArgument(kClass, "start_posture", std::to_string(num_joints) + " values",
                           std::to_string(start_->size()));
    }
    for (Eigen::Index j = 0; j < start_->size(); ++j) {
      if (!std::isfinite((*start_)[j])) {
        throwInvalidArgument(
            kClass, "start_posture", "finite values",
            bspline::detail::numberText((*start_)[j]) + " at joint " + std::to_string(j));
      }
    }
  }
  free_per_joint_ = num_control_points - 2 * rest_derivatives - (start_ ? 1 : 0);

  std::vector<Eigen::Triplet<double>> entries;
  const int m = num_points_;
  for (int j = 0; j < num_joints_; ++j) {
    for (int i = 0; i < m; ++i) {
      const int x = decisionIndex(j, i);
      if (x >= 0) entries.emplace_back(j * m + i, x, 1.0);
    }
  }
  entries.emplace_back(num_joints_ * m, durationIndex(), 1.0);
  jacobian_.resize(num_joints_ * m + 1, size());
  jacobian_.setFromTriplets(entries.begin(), entries.end());
}

int RestParameterization::decisionIndex(int joint, int point) const {
  if (joint < 0 || joint >= num_joints_ || point < 0 || point >= num_points_) {
    bspline::detail::throwInvalidArgument(
        "sipline::RestParameterization::decisionIndex", "joint / point",
        "joint in [0, " + std::to_string(num_joints_) + "), point in [0, " +
            std::to_string(num_points_) + ")",
        std::to_string(joint) + " / " + std::to_string(point));
  }
  const int base = joint * free_per_joint_;
  const int d = rest_, m = num_points_;
  const int start_slots = start_ ? 0 : 1;
  if (point <= d) return start_ ? -1 : base;                  // the start group
  if (point >= m - 1 - d) return base + free_per_joint_ - 1;  // the end group
  return base + start_slots + (point - d - 1);                // interior
}

Eigen::MatrixXd RestParameterization::controlPoints(const Eigen::VectorXd& x) const {
  const char* fn = "sipline::RestParameterization::controlPoints";
  if (x.size() != size()) {
    bspline::detail::throwInvalidArgument(fn, "x", std::to_string(size()) + " entries",
                                          std::to_string(x.size()));
  }
  for (Eigen::Index k = 0; k < x.size(); ++k) {
    if (!std::isfinite(x[k])) {
      bspline::detail::throwInvalidArgument(
          fn, "x", "finite values",
          bspline::detail::numberText(x[k]) + " at index " + std::to_string(k));
    }
  }
  Eigen::MatrixXd p(num_joints_, num_points_);
  for (int j = 0; j < num_joints_; ++j) {
    for (int i = 0; i < num_points_; ++i) {
      const int k = decisionIndex(j, i);
      p(j, i) = k >= 0 ? x[k] : (*start_)[j];
    }
  }
  return p;
}

double RestParameterization::duration(const Eigen::VectorXd& x) const {
  if (x.size() != size()) {
    bspline::detail::throwInvalidArgument("sipline::RestParameterization::duration", "x",
                                          std::to_string(size()) + " entries",
                                          std::to_string(x.size()));
  }
  return x[durationIndex()];
}

Eigen::VectorXd RestParameterization::decisionVector(const Eigen::MatrixXd& control_points,
                                                     double duration) const {
  const char* fn = "sipline::RestParameterization::decisionVector";
  if (control_points.rows() != num_joints_ || control_points.cols() != num_points_) {
    bspline::detail::throwInvalidArgument(
        fn, "control_points", std::to_string(num_joints_) + " x " + std::to_string(num_points_),
        std::to_string(control_points.rows()) + " x " + std::to_string(control_points.cols()));
  }
  if (!control_points.allFinite()) {
    bspline::detail::throwInvalidArgument(fn, "control_points", "finite values",
                                          "a NaN or infinity");
  }
  if (!(duration > 0.0) || !std::isfinite(duration)) {
    bspline::detail::throwInvalidArgument(fn, "duration", "T > 0 and finite",
                                          bspline::detail::numberText(duration));
  }
  Eigen::VectorXd x = Eigen::VectorXd::Constant(size(), std::nan(""));
  for (int j = 0; j < num_joints_; ++j) {
    for (int i = 0; i < num_points_; ++i) {
      const double v = control_points(j, i);
      const int k = decisionIndex(j, i);
      const double expected = k >= 0 ? x[k] : (*start_)[j];
      if (k >= 0 && std::isnan(x[k])) {
        x[k] = v;
      } else if (v != expected) {
        bspline::detail::throwInvalidArgument(
            fn, "control_points",
            "the rest conditions (p_0 = ... = p_d, p_{m-1-d} = ... = p_{m-1}" +
                std::string(start_ ? ", p_0 = start posture" : "") +
                ") with d = " + std::to_string(rest_),
            "P(" + std::to_string(j) + ", " + std::to_string(i) + ") = " +
                bspline::detail::numberText(v) + " != " + bspline::detail::numberText(expected));
      }
    }
  }
  x[durationIndex()] = duration;
  return x;
}

Eigen::VectorXd RestParameterization::offset() const {
  Eigen::VectorXd c = Eigen::VectorXd::Zero(num_joints_ * num_points_ + 1);
  if (start_) {
    for (int j = 0; j < num_joints_; ++j) {
      for (int i = 0; i <= rest_; ++i) c[j * num_points_ + i] = (*start_)[j];
    }
  }
  return c;
}

}  // namespace sipline
