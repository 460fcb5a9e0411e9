// Joint position, velocity and acceleration limits of a B-spline trajectory without sampling
// (paper, section II): bounds and linear inequalities on the control points and the duration.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "sipline/bspline/bspline.hpp"
#include "sipline/bspline/parameterization.hpp"

namespace sipline {

// Per-joint limits (n entries each; -inf / +inf: no limit). Units: rad (or m), per s, per s^2.
// Requires lower <= upper, no NaN.
struct TrajectoryLimits {
  Eigen::VectorXd position_lower, position_upper;
  Eigen::VectorXd velocity_lower, velocity_upper;
  Eigen::VectorXd acceleration_lower, acceleration_upper;

  // [q_lo, q_hi], |q'| <= v_max, |q''| <= a_max.
  static TrajectoryLimits symmetric(const Eigen::VectorXd& position_lower,
                                    const Eigen::VectorXd& position_upper,
                                    const Eigen::VectorXd& velocity_max,
                                    const Eigen::VectorXd& acceleration_max);
};

// D_d: the (m - d) x m matrix mapping one joint's control points p (m values) to the control
// points D_d p of its d-th derivative spline (in units per u^d; the time derivative's are
// D_d p / T^d). Level l (order K - l, knots u_l ..) has points
//     p^(l)_i = (K - l) (p^(l-1)_{i+1} - p^(l-1)_i) / (u_{i+K} - u_{i+l})   (0 for a zero gap),
// so D_d is the product of d such bidiagonal steps (D_1: rows (K-1)/(u_{i+K} - u_{i+1}) (e_{i+1} -
// e_i)). Needs 0 <= d <= K - 1 and valid knots (as for BSpline); else std::invalid_argument.
Eigen::MatrixXd derivativeOperator(int order, const Eigen::VectorXd& knots, int derivative_order);
Eigen::MatrixXd derivativeOperator(const BSpline& spline, int derivative_order);

// The limits of section II as constraints on the decision vector X of a RestParameterization.
//
// Position (convex hull, eq. 7): q_lo <= p_i <= q_hi for every control point implies
// q_lo <= q(t) <= q_hi for all t. These are box bounds on X (bounds()).
//
// Velocity and acceleration (eq. 8-10): q'(t) = sum_i r_i N_{i+1,K-1}(u) / T with r = D_1 p, and
// q''(t) = sum_i s_i N_{i+2,K-2}(u) / T^2 with s = D_2 p, so the convex hull of the derivative
// splines gives, multiplied by T^d > 0, the inequalities g(X) <= 0 (in position units):
//
//     velocity      g = (D_1 p)_i - v_hi T      <= 0,     g = v_lo T - (D_1 p)_i      <= 0,
//     acceleration  g = (D_2 p)_i - a_hi T^2    <= 0,     g = a_lo T^2 - (D_2 p)_i    <= 0,
//
// for every joint and i. The velocity rows are linear in (p, T); the acceleration rows are
// linear in p for fixed T and quadratic in T (dg/dT = -2 a_hi T, resp. 2 a_lo T), which keeps
// them polynomial and smooth for the optimiser (dividing by T^2 instead would make them
// rational). Gradients w.r.t. X: the D rows composed with the parameterisation's Jacobian, and
// the T column above. Rows that vanish identically (D rows on control points tied by the rest
// conditions, zero knot gaps) and hold for every T are dropped; the others are listed by rows().
// Orders K = 1 (no velocity rows) and K <= 2 (no acceleration rows) have constant derivative
// pieces; their jumps at knots are not constrained.
//
// Sufficient, not necessary (paper, "Optimality"): control points inside the limits imply the
// trajectory is inside, but not conversely (a spline can stay inside while some control point is
// outside), so the feasible set is slightly smaller than the true one, a gap that shrinks as the
// number of control points grows. kSufficientNotNecessary is true to say so in code.
class LimitConstraints {
 public:
  static constexpr bool kSufficientNotNecessary = true;

  // One inequality g <= 0: joint, derivative order (1 velocity, 2 acceleration), index i of the
  // derivative control point, and whether it is the upper limit.
  struct Row {
    int joint;
    int derivative;
    int index;
    bool upper;
  };

  // Spline order K and knots (as for BSpline), the parameterisation (same m and K) and the
  // limits (n = parameterization.numJoints() entries each; lower <= upper; no NaN; a fixed start
  // posture must lie within the position limits). Else std::invalid_argument.
  LimitConstraints(int order, const Eigen::VectorXd& knots,
                   const RestParameterization& parameterization, const TrajectoryLimits& limits);

  // Number of rows of g.
  int size() const noexcept { return static_cast<int>(rows_.size()); }
  const std::vector<Row>& rows() const noexcept { return rows_; }

  // Box bounds on X: position limits on every free control point, [duration_lower,
  // duration_upper] (s, 0 < lower <= upper) on T.
  void bounds(double duration_lower, double duration_upper, Eigen::VectorXd* lower,
              Eigen::VectorXd* upper) const;

  // g(X) (size() values, position units) and, if jacobian != nullptr, dg/dX (size() x X.size()).
  // X has parameterization.size() entries with T > 0; else std::invalid_argument.
  Eigen::VectorXd evaluate(const Eigen::VectorXd& x, Eigen::MatrixXd* jacobian = nullptr) const;

 private:
  struct Linear {
    Eigen::VectorXd a;  // coefficients over X (T entry 0)
    double c;           // constant (fixed start posture)
    double limit;       // v or a limit value
    double sign;        // +1 upper: a.X + c - limit T^d; -1 lower: limit T^d - (a.X + c)
    int power;          // d
  };
  RestParameterization param_;
  Eigen::VectorXd q_lo_, q_hi_;
  std::vector<Row> rows_;
  std::vector<Linear> linear_;
};

}  // namespace sipline
