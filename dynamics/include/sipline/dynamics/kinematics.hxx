// Definitions of kinematics.hpp (included at its bottom).
#pragma once

#include <type_traits>

#include "sipline/dynamics/detail/body_terms.hpp"
#include "sipline/dynamics/detail/checks.hpp"
#include "sipline/dynamics/detail/coordinates.hpp"
#include "sipline/dynamics/detail/inplace.hpp"
#include "sipline/dynamics/dual.hpp"
#include "sipline/dynamics/kinematics.hpp"

namespace sipline {

namespace dynamics::detail {

// oM_i = oM_p * (R, t) * Rz(q) (or * Tz(q)) for body i = j + 1; s, c = sin q, cos q.
template <class S>
void fkPlacement(const Model& model, Data<S>& data, int j, const S& q, const S& s, const S& c) {
  const Joint& joint = model.treeJoints()[j];
  const int p = joint.parent_body;
  const Eigen::Matrix3d& rot = joint.placement.rotation;
  const Eigen::Vector3d& t = joint.placement.translation;
  const bool revolute = joint.type == JointType::revolute;
  Placement<S>& om = data.body_placements[j + 1];
  const Placement<S>& op = data.body_placements[p];
  if (p == 0) {
    for (int r = 0; r < 3; ++r) {
      if (revolute) {  // R Rz(q): columns (c r0 + s r1, c r1 - s r0, r2)
        om.rotation(r, 0) = rot(r, 0) * c;
        addTerm(om.rotation(r, 0), rot(r, 1), s);
        om.rotation(r, 1) = rot(r, 1) * c;
        addTerm(om.rotation(r, 1), -rot(r, 0), s);
        om.translation(r) = S(t(r));
      } else {
        om.rotation(r, 0) = S(rot(r, 0));
        om.rotation(r, 1) = S(rot(r, 1));
        om.translation(r) = rot(r, 2) * q;
        om.translation(r) += t(r);
      }
      om.rotation(r, 2) = S(rot(r, 2));
    }
    return;
  }
  for (int r = 0; r < 3; ++r) {
    for (int k = 0; k < 3; ++k) {
      setLin3(om.rotation(r, k), rot(0, k), op.rotation(r, 0), rot(1, k), op.rotation(r, 1),
              rot(2, k), op.rotation(r, 2));
    }
    om.translation(r) = op.translation(r);
    for (int k = 0; k < 3; ++k) addTerm(om.translation(r), t(k), op.rotation(r, k));
    if (revolute) {  // the row [x y] times Rz(q): [c x + s y, c y - s x]
      S x = c * om.rotation(r, 0);
      x += s * om.rotation(r, 1);
      om.rotation(r, 1) *= c;
      om.rotation(r, 1) -= s * om.rotation(r, 0);
      om.rotation(r, 0) = std::move(x);
    } else {
      om.translation(r) += om.rotation(r, 2) * q;
    }
  }
}

// Velocity of body i = j + 1 (body axes): angular velocity and velocity of the origin.
template <class S>
void fkVelocity(const Model& model, Data<S>& data, int j, const S& q, const S& vj, const S& s,
                const S& c) {
  const Joint& joint = model.treeJoints()[j];
  const int p = joint.parent_body;
  const Eigen::Matrix3d& rot = joint.placement.rotation;
  const Eigen::Vector3d& t = joint.placement.translation;
  const bool revolute = joint.type == JointType::revolute;
  Motion<S>& mv = data.body_velocities[j + 1];
  const Motion<S>& pv = data.body_velocities[p];
  Vector3<S>& w = mv.angular;
  if (p == 0) {
    if (revolute) {
      w = Vector3<S>(S(0.0), S(0.0), vj);
      mv.linear = zero3<S>();
    } else {
      w = zero3<S>();
      mv.linear = Vector3<S>(S(0.0), S(0.0), vj);
    }
    return;
  }
  setConstMulT(w, rot, pv.angular);
  if (t.x() == 0.0 && t.y() == 0.0 && t.z() == 0.0) {
    setConstMulT(mv.linear, rot, pv.linear);
  } else {
    Vector3<S>& point = data.workspace.scratch;
    point = pv.linear;
    addCrossConst(point, pv.angular, t);
    setConstMulT(mv.linear, rot, point);
  }
  if (revolute) {
    rotateZTransposed(w, c, s);
    w.z() += vj;
    rotateZTransposed(mv.linear, c, s);
  } else {
    mv.linear.x() += w.y() * q;  // + w x z q + z q'
    mv.linear.y() -= w.x() * q;
    mv.linear.z() += vj;
  }
}

// Acceleration of body i = j + 1 (body axes): angular acceleration and classical acceleration of
// the origin, after its velocity; also forms Q(w_i) (for the children, and prismatic joints).
template <class S>
void fkAcceleration(const Model& model, Data<S>& data, int j, const S& q, const S& vj, const S& aj,
                    const S& s, const S& c) {
  const Joint& joint = model.treeJoints()[j];
  const int i = j + 1;
  const int p = joint.parent_body;
  const Eigen::Matrix3d& rot = joint.placement.rotation;
  const Eigen::Vector3d& t = joint.placement.translation;
  auto& ws = data.workspace;
  const Vector3<S>& w = data.body_velocities[i].angular;
  Motion<S>& ma = data.body_accelerations[i];
  const Motion<S>& pa = data.body_accelerations[p];
  OmegaSquare<S>& wsq = ws.omega_square[i];
  setOmegaSquare(wsq, w, ws.omega_square_use[i]);
  const bool revolute = joint.type == JointType::revolute;
  if (p == 0) {
    ma.angular = revolute ? Vector3<S>(S(0.0), S(0.0), aj) : zero3<S>();
    ma.linear = revolute ? zero3<S>() : Vector3<S>(S(0.0), S(0.0), aj);
    return;
  }
  setConstMulT(ma.angular, rot, pa.angular);
  if (t.x() == 0.0 && t.y() == 0.0 && t.z() == 0.0) {
    setConstMulT(ma.linear, rot, pa.linear);
  } else {
    Vector3<S>& point = ws.scratch;
    point = pa.linear;
    addCrossConst(point, pa.angular, t);
    addOmegaSquare(point, ws.omega_square[p], t);
    setConstMulT(ma.linear, rot, point);
  }
  if (revolute) {
    rotateZTransposed(ma.angular, c, s);
    ma.angular.x() += w.y() * vj;  // + w x z q'
    ma.angular.y() -= w.x() * vj;
    ma.angular.z() += aj;
    rotateZTransposed(ma.linear, c, s);
    return;
  }
  // + w' x z q + w x (w x z q) + 2 w x z q' + z q''
  const S two_v = 2.0 * vj;
  S kx = ma.angular.y();
  kx += wsq.xz;
  ma.linear.x() += kx * q;
  ma.linear.x() += w.y() * two_v;
  S ky = wsq.yz;
  ky -= ma.angular.x();
  ma.linear.y() += ky * q;
  ma.linear.y() -= w.x() * two_v;
  ma.linear.z() -= wsq.szz * q;
  ma.linear.z() += aj;
}

// The passes on tree-joint vectors (one value per tree joint).
template <class Scalar>
void forwardKinematicsTree(const Model& model, Data<Scalar>& data,
                           const Eigen::Ref<const VectorX<Scalar>>& q,
                           const Eigen::Ref<const VectorX<Scalar>>* v,
                           const Eigen::Ref<const VectorX<Scalar>>* a, bool sincos_given) {
  auto& ws = data.workspace;
  for (int j = 0; j < model.numTreeJoints(); ++j) {
    if (model.treeJoints()[j].type == JointType::revolute && !sincos_given) {
      sinCos(q(j), ws.sin_q[j], ws.cos_q[j]);
    }
    const Scalar& s = ws.sin_q[j];
    const Scalar& c = ws.cos_q[j];
    fkPlacement(model, data, j, q(j), s, c);
    if (v == nullptr) continue;
    fkVelocity(model, data, j, q(j), (*v)(j), s, c);
    if (a == nullptr) continue;
    fkAcceleration(model, data, j, q(j), (*v)(j), (*a)(j), s, c);
  }
}

template <class Scalar>
void forwardKinematicsImpl(const Model& model, Data<Scalar>& data,
                           const Eigen::Ref<const VectorX<Scalar>>& q,
                           const Eigen::Ref<const VectorX<Scalar>>* v,
                           const Eigen::Ref<const VectorX<Scalar>>* a, bool sincos_given) {
  if (!model.hasMimicJoints()) {
    forwardKinematicsTree(model, data, q, v, a, sincos_given);
    return;
  }
  auto& ws = data.workspace;
  expandCoordinates(model, q, ws.tree_q, true);
  const Eigen::Ref<const VectorX<Scalar>> tq(ws.tree_q);
  if (v != nullptr) expandCoordinates(model, *v, ws.tree_v, false);
  if (a != nullptr) expandCoordinates(model, *a, ws.tree_a, false);
  const Eigen::Ref<const VectorX<Scalar>> tv(ws.tree_v), ta(ws.tree_a);
  forwardKinematicsTree(model, data, tq, v != nullptr ? &tv : nullptr, a != nullptr ? &ta : nullptr,
                        sincos_given);
}

}  // namespace dynamics::detail

template <class Scalar, class DerivedQ>
void forwardKinematics(const Model& model, Data<Scalar>& data,
                       const Eigen::MatrixBase<DerivedQ>& q) {
  static_assert(std::is_same_v<typename DerivedQ::Scalar, Scalar>,
                "forwardKinematics: q must have the Data's Scalar type");
  dynamics::detail::checkData("sipline::forwardKinematics", model, data);
  dynamics::detail::checkVector("sipline::forwardKinematics", "q", q, model.nq());
  const Eigen::Ref<const VectorX<Scalar>> qr(q);
  dynamics::detail::forwardKinematicsImpl<Scalar>(model, data, qr, nullptr, nullptr);
}

template <class Scalar, class DerivedQ, class DerivedV>
void forwardKinematics(const Model& model, Data<Scalar>& data, const Eigen::MatrixBase<DerivedQ>& q,
                       const Eigen::MatrixBase<DerivedV>& v) {
  static_assert(std::is_same_v<typename DerivedQ::Scalar, Scalar> &&
                    std::is_same_v<typename DerivedV::Scalar, Scalar>,
                "forwardKinematics: q, v must have the Data's Scalar type");
  dynamics::detail::checkData("sipline::forwardKinematics", model, data);
  dynamics::detail::checkVector("sipline::forwardKinematics", "q", q, model.nq());
  dynamics::detail::checkVector("sipline::forwardKinematics", "v", v, model.nv());
  const Eigen::Ref<const VectorX<Scalar>> qr(q);
  const Eigen::Ref<const VectorX<Scalar>> vr(v);
  dynamics::detail::forwardKinematicsImpl<Scalar>(model, data, qr, &vr, nullptr);
}

template <class Scalar, class DerivedQ, class DerivedV, class DerivedA>
void forwardKinematics(const Model& model, Data<Scalar>& data, const Eigen::MatrixBase<DerivedQ>& q,
                       const Eigen::MatrixBase<DerivedV>& v, const Eigen::MatrixBase<DerivedA>& a) {
  static_assert(std::is_same_v<typename DerivedQ::Scalar, Scalar> &&
                    std::is_same_v<typename DerivedV::Scalar, Scalar> &&
                    std::is_same_v<typename DerivedA::Scalar, Scalar>,
                "forwardKinematics: q, v, a must have the Data's Scalar type");
  dynamics::detail::checkData("sipline::forwardKinematics", model, data);
  dynamics::detail::checkVector("sipline::forwardKinematics", "q", q, model.nq());
  dynamics::detail::checkVector("sipline::forwardKinematics", "v", v, model.nv());
  dynamics::detail::checkVector("sipline::forwardKinematics", "a", a, model.nv());
  const Eigen::Ref<const VectorX<Scalar>> qr(q);
  const Eigen::Ref<const VectorX<Scalar>> vr(v);
  const Eigen::Ref<const VectorX<Scalar>> ar(a);
  dynamics::detail::forwardKinematicsImpl<Scalar>(model, data, qr, &vr, &ar);
}

template <class Scalar, class DerivedQ, class DerivedS, class DerivedC>
void forwardKinematicsWithSinCos(const Model& model, Data<Scalar>& data,
                                 const Eigen::MatrixBase<DerivedQ>& q,
                                 const Eigen::MatrixBase<DerivedS>& sin_q,
                                 const Eigen::MatrixBase<DerivedC>& cos_q) {
  static_assert(std::is_same_v<typename DerivedQ::Scalar, Scalar> &&
                    std::is_same_v<typename DerivedS::Scalar, Scalar> &&
                    std::is_same_v<typename DerivedC::Scalar, Scalar>,
                "forwardKinematicsWithSinCos: q, sin_q, cos_q must have the Data's Scalar type");
  dynamics::detail::checkData("sipline::forwardKinematicsWithSinCos", model, data);
  dynamics::detail::checkVector("sipline::forwardKinematicsWithSinCos", "q", q, model.nq());
  dynamics::detail::checkVector("sipline::forwardKinematicsWithSinCos", "sin_q", sin_q,
                                model.numTreeJoints());
  dynamics::detail::checkVector("sipline::forwardKinematicsWithSinCos", "cos_q", cos_q,
                                model.numTreeJoints());
  for (int j = 0; j < model.numTreeJoints(); ++j) {
    if (model.treeJoints()[j].type != JointType::revolute) continue;
    data.workspace.sin_q[j] = sin_q(j);
    data.workspace.cos_q[j] = cos_q(j);
  }
  const Eigen::Ref<const VectorX<Scalar>> qr(q);
  dynamics::detail::forwardKinematicsImpl<Scalar>(model, data, qr, nullptr, nullptr, true);
}

template <class Scalar>
void updateFramePlacements(const Model& model, Data<Scalar>& data) {
  dynamics::detail::checkData("sipline::updateFramePlacements", model, data);
  for (int f = 0; f < model.numFrames(); ++f) {
    const Frame& frame = model.frames()[f];
    data.frame_placements[f] = data.body_placements[frame.body] * frame.placement;
  }
}

template <class Scalar>
Placement<Scalar> framePlacement(const Model& model, const Data<Scalar>& data, int frame) {
  dynamics::detail::checkData("sipline::framePlacement", model, data);
  dynamics::detail::checkFrame("sipline::framePlacement", model, frame);
  const Frame& fr = model.frames()[frame];
  return data.body_placements[fr.body] * fr.placement;
}

template <class Scalar>
Motion<Scalar> frameVelocity(const Model& model, const Data<Scalar>& data, int frame) {
  dynamics::detail::checkData("sipline::frameVelocity", model, data);
  dynamics::detail::checkFrame("sipline::frameVelocity", model, frame);
  const Frame& fr = model.frames()[frame];
  const Motion<Scalar>& bv = data.body_velocities[fr.body];
  const Matrix3<Scalar>& r = data.body_placements[fr.body].rotation;
  const Vector3<Scalar> lin =
      bv.linear + dynamics::detail::crossConst(bv.angular, fr.placement.translation);
  return Motion<Scalar>{dynamics::detail::mul(r, bv.angular), dynamics::detail::mul(r, lin)};
}

template <class Scalar>
Motion<Scalar> frameAcceleration(const Model& model, const Data<Scalar>& data, int frame) {
  dynamics::detail::checkData("sipline::frameAcceleration", model, data);
  dynamics::detail::checkFrame("sipline::frameAcceleration", model, frame);
  const Frame& fr = model.frames()[frame];
  const Motion<Scalar>& bv = data.body_velocities[fr.body];
  const Motion<Scalar>& ba = data.body_accelerations[fr.body];
  const Matrix3<Scalar>& r = data.body_placements[fr.body].rotation;
  const Eigen::Vector3d& t = fr.placement.translation;
  const Vector3<Scalar> lin =
      ba.linear + dynamics::detail::crossConst(ba.angular, t) +
      dynamics::detail::applyOmegaSquare(dynamics::detail::omegaSquare(bv.angular), t);
  return Motion<Scalar>{dynamics::detail::mul(r, ba.angular), dynamics::detail::mul(r, lin)};
}

}  // namespace sipline
