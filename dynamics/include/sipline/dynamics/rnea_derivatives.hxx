// Definitions of rnea_derivatives.hpp (included at its bottom).
#pragma once

#include <span>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "sipline/dynamics/detail/checks.hpp"
#include "sipline/dynamics/detail/coordinates.hpp"
#include "sipline/dynamics/dual.hpp"
#include "sipline/dynamics/rnea_derivatives.hpp"

namespace sipline {

template <class Scalar>
DerivativeData<Scalar>::DerivativeData(const Model& model)
    : num_joints(model.nv()),
      num_tree_joints(model.numTreeJoints()),
      num_bodies(model.numBodies()),
      num_frames(model.numFrames()) {
  const Scalar zero(0.0);
  const int n = num_joints;
  const int t = num_tree_joints;
  const Vector6<Scalar> zero6 = Vector6<Scalar>::Constant(zero);
  const Matrix6<Scalar> zero66 = Matrix6<Scalar>::Constant(zero);
  const Vector3<Scalar> zero3(zero, zero, zero);
  tau = VectorX<Scalar>::Constant(n, zero);
  tree_tau = VectorX<Scalar>::Constant(t, zero);
  root_wrench = Force<Scalar>{zero3, zero3};
  dtau_dq = dtau_dv = dtau_da = MatrixX<Scalar>::Constant(n, n, zero);
  if (model.hasMimicJoints()) {
    dtree_tau_dq = dtree_tau_dv = dtree_tau_da = MatrixX<Scalar>::Constant(t, n, zero);
  }
  dwrench_dq = dwrench_dv = dwrench_da = Matrix6X<Scalar>::Constant(6, n, zero);
  body_placements.assign(num_bodies, Placement<Scalar>::identity());
  auto& ws = workspace;
  ws.tree_q = ws.tree_v = ws.tree_a = VectorX<Scalar>::Constant(t, zero);
  ws.axis.assign(t, zero6);
  ws.psi.assign(t, zero6);
  ws.alpha.assign(t, zero6);
  ws.velocity.assign(num_bodies, zero6);
  ws.acceleration.assign(num_bodies, zero6);
  ws.force.assign(num_bodies, zero6);
  ws.inertia.assign(num_bodies, zero66);
  ws.inertia_change.assign(num_bodies, zero66);
  if (model.hasMimicJoints()) {
    ws.tree_dq = ws.tree_dv = ws.tree_da = MatrixX<Scalar>::Constant(t, t, zero);
    ws.tree_wq = ws.tree_wv = ws.tree_wa = Matrix6X<Scalar>::Constant(6, t, zero);
  }
}

namespace dynamics::detail {

template <class S>
inline void checkDerivativeData(const char* function, const Model& model,
                                const DerivativeData<S>& data) {
  if (data.num_joints != model.nv() || data.num_tree_joints != model.numTreeJoints() ||
      data.num_bodies != model.numBodies() || data.num_frames != model.numFrames()) {
    throwDataError(function, data.num_joints, data.num_frames, model);
  }
}

template <class S>
inline Vector3<S> cross3(const Vector3<S>& a, const Vector3<S>& b) {
  return Vector3<S>(a.y() * b.z() - a.z() * b.y(), a.z() * b.x() - a.x() * b.z(),
                    a.x() * b.y() - a.y() * b.x());
}

// m x x for motions m = (v, w), x = (v', w'): (w x v' + v x w', w x w').
template <class S>
inline Vector6<S> motionCross(const Vector6<S>& m, const Vector6<S>& x) {
  const Vector3<S> v = m.template head<3>(), w = m.template tail<3>();
  const Vector3<S> xv = x.template head<3>(), xw = x.template tail<3>();
  Vector6<S> r;
  r.template head<3>() = cross3<S>(w, xv) + cross3<S>(v, xw);
  r.template tail<3>() = cross3<S>(w, xw);
  return r;
}

// m x* F for a motion m = (v, w) and a force F = (f, n): (w x f, w x n + v x f).
template <class S>
inline Vector6<S> forceCross(const Vector6<S>& m, const Vector6<S>& x) {
  const Vector3<S> v = m.template head<3>(), w = m.template tail<3>();
  const Vector3<S> f = x.template head<3>(), n = x.template tail<3>();
  Vector6<S> r;
  r.template head<3>() = cross3<S>(w, f);
  r.template tail<3>() = cross3<S>(w, n) + cross3<S>(v, f);
  return r;
}

// x . y
template <class S>
inline S dot6(const Vector6<S>& x, const Vector6<S>& y) {
  S r = x(0) * y(0);
  for (int k = 1; k < 6; ++k) r += x(k) * y(k);
  return r;
}

// m x, and m^T x (dense products for plain floating point, coefficient loops otherwise).
template <class S>
inline Vector6<S> mul6(const Matrix6<S>& m, const Vector6<S>& x) {
  if constexpr (kPlainScalar<S>) {
    return m * x;
  } else {
    Vector6<S> r;
    for (int i = 0; i < 6; ++i) {
      S s = m(i, 0) * x(0);
      for (int k = 1; k < 6; ++k) s += m(i, k) * x(k);
      r(i) = std::move(s);
    }
    return r;
  }
}
template <class S>
inline Vector6<S> mul6T(const Matrix6<S>& m, const Vector6<S>& x) {
  if constexpr (kPlainScalar<S>) {
    return m.transpose() * x;
  } else {
    Vector6<S> r;
    for (int i = 0; i < 6; ++i) {
      S s = m(0, i) * x(0);
      for (int k = 1; k < 6; ++k) s += m(k, i) * x(k);
      r(i) = std::move(s);
    }
    return r;
  }
}

// The spatial inertia of body b in the root frame at the root origin, (linear, angular) order:
//   [[m 1, -m [c]x], [m [c]x, I_c - m [c]x [c]x]],  c and I_c in root axes.
template <class S>
Matrix6<S> rootFrameInertia(const Inertia& inertia, const Placement<S>& placement) {
  const Matrix3<S>& rot = placement.rotation;
  const double m = inertia.mass;
  Vector3<S> c;
  for (int r = 0; r < 3; ++r) {
    S x = placement.translation(r);
    for (int k = 0; k < 3; ++k) x += inertia.com(k) * rot(r, k);
    c(r) = std::move(x);
  }
  Matrix3<S> tmp;  // R I_c
  for (int r = 0; r < 3; ++r) {
    for (int k = 0; k < 3; ++k) {
      S x = inertia.rotational(0, k) * rot(r, 0);
      x += inertia.rotational(1, k) * rot(r, 1);
      x += inertia.rotational(2, k) * rot(r, 2);
      tmp(r, k) = std::move(x);
    }
  }
  Matrix6<S> out;
  const Vector3<S> mc(m * c.x(), m * c.y(), m * c.z());
  S mc_dot_c = mc.x() * c.x();
  mc_dot_c += mc.y() * c.y();
  mc_dot_c += mc.z() * c.z();
  for (int r = 0; r < 3; ++r) {
    for (int k = 0; k < 3; ++k) {
      S x = tmp(r, 0) * rot(k, 0);  // (R I_c R^T)(r, k)
      x += tmp(r, 1) * rot(k, 1);
      x += tmp(r, 2) * rot(k, 2);
      // - m [c]x [c]x = m (|c|^2 1 - c c^T)
      x -= mc(r) * c(k);
      if (r == k) x += mc_dot_c;
      out(3 + r, 3 + k) = std::move(x);
      out(r, k) = S(r == k ? m : 0.0);
    }
  }
  // m [c]x in the lower-left block, its transpose -m [c]x upper right.
  const S zero(0.0);
  Matrix3<S> mcx;
  mcx(0, 0) = zero;
  mcx(0, 1) = -mc.z();
  mcx(0, 2) = mc.y();
  mcx(1, 0) = mc.z();
  mcx(1, 1) = zero;
  mcx(1, 2) = -mc.x();
  mcx(2, 0) = -mc.y();
  mcx(2, 1) = mc.x();
  mcx(2, 2) = zero;
  for (int r = 0; r < 3; ++r) {
    for (int k = 0; k < 3; ++k) {
      out(3 + r, k) = mcx(r, k);
      out(r, 3 + k) = -mcx(r, k);
    }
  }
  return out;
}

// B = v x* I - I (v x) + (h)x*, h = I v: as (v x*) I + ((v x*) I)^T (I symmetric) plus the
// momentum's force-cross matrix [[0, -[h_f]x], [-[h_f]x, -[h_n]x]].
template <class S>
Matrix6<S> inertiaChange(const Matrix6<S>& inertia, const Vector6<S>& v, const Vector6<S>& h) {
  Matrix6<S> p;
  for (int c = 0; c < 6; ++c) {
    const Vector6<S> col = inertia.col(c);
    p.col(c) = forceCross<S>(v, col);
  }
  Matrix6<S> out;
  for (int r = 0; r < 6; ++r) {
    for (int c = 0; c < 6; ++c) out(r, c) = p(r, c) + p(c, r);
  }
  const S& fx = h(0);
  const S& fy = h(1);
  const S& fz = h(2);
  const S& nx = h(3);
  const S& ny = h(4);
  const S& nz = h(5);
  // -[h_f]x at (0..2, 3..5) and (3..5, 0..2); -[h_n]x at (3..5, 3..5).
  out(0, 4) += fz;
  out(0, 5) -= fy;
  out(1, 3) -= fz;
  out(1, 5) += fx;
  out(2, 3) += fy;
  out(2, 4) -= fx;
  out(3, 1) += fz;
  out(3, 2) -= fy;
  out(4, 0) -= fz;
  out(4, 2) += fx;
  out(5, 0) += fy;
  out(5, 1) -= fx;
  out(3, 4) += nz;
  out(3, 5) -= ny;
  out(4, 3) -= nz;
  out(4, 5) += nx;
  out(5, 3) += ny;
  out(5, 4) -= nx;
  return out;
}

template <class S>
void derivativesForwardPass(const Model& model, DerivativeData<S>& data,
                            const Eigen::Ref<const VectorX<S>>& q,
                            const Eigen::Ref<const VectorX<S>>* v,
                            const Eigen::Ref<const VectorX<S>>* a) {
  auto& ws = data.workspace;
  const S zero(0.0);
  const std::vector<Joint>& tree = model.treeJoints();
  const int t = model.numTreeJoints();
  expandCoordinates(model, q, ws.tree_q, true);
  if (v != nullptr) expandCoordinates(model, *v, ws.tree_v, false);
  if (a != nullptr) expandCoordinates(model, *a, ws.tree_a, false);
  ws.have_velocity = v != nullptr;

  // The root body: at rest, accelerating upwards by -g; its wrench is its weight.
  const Eigen::Vector3d minus_g = -model.gravity();
  ws.velocity[0] = Vector6<S>::Constant(zero);
  for (int k = 0; k < 3; ++k) {
    ws.acceleration[0](k) = S(minus_g(k));
    ws.acceleration[0](3 + k) = zero;
  }
  if (a != nullptr) {
    const Inertia& in0 = model.bodies()[0].inertia;
    const Eigen::Vector3d f0 = in0.mass * minus_g;
    const Eigen::Vector3d n0 = cross3<double>(in0.com, f0);
    for (int k = 0; k < 3; ++k) {
      ws.force[0](k) = S(f0(k));
      ws.force[0](3 + k) = S(n0(k));
    }
  }

  for (int j = 0; j < t; ++j) {
    const Joint& joint = tree[j];
    const int i = j + 1;
    const int p = joint.parent_body;
    const Placement<S>& op = data.body_placements[p];
    Placement<S>& om = data.body_placements[i];
    const Eigen::Matrix3d& rj = joint.placement.rotation;
    const Eigen::Vector3d& tj = joint.placement.translation;
    // oM_i = oM_p (R, t) Rz(q) or Tz(q).
    Matrix3<S> m;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) {
        S x = rj(0, c) * op.rotation(r, 0);
        x += rj(1, c) * op.rotation(r, 1);
        x += rj(2, c) * op.rotation(r, 2);
        m(r, c) = std::move(x);
      }
      S x = op.translation(r);
      for (int k = 0; k < 3; ++k) x += tj(k) * op.rotation(r, k);
      om.translation(r) = std::move(x);
    }
    const S& qj = ws.tree_q(j);
    Vector6<S>& axis = ws.axis[j];
    if (joint.type == JointType::revolute) {
      S s(0.0), c(0.0);
      sinCos(qj, s, c);
      for (int r = 0; r < 3; ++r) {
        om.rotation(r, 0) = c * m(r, 0) + s * m(r, 1);
        om.rotation(r, 1) = c * m(r, 1) - s * m(r, 0);
        om.rotation(r, 2) = m(r, 2);
      }
      const Vector3<S> z = om.rotation.col(2);
      axis.template head<3>() = cross3<S>(om.translation, z);
      axis.template tail<3>() = z;
    } else {
      om.rotation = m;
      for (int r = 0; r < 3; ++r) {
        om.translation(r) += m(r, 2) * qj;
        axis(r) = m(r, 2);
        axis(3 + r) = zero;
      }
    }
    if (v == nullptr) continue;
    const S& vj = ws.tree_v(j);
    ws.psi[j] = motionCross<S>(ws.velocity[p], axis);
    ws.velocity[i] = ws.velocity[p] + axis * vj;
    if (a == nullptr) continue;
    const S& aj = ws.tree_a(j);
    ws.acceleration[i] = ws.acceleration[p] + axis * aj + ws.psi[j] * vj;
    ws.alpha[j] =
        motionCross<S>(ws.acceleration[p], axis) + motionCross<S>(ws.velocity[p], ws.psi[j]);
    const Inertia& inertia = model.bodies()[i].inertia;
    if (inertia.mass == 0.0 && inertia.rotational == Eigen::Matrix3d::Zero()) {
      ws.inertia[i] = Matrix6<S>::Constant(zero);
      ws.inertia_change[i] = Matrix6<S>::Constant(zero);
      ws.force[i] = Vector6<S>::Constant(zero);
      continue;
    }
    ws.inertia[i] = rootFrameInertia<S>(inertia, om);
    const Vector6<S> h = mul6<S>(ws.inertia[i], ws.velocity[i]);
    ws.force[i] = mul6<S>(ws.inertia[i], ws.acceleration[i]) + forceCross<S>(ws.velocity[i], h);
    ws.inertia_change[i] = inertiaChange<S>(ws.inertia[i], ws.velocity[i], h);
  }
}

// Columns Fq, Fv, Fa of joint j (the derivatives of its subtree's wrench), then the entries of
// row and column j against every ancestor; composites accumulated into the parent.
template <class S>
void derivativesBackwardPass(const Model& model, DerivativeData<S>& data) {
  auto& ws = data.workspace;
  const S zero(0.0);
  const std::vector<Joint>& tree = model.treeJoints();
  const int t = model.numTreeJoints();
  // Without mimic joints the tree joints are the coordinates: write the results in place.
  const bool mimic = model.hasMimicJoints();
  MatrixX<S>& dq = mimic ? ws.tree_dq : data.dtau_dq;
  MatrixX<S>& dv = mimic ? ws.tree_dv : data.dtau_dv;
  MatrixX<S>& da = mimic ? ws.tree_da : data.dtau_da;
  Matrix6X<S>& wq = mimic ? ws.tree_wq : data.dwrench_dq;
  Matrix6X<S>& wv = mimic ? ws.tree_wv : data.dwrench_dv;
  Matrix6X<S>& wa = mimic ? ws.tree_wa : data.dwrench_da;
  dq.setConstant(zero);
  dv.setConstant(zero);
  da.setConstant(zero);
  for (int j = t - 1; j >= 0; --j) {
    const int i = j + 1;
    const int p = tree[j].parent_body;
    const Vector6<S>& axis = ws.axis[j];
    const Vector6<S>& f = ws.force[i];
    const Matrix6<S>& ic = ws.inertia[i];
    const Matrix6<S>& bc = ws.inertia_change[i];
    data.tree_tau(j) = dot6<S>(axis, f);
    const Vector6<S> two_psi = ws.psi[j] * S(2.0);
    const Vector6<S> fa = mul6<S>(ic, axis);
    const Vector6<S> fv = mul6<S>(ic, two_psi) + mul6<S>(bc, axis);
    const Vector6<S> fq =
        forceCross<S>(axis, f) + mul6<S>(ic, ws.alpha[j]) + mul6<S>(bc, ws.psi[j]);
    const Vector6<S> u = fa;  // Ic S_j (Ic symmetric)
    const Vector6<S> w = mul6T<S>(bc, axis);
    wq.col(j) = fq;
    wv.col(j) = fv;
    wa.col(j) = fa;
    for (int k = j; k >= 0; k = tree[k].parent_body - 1) {
      const Vector6<S>& sk = ws.axis[k];
      dq(k, j) = dot6<S>(sk, fq);
      dv(k, j) = dot6<S>(sk, fv);
      da(k, j) = dot6<S>(sk, fa);
      if (k == j) continue;
      dq(j, k) = dot6<S>(u, ws.alpha[k]) + dot6<S>(w, ws.psi[k]);
      dv(j, k) = S(2.0) * dot6<S>(u, ws.psi[k]) + dot6<S>(w, sk);
      da(j, k) = dot6<S>(u, sk);
    }
    ws.force[p] += f;
    if (p != 0) {
      ws.inertia[p] += ic;
      ws.inertia_change[p] += bc;
    }
  }
  for (int k = 0; k < 3; ++k) {
    data.root_wrench.linear(k) = ws.force[0](k);
    data.root_wrench.angular(k) = ws.force[0](3 + k);
  }
  // To the generalized coordinates: columns times E, then rows times E^T.
  if (!mimic) {
    data.tau = data.tree_tau;
    return;
  }
  const int n = model.nv();
  data.dtree_tau_dq.setConstant(zero);
  data.dtree_tau_dv.setConstant(zero);
  data.dtree_tau_da.setConstant(zero);
  data.dwrench_dq.setConstant(zero);
  data.dwrench_dv.setConstant(zero);
  data.dwrench_da.setConstant(zero);
  for (int j = 0; j < t; ++j) {
    const int c = tree[j].coordinate;
    const double mult = tree[j].mimic ? tree[j].multiplier : 1.0;
    data.dtree_tau_dq.col(c) += ws.tree_dq.col(j) * S(mult);
    data.dtree_tau_dv.col(c) += ws.tree_dv.col(j) * S(mult);
    data.dtree_tau_da.col(c) += ws.tree_da.col(j) * S(mult);
    data.dwrench_dq.col(c) += ws.tree_wq.col(j) * S(mult);
    data.dwrench_dv.col(c) += ws.tree_wv.col(j) * S(mult);
    data.dwrench_da.col(c) += ws.tree_wa.col(j) * S(mult);
  }
  data.tau.setConstant(zero);
  data.dtau_dq.setConstant(zero);
  data.dtau_dv.setConstant(zero);
  data.dtau_da.setConstant(zero);
  for (int j = 0; j < t; ++j) {
    const int c = tree[j].coordinate;
    const S mult(tree[j].mimic ? tree[j].multiplier : 1.0);
    data.tau(c) += data.tree_tau(j) * mult;
    for (int k = 0; k < n; ++k) {
      data.dtau_dq(c, k) += data.dtree_tau_dq(j, k) * mult;
      data.dtau_dv(c, k) += data.dtree_tau_dv(j, k) * mult;
      data.dtau_da(c, k) += data.dtree_tau_da(j, k) * mult;
    }
  }
}

template <class S>
void checkDerivativeFrame(const char* function, const Model& model, const DerivativeData<S>& data,
                          int frame, bool needs_velocity) {
  checkDerivativeData(function, model, data);
  checkFrame(function, model, frame);
  if (needs_velocity && !data.workspace.have_velocity) {
    throw std::invalid_argument(std::string(function) +
                                ": needs the joint velocities (call rneaDerivatives or "
                                "kinematicsDerivatives with v first)");
  }
}

// The frame's origin in the root frame.
template <class S>
Vector3<S> frameOrigin(const Model& model, const DerivativeData<S>& data, int frame) {
  const Frame& fr = model.frames()[frame];
  const Placement<S>& ob = data.body_placements[fr.body];
  Vector3<S> pos;
  for (int r = 0; r < 3; ++r) {
    S x = ob.translation(r);
    for (int k = 0; k < 3; ++k) x += fr.placement.translation(k) * ob.rotation(r, k);
    pos(r) = std::move(x);
  }
  return pos;
}

// The velocity of the point `pos` of a body moving with the twist m (root frame): v + w x pos.
template <class S>
Vector3<S> pointVelocity(const Vector6<S>& m, const Vector3<S>& pos) {
  const Vector3<S> w = m.template tail<3>();
  return Vector3<S>(m.template head<3>()) + cross3<S>(w, pos);
}

// Adds column `col` (of tree joint j) into the generalized column of j's coordinate.
template <class S, int R>
void addTreeColumn(const Model& model, int j, const Eigen::Matrix<S, R, 1>& col,
                   Eigen::Matrix<S, R, Eigen::Dynamic>& out) {
  const Joint& joint = model.treeJoints()[j];
  if (joint.mimic) {
    out.col(joint.coordinate) += col * S(joint.multiplier);
  } else {
    out.col(joint.coordinate) += col;
  }
}

// The external wrenches (rneaDerivatives' second form), subtracted from their bodies' wrenches
// f_b (root axes, about the root origin) between the passes: with the frame at (R_f, t_f) in its
// body and the body at (R_b, p_b), the wrench (f, n) at the frame is (R_f f, R_f n + t_f x R_f f)
// in body axes about the body origin (constant maps, as rnea's), then F = R_b f_b',
// N = R_b n_b' + p_b x F.
template <class S>
void derivativesSubtractExternal(const Model& model, DerivativeData<S>& data,
                                 std::span<const ExternalWrench<S>> external) {
  auto& ws = data.workspace;
  for (const ExternalWrench<S>& e : external) {
    const Frame& frame = model.frames()[static_cast<std::size_t>(e.frame)];
    const Eigen::Matrix3d& rf = frame.placement.rotation;
    const Eigen::Vector3d& tf = frame.placement.translation;
    Vector3<S> fb, nb;
    for (int r = 0; r < 3; ++r) {
      fb(r) = rf(r, 0) * e.wrench.linear(0) + rf(r, 1) * e.wrench.linear(1) +
              rf(r, 2) * e.wrench.linear(2);
      nb(r) = rf(r, 0) * e.wrench.angular(0) + rf(r, 1) * e.wrench.angular(1) +
              rf(r, 2) * e.wrench.angular(2);
    }
    nb(0) += tf(1) * fb(2) - tf(2) * fb(1);
    nb(1) += tf(2) * fb(0) - tf(0) * fb(2);
    nb(2) += tf(0) * fb(1) - tf(1) * fb(0);
    const Placement<S>& ob = data.body_placements[static_cast<std::size_t>(frame.body)];
    Vector3<S> f, n;
    for (int r = 0; r < 3; ++r) {
      f(r) = ob.rotation(r, 0) * fb(0) + ob.rotation(r, 1) * fb(1) + ob.rotation(r, 2) * fb(2);
      n(r) = ob.rotation(r, 0) * nb(0) + ob.rotation(r, 1) * nb(1) + ob.rotation(r, 2) * nb(2);
    }
    n += cross3<S>(ob.translation, f);
    Vector6<S>& fo = ws.force[static_cast<std::size_t>(frame.body)];
    for (int k = 0; k < 3; ++k) {
      fo(k) -= f(k);
      fo(3 + k) -= n(k);
    }
  }
}

}  // namespace dynamics::detail

template <class Scalar, class DerivedQ, class DerivedV, class DerivedA>
void rneaDerivatives(const Model& model, DerivativeData<Scalar>& data,
                     const Eigen::MatrixBase<DerivedQ>& q, const Eigen::MatrixBase<DerivedV>& v,
                     const Eigen::MatrixBase<DerivedA>& a,
                     std::type_identity_t<std::span<const ExternalWrench<Scalar>>> external) {
  static_assert(std::is_same_v<typename DerivedQ::Scalar, Scalar> &&
                    std::is_same_v<typename DerivedV::Scalar, Scalar> &&
                    std::is_same_v<typename DerivedA::Scalar, Scalar>,
                "rneaDerivatives: q, v, a must have the DerivativeData's Scalar type");
  const char* fn = "sipline::rneaDerivatives";
  dynamics::detail::checkDerivativeData(fn, model, data);
  dynamics::detail::checkVector(fn, "q", q, model.nq());
  dynamics::detail::checkVector(fn, "v", v, model.nv());
  dynamics::detail::checkVector(fn, "a", a, model.nv());
  for (const ExternalWrench<Scalar>& e : external) dynamics::detail::checkFrame(fn, model, e.frame);
  const Eigen::Ref<const VectorX<Scalar>> qr(q), vr(v), ar(a);
  dynamics::detail::derivativesForwardPass<Scalar>(model, data, qr, &vr, &ar);
  dynamics::detail::derivativesSubtractExternal<Scalar>(model, data, external);
  dynamics::detail::derivativesBackwardPass<Scalar>(model, data);
}

template <class Scalar, class DerivedQ, class DerivedV, class DerivedA>
void rneaDerivatives(const Model& model, DerivativeData<Scalar>& data,
                     const Eigen::MatrixBase<DerivedQ>& q, const Eigen::MatrixBase<DerivedV>& v,
                     const Eigen::MatrixBase<DerivedA>& a) {
  static_assert(std::is_same_v<typename DerivedQ::Scalar, Scalar> &&
                    std::is_same_v<typename DerivedV::Scalar, Scalar> &&
                    std::is_same_v<typename DerivedA::Scalar, Scalar>,
                "rneaDerivatives: q, v, a must have the DerivativeData's Scalar type");
  const char* fn = "sipline::rneaDerivatives";
  dynamics::detail::checkDerivativeData(fn, model, data);
  dynamics::detail::checkVector(fn, "q", q, model.nq());
  dynamics::detail::checkVector(fn, "v", v, model.nv());
  dynamics::detail::checkVector(fn, "a", a, model.nv());
  const Eigen::Ref<const VectorX<Scalar>> qr(q), vr(v), ar(a);
  dynamics::detail::derivativesForwardPass<Scalar>(model, data, qr, &vr, &ar);
  dynamics::detail::derivativesBackwardPass<Scalar>(model, data);
}

template <class Scalar, class DerivedQ>
void kinematicsDerivatives(const Model& model, DerivativeData<Scalar>& data,
                           const Eigen::MatrixBase<DerivedQ>& q) {
  static_assert(std::is_same_v<typename DerivedQ::Scalar, Scalar>,
                "kinematicsDerivatives: q must have the DerivativeData's Scalar type");
  const char* fn = "sipline::kinematicsDerivatives";
  dynamics::detail::checkDerivativeData(fn, model, data);
  dynamics::detail::checkVector(fn, "q", q, model.nq());
  const Eigen::Ref<const VectorX<Scalar>> qr(q);
  dynamics::detail::derivativesForwardPass<Scalar>(model, data, qr, nullptr, nullptr);
}

template <class Scalar, class DerivedQ, class DerivedV>
void kinematicsDerivatives(const Model& model, DerivativeData<Scalar>& data,
                           const Eigen::MatrixBase<DerivedQ>& q,
                           const Eigen::MatrixBase<DerivedV>& v) {
  static_assert(std::is_same_v<typename DerivedQ::Scalar, Scalar> &&
                    std::is_same_v<typename DerivedV::Scalar, Scalar>,
                "kinematicsDerivatives: q, v must have the DerivativeData's Scalar type");
  const char* fn = "sipline::kinematicsDerivatives";
  dynamics::detail::checkDerivativeData(fn, model, data);
  dynamics::detail::checkVector(fn, "q", q, model.nq());
  dynamics::detail::checkVector(fn, "v", v, model.nv());
  const Eigen::Ref<const VectorX<Scalar>> qr(q), vr(v);
  dynamics::detail::derivativesForwardPass<Scalar>(model, data, qr, &vr, nullptr);
}

template <class Scalar>
Matrix6X<Scalar> frameJacobian(const Model& model, const DerivativeData<Scalar>& data, int frame) {
  dynamics::detail::checkDerivativeFrame("sipline::frameJacobian", model, data, frame, false);
  const Vector3<Scalar> pos = dynamics::detail::frameOrigin(model, data, frame);
  Matrix6X<Scalar> jac = Matrix6X<Scalar>::Constant(6, model.nv(), Scalar(0.0));
  for (int j = model.frames()[frame].body - 1; j >= 0; j = model.treeJoints()[j].parent_body - 1) {
    const Vector6<Scalar>& s = data.workspace.axis[j];
    Vector6<Scalar> col;
    col.template head<3>() = dynamics::detail::pointVelocity<Scalar>(s, pos);
    col.template tail<3>() = s.template tail<3>();
    dynamics::detail::addTreeColumn<Scalar, 6>(model, j, col, jac);
  }
  return jac;
}

template <class Scalar>
Eigen::Matrix<Scalar, 9, Eigen::Dynamic> frameRotationJacobian(const Model& model,
                                                               const DerivativeData<Scalar>& data,
                                                               int frame) {
  dynamics::detail::checkDerivativeFrame("sipline::frameRotationJacobian", model, data, frame,
                                         false);
  const Frame& fr = model.frames()[frame];
  const Placement<Scalar> of = data.body_placements[fr.body] * fr.placement;
  Eigen::Matrix<Scalar, 9, Eigen::Dynamic> jac =
      Eigen::Matrix<Scalar, 9, Eigen::Dynamic>::Constant(9, model.nv(), Scalar(0.0));
  for (int j = fr.body - 1; j >= 0; j = model.treeJoints()[j].parent_body - 1) {
    const Vector3<Scalar> w = data.workspace.axis[j].template tail<3>();
    Eigen::Matrix<Scalar, 9, 1> col;
    for (int c = 0; c < 3; ++c) {  // d R / d q = [w]x R, column by column
      const Vector3<Scalar> rc = of.rotation.col(c);
      const Vector3<Scalar> d = dynamics::detail::cross3<Scalar>(w, rc);
      for (int r = 0; r < 3; ++r) col(3 * r + c) = d(r);
    }
    dynamics::detail::addTreeColumn<Scalar, 9>(model, j, col, jac);
  }
  return jac;
}

template <class Scalar>
Matrix6X<Scalar> frameJacobianTimeVariation(const Model& model, const DerivativeData<Scalar>& data,
                                            int frame) {
  dynamics::detail::checkDerivativeFrame("sipline::frameJacobianTimeVariation", model, data, frame,
                                         true);
  const auto& ws = data.workspace;
  const int b = model.frames()[frame].body;
  const Vector3<Scalar> pos = dynamics::detail::frameOrigin(model, data, frame);
  const Vector3<Scalar> pos_dot = dynamics::detail::pointVelocity<Scalar>(ws.velocity[b], pos);
  Matrix6X<Scalar> djac = Matrix6X<Scalar>::Constant(6, model.nv(), Scalar(0.0));
  for (int j = b - 1; j >= 0; j = model.treeJoints()[j].parent_body - 1) {
    const Vector6<Scalar>& s = ws.axis[j];
    // d S_j / dt = v_j x S_j = psi_j; d/dt (s_v + s_w x p) = psi_v + psi_w x p + s_w x p'.
    const Vector6<Scalar>& sd = ws.psi[j];
    const Vector3<Scalar> sw = s.template tail<3>();
    Vector6<Scalar> col;
    col.template head<3>() = dynamics::detail::pointVelocity<Scalar>(sd, pos) +
                             dynamics::detail::cross3<Scalar>(sw, pos_dot);
    col.template tail<3>() = sd.template tail<3>();
    dynamics::detail::addTreeColumn<Scalar, 6>(model, j, col, djac);
  }
  return djac;
}

template <class Scalar>
Matrix6X<Scalar> frameVelocityDerivative(const Model& model, const DerivativeData<Scalar>& data,
                                         int frame) {
  dynamics::detail::checkDerivativeFrame("sipline::frameVelocityDerivative", model, data, frame,
                                         true);
  const auto& ws = data.workspace;
  const int b = model.frames()[frame].body;
  const Vector3<Scalar> pos = dynamics::detail::frameOrigin(model, data, frame);
  const Vector6<Scalar>& vb = ws.velocity[b];
  const Vector3<Scalar> wb = vb.template tail<3>();
  Matrix6X<Scalar> out = Matrix6X<Scalar>::Constant(6, model.nv(), Scalar(0.0));
  for (int j = b - 1; j >= 0; j = model.treeJoints()[j].parent_body - 1) {
    const Vector6<Scalar>& s = ws.axis[j];
    const int p = model.treeJoints()[j].parent_body;
    // d v_b / d q_j = S_j x (v_b - v_lambda(j)); d p / d q_j = s_v + s_w x p.
    const Vector6<Scalar> rel = vb - ws.velocity[p];
    const Vector6<Scalar> dv = dynamics::detail::motionCross<Scalar>(s, rel);
    const Vector3<Scalar> dp = dynamics::detail::pointVelocity<Scalar>(s, pos);
    const Vector3<Scalar> dw = dv.template tail<3>();
    Vector6<Scalar> col;
    col.template head<3>() =
        dynamics::detail::pointVelocity<Scalar>(dv, pos) + dynamics::detail::cross3<Scalar>(wb, dp);
    col.template tail<3>() = dw;
    dynamics::detail::addTreeColumn<Scalar, 6>(model, j, col, out);
  }
  return out;
}

}  // namespace sipline
