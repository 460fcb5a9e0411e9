// External wrenches in rnea (several contacts): the momentum balance of the whole robot with
// every contact's wrench, checked against an independent per-body Newton-Euler in long double;
// the torques against that reference and against the virtual work of the wrench through the
// frame's Jacobian; the weight split of a static double support; the time derivative; bad input.

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <utility>
#include <vector>

#include "reference_dynamics.hpp"
#include "sipline/dynamics.hpp"
#include "test_util.hpp"

namespace sipline {
namespace {

using test::dataPath;
using test::modelPath;
using test::Trajectory;

// One value per tree joint from the coordinates (mimic coupling applied; offsets for q only).
Eigen::VectorXd treeValues(const Model& model, const Eigen::VectorXd& x, bool position) {
  Eigen::VectorXd r(model.numTreeJoints());
  for (int j = 0; j < model.numTreeJoints(); ++j) {
    const Joint& joint = model.treeJoints()[static_cast<std::size_t>(j)];
    r(j) = joint.multiplier * x(joint.coordinate) + (position ? joint.offset : 0.0);
  }
  return r;
}

// Random wrenches (forces up to 300 N, moments up to 40 N m) at `count` frames drawn from the
// model's, the root body's frames included.
std::vector<ExternalWrench<double>> randomWrenches(const Model& model, unsigned seed, int count) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> pick(0, model.numFrames() - 1);
  std::vector<ExternalWrench<double>> r;
  for (int k = 0; k < count; ++k) {
    ExternalWrench<double> e;
    e.frame = pick(gen);
    e.wrench.linear = 300.0 * Eigen::Vector3d(u(gen), u(gen), u(gen));
    e.wrench.angular = 40.0 * Eigen::Vector3d(u(gen), u(gen), u(gen));
    r.push_back(e);
  }
  return r;
}

std::vector<test::ReferenceExternal> toReference(const std::vector<ExternalWrench<double>>& ext) {
  std::vector<test::ReferenceExternal> r;
  for (const ExternalWrench<double>& e : ext) {
    r.push_back(
        {e.frame, e.wrench.linear.cast<long double>(), e.wrench.angular.cast<long double>()});
  }
  return r;
}

const std::vector<std::pair<std::string, std::string>>& models() {
  static const std::vector<std::pair<std::string, std::string>> m = {
      {modelPath("hrp2_like.urdf"), "r_sole"},
      {modelPath("hrp2_like.urdf"), "l_sole"},
      {dataPath("branchy.urdf"), "foot"},
      {dataPath("gripper_mimic.urdf"), "tip"},  // mimic joints
      {dataPath("floating_biped.urdf"), "l_ankle"}};
  return m;
}

// Newton-Euler of the whole robot: the root's wrench plus every external wrench (moved to the
// root frame, about its origin) is the rate of change of the momentum about the root origin
// minus gravity's wrench. The right-hand side is the independent long-double reference's sum of
// per-body Newton-Euler wrenches m_i (a_ci - g), I_i w'_i + w_i x I_i w_i + c_i x m_i (a_ci - g)
// in the world frame, without any external wrench: the robot's momentum rate minus gravity.
TEST(ExternalWrench, ContactWrenchesBalanceTheMomentumRate) {
  for (const auto& [file, root] : models()) {
    const Model model = Model::fromUrdf(file, root);
    Data<double> data(model);
    for (unsigned seed = 1; seed <= 4; ++seed) {
      const Trajectory traj = Trajectory::random(model, seed, 0.6);
      const double t = 0.37 * seed;
      const Eigen::VectorXd q = traj.q(t), v = traj.v(t), a = traj.a(t);
      const std::vector<ExternalWrench<double>> ext = randomWrenches(model, seed, 3);
      rnea(model, data, q, v, a, ext);
      forwardKinematics(model, data, q);
      updateFramePlacements(model, data);
      Eigen::Vector3d force = data.root_wrench.linear, moment = data.root_wrench.angular;
      for (const ExternalWrench<double>& e : ext) {
        const Placement<double>& pl = data.frame_placements[static_cast<std::size_t>(e.frame)];
        const Eigen::Vector3d f = pl.rotation * e.wrench.linear;
        force += f;
        moment += pl.rotation * e.wrench.angular + pl.translation.cross(f);
      }
      const test::ReferenceResult ref =
          test::referenceRnea(model, treeValues(model, q, true), treeValues(model, v, false),
                              treeValues(model, a, false));
      const Eigen::Vector3d rate_force = ref.root_force.cast<double>();
      const Eigen::Vector3d rate_moment = ref.root_moment.cast<double>();
      EXPECT_LT((force - rate_force).norm(), 1e-9) << file << " seed " << seed;
      EXPECT_LT((moment - rate_moment).norm(), 1e-9) << file << " seed " << seed;
      // And the wrenches matter: without them the root wrench alone would balance.
      double total = 0.0;
      for (const ExternalWrench<double>& e : ext) total += e.wrench.linear.norm();
      EXPECT_GT((data.root_wrench.linear - rate_force).norm(), 1e-3 * total);
    }
  }
}

// The torques with external wrenches equal the reference's (each wrench subtracted from its
// body in world coordinates), and their change is the virtual work of the wrenches:
// tau(w) - tau(0) = -sum_e J_e^T w_e, with the frame Jacobians from central differences.
TEST(ExternalWrench, TorquesAreTheVirtualWorkOfTheWrenches) {
  for (const auto& [file, root] : models()) {
    const Model model = Model::fromUrdf(file, root);
    Data<double> data(model);
    const Trajectory traj = Trajectory::random(model, 11, 0.6);
    const Eigen::VectorXd q = traj.q(0.6), v = traj.v(0.6), a = traj.a(0.6);
    const std::vector<ExternalWrench<double>> ext = randomWrenches(model, 7, 4);
    const Eigen::VectorXd tau0 = rnea(model, data, q, v, a);
    const Eigen::VectorXd tau = rnea(model, data, q, v, a, ext);
    const Eigen::VectorXd tree_tau = data.tree_tau;
    const test::ReferenceResult ref =
        test::referenceRnea(model, treeValues(model, q, true), treeValues(model, v, false),
                            treeValues(model, a, false), toReference(ext));
    for (int j = 0; j < model.numTreeJoints(); ++j) {
      const double r = static_cast<double>(ref.tau(j));
      EXPECT_NEAR(tree_tau(j), r, 1e-10 * (1.0 + std::abs(r))) << file << " tree joint " << j;
    }
    // Virtual work: a frame displaced by dq_k moves by dp = J_p dq_k and turns by dtheta =
    // J_w dq_k (world); a wrench (f, n) at the frame (world axes) then does f.dp + n.dtheta.
    Eigen::VectorXd expected = tau0;
    const double h = 1e-6;
    for (int k = 0; k < model.nq(); ++k) {
      Eigen::VectorXd qp = q, qm = q;
      qp(k) += h;
      qm(k) -= h;
      Data<double> dp(model), dm(model), d0(model);
      forwardKinematics(model, dp, qp);
      updateFramePlacements(model, dp);
      forwardKinematics(model, dm, qm);
      updateFramePlacements(model, dm);
      forwardKinematics(model, d0, q);
      updateFramePlacements(model, d0);
      for (const ExternalWrench<double>& e : ext) {
        const auto i = static_cast<std::size_t>(e.frame);
        const Eigen::Matrix3d& rot = d0.frame_placements[i].rotation;
        const Eigen::Vector3d jp =
            (dp.frame_placements[i].translation - dm.frame_placements[i].translation) / (2 * h);
        const Eigen::Matrix3d dr =
            (dp.frame_placements[i].rotation - dm.frame_placements[i].rotation) / (2 * h);
        const Eigen::Matrix3d skew = dr * rot.transpose();  // [J_w]x
        const Eigen::Vector3d jw(skew(2, 1), skew(0, 2), skew(1, 0));
        const Eigen::Vector3d f = rot * e.wrench.linear, n = rot * e.wrench.angular;
        expected(k) -= f.dot(jp) + n.dot(jw);
      }
    }
    for (int k = 0; k < model.nq(); ++k) {
      EXPECT_NEAR(tau(k), expected(k), 1e-6 * (1.0 + std::abs(expected(k))))
          << file << " joint " << model.joint(k).name;
    }
  }
}

// Static double support of the HRP-2-like robot rooted at its right sole, in the symmetric
// posture q = 0: a vertical force at the left sole, at the lever-rule share of the weight and
// with its centre of pressure at the centre of mass's x, leaves the right sole the rest of the
// weight with its centre of pressure at the same x and on its own y (no moment about x).
// Symmetry then makes the shares equal. Bending the knees alike keeps the split; leaning the
// weight sideways moves it as the lever rule says.
TEST(ExternalWrench, StaticDoubleSupportSplitsTheWeightAsTheGeometrySays) {
  const Model model = Model::fromUrdf(modelPath("hrp2_like.urdf"), "r_sole");
  const int l_sole = model.frameIndex("l_sole");
  const int r_sole = model.frameIndex("r_sole");
  const double weight = model.totalMass() * 9.81;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.nv());
  Eigen::VectorXd bent = zero;
  for (const char* leg : {"RLEG", "LLEG"}) {
    const std::string prefix(leg);
    bent(model.jointIndex(prefix + "_JOINT2")) = -0.4;  // hip pitch
    bent(model.jointIndex(prefix + "_JOINT3")) = 0.8;   // knee
    bent(model.jointIndex(prefix + "_JOINT4")) = -0.4;  // ankle pitch
  }
  Eigen::VectorXd lean = bent;
  lean(model.jointIndex("LARM_JOINT1")) = 1.0;  // the left arm raised sideways (shoulder roll)
  for (const auto& [q, symmetric] :
       std::vector<std::pair<Eigen::VectorXd, bool>>{{zero, true}, {bent, true}, {lean, false}}) {
    Data<double> data(model);
    centerOfMass(model, data, q);
    updateFramePlacements(model, data);
    const Eigen::Vector3d c = data.com;
    const Placement<double> left = data.frame_placements[static_cast<std::size_t>(l_sole)];
    ASSERT_LT(std::abs(left.translation.z()), 1e-12);  // both soles on the ground plane
    ASSERT_LT((left.rotation - Eigen::Matrix3d::Identity()).norm(), 1e-12);
    const double y_l = left.translation.y();  // the right sole is the root frame: y_r = 0
    const double share = weight * c.y() / y_l;
    if (symmetric) {
      EXPECT_NEAR(share, 0.5 * weight, 1e-9 * weight);
    }
    // The left sole's wrench in its own axes: force up, centre of pressure at (c_x, y_l).
    ExternalWrench<double> e;
    e.frame = l_sole;
    e.wrench.linear = Eigen::Vector3d(0.0, 0.0, share);
    const Eigen::Vector3d cop(c.x() - left.translation.x(), 0.0, 0.0);
    e.wrench.angular = cop.cross(e.wrench.linear);
    rnea(model, data, q, zero, zero, std::vector<ExternalWrench<double>>{e});
    const Force<double> right = rootWrenchAt(model, data, r_sole);
    EXPECT_LT((right.linear - Eigen::Vector3d(0.0, 0.0, weight - share)).norm(), 1e-9);
    const Vector3<double> zmp_right = zmp(right);
    EXPECT_NEAR(zmp_right.x(), c.x(), 1e-9);
    EXPECT_NEAR(zmp_right.y(), 0.0, 1e-9);
    EXPECT_NEAR(right.angular.z(), 0.0, 1e-9);
    if (!symmetric) {
      EXPECT_GT(std::abs(share - 0.5 * weight), 1e-3 * weight);
    }
  }
}

// rneaDerivative with external wrenches w(t) given as duals (w, w'): the tangents are the time
// derivatives of rnea's torques and root wrench along the trajectory (central differences).
TEST(ExternalWrench, DerivativeIncludesTheWrenchRates) {
  for (const auto& [file, root] : models()) {
    const Model model = Model::fromUrdf(file, root);
    const Trajectory traj = Trajectory::random(model, 3, 0.6);
    const std::vector<ExternalWrench<double>> base = randomWrenches(model, 5, 2);
    // w_e(t) = base_e * (1 + 0.5 sin(2 t + e)), all components.
    const auto wrenchesAt = [&](double t) {
      std::vector<ExternalWrench<double>> r = base;
      for (std::size_t e = 0; e < r.size(); ++e) {
        const double s = 1.0 + 0.5 * std::sin(2.0 * t + static_cast<double>(e));
        r[e].wrench.linear *= s;
        r[e].wrench.angular *= s;
      }
      return r;
    };
    const double t = 0.8;
    std::vector<ExternalWrench<Dual<double>>> dual;
    for (std::size_t e = 0; e < base.size(); ++e) {
      const double s = 1.0 + 0.5 * std::sin(2.0 * t + static_cast<double>(e));
      const double ds = std::cos(2.0 * t + static_cast<double>(e));
      ExternalWrench<Dual<double>> d;
      d.frame = base[e].frame;
      for (int k = 0; k < 3; ++k) {
        d.wrench.linear(k) =
            Dual<double>(base[e].wrench.linear(k) * s, base[e].wrench.linear(k) * ds);
        d.wrench.angular(k) =
            Dual<double>(base[e].wrench.angular(k) * s, base[e].wrench.angular(k) * ds);
      }
      dual.push_back(d);
    }
    Data<Dual<double>> ddata(model);
    const TorqueDerivative<double> d =
        rneaDerivative(model, ddata, traj.q(t), traj.v(t), traj.a(t), traj.jerk(t), dual);
    Data<double> data(model);
    const auto rneaAt = [&](double s) -> Eigen::VectorXd {
      const Eigen::VectorXd tau = rnea(model, data, traj.q(s), traj.v(s), traj.a(s), wrenchesAt(s));
      Eigen::VectorXd r(tau.size() + 6);
      r << tau, data.root_wrench.linear, data.root_wrench.angular;
      return r;
    };
    const Eigen::VectorXd value = rneaAt(t);
    const Eigen::VectorXd rate = test::firstDerivative(rneaAt, t, 1e-3);
    Eigen::VectorXd got(value.size()), got_rate(value.size());
    got << d.tau, d.root_wrench.linear, d.root_wrench.angular;
    got_rate << d.tau_dot, d.root_wrench_dot.linear, d.root_wrench_dot.angular;
    EXPECT_LT((got - value).norm(), 1e-10 * (1.0 + value.norm())) << file;
    EXPECT_LT((got_rate - rate).norm(), 1e-6 * (1.0 + rate.norm())) << file;
  }
}

TEST(ExternalWrench, BadFramesAreRejected) {
  const Model model = Model::fromUrdf(modelPath("hrp2_like.urdf"), "r_sole");
  Data<double> data(model);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.nv());
  for (const int frame : {-1, model.numFrames()}) {
    ExternalWrench<double> e;
    e.frame = frame;
    e.wrench.linear = Eigen::Vector3d::Zero();
    e.wrench.angular = Eigen::Vector3d::Zero();
    EXPECT_THROW(rnea(model, data, zero, zero, zero, std::vector<ExternalWrench<double>>{e}),
                 std::invalid_argument);
  }
  // No wrench: the plain rnea.
  const Eigen::VectorXd q = Trajectory::random(model, 1).q(0.2);
  const Eigen::VectorXd tau0 = rnea(model, data, q, zero, zero);
  const Force<double> root0 = data.root_wrench;
  const Eigen::VectorXd tau1 = rnea(model, data, q, zero, zero, {});
  EXPECT_EQ(tau0, tau1);
  EXPECT_EQ(root0.linear, data.root_wrench.linear);
}

}  // namespace
}  // namespace sipline
