// docs/api.md, section sipline::dynamics (copied verbatim between the markers).
// SIPLINE_DOCS_MODELS is the repository's models/ directory (tests/docs/CMakeLists.txt).
// [example-begin dynamics]
#include <gtest/gtest.h>

#include <sipline/dynamics.hpp>
#include <sipline/taylor.hpp>  // only for the Interval run below

TEST(DocsExamples, Dynamics) {
  using namespace sipline;

  // The planar 2-link arm (link lengths 0.6 m and 0.5 m, masses 2 kg and 1.5 kg, base 3 kg),
  // rooted at its base link. Joint order: model.jointNames().
  const Model model = Model::fromUrdf(SIPLINE_DOCS_MODELS "/planar_2link.urdf", "base");
  ASSERT_EQ(model.nv(), 2);

  // Both links horizontal, at rest: the torques hold the arm against gravity.
  Data<double> data(model);
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(2), v = q, a = q;
  const Eigen::VectorXd& tau = rnea(model, data, q, v, a);  // N m
  EXPECT_NEAR(tau[0], 9.81 * (2.0 * 0.3 + 1.5 * (0.6 + 0.25)), 1e-9);
  EXPECT_NEAR(tau[1], 9.81 * 1.5 * 0.25, 1e-9);
  // The ground holds the whole robot: vertical force m g on the root body.
  EXPECT_NEAR(data.root_wrench.linear[2], 9.81 * model.totalMass(), 1e-9);

  // Frames: the tip is 1.1 m out along x.
  forwardKinematics(model, data, q);
  updateFramePlacements(model, data);
  EXPECT_NEAR(data.frame_placements[model.frameIndex("tip")].translation[0], 1.1, 1e-12);

  // The same algorithm on intervals: q1 in [-0.01, 0.01] rad gives rigorous torque enclosures.
  Data<Interval> box(model);
  VectorX<Interval> qi(2), zero(2);
  qi << Interval(-0.01, 0.01), Interval(0.0);
  zero << Interval(0.0), Interval(0.0);
  const VectorX<Interval>& taui = rnea(model, box, qi, zero, zero);
  EXPECT_TRUE(contains(taui[0], tau[0]));
  EXPECT_TRUE(contains(taui[1], tau[1]));
}
// [example-end]
