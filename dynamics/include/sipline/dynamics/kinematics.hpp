// Forward kinematics templated on Scalar: placements of every body and frame in the root frame,
// and body/frame velocities and accelerations.
#pragma once

#include <Eigen/Core>

#include "sipline/dynamics/data.hpp"
#include "sipline/dynamics/model.hpp"

namespace sipline {

// Body placements, velocities and accelerations for joint positions q [rad or m], velocities v
// and accelerations a (each of size model.nv(), of the Data's Scalar). With the root body fixed:
//   oM_i = oM_p * M_j * Rz(q_j)   (revolute; Tz(q_j) prismatic)        -> data.body_placements
//   w_i = Rz^T R^T w_p + z v_j,  v_i = Rz^T R^T (v_p + w_p x t)        -> data.body_velocities
//   w'_i, a_i as in rnea.hpp without gravity                           -> data.body_accelerations
// Velocities and accelerations are those of the body origin, in the body's own axes (the
// accelerations are classical: d/dt of the velocity of the moving origin). Frames: see
// updateFramePlacements, framePlacement, frameVelocity, frameAcceleration. Throws
// std::invalid_argument on wrong sizes.
template <class Scalar, class DerivedQ>
void forwardKinematics(const Model& model, Data<Scalar>& data,
                       const Eigen::MatrixBase<DerivedQ>& q);
template <class Scalar, class DerivedQ, class DerivedV>
void forwardKinematics(const Model& model, Data<Scalar>& data, const Eigen::MatrixBase<DerivedQ>& q,
                       const Eigen::MatrixBase<DerivedV>& v);
template <class Scalar, class DerivedQ, class DerivedV, class DerivedA>
void forwardKinematics(const Model& model, Data<Scalar>& data, const Eigen::MatrixBase<DerivedQ>& q,
                       const Eigen::MatrixBase<DerivedV>& v, const Eigen::MatrixBase<DerivedA>& a);

// forwardKinematics(model, data, q) with sin and cos of every tree joint's position given (size
// model.numTreeJoints(), = nq without mimic joints; entries of prismatic joints are ignored), e.g.
// those an rnea or rneaDerivative computed for the same q (data.workspace.sin_q / cos_q, or their
// .value for a Dual): saves one sin/cos pair per joint, the dearest operation for Taylor models.
// Precondition (not checked): they are sin and cos of q. Throws std::invalid_argument on wrong
// sizes.
template <class Scalar, class DerivedQ, class DerivedS, class DerivedC>
void forwardKinematicsWithSinCos(const Model& model, Data<Scalar>& data,
                                 const Eigen::MatrixBase<DerivedQ>& q,
                                 const Eigen::MatrixBase<DerivedS>& sin_q,
                                 const Eigen::MatrixBase<DerivedC>& cos_q);

// data.frame_placements[f] = placement of frame f in the root frame, for every frame, from the
// body placements of the last forwardKinematics.
template <class Scalar>
void updateFramePlacements(const Model& model, Data<Scalar>& data);

// Placement of frame `frame` (a model.frameIndex) in the root frame, from the body placements of
// the last forwardKinematics. Throws std::invalid_argument for an index out of range.
template <class Scalar>
Placement<Scalar> framePlacement(const Model& model, const Data<Scalar>& data, int frame);

// Velocity of frame `frame`: angular velocity [rad/s] and velocity of the frame's origin [m/s],
// both in the root frame's axes ("local world aligned"). Needs forwardKinematics with q, v.
template <class Scalar>
Motion<Scalar> frameVelocity(const Model& model, const Data<Scalar>& data, int frame);

// Acceleration of frame `frame`: angular acceleration [rad/s^2] and classical acceleration of the
// frame's origin [m/s^2] (gravity not included), in the root frame's axes. Needs
// forwardKinematics with q, v, a.
template <class Scalar>
Motion<Scalar> frameAcceleration(const Model& model, const Data<Scalar>& data, int frame);

namespace dynamics::detail {
// The algorithm proper: v and a may be null (placements only, or placements and velocities);
// with sincos_given, data.workspace.sin_q / cos_q already hold sin q and cos q.
template <class Scalar>
void forwardKinematicsImpl(const Model& model, Data<Scalar>& data,
                           const Eigen::Ref<const VectorX<Scalar>>& q,
                           const Eigen::Ref<const VectorX<Scalar>>* v,
                           const Eigen::Ref<const VectorX<Scalar>>* a, bool sincos_given = false);

extern template void forwardKinematicsImpl<double>(const Model&, Data<double>&,
                                                   const Eigen::Ref<const VectorX<double>>&,
                                                   const Eigen::Ref<const VectorX<double>>*,
                                                   const Eigen::Ref<const VectorX<double>>*, bool);
}  // namespace dynamics::detail

}  // namespace sipline

#include "sipline/dynamics/kinematics.hxx"
