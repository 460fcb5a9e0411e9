// Centre of mass and centroidal momentum, templated on Scalar.
#pragma once

#include <Eigen/Core>

#include "sipline/dynamics/data.hpp"
#include "sipline/dynamics/model.hpp"

namespace sipline {

// Centre of mass of the whole tree in the root frame [m]:
//   c = sum_i m_i (o_t_i + oR_i c_i) / M,   M = model.totalMass(),
// and with v (and a) its velocity [m/s] (and acceleration [m/s^2], gravity not included):
//   c' = sum_i m_i oR_i (v_i + w_i x c_i) / M,  c'' = sum_i m_i oR_i (a_i + w'_i x c_i
//        + w_i x (w_i x c_i)) / M.
// Runs forwardKinematics with the same arguments, fills data.com (and data.com_velocity,
// data.com_acceleration) and returns data.com. Throws std::invalid_argument on wrong sizes or a
// massless model.
template <class Scalar, class DerivedQ>
const Vector3<Scalar>& centerOfMass(const Model& model, Data<Scalar>& data,
                                    const Eigen::MatrixBase<DerivedQ>& q);
template <class Scalar, class DerivedQ, class DerivedV>
const Vector3<Scalar>& centerOfMass(const Model& model, Data<Scalar>& data,
                                    const Eigen::MatrixBase<DerivedQ>& q,
                                    const Eigen::MatrixBase<DerivedV>& v);
template <class Scalar, class DerivedQ, class DerivedV, class DerivedA>
const Vector3<Scalar>& centerOfMass(const Model& model, Data<Scalar>& data,
                                    const Eigen::MatrixBase<DerivedQ>& q,
                                    const Eigen::MatrixBase<DerivedV>& v,
                                    const Eigen::MatrixBase<DerivedA>& a);

// Centroidal momentum in the root frame's axes: linear momentum M c' [kg m/s] and angular
// momentum about the centre of mass [kg m^2/s],
//   L_c = sum_i oR_i I_i w_i + m_i (p_i - c) x p'_i,   p_i = centre of mass of body i.
// Runs centerOfMass(model, data, q, v). Throws std::invalid_argument on wrong sizes.
template <class Scalar, class DerivedQ, class DerivedV>
Force<Scalar> centroidalMomentum(const Model& model, Data<Scalar>& data,
                                 const Eigen::MatrixBase<DerivedQ>& q,
                                 const Eigen::MatrixBase<DerivedV>& v);

}  // namespace sipline

#include "sipline/dynamics/centroidal.hxx"
