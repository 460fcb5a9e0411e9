// Definitions of centroidal.hpp (included at its bottom).
#pragma once

#include "sipline/dynamics/centroidal.hpp"
#include "sipline/dynamics/detail/body_terms.hpp"
#include "sipline/dynamics/detail/checks.hpp"
#include "sipline/dynamics/kinematics.hpp"

namespace sipline {

namespace dynamics::detail {

[[noreturn]] void throwMasslessModel(const char* function, const Model& model);

// m x for a Scalar matrix and a constant vector.
template <class S>
inline Vector3<S> mulByConst(const Matrix3<S>& m, const Eigen::Vector3d& x) {
  return Vector3<S>(lin3(x.x(), m(0, 0), x.y(), m(0, 1), x.z(), m(0, 2)),
                    lin3(x.x(), m(1, 0), x.y(), m(1, 1), x.z(), m(1, 2)),
                    lin3(x.x(), m(2, 0), x.y(), m(2, 1), x.z(), m(2, 2)));
}

// After forwardKinematics with `level` = 0 (q), 1 (q, v) or 2 (q, v, a).
template <class Scalar>
void centerOfMassFromKinematics(const Model& model, Data<Scalar>& data, int level) {
  using S = Scalar;
  const double total = model.totalMass();
  if (!(total > 0.0)) throwMasslessModel("sipline::centerOfMass", model);
  // The root body is at rest: a constant first moment.
  const Inertia& root = model.bodies()[0].inertia;
  Vector3<S> moment = constant3<S>(root.mass * root.com);
  Vector3<S> momentum = zero3<S>();
  Vector3<S> rate = zero3<S>();
  for (int i = 1; i < model.numBodies(); ++i) {
    const Inertia& inertia = model.bodies()[i].inertia;
    if (inertia.mass == 0.0) continue;
    const Placement<S>& m = data.body_placements[i];
    const Eigen::Vector3d h = inertia.mass * inertia.com;
    moment += mulByConst(m.rotation, h) + constScale(inertia.mass, m.translation);
    if (level >= 1) {
      const Motion<S>& bv = data.body_velocities[i];
      const Vector3<S> vc = constScale(inertia.mass, bv.linear) + crossConst(bv.angular, h);
      momentum += mul(m.rotation, vc);
    }
    if (level >= 2) {
      const Motion<S>& bv = data.body_velocities[i];
      const Motion<S>& ba = data.body_accelerations[i];
      const Vector3<S> ac = constScale(inertia.mass, ba.linear) + crossConst(ba.angular, h) +
                            applyOmegaSquare(omegaSquare(bv.angular), h);
      rate += mul(m.rotation, ac);
    }
  }
  const double inv_total = 1.0 / total;
  data.com = constScale(inv_total, moment);
  if (level >= 1) data.com_velocity = constScale(inv_total, momentum);
  if (level >= 2) data.com_acceleration = constScale(inv_total, rate);
}

}  // namespace dynamics::detail

template <class Scalar, class DerivedQ>
const Vector3<Scalar>& centerOfMass(const Model& model, Data<Scalar>& data,
                                    const Eigen::MatrixBase<DerivedQ>& q) {
  forwardKinematics(model, data, q);
  dynamics::detail::centerOfMassFromKinematics(model, data, 0);
  return data.com;
}

template <class Scalar, class DerivedQ, class DerivedV>
const Vector3<Scalar>& centerOfMass(const Model& model, Data<Scalar>& data,
                                    const Eigen::MatrixBase<DerivedQ>& q,
                                    const Eigen::MatrixBase<DerivedV>& v) {
  forwardKinematics(model, data, q, v);
  dynamics::detail::centerOfMassFromKinematics(model, data, 1);
  return data.com;
}

template <class Scalar, class DerivedQ, class DerivedV, class DerivedA>
const Vector3<Scalar>& centerOfMass(const Model& model, Data<Scalar>& data,
                                    const Eigen::MatrixBase<DerivedQ>& q,
                                    const Eigen::MatrixBase<DerivedV>& v,
                                    const Eigen::MatrixBase<DerivedA>& a) {
  forwardKinematics(model, data, q, v, a);
  dynamics::detail::centerOfMassFromKinematics(model, data, 2);
  return data.com;
}

template <class Scalar, class DerivedQ, class DerivedV>
Force<Scalar> centroidalMomentum(const Model& model, Data<Scalar>& data,
                                 const Eigen::MatrixBase<DerivedQ>& q,
                                 const Eigen::MatrixBase<DerivedV>& v) {
  using S = Scalar;
  centerOfMass(model, data, q, v);
  Vector3<S> angular = dynamics::detail::zero3<S>();
  for (int i = 1; i < model.numBodies(); ++i) {
    const Inertia& inertia = model.bodies()[i].inertia;
    if (inertia.mass == 0.0) continue;
    const Placement<S>& m = data.body_placements[i];
    const Motion<S>& bv = data.body_velocities[i];
    const Eigen::Vector3d h = inertia.mass * inertia.com;
    // Spin about the body's centre of mass, then the moment of its momentum about c.
    const Vector3<S> spin = dynamics::detail::mul(
        m.rotation, dynamics::detail::constMul(inertia.rotational, bv.angular));
    const Vector3<S> pc =
        dynamics::detail::mulByConst(m.rotation, inertia.com) + m.translation - data.com;
    const Vector3<S> momentum = dynamics::detail::mul(
        m.rotation, Vector3<S>(dynamics::detail::constScale(inertia.mass, bv.linear) +
                               dynamics::detail::crossConst(bv.angular, h)));
    angular += spin + dynamics::detail::cross(pc, momentum);
  }
  return Force<S>{dynamics::detail::constScale(model.totalMass(), data.com_velocity), angular};
}

}  // namespace sipline
