// rnea's and forwardKinematics' passes (forward pass, backward pass, root wrench) against an
// independent world-frame Newton-Euler in long double (reference_dynamics.hpp), for models with
// forward and reversed, revolute and prismatic joints and every root.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "reference_dynamics.hpp"
#include "sipline/dynamics.hpp"
#include "test_util.hpp"

namespace sipline {
namespace {

using test::dataPath;
using test::modelPath;

struct Case {
  std::string path;
  std::string root;
};

std::vector<Case> cases() {
  return {{modelPath("hrp2_like.urdf"), "r_sole"}, {modelPath("hrp2_like.urdf"), ""},
          {modelPath("hrp2_like.urdf"), "l_hand"}, {modelPath("arm7.urdf"), "flange"},
          {dataPath("branchy.urdf"), "base"},      {dataPath("branchy.urdf"), "foot"},
          {dataPath("branchy.urdf"), "tool"},      {dataPath("sparse_chain.urdf"), ""}};
}

long double maxAbs(const Eigen::Matrix<long double, Eigen::Dynamic, 1>& x) {
  return x.size() == 0 ? 0.0L : x.cwiseAbs().maxCoeff();
}

TEST(Passes, RneaMatchesWorldFrameNewtonEuler) {
  for (const Case& c : cases()) {
    const Model model = Model::fromUrdf(c.path, c.root);
    Data<double> data(model);
    const test::Trajectory traj = test::Trajectory::random(model, 7u);
    for (double t : {0.0, 0.37, 1.3}) {
      const Eigen::VectorXd q = traj.q(t), v = traj.v(t), a = traj.a(t);
      rnea(model, data, q, v, a);
      const test::ReferenceResult ref = test::referenceRnea(model, q, v, a);
      const long double scale = 1.0L + maxAbs(ref.tau);
      for (int j = 0; j < model.nv(); ++j) {
        EXPECT_NEAR(data.tau(j), static_cast<double>(ref.tau(j)), 1e-12 * scale)
            << c.path << " root " << c.root << " joint " << model.joint(j).name << " t " << t;
      }
      const long double wscale = 1.0L + ref.root_force.norm() + ref.root_moment.norm();
      for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(data.root_wrench.linear(k), static_cast<double>(ref.root_force(k)),
                    1e-12 * wscale)
            << c.path << " " << c.root;
        EXPECT_NEAR(data.root_wrench.angular(k), static_cast<double>(ref.root_moment(k)),
                    1e-12 * wscale)
            << c.path << " " << c.root;
      }
    }
  }
}

TEST(Passes, ForwardKinematicsMatchesWorldFramePlacements) {
  for (const Case& c : cases()) {
    const Model model = Model::fromUrdf(c.path, c.root);
    Data<double> data(model);
    const test::Trajectory traj = test::Trajectory::random(model, 11u);
    const Eigen::VectorXd q = traj.q(0.5), v = traj.v(0.5), a = traj.a(0.5);
    forwardKinematics(model, data, q, v, a);
    const test::ReferenceResult ref = test::referenceRnea(model, q, v, a);
    for (int b = 0; b < model.numBodies(); ++b) {
      const Placement<double>& m = data.body_placements[static_cast<std::size_t>(b)];
      const Eigen::Matrix3d r = ref.rotation[static_cast<std::size_t>(b)].cast<double>();
      const Eigen::Vector3d o = ref.origin[static_cast<std::size_t>(b)].cast<double>();
      EXPECT_LT((m.rotation - r).norm(), 1e-13) << c.path << " " << c.root << " body " << b;
      EXPECT_LT((m.translation - o).norm(), 1e-13 * (1.0 + o.norm()))
          << c.path << " " << c.root << " body " << b;
    }
  }
}

}  // namespace
}  // namespace sipline
