// Definitions of rnea.hpp (included at its bottom).
#pragma once

#include <type_traits>

#include "sipline/dynamics/detail/body_terms.hpp"
#include "sipline/dynamics/detail/checks.hpp"
#include "sipline/dynamics/detail/inplace.hpp"
#include "sipline/dynamics/rnea.hpp"

namespace sipline {

namespace detail {

template <class Scalar>
void rneaImpl(const Model& model, Data<Scalar>& data, const Eigen::Ref<const VectorX<Scalar>>& q,
              const Eigen::Ref<const VectorX<Scalar>>& v,
              const Eigen::Ref<const VectorX<Scalar>>& a) {
  using S = Scalar;
  auto& ws = data.workspace;
  const int n = model.numJoints();
  const std::vector<Joint>& joints = model.joints();
  const std::vector<Body>& bodies = model.bodies();
  // The root body is at rest; gravity enters as the upward acceleration -g of the root.
  const Eigen::Vector3d minus_g = -model.gravity();
  Vector3<S>& point_acc = ws.scratch;  // acceleration of the joint origin, parent axes

  for (int j = 0; j < n; ++j) {
    const Joint& joint = joints[j];
    const int i = j + 1;
    const int p = joint.parent_body;
    const Eigen::Matrix3d& rot = joint.placement.rotation;
    const Eigen::Vector3d& t = joint.placement.translation;
    Vector3<S>& w = ws.omega[i];
    Vector3<S>& dw = ws.domega[i];
    Vector3<S>& acc = ws.acc[i];
    OmegaSquare<S>& wsq = ws.omega_square[i];
    const bool revolute = joint.type == JointType::revolute;

    if (p == 0) {
      // Parent at rest: w_p = w'_p = 0 and a_p = -g, constant.
      const Eigen::Vector3d aj = rot.transpose() * minus_g;
      if (revolute) {
        sinCos(q(j), ws.sin_q[j], ws.cos_q[j]);
        const S& s = ws.sin_q[j];
        const S& c = ws.cos_q[j];
        w = Vector3<S>(S(0.0), S(0.0), v(j));
        dw = Vector3<S>(S(0.0), S(0.0), a(j));
        // Rz(q)^T aj
        acc.x() = aj.x() * c;
        addTerm(acc.x(), aj.y(), s);
        acc.y() = aj.y() * c;
        addTerm(acc.y(), -aj.x(), s);
        acc.z() = S(aj.z());
        setOmegaSquareAboutZ(wsq, v(j));
      } else {
        w = zero3<S>();
        dw = zero3<S>();
        acc = Vector3<S>(S(aj.x()), S(aj.y()), aj.z() + a(j));
        wsq = OmegaSquare<S>{S(0.0), S(0.0), S(0.0), S(0.0), S(0.0), S(0.0)};
      }
    } else {
      // The joint frame at q = 0 is fixed in the parent: its angular velocity and acceleration
      // R^T w_p, R^T w'_p and its origin's acceleration R^T (a_p + w'_p x t + w_p x (w_p x t)).
      setConstMulT(w, rot, ws.omega[p]);
      setConstMulT(dw, rot, ws.domega[p]);
      if (t.x() == 0.0 && t.y() == 0.0 && t.z() == 0.0) {
        setConstMulT(acc, rot, ws.acc[p]);
      } else {
        point_acc = ws.acc[p];
        addCrossConst(point_acc, ws.domega[p], t);
        addOmegaSquare(point_acc, ws.omega_square[p], t);
        setConstMulT(acc, rot, point_acc);
      }
      if (revolute) {
        sinCos(q(j), ws.sin_q[j], ws.cos_q[j]);
        const S& s = ws.sin_q[j];
        const S& c = ws.cos_q[j];
        rotateZTransposed(w, c, s);
        w.z() += v(j);
        rotateZTransposed(dw, c, s);
        dw.x() += w.y() * v(j);  // + w x z q'
        dw.y() -= w.x() * v(j);
        dw.z() += a(j);
        rotateZTransposed(acc, c, s);
        setOmegaSquare(wsq, w, ws.omega_square_use[i]);
      } else {
        setOmegaSquare(wsq, w, ws.omega_square_use[i]);
        // The origin slides by q along z: + w' x z q + w x (w x z q) + 2 w x z q' + z q''.
        const S two_v = 2.0 * v(j);
        S kx = dw.y();
        kx += wsq.xz;
        acc.x() += kx * q(j);
        acc.x() += w.y() * two_v;
        S ky = wsq.yz;
        ky -= dw.x();
        acc.y() += ky * q(j);
        acc.y() -= w.x() * two_v;
        acc.z() -= wsq.szz * q(j);
        acc.z() += a(j);
      }
    }

    // Newton-Euler equations of body i at its origin:
    //   F = m a + w' x (m c) + w x (w x (m c)),  N = I_c w' + w x (I_c w) + c x F.
    const Inertia& inertia = bodies[i].inertia;
    Vector3<S>& force = ws.force[i];
    Vector3<S>& moment = ws.moment[i];
    if (inertia.mass == 0.0) {  // massless (the model build rejects inertia without mass)
      force = zero3<S>();
      moment = zero3<S>();
    } else {
      const Eigen::Vector3d h = inertia.mass * inertia.com;
      setScaled(force, inertia.mass, acc);
      addCrossConst(force, dw, h);
      addOmegaSquare(force, wsq, h);
      setConstMul(moment, inertia.rotational, dw);
      addGyroscopic(moment, wsq, inertia.rotational);
      addConstCross(moment, inertia.com, force);
    }
  }

  // The root body: at rest, its weight only.
  {
    const Inertia& inertia = bodies[0].inertia;
    const Eigen::Vector3d f0 = inertia.mass * minus_g;
    ws.force[0] = constant3<S>(f0);
    ws.moment[0] = constant3<S>(cross<double>(inertia.com, f0));
  }

  // Backward pass: the wrench from the parent on body i is its own plus its children's; move it
  // to the parent's frame and add it there. The children (higher indices) are done first.
  for (int j = n - 1; j >= 0; --j) {
    const Joint& joint = joints[j];
    const int i = j + 1;
    const int p = joint.parent_body;
    Vector3<S>& f = ws.force[i];
    Vector3<S>& m = ws.moment[i];
    // To the joint frame at q = 0 (in place: the body's wrench is not needed afterwards).
    if (joint.type == JointType::revolute) {
      data.tau(j) = m.z();
      rotateZ(f, ws.cos_q[j], ws.sin_q[j]);
      rotateZ(m, ws.cos_q[j], ws.sin_q[j]);
    } else {
      data.tau(j) = f.z();
      // Moment about the joint frame's origin: n + (z q) x f.
      m.x() -= q(j) * f.y();
      m.y() += q(j) * f.x();
    }
    // To the parent: f_p += R f, n_p += R n + t x (R f) = R (n + (R^T t) x f).
    const Eigen::Vector3d t_local =
        joint.placement.rotation.transpose() * joint.placement.translation;
    addConstCross(m, t_local, f);
    addConstMul(ws.force[p], joint.placement.rotation, f);
    addConstMul(ws.moment[p], joint.placement.rotation, m);
  }
  data.root_wrench.linear = ws.force[0];
  data.root_wrench.angular = ws.moment[0];
}

}  // namespace detail

template <class Scalar, class DerivedQ, class DerivedV, class DerivedA>
const VectorX<Scalar>& rnea(const Model& model, Data<Scalar>& data,
                            const Eigen::MatrixBase<DerivedQ>& q,
                            const Eigen::MatrixBase<DerivedV>& v,
                            const Eigen::MatrixBase<DerivedA>& a) {
  static_assert(std::is_same_v<typename DerivedQ::Scalar, Scalar> &&
                    std::is_same_v<typename DerivedV::Scalar, Scalar> &&
                    std::is_same_v<typename DerivedA::Scalar, Scalar>,
                "rnea: q, v, a must have the Data's Scalar type");
  detail::checkData("sipline::rnea", model, data);
  detail::checkVector("sipline::rnea", "q", q, model.nq());
  detail::checkVector("sipline::rnea", "v", v, model.nv());
  detail::checkVector("sipline::rnea", "a", a, model.nv());
  detail::rneaImpl<Scalar>(model, data, q, v, a);
  return data.tau;
}

template <class Scalar, class DerivedQ, class DerivedV, class DerivedA, class DerivedJ>
TorqueDerivative<Scalar> rneaDerivative(const Model& model, Data<Dual<Scalar>>& data,
                                        const Eigen::MatrixBase<DerivedQ>& q,
                                        const Eigen::MatrixBase<DerivedV>& v,
                                        const Eigen::MatrixBase<DerivedA>& a,
                                        const Eigen::MatrixBase<DerivedJ>& jerk) {
  static_assert(std::is_same_v<typename DerivedQ::Scalar, Scalar> &&
                    std::is_same_v<typename DerivedV::Scalar, Scalar> &&
                    std::is_same_v<typename DerivedA::Scalar, Scalar> &&
                    std::is_same_v<typename DerivedJ::Scalar, Scalar>,
                "rneaDerivative: q, v, a, jerk must have the Scalar type of Data<Dual<Scalar>>");
  detail::checkData("sipline::rneaDerivative", model, data);
  detail::checkVector("sipline::rneaDerivative", "q", q, model.nq());
  detail::checkVector("sipline::rneaDerivative", "v", v, model.nv());
  detail::checkVector("sipline::rneaDerivative", "a", a, model.nv());
  detail::checkVector("sipline::rneaDerivative", "jerk", jerk, model.nv());
  auto& ws = data.workspace;
  const int n = model.nv();
  for (int j = 0; j < n; ++j) {
    ws.q(j) = Dual<Scalar>(q(j), v(j));
    ws.v(j) = Dual<Scalar>(v(j), a(j));
    ws.a(j) = Dual<Scalar>(a(j), jerk(j));
  }
  detail::rneaImpl<Dual<Scalar>>(model, data, ws.q, ws.v, ws.a);
  TorqueDerivative<Scalar> r;
  r.tau.resize(n);
  r.tau_dot.resize(n);
  for (int j = 0; j < n; ++j) {
    r.tau(j) = data.tau(j).value;
    r.tau_dot(j) = data.tau(j).tangent;
  }
  r.root_wrench.linear =
      Vector3<Scalar>(data.root_wrench.linear.x().value, data.root_wrench.linear.y().value,
                      data.root_wrench.linear.z().value);
  r.root_wrench.angular =
      Vector3<Scalar>(data.root_wrench.angular.x().value, data.root_wrench.angular.y().value,
                      data.root_wrench.angular.z().value);
  r.root_wrench_dot.linear =
      Vector3<Scalar>(data.root_wrench.linear.x().tangent, data.root_wrench.linear.y().tangent,
                      data.root_wrench.linear.z().tangent);
  r.root_wrench_dot.angular =
      Vector3<Scalar>(data.root_wrench.angular.x().tangent, data.root_wrench.angular.y().tangent,
                      data.root_wrench.angular.z().tangent);
  return r;
}

}  // namespace sipline
