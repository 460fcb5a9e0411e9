// Analytic derivatives (rnea_derivatives.hpp) against forward-mode Jets through rnea and the
// kinematics, and against five-point central differences of the double algorithms, on every
// model that loads (models/ and tests/dynamics/data/), each also re-rooted at random links, at
// random states.
//
// Tolerances. The Jet derivatives are exact up to rounding, and so are the analytic ones: both
// are sums of O(depth) products of terms of the size of the largest entry, so they agree to a
// few hundred ulps of that size; 1e-10 relative to the matrix's largest entry (at least 1) is far
// above that and far below any error of the algorithm (a missing term is of the size of the
// entries). The five-point difference of step h has truncation error h^4 |f^(5)| / 30 and
// rounding error ~ eps |f| / h: with h = 1e-3 and |f^(5)| ~ |f| (trigonometric in q with lever
// arms ~ 1 m; polynomial of degree 2 in v, 1 in a) both are ~1e-13 |f|, so 1e-10 relative to the
// largest entry of f and of the derivative holds with margin.

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <limits>
#include <optional>
#include <random>
#include <span>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "sipline/dynamics.hpp"
#include "sipline/dynamics/rnea_derivatives.hpp"
#include "test_util.hpp"

namespace sipline {
namespace {

using test::dataPath;
using test::modelPath;

using Jet1 = ceres::Jet<double, 1>;

constexpr double kTol = 1e-10;

struct NamedModel {
  std::string label;
  Model model;
};

// Every URDF of models/ and tests/dynamics/data/ that loads, rooted at its URDF root, and each
// re-rooted at two random links (the frames are the URDF links).
const std::vector<NamedModel>& allModels() {
  static const std::vector<NamedModel> models = [] {
    std::vector<NamedModel> out;
    std::vector<std::string> files;
    for (const std::string& dir : {modelPath(""), dataPath("")}) {
      for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        if (entry.path().extension() == ".urdf") files.push_back(entry.path().string());
      }
    }
    std::sort(files.begin(), files.end());
    std::mt19937 gen(14);
    for (const std::string& file : files) {
      std::optional<Model> model;
      try {
        model.emplace(Model::fromUrdf(file));
      } catch (const std::invalid_argument&) {
        continue;  // the deliberately broken files (cycles, two roots, malformed XML, ...)
      }
      const std::string name = std::filesystem::path(file).filename().string();
      for (int k = 0; k < 2; ++k) {
        std::uniform_int_distribution<int> pick(0, model->numFrames() - 1);
        const std::string root = model->frame(pick(gen)).name;
        out.push_back({name + " rooted at " + root, Model::fromUrdf(file, root)});
      }
      out.push_back({name, std::move(*model)});
    }
    return out;
  }();
  return models;
}

struct State {
  Eigen::VectorXd q, v, a;
};

// Positions inside the limits (around 0 for continuous joints), velocities and accelerations in
// [-2, 2] (scaled down for prismatic joints).
State randomState(const Model& model, std::mt19937& gen) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int n = model.nv();
  State s{Eigen::VectorXd(n), Eigen::VectorXd(n), Eigen::VectorXd(n)};
  for (int j = 0; j < n; ++j) {
    const JointLimits& l = model.joint(j).limits;
    const double lo = std::isfinite(l.lower) ? l.lower : -3.0;
    const double hi = std::isfinite(l.upper) ? l.upper : 3.0;
    s.q(j) = 0.5 * (lo + hi) + 0.5 * (hi - lo) * u(gen);
    const double scale = model.joint(j).type == JointType::prismatic ? 0.2 : 2.0;
    s.v(j) = scale * u(gen);
    s.a(j) = scale * u(gen);
  }
  return s;
}

// Everything the derivatives are checked on, for one evaluation in Scalar S: tau, tree_tau, the
// root wrench (force, moment), and per frame its origin, rotation (row-major), velocity (linear,
// angular) and acceleration (linear, angular).
template <class S>
struct Outputs {
  VectorX<S> tau, tree_tau;
  Vector6<S> wrench;
  std::vector<VectorX<S>> frame;  // 3 + 9 + 6 + 6 per frame
};

template <class S>
Outputs<S> evaluate(const Model& model, const VectorX<S>& q, const VectorX<S>& v,
                    const VectorX<S>& a) {
  Data<S> data(model);
  rnea(model, data, q, v, a);
  forwardKinematics(model, data, q, v, a);
  Outputs<S> out;
  out.tau = data.tau;
  out.tree_tau = data.tree_tau;
  out.wrench << data.root_wrench.linear, data.root_wrench.angular;
  for (int f = 0; f < model.numFrames(); ++f) {
    const Placement<S> m = framePlacement(model, data, f);
    const Motion<S> vel = frameVelocity(model, data, f);
    const Motion<S> acc = frameAcceleration(model, data, f);
    VectorX<S> r(24);
    r.template head<3>() = m.translation;
    for (int i = 0; i < 9; ++i) r(3 + i) = m.rotation(i / 3, i % 3);
    r.template segment<3>(12) = vel.linear;
    r.template segment<3>(15) = vel.angular;
    r.template segment<3>(18) = acc.linear;
    r.template segment<3>(21) = acc.angular;
    out.frame.push_back(r);
  }
  return out;
}

// The analytic derivatives of one evaluation w.r.t. x = q (0), v (1) or a (2), stacked as
// Outputs: columns are coordinates.
struct Derivatives {
  Eigen::MatrixXd tau, tree_tau, wrench;
  std::vector<Eigen::MatrixXd> frame;  // 24 x n
};

std::vector<Derivatives> analytic(const Model& model, const State& s) {
  DerivativeData<double> dd(model);
  rneaDerivatives(model, dd, s.q, s.v, s.a);
  const int n = model.nv();
  std::vector<Derivatives> d(3);
  // Without mimic joints the tree joints' derivatives are not stored: they are the same.
  const bool mimic = model.hasMimicJoints();
  EXPECT_EQ(dd.dtree_tau_dq.size(), mimic ? model.numTreeJoints() * n : 0);
  d[0] = {dd.dtau_dq, mimic ? dd.dtree_tau_dq : dd.dtau_dq, dd.dwrench_dq, {}};
  d[1] = {dd.dtau_dv, mimic ? dd.dtree_tau_dv : dd.dtau_dv, dd.dwrench_dv, {}};
  d[2] = {dd.dtau_da, mimic ? dd.dtree_tau_da : dd.dtau_da, dd.dwrench_da, {}};
  for (int f = 0; f < model.numFrames(); ++f) {
    const Matrix6X<double> jac = frameJacobian(model, dd, f);
    const Eigen::Matrix<double, 9, Eigen::Dynamic> rot = frameRotationJacobian(model, dd, f);
    const Matrix6X<double> djac = frameJacobianTimeVariation(model, dd, f);
    const Matrix6X<double> dvel = frameVelocityDerivative(model, dd, f);
    const Eigen::MatrixXd zero = Eigen::MatrixXd::Zero(6, n);
    // The acceleration J a + (dJ/dt) v: d/da = J, d/dv = dJ/dt + d(J v)/dq (dJ/dt is linear in
    // v); its d/dq is not provided (those rows are not compared).
    Eigen::MatrixXd fq(24, n), fv(24, n), fa(24, n);
    fq << jac.topRows(3), rot, dvel, zero;
    fv << Eigen::MatrixXd::Zero(12, n), jac, djac + dvel;
    fa << Eigen::MatrixXd::Zero(18, n), jac;
    d[0].frame.push_back(fq);
    d[1].frame.push_back(fv);
    d[2].frame.push_back(fa);
  }
  return d;
}

double scaleOf(const Eigen::MatrixXd& m) { return std::max(1.0, m.cwiseAbs().maxCoeff()); }

// |got - want| <= tol * max(floor, max |want|), entrywise; rows >= skip_from are not compared.
void expectClose(const Eigen::MatrixXd& got, const Eigen::MatrixXd& want, double tol,
                 const std::string& what, Eigen::Index skip_from = -1, double floor = 1.0) {
  ASSERT_EQ(got.rows(), want.rows()) << what;
  ASSERT_EQ(got.cols(), want.cols()) << what;
  const Eigen::Index rows = skip_from >= 0 ? skip_from : got.rows();
  if (rows == 0 || got.cols() == 0) return;
  const double scale = std::max(floor, want.topRows(rows).cwiseAbs().maxCoeff());
  const double err = (got.topRows(rows) - want.topRows(rows)).cwiseAbs().maxCoeff();
  EXPECT_LE(err, tol * scale) << what << ": max error " << err << ", scale " << scale;
}

// The rows of a frame block compared for x: for q, the acceleration rows (18..23) are not
// provided by the analytic functions.
Eigen::Index frameRows(int x) { return x == 0 ? 18 : 24; }

TEST(RneaDerivatives, ValuesMatchRnea) {
  std::mt19937 gen(1);
  for (const NamedModel& nm : allModels()) {
    const Model& model = nm.model;
    const State s = randomState(model, gen);
    Data<double> data(model);
    rnea(model, data, s.q, s.v, s.a);
    DerivativeData<double> dd(model);
    rneaDerivatives(model, dd, s.q, s.v, s.a);
    const double scale = std::max(1.0, data.tree_tau.cwiseAbs().maxCoeff());
    EXPECT_LE((dd.tau - data.tau).cwiseAbs().maxCoeff(), 1e-12 * scale) << nm.label;
    EXPECT_LE((dd.tree_tau - data.tree_tau).cwiseAbs().maxCoeff(), 1e-12 * scale) << nm.label;
    const Vector6<double> w0 = test::stack(data.root_wrench), w1 = test::stack(dd.root_wrench);
    EXPECT_LE((w1 - w0).cwiseAbs().maxCoeff(), 1e-12 * std::max(1.0, w0.cwiseAbs().maxCoeff()))
        << nm.label;
    forwardKinematics(model, data, s.q);
    for (int b = 0; b < model.numBodies(); ++b) {
      EXPECT_LE(
          (dd.body_placements[b].rotation - data.body_placements[b].rotation).cwiseAbs().maxCoeff(),
          1e-13)
          << nm.label;
      EXPECT_LE((dd.body_placements[b].translation - data.body_placements[b].translation)
                    .cwiseAbs()
                    .maxCoeff(),
                1e-12)
          << nm.label;
    }
    // The mass matrix is symmetric and positive semi-definite.
    EXPECT_LE((dd.dtau_da - dd.dtau_da.transpose()).cwiseAbs().maxCoeff(),
              1e-12 * scaleOf(dd.dtau_da))
        << nm.label;
  }
}

TEST(RneaDerivatives, MatchJets) {
  std::mt19937 gen(2);
  int checked = 0;
  for (const NamedModel& nm : allModels()) {
    const Model& model = nm.model;
    const int n = model.nv();
    for (int trial = 0; trial < 2; ++trial) {
      const State s = randomState(model, gen);
      const std::vector<Derivatives> d = analytic(model, s);
      for (int x = 0; x < 3; ++x) {
        Derivatives jet{Eigen::MatrixXd(n, n), Eigen::MatrixXd(model.numTreeJoints(), n),
                        Eigen::MatrixXd(6, n),
                        std::vector<Eigen::MatrixXd>(model.numFrames(), Eigen::MatrixXd(24, n))};
        for (int k = 0; k < n; ++k) {
          VectorX<Jet1> qj(n), vj(n), aj(n);
          for (int j = 0; j < n; ++j) {
            qj(j) = Jet1(s.q(j));
            vj(j) = Jet1(s.v(j));
            aj(j) = Jet1(s.a(j));
          }
          (x == 0 ? qj : x == 1 ? vj : aj)(k).v(0) = 1.0;
          const Outputs<Jet1> o = evaluate<Jet1>(model, qj, vj, aj);
          for (int i = 0; i < n; ++i) jet.tau(i, k) = o.tau(i).v(0);
          for (int i = 0; i < model.numTreeJoints(); ++i) jet.tree_tau(i, k) = o.tree_tau(i).v(0);
          for (int i = 0; i < 6; ++i) jet.wrench(i, k) = o.wrench(i).v(0);
          for (int f = 0; f < model.numFrames(); ++f) {
            for (int i = 0; i < 24; ++i) jet.frame[f](i, k) = o.frame[f](i).v(0);
          }
        }
        const std::string what = nm.label + " d/d" + "qva"[x];
        expectClose(d[x].tau, jet.tau, kTol, what + " tau");
        expectClose(d[x].tree_tau, jet.tree_tau, kTol, what + " tree_tau");
        expectClose(d[x].wrench, jet.wrench, kTol, what + " root wrench");
        for (int f = 0; f < model.numFrames(); ++f) {
          expectClose(d[x].frame[f], jet.frame[f], kTol, what + " frame " + model.frame(f).name,
                      frameRows(x));
        }
        ++checked;
      }
    }
  }
  EXPECT_GE(checked, 3 * 2 * 3 * 7);  // 7 loadable URDFs, 3 roots each, 2 states, q v a
}

TEST(RneaDerivatives, MatchFivePointDifferences) {
  std::mt19937 gen(3);
  const double h = 1e-3;
  for (const NamedModel& nm : allModels()) {
    const Model& model = nm.model;
    const int n = model.nv();
    const State s = randomState(model, gen);
    const std::vector<Derivatives> d = analytic(model, s);
    const Outputs<double> base = evaluate<double>(model, s.q, s.v, s.a);
    for (int x = 0; x < 3; ++x) {
      Derivatives fd{Eigen::MatrixXd(n, n), Eigen::MatrixXd(model.numTreeJoints(), n),
                     Eigen::MatrixXd(6, n),
                     std::vector<Eigen::MatrixXd>(model.numFrames(), Eigen::MatrixXd(24, n))};
      for (int k = 0; k < n; ++k) {
        const auto at = [&](double step) {
          State t = s;
          (x == 0 ? t.q : x == 1 ? t.v : t.a)(k) += step;
          return evaluate<double>(model, t.q, t.v, t.a);
        };
        const Outputs<double> m2 = at(-2 * h), m1 = at(-h), p1 = at(h), p2 = at(2 * h);
        const auto diff = [&](const auto& get) {
          return Eigen::VectorXd((get(m2) - 8.0 * get(m1) + 8.0 * get(p1) - get(p2)) / (12 * h));
        };
        fd.tau.col(k) = diff([](const Outputs<double>& o) { return o.tau; });
        fd.tree_tau.col(k) = diff([](const Outputs<double>& o) { return o.tree_tau; });
        fd.wrench.col(k) =
            diff([](const Outputs<double>& o) -> Eigen::VectorXd { return o.wrench; });
        for (int f = 0; f < model.numFrames(); ++f) {
          fd.frame[f].col(k) = diff([f](const Outputs<double>& o) { return o.frame[f]; });
        }
      }
      // Relative to the function's scale as well as the derivative's (rounding ~ eps |f| / h).
      const std::string what = nm.label + " d/d" + "qva"[x];
      const double ft = std::max(1.0, base.tree_tau.cwiseAbs().maxCoeff());
      expectClose(d[x].tau, fd.tau, kTol, what + " tau", -1, ft);
      expectClose(d[x].tree_tau, fd.tree_tau, kTol, what + " tree_tau", -1, ft);
      const double fw = std::max(1.0, base.wrench.cwiseAbs().maxCoeff());
      expectClose(d[x].wrench, fd.wrench, kTol, what + " root wrench", -1, fw);
      for (int f = 0; f < model.numFrames(); ++f) {
        const double ff = std::max(1.0, base.frame[f].cwiseAbs().maxCoeff());
        expectClose(d[x].frame[f], fd.frame[f], kTol, what + " frame " + model.frame(f).name,
                    frameRows(x), ff);
      }
    }
  }
}

// On Dual numbers with q = (q, v), v = (v, a), a = (a, jerk) the tangents are the time
// derivatives of the matrices (e.g. for d(dtau/dt)/dq): checked against five-point differences
// in time along a smooth trajectory; and d(dtau/dt)/d jerk = M.
TEST(RneaDerivatives, RunOnDualsGiveTimeDerivatives) {
  for (const char* file : {"hrp2_like.urdf", "arm7.urdf"}) {
    const Model model = Model::fromUrdf(modelPath(file), file[0] == 'h' ? "r_sole" : "");
    const int n = model.nv();
    const test::Trajectory traj = test::Trajectory::random(model, 5);
    const double t0 = 0.3, h = 1e-3;
    using D = Dual<double>;
    VectorX<D> q(n), v(n), a(n);
    for (int j = 0; j < n; ++j) {
      q(j) = D(traj.q(t0)(j), traj.v(t0)(j));
      v(j) = D(traj.v(t0)(j), traj.a(t0)(j));
      a(j) = D(traj.a(t0)(j), traj.jerk(t0)(j));
    }
    DerivativeData<D> dd(model);
    rneaDerivatives(model, dd, q, v, a);
    DerivativeData<double> dp(model);
    const auto at = [&](double t) {
      rneaDerivatives(model, dp, traj.q(t), traj.v(t), traj.a(t));
      Eigen::MatrixXd r(n, 3 * n + 1);
      r << dp.dtau_dq, dp.dtau_dv, dp.dtau_da, dp.tau;
      return r;
    };
    const Eigen::MatrixXd value = at(t0);
    const Eigen::MatrixXd rate =
        (at(t0 - 2 * h) - 8.0 * at(t0 - h) + 8.0 * at(t0 + h) - at(t0 + 2 * h)) / (12 * h);
    Eigen::MatrixXd dual_value(n, 3 * n + 1), dual_rate(n, 3 * n + 1);
    for (int i = 0; i < n; ++i) {
      for (int k = 0; k < n; ++k) {
        for (int m = 0; m < 3; ++m) {
          const D& e = (m == 0 ? dd.dtau_dq : m == 1 ? dd.dtau_dv : dd.dtau_da)(i, k);
          dual_value(i, m * n + k) = e.value;
          dual_rate(i, m * n + k) = e.tangent;
        }
      }
      dual_value(i, 3 * n) = dd.tau(i).value;
      dual_rate(i, 3 * n) = dd.tau(i).tangent;
    }
    expectClose(dual_value, value, 1e-12, std::string(file) + " values");
    expectClose(dual_rate, rate, kTol, std::string(file) + " time derivatives", -1, scaleOf(value));
    // d tau/dt = tau_q v + tau_v a + M jerk, the same as rneaDerivative's.
    Data<D> data(model);
    const TorqueDerivative<double> td =
        rneaDerivative(model, data, traj.q(t0), traj.v(t0), traj.a(t0), traj.jerk(t0));
    const Eigen::VectorXd chain = value.leftCols(n) * traj.v(t0) +
                                  value.middleCols(n, n) * traj.a(t0) +
                                  value.middleCols(2 * n, n) * traj.jerk(t0);
    EXPECT_LE((chain - td.tau_dot).cwiseAbs().maxCoeff(),
              1e-11 * std::max(1.0, td.tau_dot.cwiseAbs().maxCoeff()))
        << file;
  }
}

// External wrenches (rneaDerivatives' second form): values equal rnea's with the same wrenches,
// the partials w.r.t. q, v, a equal Jets through rnea (the wrenches constant), the partials
// w.r.t. each wrench equal -J^T (R f, R n) and -(R f, R n + p x R f), and on Duals (wrenches
// with their time derivatives) the tangent of tau is rneaDerivative's d tau / dt.
TEST(RneaDerivatives, ExternalWrenchesMatchJets) {
  std::mt19937 gen(4);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int checked = 0;
  for (const NamedModel& nm : allModels()) {
    const Model& model = nm.model;
    const int n = model.nv();
    if (n == 0) continue;
    const State s = randomState(model, gen);
    std::uniform_int_distribution<int> pick(0, model.numFrames() - 1);
    std::vector<ExternalWrench<double>> ext(2);
    std::vector<Vector6<double>> rate(2);
    for (std::size_t c = 0; c < ext.size(); ++c) {
      ext[c].frame = pick(gen);
      for (int k = 0; k < 3; ++k) {
        ext[c].wrench.linear(k) = 50.0 * u(gen);
        ext[c].wrench.angular(k) = 5.0 * u(gen);
      }
      for (int k = 0; k < 6; ++k) rate[c](k) = 20.0 * u(gen);
    }
    DerivativeData<double> dd(model);
    rneaDerivatives(model, dd, s.q, s.v, s.a, ext);
    Data<double> data(model);
    rnea(model, data, s.q, s.v, s.a, ext);
    const double scale = std::max(1.0, data.tau.cwiseAbs().maxCoeff());
    EXPECT_LE((dd.tau - data.tau).cwiseAbs().maxCoeff(), 1e-12 * scale) << nm.label;
    EXPECT_LE((test::stack(dd.root_wrench) - test::stack(data.root_wrench)).cwiseAbs().maxCoeff(),
              1e-12 * std::max(1.0, test::stack(data.root_wrench).cwiseAbs().maxCoeff()))
        << nm.label;
    // Partials w.r.t. q, v, a (columns 0..3n) and each wrench's six entries (3n + 6c + k).
    Eigen::MatrixXd jtau(n, 3 * n + 12), jw(6, 3 * n + 12);
    for (int col = 0; col < 3 * n + 12; ++col) {
      VectorX<Jet1> qj = s.q.cast<Jet1>(), vj = s.v.cast<Jet1>(), aj = s.a.cast<Jet1>();
      std::vector<ExternalWrench<Jet1>> ej(ext.size());
      for (std::size_t c = 0; c < ext.size(); ++c) {
        ej[c].frame = ext[c].frame;
        ej[c].wrench.linear = ext[c].wrench.linear.cast<Jet1>();
        ej[c].wrench.angular = ext[c].wrench.angular.cast<Jet1>();
      }
      if (col < 3 * n) {
        (col < n ? qj : col < 2 * n ? vj : aj)(col % n).v(0) = 1.0;
      } else {
        const int c = (col - 3 * n) / 6, k = (col - 3 * n) % 6;
        (k < 3 ? ej[c].wrench.linear(k) : ej[c].wrench.angular(k - 3)).v(0) = 1.0;
      }
      Data<Jet1> dj(model);
      rnea(model, dj, qj, vj, aj, std::span<const ExternalWrench<Jet1>>(ej));
      for (int i = 0; i < n; ++i) jtau(i, col) = dj.tau(i).v(0);
      for (int i = 0; i < 3; ++i) {
        jw(i, col) = dj.root_wrench.linear(i).v(0);
        jw(3 + i, col) = dj.root_wrench.angular(i).v(0);
      }
    }
    Eigen::MatrixXd atau(n, 3 * n + 12), aw(6, 3 * n + 12);
    atau.leftCols(3 * n) << dd.dtau_dq, dd.dtau_dv, dd.dtau_da;
    aw.leftCols(3 * n) << dd.dwrench_dq, dd.dwrench_dv, dd.dwrench_da;
    for (std::size_t c = 0; c < ext.size(); ++c) {
      const Matrix6X<double> j = frameJacobian(model, dd, ext[c].frame);
      const Frame& fr = model.frames()[static_cast<std::size_t>(ext[c].frame)];
      const Placement<double> m = dd.body_placements[fr.body] * fr.placement;
      Eigen::Matrix<double, 6, 6> x = Eigen::Matrix<double, 6, 6>::Zero();  // (f, n) -> root
      x.topLeftCorner<3, 3>() = m.rotation;
      x.bottomRightCorner<3, 3>() = m.rotation;
      Eigen::Matrix3d p_cross;
      p_cross << 0.0, -m.translation.z(), m.translation.y(), m.translation.z(), 0.0,
          -m.translation.x(), -m.translation.y(), m.translation.x(), 0.0;
      Eigen::Matrix<double, 6, 6> x_root = x;
      x_root.bottomLeftCorner<3, 3>() = p_cross * m.rotation;
      atau.middleCols(3 * n + 6 * static_cast<int>(c), 6) = -j.transpose() * x;
      aw.middleCols(3 * n + 6 * static_cast<int>(c), 6) = -x_root;
    }
    expectClose(atau, jtau, kTol, nm.label + " tau");
    expectClose(aw, jw, kTol, nm.label + " root wrench");
    // Duals: the wrenches' rates as tangents.
    using D = Dual<double>;
    std::mt19937 g2(5);
    const Eigen::VectorXd jerk = Eigen::VectorXd::NullaryExpr(n, [&] { return u(g2); });
    VectorX<D> qd(n), vd(n), ad(n);
    for (int j = 0; j < n; ++j) {
      qd(j) = D(s.q(j), s.v(j));
      vd(j) = D(s.v(j), s.a(j));
      ad(j) = D(s.a(j), jerk(j));
    }
    std::vector<ExternalWrench<D>> ed(ext.size());
    for (std::size_t c = 0; c < ext.size(); ++c) {
      ed[c].frame = ext[c].frame;
      for (int k = 0; k < 3; ++k) {
        ed[c].wrench.linear(k) = D(ext[c].wrench.linear(k), rate[c](k));
        ed[c].wrench.angular(k) = D(ext[c].wrench.angular(k), rate[c](3 + k));
      }
    }
    DerivativeData<D> ddd(model);
    rneaDerivatives(model, ddd, qd, vd, ad, ed);
    Data<D> data_d(model);
    const TorqueDerivative<double> td =
        rneaDerivative(model, data_d, s.q, s.v, s.a, jerk, std::span<const ExternalWrench<D>>(ed));
    Eigen::VectorXd tangent(n);
    for (int i = 0; i < n; ++i) tangent(i) = ddd.tau(i).tangent;
    EXPECT_LE((tangent - td.tau_dot).cwiseAbs().maxCoeff(),
              1e-11 * std::max(1.0, td.tau_dot.cwiseAbs().maxCoeff()))
        << nm.label;
    ++checked;
  }
  EXPECT_GE(checked, 3 * 7);
}

// The pairs of unrelated joints (zero entries, not rewritten per call) belong to the tree: a
// DerivativeData used for a model of the same size rooted elsewhere (other ancestors) still
// gives a fresh DerivativeData's results, and back again.
// The parts (value, tangent) of a matrix of double or Dual<double>, side by side.
Eigen::MatrixXd parts(const MatrixX<double>& m) { return m; }
Eigen::MatrixXd parts(const MatrixX<Dual<double>>& m) {
  Eigen::MatrixXd r(m.rows(), 2 * m.cols());
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    for (Eigen::Index k = 0; k < m.cols(); ++k) {
      r(i, 2 * k) = m(i, k).value;
      r(i, 2 * k + 1) = m(i, k).tangent;
    }
  }
  return r;
}

// For double and Dual<double> on a tree in the Model's (pre-)order, the entries of ancestor
// pairs are computed by rows and columns of the subtrees (2 or 4 joints at a time); with the
// workspace's subtree ranges removed they come from the walk up each joint's chain, the path of
// every other Scalar. Both compute every entry with the same operations in the same order, so
// they agree bit for bit (to a few ulps when the compiler may contract products into FMAs, which
// it can do differently in the two loops).
template <class S>
void expectPairsByRowsEqualTheChainWalk(const Model& model, const State& s, const State& ds) {
  const int n = model.nv();
  VectorX<S> q(n), v(n), a(n);
  for (int j = 0; j < n; ++j) {
    if constexpr (std::is_same_v<S, double>) {
      q(j) = s.q(j);
      v(j) = s.v(j);
      a(j) = s.a(j);
    } else {
      q(j) = S(s.q(j), ds.q(j));
      v(j) = S(s.v(j), ds.v(j));
      a(j) = S(s.a(j), ds.a(j));
    }
  }
  DerivativeData<S> by_rows(model), by_chain(model);
  ASSERT_FALSE(by_rows.workspace.subtree_end.empty()) << "not in pre-order: the rows path is off";
  by_chain.workspace.subtree_end.clear();
  rneaDerivatives(model, by_rows, q, v, a);
  rneaDerivatives(model, by_chain, q, v, a);
  const auto expectEqual = [&](const MatrixX<S>& got, const MatrixX<S>& want, const char* what) {
    const Eigen::MatrixXd g = parts(got), w = parts(want);
#ifdef __FP_FAST_FMA
    EXPECT_LE((g - w).cwiseAbs().maxCoeff(), 1e-14 * scaleOf(w)) << what;
#else
    EXPECT_TRUE(g == w) << what << ": max difference " << (g - w).cwiseAbs().maxCoeff();
#endif
  };
  const bool mimic = model.hasMimicJoints();
  expectEqual(by_rows.dtau_dq, by_chain.dtau_dq, "dtau_dq");
  expectEqual(by_rows.dtau_dv, by_chain.dtau_dv, "dtau_dv");
  expectEqual(by_rows.dtau_da, by_chain.dtau_da, "dtau_da");
  if (mimic) {
    expectEqual(by_rows.dtree_tau_dq, by_chain.dtree_tau_dq, "dtree_tau_dq");
    expectEqual(by_rows.dtree_tau_dv, by_chain.dtree_tau_dv, "dtree_tau_dv");
    expectEqual(by_rows.dtree_tau_da, by_chain.dtree_tau_da, "dtree_tau_da");
  }
#if defined(SIPLINE_PAIRS_BY_ROWS)
  // Each width of the kernel (the processor runs the widest it has) rewrites the tree joints'
  // matrices from the columns the pass left in the workspace: the same entries again.
  MatrixX<S>& dq = mimic ? by_rows.workspace.tree_dq : by_rows.dtau_dq;
  MatrixX<S>& dv = mimic ? by_rows.workspace.tree_dv : by_rows.dtau_dv;
  MatrixX<S>& da = mimic ? by_rows.workspace.tree_da : by_rows.dtau_da;
  const MatrixX<S>& want_q = mimic ? by_chain.workspace.tree_dq : by_chain.dtau_dq;
  const MatrixX<S>& want_v = mimic ? by_chain.workspace.tree_dv : by_chain.dtau_dv;
  const MatrixX<S>& want_a = mimic ? by_chain.workspace.tree_da : by_chain.dtau_da;
  // NaN in the entries the kernel writes (the ancestor pairs), zeros elsewhere, as the pass does.
  const auto poison = [&] {
    for (MatrixX<S>* m : {&dq, &dv, &da}) {
      m->setConstant(S(std::numeric_limits<double>::quiet_NaN()));
      for (const int e : by_rows.workspace.unrelated) m->data()[e] = S(0.0);
    }
  };
  const auto expectWidth = [&](const char* what) {
    expectEqual(dq, want_q, what);
    expectEqual(dv, want_v, what);
    expectEqual(da, want_a, what);
  };
  poison();
  ASSERT_TRUE(dynamics::detail::ancestorPairsByRowsAt<S>(2, by_rows, dq, dv, da));
  expectWidth("2 lanes");
  poison();
  if (dynamics::detail::ancestorPairsByRowsAt<S>(4, by_rows, dq, dv, da)) {
    expectWidth("4 lanes (AVX2)");
  }
#endif
}

TEST(RneaDerivatives, PairsByRowsEqualTheChainWalk) {
  std::mt19937 gen(11);
  int checked = 0;
  for (const NamedModel& nm : allModels()) {
    if (nm.model.numTreeJoints() == 0) continue;
    SCOPED_TRACE(nm.label);
    const State s = randomState(nm.model, gen);
    const State ds = randomState(nm.model, gen);
    expectPairsByRowsEqualTheChainWalk<double>(nm.model, s, ds);
    expectPairsByRowsEqualTheChainWalk<Dual<double>>(nm.model, s, ds);
    ++checked;
  }
  EXPECT_GE(checked, 10);
}

TEST(RneaDerivatives, DataReusedOnAnotherTreeOfTheSameSize) {
  const Model a = Model::fromUrdf(modelPath("hrp2_like.urdf"), "r_sole");
  const Model b = Model::fromUrdf(modelPath("hrp2_like.urdf"));
  ASSERT_EQ(a.numTreeJoints(), b.numTreeJoints());
  bool other_parents = false;
  for (int j = 0; j < a.numTreeJoints(); ++j) {
    other_parents |= a.treeJoints()[j].parent_body != b.treeJoints()[j].parent_body;
  }
  ASSERT_TRUE(other_parents);
  std::mt19937 gen(5);
  DerivativeData<double> shared(a);
  for (const Model* m : {&a, &b, &a}) {
    const State s = randomState(*m, gen);
    rneaDerivatives(*m, shared, s.q, s.v, s.a);
    DerivativeData<double> fresh(*m);
    rneaDerivatives(*m, fresh, s.q, s.v, s.a);
    EXPECT_EQ(shared.dtau_dq, fresh.dtau_dq);
    EXPECT_EQ(shared.dtau_dv, fresh.dtau_dv);
    EXPECT_EQ(shared.dtau_da, fresh.dtau_da);
    EXPECT_EQ(shared.dwrench_dq, fresh.dwrench_dq);
  }
}

TEST(RneaDerivatives, BadInputIsRefused) {
  const Model arm = Model::fromUrdf(modelPath("arm7.urdf"));
  const Model planar = Model::fromUrdf(modelPath("planar_2link.urdf"));
  DerivativeData<double> dd(arm);
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(arm.nv());
  const Eigen::VectorXd short_v = Eigen::VectorXd::Zero(arm.nv() - 1);
  EXPECT_THROW(rneaDerivatives(arm, dd, short_v, z, z), std::invalid_argument);
  EXPECT_THROW(rneaDerivatives(arm, dd, z, short_v, z), std::invalid_argument);
  EXPECT_THROW(rneaDerivatives(arm, dd, z, z, short_v), std::invalid_argument);
  EXPECT_THROW(kinematicsDerivatives(arm, dd, short_v), std::invalid_argument);
  const Eigen::VectorXd zp = Eigen::VectorXd::Zero(planar.nv());
  EXPECT_THROW(rneaDerivatives(planar, dd, zp, zp, zp), std::invalid_argument);
  kinematicsDerivatives(arm, dd, z);
  EXPECT_NO_THROW(frameJacobian(arm, dd, 0));
  EXPECT_THROW(frameJacobian(arm, dd, arm.numFrames()), std::invalid_argument);
  EXPECT_THROW(frameRotationJacobian(arm, dd, -1), std::invalid_argument);
  // Without v, the velocity functions have nothing to differentiate.
  EXPECT_THROW(frameJacobianTimeVariation(arm, dd, 0), std::invalid_argument);
  EXPECT_THROW(frameVelocityDerivative(arm, dd, 0), std::invalid_argument);
  kinematicsDerivatives(arm, dd, z, z);
  EXPECT_NO_THROW(frameVelocityDerivative(arm, dd, 0));
}

}  // namespace
}  // namespace sipline
