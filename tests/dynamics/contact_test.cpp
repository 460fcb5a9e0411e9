// Contact quantities: the wrench at a sole frame, the ZMP against the physics of a robot at
// rest, and the division-free contact constraints against their definitions.

#include "sipline/dynamics/contact.hpp"

#include <gtest/gtest.h>

#include <random>

#include "sipline/dynamics.hpp"
#include "test_util.hpp"

namespace sipline {
namespace {

using test::modelPath;
using test::Trajectory;

// Rooting at the foot link or at the sole welded to it gives the same root body, so the root
// wrench of the foot-rooted model moved to the sole frame is the sole-rooted root wrench.
TEST(Contact, WrenchAtSoleFrameAgreesWithSoleRootedModel) {
  const Model at_sole = Model::fromUrdf(modelPath("hrp2_like.urdf"), "r_sole");
  const Model at_foot = Model::fromUrdf(modelPath("hrp2_like.urdf"), "RLEG_LINK5");
  ASSERT_EQ(at_sole.jointNames(), at_foot.jointNames());
  const Trajectory traj = Trajectory::random(at_sole, 21);
  Data<double> ds(at_sole), df(at_foot);
  rnea(at_sole, ds, traj.q(0.5), traj.v(0.5), traj.a(0.5));
  rnea(at_foot, df, traj.q(0.5), traj.v(0.5), traj.a(0.5));
  const Force<double> moved = rootWrenchAt(at_foot, df, at_foot.frameIndex("r_sole"));
  EXPECT_LT((test::stack(moved) - test::stack(ds.root_wrench)).norm(), 1e-10);
  // At the root frame itself it is the root wrench.
  const Force<double> same = rootWrenchAt(at_sole, ds, at_sole.frameIndex("r_sole"));
  EXPECT_LT((test::stack(same) - test::stack(ds.root_wrench)).norm(), 1e-14);
}

// At rest the ZMP is the ground projection of the centre of mass.
TEST(Contact, ZmpOfARobotAtRestIsUnderItsCenterOfMass) {
  const Model model = Model::fromUrdf(modelPath("hrp2_like.urdf"), "r_sole");
  Data<double> data(model);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.nv());
  for (unsigned seed = 0; seed < 5; ++seed) {
    const Eigen::VectorXd q = Trajectory::random(model, seed).q(0.0);
    rnea(model, data, q, zero, zero);
    centerOfMass(model, data, q);
    const Eigen::Vector3d p = zmp(data.root_wrench);
    EXPECT_NEAR(p.x(), data.com.x(), 1e-12);
    EXPECT_NEAR(p.y(), data.com.y(), 1e-12);
    EXPECT_EQ(p.z(), 0.0);
  }
}

TEST(Contact, DivisionFreeConstraintsAgreeWithTheirDefinitions) {
  std::mt19937 gen(4);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const SupportRectangle support{-0.08, 0.12, -0.05, 0.07};
  const double mu = 0.6;
  for (int k = 0; k < 1000; ++k) {
    const Force<double> w{Eigen::Vector3d(300 * u(gen), 300 * u(gen), 600 + 500 * u(gen)),
                          Eigen::Vector3d(60 * u(gen), 80 * u(gen), 10 * u(gen))};
    const ContactConstraints<double> c = contactConstraints(w, mu, support);
    const Eigen::Vector3d p = zmp(w);
    const Eigen::Vector3d& f = w.linear;
    EXPECT_EQ(c.normal, f.z());
    EXPECT_EQ(c.friction >= 0, std::hypot(f.x(), f.y()) <= mu * f.z());
    EXPECT_EQ(c.zmp_x_lower >= 0, p.x() >= support.x_min);
    EXPECT_EQ(c.zmp_x_upper >= 0, p.x() <= support.x_max);
    EXPECT_EQ(c.zmp_y_lower >= 0, p.y() >= support.y_min);
    EXPECT_EQ(c.zmp_y_upper >= 0, p.y() <= support.y_max);
    EXPECT_NEAR(c.zmp_x_lower, (p.x() - support.x_min) * f.z(), 1e-9);
    EXPECT_NEAR(c.zmp_y_upper, (support.y_max - p.y()) * f.z(), 1e-9);
  }
}

TEST(Contact, BadArgumentsAreRejected) {
  const Model model = Model::fromUrdf(modelPath("hrp2_like.urdf"), "r_sole");
  Data<double> data(model);
  const Force<double> w{Eigen::Vector3d(0, 0, 500), Eigen::Vector3d::Zero()};
  EXPECT_THROW(contactConstraints(w, -0.1, SupportRectangle{-0.1, 0.1, -0.1, 0.1}),
               std::invalid_argument);
  EXPECT_THROW(contactConstraints(w, 0.5, SupportRectangle{0.1, -0.1, -0.1, 0.1}),
               std::invalid_argument);
  try {
    rootWrenchAt(model, data, model.frameIndex("l_sole"));
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'l_sole' is not attached to the root body"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace sipline
