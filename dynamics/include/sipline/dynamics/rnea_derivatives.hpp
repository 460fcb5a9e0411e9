// Analytic derivatives of inverse dynamics and of frame kinematics, templated on Scalar:
//   d tau / d q,  d tau / d q',  d tau / d q'' (= M(q), the joint-space mass matrix),
// the same for the wrench the ground exerts on the root (support) body, and the Jacobians of frame
// placements and velocities — by the recursive derivative algorithm of Carpentier & Mansard
// ("Analytical derivatives of rigid body dynamics algorithms", RSS 2018): one forward and one
// backward pass over the tree, in spatial algebra expressed in the root frame.
//
// Derivation (root-frame spatial vectors at the root origin; a motion is (v, w): the velocity of
// the body point passing through the origin and the angular velocity; a force is (f, n): the
// force and the moment about the origin; the pairing m . F = v . f + w . n is a dot product).
// For tree joint j moving body j + 1 from its parent lambda(j), with S_j its axis (a unit twist:
// (p x z, z) revolute about the axis z through p, (z, 0) prismatic):
//   v_j = v_lambda + S_j q'_j,   a_j = a_lambda + S_j q''_j + v_j x S_j q'_j,   a_0 = (-g, 0),
//   f_j = I_j a_j + v_j x* I_j v_j,   F_j = f_j + sum over the children,   tau_j = S_j . F_j.
// A change of q_j rotates the subtree of j about S_j: every root-frame quantity X of a body in
// the subtree varies by the rotation action S_j x X plus an intrinsic part, which the wrench's
// equivariance (S x m . F + m . S x* F = 0) cancels against the rotation of S. What remains, with
//   psi_j   = v_lambda x S_j                          (d v / d q_j, intrinsic)
//   alpha_j = a_lambda x S_j + v_lambda x psi_j       (d a / d q_j, intrinsic)
//   B_k     = v_k x* I_k - I_k (v_k x) + (h_k)x*      (h_k = I_k v_k;  (h)x* psi = psi x* h)
// and the composites Ic_i, Bc_i, F_i summed over the subtree of i:
//   d F_j / d q_j   = S_j x* F_j + Ic_j alpha_j + Bc_j psi_j
//   d F_j / d q'_j  = Ic_j (2 psi_j) + Bc_j S_j
//   d F_j / d q''_j = Ic_j S_j
//   d tau_i / d x_j = S_i . d F_j / d x_j                     i an ancestor of j (or j itself)
//   d tau_i / d q_j = (Ic_i S_i) . alpha_j + (Bc_i^T S_i) . psi_j,   i a descendant of j
//   (q'_j: alpha -> 2 psi, psi -> S;   q''_j: (Ic_i S_i) . S_j)
// and zero between unrelated joints; the root wrench is the sum of all, so d F_0 / d x_j is
// d F_j / d x_j. Mimic joints: the passes run on the tree joints (q_tree = E q + d, E holding
// the multipliers), then d tau / d x = E^T (d tau_tree / d x_tree) E and d F_0 / d x = (...) E.
//
// The Scalar is any of rnea's (double, ceres::Jet, Interval, TaylorModel<N>, Dual<...>): run on
// Dual<S> with q = (q, q'), v = (q', q''), a = (q'', q''') the tangents are the exact time
// derivatives of the matrices, e.g. for d(dtau/dt)/d q. Nothing branches on a value.
#pragma once

#include <Eigen/Core>
#include <span>
#include <type_traits>
#include <vector>

#include "sipline/dynamics/model.hpp"
#include "sipline/dynamics/rnea.hpp"
#include "sipline/dynamics/spatial.hpp"

namespace sipline {

template <class S>
using Vector6 = Eigen::Matrix<S, 6, 1>;
template <class S>
using Matrix6 = Eigen::Matrix<S, 6, 6>;
template <class S>
using Matrix6X = Eigen::Matrix<S, 6, Eigen::Dynamic>;
template <class S>
using MatrixX = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>;

namespace dynamics::detail {

// A spatial inertia in the root frame about the root origin ((linear, angular) order), by its
// independent entries:
//   I = [[m 1, -[c]x], [[c]x, J]],
// m the mass, c = m times the centre of mass (the first moment of mass), J the rotational inertia
// about the origin (symmetric). Composite inertias are sums of these; the 6 x 6 products cost 21
// Scalar products instead of 36.
template <class Scalar>
struct RootInertia {
  double mass = 0.0;
  Vector3<Scalar> first_moment;
  Scalar xx, yy, zz, xy, xz, yz;  // J
};

// B = v x* I - I (v x) + (h)x*, h = I v (B_k of the derivation above), by its non-zero blocks: its
// left half vanishes and the upper right is -2 [p]x for p the linear part of h (the linear
// momentum; the block algebra at setInertiaChange in rnea_derivatives.hxx), so
//   B = [[0, -[two_momentum]x], [0, angular]].
// Composites are sums.
template <class Scalar>
struct InertiaChange {
  Vector3<Scalar> two_momentum;  // 2 p
  Matrix3<Scalar> angular;
};

// A cheap Scalar (kCheapScalar: plain floating point R, or Dual<R>) as its real parts, for the
// kernels that run on plain arrays of R (vectorisable loops): the value and, for a Dual, the
// tangent. For other Scalars only Real is used (as the element type of empty buffers).
template <class S>
struct CheapParts {
  using Real = S;
  static constexpr bool kTangent = false;
  static const Real& value(const S& x) { return x; }
  static Real tangent(const S& /*x*/) { return Real(0); }
  static S make(const Real& value, const Real& /*tangent*/) { return value; }
};
template <class T>
struct CheapParts<Dual<T>> {
  using Real = T;
  static constexpr bool kTangent = true;
  static const Real& value(const Dual<T>& x) { return x.value; }
  static const Real& tangent(const Dual<T>& x) { return x.tangent; }
  static Dual<T> make(const Real& value, const Real& tangent) { return Dual<T>(value, tangent); }
};

}  // namespace dynamics::detail

// Results and workspace of rneaDerivatives / kinematicsDerivatives for one Model (sizes fixed at
// construction: n = model.nv(), t = model.numTreeJoints(), b = model.numBodies()). Build once per
// model and Scalar, reuse for every call; one per thread. Every root-frame 6-vector is ordered
// (linear, angular).
template <class Scalar>
struct DerivativeData {
  explicit DerivativeData(const Model& model);

  // rneaDerivatives: the generalized forces and the root wrench (as rnea's data.tau and
  // data.root_wrench, for the same q, v, a), and their partial derivatives, n x n:
  // dtau_dq(i, j) = d tau_i / d q_j, and so on; dtau_da is the mass matrix (symmetric).
  VectorX<Scalar> tau;
  Force<Scalar> root_wrench;
  MatrixX<Scalar> dtau_dq, dtau_dv, dtau_da;
  // rneaDerivatives: the tree joints' own torques (rnea's data.tree_tau, = tau without mimic
  // joints) and, for a model with mimic joints only (otherwise empty: they would be dtau_*),
  // their derivatives w.r.t. the generalized coordinates, t x n (for mimic joints' effort limits).
  VectorX<Scalar> tree_tau;
  MatrixX<Scalar> dtree_tau_dq, dtree_tau_dv, dtree_tau_da;
  // rneaDerivatives: derivatives of the root wrench, 6 x n: rows 0-2 the force [N], 3-5 the
  // moment about the root origin [N m], in root axes (Data::root_wrench's convention).
  Matrix6X<Scalar> dwrench_dq, dwrench_dv, dwrench_da;

  // Both: placement of every body in the root frame (as forwardKinematics'), size b.
  std::vector<Placement<Scalar>> body_placements;

  // ---- workspace (contents unspecified between calls; the frame functions read it) ----
  struct Workspace {
    VectorX<Scalar> tree_q, tree_v, tree_a;     // per tree joint
    std::vector<Vector6<Scalar>> axis;          // S_j, root frame, per tree joint
    std::vector<Vector6<Scalar>> psi, alpha;    // per tree joint
    std::vector<Vector6<Scalar>> velocity;      // v_b, per body (root: 0)
    std::vector<Vector6<Scalar>> acceleration;  // a_b with -g at the root, per body
    std::vector<Vector6<Scalar>> force;         // f_b, then the composite F_b, per body
    std::vector<dynamics::detail::RootInertia<Scalar>> inertia;           // I_b, then Ic_b
    std::vector<dynamics::detail::InertiaChange<Scalar>> inertia_change;  // B_b, then Bc_b
    MatrixX<Scalar> tree_dq, tree_dv, tree_da;   // t x t, tree joints (mimic joints only)
    Matrix6X<Scalar> tree_wq, tree_wv, tree_wa;  // 6 x t (mimic joints only)
    // The entries (column-major indices) of the t x t tree-joint matrices that no pass writes:
    // the pairs of joints neither of which is an ancestor of the other (always zero), for the
    // tree whose joints' parent bodies are unrelated_parents.
    std::vector<int> unrelated;
    std::vector<int> unrelated_parents;
    // Per tree joint k, for a tree in depth-first pre-order (the Model's order): its subtree is
    // the tree joints [k, subtree_end[k]); empty for another order.
    std::vector<int> subtree_end;
    // Cheap Scalars (kCheapScalar): the per-joint columns of the backward pass by component,
    // value and tangent apart (component c of joint j at c t + j), for the ancestor-pair loops.
    std::vector<typename dynamics::detail::CheapParts<Scalar>::Real> column_value, column_tangent;
    bool have_velocity = false;
  } workspace;

  int num_joints = 0;
  int num_tree_joints = 0;
  int num_bodies = 0;
  int num_frames = 0;
};

// Fills every member of `data` (see DerivativeData) for joint positions q, velocities v and
// accelerations a (size model.nv(), of the Data's Scalar). Cost: O(t d) for a tree of depth d,
// plus 6 x 6 products per body. Throws std::invalid_argument on wrong sizes or a DerivativeData
// of another model's shape.
template <class Scalar, class DerivedQ, class DerivedV, class DerivedA>
void rneaDerivatives(const Model& model, DerivativeData<Scalar>& data,
                     const Eigen::MatrixBase<DerivedQ>& q, const Eigen::MatrixBase<DerivedV>& v,
                     const Eigen::MatrixBase<DerivedA>& a);

// The same with external wrenches acting on the robot (rnea's second form, rnea.hpp: each in
// its frame's axes about its origin, held constant): tau, the root wrench and every derivative
// above are those of rnea with these wrenches. A wrench fixed to its body varies with q only by
// its body's rotation, so it enters as part of the body's wrench f_b (and the composites F_j):
// the S_j x* F_j term carries its d/dq, it has no intrinsic part. The derivatives w.r.t. the
// wrench (f, n) itself are -J^T (R f, R n) for tau (frameJacobian and R of the frame) and
// -(R f, R n + p x R f) for the root wrench. On Dual<S> with the wrenches' time derivatives as
// tangents, the tangents are again the exact time derivatives. Throws as rneaDerivatives, and
// std::invalid_argument for a frame index out of range.
template <class Scalar, class DerivedQ, class DerivedV, class DerivedA>
void rneaDerivatives(const Model& model, DerivativeData<Scalar>& data,
                     const Eigen::MatrixBase<DerivedQ>& q, const Eigen::MatrixBase<DerivedV>& v,
                     const Eigen::MatrixBase<DerivedA>& a,
                     std::type_identity_t<std::span<const ExternalWrench<Scalar>>> external);

// The kinematic part only (body placements, joint axes and, with v, body velocities), for the
// frame functions below without the dynamics. Throws as rneaDerivatives.
template <class Scalar, class DerivedQ>
void kinematicsDerivatives(const Model& model, DerivativeData<Scalar>& data,
                           const Eigen::MatrixBase<DerivedQ>& q);
template <class Scalar, class DerivedQ, class DerivedV>
void kinematicsDerivatives(const Model& model, DerivativeData<Scalar>& data,
                           const Eigen::MatrixBase<DerivedQ>& q,
                           const Eigen::MatrixBase<DerivedV>& v);

// The frame functions read the last rneaDerivatives or kinematicsDerivatives call; they throw
// std::invalid_argument for a frame index out of range, and the velocity ones when that call had
// no v. Rows are root-frame axes.

// Jacobian of frame `frame`, 6 x n: rows 0-2 d p / d q (p the frame origin in the root frame),
// rows 3-5 the angular part: d R / d q_k = [J_w(:, k)]x R for the frame's rotation R. The frame
// velocity is J v (frameVelocity's linear and angular parts, "local world aligned").
template <class Scalar>
Matrix6X<Scalar> frameJacobian(const Model& model, const DerivativeData<Scalar>& data, int frame);

// d R(r, c) / d q_k of the frame's rotation in the root frame, 9 x n, row 3 r + c.
template <class Scalar>
Eigen::Matrix<Scalar, 9, Eigen::Dynamic> frameRotationJacobian(const Model& model,
                                                               const DerivativeData<Scalar>& data,
                                                               int frame);

// d J / d t along the motion (needs v): the frame acceleration is J a + (dJ/dt) v.
template <class Scalar>
Matrix6X<Scalar> frameJacobianTimeVariation(const Model& model, const DerivativeData<Scalar>& data,
                                            int frame);

// Partial derivatives of the frame velocity (linear velocity of the origin, angular velocity, in
// root axes; rows as frameJacobian) w.r.t. q (returned, 6 x n) — w.r.t. v it is frameJacobian.
template <class Scalar>
Matrix6X<Scalar> frameVelocityDerivative(const Model& model, const DerivativeData<Scalar>& data,
                                         int frame);

extern template struct DerivativeData<double>;

namespace dynamics::detail {
template <class Scalar>
void derivativesForwardPass(const Model& model, DerivativeData<Scalar>& data,
                            const Eigen::Ref<const VectorX<Scalar>>& q,
                            const Eigen::Ref<const VectorX<Scalar>>* v,
                            const Eigen::Ref<const VectorX<Scalar>>* a);
template <class Scalar>
void derivativesBackwardPass(const Model& model, DerivativeData<Scalar>& data);

extern template void derivativesForwardPass<double>(const Model&, DerivativeData<double>&,
                                                    const Eigen::Ref<const VectorX<double>>&,
                                                    const Eigen::Ref<const VectorX<double>>*,
                                                    const Eigen::Ref<const VectorX<double>>*);
extern template void derivativesBackwardPass<double>(const Model&, DerivativeData<double>&);
}  // namespace dynamics::detail

}  // namespace sipline

#include "sipline/dynamics/rnea_derivatives.hxx"
