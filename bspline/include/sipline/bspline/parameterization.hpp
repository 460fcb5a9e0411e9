// sipline::RestParameterization — the optimiser's decision vector X (free control points of all
// joints, then the duration T) and its affine map to the full control-point matrix.
#pragma once

#include <optional>

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace sipline {

// Rest at both ends: the first d time derivatives of every joint vanish at t = 0 and t = T.
//
// For a clamped spline of order K, S^(k)(0) depends on p_0 .. p_k only, and, once
// p_0 = ... = p_{k-1}, S^(k)(0) = c_k (p_k - p_{k-1}) with
//     c_k = prod_{l=1..k} (K-l) / (u_{K+k-l} - u_k) > 0      for k <= K - 1 (u_k = 0 < u_K).
// Likewise at u = 1. Hence, exactly,
//
//     S'(0) = ... = S^(d)(0) = 0   <=>   p_0 = p_1 = ... = p_d,
//     S'(1) = ... = S^(d)(1) = 0   <=>   p_{m-1-d} = ... = p_{m-1},
//
// for any order K >= d + 1 (with d >= K the derivatives of order >= K vanish inside the spans
// anyway, so d is limited to K - 1). The default d = 2 is the paper's rest condition (zero
// velocity and acceleration): p_0 = p_1 = p_2 and p_{m-3} = p_{m-2} = p_{m-1}.
//
// Free parameters per joint, in this order: the start value p_0 (unless the start posture is
// fixed), the interior points p_{d+1} .. p_{m-2-d}, the end value p_{m-1}. X holds the joints one
// after another, then T as its last entry:
//
//     X = [joint 0's free values, joint 1's, ..., joint n-1's, T],   size n * freePerJoint() + 1.
//
// The map is affine and constant: [vec(P); T] = J X + c, with vec(P)_{j m + i} = P(j, i) (joint j,
// control point i) and c = 0 except the fixed start posture.
class RestParameterization {
 public:
  // n joints, m control points, spline order K, d rest derivatives at each end (0 <= d <= K - 1,
  // m >= max(K, 2 d + 2) so that the two end groups are disjoint); optionally the fixed start
  // posture (n values, finite): p_0 = ... = p_d = start. Else std::invalid_argument.
  RestParameterization(int num_joints, int num_control_points, int order, int rest_derivatives = 2,
                       std::optional<Eigen::VectorXd> start_posture = std::nullopt);

  int numJoints() const noexcept { return num_joints_; }
  int numControlPoints() const noexcept { return num_points_; }
  int order() const noexcept { return order_; }
  int restDerivatives() const noexcept { return rest_; }
  bool hasFixedStart() const noexcept { return start_.has_value(); }
  // Free values per joint: m - 2 d - 1 (fixed start) or m - 2 d.
  int freePerJoint() const noexcept { return free_per_joint_; }
  // Size of X: n * freePerJoint() + 1.
  int size() const noexcept { return num_joints_ * free_per_joint_ + 1; }
  // Index of T in X (the last entry).
  int durationIndex() const noexcept { return size() - 1; }

  // The X entry that control point (joint, point) equals, or -1 when it is the fixed start.
  int decisionIndex(int joint, int point) const;

  // n x m control points of X (size() entries, finite); else std::invalid_argument.
  Eigen::MatrixXd controlPoints(const Eigen::VectorXd& x) const;
  // T = X(size() - 1); X must have size() entries.
  double duration(const Eigen::VectorXd& x) const;
  // X of the control points P (n x m) and duration T. P must satisfy the rest conditions
  // exactly (and start at the fixed posture, if any); else std::invalid_argument.
  Eigen::VectorXd decisionVector(const Eigen::MatrixXd& control_points, double duration) const;

  // J = d[vec(P); T]/dX: (n m + 1) x size(), entries 0 or 1 (constant).
  const Eigen::SparseMatrix<double>& jacobian() const noexcept { return jacobian_; }
  // J as a dense matrix.
  Eigen::MatrixXd jacobianDense() const { return Eigen::MatrixXd(jacobian_); }
  // c of [vec(P); T] = J X + c (the fixed start posture, else 0).
  Eigen::VectorXd offset() const;

 private:
  int num_joints_, num_points_, order_, rest_, free_per_joint_;
  std::optional<Eigen::VectorXd> start_;
  Eigen::SparseMatrix<double> jacobian_;
};

}  // namespace sipline
