// Inverse dynamics, each against an independent check: the closed-form planar 2-link equations,
// momentum balance of the whole robot (root wrench), power balance (joint torques), finite
// differences of the torques (Dual time derivative).

#include "sipline/dynamics/rnea.hpp"

#include <gtest/gtest.h>

#include <cmath>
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

// Positions and orientations of the bodies' centres of mass from the placements alone.
struct BodyPoses {
  std::vector<Eigen::Vector3d> com;
  std::vector<Eigen::Matrix3d> rotation;
};

BodyPoses bodyPoses(const Model& model, const Eigen::VectorXd& q) {
  Data<double> data(model);
  forwardKinematics(model, data, q);
  BodyPoses r;
  for (int b = 0; b < model.numBodies(); ++b) {
    const Placement<double>& m = data.body_placements[b];
    r.com.push_back(m.rotation * model.body(b).inertia.com + m.translation);
    r.rotation.push_back(m.rotation);
  }
  return r;
}

// Body velocities by finite differences of the placements: centre-of-mass velocity and angular
// velocity (from R' R^T), in the root frame.
struct BodyRates {
  std::vector<Eigen::Vector3d> com_velocity;
  std::vector<Eigen::Vector3d> angular;
  BodyPoses pose;
};

BodyRates bodyRates(const Model& model, const Trajectory& traj, double t) {
  const double h = 1e-3;
  BodyRates r;
  r.pose = bodyPoses(model, traj.q(t));
  const BodyPoses m2 = bodyPoses(model, traj.q(t - 2 * h));
  const BodyPoses m1 = bodyPoses(model, traj.q(t - h));
  const BodyPoses p1 = bodyPoses(model, traj.q(t + h));
  const BodyPoses p2 = bodyPoses(model, traj.q(t + 2 * h));
  for (int b = 0; b < model.numBodies(); ++b) {
    const auto d = [&](const auto& a2, const auto& a1, const auto& b1, const auto& b2) {
      return ((a2 - 8.0 * a1 + 8.0 * b1 - b2) / (12.0 * h)).eval();
    };
    r.com_velocity.push_back(d(m2.com[b], m1.com[b], p1.com[b], p2.com[b]));
    const Eigen::Matrix3d dr = d(m2.rotation[b], m1.rotation[b], p1.rotation[b], p2.rotation[b]);
    const Eigen::Matrix3d w = dr * r.pose.rotation[b].transpose();
    r.angular.emplace_back(0.5 * (w(2, 1) - w(1, 2)), 0.5 * (w(0, 2) - w(2, 0)),
                           0.5 * (w(1, 0) - w(0, 1)));
  }
  return r;
}

// Angular momentum about the root origin (fixed in the world): sum R I R^T w + m p x p'.
Eigen::Vector3d angularMomentumAboutRoot(const Model& model, const Trajectory& traj, double t) {
  const BodyRates r = bodyRates(model, traj, t);
  Eigen::Vector3d l = Eigen::Vector3d::Zero();
  for (int b = 0; b < model.numBodies(); ++b) {
    const Inertia& in = model.body(b).inertia;
    const Eigen::Matrix3d& rot = r.pose.rotation[b];
    l += rot * in.rotational * rot.transpose() * r.angular[b] +
         in.mass * r.pose.com[b].cross(r.com_velocity[b]);
  }
  return l;
}

Eigen::Vector3d centerOfMassFromPoses(const Model& model, const Eigen::VectorXd& q) {
  const BodyPoses p = bodyPoses(model, q);
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (int b = 0; b < model.numBodies(); ++b) c += model.body(b).inertia.mass * p.com[b];
  return c / model.totalMass();
}

// Kinetic plus potential energy from finite-difference body velocities.
double energy(const Model& model, const Trajectory& traj, double t) {
  const BodyRates r = bodyRates(model, traj, t);
  double e = 0.0;
  for (int b = 0; b < model.numBodies(); ++b) {
    const Inertia& in = model.body(b).inertia;
    const Eigen::Matrix3d& rot = r.pose.rotation[b];
    const Eigen::Vector3d wb = rot.transpose() * r.angular[b];
    e += 0.5 * in.mass * r.com_velocity[b].squaredNorm() + 0.5 * wb.dot(in.rotational * wb) -
         in.mass * model.gravity().dot(r.pose.com[b]);
  }
  return e;
}

// Closed-form equations of motion of a planar 2R arm in a vertical plane, q measured from the
// horizontal: M(q) q'' + C(q, q') q' + g(q) = tau.
TEST(Rnea, Planar2LinkMatchesClosedForm) {
  const Model model = Model::fromUrdf(modelPath("planar_2link.urdf"));
  const double l1 = 0.6, lc1 = 0.3, lc2 = 0.25, m1 = 2.0, m2 = 1.5, i1 = 0.06, i2 = 0.03125;
  const double g = 9.81;
  Data<double> data(model);
  std::mt19937 gen(1);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int k = 0; k < 50; ++k) {
    const Eigen::Vector2d q(u(gen), u(gen)), v(u(gen), u(gen)), a(u(gen), u(gen));
    const double c2 = std::cos(q(1)), s2 = std::sin(q(1));
    const double m11 = i1 + i2 + m1 * lc1 * lc1 + m2 * (l1 * l1 + lc2 * lc2 + 2 * l1 * lc2 * c2);
    const double m12 = i2 + m2 * (lc2 * lc2 + l1 * lc2 * c2);
    const double m22 = i2 + m2 * lc2 * lc2;
    const double h = -m2 * l1 * lc2 * s2;
    const double g1 =
        (m1 * lc1 + m2 * l1) * g * std::cos(q(0)) + m2 * lc2 * g * std::cos(q(0) + q(1));
    const double g2 = m2 * lc2 * g * std::cos(q(0) + q(1));
    const Eigen::Vector2d expected(
        m11 * a(0) + m12 * a(1) + h * v(1) * v(1) + 2 * h * v(0) * v(1) + g1,
        m12 * a(0) + m22 * a(1) - h * v(0) * v(0) + g2);
    const Eigen::VectorXd tau =
        rnea(model, data, Eigen::VectorXd(q), Eigen::VectorXd(v), Eigen::VectorXd(a));
    EXPECT_LT((tau - expected).norm(), 1e-12 * (1.0 + expected.norm())) << "sample " << k;
  }
}

// The wrench the ground exerts on the root (support) body balances the rate of change of the
// whole robot's momentum: F = M (c'' - g) and N_O = dL_O/dt - M c x g about the root origin O,
// with c and L_O computed here from the body placements alone and differentiated numerically.
TEST(Rnea, RootWrenchMatchesMomentumBalance) {
  for (const auto& [file, root] :
       std::vector<std::pair<std::string, std::string>>{{modelPath("hrp2_like.urdf"), "r_sole"},
                                                        {modelPath("hrp2_like.urdf"), "l_sole"},
                                                        {dataPath("branchy.urdf"), "foot"},
                                                        {modelPath("arm7.urdf"), ""}}) {
    const Model model = Model::fromUrdf(file, root);
    const Trajectory traj = Trajectory::random(model, 5);
    Data<double> data(model);
    for (double t : {0.1, 0.8, 1.7}) {
      rnea(model, data, traj.q(t), traj.v(t), traj.a(t));
      const double h = 2e-3;
      const Eigen::Vector3d c = centerOfMassFromPoses(model, traj.q(t));
      const Eigen::Vector3d ddc = test::secondDerivative(
          [&](double s) -> Eigen::Vector3d { return centerOfMassFromPoses(model, traj.q(s)); }, t,
          h);
      const Eigen::Vector3d force = model.totalMass() * (ddc - model.gravity());
      const Eigen::Vector3d dl = test::firstDerivative(
          [&](double s) -> Eigen::Vector3d { return angularMomentumAboutRoot(model, traj, s); }, t,
          h);
      const Eigen::Vector3d moment = dl - model.totalMass() * c.cross(model.gravity());
      const double scale = model.totalMass() * 9.81;
      EXPECT_LT((data.root_wrench.linear - force).norm(), 1e-7 * scale) << file << " t " << t;
      EXPECT_LT((data.root_wrench.angular - moment).norm(), 1e-7 * scale) << file << " t " << t;
    }
  }
}

// The same balance through the library's own centroidal momentum: F = M (c'' - g) and
// N_O = dL_c/dt + M c x (c'' - g).
TEST(Rnea, CentroidalMomentumMatchesIndependentAngularMomentum) {
  const Model model = Model::fromUrdf(modelPath("hrp2_like.urdf"), "r_sole");
  const Trajectory traj = Trajectory::random(model, 9);
  for (double t : {0.2, 1.1}) {
    Data<double> data(model);
    const Force<double> h = centroidalMomentum(model, data, traj.q(t), traj.v(t));
    const Eigen::Vector3d c = data.com;
    const Eigen::Vector3d lo = angularMomentumAboutRoot(model, traj, t);
    // L_O = L_c + c x M c'
    EXPECT_LT((lo - (h.angular + c.cross(h.linear))).norm(), 1e-9);
    EXPECT_LT((h.linear - model.totalMass() * data.com_velocity).norm(), 1e-12);
  }
}

// With the root fixed, the power the joints deliver is the rate of change of the total energy:
// tau . q' = d/dt (kinetic + potential), the energy computed from the placements alone.
TEST(Rnea, PowerBalanceWithFixedRoot) {
  for (const auto& [file, root] :
       std::vector<std::pair<std::string, std::string>>{{modelPath("hrp2_like.urdf"), "r_sole"},
                                                        {modelPath("hrp2_like.urdf"), ""},
                                                        {modelPath("arm7.urdf"), ""},
                                                        {modelPath("arm7.urdf"), "flange"},
                                                        {modelPath("planar_2link.urdf"), ""},
                                                        {dataPath("branchy.urdf"), ""},
                                                        {dataPath("branchy.urdf"), "foot"},
                                                        {dataPath("branchy.urdf"), "tool"},
                                                        {dataPath("sparse_chain.urdf"), ""},
                                                        {dataPath("sparse_chain.urdf"), "l7"},
                                                        {dataPath("sparse_chain.urdf"), "l3"}}) {
    const Model model = Model::fromUrdf(file, root);
    const Trajectory traj = Trajectory::random(model, 2);
    Data<double> data(model);
    for (double t : {0.0, 0.6, 1.4}) {
      const Eigen::VectorXd tau = rnea(model, data, traj.q(t), traj.v(t), traj.a(t));
      const double power = tau.dot(traj.v(t));
      const double de =
          test::firstDerivative([&](double s) { return energy(model, traj, s); }, t, 2e-3);
      const double scale = tau.cwiseAbs().dot(traj.v(t).cwiseAbs()) + 1.0;
      EXPECT_NEAR(power, de, 1e-7 * scale) << file << " rooted at '" << root << "', t " << t;
    }
  }
}

TEST(Rnea, StandingStillCarriesTheWholeWeight) {
  const Model model = Model::fromUrdf(modelPath("hrp2_like.urdf"), "r_sole");
  Data<double> data(model);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.nv());
  const Eigen::VectorXd q = Trajectory::random(model, 4).q(0.0);
  rnea(model, data, q, zero, zero);
  centerOfMass(model, data, q);
  const double weight = model.totalMass() * 9.81;
  EXPECT_LT((data.root_wrench.linear - Eigen::Vector3d(0, 0, weight)).norm(), 1e-10);
  // Moment about the sole origin: c x (M g) reversed.
  const Eigen::Vector3d moment = data.com.cross(Eigen::Vector3d(0, 0, weight));
  EXPECT_LT((data.root_wrench.angular - moment).norm(), 1e-10);
}

TEST(Rnea, ModelWithoutJoints) {
  const Model model = Model::fromUrdf(
      "<robot name=\"brick\"><link name=\"b\"><inertial><origin xyz=\"0.1 0 0.2\"/>"
      "<mass value=\"2\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" "
      "izz=\"1\"/></inertial></link></robot>");
  ASSERT_EQ(model.nq(), 0);
  Data<double> data(model);
  const Eigen::VectorXd none(0);
  EXPECT_EQ(rnea(model, data, none, none, none).size(), 0);
  EXPECT_LT((data.root_wrench.linear - Eigen::Vector3d(0, 0, 2 * 9.81)).norm(), 1e-14);
  EXPECT_LT((data.root_wrench.angular - Eigen::Vector3d(0, -0.1 * 2 * 9.81, 0)).norm(), 1e-14);
}

// rneaDerivative's tangent is d tau / dt along a trajectory: compare with finite differences of
// rnea in double along the same trajectory, for torques and root wrench.
TEST(Rnea, DualDerivativeMatchesFiniteDifferences) {
  for (const auto& [file, root] : std::vector<std::pair<std::string, std::string>>{
           {modelPath("hrp2_like.urdf"), "r_sole"}, {dataPath("branchy.urdf"), "foot"}}) {
    const Model model = Model::fromUrdf(file, root);
    const Trajectory traj = Trajectory::random(model, 8);
    Data<Dual<double>> dual_data(model);
    Data<double> data(model);
    const auto tau_at = [&](double s) -> Eigen::VectorXd {
      Eigen::VectorXd r(model.nv() + 6);
      rnea(model, data, traj.q(s), traj.v(s), traj.a(s));
      r << data.tau, data.root_wrench.linear, data.root_wrench.angular;
      return r;
    };
    for (double t : {0.3, 1.2}) {
      const TorqueDerivative<double> d =
          rneaDerivative(model, dual_data, traj.q(t), traj.v(t), traj.a(t), traj.jerk(t));
      const Eigen::VectorXd fd = test::firstDerivative(tau_at, t, 1e-3);
      const Eigen::VectorXd value = tau_at(t);
      EXPECT_LT((d.tau - value.head(model.nv())).norm(), 1e-12 * (1 + value.norm()));
      EXPECT_LT((d.tau_dot - fd.head(model.nv())).norm(), 1e-7 * (1 + fd.norm())) << file;
      EXPECT_LT((d.root_wrench_dot.linear - fd.segment<3>(model.nv())).norm(),
                1e-7 * (1 + fd.norm()));
      EXPECT_LT((d.root_wrench_dot.angular - fd.tail<3>()).norm(), 1e-7 * (1 + fd.norm()));
      EXPECT_LT((d.root_wrench.linear - value.segment<3>(model.nv())).norm(), 1e-9);
    }
  }
}

TEST(Rnea, WrongSizesAreRejected) {
  const Model model = Model::fromUrdf(modelPath("arm7.urdf"));
  Data<double> data(model);
  const Eigen::VectorXd ok = Eigen::VectorXd::Zero(7);
  const Eigen::VectorXd bad = Eigen::VectorXd::Zero(8);
  try {
    rnea(model, data, ok, bad, ok);
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("sipline::rnea"), std::string::npos) << what;
    EXPECT_NE(what.find("v has size 8"), std::string::npos) << what;
    EXPECT_NE(what.find("size 7"), std::string::npos) << what;
  }
  EXPECT_THROW(rnea(model, data, bad, ok, ok), std::invalid_argument);
  EXPECT_THROW(rnea(model, data, ok, ok, bad), std::invalid_argument);
  Data<Dual<double>> dual(model);
  EXPECT_THROW(rneaDerivative(model, dual, ok, ok, ok, bad), std::invalid_argument);
  const Model other = Model::fromUrdf(modelPath("hrp2_like.urdf"), "r_sole");
  EXPECT_THROW(rnea(other, data, Eigen::VectorXd::Zero(30), Eigen::VectorXd::Zero(30),
                    Eigen::VectorXd::Zero(30)),
               std::invalid_argument);
}

}  // namespace
}  // namespace sipline
