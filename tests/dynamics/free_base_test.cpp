// Model::Base::free (a floating base): the six base coordinates come first and place the base
// link at the URDF origin xyz rpy of their values; with the base held still the torques are the
// base-rooted model's under the rotated gravity, and the root wrench is that model's, moved to the
// world; with the base moving, the torques match the independent long-double Newton-Euler; bad
// input names the clash.

#include <gtest/gtest.h>

#include <string>

#include "reference_dynamics.hpp"
#include "sipline/dynamics.hpp"
#include "test_util.hpp"

namespace sipline {
namespace {

using test::modelPath;
using test::Trajectory;

const char* const kBaseNames[] = {"base_x",   "base_y",     "base_z",
                                  "base_yaw", "base_pitch", "base_roll"};

// The free model's coordinates from the base pose (xyz, rpy) and the base-rooted model's q.
Eigen::VectorXd withBase(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy,
                         const Eigen::VectorXd& q) {
  Eigen::VectorXd r(q.size() + 6);
  r << xyz, rpy.z(), rpy.y(), rpy.x(), q;
  return r;
}

TEST(FreeBase, SixUnactuatedCoordinatesComeFirstThenTheBaseRootedJoints) {
  const Model fixed = Model::fromUrdf(modelPath("hrp2_like.urdf"), "BODY");
  const Model free = Model::fromUrdf(modelPath("hrp2_like.urdf"), "BODY", Model::Base::free);
  EXPECT_TRUE(free.hasFreeBase());
  EXPECT_FALSE(fixed.hasFreeBase());
  ASSERT_EQ(free.nq(), fixed.nq() + 6);
  EXPECT_EQ(free.rootLink(), "world");
  for (int k = 0; k < 6; ++k) {
    EXPECT_EQ(free.joint(k).name, kBaseNames[k]);
    EXPECT_TRUE(free.joint(k).free_base);
  }
  EXPECT_EQ(free.joint(0).type, JointType::prismatic);
  EXPECT_TRUE(free.joint(3).continuous);
  EXPECT_EQ(free.joint(5).child_link, "BODY");
  for (int j = 0; j < fixed.nq(); ++j) {
    EXPECT_EQ(free.joint(j + 6).name, fixed.joint(j).name);
    EXPECT_FALSE(free.joint(j + 6).free_base);
  }
  EXPECT_NEAR(free.totalMass(), fixed.totalMass(), 1e-12);
  EXPECT_NE(free.summary().text().find("free base: coordinates base_x"), std::string::npos);
}

TEST(FreeBase, BaseCoordinatesPlaceTheBaseAtTheirXyzRpy) {
  const Model fixed = Model::fromUrdf(modelPath("hrp2_like.urdf"), "BODY");
  const Model free = Model::fromUrdf(modelPath("hrp2_like.urdf"), "BODY", Model::Base::free);
  Data<double> df(fixed), dd(free);
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const Eigen::VectorXd q = Trajectory::random(fixed, seed).q(0.3);
    const Eigen::Vector3d xyz(0.3 * seed, -0.2, 0.7), rpy(0.2, -0.3 * seed, 1.1 * seed);
    forwardKinematics(fixed, df, q);
    updateFramePlacements(fixed, df);
    forwardKinematics(free, dd, withBase(xyz, rpy, q));
    updateFramePlacements(free, dd);
    const Placement<double> base = placementFromXyzRpy(xyz, rpy);
    for (int f = 0; f < fixed.numFrames(); ++f) {
      const std::string& name = fixed.frame(f).name;
      const Placement<double> expect = base * df.frame_placements[static_cast<std::size_t>(f)];
      const Placement<double>& got =
          dd.frame_placements[static_cast<std::size_t>(free.frameIndex(name))];
      EXPECT_LT((got.translation - expect.translation).norm(), 1e-12) << name;
      EXPECT_LT((got.rotation - expect.rotation).norm(), 1e-12) << name;
    }
  }
}

TEST(FreeBase, ABaseHeldStillGivesTheBaseRootedDynamicsUnderRotatedGravity) {
  Model fixed = Model::fromUrdf(modelPath("hrp2_like.urdf"), "BODY");
  const Model free = Model::fromUrdf(modelPath("hrp2_like.urdf"), "BODY", Model::Base::free);
  const Eigen::Vector3d xyz(0.1, 0.4, 0.65), rpy(0.15, -0.25, 0.8);
  const Placement<double> base = placementFromXyzRpy(xyz, rpy);
  fixed.setGravity(base.rotation.transpose() * free.gravity());
  Data<double> df(fixed), dd(free);
  const Trajectory traj = Trajectory::random(fixed, 5, 0.6);
  const Eigen::VectorXd q = traj.q(0.4), v = traj.v(0.4), a = traj.a(0.4);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(6);
  Eigen::VectorXd vf(q.size() + 6), af(q.size() + 6);
  vf << zero, v;
  af << zero, a;
  const Eigen::VectorXd tau_fixed = rnea(fixed, df, q, v, a);
  const Eigen::VectorXd tau_free = rnea(free, dd, withBase(xyz, rpy, q), vf, af);
  for (int j = 0; j < fixed.nq(); ++j) {
    EXPECT_NEAR(tau_free(j + 6), tau_fixed(j), 1e-9 * (1.0 + std::abs(tau_fixed(j))))
        << fixed.joint(j).name;
  }
  const Eigen::Vector3d f = base.rotation * df.root_wrench.linear;
  const Eigen::Vector3d n = base.rotation * df.root_wrench.angular + base.translation.cross(f);
  EXPECT_LT((dd.root_wrench.linear - f).norm(), 1e-9 * (1.0 + f.norm()));
  EXPECT_LT((dd.root_wrench.angular - n).norm(), 1e-9 * (1.0 + n.norm()));
  // The base's prismatic coordinates carry the world force along their axes.
  EXPECT_NEAR(tau_free(0), f.x(), 1e-9 * (1.0 + f.norm()));
  EXPECT_NEAR(tau_free(1), f.y(), 1e-9 * (1.0 + f.norm()));
  EXPECT_NEAR(tau_free(2), f.z(), 1e-9 * (1.0 + f.norm()));
  EXPECT_GT(f.norm(), 100.0);  // the weight, at least
}

TEST(FreeBase, AMovingBaseMatchesTheLongDoubleNewtonEuler) {
  const Model free = Model::fromUrdf(modelPath("hrp2_like.urdf"), "BODY", Model::Base::free);
  Data<double> data(free);
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const Trajectory traj = Trajectory::random(free, seed, 0.6);
    const double t = 0.41 * seed;
    const Eigen::VectorXd q = traj.q(t), v = traj.v(t), a = traj.a(t);
    const Eigen::VectorXd tau = rnea(free, data, q, v, a);
    const test::ReferenceResult ref = test::referenceRnea(free, q, v, a);
    for (int j = 0; j < free.nq(); ++j) {
      const double r = static_cast<double>(ref.tau(j));
      EXPECT_NEAR(tau(j), r, 1e-9 * (1.0 + std::abs(r))) << free.joint(j).name;
    }
    EXPECT_LT((data.root_wrench.linear - ref.root_force.cast<double>()).norm(), 1e-8);
  }
}

TEST(FreeBase, AURDFWorldLinkOrAJointNamedLikeTheBaseIsRefused) {
  const std::string world =
      "<robot name=\"w\"><link name=\"world\"/><link name=\"b\"><inertial><mass value=\"1\"/>"
      "<inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial></link>"
      "<joint name=\"j\" type=\"fixed\"><parent link=\"world\"/><child link=\"b\"/></joint>"
      "</robot>";
  try {
    (void)Model::fromUrdf(world, "b", Model::Base::free);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("named 'world'"), std::string::npos) << e.what();
  }
  const std::string clash =
      "<robot name=\"c\"><link name=\"b\"/><link name=\"base_yaw\"/>"
      "<joint name=\"j\" type=\"fixed\"><parent link=\"b\"/><child link=\"base_yaw\"/></joint>"
      "</robot>";
  try {
    (void)Model::fromUrdf(clash, "b", Model::Base::free);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'base_yaw'"), std::string::npos) << e.what();
  }
  // A floating joint's world link is the free base's world.
  const Model biped = Model::fromUrdf(test::dataPath("floating_biped.urdf"), "", Model::Base::free);
  EXPECT_TRUE(biped.hasFreeBase());
  EXPECT_EQ(biped.rootLink(), biped.summary().world_link);
}

}  // namespace
}  // namespace sipline
