// Inverse dynamics by the recursive Newton-Euler algorithm, templated on Scalar: joint torques and
// the wrench the ground exerts on the root (support) body — the paper's eq. 23,
//   [tau; F] = M(q) q'' + H(q, q'),
// with the root body fixed to the ground (a bilateral contact) and gravity included. Also its
// exact time derivative through sipline::Dual (maximum-variation constraints on dtau/dt).
#pragma once

#include <Eigen/Core>
#include <span>
#include <type_traits>

#include "sipline/dynamics/data.hpp"
#include "sipline/dynamics/dual.hpp"
#include "sipline/dynamics/model.hpp"

namespace sipline {

// A wrench the environment exerts on the robot at a model frame (a contact other than the root
// body's): force [N] and moment [N m] about the frame's origin, in the frame's axes. The frame is
// fixed to its body, so the change to body axes is a constant map (no product of Scalars). Any
// body may carry one, the root body included; several may act on one body.
template <class Scalar>
struct ExternalWrench {
  int frame = -1;  // index in model.frames()
  Force<Scalar> wrench;
};

// Recursive Newton-Euler with a fixed root body (Luh-Walker-Paul form, body axes).
//
// Forward pass, for body i moved by joint j about/along the z axis of its frame, from its parent
// p through the constant joint placement (R, t) and the joint motion Rz(q) (revolute):
//   w_i  = Rz^T R^T w_p + z q'
//   w'_i = Rz^T R^T w'_p + w_i x z q' + z q''
//   a_i  = Rz^T R^T (a_p + w'_p x t + w_p x (w_p x t))          (classical acceleration of the
//                                                                  origin of body i)
// starting from the root at rest with a_0 = -g, so that gravity acts on every body. For a
// prismatic joint R^T alone rotates and a_i gains w'_i x z q + w_i x (w_i x z q) + 2 w_i x z q'
// + z q''. Each body's Newton-Euler equations at its origin, with mass m, centre of mass c and
// rotational inertia I_c about c:
//   F_i = m (a_i + w'_i x c + w_i x (w_i x c))
//   N_i = I_c w'_i + w_i x (I_c w_i) + c x F_i
// Backward pass: f_i = F_i + sum over children k of X_k f_k (the wrench from the parent on body
// i), tau_j = z . n_i (revolute) or z . f_i (prismatic), and the root's total is the wrench from
// the ground. Mimic joints (q_m = c q_k + d) run the passes on the tree joints' values; the
// generalized force of coordinate k is then tau_k + sum_m c_m tau_m (virtual work).
//
// Cost with Scalar = TaylorModel: one sin/cos pair per revolute joint and about 25
// Scalar x Scalar products per joint (733 for hrp2_like's 30): 4 per rotation Rz(q) of
// w, w', a forward and f, n backward, 2 Coriolis terms, and at most 6 products w_a w_b of the
// angular velocity, formed once per body (only those the model's constants read), in which
// w x (w x r) and w x (I w) are linear with constant coefficients. Every constant (placements,
// inertias) enters as double x Scalar products, zeros skipped and +-1 as additions.
//
// Inputs q [rad or m], v = q' [rad/s or m/s], a = q'' [rad/s^2 or m/s^2], each of size
// model.nv() and of the Data's Scalar, indexed by joint (model.joints()). Fills data.tau
// (size nv, N m or N; generalized forces with mimic joints), data.tree_tau (every tree joint's
// own torque) and data.root_wrench (force [N] and moment [N m] the ground exerts on the
// root body, in the root frame's axes, about its origin: for a model rooted at a sole frame, the
// contact wrench at the sole) and returns data.tau. Throws std::invalid_argument on wrong sizes.
template <class Scalar, class DerivedQ, class DerivedV, class DerivedA>
const VectorX<Scalar>& rnea(const Model& model, Data<Scalar>& data,
                            const Eigen::MatrixBase<DerivedQ>& q,
                            const Eigen::MatrixBase<DerivedV>& v,
                            const Eigen::MatrixBase<DerivedA>& a);

// rnea with external wrenches (several contacts): each is subtracted from its body's
// Newton-Euler wrench before the backward pass, as the body's equation of motion says
// (m a = f_parent + f_external + m g), so the torques are those that produce the motion with
// the external wrenches acting, and data.root_wrench is what remains for the root's contact:
//   root_wrench + sum_e X_e^* wrench_e = (rate of change of the momentum about the root
//   origin) - (gravity's wrench),   X_e^*: frame e's wrench to the root frame.
// Cost per wrench: constant 3x3 maps only (at most 36 double x Scalar products). Throws
// std::invalid_argument on wrong sizes or a frame index out of range.
template <class Scalar, class DerivedQ, class DerivedV, class DerivedA>
const VectorX<Scalar>& rnea(const Model& model, Data<Scalar>& data,
                            const Eigen::MatrixBase<DerivedQ>& q,
                            const Eigen::MatrixBase<DerivedV>& v,
                            const Eigen::MatrixBase<DerivedA>& a,
                            std::type_identity_t<std::span<const ExternalWrench<Scalar>>> external);

// Torques, root wrench and their time derivatives along a trajectory.
template <class Scalar>
struct TorqueDerivative {
  VectorX<Scalar> tau;        // [N m or N]
  VectorX<Scalar> tau_dot;    // d tau / dt [N m/s or N/s]
  Force<Scalar> root_wrench;  // as Data::root_wrench
  Force<Scalar> root_wrench_dot;
  // As Data::tree_tau, and its derivative: filled only for a model with mimic joints (otherwise
  // empty: tau is the tree joints' torque).
  VectorX<Scalar> tree_tau;
  VectorX<Scalar> tree_tau_dot;
};

// rnea and its exact time derivative for q(t) with q' = v, q'' = a and q''' = jerk at one
// instant (all size nv, of type Scalar): runs rnea on Dual<Scalar> with q = (q, v), v = (v, a),
// a = (a, jerk). `data` is a Data<Dual<Scalar>> of this model (its tau and root_wrench hold the
// dual results afterwards). Throws std::invalid_argument on wrong sizes.
template <class Scalar, class DerivedQ, class DerivedV, class DerivedA, class DerivedJ>
TorqueDerivative<Scalar> rneaDerivative(const Model& model, Data<Dual<Scalar>>& data,
                                        const Eigen::MatrixBase<DerivedQ>& q,
                                        const Eigen::MatrixBase<DerivedV>& v,
                                        const Eigen::MatrixBase<DerivedA>& a,
                                        const Eigen::MatrixBase<DerivedJ>& jerk);

// rneaDerivative with external wrenches along the trajectory: each wrench as a Dual, its value
// the wrench and its tangent the wrench's time derivative (in the frame's axes: the frame is
// fixed to its body). The derivatives of torques and root wrench then include the wrenches'
// rates. Throws std::invalid_argument on wrong sizes or a frame index out of range.
template <class Scalar, class DerivedQ, class DerivedV, class DerivedA, class DerivedJ>
TorqueDerivative<Scalar> rneaDerivative(
    const Model& model, Data<Dual<Scalar>>& data, const Eigen::MatrixBase<DerivedQ>& q,
    const Eigen::MatrixBase<DerivedV>& v, const Eigen::MatrixBase<DerivedA>& a,
    const Eigen::MatrixBase<DerivedJ>& jerk,
    std::type_identity_t<std::span<const ExternalWrench<Dual<Scalar>>>> external);

namespace dynamics::detail {
// The algorithm proper, on Scalar vectors (explicitly instantiated for double in src/).
// `external`: the wrenches of rnea's second form (frames already checked).
template <class Scalar>
void rneaImpl(const Model& model, Data<Scalar>& data, const Eigen::Ref<const VectorX<Scalar>>& q,
              const Eigen::Ref<const VectorX<Scalar>>& v,
              const Eigen::Ref<const VectorX<Scalar>>& a,
              std::span<const ExternalWrench<Scalar>> external = {});

extern template void rneaImpl<double>(const Model&, Data<double>&,
                                      const Eigen::Ref<const VectorX<double>>&,
                                      const Eigen::Ref<const VectorX<double>>&,
                                      const Eigen::Ref<const VectorX<double>>&,
                                      std::span<const ExternalWrench<double>>);
}  // namespace dynamics::detail

}  // namespace sipline

#include "sipline/dynamics/rnea.hxx"
