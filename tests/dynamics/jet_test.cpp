// The algorithms on ceres::Jet: derivatives of torques, root wrench, frame placements and
// contact constraints against central finite differences of the double algorithms.

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "sipline/dynamics.hpp"
#include "test_util.hpp"

namespace sipline {
namespace {

using test::dataPath;
using test::modelPath;
using test::Trajectory;

constexpr int kDirections = 3;
using Jet = ceres::Jet<double, kDirections>;

// Outputs of one evaluation, stacked: tau, root wrench, a frame's translation and rotation,
// the contact constraints at the root.
template <class S>
VectorX<S> outputs(const Model& model, const VectorX<S>& q, const VectorX<S>& v,
                   const VectorX<S>& a, int frame) {
  Data<S> data(model);
  rnea(model, data, q, v, a);
  forwardKinematics(model, data, q);
  const Placement<S> m = framePlacement(model, data, frame);
  const ContactConstraints<S> c =
      contactConstraints(data.root_wrench, 0.7, SupportRectangle{-0.1, 0.13, -0.06, 0.07});
  VectorX<S> r(model.nv() + 6 + 12 + 6);
  r << data.tau, data.root_wrench.linear, data.root_wrench.angular, m.translation,
      m.rotation.reshaped(), c.normal, c.friction, c.zmp_x_lower, c.zmp_x_upper, c.zmp_y_lower,
      c.zmp_y_upper;
  return r;
}

TEST(Jet, DerivativesMatchFiniteDifferences) {
  for (const auto& [file, root, frame_name] :
       std::vector<std::tuple<std::string, std::string, std::string>>{
           {modelPath("hrp2_like.urdf"), "r_sole", "r_hand"},
           {dataPath("branchy.urdf"), "foot", "tool"},
           {modelPath("arm7.urdf"), "", "flange"}}) {
    const Model model = Model::fromUrdf(file, root);
    const int n = model.nv();
    const int frame = model.frameIndex(frame_name);
    const Trajectory traj = Trajectory::random(model, 6);
    const Eigen::VectorXd q = traj.q(0.4), v = traj.v(0.4), a = traj.a(0.4);
    // Three random directions in (q, v, a) space, one per Jet component.
    std::mt19937 gen(3);
    std::normal_distribution<double> normal;
    std::vector<Eigen::VectorXd> dq(kDirections), dv(kDirections), da(kDirections);
    for (int k = 0; k < kDirections; ++k) {
      dq[k] = Eigen::VectorXd::NullaryExpr(n, [&] { return normal(gen); });
      dv[k] = Eigen::VectorXd::NullaryExpr(n, [&] { return normal(gen); });
      da[k] = Eigen::VectorXd::NullaryExpr(n, [&] { return normal(gen); });
    }
    VectorX<Jet> qj(n), vj(n), aj(n);
    for (int j = 0; j < n; ++j) {
      qj(j) = Jet(q(j));
      vj(j) = Jet(v(j));
      aj(j) = Jet(a(j));
      for (int k = 0; k < kDirections; ++k) {
        qj(j).v(k) = dq[k](j);
        vj(j).v(k) = dv[k](j);
        aj(j).v(k) = da[k](j);
      }
    }
    const VectorX<Jet> out = outputs<Jet>(model, qj, vj, aj, frame);
    const Eigen::VectorXd value = outputs<double>(model, q, v, a, frame);
    for (Eigen::Index i = 0; i < value.size(); ++i) {
      EXPECT_NEAR(out(i).a, value(i), 1e-12 * (1 + std::abs(value(i))));
    }
    for (int k = 0; k < kDirections; ++k) {
      const double h = 1e-5;
      const Eigen::VectorXd plus =
          outputs<double>(model, Eigen::VectorXd(q + h * dq[k]), Eigen::VectorXd(v + h * dv[k]),
                          Eigen::VectorXd(a + h * da[k]), frame);
      const Eigen::VectorXd minus =
          outputs<double>(model, Eigen::VectorXd(q - h * dq[k]), Eigen::VectorXd(v - h * dv[k]),
                          Eigen::VectorXd(a - h * da[k]), frame);
      const Eigen::VectorXd fd = (plus - minus) / (2 * h);
      for (Eigen::Index i = 0; i < value.size(); ++i) {
        EXPECT_NEAR(out(i).v(k), fd(i), 1e-6 * (1 + std::abs(fd(i))))
            << file << " output " << i << " direction " << k;
      }
    }
  }
}

// Dual over Jet: the time derivative of the torques carries its own gradient.
TEST(Jet, DualOfJetAgreesWithDualOfDouble) {
  const Model model = Model::fromUrdf(modelPath("hrp2_like.urdf"), "r_sole");
  const int n = model.nv();
  const Trajectory traj = Trajectory::random(model, 12);
  const double t = 0.9;
  Data<Dual<double>> dd(model);
  const TorqueDerivative<double> ref =
      rneaDerivative(model, dd, traj.q(t), traj.v(t), traj.a(t), traj.jerk(t));
  const auto lift = [&](const Eigen::VectorXd& x) {
    VectorX<Jet> r(n);
    for (int j = 0; j < n; ++j) r(j) = Jet(x(j), j % kDirections);
    return r;
  };
  Data<Dual<Jet>> dj(model);
  const TorqueDerivative<Jet> d = rneaDerivative(model, dj, lift(traj.q(t)), lift(traj.v(t)),
                                                 lift(traj.a(t)), lift(traj.jerk(t)));
  for (int j = 0; j < n; ++j) {
    EXPECT_NEAR(d.tau(j).a, ref.tau(j), 1e-12 * (1 + std::abs(ref.tau(j))));
    EXPECT_NEAR(d.tau_dot(j).a, ref.tau_dot(j), 1e-12 * (1 + std::abs(ref.tau_dot(j))));
  }
}

// rnea on double and Dual<double> (kCheapScalar: every constant product computed, whole blocks
// of zero terms dropped for a centre of mass at the origin or a diagonal inertia) and on Jets
// and Dual<Jet> (zero coefficients skipped and +-1 ones added, term by term): the same sums,
// so the values agree bit for bit (to a few ulps where the compiler may contract products into
// FMAs) on every model that loads, at random states.
TEST(Jet, CheapScalarsComputeTheSameSumsAsJets) {
  using Jet1 = ceres::Jet<double, 1>;
  std::vector<std::pair<std::string, std::string>> files;
  for (const std::string& dir : {modelPath(""), dataPath("")}) {
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      if (entry.path().extension() == ".urdf") files.emplace_back(entry.path().string(), "");
    }
  }
  std::sort(files.begin(), files.end());
  files.emplace_back(modelPath("hrp2_like.urdf"), "r_sole");
  const auto same = [](double got, double want) {
#ifdef __FP_FAST_FMA
    return std::abs(got - want) <= 1e-13 * (1.0 + std::abs(want));
#else
    return got == want;
#endif
  };
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  int checked = 0;
  for (const auto& [file, root] : files) {
    std::optional<Model> loaded;
    try {
      loaded.emplace(Model::fromUrdf(file, root));
    } catch (const std::invalid_argument&) {
      continue;  // the deliberately broken files
    }
    const Model& model = *loaded;
    const int n = model.nv();
    Eigen::VectorXd q(n), v(n), a(n), jerk(n);
    for (int j = 0; j < n; ++j) {
      q(j) = u(gen);
      v(j) = u(gen);
      a(j) = u(gen);
      jerk(j) = u(gen);
    }
    Data<double> data(model);
    rnea(model, data, q, v, a);
    Data<Jet1> jet_data(model);
    VectorX<Jet1> qj(n), vj(n), aj(n), jerk_j(n);
    for (int j = 0; j < n; ++j) {
      qj(j) = Jet1(q(j));
      vj(j) = Jet1(v(j));
      aj(j) = Jet1(a(j));
      jerk_j(j) = Jet1(jerk(j));
    }
    rnea(model, jet_data, qj, vj, aj);
    Data<Dual<double>> dual_data(model);
    const TorqueDerivative<double> dual = rneaDerivative(model, dual_data, q, v, a, jerk);
    Data<Dual<Jet1>> dual_jet_data(model);
    const TorqueDerivative<Jet1> dual_jet =
        rneaDerivative(model, dual_jet_data, qj, vj, aj, jerk_j);
    for (int j = 0; j < n; ++j) {
      EXPECT_TRUE(same(data.tau(j), jet_data.tau(j).a)) << file << " tau " << j;
      EXPECT_TRUE(same(dual.tau(j), dual_jet.tau(j).a)) << file << " Dual tau " << j;
      EXPECT_TRUE(same(dual.tau_dot(j), dual_jet.tau_dot(j).a)) << file << " Dual tau' " << j;
    }
    for (int k = 0; k < 3; ++k) {
      EXPECT_TRUE(same(data.root_wrench.linear(k), jet_data.root_wrench.linear(k).a)) << file;
      EXPECT_TRUE(same(data.root_wrench.angular(k), jet_data.root_wrench.angular(k).a)) << file;
      EXPECT_TRUE(same(dual.root_wrench_dot.angular(k), dual_jet.root_wrench_dot.angular(k).a))
          << file;
    }
    ++checked;
  }
  EXPECT_GE(checked, 5);
}

}  // namespace
}  // namespace sipline
