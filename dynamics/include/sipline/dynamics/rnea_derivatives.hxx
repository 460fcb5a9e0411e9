// Definitions of rnea_derivatives.hpp (included at its bottom).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <span>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "sipline/dynamics/detail/checks.hpp"
#include "sipline/dynamics/detail/coordinates.hpp"
#include "sipline/dynamics/dual.hpp"
#include "sipline/dynamics/rnea_derivatives.hpp"

namespace sipline {

namespace dynamics::detail {

// The column-major indices of the entries (k, j) of a t x t matrix over the tree joints for
// which neither k nor j is an ancestor of (or equal to) the other, the joints' parent bodies
// they were computed for and, for a tree in depth-first pre-order, the end of every joint's
// subtree (its descendants are the joints after it up to there; empty for another order).
inline void setUnrelatedPairs(const Model& model, std::vector<int>& unrelated,
                              std::vector<int>& parents, std::vector<int>& subtree_end) {
  const int t = model.numTreeJoints();
  const std::vector<Joint>& tree = model.treeJoints();
  std::vector<char> related(static_cast<std::size_t>(t) * static_cast<std::size_t>(t), 0);
  parents.resize(static_cast<std::size_t>(t));
  for (int j = 0; j < t; ++j) {
    parents[static_cast<std::size_t>(j)] = tree[static_cast<std::size_t>(j)].parent_body;
    for (int k = j; k >= 0; k = tree[static_cast<std::size_t>(k)].parent_body - 1) {
      related[static_cast<std::size_t>(k + j * t)] = 1;
      related[static_cast<std::size_t>(j + k * t)] = 1;
    }
  }
  unrelated.clear();
  for (int e = 0; e < t * t; ++e) {
    if (related[static_cast<std::size_t>(e)] == 0) unrelated.push_back(e);
  }
  // Parents precede children, so the last descendant and the size of every subtree follow in
  // one backward sweep; the subtree is [k, end) exactly when that range holds only descendants,
  // i.e. when its length is the subtree's size.
  std::vector<int> end(static_cast<std::size_t>(t)), size(static_cast<std::size_t>(t), 1);
  for (int j = 0; j < t; ++j) end[static_cast<std::size_t>(j)] = j + 1;
  for (int j = t - 1; j >= 0; --j) {
    const int p = tree[static_cast<std::size_t>(j)].parent_body - 1;
    if (p < 0) continue;
    end[static_cast<std::size_t>(p)] =
        std::max(end[static_cast<std::size_t>(p)], end[static_cast<std::size_t>(j)]);
    size[static_cast<std::size_t>(p)] += size[static_cast<std::size_t>(j)];
  }
  bool preorder = true;
  for (int j = 0; j < t; ++j) {
    preorder =
        preorder && end[static_cast<std::size_t>(j)] - j == size[static_cast<std::size_t>(j)];
  }
  if (preorder) {
    subtree_end = std::move(end);
  } else {
    subtree_end.clear();
  }
}

}  // namespace dynamics::detail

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
  ws.inertia.assign(num_bodies, dynamics::detail::RootInertia<Scalar>{0.0, zero3, zero, zero, zero,
                                                                      zero, zero, zero});
  ws.inertia_change.assign(
      num_bodies, dynamics::detail::InertiaChange<Scalar>{zero3, Matrix3<Scalar>::Constant(zero)});
  dynamics::detail::setUnrelatedPairs(model, ws.unrelated, ws.unrelated_parents, ws.subtree_end);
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

// x . y_w for the angular part y_w (tail) of a 6-vector y.
template <class S>
inline S dotAngular(const Vector3<S>& x, const Vector6<S>& y) {
  S r = x(0) * y(3);
  r += x(1) * y(4);
  r += x(2) * y(5);
  return r;
}

// I x for a motion x = (x_v, x_w): (m x_v + x_w x c, c x x_v + J x_w), c = first_moment; 21
// products instead of the dense 36.
template <class S>
inline Vector6<S> inertiaMul(const RootInertia<S>& in, const Vector6<S>& x) {
  const Vector3<S>& c = in.first_moment;
  Vector6<S> r;
  r(0) = in.mass * x(0);
  r(0) += x(4) * c.z();
  r(0) -= x(5) * c.y();
  r(1) = in.mass * x(1);
  r(1) += x(5) * c.x();
  r(1) -= x(3) * c.z();
  r(2) = in.mass * x(2);
  r(2) += x(3) * c.y();
  r(2) -= x(4) * c.x();
  r(3) = c.y() * x(2);
  r(3) -= c.z() * x(1);
  r(3) += in.xx * x(3);
  r(3) += in.xy * x(4);
  r(3) += in.xz * x(5);
  r(4) = c.z() * x(0);
  r(4) -= c.x() * x(2);
  r(4) += in.xy * x(3);
  r(4) += in.yy * x(4);
  r(4) += in.yz * x(5);
  r(5) = c.x() * x(1);
  r(5) -= c.y() * x(0);
  r(5) += in.xz * x(3);
  r(5) += in.yz * x(4);
  r(5) += in.zz * x(5);
  return r;
}

// B x = (x_w x 2p, N x_w) for B = [[0, -[2p]x], [0, N]]: only x's angular part enters.
template <class S>
inline Vector6<S> changeMul(const InertiaChange<S>& b, const Vector6<S>& x) {
  const Vector3<S>& p = b.two_momentum;
  const Matrix3<S>& n = b.angular;
  Vector6<S> r;
  r(0) = x(4) * p.z();
  r(0) -= x(5) * p.y();
  r(1) = x(5) * p.x();
  r(1) -= x(3) * p.z();
  r(2) = x(3) * p.y();
  r(2) -= x(4) * p.x();
  for (int i = 0; i < 3; ++i) {
    S s = n(i, 0) * x(3);
    s += n(i, 1) * x(4);
    s += n(i, 2) * x(5);
    r(3 + i) = std::move(s);
  }
  return r;
}

// The angular part of B^T y = (0, 2p x y_v + N^T y_w) (its linear part is zero).
template <class S>
inline Vector3<S> changeMulTAngular(const InertiaChange<S>& b, const Vector6<S>& y) {
  const Vector3<S>& p = b.two_momentum;
  const Matrix3<S>& n = b.angular;
  Vector3<S> r;
  r(0) = p.y() * y(2);
  r(0) -= p.z() * y(1);
  r(1) = p.z() * y(0);
  r(1) -= p.x() * y(2);
  r(2) = p.x() * y(1);
  r(2) -= p.y() * y(0);
  for (int i = 0; i < 3; ++i) {
    r(i) += n(0, i) * y(3);
    r(i) += n(1, i) * y(4);
    r(i) += n(2, i) * y(5);
  }
  return r;
}

// acc += x, for the composites.
template <class S>
inline void addInertia(RootInertia<S>& acc, const RootInertia<S>& x) {
  acc.mass += x.mass;
  acc.first_moment += x.first_moment;
  acc.xx += x.xx;
  acc.yy += x.yy;
  acc.zz += x.zz;
  acc.xy += x.xy;
  acc.xz += x.xz;
  acc.yz += x.yz;
}
template <class S>
inline void addInertiaChange(InertiaChange<S>& acc, const InertiaChange<S>& x) {
  acc.two_momentum += x.two_momentum;
  acc.angular += x.angular;
}

template <class S>
inline void setZero(RootInertia<S>& in) {
  const S zero(0.0);
  in.mass = 0.0;
  in.first_moment = Vector3<S>(zero, zero, zero);
  in.xx = in.yy = in.zz = in.xy = in.xz = in.yz = zero;
}

// The spatial inertia of body b in the root frame at the root origin: h = m c and
// J = R I_c R^T + m (|c|^2 1 - c c^T), c and I_c in root axes.
template <class S>
void setRootFrameInertia(RootInertia<S>& out, const Inertia& inertia,
                         const Placement<S>& placement) {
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
  out.mass = m;
  Vector3<S>& mc = out.first_moment;
  for (int r = 0; r < 3; ++r) mc(r) = m * c(r);
  S mc_dot_c = mc.x() * c.x();
  mc_dot_c += mc.y() * c.y();
  mc_dot_c += mc.z() * c.z();
  // (R I_c R^T)(r, k) - m c_r c_k (+ m |c|^2 on the diagonal)
  const auto entry = [&](int r, int k) {
    S x = tmp(r, 0) * rot(k, 0);
    x += tmp(r, 1) * rot(k, 1);
    x += tmp(r, 2) * rot(k, 2);
    x -= mc(r) * c(k);
    if (r == k) x += mc_dot_c;
    return x;
  };
  out.xx = entry(0, 0);
  out.yy = entry(1, 1);
  out.zz = entry(2, 2);
  out.xy = entry(0, 1);
  out.xz = entry(0, 2);
  out.yz = entry(1, 2);
}

// B = v x* I - I (v x) + (h)x* for a body's I = [[m 1, -[c]x], [[c]x, J]] (c = m times the centre
// of mass), twist v = (v_l, w) and momentum h = I v = (p, h_n), p = m v_l + w x c. B is
// P + P^T + [[0, -[p]x], [-[p]x, -[h_n]x]] with P = (v x*) I, v x* = [[[w]x, 0], [[v_l]x, [w]x]];
// by [a]x [b]x - [b]x [a]x = [a x b]x its blocks are: upper left m ([w]x + [w]x^T) = 0; lower
// left m [v_l]x + [w x c]x - [p]x = 0; upper right -[w x c]x - m [v_l]x - [p]x = -2 [p]x; lower
// right
//   N = 2 (v_l . c) 1 - (c v_l^T + v_l c^T) + K + K^T - [h_n]x,   K = [w]x J.
template <class S>
void setInertiaChange(InertiaChange<S>& out, const RootInertia<S>& in, const Vector6<S>& v,
                      const Vector6<S>& h) {
  for (int k = 0; k < 3; ++k) out.two_momentum(k) = 2.0 * h(k);
  const Vector3<S>& mc = in.first_moment;
  const S& w0 = v(3);
  const S& w1 = v(4);
  const S& w2 = v(5);
  // K(r, c) = (w x J(:, c))_r, J = [xx xy xz; xy yy yz; xz yz zz].
  S k00 = w1 * in.xz;
  k00 -= w2 * in.xy;
  S k11 = w2 * in.xy;
  k11 -= w0 * in.yz;
  S k22 = w0 * in.yz;
  k22 -= w1 * in.xz;
  S k01 = w1 * in.yz;
  k01 -= w2 * in.yy;
  S k10 = w2 * in.xx;
  k10 -= w0 * in.xz;
  S k02 = w1 * in.zz;
  k02 -= w2 * in.yz;
  S k20 = w0 * in.xy;
  k20 -= w1 * in.xx;
  S k12 = w2 * in.xz;
  k12 -= w0 * in.zz;
  S k21 = w0 * in.yy;
  k21 -= w1 * in.xy;
  // Products of the linear velocity and the first moment c.
  const S p00 = v(0) * mc.x();
  const S p11 = v(1) * mc.y();
  const S p22 = v(2) * mc.z();
  Matrix3<S>& n = out.angular;
  // Diagonal: 2 (K_rr + v_l . c - v_r c_r) = 2 (K_rr + the other two products).
  n(0, 0) = k00 + p11;
  n(0, 0) += p22;
  n(0, 0) *= 2.0;
  n(1, 1) = k11 + p00;
  n(1, 1) += p22;
  n(1, 1) *= 2.0;
  n(2, 2) = k22 + p00;
  n(2, 2) += p11;
  n(2, 2) *= 2.0;
  // Off the diagonal: K_rc + K_cr - (c_r v_c + v_r c_c) -+ the entries of [h_n]x.
  S s01 = k01 + k10;
  s01 -= mc.x() * v(1);
  s01 -= v(0) * mc.y();
  S s02 = k02 + k20;
  s02 -= mc.x() * v(2);
  s02 -= v(0) * mc.z();
  S s12 = k12 + k21;
  s12 -= mc.y() * v(2);
  s12 -= v(1) * mc.z();
  n(0, 1) = s01 + h(5);
  n(1, 0) = s01 - h(5);
  n(0, 2) = s02 - h(4);
  n(2, 0) = s02 + h(4);
  n(1, 2) = s12 + h(3);
  n(2, 1) = s12 - h(3);
}

// The forward pass's root body: at rest, accelerating upwards by -g; with accelerations, its
// wrench is its weight.
template <class S>
void derivativesRoot(const Model& model, typename DerivativeData<S>::Workspace& ws,
                     bool accelerations) {
  const S zero(0.0);
  const Eigen::Vector3d minus_g = -model.gravity();
  ws.velocity[0] = Vector6<S>::Constant(zero);
  for (int k = 0; k < 3; ++k) {
    ws.acceleration[0](k) = S(minus_g(k));
    ws.acceleration[0](3 + k) = zero;
  }
  if (!accelerations) return;
  const Inertia& in0 = model.bodies()[0].inertia;
  const Eigen::Vector3d f0 = in0.mass * minus_g;
  const Eigen::Vector3d n0 = cross3<double>(in0.com, f0);
  for (int k = 0; k < 3; ++k) {
    ws.force[0](k) = S(f0(k));
    ws.force[0](3 + k) = S(n0(k));
  }
}

// The placement oM_i of tree joint j's body from its parent's, op, and the joint's axis S_j in
// root axes (`axis`).
template <class S>
void derivativesPlacement(const Joint& joint, const S& qj, const Placement<S>& op, Placement<S>& om,
                          Vector6<S>& axis) {
  const S zero(0.0);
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
}

// Body i = j + 1's acceleration, the terms alpha_j, its inertia and inertia change in root axes
// and its wrench (of parent body p; placement om).
template <class S>
void derivativesBodyTerms(const Model& model, typename DerivativeData<S>::Workspace& ws, int j,
                          int p, const Placement<S>& om) {
  const int i = j + 1;
  const Vector6<S>& axis = ws.axis[j];
  const S& vj = ws.tree_v(j);
  const S& aj = ws.tree_a(j);
  ws.acceleration[i] = ws.acceleration[p] + axis * aj + ws.psi[j] * vj;
  ws.alpha[j] =
      motionCross<S>(ws.acceleration[p], axis) + motionCross<S>(ws.velocity[p], ws.psi[j]);
  const Inertia& inertia = model.bodies()[i].inertia;
  RootInertia<S>& in = ws.inertia[i];
  InertiaChange<S>& change = ws.inertia_change[i];
  if (inertia.mass == 0.0 && inertia.rotational == Eigen::Matrix3d::Zero()) {
    const S zero(0.0);
    setZero(in);
    change.two_momentum = Vector3<S>(zero, zero, zero);
    change.angular.setConstant(zero);
    ws.force[i] = Vector6<S>::Constant(zero);
    return;
  }
  setRootFrameInertia<S>(in, inertia, om);
  const Vector6<S> h = inertiaMul<S>(in, ws.velocity[i]);
  ws.force[i] = inertiaMul<S>(in, ws.acceleration[i]) + forceCross<S>(ws.velocity[i], h);
  setInertiaChange<S>(change, in, ws.velocity[i], h);
}

template <class S>
void derivativesForwardPass(const Model& model, DerivativeData<S>& data,
                            const Eigen::Ref<const VectorX<S>>& q,
                            const Eigen::Ref<const VectorX<S>>* v,
                            const Eigen::Ref<const VectorX<S>>* a) {
  auto& ws = data.workspace;
  const std::vector<Joint>& tree = model.treeJoints();
  const int t = model.numTreeJoints();
  expandCoordinates(model, q, ws.tree_q, true);
  if (v != nullptr) expandCoordinates(model, *v, ws.tree_v, false);
  if (a != nullptr) expandCoordinates(model, *a, ws.tree_a, false);
  ws.have_velocity = v != nullptr;
  derivativesRoot<S>(model, ws, a != nullptr);
  for (int j = 0; j < t; ++j) {
    const int i = j + 1;
    const int p = tree[j].parent_body;
    derivativesPlacement<S>(tree[j], ws.tree_q(j), data.body_placements[p], data.body_placements[i],
                            ws.axis[j]);
    if (v == nullptr) continue;
    ws.psi[j] = motionCross<S>(ws.velocity[p], ws.axis[j]);
    ws.velocity[i] = ws.velocity[p] + ws.axis[j] * ws.tree_v(j);
    if (a == nullptr) continue;
    derivativesBodyTerms<S>(model, ws, j, p, data.body_placements[i]);
  }
}

// The backward pass's per-joint columns in DerivativeData::Workspace::column_value/_tangent
// (component c of joint j at c t + j): Fq, Fv, Fa, 2 u = 2 Ic S and w = Bc^T S (angular part).
inline constexpr int kColumnFq = 0;
inline constexpr int kColumnFv = 6;
inline constexpr int kColumnFa = 12;
inline constexpr int kColumnTwoU = 18;
inline constexpr int kColumnW = 24;
inline constexpr int kColumns = 27;
// Padding after them: the pair loops' last lanes may read up to three joints past the last.
inline constexpr int kColumnPadding = 4;

// Whether derivativesBackwardPass computes the ancestor pairs by rows and columns
// (ancestorPairsByRows): double and Dual<double>, where the compiler has GCC's vector extension.
// The kernels are machine-specific (2 lanes on the x86-64 baseline, 4 with AVX2 where the
// processor has it, chosen at run time): they live in dynamics/src/ancestor_pairs.cpp,
// instantiated for those two Scalars.
#if defined(__GNUC__)
#define SIPLINE_PAIRS_BY_ROWS 1
#endif
template <class S>
inline constexpr bool kPairsByRows = []() {
#if defined(SIPLINE_PAIRS_BY_ROWS)
  return std::is_same_v<typename CheapParts<S>::Real, double> && kCheapScalar<S>;
#else
  return false;
#endif
}();

// The entries of the ancestor pairs (k, j), k an ancestor of j or j itself, for kPairsByRows
// Scalars and a tree in depth-first pre-order: those of derivativesBackwardPass's chain loop,
// each computed with the same operations in the same order (the same results), by rows and
// columns of the subtrees, from the per-joint columns stored by component.
template <class S>
void ancestorPairsByRows(DerivativeData<S>& data, MatrixX<S>& dq, MatrixX<S>& dv, MatrixX<S>& da);
// The same with `lanes` joints at a time (2, or 4 where the processor runs AVX2): false, and
// nothing written, where this build or processor has no such width (tests run every width).
template <class S>
bool ancestorPairsByRowsAt(int lanes, DerivativeData<S>& data, MatrixX<S>& dq, MatrixX<S>& dv,
                           MatrixX<S>& da);
extern template void ancestorPairsByRows<double>(DerivativeData<double>&, MatrixX<double>&,
                                                 MatrixX<double>&, MatrixX<double>&);
extern template void ancestorPairsByRows<Dual<double>>(DerivativeData<Dual<double>>&,
                                                       MatrixX<Dual<double>>&,
                                                       MatrixX<Dual<double>>&,
                                                       MatrixX<Dual<double>>&);
extern template bool ancestorPairsByRowsAt<double>(int, DerivativeData<double>&, MatrixX<double>&,
                                                   MatrixX<double>&, MatrixX<double>&);
extern template bool ancestorPairsByRowsAt<Dual<double>>(int, DerivativeData<Dual<double>>&,
                                                         MatrixX<Dual<double>>&,
                                                         MatrixX<Dual<double>>&,
                                                         MatrixX<Dual<double>>&);

// Zeroes the entries of the unrelated pairs of dq, dv, da (those of related pairs are all
// written by the backward pass). The list is the constructor's unless the data is used with a
// tree of the same size but other parents.
template <class S>
void clearUnrelatedPairs(const Model& model, typename DerivativeData<S>::Workspace& ws,
                         MatrixX<S>& dq, MatrixX<S>& dv, MatrixX<S>& da) {
  const S zero(0.0);
  const std::vector<Joint>& tree = model.treeJoints();
  const int t = model.numTreeJoints();
  bool same_tree = static_cast<int>(ws.unrelated_parents.size()) == t;
  for (int j = 0; same_tree && j < t; ++j) {
    same_tree = ws.unrelated_parents[static_cast<std::size_t>(j)] == tree[j].parent_body;
  }
  if (!same_tree) setUnrelatedPairs(model, ws.unrelated, ws.unrelated_parents, ws.subtree_end);
  for (const int e : ws.unrelated) {
    dq.data()[e] = zero;
    dv.data()[e] = zero;
    da.data()[e] = zero;
  }
}

// The tree joints' torques and derivatives to the generalized coordinates (models with mimic
// joints): columns times E, then rows times E^T.
template <class S>
void derivativesToCoordinates(const Model& model, DerivativeData<S>& data) {
  auto& ws = data.workspace;
  const S zero(0.0);
  const std::vector<Joint>& tree = model.treeJoints();
  const int t = model.numTreeJoints();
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

// Joint j's columns stored by component for ancestorPairsByRows (kColumnFq ...).
template <class S>
void storeColumns(typename DerivativeData<S>::Workspace& ws, int t, int j, const Vector6<S>& fq,
                  const Vector6<S>& fv, const Vector6<S>& fa, const Vector6<S>& two_u,
                  const Vector3<S>& w_n) {
  using Parts = CheapParts<S>;
  auto* const value = ws.column_value.data();
  auto* const tangent = ws.column_tangent.data();
  const auto put = [&](int c, const S& x) {
    value[c * t + j] = Parts::value(x);
    if constexpr (Parts::kTangent) tangent[c * t + j] = Parts::tangent(x);
  };
  for (int r = 0; r < 6; ++r) {
    put(kColumnFq + r, fq(r));
    put(kColumnFv + r, fv(r));
    put(kColumnFa + r, fa(r));
    put(kColumnTwoU + r, two_u(r));
  }
  for (int r = 0; r < 3; ++r) put(kColumnW + r, w_n(r));
}

// Columns Fq, Fv, Fa of joint j (the derivatives of its subtree's wrench), then the entries of
// row and column j against every ancestor; composites accumulated into the parent.
template <class S>
void derivativesBackwardPass(const Model& model, DerivativeData<S>& data) {
  auto& ws = data.workspace;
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
  clearUnrelatedPairs<S>(model, ws, dq, dv, da);
  // Cheap Scalars on a pre-order tree: the pairs after the sweep, by rows and columns
  // (ancestorPairsByRows), from the columns stored by component.
  const bool by_rows = kPairsByRows<S> && !ws.subtree_end.empty();
  if (by_rows) {
    const std::size_t size = static_cast<std::size_t>(kColumns * t + kColumnPadding);
    ws.column_value.resize(size);
    if (CheapParts<S>::kTangent) ws.column_tangent.resize(size);
  }
  for (int j = t - 1; j >= 0; --j) {
    const int i = j + 1;
    const int p = tree[j].parent_body;
    const Vector6<S>& axis = ws.axis[j];
    const Vector6<S>& f = ws.force[i];
    const RootInertia<S>& ic = ws.inertia[i];
    const InertiaChange<S>& bc = ws.inertia_change[i];
    const Vector6<S>& psi = ws.psi[j];
    data.tree_tau(j) = dot6<S>(axis, f);
    const Vector6<S> fa = inertiaMul<S>(ic, axis);  // Ic S_j, also u_j (Ic symmetric)
    Vector6<S> fv = inertiaMul<S>(ic, psi);
    for (int k = 0; k < 6; ++k) fv(k) *= 2.0;
    fv += changeMul<S>(bc, axis);
    const Vector6<S> fq =
        forceCross<S>(axis, f) + inertiaMul<S>(ic, ws.alpha[j]) + changeMul<S>(bc, psi);
    Vector6<S> two_u;
    for (int k = 0; k < 6; ++k) two_u(k) = 2.0 * fa(k);
    // w_j = Bc^T S_j has no linear part: w = (0, w_n).
    const Vector3<S> w_n = changeMulTAngular<S>(bc, axis);
    wq.col(j) = fq;
    wv.col(j) = fv;
    wa.col(j) = fa;
    if constexpr (kPairsByRows<S>) {
      if (by_rows) storeColumns<S>(ws, t, j, fq, fv, fa, two_u, w_n);
    }
    for (int k = j; !by_rows && k >= 0; k = tree[k].parent_body - 1) {
      const Vector6<S>& sk = ws.axis[k];
      dq(k, j) = dot6<S>(sk, fq);
      dv(k, j) = dot6<S>(sk, fv);
      da(k, j) = dot6<S>(sk, fa);
      if (k == j) continue;
      dq(j, k) = dot6<S>(fa, ws.alpha[k]) + dotAngular<S>(w_n, ws.psi[k]);
      dv(j, k) = dot6<S>(two_u, ws.psi[k]) + dotAngular<S>(w_n, sk);
      da(j, k) = da(k, j);  // the mass matrix is symmetric: (Ic_j S_j) . S_k both ways
    }
    ws.force[p] += f;
    if (p != 0) {
      addInertia(ws.inertia[p], ic);
      addInertiaChange(ws.inertia_change[p], bc);
    }
  }
  if constexpr (kPairsByRows<S>) {
    if (by_rows) ancestorPairsByRows<S>(data, dq, dv, da);
  }
  for (int k = 0; k < 3; ++k) {
    data.root_wrench.linear(k) = ws.force[0](k);
    data.root_wrench.angular(k) = ws.force[0](3 + k);
  }
  if (mimic) {
    derivativesToCoordinates<S>(model, data);
  } else {
    data.tau = data.tree_tau;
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
