// Definitions of rnea.hpp (included at its bottom).
#pragma once

#include <type_traits>

#include "sipline/dynamics/detail/body_terms.hpp"
#include "sipline/dynamics/detail/checks.hpp"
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
  const Eigen::Vector3d minus_g = -model.gravity();

  // The root body is at rest; gravity enters as the upward acceleration -g of the root.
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

    if (joint.type == JointType::revolute) {
      sinCos(q(j), ws.sin_q[j], ws.cos_q[j]);
      const S& s = ws.sin_q[j];
      const S& c = ws.cos_q[j];
      if (p == 0) {
        // Parent at rest: w_p = w'_p = 0, a_p = -g (constant).
        const Eigen::Vector3d aj = rot.transpose() * minus_g;
        w = Vector3<S>(S(0.0), S(0.0), v(j));
        dw = Vector3<S>(S(0.0), S(0.0), a(j));
        acc = Vector3<S>(lin2(aj.x(), c, aj.y(), s), lin2(-aj.x(), s, aj.y(), c), S(aj.z()));
        wsq = omegaSquareAboutZ(v(j));
      } else {
        // Joint frame at q = 0, fixed in the parent: R^T w_p, R^T w'_p and the acceleration of
        // its origin, R^T (a_p + w'_p x t + w_p x (w_p x t)).
        const Vector3<S> wj = constMulT(rot, ws.omega[p]);
        const Vector3<S> dwj = constMulT(rot, ws.domega[p]);
        const Vector3<S> ap =
            ws.acc[p] + crossConst(ws.domega[p], t) + applyOmegaSquare(ws.omega_square[p], t);
        const Vector3<S> aj = constMulT(rot, ap);
        // Rz(q)^T x = (c x + s y, -s x + c y, z).
        w = Vector3<S>(c * wj.x() + s * wj.y(), c * wj.y() - s * wj.x(), wj.z() + v(j));
        dw = Vector3<S>(c * dwj.x() + s * dwj.y() + w.y() * v(j),
                        c * dwj.y() - s * dwj.x() - w.x() * v(j), dwj.z() + a(j));
        acc = Vector3<S>(c * aj.x() + s * aj.y(), c * aj.y() - s * aj.x(), aj.z());
        wsq = omegaSquare(w);
      }
    } else {
      if (p == 0) {
        const Eigen::Vector3d aj = rot.transpose() * minus_g;
        w = zero3<S>();
        dw = zero3<S>();
        acc = Vector3<S>(S(aj.x()), S(aj.y()), aj.z() + a(j));
        wsq = OmegaSquare<S>{S(0.0), S(0.0), S(0.0), S(0.0), S(0.0), S(0.0)};
      } else {
        w = constMulT(rot, ws.omega[p]);
        dw = constMulT(rot, ws.domega[p]);
        const Vector3<S> ap =
            ws.acc[p] + crossConst(ws.domega[p], t) + applyOmegaSquare(ws.omega_square[p], t);
        const Vector3<S> aj = constMulT(rot, ap);
        wsq = omegaSquare(w);
        // The origin slides by q along z: + w' x z q + w x (w x z q) + 2 w x z q' + z q''.
        const S two_v = 2.0 * v(j);
        acc = Vector3<S>(aj.x() + (dw.y() + wsq.xz) * q(j) + w.y() * two_v,
                         aj.y() + (wsq.yz - dw.x()) * q(j) - w.x() * two_v,
                         aj.z() + wsq.zz * q(j) + a(j));
      }
    }

    // Newton-Euler equations of body i at its origin.
    const Inertia& inertia = bodies[i].inertia;
    if (inertia.mass == 0.0) {  // massless (the model build rejects inertia without mass)
      ws.force[i] = zero3<S>();
      ws.moment[i] = zero3<S>();
    } else {
      const Eigen::Vector3d h = inertia.mass * inertia.com;
      ws.force[i] = constScale(inertia.mass, acc) + crossConst(dw, h) + applyOmegaSquare(wsq, h);
      ws.moment[i] = constMul(inertia.rotational, dw) + gyroscopic(wsq, inertia.rotational) +
                     constCross(inertia.com, ws.force[i]);
    }
  }

  // The root body: at rest, its weight only.
  {
    const Inertia& inertia = bodies[0].inertia;
    const Eigen::Vector3d f0 = inertia.mass * minus_g;
    ws.force[0] = constant3<S>(f0);
    ws.moment[0] = constant3<S>(cross<double>(inertia.com, f0));
  }

  // Backward pass: accumulate each body's wrench into its parent's.
  for (int j = n - 1; j >= 0; --j) {
    const Joint& joint = joints[j];
    const int i = j + 1;
    const int p = joint.parent_body;
    const Vector3<S>& f = ws.force[i];
    const Vector3<S>& m = ws.moment[i];
    Vector3<S> fr, mr;  // the wrench in the joint frame at q = 0
    if (joint.type == JointType::revolute) {
      data.tau(j) = m.z();
      const S& s = ws.sin_q[j];
      const S& c = ws.cos_q[j];
      // Rz(q) x = (c x - s y, s x + c y, z).
      fr = Vector3<S>(c * f.x() - s * f.y(), s * f.x() + c * f.y(), f.z());
      mr = Vector3<S>(c * m.x() - s * m.y(), s * m.x() + c * m.y(), m.z());
    } else {
      data.tau(j) = f.z();
      fr = f;
      // Moment about the joint-frame origin: n + (z q) x f.
      mr = Vector3<S>(m.x() - q(j) * f.y(), m.y() + q(j) * f.x(), m.z());
    }
    const Vector3<S> fp = constMul(joint.placement.rotation, fr);
    const Vector3<S> mp =
        constMul(joint.placement.rotation, mr) + constCross(joint.placement.translation, fp);
    ws.force[p] += fp;
    ws.moment[p] += mp;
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
