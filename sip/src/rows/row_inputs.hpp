// What a row family reads (private to sip): the quantities of one evaluation that every row's
// expression is a function of (RowInputs, on any scalar), and at one Chebyshev node of the
// analytic Jacobian their values and derivatives (NodeValues) with the row's outputs (NodeRow).
// The family files (rows/*.hpp) define, per row type, a struct with
//   template <class S> static S value(const Row&, const RowInputs<S>&);
//   static void node(const Row&, const NodeValues&, NodeRow&);       // value and derivative
//   static void support(const Row&, SupportMarks&);                   // the joints it reads
// and rows/rows.hpp maps a RowType to its struct (visitRowType), the one switch over RowType.
#pragma once

#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sipline/dynamics.hpp"
#include "sipline/dynamics/rnea_derivatives.hpp"
#include "sipline/sip/problem.hpp"
#include "util/bad_enumerator.hpp"

namespace sipline::sip::detail {

// The contact spline (Problem::contactSpline) where the joints' inputs are: its rows' values and
// time derivatives, and which contacts are in their phase there (a contact outside its phase
// exerts no wrench and its rows are not evaluated: they read 0). Empty without extra contacts.
template <class S>
struct ContactInputs {
  std::vector<char> active;  // per Problem::contacts()
  VectorX<S> value, rate;    // per row of Problem::contactControlPoints()
};

// One evaluation's quantities (at an instant, over a time box or as Taylor models).
template <class S>
struct RowInputs {
  const Problem& problem;
  const VectorX<S>& v;         // joint velocities q' [rad/s, m/s]
  const VectorX<S>& tau;       // joint torques (Model::joints())
  const VectorX<S>& tau_dot;   // d tau / dt (empty unless Problem::needsTorqueDerivative())
  const VectorX<S>& tree_tau;  // every tree joint's own torque (models with mimic joints)
  // The ground wrench at the sole frame in sole axes, F = R^T f, M = R^T (n - p x f) (set when
  // the problem has a root contact).
  const Vector3<S>& force;
  const Vector3<S>& moment;
  const std::vector<Placement<S>>& placements;  // frame placements in the root frame
  const ContactInputs<S>& contacts;
};

using RowMajorXd = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using RowMajor6Xd = Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::RowMajor>;

// An extra contact in its phase at one node: its envelope s and s' = ds/dt, its free wrench w^
// and w^' = dw^/dt (ContactInputs, `components` entries), and the first of its node input
// columns: w^ (components), then w^' (components), then s'. Its wrench on the robot is w = s w^,
// with w' = s' w^ + s w^'. A free base's support (docs/method.md, section 7, "A free base") has
// its wrench derived from the dynamics instead: w^ is that wrench as its rows read it, s its
// share factor, `derived` d w^ / d(node columns) (6 x columns), and sigma, sigma' its transfer
// ramp when it has one.
struct NodeContact {
  const ExtraContact* contact = nullptr;
  double s = 0.0, s_rate = 0.0;
  Eigen::VectorXd w, w_rate;
  int column = 0;
  const RowMajor6Xd* derived = nullptr;
  double sigma = 0.0, sigma_rate = 0.0;
};

// d += coef * d w^_k / d(node columns): the contact's input column k, or a derived wrench's row.
inline void addWrenchDerivative(const NodeContact& nc, int k, double coef,
                                Eigen::Ref<Eigen::RowVectorXd> d) {
  if (nc.derived != nullptr) {
    d += coef * nc.derived->row(k);
  } else {
    d(nc.column + k) += coef;
  }
}

// Frame placements and their Jacobians w.r.t. q at one node, each computed once when first asked
// (the buffers live in the caller's per-thread workspace).
class NodeFrames {
 public:
  NodeFrames(const Model& model, const DerivativeData<double>& kin,
             std::vector<Matrix6X<double>>& jacobian,
             std::vector<Eigen::Matrix<double, 9, Eigen::Dynamic>>& rotation_jacobian,
             std::vector<char>& have_jacobian, std::vector<char>& have_rotation_jacobian)
      : model_(model),
        kin_(kin),
        jacobian_(jacobian),
        rotation_jacobian_(rotation_jacobian),
        have_jacobian_(have_jacobian),
        have_rotation_jacobian_(have_rotation_jacobian) {}

  Placement<double> pose(int frame) const {
    const Frame& fr = model_.frames()[static_cast<std::size_t>(frame)];
    return kin_.body_placements[fr.body] * fr.placement;
  }
  // d (p, w) / d q of the frame (6 x n: linear rows, then angular, in the root frame).
  const Matrix6X<double>& jacobian(int frame) const {
    const auto i = static_cast<std::size_t>(frame);
    if (have_jacobian_[i] == 0) {
      jacobian_[i] = frameJacobian(model_, kin_, frame);
      have_jacobian_[i] = 1;
    }
    return jacobian_[i];
  }
  // d vec(R) / d q of the frame's rotation (9 x n, row 3a + b for R_ab).
  const Eigen::Matrix<double, 9, Eigen::Dynamic>& rotationJacobian(int frame) const {
    const auto i = static_cast<std::size_t>(frame);
    if (have_rotation_jacobian_[i] == 0) {
      rotation_jacobian_[i] = frameRotationJacobian(model_, kin_, frame);
      have_rotation_jacobian_[i] = 1;
    }
    return rotation_jacobian_[i];
  }
  // g^T d c / d q for the point c = p + R c_local of a frame (r = R c_local): the point moves by
  // J_lin + w x r, so g . (J_lin dq + (J_ang dq) x r) = g^T J_lin + (r x g)^T J_ang.
  Eigen::RowVectorXd pointGradient(int frame, const Eigen::Vector3d& r,
                                   const Eigen::Vector3d& g) const {
    const Matrix6X<double>& j = jacobian(frame);
    return g.transpose() * j.topRows<3>() + r.cross(g).transpose() * j.bottomRows<3>();
  }

 private:
  const Model& model_;
  const DerivativeData<double>& kin_;
  std::vector<Matrix6X<double>>& jacobian_;
  std::vector<Eigen::Matrix<double, 9, Eigen::Dynamic>>& rotation_jacobian_;
  std::vector<char>& have_jacobian_;
  std::vector<char>& have_rotation_jacobian_;
};

// The values and derivatives at one node w.r.t. x = (q, q', q'', q''') (column d n + j for
// x_d[j]) and the extra contacts' inputs (NodeContact::column).
struct NodeValues {
  const Problem& problem;
  int joints;                               // n
  const std::array<Eigen::VectorXd, 4>& x;  // (q, q', q'', q''') at the node
  const Eigen::VectorXd& tau;
  const Eigen::VectorXd& tau_dot;
  const Eigen::VectorXd& tree_tau;
  const RowMajorXd& dtau;
  const RowMajorXd& dtau_dot;
  const RowMajorXd& dtree_tau;
  const Eigen::Matrix<double, 6, 1>& sole_wrench;  // (F, M) at the sole frame, in sole axes
  const RowMajor6Xd& dsole_wrench;
  const NodeFrames& frames;
  const std::vector<NodeContact>& contacts;  // the extra contacts in their phase
  // The node contact of Problem::contacts()[index], or nullptr outside its phase.
  const NodeContact* contact(int index) const {
    for (const NodeContact& k : contacts) {
      if (k.contact->index == index) return &k;
    }
    return nullptr;
  }
};

// A row's outputs at a node: its value, and its derivatives either as a pointer to a row of
// derivatives the node already holds (`line`, e.g. a joint's dtau) or written into `d` (a row of
// the caller's matrix, all of whose entries the family sets).
struct NodeRow {
  double& value;
  Eigen::Ref<Eigen::RowVectorXd> d;
  const double*& line;
};

// The joints whose (q, q', q'', q''') a row can depend on (the analytic Jacobian skips the
// others' columns, exact zeros): a family marks a joint's branch (its ancestors, itself and its
// descendants: a torque), a body's ancestors (a frame's pose), everything (the root wrench), or
// nothing (an extra contact's own wrench rows).
class SupportMarks {
 public:
  SupportMarks(const Problem& problem, std::vector<char>& mark)
      : problem_(problem), model_(problem.model()), mark_(mark) {}
  const Problem& problem() const { return problem_; }
  // The joints moving `body` and its ancestors.
  void ancestors(int body) {
    const std::vector<Joint>& tree = model_.treeJoints();
    for (int b = body; b > 0; b = tree[static_cast<std::size_t>(b - 1)].parent_body) {
      mark_[static_cast<std::size_t>(b - 1)] = 1;
    }
  }
  void frameAncestors(int frame) {
    ancestors(model_.frames()[static_cast<std::size_t>(frame)].body);
  }
  // Joint j's ancestors, itself and its descendants.
  void branch(int joint) {
    const std::vector<Joint>& tree = model_.treeJoints();
    ancestors(joint + 1);
    for (std::size_t k = static_cast<std::size_t>(joint) + 1; k < mark_.size(); ++k) {
      for (int b = static_cast<int>(k) + 1; b > 0;
           b = tree[static_cast<std::size_t>(b - 1)].parent_body) {
        if (b == joint + 1) mark_[k] = 1;
      }
    }
  }
  void all() { mark_.assign(mark_.size(), 1); }

 private:
  const Problem& problem_;
  const Model& model_;
  std::vector<char>& mark_;
};

}  // namespace sipline::sip::detail
