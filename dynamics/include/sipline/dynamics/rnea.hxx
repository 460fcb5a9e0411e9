// Definitions of rnea.hpp (included at its bottom).
#pragma once

#include <cstddef>
#include <span>
#include <type_traits>

#include "sipline/dynamics/detail/body_terms.hpp"
#include "sipline/dynamics/detail/checks.hpp"
#include "sipline/dynamics/detail/coordinates.hpp"
#include "sipline/dynamics/detail/inplace.hpp"
#include "sipline/dynamics/rnea.hpp"

namespace sipline {

namespace dynamics::detail {

// Forward pass, joint j whose parent is the root body (at rest: w_p = w'_p = 0, a_p = -g, so
// the terms are constants times q's sine and cosine): w, w', a and Q(w) of body j + 1.
template <class S>
void rneaForwardFromRoot(const Model& model, Data<S>& data, int j, const S& q, const S& v,
                         const S& a) {
  auto& ws = data.workspace;
  const int i = j + 1;
  const Joint& joint = model.treeJoints()[j];
  const Eigen::Vector3d minus_g = -model.gravity();
  const Eigen::Vector3d aj = constTransposeTimes(joint.placement.rotation, minus_g);
  Vector3<S>& acc = ws.acc[i];
  if (joint.type == JointType::revolute) {
    sinCos(q, ws.sin_q[j], ws.cos_q[j]);
    const S& s = ws.sin_q[j];
    const S& c = ws.cos_q[j];
    ws.omega[i] = Vector3<S>(S(0.0), S(0.0), v);
    ws.domega[i] = Vector3<S>(S(0.0), S(0.0), a);
    // Rz(q)^T aj
    acc.x() = aj.x() * c;
    addTerm(acc.x(), aj.y(), s);
    acc.y() = aj.y() * c;
    addTerm(acc.y(), -aj.x(), s);
    acc.z() = S(aj.z());
    setOmegaSquareAboutZ(ws.omega_square[i], v);
  } else {
    ws.omega[i] = zero3<S>();
    ws.domega[i] = zero3<S>();
    acc = Vector3<S>(S(aj.x()), S(aj.y()), aj.z() + a);
    ws.omega_square[i] = OmegaSquare<S>{S(0.0), S(0.0), S(0.0), S(0.0), S(0.0), S(0.0)};
  }
}

// Forward pass, joint j whose parent p is a moving body: w, w', a and Q(w) of body j + 1 from
// those of p through the constant placement (R, t) and the joint motion.
template <class S>
void rneaForwardFromBody(const Model& model, Data<S>& data, int j, const S& q, const S& v,
                         const S& a) {
  auto& ws = data.workspace;
  const int i = j + 1;
  const Joint& joint = model.treeJoints()[j];
  const int p = joint.parent_body;
  const Eigen::Matrix3d& rot = joint.placement.rotation;
  const Eigen::Vector3d& t = joint.placement.translation;
  Vector3<S>& w = ws.omega[i];
  Vector3<S>& dw = ws.domega[i];
  Vector3<S>& acc = ws.acc[i];
  OmegaSquare<S>& wsq = ws.omega_square[i];
  // The joint frame at q = 0 is fixed in the parent: its angular velocity and acceleration
  // R^T w_p, R^T w'_p and its origin's acceleration R^T (a_p + w'_p x t + w_p x (w_p x t)).
  setConstMulT(w, rot, ws.omega[p]);
  setConstMulT(dw, rot, ws.domega[p]);
  if (t.x() == 0.0 && t.y() == 0.0 && t.z() == 0.0) {
    setConstMulT(acc, rot, ws.acc[p]);
  } else {
    Vector3<S>& point_acc = ws.scratch;  // acceleration of the joint origin, parent axes
    point_acc = ws.acc[p];
    addCrossConst(point_acc, ws.domega[p], t);
    addOmegaSquare(point_acc, ws.omega_square[p], t);
    setConstMulT(acc, rot, point_acc);
  }
  if (joint.type == JointType::revolute) {
    sinCos(q, ws.sin_q[j], ws.cos_q[j]);
    const S& s = ws.sin_q[j];
    const S& c = ws.cos_q[j];
    rotateZTransposed(w, c, s);
    w.z() += v;
    rotateZTransposed(dw, c, s);
    dw.x() += w.y() * v;  // + w x z q'
    dw.y() -= w.x() * v;
    dw.z() += a;
    rotateZTransposed(acc, c, s);
    setOmegaSquare(wsq, w, ws.omega_square_use[i]);
  } else {
    setOmegaSquare(wsq, w, ws.omega_square_use[i]);
    // The origin slides by q along z: + w' x z q + w x (w x z q) + 2 w x z q' + z q''.
    const S two_v = 2.0 * v;
    S kx = dw.y();
    kx += wsq.xz;
    acc.x() += kx * q;
    acc.x() += w.y() * two_v;
    S ky = wsq.yz;
    ky -= dw.x();
    acc.y() += ky * q;
    acc.y() -= w.x() * two_v;
    acc.z() -= wsq.szz * q;
    acc.z() += a;
  }
}

// Newton-Euler equations of moving body i at its origin, from its w, w', a and Q(w):
//   F = m a + w' x (m c) + w x (w x (m c)),  N = I_c w' + w x (I_c w) + c x F.
template <class S>
void rneaBodyWrench(const Model& model, Data<S>& data, int i) {
  auto& ws = data.workspace;
  const Inertia& inertia = model.bodies()[i].inertia;
  Vector3<S>& force = ws.force[i];
  Vector3<S>& moment = ws.moment[i];
  if (inertia.mass == 0.0 && inertia.rotational == Eigen::Matrix3d::Zero()) {  // no inertia
    force = zero3<S>();
    moment = zero3<S>();
    return;
  }
  const Eigen::Vector3d h = inertia.mass * inertia.com;
  if constexpr (kCheapScalar<S>) {
    // Cheap Scalars compute every constant product (no per-coefficient tests); a centre of
    // mass at the origin or a diagonal inertia (the usual URDF inertials) drop whole blocks of
    // zero terms instead, with the same sums (adding 0 x changes nothing but a zero's sign).
    const Eigen::Matrix3d& rot = inertia.rotational;
    const bool at_origin =
        inertia.com.x() == 0.0 && inertia.com.y() == 0.0 && inertia.com.z() == 0.0;
    const bool diagonal = rot(0, 1) == 0.0 && rot(0, 2) == 0.0 && rot(1, 2) == 0.0 &&
                          rot(1, 0) == 0.0 && rot(2, 0) == 0.0 && rot(2, 1) == 0.0;
    setScaled(force, inertia.mass, ws.acc[i]);
    if (!at_origin) {
      addCrossConst(force, ws.domega[i], h);
      addOmegaSquare(force, ws.omega_square[i], h);
    }
    if (diagonal) {
      // I w' + w x (I w) for I = diag(a, b, c): (a w'_x + (c - b) yz, b w'_y + (a - c) xz,
      // c w'_z + (b - a) xy), addGyroscopic's terms without its zero coefficients.
      const OmegaSquare<S>& q = ws.omega_square[i];
      const Vector3<S>& dw = ws.domega[i];
      const double a = rot(0, 0), b = rot(1, 1), c = rot(2, 2);
      moment.x() = a * dw.x();
      moment.x() += (c - b) * q.yz;
      moment.y() = b * dw.y();
      moment.y() += (a - c) * q.xz;
      moment.z() = c * dw.z();
      moment.z() += (b - a) * q.xy;
    } else {
      setConstMul(moment, rot, ws.domega[i]);
      addGyroscopic(moment, ws.omega_square[i], rot);
    }
    if (!at_origin) addConstCross(moment, inertia.com, force);
    return;
  }
  setScaled(force, inertia.mass, ws.acc[i]);
  addCrossConst(force, ws.domega[i], h);
  addOmegaSquare(force, ws.omega_square[i], h);
  setConstMul(moment, inertia.rotational, ws.domega[i]);
  addGyroscopic(moment, ws.omega_square[i], inertia.rotational);
  addConstCross(moment, inertia.com, force);
}

// Forward pass: the motion of every body from its parent's (parents precede children), then
// its own Newton-Euler wrench. The root body is at rest; gravity enters as the upward
// acceleration -g of the root.
template <class S>
void rneaForwardPass(const Model& model, Data<S>& data, const Eigen::Ref<const VectorX<S>>& q,
                     const Eigen::Ref<const VectorX<S>>& v, const Eigen::Ref<const VectorX<S>>& a) {
  const int n = model.numTreeJoints();
  for (int j = 0; j < n; ++j) {
    if (model.treeJoints()[j].parent_body == 0) {
      rneaForwardFromRoot(model, data, j, q(j), v(j), a(j));
    } else {
      rneaForwardFromBody(model, data, j, q(j), v(j), a(j));
    }
    rneaBodyWrench(model, data, j + 1);
  }
}

// The root body's own wrench: at rest, its weight only.
template <class S>
void rneaRootBodyWrench(const Model& model, Data<S>& data) {
  const Inertia& inertia = model.bodies()[0].inertia;
  const Eigen::Vector3d minus_g = -model.gravity();
  const Eigen::Vector3d f0 = inertia.mass * minus_g;
  data.workspace.force[0] = constant3<S>(f0);
  data.workspace.moment[0] = constant3<S>(cross<double>(inertia.com, f0));
}

// Backward pass: the wrench from the parent on body i is its own plus its children's; read the
// tree joint's torque from it (into `tau`), move it to the parent's frame and add it there. The
// children (higher indices) are done first.
template <class S>
void rneaBackwardPass(const Model& model, Data<S>& data, const Eigen::Ref<const VectorX<S>>& q,
                      VectorX<S>& tau) {
  auto& ws = data.workspace;
  for (int j = model.numTreeJoints() - 1; j >= 0; --j) {
    const Joint& joint = model.treeJoints()[j];
    const int i = j + 1;
    const int p = joint.parent_body;
    Vector3<S>& f = ws.force[i];
    Vector3<S>& m = ws.moment[i];
    // To the joint frame at q = 0 (in place: the body's wrench is not needed afterwards).
    if (joint.type == JointType::revolute) {
      tau(j) = m.z();
      rotateZ(f, ws.cos_q[j], ws.sin_q[j]);
      rotateZ(m, ws.cos_q[j], ws.sin_q[j]);
    } else {
      tau(j) = f.z();
      // Moment about the joint frame's origin: n + (z q) x f.
      m.x() -= q(j) * f.y();
      m.y() += q(j) * f.x();
    }
    // To the parent: f_p += R f, n_p += R n + t x (R f) = R (n + (R^T t) x f).
    const Eigen::Vector3d t_local =
        constTransposeTimes(joint.placement.rotation, joint.placement.translation);
    addConstCross(m, t_local, f);
    addConstMul(ws.force[p], joint.placement.rotation, f);
    addConstMul(ws.moment[p], joint.placement.rotation, m);
  }
}

// The generalized forces of a model with mimic joints, by virtual work: the tree torques tau_t
// do work tau_t . dq_t = sum_k (tau_t[k] + sum over mimics m of k: multiplier_m tau_t[m]) dq_k.
template <class S>
void rneaGeneralizedForces(const Model& model, Data<S>& data) {
  const std::vector<Joint>& tree = model.treeJoints();
  for (int k = 0; k < model.nv(); ++k) data.tau(k) = data.tree_tau(model.joints()[k].body - 1);
  for (std::size_t j = 0; j < tree.size(); ++j) {
    if (!tree[j].mimic) continue;
    addTerm(data.tau(tree[j].coordinate), tree[j].multiplier,
            data.tree_tau(static_cast<Eigen::Index>(j)));
  }
}

// The external wrenches, subtracted from the Newton-Euler wrench of their bodies (body axes,
// about the body origin): with the frame at (R, p) in its body, the wrench (f, n) at the frame
// is (R f, R n + p x R f) at the body origin. Constant maps: no Scalar x Scalar product.
template <class S>
void rneaSubtractExternal(const Model& model, Data<S>& data,
                          std::span<const ExternalWrench<S>> external) {
  auto& ws = data.workspace;
  for (const ExternalWrench<S>& e : external) {
    const Frame& frame = model.frames()[static_cast<std::size_t>(e.frame)];
    const std::size_t b = static_cast<std::size_t>(frame.body);
    const Eigen::Matrix3d minus_r = -frame.placement.rotation;
    const Eigen::Vector3d& p = frame.placement.translation;
    Eigen::Matrix3d p_cross;
    p_cross << 0.0, -p.z(), p.y(), p.z(), 0.0, -p.x(), -p.y(), p.x(), 0.0;
    const Eigen::Matrix3d minus_pr = p_cross * minus_r;  // -(p x R .)
    addConstMul(ws.force[b], minus_r, e.wrench.linear);
    addConstMul(ws.moment[b], minus_r, e.wrench.angular);
    addConstMul(ws.moment[b], minus_pr, e.wrench.linear);
  }
}

template <class Scalar>
void checkExternal(const char* function, const Model& model,
                   std::span<const ExternalWrench<Scalar>> external) {
  for (const ExternalWrench<Scalar>& e : external) checkFrame(function, model, e.frame);
}

template <class Scalar>
void rneaImpl(const Model& model, Data<Scalar>& data, const Eigen::Ref<const VectorX<Scalar>>& q,
              const Eigen::Ref<const VectorX<Scalar>>& v,
              const Eigen::Ref<const VectorX<Scalar>>& a,
              std::span<const ExternalWrench<Scalar>> external) {
  if (model.hasMimicJoints()) {
    auto& ws = data.workspace;
    expandCoordinates(model, q, ws.tree_q, true);
    expandCoordinates(model, v, ws.tree_v, false);
    expandCoordinates(model, a, ws.tree_a, false);
    rneaForwardPass<Scalar>(model, data, ws.tree_q, ws.tree_v, ws.tree_a);
    rneaRootBodyWrench(model, data);
    rneaSubtractExternal(model, data, external);
    rneaBackwardPass<Scalar>(model, data, ws.tree_q, data.tree_tau);
    rneaGeneralizedForces(model, data);
  } else {
    rneaForwardPass(model, data, q, v, a);
    rneaRootBodyWrench(model, data);
    rneaSubtractExternal(model, data, external);
    rneaBackwardPass(model, data, q, data.tau);
    data.tree_tau = data.tau;
  }
  // The root wrench: what the ground exerts on the root body, the sum of all (less the external
  // wrenches).
  data.root_wrench.linear = data.workspace.force[0];
  data.root_wrench.angular = data.workspace.moment[0];
}

}  // namespace dynamics::detail

template <class Scalar, class DerivedQ, class DerivedV, class DerivedA>
const VectorX<Scalar>& rnea(const Model& model, Data<Scalar>& data,
                            const Eigen::MatrixBase<DerivedQ>& q,
                            const Eigen::MatrixBase<DerivedV>& v,
                            const Eigen::MatrixBase<DerivedA>& a) {
  static_assert(std::is_same_v<typename DerivedQ::Scalar, Scalar> &&
                    std::is_same_v<typename DerivedV::Scalar, Scalar> &&
                    std::is_same_v<typename DerivedA::Scalar, Scalar>,
                "rnea: q, v, a must have the Data's Scalar type");
  dynamics::detail::checkData("sipline::rnea", model, data);
  dynamics::detail::checkVector("sipline::rnea", "q", q, model.nq());
  dynamics::detail::checkVector("sipline::rnea", "v", v, model.nv());
  dynamics::detail::checkVector("sipline::rnea", "a", a, model.nv());
  dynamics::detail::rneaImpl<Scalar>(model, data, q, v, a);
  return data.tau;
}

template <class Scalar, class DerivedQ, class DerivedV, class DerivedA>
const VectorX<Scalar>& rnea(
    const Model& model, Data<Scalar>& data, const Eigen::MatrixBase<DerivedQ>& q,
    const Eigen::MatrixBase<DerivedV>& v, const Eigen::MatrixBase<DerivedA>& a,
    std::type_identity_t<std::span<const ExternalWrench<Scalar>>> external) {
  static_assert(std::is_same_v<typename DerivedQ::Scalar, Scalar> &&
                    std::is_same_v<typename DerivedV::Scalar, Scalar> &&
                    std::is_same_v<typename DerivedA::Scalar, Scalar>,
                "rnea: q, v, a must have the Data's Scalar type");
  dynamics::detail::checkData("sipline::rnea", model, data);
  dynamics::detail::checkVector("sipline::rnea", "q", q, model.nq());
  dynamics::detail::checkVector("sipline::rnea", "v", v, model.nv());
  dynamics::detail::checkVector("sipline::rnea", "a", a, model.nv());
  dynamics::detail::checkExternal("sipline::rnea", model, external);
  dynamics::detail::rneaImpl<Scalar>(model, data, q, v, a, external);
  return data.tau;
}

template <class Scalar, class DerivedQ, class DerivedV, class DerivedA, class DerivedJ>
TorqueDerivative<Scalar> rneaDerivative(const Model& model, Data<Dual<Scalar>>& data,
                                        const Eigen::MatrixBase<DerivedQ>& q,
                                        const Eigen::MatrixBase<DerivedV>& v,
                                        const Eigen::MatrixBase<DerivedA>& a,
                                        const Eigen::MatrixBase<DerivedJ>& jerk) {
  return rneaDerivative(model, data, q, v, a, jerk,
                        std::span<const ExternalWrench<Dual<Scalar>>>{});
}

template <class Scalar, class DerivedQ, class DerivedV, class DerivedA, class DerivedJ>
TorqueDerivative<Scalar> rneaDerivative(
    const Model& model, Data<Dual<Scalar>>& data, const Eigen::MatrixBase<DerivedQ>& q,
    const Eigen::MatrixBase<DerivedV>& v, const Eigen::MatrixBase<DerivedA>& a,
    const Eigen::MatrixBase<DerivedJ>& jerk,
    std::type_identity_t<std::span<const ExternalWrench<Dual<Scalar>>>> external) {
  static_assert(std::is_same_v<typename DerivedQ::Scalar, Scalar> &&
                    std::is_same_v<typename DerivedV::Scalar, Scalar> &&
                    std::is_same_v<typename DerivedA::Scalar, Scalar> &&
                    std::is_same_v<typename DerivedJ::Scalar, Scalar>,
                "rneaDerivative: q, v, a, jerk must have the Scalar type of Data<Dual<Scalar>>");
  dynamics::detail::checkData("sipline::rneaDerivative", model, data);
  dynamics::detail::checkVector("sipline::rneaDerivative", "q", q, model.nq());
  dynamics::detail::checkVector("sipline::rneaDerivative", "v", v, model.nv());
  dynamics::detail::checkVector("sipline::rneaDerivative", "a", a, model.nv());
  dynamics::detail::checkVector("sipline::rneaDerivative", "jerk", jerk, model.nv());
  dynamics::detail::checkExternal("sipline::rneaDerivative", model, external);
  auto& ws = data.workspace;
  const int n = model.nv();
  for (int j = 0; j < n; ++j) {
    ws.q(j) = Dual<Scalar>(q(j), v(j));
    ws.v(j) = Dual<Scalar>(v(j), a(j));
    ws.a(j) = Dual<Scalar>(a(j), jerk(j));
  }
  dynamics::detail::rneaImpl<Dual<Scalar>>(model, data, ws.q, ws.v, ws.a, external);
  TorqueDerivative<Scalar> r;
  r.tau.resize(n);
  r.tau_dot.resize(n);
  for (int j = 0; j < n; ++j) {
    r.tau(j) = data.tau(j).value;
    r.tau_dot(j) = data.tau(j).tangent;
  }
  if (model.hasMimicJoints()) {
    const int t = model.numTreeJoints();
    r.tree_tau.resize(t);
    r.tree_tau_dot.resize(t);
    for (int j = 0; j < t; ++j) {
      r.tree_tau(j) = data.tree_tau(j).value;
      r.tree_tau_dot(j) = data.tree_tau(j).tangent;
    }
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
