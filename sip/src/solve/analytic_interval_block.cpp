// The interval residual block with analytic Jacobians (analytic_blocks.hpp): per Chebyshev node
// the rows' derivatives w.r.t. (q, q', q'', q''') and the inputs of the extra contacts in phase
// (their wrenches external wrenches of rneaDerivatives, on Dual<double> when a row needs
// dtau/dt) and the frame Jacobians, then the chain rule through the span's basis table and the
// duration scaling, then the fixed Bernstein and objective maps (double matrix products).

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>

#include "rows/rows.hpp"
#include "sipline/bspline.hpp"
#include "sipline/dynamics/rnea_derivatives.hpp"
#include "solve/analytic_blocks.hpp"
#include "solve/block_common.hpp"
#include "solve/dense_kernels.hpp"
#include "solve/interval_setup.hpp"
#include "taylor_dispatch.hpp"

namespace sipline::sip::detail {

namespace {

// Per-thread buffers of the node derivatives (nodeJacobian's, kept between nodes; row-major, so
// that a row's derivatives are contiguous).
struct NodeWorkspace {
  explicit NodeWorkspace(const Model& model)
      : dual(model),
        plain(model),
        kin(model),
        jacobian(static_cast<std::size_t>(model.numFrames())),
        rotation_jacobian(static_cast<std::size_t>(model.numFrames())) {}
  DerivativeData<Dual<double>> dual;
  DerivativeData<double> plain;
  DerivativeData<double> kin;
  std::vector<Matrix6X<double>> jacobian;  // per frame, at the current node when have_jacobian
  std::vector<Eigen::Matrix<double, 9, Eigen::Dynamic>> rotation_jacobian;  // likewise
  std::vector<char> have_jacobian, have_rotation_jacobian;
  Eigen::VectorXd tau, tau_dot, tree_tau;
  RowMajorXd dtau, dtau_dot, dtree_tau;
  RowMajor6Xd dwrench, dsw;
  std::vector<Eigen::MatrixXd> ext_a, ext_a_rate, ext_b;
  std::vector<RowMajor6Xd> derived;   // a free base's supports: d w^ / d(node columns)
  Eigen::MatrixXd total, total_rate;  // a free base's d tau / d(sources), value and tangent
  VectorX<Dual<double>> q, v, a;
  std::vector<ExternalWrench<Dual<double>>> external_dual;
  std::vector<ExternalWrench<double>> external;
};

NodeWorkspace& nodeWorkspace(const Model& model) {
  thread_local std::unique_ptr<NodeWorkspace> ws;
  thread_local const Model* key = nullptr;
  thread_local int joints = -1, frames = -1;
  if (!ws || key != &model || joints != model.nv() || frames != model.numFrames()) {
    ws = std::make_unique<NodeWorkspace>(model);
    key = &model;
    joints = model.nv();
    frames = model.numFrames();
  }
  return *ws;
}

// Per contact c at a node: A = d tau / d w = -J^T diag(R, R) (n x 6; J, R the frame's Jacobian and
// rotation in the root frame) and, from a Dual run, A' = dA/dt; Bw = d (root wrench) / d w =
// -[R 0; [p]x R R] (6 x 6; p the frame's origin). dd: the derivative data of the node's rnea
// (double, or Dual<double> with the tangents along the motion).
template <class S>
void externalMaps(const Model& model, const NodeContact& nc, const DerivativeData<S>& dd,
                  Eigen::MatrixXd& a, Eigen::MatrixXd& a_rate, Eigen::MatrixXd& b) {
  const auto value = [](const S& e) {
    if constexpr (std::is_same_v<S, double>) {
      return e;
    } else {
      return e.value;
    }
  };
  const auto tangent = [](const S& e) {
    if constexpr (std::is_same_v<S, double>) {
      (void)e;
      return 0.0;
    } else {
      return e.tangent;
    }
  };
  const int n = model.nv();
  const int frame = nc.contact->frame;
  const Frame& fr = model.frames()[static_cast<std::size_t>(frame)];
  const Placement<S>& ob = dd.body_placements[static_cast<std::size_t>(fr.body)];
  const Matrix6X<S> jf = frameJacobian(model, dd, frame);
  Eigen::Matrix3d rv;
  Eigen::Vector3d pv;
  std::array<std::array<S, 3>, 3> rot;
  for (int r = 0; r < 3; ++r) {
    S t = ob.translation(r);
    for (int k = 0; k < 3; ++k) {
      S e = fr.placement.rotation(0, k) * ob.rotation(r, 0);
      e += fr.placement.rotation(1, k) * ob.rotation(r, 1);
      e += fr.placement.rotation(2, k) * ob.rotation(r, 2);
      rv(r, k) = value(e);
      rot[r][k] = e;
      t += fr.placement.translation(k) * ob.rotation(r, k);
    }
    pv(r) = value(t);
  }
  a.resize(n, 6);
  a_rate.resize(n, 6);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < 6; ++k) {
      const int off = k < 3 ? 0 : 3, kk = k - off;
      S acc = jf(off, i) * rot[0][kk];
      acc += jf(off + 1, i) * rot[1][kk];
      acc += jf(off + 2, i) * rot[2][kk];
      a(i, k) = -value(acc);
      a_rate(i, k) = -tangent(acc);
    }
  }
  Eigen::Matrix3d p_cross;
  p_cross << 0.0, -pv.z(), pv.y(), pv.z(), 0.0, -pv.x(), -pv.y(), pv.x(), 0.0;
  b.setZero(6, 6);
  b.topLeftCorner<3, 3>() = -rv;
  b.bottomLeftCorner<3, 3>() = -p_cross * rv;
  b.bottomRightCorner<3, 3>() = -rv;
}

// tau, d tau / dt, the tree joints' own torques, the root wrench and their derivatives w.r.t.
// x's first three parts, from one rnea on Dual<double> ((q, q'), (q', q''), (q'', q''')):
// d/dx_e (dtau/dt) = (dtau/dx_e)' + dtau/dx_{e-1}. Also each contact's maps (externalMaps).
void dualNodeDynamics(const Problem& p, const std::array<Eigen::VectorXd, 4>& x,
                      const std::vector<NodeContact>& contacts, int columns, NodeWorkspace& ws,
                      Eigen::Matrix<double, 6, 1>& wrench) {
  using D = Dual<double>;
  const Model& model = p.model();
  const int n = p.numJoints();
  ws.q.resize(n);
  ws.v.resize(n);
  ws.a.resize(n);
  for (int j = 0; j < n; ++j) {
    ws.q(j) = D(x[0](j), x[1](j));
    ws.v(j) = D(x[1](j), x[2](j));
    ws.a(j) = D(x[2](j), x[3](j));
  }
  ws.external_dual.clear();
  for (const NodeContact& nc : contacts) {
    ExternalWrench<D> e{nc.contact->frame, {}};
    for (int k = 0; k < 6; ++k) {
      D w(0.0, 0.0);
      if (k < nc.contact->components) {
        w = D(nc.s * nc.w(k), nc.s_rate * nc.w(k) + nc.s * nc.w_rate(k));
      }
      (k < 3 ? e.wrench.linear(k) : e.wrench.angular(k - 3)) = w;
    }
    ws.external_dual.push_back(e);
  }
  DerivativeData<D>& dd = ws.dual;
  rneaDerivatives(model, dd, ws.q, ws.v, ws.a, ws.external_dual);
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    externalMaps(model, contacts[c], dd, ws.ext_a[c], ws.ext_a_rate[c], ws.ext_b[c]);
  }
  ws.tau.resize(n);
  ws.tau_dot.resize(n);
  ws.dtau_dot.resize(n, columns);  // every column written: x's here, the contacts' further on
  for (int i = 0; i < n; ++i) {
    ws.tau(i) = dd.tau(i).value;
    ws.tau_dot(i) = dd.tau(i).tangent;
    for (int k = 0; k < n; ++k) {
      const D& mq = dd.dtau_dq(i, k);
      const D& mv = dd.dtau_dv(i, k);
      const D& ma = dd.dtau_da(i, k);
      ws.dtau(i, k) = mq.value;
      ws.dtau(i, n + k) = mv.value;
      ws.dtau(i, 2 * n + k) = ma.value;
      ws.dtau_dot(i, k) = mq.tangent;
      ws.dtau_dot(i, n + k) = mq.value + mv.tangent;
      ws.dtau_dot(i, 2 * n + k) = mv.value + ma.tangent;
      ws.dtau_dot(i, 3 * n + k) = ma.value;
    }
  }
  if (model.hasMimicJoints()) {
    const int t = model.numTreeJoints();
    ws.tree_tau.resize(t);
    for (int i = 0; i < t; ++i) {
      ws.tree_tau(i) = dd.tree_tau(i).value;
      for (int k = 0; k < n; ++k) {
        ws.dtree_tau(i, k) = dd.dtree_tau_dq(i, k).value;
        ws.dtree_tau(i, n + k) = dd.dtree_tau_dv(i, k).value;
        ws.dtree_tau(i, 2 * n + k) = dd.dtree_tau_da(i, k).value;
      }
    }
  }
  for (int r = 0; r < 6; ++r) {
    wrench(r) = r < 3 ? dd.root_wrench.linear(r).value : dd.root_wrench.angular(r - 3).value;
    for (int k = 0; k < n; ++k) {
      ws.dwrench(r, k) = dd.dwrench_dq(r, k).value;
      ws.dwrench(r, n + k) = dd.dwrench_dv(r, k).value;
      ws.dwrench(r, 2 * n + k) = dd.dwrench_da(r, k).value;
    }
  }
}

// The same without d tau / dt: one rnea on double.
void plainNodeDynamics(const Problem& p, const std::array<Eigen::VectorXd, 4>& x,
                       const std::vector<NodeContact>& contacts, NodeWorkspace& ws,
                       Eigen::Matrix<double, 6, 1>& wrench) {
  const Model& model = p.model();
  const int n = p.numJoints();
  ws.external.clear();
  for (const NodeContact& nc : contacts) {
    ExternalWrench<double> e{nc.contact->frame, {}};
    for (int k = 0; k < 6; ++k) {
      const double w = k < nc.contact->components ? nc.s * nc.w(k) : 0.0;
      (k < 3 ? e.wrench.linear(k) : e.wrench.angular(k - 3)) = w;
    }
    ws.external.push_back(e);
  }
  DerivativeData<double>& dd = ws.plain;
  rneaDerivatives(model, dd, x[0], x[1], x[2], ws.external);
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    externalMaps(model, contacts[c], dd, ws.ext_a[c], ws.ext_a_rate[c], ws.ext_b[c]);
  }
  ws.tau = dd.tau;
  ws.dtau.leftCols(3 * n) << dd.dtau_dq, dd.dtau_dv, dd.dtau_da;
  wrench << dd.root_wrench.linear, dd.root_wrench.angular;
  ws.dwrench.leftCols(3 * n) << dd.dwrench_dq, dd.dwrench_dv, dd.dwrench_da;
  if (model.hasMimicJoints()) {
    ws.tree_tau = dd.tree_tau;
    ws.dtree_tau.leftCols(3 * n) << dd.dtree_tau_dq, dd.dtree_tau_dv, dd.dtree_tau_da;
  }
}

// The contacts' input columns: w = s w^ enters tau through A and the root wrench through Bw;
// d tau/dt = ... + A' w + A w' with w' = s' w^ + s w^'. With mimic joints, the tree joints' own
// torques too: an external wrench at a frame loads only the tree joints on the path from the root
// to the frame's body, tree joint t by -s_t^T (R, R) w with s_t its motion axis; coordinate k's
// generalized force sums multiplier_t times those over its tree joints, so where k has one tree
// joint t on the path (analyticJacobianSupport checks it), d tree_tau_t / dw = (d tau_k / dw) /
// multiplier_t, and the tree joints off the path have none.
void contactColumns(const Problem& p, const std::vector<NodeContact>& contacts, NodeWorkspace& ws) {
  const Model& model = p.model();
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    const NodeContact& nc = contacts[c];
    const int m = nc.contact->components, base = nc.column;
    ws.dtau.middleCols(base, m) = nc.s * ws.ext_a[c].leftCols(m);
    ws.dwrench.middleCols(base, m) = nc.s * ws.ext_b[c].leftCols(m);
    if (model.hasMimicJoints()) {
      const int frame_body = model.frames()[static_cast<std::size_t>(nc.contact->frame)].body;
      for (int b = frame_body; b > 0; b = model.bodies()[static_cast<std::size_t>(b)].parent) {
        const int t = model.bodies()[static_cast<std::size_t>(b)].joint;
        const Joint& j = model.treeJoints()[static_cast<std::size_t>(t)];
        ws.dtree_tau.row(t).segment(base, m) =
            ws.dtau.row(j.coordinate).segment(base, m) / j.multiplier;
      }
    }
    if (p.needsTorqueDerivative()) {
      ws.dtau_dot.middleCols(base, m) =
          nc.s * ws.ext_a_rate[c].leftCols(m) + nc.s_rate * ws.ext_a[c].leftCols(m);
      ws.dtau_dot.middleCols(base + m, m) = nc.s * ws.ext_a[c].leftCols(m);
      ws.dtau_dot.col(base + 2 * m) = ws.ext_a[c].leftCols(m) * nc.w;
    }
  }
}

// The ground wrench at the sole, in sole axes: F = R^T f, M = R^T (n - p x f), and d of it
// (ws.dsw): (F, M) = S (f, n) with S = [R^T 0; -R^T [p]x R^T].
Eigen::Matrix<double, 6, 1> soleWrench(const Problem& p, const Eigen::Matrix<double, 6, 1>& wrench,
                                       NodeWorkspace& ws) {
  const Placement<double>& sole = p.solePlacement();
  const Eigen::Vector3d& pt = sole.translation;
  Eigen::Matrix3d p_cross;
  p_cross << 0.0, -pt.z(), pt.y(), pt.z(), 0.0, -pt.x(), -pt.y(), pt.x(), 0.0;
  Eigen::Matrix<double, 6, 6> to_sole = Eigen::Matrix<double, 6, 6>::Zero();
  to_sole.topLeftCorner<3, 3>() = sole.rotation.transpose();
  to_sole.bottomRightCorner<3, 3>() = sole.rotation.transpose();
  to_sole.bottomLeftCorner<3, 3>() = -sole.rotation.transpose() * p_cross;
  ws.dsw.noalias() = to_sole * ws.dwrench;
  return to_sole * wrench;
}

// A free base (docs/method.md, section 7, "A free base"; freeBaseDynamics in rows/expressions.hxx
// is the same on one scalar). Wrenches as (f, n) arrays; a frame's world placement (R, p).
template <class S>
using Vec3 = std::array<S, 3>;
template <class S>
using Wrench6 = std::array<S, 6>;

template <class S>
struct WorldFrame {
  std::array<Vec3<S>, 3> r;  // r[i][k] = R(i, k)
  Vec3<S> p;
};

template <class S>
Vec3<S> cross(const Vec3<S>& a, const Vec3<S>& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

template <class S>
WorldFrame<S> worldFrame(const Model& model, const DerivativeData<S>& dd, int frame) {
  const Frame& fr = model.frames()[static_cast<std::size_t>(frame)];
  const Placement<S>& ob = dd.body_placements[static_cast<std::size_t>(fr.body)];
  WorldFrame<S> w;
  for (int i = 0; i < 3; ++i) {
    S t = ob.translation(i);
    for (int k = 0; k < 3; ++k) {
      S e = fr.placement.rotation(0, k) * ob.rotation(i, 0);
      e += fr.placement.rotation(1, k) * ob.rotation(i, 1);
      e += fr.placement.rotation(2, k) * ob.rotation(i, 2);
      w.r[i][k] = e;
      t += fr.placement.translation(k) * ob.rotation(i, k);
    }
    w.p[i] = t;
  }
  return w;
}

// The world wrench g (about the world origin) in the frame's axes about its origin: (R^T f,
// R^T (n - p x f)); and a frame wrench in the world, (R w_f, R w_n + p x R w_f).
template <class S>
Wrench6<S> toFrame(const WorldFrame<S>& fr, const Wrench6<S>& g) {
  const Vec3<S> f{g[0], g[1], g[2]};
  const Vec3<S> pf = cross(fr.p, f);
  const Vec3<S> m{g[3] - pf[0], g[4] - pf[1], g[5] - pf[2]};
  Wrench6<S> out;
  for (int k = 0; k < 3; ++k) {
    out[k] = fr.r[0][k] * f[0] + fr.r[1][k] * f[1] + fr.r[2][k] * f[2];
    out[3 + k] = fr.r[0][k] * m[0] + fr.r[1][k] * m[1] + fr.r[2][k] * m[2];
  }
  return out;
}
template <class S>
Wrench6<S> toWorld(const WorldFrame<S>& fr, const Wrench6<S>& w) {
  Vec3<S> f, n;
  for (int i = 0; i < 3; ++i) {
    f[i] = fr.r[i][0] * w[0] + fr.r[i][1] * w[1] + fr.r[i][2] * w[2];
    n[i] = fr.r[i][0] * w[3] + fr.r[i][1] * w[4] + fr.r[i][2] * w[5];
  }
  const Vec3<S> pf = cross(fr.p, f);
  return {f[0], f[1], f[2], n[0] + pf[0], n[1] + pf[1], n[2] + pf[2]};
}

// Their derivatives w.r.t. q_i, for the frame's Jacobian column j = (v, om) (frameJacobian: the
// origin's velocity and the angular velocity, world axes): toFrame at a fixed world g,
// (-R^T (om x f), -R^T (om x m + v x f)) with m = n - p x f; toWorld at a fixed frame wrench w,
// (om x F, om x R w_n + v x F + p x (om x F)) with F = R w_f.
template <class S, class Col>
Wrench6<S> dToFrame(const WorldFrame<S>& fr, const Wrench6<S>& g, const Col& j) {
  const Vec3<S> v{j(0), j(1), j(2)}, om{j(3), j(4), j(5)};
  const Vec3<S> f{g[0], g[1], g[2]};
  const Vec3<S> pf = cross(fr.p, f);
  const Vec3<S> m{g[3] - pf[0], g[4] - pf[1], g[5] - pf[2]};
  const Vec3<S> a = cross(om, f), om_m = cross(om, m), vf = cross(v, f);
  const Vec3<S> b{om_m[0] + vf[0], om_m[1] + vf[1], om_m[2] + vf[2]};
  Wrench6<S> out;
  for (int k = 0; k < 3; ++k) {
    out[k] = S(0.0) - (fr.r[0][k] * a[0] + fr.r[1][k] * a[1] + fr.r[2][k] * a[2]);
    out[3 + k] = S(0.0) - (fr.r[0][k] * b[0] + fr.r[1][k] * b[1] + fr.r[2][k] * b[2]);
  }
  return out;
}
template <class S, class Col>
Wrench6<S> dToWorld(const WorldFrame<S>& fr, const Wrench6<S>& w, const Col& j) {
  const Vec3<S> v{j(0), j(1), j(2)}, om{j(3), j(4), j(5)};
  Vec3<S> f, rn;
  for (int i = 0; i < 3; ++i) {
    f[i] = fr.r[i][0] * w[0] + fr.r[i][1] * w[1] + fr.r[i][2] * w[2];
    rn[i] = fr.r[i][0] * w[3] + fr.r[i][1] * w[4] + fr.r[i][2] * w[5];
  }
  const Vec3<S> df = cross(om, f), a = cross(om, rn), b = cross(v, f), c = cross(fr.p, df);
  return {df[0], df[1], df[2], a[0] + b[0] + c[0], a[1] + b[1] + c[1], a[2] + b[2] + c[2]};
}

template <class S>
Wrench6<S> combine(const S& x, const Wrench6<S>& a, const S& y, const Wrench6<S>& b) {
  Wrench6<S> r;
  for (int k = 0; k < 6; ++k) r[k] = x * a[k] + y * b[k];
  return r;
}

template <class S>
double valueOf(const S& e) {
  if constexpr (std::is_same_v<S, double>) {
    return e;
  } else {
    return e.value;
  }
}
template <class S>
double tangentOf(const S& e) {
  if constexpr (std::is_same_v<S, double>) {
    (void)e;
    return 0.0;
  } else {
    return e.tangent;
  }
}

// A support's wrench at a node: hat (what its rows read, frame axes), its share factor, and the
// applied wrench e = factor * hat (the external wrench of the second rnea); the derivatives of
// hat and e, one per source: those of W (x's first three parts, 3 n, then the free contacts'
// applied wrenches, 6 each), the arriving support's inputs w^ (m), then sigma.
template <class S>
struct DerivedSupport {
  Wrench6<S> hat, e;
  S factor = S(1.0);
  std::vector<Wrench6<S>> dhat, de;
};

// A node input as S: its value, with its rate on Dual<double>.
template <class S>
S seeded(double value, double rate) {
  if constexpr (std::is_same_v<S, double>) {
    (void)rate;
    return value;
  } else {
    return S(value, rate);
  }
}

// A lone carrier c: hat = X_c^-1 W, its derivatives those of W's sources through X_c^-1 and, for
// q, X_c's own (dToFrame).
template <class S>
void deriveCarrier(const WorldFrame<S>& fc, const Matrix6X<S>& jc, int n, const Wrench6<S>& world,
                   const std::vector<Wrench6<S>>& dworld, DerivedSupport<S>& c) {
  c.hat = toFrame(fc, world);
  c.factor = S(1.0);
  for (std::size_t j = 0; j < dworld.size(); ++j) {
    Wrench6<S>& d = c.dhat[j];
    d = toFrame(fc, dworld[j]);
    if (static_cast<int>(j) < n) {
      const Wrench6<S> dq = dToFrame(fc, world, jc.col(static_cast<Eigen::Index>(j)));
      for (int k = 0; k < 6; ++k) d[k] += dq[k];
    }
  }
  c.e = c.hat;
  c.de = c.dhat;
}

// The hats of a hand-over and their derivatives: b's X_b^-1 W + (1 - sigma) w^, the carrier's
// X_c^-1 (W - sigma X_b w^), through W's sources, the soles' placements (q), w^ and sigma
// (sources nw + k and nw + m).
template <class S>
void handOverHats(const WorldFrame<S>& fc, const Matrix6X<S>& jc, const WorldFrame<S>& fb,
                  const Matrix6X<S>& jb, int n, const Wrench6<S>& world,
                  const std::vector<Wrench6<S>>& dworld, const Wrench6<S>& w, const S& sigma, int m,
                  DerivedSupport<S>& c, DerivedSupport<S>& b) {
  const auto nw = static_cast<int>(dworld.size());
  const S one(1.0), one_less = one - sigma, minus_sigma = S(0.0) - sigma;
  const Wrench6<S> gb = toWorld(fb, w);
  const Wrench6<S> h = combine(one, world, minus_sigma, gb);
  b.hat = combine(one, toFrame(fb, world), one_less, w);
  c.hat = toFrame(fc, h);
  for (int j = 0; j < nw; ++j) {
    const Wrench6<S>& dw = dworld[static_cast<std::size_t>(j)];
    Wrench6<S>& db = b.dhat[static_cast<std::size_t>(j)];
    Wrench6<S>& dc = c.dhat[static_cast<std::size_t>(j)];
    db = toFrame(fb, dw);
    dc = toFrame(fc, dw);
    if (j < n) {
      const Wrench6<S> qb = dToFrame(fb, world, jb.col(j));
      const Wrench6<S> qc = dToFrame(fc, h, jc.col(j));
      const Wrench6<S> qg = toFrame(fc, dToWorld(fb, w, jb.col(j)));
      for (int k = 0; k < 6; ++k) {
        db[k] += qb[k];
        dc[k] += qc[k] - sigma * qg[k];
      }
    }
  }
  for (int k = 0; k < m; ++k) {
    Wrench6<S> unit;
    unit.fill(S(0.0));
    unit[k] = S(1.0);
    b.dhat[static_cast<std::size_t>(nw + k)][k] = one_less;
    const Wrench6<S> g = toFrame(fc, toWorld(fb, unit));
    for (int r = 0; r < 6; ++r) c.dhat[static_cast<std::size_t>(nw + k)][r] = minus_sigma * g[r];
  }
  const Wrench6<S> gc = toFrame(fc, gb);
  for (int r = 0; r < 6; ++r) {
    b.dhat[static_cast<std::size_t>(nw + m)][r] = S(0.0) - w[r];
    c.dhat[static_cast<std::size_t>(nw + m)][r] = S(0.0) - gc[r];
  }
}

// The shares: e = factor * hat (sigma for b, 1 - sigma for the carrier) and de, with the
// factors' own sigma-derivatives (source `sig`).
template <class S>
void applyShares(const S& sigma, int sig, DerivedSupport<S>& c, DerivedSupport<S>& b) {
  const S one_less = S(1.0) - sigma;
  b.factor = sigma;
  c.factor = one_less;
  for (int r = 0; r < 6; ++r) {
    b.e[r] = sigma * b.hat[r];
    c.e[r] = one_less * c.hat[r];
  }
  for (std::size_t j = 0; j < c.dhat.size(); ++j) {
    for (int r = 0; r < 6; ++r) {
      b.de[j][r] = sigma * b.dhat[j][r];
      c.de[j][r] = one_less * c.dhat[j][r];
    }
  }
  for (int r = 0; r < 6; ++r) {
    b.de[static_cast<std::size_t>(sig)][r] += b.hat[r];
    c.de[static_cast<std::size_t>(sig)][r] -= c.hat[r];
  }
}

// The supports' wrenches from W (the world's wrench on the base without them, and dW: its
// derivatives w.r.t. its sources, x's q part first): one carrier, hat = X_c^-1 W; or, in a
// hand-over with the arriving support b (inputs w^, ramp sigma), b's hat = X_b^-1 W + (1 - sigma)
// w^ at share sigma and the carrier's X_c^-1 (W - sigma X_b w^) at share 1 - sigma
// (supportWrenches in rows/expressions.hxx).
template <class S>
void deriveSupports(const Model& model, const DerivativeData<S>& dd, const Wrench6<S>& world,
                    const std::vector<Wrench6<S>>& dworld, const NodeContact& carrier,
                    const NodeContact* arriving, DerivedSupport<S>& c, DerivedSupport<S>& b) {
  const int n = model.nv(), m = arriving != nullptr ? arriving->contact->components : 0;
  const int nw = static_cast<int>(dworld.size());
  const auto sources = static_cast<std::size_t>(nw + m + 1);
  const WorldFrame<S> fc = worldFrame(model, dd, carrier.contact->frame);
  const Matrix6X<S> jc = frameJacobian(model, dd, carrier.contact->frame);
  Wrench6<S> zero;
  zero.fill(S(0.0));
  c.dhat.assign(sources, zero);
  c.de.assign(sources, zero);
  if (arriving == nullptr) {
    deriveCarrier(fc, jc, n, world, dworld, c);
    return;
  }
  b.dhat.assign(sources, zero);
  b.de.assign(sources, zero);
  Wrench6<S> w = zero;
  for (int k = 0; k < m; ++k) w[k] = seeded<S>(arriving->w(k), arriving->w_rate(k));
  const S sigma = seeded<S>(arriving->sigma, arriving->sigma_rate);
  const WorldFrame<S> fb = worldFrame(model, dd, arriving->contact->frame);
  const Matrix6X<S> jb = frameJacobian(model, dd, arriving->contact->frame);
  handOverHats(fc, jc, fb, jb, n, world, dworld, w, sigma, m, c, b);
  applyShares(sigma, nw + m, c, b);
}

template <class S>
DerivativeData<S>& derivativeData(NodeWorkspace& ws) {
  if constexpr (std::is_same_v<S, double>) {
    return ws.plain;
  } else {
    return ws.dual;
  }
}

// A contact's applied wrench s w^ (frame axes), with its rate on Dual<double>.
template <class S>
ExternalWrench<S> appliedWrench(const NodeContact& nc) {
  ExternalWrench<S> e{nc.contact->frame, {}};
  for (int k = 0; k < 6; ++k) {
    S w(0.0);
    if (k < nc.contact->components) {
      if constexpr (std::is_same_v<S, double>) {
        w = nc.s * nc.w(k);
      } else {
        w = S(nc.s * nc.w(k), nc.s_rate * nc.w(k) + nc.s * nc.w_rate(k));
      }
    }
    (k < 3 ? e.wrench.linear(k) : e.wrench.angular(k - 3)) = w;
  }
  return e;
}

// A free-base node's contacts by role: the carrier, the arriving support (or nullptr), and the
// free contacts (in phase, neither carrying nor taking the load over).
struct NodeRoles {
  NodeContact* carrier = nullptr;
  NodeContact* arriving = nullptr;
  std::vector<NodeContact*> free;
};

NodeRoles nodeRoles(const Problem& p, std::vector<NodeContact>& contacts) {
  std::vector<char> active(p.contacts().size(), 0);
  for (const NodeContact& nc : contacts) active[static_cast<std::size_t>(nc.contact->index)] = 1;
  const Problem::SupportRoles roles = p.supportRoles(active);
  NodeRoles r;
  for (NodeContact& nc : contacts) {
    if (nc.contact->index == roles.carrier) {
      r.carrier = &nc;
    } else if (nc.contact->index == roles.arriving) {
      r.arriving = &nc;
    } else {
      r.free.push_back(&nc);
    }
  }
  if (r.carrier == nullptr) throw std::logic_error("freeBaseNodeDynamics: no support carries");
  return r;
}

// The first rnea, with the free contacts acting but not the supports: W and its derivatives
// w.r.t. its sources, x's first three parts (3 n), then each free contact's applied wrench (6:
// W = ... - X_f w_f).
template <class S>
void worldWrench(const Model& model, DerivativeData<S>& dd, const std::array<VectorX<S>, 3>& qva,
                 const std::vector<NodeContact*>& free, Wrench6<S>& world,
                 std::vector<Wrench6<S>>& dworld) {
  const int n = model.nv();
  std::vector<ExternalWrench<S>> external;
  for (const NodeContact* f : free) external.push_back(appliedWrench<S>(*f));
  rneaDerivatives(model, dd, qva[0], qva[1], qva[2], std::span<const ExternalWrench<S>>(external));
  const auto nf = static_cast<int>(free.size());
  dworld.resize(static_cast<std::size_t>(3 * n + 6 * nf));
  for (int r = 0; r < 6; ++r) {
    world[r] = r < 3 ? dd.root_wrench.linear(r) : dd.root_wrench.angular(r - 3);
    for (int k = 0; k < n; ++k) {
      dworld[static_cast<std::size_t>(k)][r] = dd.dwrench_dq(r, k);
      dworld[static_cast<std::size_t>(n + k)][r] = dd.dwrench_dv(r, k);
      dworld[static_cast<std::size_t>(2 * n + k)][r] = dd.dwrench_da(r, k);
    }
  }
  for (int i = 0; i < nf; ++i) {
    const WorldFrame<S> ff =
        worldFrame(model, dd, free[static_cast<std::size_t>(i)]->contact->frame);
    for (int k = 0; k < 6; ++k) {
      Wrench6<S> unit;
      unit.fill(S(0.0));
      unit[k] = S(1.0);
      const Wrench6<S> g = toWorld(ff, unit);
      for (int r = 0; r < 6; ++r) {
        dworld[static_cast<std::size_t>(3 * n + 6 * i + k)][r] = S(0.0) - g[r];
      }
    }
  }
}

// The second rnea, with the supports' wrenches (carrier, arriving) and the free contacts acting,
// and each one's maps (externalMaps, in that order into ws.ext_a ...).
template <class S>
void actingRnea(const Model& model, DerivativeData<S>& dd, const std::array<VectorX<S>, 3>& qva,
                const NodeRoles& roles, const std::vector<const DerivedSupport<S>*>& derived,
                NodeWorkspace& ws) {
  std::vector<const NodeContact*> acting{roles.carrier};
  if (roles.arriving != nullptr) acting.push_back(roles.arriving);
  std::vector<ExternalWrench<S>> external;
  for (std::size_t s = 0; s < acting.size(); ++s) {
    ExternalWrench<S> e{acting[s]->contact->frame, {}};
    for (int k = 0; k < 3; ++k) {
      e.wrench.linear(k) = derived[s]->e[k];
      e.wrench.angular(k) = derived[s]->e[3 + k];
    }
    external.push_back(e);
  }
  for (const NodeContact* f : roles.free) {
    acting.push_back(f);
    external.push_back(appliedWrench<S>(*f));
  }
  rneaDerivatives(model, dd, qva[0], qva[1], qva[2], std::span<const ExternalWrench<S>>(external));
  ws.ext_a.resize(acting.size());
  ws.ext_a_rate.resize(acting.size());
  ws.ext_b.resize(acting.size());
  for (std::size_t c = 0; c < acting.size(); ++c) {
    externalMaps(model, *acting[c], dd, ws.ext_a[c], ws.ext_a_rate[c], ws.ext_b[c]);
  }
}

// D = d tau / d(sources), value ws.total and tangent ws.total_rate: the second rnea's partials
// (a free contact's source: its own A) plus A de through the supports' wrenches (A = ext_a's
// value, its rate the tangent).
template <class S>
void totalDerivatives(const DerivativeData<S>& dd, int n, int nw, int sources,
                      const std::vector<const DerivedSupport<S>*>& derived, NodeWorkspace& ws) {
  const auto supports = static_cast<int>(derived.size());
  Eigen::MatrixXd &dv = ws.total, &dt = ws.total_rate;
  dv.resize(n, sources);
  dt.resize(n, sources);
  for (int j = 0; j < sources; ++j) {
    for (int i = 0; i < n; ++i) {
      double val = 0.0, tan = 0.0;
      if (j < 3 * n) {
        const S& acc = j < n ? dd.dtau_dq(i, j)
                             : (j < 2 * n ? dd.dtau_dv(i, j - n) : dd.dtau_da(i, j - 2 * n));
        val = valueOf(acc);
        tan = tangentOf(acc);
      } else if (j < nw) {
        const auto c = static_cast<std::size_t>(supports + (j - 3 * n) / 6);
        val = ws.ext_a[c](i, (j - 3 * n) % 6);
        tan = ws.ext_a_rate[c](i, (j - 3 * n) % 6);
      }
      for (int s = 0; s < supports; ++s) {
        const Wrench6<S>& de =
            derived[static_cast<std::size_t>(s)]->de[static_cast<std::size_t>(j)];
        const Eigen::MatrixXd& av = ws.ext_a[static_cast<std::size_t>(s)];
        const Eigen::MatrixXd& ar = ws.ext_a_rate[static_cast<std::size_t>(s)];
        for (int k = 0; k < 6; ++k) {
          val += av(i, k) * valueOf(de[k]);
          tan += av(i, k) * tangentOf(de[k]) + ar(i, k) * valueOf(de[k]);
        }
      }
      dv(i, j) = val;
      dt(i, j) = tan;
    }
  }
}

// tau and d tau / d(node columns) from D: x's columns; the arriving support's inputs; a free
// contact's inputs through w = s w^ (as contactColumns).
template <class S>
void storeTorques(const DerivativeData<S>& dd, const NodeRoles& roles, int n, int nw, int columns,
                  NodeWorkspace& ws) {
  const Eigen::MatrixXd& dv = ws.total;
  ws.tau.resize(n);
  for (int i = 0; i < n; ++i) ws.tau(i) = valueOf(dd.tau(i));
  ws.dtau.setZero(n, columns);
  ws.dtau.leftCols(3 * n) = dv.leftCols(3 * n);
  if (roles.arriving != nullptr) {
    const int m = roles.arriving->contact->components;
    ws.dtau.middleCols(roles.arriving->column, m) = dv.middleCols(nw, m);
  }
  for (std::size_t i = 0; i < roles.free.size(); ++i) {
    const NodeContact& f = *roles.free[i];
    ws.dtau.middleCols(f.column, f.contact->components) =
        f.s * dv.middleCols(3 * n + 6 * static_cast<int>(i), f.contact->components);
  }
}

// tau' and d tau' / d(node columns) from D's value and tangent: d/dx_e = D_e' + D_(e-1) as in
// dualNodeDynamics; the arriving support's w^ (D'), w^' (D) and sigma' (D_sigma, in its s'
// column); a free contact's w^ (s' D + s D'), w^' (s D) and s' (D w^).
void storeTorqueRates(const Eigen::VectorXd& tau_dot, const NodeRoles& roles, int n, int nw,
                      int columns, NodeWorkspace& ws) {
  const Eigen::MatrixXd &dv = ws.total, &dt = ws.total_rate;
  ws.tau_dot = tau_dot;
  ws.dtau_dot.setZero(n, columns);
  for (int e = 0; e <= 3; ++e) {
    if (e < 3) ws.dtau_dot.middleCols(e * n, n) += dt.middleCols(e * n, n);
    if (e > 0) ws.dtau_dot.middleCols(e * n, n) += dv.middleCols((e - 1) * n, n);
  }
  if (const NodeContact* b = roles.arriving) {
    const int m = b->contact->components;
    ws.dtau_dot.middleCols(b->column, m) = dt.middleCols(nw, m);
    ws.dtau_dot.middleCols(b->column + m, m) = dv.middleCols(nw, m);
    ws.dtau_dot.col(b->column + 2 * m) = dv.col(nw + m);
  }
  for (std::size_t i = 0; i < roles.free.size(); ++i) {
    const NodeContact& f = *roles.free[i];
    const int mf = f.contact->components, base = f.column, src = 3 * n + 6 * static_cast<int>(i);
    ws.dtau_dot.middleCols(base, mf) =
        f.s_rate * dv.middleCols(src, mf) + f.s * dt.middleCols(src, mf);
    ws.dtau_dot.middleCols(base + mf, mf) = f.s * dv.middleCols(src, mf);
    ws.dtau_dot.col(base + 2 * mf) = dv.middleCols(src, mf) * f.w;
  }
}

// The supports' node contacts: their derived wrenches as the rows read them (w, s and
// `derived`: x's columns, the free contacts' inputs through w = s w^, the arriving one's w^);
// the arriving one's s' becomes sigma' (its s' column holds d tau' / d sigma').
template <class S>
void storeSupports(const NodeRoles& roles, const std::vector<const DerivedSupport<S>*>& derived,
                   int n, int nw, int columns, NodeWorkspace& ws) {
  const int m = roles.arriving != nullptr ? roles.arriving->contact->components : 0;
  ws.derived.resize(2);
  for (std::size_t s = 0; s < derived.size(); ++s) {
    NodeContact& nc = s == 0 ? *roles.carrier : *roles.arriving;
    const DerivedSupport<S>& sup = *derived[s];
    RowMajor6Xd& d = ws.derived[s];
    d.setZero(6, columns);
    for (int j = 0; j < 3 * n; ++j) {
      for (int r = 0; r < 6; ++r) d(r, j) = valueOf(sup.dhat[static_cast<std::size_t>(j)][r]);
    }
    for (std::size_t i = 0; i < roles.free.size(); ++i) {
      const NodeContact& f = *roles.free[i];
      for (int k = 0; k < f.contact->components; ++k) {
        const auto src = static_cast<std::size_t>(3 * n + 6 * static_cast<int>(i) + k);
        for (int r = 0; r < 6; ++r) d(r, f.column + k) = f.s * valueOf(sup.dhat[src][r]);
      }
    }
    for (int k = 0; k < m; ++k) {
      for (int r = 0; r < 6; ++r) {
        d(r, roles.arriving->column + k) = valueOf(sup.dhat[static_cast<std::size_t>(nw + k)][r]);
      }
    }
    nc.w.resize(6);
    for (int r = 0; r < 6; ++r) nc.w(r) = valueOf(sup.hat[r]);
    nc.s = valueOf(sup.factor);
    nc.derived = &d;
  }
  if (roles.arriving != nullptr) roles.arriving->s_rate = roles.arriving->sigma_rate;
}

// The free base's node dynamics, on S = double (tau and its derivatives) or Dual<double> (with
// d tau / dt): rnea with the free contacts but without the supports gives W and dW (worldWrench);
// the supports' wrenches follow (deriveSupports); rnea with them too gives tau and d tau / dx at
// fixed wrenches and each contact's A = d tau / d e (actingRnea), so D = d tau/dx|_e + sum A
// de/dx (totalDerivatives). On Dual<double> D's tangents are the exact time derivatives (every
// input seeded with its rate). The node contacts of the supports get their derived wrenches
// (storeSupports), which the duration's chain rule and the rows read.
template <class S>
void freeBaseNodeDynamics(const Problem& p, const std::array<Eigen::VectorXd, 4>& x,
                          std::vector<NodeContact>& contacts, int columns, NodeWorkspace& ws) {
  const Model& model = p.model();
  const int n = p.numJoints();
  const NodeRoles roles = nodeRoles(p, contacts);
  std::array<VectorX<S>, 3> qva;  // (q, q', q''), with their rates on Dual<double>
  for (int e = 0; e < 3; ++e) {
    qva[static_cast<std::size_t>(e)].resize(n);
    for (int j = 0; j < n; ++j)
      qva[static_cast<std::size_t>(e)](j) = seeded<S>(x[e](j), x[e + 1](j));
  }
  DerivativeData<S>& dd = derivativeData<S>(ws);
  Wrench6<S> world;
  std::vector<Wrench6<S>> dworld;
  worldWrench(model, dd, qva, roles.free, world, dworld);
  DerivedSupport<S> sc, sb;
  deriveSupports(model, dd, world, dworld, *roles.carrier, roles.arriving, sc, sb);
  std::vector<const DerivedSupport<S>*> derived{&sc};
  if (roles.arriving != nullptr) derived.push_back(&sb);
  actingRnea(model, dd, qva, roles, derived, ws);
  const auto nw = static_cast<int>(dworld.size());
  const int m = roles.arriving != nullptr ? roles.arriving->contact->components : 0;
  totalDerivatives(dd, n, nw, nw + m + 1, derived, ws);
  storeTorques(dd, roles, n, nw, columns, ws);
  if constexpr (!std::is_same_v<S, double>) {
    Eigen::VectorXd tau_dot(n);
    for (int i = 0; i < n; ++i) tau_dot(i) = dd.tau(i).tangent;
    storeTorqueRates(tau_dot, roles, n, nw, columns, ws);
  }
  storeSupports(roles, derived, n, nw, columns, ws);
}

// The node contacts of the extra contacts in their phase (`active`), from their inputs at the
// node (contactInputsAt in double), their input columns from `columns` in order.
void nodeContactsOf(const Problem& p, const ContactInputs<double>& cin,
                    const std::vector<char>& active, const std::vector<int>& columns,
                    std::vector<NodeContact>* out) {
  out->clear();
  for (std::size_t c = 0, a = 0; c < p.contacts().size(); ++c) {
    if (active[c] == 0) continue;
    const ExtraContact& ec = p.contacts()[c];
    NodeContact nc;
    nc.contact = &ec;
    nc.s = cin.value[ec.envelopeRow()];
    nc.s_rate = cin.rate[ec.envelopeRow()];
    nc.w = cin.value.segment(ec.row, ec.components);
    nc.w_rate = cin.rate.segment(ec.row, ec.components);
    nc.column = columns[a++];
    if (ec.ramp_row >= 0) {
      nc.sigma = cin.value[ec.ramp_row];
      nc.sigma_rate = cin.rate[ec.ramp_row];
    }
    out->push_back(std::move(nc));
  }
}

// The objective's factors at a node (slots from slot[nr]): a joint's d tau / dt or tau (a line of
// the torque derivatives); the contact-wrench term's, the root's gain * (F, M at the sole) and an
// extra contact's gain * s w^_k (0 outside its phase).
void objectiveNode(const Problem& p, const NodeValues& in, const std::vector<int>& slot,
                   Eigen::VectorXd* f, RowMajorXd* d, std::vector<const double*>* line) {
  const std::size_t nr = p.rows().size();
  const bool on_change = p.objective().type == ObjectiveType::torque_change_squared;
  const std::size_t nj = p.objectiveJoints().size();
  for (std::size_t k = 0; k < nj; ++k) {
    const int j = p.objectiveJoints()[k];
    const auto ri = static_cast<Eigen::Index>(slot[nr + k]);
    if (ri < 0) continue;
    (*f)(ri) = on_change ? in.tau_dot(j) : in.tau(j);
    (*line)[static_cast<std::size_t>(ri)] =
        on_change ? in.dtau_dot.row(j).data() : in.dtau.row(j).data();
  }
  const auto& factors = p.objectiveWrenchFactors();
  for (std::size_t k = 0; k < factors.size(); ++k) {
    const Problem::WrenchFactor& wf = factors[k];
    const auto ri = static_cast<Eigen::Index>(slot[nr + nj + k]);
    if (ri < 0) continue;
    if (wf.contact < 0) {
      (*f)(ri) = wf.gain * in.sole_wrench(wf.component);
      d->row(ri) = wf.gain * in.dsole_wrench.row(wf.component);
      continue;
    }
    d->row(ri).setZero();
    if (const NodeContact* nc = in.contact(wf.contact)) {  // s w^_k in its phase, 0 outside
      (*f)(ri) = wf.gain * (nc->s * nc->w(wf.component));
      addWrenchDerivative(*nc, wf.component, wf.gain * nc->s, d->row(ri));
    }
  }
}

// Every continuous row and objective factor at one instant (values f, size nr + no) and their
// derivatives (`columns` entries each) w.r.t. x = (q, q', q'', q''') (column d n + j for x_d[j])
// and the inputs of the extra contacts in phase (`contacts`, NodeContact::column).
// Only the rows with slot[r] >= 0 (continuous rows, then objective factors) are computed, into
// f's entry slot[r] and the derivatives at (*line)[slot[r]]: a row of the workspace's torque
// derivatives for a joint's torque (or its rate), else d's row slot[r] (f, d and line have as many
// rows as there are slots); the others (a contact's rows outside its phase, rows whose Jacobian is
// not needed) are skipped.
void nodeJacobian(const Problem& p, const std::array<Eigen::VectorXd, 4>& x,
                  std::vector<NodeContact>& contacts, int columns, const std::vector<int>& slot,
                  int slots, NodeWorkspace& ws, Eigen::VectorXd* f, RowMajorXd* d,
                  std::vector<const double*>* line) {
  const Model& model = p.model();
  const int n = p.numJoints();
  f->setZero(slots);
  d->resize(slots, columns);  // every row of d that a line points to is written whole below
  line->assign(static_cast<std::size_t>(slots), nullptr);
  // The columns from 3 n on (x_3 and the contacts' inputs) are zero for tau and the root wrench
  // but for the contacts' part (contactColumns).
  ws.dtau.resize(n, columns);
  ws.dtau.rightCols(columns - 3 * n).setZero();
  ws.dwrench.resize(6, columns);
  ws.dwrench.rightCols(columns - 3 * n).setZero();
  ws.ext_a.resize(contacts.size());
  ws.ext_a_rate.resize(contacts.size());
  ws.ext_b.resize(contacts.size());
  if (model.hasMimicJoints()) ws.dtree_tau.setZero(model.numTreeJoints(), columns);
  Eigen::Matrix<double, 6, 1> wrench;
  if (p.freeBase()) {  // no root wrench: the supports carry everything
    if (p.needsTorqueDerivative()) {
      freeBaseNodeDynamics<Dual<double>>(p, x, contacts, columns, ws);
    } else {
      freeBaseNodeDynamics<double>(p, x, contacts, columns, ws);
    }
    wrench.setZero();
    ws.dwrench.setZero();
  } else {
    if (p.needsTorqueDerivative()) {
      dualNodeDynamics(p, x, contacts, columns, ws, wrench);
    } else {
      plainNodeDynamics(p, x, contacts, ws, wrench);
    }
    contactColumns(p, contacts, ws);
  }
  const Eigen::Matrix<double, 6, 1> sw = soleWrench(p, wrench, ws);
  // Frames: placements and their q-derivatives (each frame's Jacobian once per node).
  if (!p.rowFrames().empty()) {
    kinematicsDerivatives(model, ws.kin, x[0]);
    ws.have_jacobian.assign(static_cast<std::size_t>(model.numFrames()), 0);
    ws.have_rotation_jacobian.assign(static_cast<std::size_t>(model.numFrames()), 0);
  }
  const NodeFrames frames(model, ws.kin, ws.jacobian, ws.rotation_jacobian, ws.have_jacobian,
                          ws.have_rotation_jacobian);
  const NodeValues values{p,           n,       x,           ws.tau,       ws.tau_dot,
                          ws.tree_tau, ws.dtau, ws.dtau_dot, ws.dtree_tau, sw,
                          ws.dsw,      frames,  contacts};
  const std::size_t nr = p.rows().size();
  for (std::size_t r = 0; r < nr; ++r) {
    if (slot[r] < 0) continue;
    const auto ri = static_cast<Eigen::Index>(slot[r]);
    NodeRow out{(*f)(ri), d->row(ri), (*line)[static_cast<std::size_t>(ri)]};
    rowNode(p.rows()[r], values, out);
  }
  objectiveNode(p, values, slot, f, d, line);
  for (int ri = 0; ri < slots; ++ri) {
    if ((*line)[static_cast<std::size_t>(ri)] == nullptr) {
      (*line)[static_cast<std::size_t>(ri)] = d->row(ri).data();
    }
  }
}

// The joints whose (q, q', q'', q''') the node derivatives of continuous row or objective factor
// f (nodeJacobian's numbering) can depend on, ascending: a joint's torque or its rate depends
// only on the joints on its own branch (its ancestors and descendants: the others' derivatives
// are structurally zero, rneaDerivatives), a frame's pose only on its body's ancestors, an extra
// contact's own wrench rows on none; the rest (the root wrench's rows) and every row of a model
// with mimic joints or a free base (its supports' wrenches derive from every joint) on all of
// them. The columns of the other joints are exact zeros at every node: skipping them changes
// nothing but the work.
std::vector<int> factorSupport(const Problem& p, int f) {
  const Model& model = p.model();
  const int n = p.numJoints();
  std::vector<char> mark(static_cast<std::size_t>(n), 0);
  SupportMarks marks(p, mark);
  const auto nr = static_cast<int>(p.rows().size());
  const auto nj = static_cast<int>(p.objectiveJoints().size());
  if (model.hasMimicJoints() || p.freeBase()) {  // a free base: the supports' wrenches too
    marks.all();
  } else if (f < nr) {
    rowSupport(p.rows()[static_cast<std::size_t>(f)], marks);
  } else if (f - nr < nj) {
    marks.branch(p.objectiveJoints()[static_cast<std::size_t>(f - nr)]);
  } else if (p.objectiveWrenchFactors()[static_cast<std::size_t>(f - nr - nj)].contact < 0) {
    marks.all();  // the root wrench
  }
  std::vector<int> joints;
  for (int j = 0; j < n; ++j) {
    if (mark[static_cast<std::size_t>(j)] != 0) joints.push_back(j);
  }
  return joints;
}

// The runs [first, first + count) of consecutive joints in `joints` (ascending, < n), each widened
// to a multiple of 4 joints where it fits (the vector kernels' width; the joints added are
// outside the support, their columns exact zeros), touching runs merged.
std::vector<std::array<int, 2>> jointRuns(const std::vector<int>& joints, int n) {
  std::vector<char> on(static_cast<std::size_t>(n), 0);
  for (const int j : joints) on[static_cast<std::size_t>(j)] = 1;
  std::vector<std::array<int, 2>> runs;
  for (int pass = 0; pass < 4; ++pass) {
    runs.clear();
    for (int j = 0; j < n;) {
      if (on[static_cast<std::size_t>(j)] == 0) {
        ++j;
        continue;
      }
      int e = j;
      while (e < n && on[static_cast<std::size_t>(e)] != 0) ++e;
      runs.push_back({j, e - j});
      j = e;
    }
    bool widened = false;
    for (const std::array<int, 2>& r : runs) {
      const int width = std::min(n, (r[1] + 3) / 4 * 4);
      const int end = std::min(n, r[0] + width), first = end - width;
      for (int j = first; j < end; ++j) {
        widened = widened || on[static_cast<std::size_t>(j)] == 0;
        on[static_cast<std::size_t>(j)] = 1;
      }
    }
    if (!widened) break;
  }
  return runs;
}

// "" when contactColumns differentiates the tree joints' own torques w.r.t. contact c's wrench
// (no mimic joints, or each coordinate drives at most one tree joint on the path from the root to
// c's frame, with a multiplier other than 0); else why not.
std::string mimicPathSupport(const Model& model, const ExtraContact& c) {
  if (!model.hasMimicJoints()) return {};
  std::vector<char> seen(static_cast<std::size_t>(model.nv()), 0);
  for (int b = model.frames()[static_cast<std::size_t>(c.frame)].body; b > 0;
       b = model.bodies()[static_cast<std::size_t>(b)].parent) {
    const int t = model.bodies()[static_cast<std::size_t>(b)].joint;
    const Joint& j = model.treeJoints()[static_cast<std::size_t>(t)];
    char& s = seen[static_cast<std::size_t>(j.coordinate)];
    if (s != 0 || j.multiplier == 0.0) {
      return "the contact at '" + model.frames()[static_cast<std::size_t>(c.frame)].name +
             "', whose path from the root has two joints driven by '" +
             model.joints()[static_cast<std::size_t>(j.coordinate)].name +
             "' (a mimic joint), or one with multiplier 0";
    }
    s = 1;
  }
  return {};
}

template <int N>
class AnalyticIntervalResidual final : public LabelledBlock {
 public:
  // `values`: the Jet block of the same interval, whose plain double pass gives the values.
  AnalyticIntervalResidual(const Problem& p, int interval,
                           std::shared_ptr<const Tightening> tightening,
                           std::shared_ptr<const ResidualBlock> values)
      : p_(p),
        setup_(p, interval, N),
        layout_(p, p.intervalBlocks(interval)),
        tightening_(std::move(tightening)),
        values_(std::move(values)) {
    for (int c = setup_.first; c < setup_.first + p.splineOrder(); ++c) span_cols_.push_back(c);
    // Each span control point's local variable (-1: fixed) and whether it is the first to use it
    // (tied columns share one); the local columns no control point or T writes.
    const int n = p.numJoints();
    std::vector<char> written(static_cast<std::size_t>(layout_.size), 0);
    for (int i = 0; i < p.splineOrder(); ++i) {
      const int b = p.columnBlock(setup_.first + i);
      const int l = b < 0 ? -1 : layout_.offset[layout_.position(b)];
      local_.push_back(l);
      accumulate_.push_back(l >= 0 && written[static_cast<std::size_t>(l)] != 0 ? 1 : 0);
      if (l >= 0) std::fill_n(written.begin() + l, n, 1);
    }
    written[static_cast<std::size_t>(layout_.offset[layout_.blocks.size() - 1])] = 1;
    for (int l = 0; l < layout_.size; ++l) {
      if (written[static_cast<std::size_t>(l)] == 0) other_columns_.push_back(l);
    }
    // The support patterns of the rows and objective factors: the chain rule's joint runs, and
    // the local column spans they fill in G (the runs in each span control point's columns, T and
    // the columns no control point writes; other_columns_ holds those).
    const int nf = static_cast<int>(p.rows().size()) + p.numObjectiveFactors();
    std::vector<char> distinct_local(static_cast<std::size_t>(layout_.size), 0);
    for (int i = 0; i < p.splineOrder(); ++i) {
      if (local_[static_cast<std::size_t>(i)] >= 0 &&
          accumulate_[static_cast<std::size_t>(i)] == 0) {
        distinct_local[static_cast<std::size_t>(local_[static_cast<std::size_t>(i)])] = 1;
      }
    }
    for (int f = 0; f < nf; ++f) {
      std::vector<std::array<int, 2>> runs = jointRuns(factorSupport(p, f), n);
      auto it = std::find_if(patterns_.begin(), patterns_.end(),
                             [&](const Pattern& q) { return q.runs == runs; });
      if (it == patterns_.end()) {
        Pattern q;
        std::vector<char> on(static_cast<std::size_t>(layout_.size), 0);
        on[static_cast<std::size_t>(layout_.offset[layout_.blocks.size() - 1])] = 1;
        for (const int c : other_columns_) on[static_cast<std::size_t>(c)] = 1;
        for (int l = 0; l < layout_.size; ++l) {
          if (distinct_local[static_cast<std::size_t>(l)] == 0) continue;
          for (const std::array<int, 2>& r : runs) {
            std::fill_n(on.begin() + l + r[0], r[1], 1);
          }
        }
        for (int l = 0; l < layout_.size;) {
          if (on[static_cast<std::size_t>(l)] == 0) {
            ++l;
            continue;
          }
          int e = l;
          while (e < layout_.size && on[static_cast<std::size_t>(e)] != 0) ++e;
          q.spans.push_back({l, e - l});
          l = e;
        }
        q.runs = std::move(runs);
        patterns_.push_back(std::move(q));
        it = patterns_.end() - 1;
      }
      row_pattern_.push_back(static_cast<int>(it - patterns_.begin()));
    }
    for (const Eigen::MatrixXd* m : {&setup_.bern, &setup_.objective_map}) {
      std::vector<double>& rm = m == &setup_.bern ? bern_ : objective_map_;
      for (int i = 0; i <= N; ++i) {
        for (int k = 0; k <= N; ++k) rm.push_back((*m)(i, k));
      }
    }
    columns_ = 4 * n;
    for (const ExtraContact& c : p.contacts()) {
      contact_active_.push_back(c.activeOn(interval) ? 1 : 0);
      if (!c.activeOn(interval)) continue;
      contact_columns_.push_back(columns_);
      columns_ += 2 * c.components + 1;
    }
  }

  int numRows() const override { return setup_.numRows(); }
  const std::vector<int>& blocks() const override { return layout_.blocks; }
  RowKind kind(int row) const override { return setup_.kind(row); }
  std::string label(int row) const override { return setup_.label(p_, row); }

  // The values are the Jet block's plain double pass (one rnea per node: Ceres' values-only
  // evaluations of trial steps cost no derivatives, and the values are the Jet block's to the
  // last bit — a trial point's cost and the same point's cost with Jacobians agree exactly,
  // which Ceres' step acceptance needs: values from the derivatives' run, equal to rounding,
  // made the step plan stall). The Jacobian comes from the analytic node derivatives, every
  // row written straight into Ceres' row-major blocks.
  bool evaluate(const std::vector<const double*>& params, double* values,
                const std::vector<double*>* jacobians) const override {
    if (!values_->evaluate(params, values, nullptr)) return false;
    if (jacobians == nullptr) return true;
    Scratch& s = scratch();
    std::vector<int>& all = s.rows;
    all.resize(static_cast<std::size_t>(numRows()));
    for (int r = 0; r < numRows(); ++r) all[static_cast<std::size_t>(r)] = r;
    assignSlots(all, s);
    nodes(params, s);
    // The wanted blocks but the duration's (one column, last): their local offsets, sizes and
    // outputs; row k of block b starts at base[b] + k size[b].
    const std::size_t last = layout_.blocks.size() - 1;
    std::vector<int>& offset = s.copy_offset;
    std::vector<int>& size = s.copy_size;
    std::vector<double*>& base = s.copy_base;
    std::vector<double*>& out = s.copy_out;
    offset.clear();
    size.clear();
    base.clear();
    for (std::size_t bp = 0; bp < last; ++bp) {
      if ((*jacobians)[bp] == nullptr) continue;
      offset.push_back(layout_.offset[bp]);
      size.push_back(p_.blockSizes()[layout_.blocks[bp]]);
      base.push_back((*jacobians)[bp]);
    }
    out.resize(base.size());
    const int copies = static_cast<int>(base.size());
    double* const t_out = (*jacobians)[last];
    const int t_local = layout_.offset[last];
    jacobianRows(all, s, [&](int k, double scale, const double* line, double t_add) {
      for (int b = 0; b < copies; ++b) {
        const auto i = static_cast<std::size_t>(b);
        out[i] = base[i] + static_cast<std::ptrdiff_t>(k) * size[i];
      }
      kernels::scaledCopiesStreaming(line, copies, offset.data(), size.data(), out.data(), scale);
      if (t_out != nullptr) t_out[k] = scale * line[t_local] + t_add;
    });
    kernels::streamFence();
    return true;
  }

  // Only the chosen rows' Jacobians: the Bernstein and objective maps of the node Jacobians of
  // the rows with a chosen entry (an inequality that is inactive at this point costs nothing).
  bool evaluatePicked(const std::vector<const double*>& params, const std::vector<int>& sizes,
                      double* values, const RowPicker& pick, int extra, std::vector<int>* rows,
                      Eigen::MatrixXd* jac, bool values_known) const override {
    if (!values_known && !values_->evaluate(params, values, nullptr)) return false;
    pick(values, rows);
    Scratch& s = scratch();
    assignSlots(*rows, s);
    nodes(params, s);
    int local = 0;
    for (int b : sizes) local += b;
    if (local != layout_.size) throw std::logic_error("evaluatePicked: block sizes differ");
    jac->resize(static_cast<Eigen::Index>(rows->size()), layout_.size + extra);
    const int t_local = layout_.offset[layout_.blocks.size() - 1];
    jacobianRows(*rows, s, [&](int k, double scale, const double* line, double t_add) {
      jac->row(k).head(layout_.size) =
          scale * Eigen::Map<const Eigen::RowVectorXd>(line, layout_.size);
      (*jac)(k, t_local) += t_add;
    });
    return true;
  }

 private:
  // The local columns a row's node Jacobians can be non-zero in (factorSupport): `runs` of joints
  // (first, count) in each span control point's columns, and the `spans` of local columns
  // (first, count) these and the other columns (T's, and those no control point writes) fill.
  struct Pattern {
    std::vector<std::array<int, 2>> runs, spans;
  };
  // A pattern's image buffer (nl x (N + 1)): only its spans are ever written, the rest stays
  // zero while `block` (this block's id) and `pattern` own it.
  struct Image {
    Eigen::MatrixXd mapped;
    long block = -1;
    int pattern = -1;
  };

  // Per-thread buffers of the Jacobian evaluations, kept between calls (sized for the largest
  // block seen).
  struct Scratch {
    std::vector<double> fv, g;         // node values nf x (N + 1); node Jacobians (nf nl) x (N + 1)
    std::vector<Image> images;         // per pattern: a row's Bernstein / objective image
    RowMajorXd d;                      // one node's derivatives (the rows nodeJacobian forms)
    std::vector<const double*> lines;  // per slot: its derivatives at the node
    Eigen::VectorXd f;
    std::vector<double> weights;  // the chain rule's, 4 per span control point
    std::array<Eigen::VectorXd, 4> x;
    Eigen::MatrixXd cp;
    std::vector<NodeContact> contacts;
    std::vector<int> rows;
    // Per continuous row and objective factor: its row in f, d, fv and G, or -1 (no chosen entry:
    // not computed); `slots` of them.
    std::vector<int> slot;
    std::vector<int> slot_row;  // per slot: its row or objective factor
    // evaluate's block outputs (scaledCopiesStreaming).
    std::vector<int> copy_offset, copy_size;
    std::vector<double*> copy_base, copy_out;
    int slots = 0;
    double t_dur = 0.0;
  };

  // The node rows the chosen block rows need: the continuous rows with a chosen entry and the
  // objective factors of chosen objective residuals.
  void assignSlots(const std::vector<int>& rows, Scratch& s) const {
    const int nr = static_cast<int>(p_.rows().size()), ne = static_cast<int>(setup_.entries.size());
    s.slot.assign(static_cast<std::size_t>(nr + p_.numObjectiveFactors()), -1);
    for (const int r : rows) {
      const int f =
          r < ne ? setup_.entries[static_cast<std::size_t>(r)].row : nr + (r - ne) / (N + 1);
      s.slot[static_cast<std::size_t>(f)] = 0;
    }
    s.slots = 0;
    for (int& v : s.slot) {
      if (v == 0) v = s.slots++;
    }
    s.slot_row.resize(static_cast<std::size_t>(s.slots));
    for (std::size_t f = 0; f < s.slot.size(); ++f) {
      if (s.slot[f] >= 0) s.slot_row[static_cast<std::size_t>(s.slot[f])] = static_cast<int>(f);
    }
  }
  static Scratch& scratch() {
    thread_local Scratch s;
    return s;
  }
  // Pattern q's image buffer, zero outside its spans.
  Eigen::MatrixXd& image(Scratch& s, int q) const {
    if (s.images.size() < patterns_.size()) s.images.resize(patterns_.size());
    Image& im = s.images[static_cast<std::size_t>(q)];
    if (im.block != id_ || im.pattern != q) {
      im.mapped.setZero(layout_.size, N + 1);
      im.block = id_;
      im.pattern = q;
    }
    return im.mapped;
  }
  // The image of the node Jacobians at `at` in G (stride `stride`) by the row-major map `map`
  // (outs x (N + 1)) over pattern q's spans, into `out` (leading dimension nl).
  void mapSpans(const double* g, std::ptrdiff_t stride, const double* map, int outs, int q,
                Eigen::MatrixXd& out) const {
    for (const std::array<int, 2>& sp : patterns_[static_cast<std::size_t>(q)].spans) {
      kernels::mapNodes(g + sp[0], stride, N + 1, map, outs, out.data() + sp[0], out.outerStride(),
                        sp[1]);
    }
  }
  // Column-major views of the scratch (nf = s.slots rows per node): fv(slot, node), and G with
  // column `node` the node's Jacobians, slot after slot (entry slot nl + l: d f_slot / d local l),
  // so that a row's node Jacobians are an nl x (N + 1) block (stride nf nl) that one pass maps to
  // its image, in which each coefficient's Jacobian is a contiguous column.
  Eigen::Map<Eigen::MatrixXd> nodeValues(Scratch& s) const { return {s.fv.data(), s.slots, N + 1}; }
  Eigen::Map<Eigen::MatrixXd> nodeJacobians(Scratch& s) const {
    return {s.g.data(), s.slots * layout_.size, N + 1};
  }

  // The rows' values and derivatives at the N + 1 nodes (rneaDerivatives and the frame
  // Jacobians), and the chain rule through the span's basis table and the duration into the node
  // Jacobians G.
  void nodes(const std::vector<const double*>& params, Scratch& s) const {
    const int k = p_.splineOrder();
    const int tpos = static_cast<int>(layout_.blocks.size()) - 1;
    const double t_dur = params[static_cast<std::size_t>(tpos)][0];
    s.t_dur = t_dur;
    spanControlPoints(params, s);
    const Eigen::Index rows = s.slots;
    s.fv.resize(static_cast<std::size_t>(rows * (N + 1)));
    s.g.resize(static_cast<std::size_t>(rows * (N + 1) * layout_.size));
    auto fv = nodeValues(s);
    NodeWorkspace& ws = nodeWorkspace(p_.model());
    const std::array<double, 4> scale_d = {1.0, 1.0 / t_dur, 1.0 / (t_dur * t_dur),
                                           1.0 / (t_dur * t_dur * t_dur)};
    s.weights.resize(static_cast<std::size_t>(4 * k));
    for (int node = 0; node <= N; ++node) {
      for (int e = 0; e <= 3; ++e) {
        s.x[e] = scale_d[e] * (setup_.basis[e].row(node) * s.cp).transpose();
      }
      nodeContacts(node, params, s);
      nodeJacobian(p_, s.x, s.contacts, columns_, s.slot, s.slots, ws, &s.f, &s.d, &s.lines);
      fv.col(node) = s.f;
      Eigen::Map<RowMajorXd> g(s.g.data() + static_cast<std::ptrdiff_t>(node) * rows * layout_.size,
                               rows, layout_.size);
      nodeChainRule(node, scale_d, s, g);
      nodeWrenchColumns(node, s, g);
    }
  }

  // Control points of the span's columns (k x n): the parameters', or the problem's fixed values.
  void spanControlPoints(const std::vector<const double*>& params, Scratch& s) const {
    const int n = p_.numJoints(), k = p_.splineOrder();
    Eigen::MatrixXd& cp = s.cp;
    cp.resize(k, n);
    for (int i = 0; i < k; ++i) {
      const int col = setup_.first + i;
      const int b = p_.columnBlock(col);
      const int bp = b < 0 ? -1 : layout_.position(b);
      for (int j = 0; j < n; ++j) {
        cp(i, j) = b < 0 ? p_.fixedValue(col, j) : params[static_cast<std::size_t>(bp)][j];
      }
    }
  }

  // The contacts' inputs at the node, as the Jet block's (contactInputsAt in double).
  void nodeContacts(int node, const std::vector<const double*>& params, Scratch& s) const {
    const auto basis = [&](int e, int col) { return setup_.basis[e](node, col - setup_.first); };
    const ContactInputs<double> cin = contactInputsAt<double>(
        p_, contact_active_, span_cols_, basis, 1.0 / s.t_dur, layout_, params, 0);
    nodeContactsOf(p_, cin, contact_active_, contact_columns_, &s.contacts);
  }

  // Chain rule: d f / d P_ij = sum_e T^-e B_e[node][i] d(:, e n + j); d f / dT =
  // - sum_e (e / T) d(:, e n ..) x_e (d's rows: s.lines).
  void nodeChainRule(int node, const std::array<double, 4>& scale_d, Scratch& s,
                     Eigen::Map<RowMajorXd>& g) const {
    const int n = p_.numJoints(), k = p_.splineOrder();
    const int t_local = layout_.offset[static_cast<int>(layout_.blocks.size()) - 1];
    const Eigen::Index rows = s.slots;
    const std::vector<const double*>& line = s.lines;
    for (const int c : other_columns_) g.col(c).setZero();
    double* weights = s.weights.data();
    for (int i = 0; i < k; ++i) {
      for (int e = 0; e <= 3; ++e) weights[4 * i + e] = setup_.basis[e](node, i) * scale_d[e];
    }
    // Over each batch of consecutive slots of one pattern, the pattern's joint runs.
    for (Eigen::Index r0 = 0; r0 < rows;) {
      const int q =
          row_pattern_[static_cast<std::size_t>(s.slot_row[static_cast<std::size_t>(r0)])];
      Eigen::Index r1 = r0 + 1;
      while (r1 < rows &&
             row_pattern_[static_cast<std::size_t>(s.slot_row[static_cast<std::size_t>(r1)])] ==
                 q) {
        ++r1;
      }
      for (const std::array<int, 2>& run : patterns_[static_cast<std::size_t>(q)].runs) {
        kernels::chainRule(line.data() + r0, run[0], n, run[1], k, weights, local_.data(),
                           accumulate_.data(), static_cast<int>(r1 - r0),
                           g.data() + r0 * g.outerStride() + run[0], g.outerStride());
      }
      r0 = r1;
    }
    using ConstMap = Eigen::Map<const Eigen::VectorXd>;
    for (Eigen::Index r = 0; r < rows; ++r) {
      const double* a = line[static_cast<std::size_t>(r)];
      double t = -(1.0 / s.t_dur) * ConstMap(a + n, n).dot(s.x[1]);
      for (int e = 2; e <= 3; ++e) t -= (e / s.t_dur) * ConstMap(a + e * n, n).dot(s.x[e]);
      g(r, t_local) = t;
    }
  }

  // The wrench points: w^ = unit sum_w B_0[node][w] W_w, w^' = unit sum_w B_1[node][w] W_w / T;
  // s' = B_1 / T as well: d/dT of w^' and s' is -(1/T) times them.
  void nodeWrenchColumns(int node, Scratch& s, Eigen::Map<RowMajorXd>& g) const {
    const int k = p_.splineOrder();
    const int t_local = layout_.offset[static_cast<int>(layout_.blocks.size()) - 1];
    const Eigen::Index rows = s.slots;
    const std::vector<const double*>& line = s.lines;
    const double unit = p_.wrenchUnit(), t_dur = s.t_dur;
    using ConstMap = Eigen::Map<const Eigen::VectorXd>;
    for (const NodeContact& nc : s.contacts) {
      const ExtraContact& ec = *nc.contact;
      const int m = ec.components;
      for (std::size_t w = 0; w < ec.wrench_points.size(); ++w) {
        const int col = ec.wrench_points[w];
        if (col < setup_.first || col >= setup_.first + k) continue;
        const int bp = layout_.position(ec.wrench_blocks[w]);
        const double b0 = unit * setup_.basis[0](node, col - setup_.first);
        const double b1 = unit * setup_.basis[1](node, col - setup_.first) / t_dur;
        for (int e = 0; e < m; ++e) {
          for (Eigen::Index r = 0; r < rows; ++r) {
            const double* a = line[static_cast<std::size_t>(r)];
            g(r, layout_.offset[bp] + e) += b0 * a[nc.column + e] + b1 * a[nc.column + m + e];
          }
        }
      }
      for (Eigen::Index r = 0; r < rows; ++r) {
        const double* a = line[static_cast<std::size_t>(r)];
        g(r, t_local) -= (1.0 / t_dur) * (ConstMap(a + nc.column + m, m).dot(nc.w_rate) +
                                          nc.s_rate * a[nc.column + 2 * m]);
      }
    }
  }

  // The Jacobian rows `rows` (ascending block rows), each handed to emit(k, scale, line, t_add):
  // block row k (its place in `rows`) is scale * line[0, nl) with t_add added in the duration's
  // column. An entry row is +-scale times Bernstein coefficient `index` of its row's node
  // Jacobians, an objective residual fac L^T-row times the factor's plus the duration's sqrt(T)
  // term. A row with many chosen entries has all its coefficients mapped at once; else each
  // chosen coefficient is one map over the spans, into the buffer's column 0.
  template <class Emit>
  void jacobianRows(const std::vector<int>& rows, Scratch& s, const Emit& emit) const {
    const Tightening* tight = tightening_.get();
    const int ne = static_cast<int>(setup_.entries.size());
    const Eigen::Index nl = layout_.size;
    const auto nr = static_cast<int>(p_.rows().size());
    const auto gall = nodeJacobians(s);
    const auto entries_end =
        static_cast<std::size_t>(std::lower_bound(rows.begin(), rows.end(), ne) - rows.begin());
    // One row's image at a time, in its support pattern's buffer (nl x (N + 1), only the
    // pattern's spans written, the rest zero; in the first-level cache while its entries are
    // emitted): column i is Bernstein coefficient i's Jacobian.
    std::size_t k = 0;
    while (k < entries_end) {
      const int row_index = setup_.entries[static_cast<std::size_t>(rows[k])].row;
      std::size_t end = k;
      while (end < entries_end &&
             setup_.entries[static_cast<std::size_t>(rows[end])].row == row_index) {
        ++end;
      }
      const Eigen::Index at = s.slot[static_cast<std::size_t>(row_index)] * nl;
      const int q = row_pattern_[static_cast<std::size_t>(row_index)];
      Eigen::MatrixXd& mapped = image(s, q);
      const bool whole = 3 * (end - k) > static_cast<std::size_t>(N + 1);
      if (whole) mapSpans(gall.data() + at, gall.outerStride(), bern_.data(), N + 1, q, mapped);
      const double scale = p_.rows()[static_cast<std::size_t>(row_index)].scale;
      for (; k < end; ++k) {
        const IntervalEntry& en = setup_.entries[static_cast<std::size_t>(rows[k])];
        int column = en.index;
        if (!whole) {  // the one coefficient, into column 0
          mapSpans(gall.data() + at, gall.outerStride(), bern_.data() + en.index * (N + 1), 1, q,
                   mapped);
          column = 0;
        }
        emit(static_cast<int>(k), en.side > 0 ? scale : -scale, mapped.col(column).data(), 0.0);
      }
    }
    if (entries_end == rows.size()) return;
    const double fac = setup_.objectiveFactor(p_, tight) * std::sqrt(s.t_dur);
    const auto fv = nodeValues(s);
    int current = -1;
    for (; k < rows.size(); ++k) {
      const int o = rows[k] - ne, q = o / (N + 1), a = o % (N + 1);
      const int slot = s.slot[static_cast<std::size_t>(nr + q)];
      const int pattern = row_pattern_[static_cast<std::size_t>(nr + q)];
      Eigen::MatrixXd& mapped = image(s, pattern);
      if (q != current) {
        current = q;
        mapSpans(gall.data() + slot * nl, gall.outerStride(), objective_map_.data(), N + 1, pattern,
                 mapped);
      }
      const double t_add = fac / (2.0 * s.t_dur) * setup_.objective_map.row(a).dot(fv.row(slot));
      emit(static_cast<int>(k), fac, mapped.col(a).data(), t_add);
    }
  }

 private:
  const Problem& p_;
  IntervalSetup setup_;
  LocalLayout layout_;
  std::shared_ptr<const Tightening> tightening_;
  std::shared_ptr<const ResidualBlock> values_;
  std::vector<int> span_cols_;        // the span's K columns
  std::vector<char> contact_active_;  // per extra contact: in its phase on this interval
  std::vector<int> contact_columns_;  // per contact in phase: its first node input column
  std::vector<int> local_;  // per span control point: its first local variable (then j), or -1
  std::vector<unsigned char> accumulate_;  // per span control point: not the first to write them
  std::vector<int> other_columns_;  // local variables no control point or T writes (wrenches)
  std::vector<Pattern> patterns_;
  std::vector<int> row_pattern_;     // per continuous row and objective factor: its pattern
  long id_ = next_id_.fetch_add(1);  // tells this block's image buffers from another's
  static inline std::atomic<long> next_id_{0};
  int columns_ = 0;                           // node input columns: 4 n, then the contacts'
  std::vector<double> bern_, objective_map_;  // setup_'s maps, row-major
};

// The grid method's block at one instant u (grid_block.cpp) with its Jacobian from the analytic
// node derivatives (nodeJacobian) and the chain rule through the B-spline basis at u: values
// and rows are the Jet block's (`values`, its plain double pass), as in the interval block.
class AnalyticGridResidual final : public LabelledBlock {
 public:
  AnalyticGridResidual(const Problem& p, double u, double weight,
                       std::shared_ptr<const Tightening> tightening,
                       std::shared_ptr<const ResidualBlock> values)
      : p_(p),
        weight_(weight),
        tightening_(std::move(tightening)),
        values_(std::move(values)),
        layout_(p, values_->blocks()) {
    const int m = p.numControlPoints();
    const BSpline unit(p.splineOrder(), p.knots(), Eigen::MatrixXd::Identity(m, m));
    for (int d = 0; d <= 3; ++d) basis_[static_cast<std::size_t>(d)] = unit.evaluate(u, d);
    for (int c = 0; c < m; ++c) {
      bool used = false;
      for (int d = 0; d <= 3; ++d) used = used || basis_[static_cast<std::size_t>(d)][c] != 0.0;
      if (used) cols_.push_back(c);
    }
    const int n = p.numJoints();
    columns_ = 4 * n;
    for (const ExtraContact& c : p.contacts()) {
      active_.push_back(c.activeAt(u) ? 1 : 0);
      if (!c.activeAt(u)) continue;
      contact_columns_.push_back(columns_);
      columns_ += 2 * c.components + 1;
    }
    const auto nr = static_cast<int>(p.rows().size());
    slot_.assign(static_cast<std::size_t>(nr + p.numObjectiveFactors()), -1);
    for (int r = 0; r < nr; ++r) {
      if (!p.rowActiveAt(r, u)) continue;
      const Row& row = p.rows()[static_cast<std::size_t>(r)];
      if (std::isfinite(row.hi)) entries_.push_back({r, +1});
      if (std::isfinite(row.lo)) entries_.push_back({r, -1});
      if (std::isfinite(row.hi) || std::isfinite(row.lo)) slot_[static_cast<std::size_t>(r)] = 0;
    }
    for (int q = 0; q < p.numObjectiveFactors(); ++q) slot_[static_cast<std::size_t>(nr + q)] = 0;
    for (int& v : slot_) {
      if (v == 0) v = slots_++;
    }
    if (static_cast<int>(entries_.size()) + p.numObjectiveFactors() != values_->numRows()) {
      throw std::logic_error("analytic grid block: rows differ from the Jet block's");
    }
  }

  int numRows() const override { return values_->numRows(); }
  const std::vector<int>& blocks() const override { return layout_.blocks; }
  RowKind kind(int row) const override { return values_->kind(row); }
  std::string label(int row) const override { return values_->label(row); }

  bool evaluate(const std::vector<const double*>& params, double* values,
                const std::vector<double*>* jacobians) const override {
    if (!values_->evaluate(params, values, nullptr)) return false;
    if (jacobians == nullptr) return true;
    const int n = p_.numJoints();
    const std::size_t tpos = layout_.blocks.size() - 1;
    const int t_local = layout_.offset[tpos];
    const double t_dur = params[tpos][0], inv_t = 1.0 / t_dur;
    Scratch& s = scratch();
    // The node: x_e = T^-e sum_c B_e(u)[c] P_c, the contacts' inputs at u.
    const std::array<double, 4> scale_d = {1.0, inv_t, inv_t * inv_t, inv_t * inv_t * inv_t};
    for (int e = 0; e <= 3; ++e) s.x[static_cast<std::size_t>(e)].setZero(n);
    for (const int c : cols_) {
      const int b = p_.columnBlock(c);
      const int bp = b < 0 ? -1 : layout_.position(b);
      for (int e = 0; e <= 3; ++e) {
        const double w =
            scale_d[static_cast<std::size_t>(e)] * basis_[static_cast<std::size_t>(e)][c];
        if (w == 0.0) continue;
        for (int j = 0; j < n; ++j) {
          const double pj = b < 0 ? p_.fixedValue(c, j) : params[static_cast<std::size_t>(bp)][j];
          s.x[static_cast<std::size_t>(e)](j) += w * pj;
        }
      }
    }
    const auto basis = [&](int d, int col) { return basis_[static_cast<std::size_t>(d)][col]; };
    const ContactInputs<double> cin =
        contactInputsAt<double>(p_, active_, cols_, basis, inv_t, layout_, params, 0);
    nodeContactsOf(p_, cin, active_, contact_columns_, &s.contacts);
    NodeWorkspace& ws = nodeWorkspace(p_.model());
    nodeJacobian(p_, s.x, s.contacts, columns_, slot_, slots_, ws, &s.f, &s.d, &s.lines);
    // The chain rule, per slot: its derivatives w.r.t. the local variables (g's row).
    s.g.setZero(slots_, layout_.size);
    for (int r = 0; r < slots_; ++r) {
      const double* a = s.lines[static_cast<std::size_t>(r)];
      double* g = s.g.row(r).data();
      for (const int c : cols_) {
        const int b = p_.columnBlock(c);
        if (b < 0) continue;
        const int l = layout_.offset[static_cast<std::size_t>(layout_.position(b))];
        for (int e = 0; e <= 3; ++e) {
          const double w =
              scale_d[static_cast<std::size_t>(e)] * basis_[static_cast<std::size_t>(e)][c];
          if (w == 0.0) continue;
          for (int j = 0; j < n; ++j) g[l + j] += w * a[e * n + j];
        }
      }
      double t = 0.0;
      for (int e = 1; e <= 3; ++e) {
        double dot = 0.0;
        for (int j = 0; j < n; ++j) dot += a[e * n + j] * s.x[static_cast<std::size_t>(e)](j);
        t -= (e * inv_t) * dot;
      }
      // The wrench points: w^ = unit sum_w B_0(u)[w] W_w, w^' = unit sum_w B_1(u)[w] W_w / T;
      // d/dT of w^' and s' is -(1/T) times them.
      for (const NodeContact& nc : s.contacts) {
        const ExtraContact& ec = *nc.contact;
        const int m = ec.components;
        for (std::size_t w = 0; w < ec.wrench_points.size(); ++w) {
          const int col = ec.wrench_points[w];
          if (std::find(cols_.begin(), cols_.end(), col) == cols_.end()) continue;
          const int bp = layout_.position(ec.wrench_blocks[w]);
          const double b0 = p_.wrenchUnit() * basis_[0][col];
          const double b1 = p_.wrenchUnit() * basis_[1][col] * inv_t;
          for (int e = 0; e < m; ++e) {
            g[layout_.offset[static_cast<std::size_t>(bp)] + e] +=
                b0 * a[nc.column + e] + b1 * a[nc.column + m + e];
          }
        }
        double rate = nc.s_rate * a[nc.column + 2 * m];
        for (int e = 0; e < m; ++e) rate += a[nc.column + m + e] * nc.w_rate(e);
        t -= inv_t * rate;
      }
      g[t_local] += t;
    }
    // The block's rows: +-scale times a row's derivatives; an objective residual
    // f = sqrt(2 w scale weight T) factor, d f = sqrt(...) (d factor + factor dT / (2 T)).
    const auto nr = static_cast<int>(p_.rows().size());
    const double obj_scale = tightening_ != nullptr ? tightening_->objective_scale : 1.0;
    const double fac =
        std::sqrt(2.0 * p_.objective().weight * obj_scale * weight_) * std::sqrt(t_dur);
    const int ne = static_cast<int>(entries_.size());
    for (int k = 0; k < numRows(); ++k) {
      double scale = 0.0, t_add = 0.0;
      int slot = 0;
      if (k < ne) {
        const Entry& en = entries_[static_cast<std::size_t>(k)];
        slot = slot_[static_cast<std::size_t>(en.row)];
        const double sc = p_.rows()[static_cast<std::size_t>(en.row)].scale;
        scale = en.side > 0 ? sc : -sc;
      } else {
        slot = slot_[static_cast<std::size_t>(nr + (k - ne))];
        scale = fac;
        t_add = fac * s.f(slot) * 0.5 * inv_t;
      }
      for (std::size_t bp = 0; bp < layout_.blocks.size(); ++bp) {
        double* out = (*jacobians)[bp];
        if (out == nullptr) continue;
        const int bs = p_.blockSizes()[layout_.blocks[bp]];
        const int off = layout_.offset[bp];
        for (int e = 0; e < bs; ++e) out[k * bs + e] = scale * s.g(slot, off + e);
        if (bp == tpos) out[k * bs] += t_add;
      }
    }
    return true;
  }

 private:
  struct Entry {
    int row, side;
  };
  struct Scratch {
    std::array<Eigen::VectorXd, 4> x;
    std::vector<NodeContact> contacts;
    Eigen::VectorXd f;
    RowMajorXd d, g;
    std::vector<const double*> lines;
  };
  static Scratch& scratch() {
    thread_local Scratch s;
    return s;
  }

  const Problem& p_;
  double weight_;
  std::shared_ptr<const Tightening> tightening_;
  std::shared_ptr<const ResidualBlock> values_;
  LocalLayout layout_;
  std::array<Eigen::VectorXd, 4> basis_;
  std::vector<int> cols_;
  std::vector<char> active_;
  std::vector<int> contact_columns_;
  std::vector<Entry> entries_;
  std::vector<int> slot_;  // per continuous row and objective factor: its node slot, or -1
  int slots_ = 0;
  int columns_ = 0;
};

}  // namespace

// A free base's interval (freeBaseNodeDynamics): "" on a model without mimic joints; else why
// not.
std::string freeBaseSupport(const Problem& problem, int interval) {
  if (problem.model().hasMimicJoints()) {
    return "interval " + std::to_string(interval) +
           ": a free base on a model with mimic joints (its derived support wrenches are "
           "differentiated with Jets there)";
  }
  return {};
}

std::string analyticJacobianSupport(const Problem& problem, int interval) {
  if (problem.freeBase()) {
    if (std::string why = freeBaseSupport(problem, interval); !why.empty()) return why;
  }
  // The chain rule covers the span's control-point columns and the duration: a block that uses
  // any other parameter block (e.g. contact wrenches) is not differentiated here.
  std::vector<int> cols;
  const int first = IntervalSetup(problem, interval, 1).first;
  for (int i = 0; i < problem.splineOrder(); ++i) cols.push_back(first + i);
  // The span's columns, the wrench points among them of the extra contacts in their phase here
  // (their wrenches enter the dynamics as external wrenches, their rows read them), and T.
  std::vector<int> expected = parameterBlocksOf(problem, cols);
  expected.pop_back();
  for (const ExtraContact& c : problem.contacts()) {
    if (!c.activeOn(interval)) continue;
    for (std::size_t w = 0; w < c.wrench_points.size(); ++w) {
      if (std::find(cols.begin(), cols.end(), c.wrench_points[w]) != cols.end()) {
        expected.push_back(c.wrench_blocks[w]);
      }
    }
  }
  std::sort(expected.begin(), expected.end());
  expected.push_back(problem.durationBlock());
  if (expected != problem.intervalBlocks(interval)) {
    return "interval " + std::to_string(interval) +
           " depends on parameters other than its control points, its contacts' wrench points "
           "and the duration";
  }
  // The tree joints' own torques (mimic_torque rows) are differentiated w.r.t. an external
  // wrench (contactColumns) where each generalized coordinate drives at most one tree joint on
  // the path from the root to the contact's frame, with a multiplier other than 0.
  for (const ExtraContact& c : problem.contacts()) {
    if (!c.activeOn(interval)) continue;
    if (const std::string why = mimicPathSupport(problem.model(), c); !why.empty()) {
      return "interval " + std::to_string(interval) + " is in the phase of " + why;
    }
  }
  return {};
}

std::shared_ptr<ResidualBlock> makeAnalyticIntervalResidual(
    const Problem& problem, int interval, const ResidualOptions& options,
    std::shared_ptr<const Tightening> tightening) {
  const std::string why = analyticJacobianSupport(problem, interval);
  if (!why.empty()) throw std::invalid_argument("analytic interval Jacobian: " + why);
  ResidualOptions jet = options;
  jet.jacobian = JacobianMode::jet;
  auto values = makeIntervalResidual(problem, interval, jet, tightening);
  std::shared_ptr<ResidualBlock> block;
  withTaylorOrder(options.taylor_order, [&]<int N>() {
    block = std::make_shared<AnalyticIntervalResidual<N>>(problem, interval, std::move(tightening),
                                                          std::move(values));
  });
  return block;
}

std::string analyticGridSupport(const Problem& problem, double u) {
  if (problem.freeBase()) {
    return "the instant u = " + std::to_string(u) +
           ": a free base's support wrenches are derived from the dynamics (no analytic "
           "Jacobian of them yet)";
  }
  for (const ExtraContact& c : problem.contacts()) {
    if (!c.activeAt(u)) continue;
    if (c.ramp_row >= 0) {  // a support's transfer ramp: not among the node's contact inputs
      return "the instant u = " + std::to_string(u) + " is in the phase of a support's transfer";
    }
    if (const std::string why = mimicPathSupport(problem.model(), c); !why.empty()) {
      return "the instant u = " + std::to_string(u) + " is in the phase of " + why;
    }
  }
  return {};
}

std::shared_ptr<ResidualBlock> makeAnalyticGridResidual(
    const Problem& problem, double u, double weight, std::shared_ptr<const Tightening> tightening,
    std::shared_ptr<const ResidualBlock> values) {
  const std::string why = analyticGridSupport(problem, u);
  if (!why.empty()) throw std::invalid_argument("analytic grid Jacobian: " + why);
  return std::make_shared<AnalyticGridResidual>(problem, u, weight, std::move(tightening),
                                                std::move(values));
}

}  // namespace sipline::sip::detail
