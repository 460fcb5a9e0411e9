// Definitions of kinematics.hpp (included at its bottom).
#pragma once

#include <type_traits>

#include "sipline/dynamics/detail/body_terms.hpp"
#include "sipline/dynamics/detail/checks.hpp"
#include "sipline/dynamics/dual.hpp"
#include "sipline/dynamics/kinematics.hpp"

namespace sipline {

namespace detail {

template <class Scalar>
void forwardKinematicsImpl(const Model& model, Data<Scalar>& data,
                           const Eigen::Ref<const VectorX<Scalar>>& q,
                           const Eigen::Ref<const VectorX<Scalar>>* v,
                           const Eigen::Ref<const VectorX<Scalar>>* a) {
  using S = Scalar;
  auto& ws = data.workspace;
  const int n = model.numJoints();
  for (int j = 0; j < n; ++j) {
    const Joint& joint = model.joints()[j];
    const int i = j + 1;
    const int p = joint.parent_body;
    const Eigen::Matrix3d& rot = joint.placement.rotation;
    const Eigen::Vector3d& t = joint.placement.translation;
    Placement<S>& om = data.body_placements[i];
    const Placement<S>& op = data.body_placements[p];
    const bool revolute = joint.type == JointType::revolute;
    if (revolute) sinCos(q(j), ws.sin_q[j], ws.cos_q[j]);
    const S& s = ws.sin_q[j];
    const S& c = ws.cos_q[j];

    // Placement.
    if (p == 0) {
      if (revolute) {  // R Rz(q): columns (c r0 + s r1, c r1 - s r0, r2)
        for (int r = 0; r < 3; ++r) {
          om.rotation(r, 0) = lin2(rot(r, 0), c, rot(r, 1), s);
          om.rotation(r, 1) = lin2(rot(r, 1), c, -rot(r, 0), s);
          om.rotation(r, 2) = S(rot(r, 2));
        }
        om.translation = constant3<S>(t);
      } else {
        for (int r = 0; r < 3; ++r) {
          for (int k = 0; k < 3; ++k) om.rotation(r, k) = S(rot(r, k));
          om.translation(r) = t(r) + rot(r, 2) * q(j);
        }
      }
    } else {
      const Matrix3<S> rj = mulConst(op.rotation, rot);
      Vector3<S> tj;
      for (int r = 0; r < 3; ++r) {
        tj(r) = lin3(t.x(), op.rotation(r, 0), t.y(), op.rotation(r, 1), t.z(), op.rotation(r, 2));
      }
      if (revolute) {
        for (int r = 0; r < 3; ++r) {
          om.rotation(r, 0) = c * rj(r, 0) + s * rj(r, 1);
          om.rotation(r, 1) = c * rj(r, 1) - s * rj(r, 0);
          om.rotation(r, 2) = rj(r, 2);
          om.translation(r) = op.translation(r) + tj(r);
        }
      } else {
        om.rotation = rj;
        for (int r = 0; r < 3; ++r) {
          om.translation(r) = op.translation(r) + tj(r) + rj(r, 2) * q(j);
        }
      }
    }
    if (v == nullptr) continue;

    // Velocity (body axes): angular velocity and velocity of the origin.
    const S& vj = (*v)(j);
    Motion<S>& mv = data.body_velocities[i];
    const Motion<S>& pv = data.body_velocities[p];
    if (p == 0) {
      if (revolute) {
        mv.angular = Vector3<S>(S(0.0), S(0.0), vj);
        mv.linear = zero3<S>();
      } else {
        mv.angular = zero3<S>();
        mv.linear = Vector3<S>(S(0.0), S(0.0), vj);
      }
    } else {
      const Vector3<S> wj = constMulT(rot, pv.angular);
      const Vector3<S> lj = constMulT(rot, Vector3<S>(pv.linear + crossConst(pv.angular, t)));
      if (revolute) {
        mv.angular = Vector3<S>(c * wj.x() + s * wj.y(), c * wj.y() - s * wj.x(), wj.z() + vj);
        mv.linear = Vector3<S>(c * lj.x() + s * lj.y(), c * lj.y() - s * lj.x(), lj.z());
      } else {
        mv.angular = wj;
        mv.linear = Vector3<S>(lj.x() + wj.y() * q(j), lj.y() - wj.x() * q(j), lj.z() + vj);
      }
    }
    if (a == nullptr) continue;

    // Acceleration (body axes): angular acceleration and classical acceleration of the origin.
    const S& aj = (*a)(j);
    Motion<S>& ma = data.body_accelerations[i];
    const Motion<S>& pa = data.body_accelerations[p];
    const Vector3<S>& w = mv.angular;
    if (p == 0) {
      if (revolute) {
        ma.angular = Vector3<S>(S(0.0), S(0.0), aj);
        ma.linear = zero3<S>();
      } else {
        ma.angular = zero3<S>();
        ma.linear = Vector3<S>(S(0.0), S(0.0), aj);
      }
    } else {
      const Vector3<S> dwj = constMulT(rot, pa.angular);
      const OmegaSquare<S> qp = omegaSquare(pv.angular);
      const Vector3<S> apj = constMulT(
          rot, Vector3<S>(pa.linear + crossConst(pa.angular, t) + applyOmegaSquare(qp, t)));
      if (revolute) {
        ma.angular = Vector3<S>(c * dwj.x() + s * dwj.y() + w.y() * vj,
                                c * dwj.y() - s * dwj.x() - w.x() * vj, dwj.z() + aj);
        ma.linear = Vector3<S>(c * apj.x() + s * apj.y(), c * apj.y() - s * apj.x(), apj.z());
      } else {
        ma.angular = dwj;
        const OmegaSquare<S> qi = omegaSquare(w);
        const S two_v = 2.0 * vj;
        ma.linear = Vector3<S>(apj.x() + (dwj.y() + qi.xz) * q(j) + w.y() * two_v,
                               apj.y() + (qi.yz - dwj.x()) * q(j) - w.x() * two_v,
                               apj.z() + qi.zz * q(j) + aj);
      }
    }
  }
}

}  // namespace detail

template <class Scalar, class DerivedQ>
void forwardKinematics(const Model& model, Data<Scalar>& data,
                       const Eigen::MatrixBase<DerivedQ>& q) {
  static_assert(std::is_same_v<typename DerivedQ::Scalar, Scalar>,
                "forwardKinematics: q must have the Data's Scalar type");
  detail::checkData("sipline::forwardKinematics", model, data);
  detail::checkVector("sipline::forwardKinematics", "q", q, model.nq());
  const Eigen::Ref<const VectorX<Scalar>> qr(q);
  detail::forwardKinematicsImpl<Scalar>(model, data, qr, nullptr, nullptr);
}

template <class Scalar, class DerivedQ, class DerivedV>
void forwardKinematics(const Model& model, Data<Scalar>& data, const Eigen::MatrixBase<DerivedQ>& q,
                       const Eigen::MatrixBase<DerivedV>& v) {
  static_assert(std::is_same_v<typename DerivedQ::Scalar, Scalar> &&
                    std::is_same_v<typename DerivedV::Scalar, Scalar>,
                "forwardKinematics: q, v must have the Data's Scalar type");
  detail::checkData("sipline::forwardKinematics", model, data);
  detail::checkVector("sipline::forwardKinematics", "q", q, model.nq());
  detail::checkVector("sipline::forwardKinematics", "v", v, model.nv());
  const Eigen::Ref<const VectorX<Scalar>> qr(q);
  const Eigen::Ref<const VectorX<Scalar>> vr(v);
  detail::forwardKinematicsImpl<Scalar>(model, data, qr, &vr, nullptr);
}

template <class Scalar, class DerivedQ, class DerivedV, class DerivedA>
void forwardKinematics(const Model& model, Data<Scalar>& data, const Eigen::MatrixBase<DerivedQ>& q,
                       const Eigen::MatrixBase<DerivedV>& v, const Eigen::MatrixBase<DerivedA>& a) {
  static_assert(std::is_same_v<typename DerivedQ::Scalar, Scalar> &&
                    std::is_same_v<typename DerivedV::Scalar, Scalar> &&
                    std::is_same_v<typename DerivedA::Scalar, Scalar>,
                "forwardKinematics: q, v, a must have the Data's Scalar type");
  detail::checkData("sipline::forwardKinematics", model, data);
  detail::checkVector("sipline::forwardKinematics", "q", q, model.nq());
  detail::checkVector("sipline::forwardKinematics", "v", v, model.nv());
  detail::checkVector("sipline::forwardKinematics", "a", a, model.nv());
  const Eigen::Ref<const VectorX<Scalar>> qr(q);
  const Eigen::Ref<const VectorX<Scalar>> vr(v);
  const Eigen::Ref<const VectorX<Scalar>> ar(a);
  detail::forwardKinematicsImpl<Scalar>(model, data, qr, &vr, &ar);
}

template <class Scalar>
void updateFramePlacements(const Model& model, Data<Scalar>& data) {
  detail::checkData("sipline::updateFramePlacements", model, data);
  for (int f = 0; f < model.numFrames(); ++f) {
    const Frame& frame = model.frames()[f];
    data.frame_placements[f] = data.body_placements[frame.body] * frame.placement;
  }
}

template <class Scalar>
Placement<Scalar> framePlacement(const Model& model, const Data<Scalar>& data, int frame) {
  detail::checkData("sipline::framePlacement", model, data);
  detail::checkFrame("sipline::framePlacement", model, frame);
  const Frame& fr = model.frames()[frame];
  return data.body_placements[fr.body] * fr.placement;
}

template <class Scalar>
Motion<Scalar> frameVelocity(const Model& model, const Data<Scalar>& data, int frame) {
  detail::checkData("sipline::frameVelocity", model, data);
  detail::checkFrame("sipline::frameVelocity", model, frame);
  const Frame& fr = model.frames()[frame];
  const Motion<Scalar>& bv = data.body_velocities[fr.body];
  const Matrix3<Scalar>& r = data.body_placements[fr.body].rotation;
  const Vector3<Scalar> lin = bv.linear + detail::crossConst(bv.angular, fr.placement.translation);
  return Motion<Scalar>{detail::mul(r, bv.angular), detail::mul(r, lin)};
}

template <class Scalar>
Motion<Scalar> frameAcceleration(const Model& model, const Data<Scalar>& data, int frame) {
  detail::checkData("sipline::frameAcceleration", model, data);
  detail::checkFrame("sipline::frameAcceleration", model, frame);
  const Frame& fr = model.frames()[frame];
  const Motion<Scalar>& bv = data.body_velocities[fr.body];
  const Motion<Scalar>& ba = data.body_accelerations[fr.body];
  const Matrix3<Scalar>& r = data.body_placements[fr.body].rotation;
  const Eigen::Vector3d& t = fr.placement.translation;
  const Vector3<Scalar> lin = ba.linear + detail::crossConst(ba.angular, t) +
                              detail::applyOmegaSquare(detail::omegaSquare(bv.angular), t);
  return Motion<Scalar>{detail::mul(r, ba.angular), detail::mul(r, lin)};
}

}  // namespace sipline
