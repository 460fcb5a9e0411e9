// Forward kinematics: re-rooting invariance of relative placements, frame velocities and
// accelerations and centre-of-mass derivatives against finite differences of placements.

#include "sipline/dynamics/kinematics.hpp"

#include <gtest/gtest.h>

#include <random>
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

// Values of `from` mapped by joint name into the joint order of `to`.
Eigen::VectorXd mapByName(const Model& from, const Model& to, const Eigen::VectorXd& x) {
  Eigen::VectorXd r(to.nq());
  for (int j = 0; j < to.nq(); ++j) r(j) = x(from.jointIndex(to.joint(j).name));
  return r;
}

std::vector<Placement<double>> framePlacements(const Model& model, const Eigen::VectorXd& q) {
  Data<double> data(model);
  forwardKinematics(model, data, q);
  updateFramePlacements(model, data);
  return data.frame_placements;
}

Eigen::Vector3d angularFromRotationRate(const Eigen::Matrix3d& r, const Eigen::Matrix3d& dr) {
  const Eigen::Matrix3d w = dr * r.transpose();  // [w]x
  return Eigen::Vector3d(w(2, 1) - w(1, 2), w(0, 2) - w(2, 0), w(1, 0) - w(0, 1)) / 2.0;
}

struct RerootCase {
  std::string file;
  std::string urdf_root;
  std::vector<std::string> roots;
};

// The relative placement of every pair of frames is a property of the robot, not of the root:
// it must agree between the URDF-rooted model and every re-rooted one for the same joint values.
TEST(Kinematics, RelativePlacementsDoNotDependOnTheRoot) {
  const std::vector<RerootCase> cases = {
      {modelPath("hrp2_like.urdf"), "", {"r_sole", "l_sole", "RARM_LINK6", "CHEST_LINK0"}},
      {dataPath("branchy.urdf"), "", {"foot", "sole", "tool", "sensor", "wheel"}},
      {modelPath("arm7.urdf"), "", {"flange", "arm_link4"}},
  };
  for (const RerootCase& c : cases) {
    const Model reference = Model::fromUrdf(c.file, c.urdf_root);
    for (const std::string& root : c.roots) {
      const Model rerooted = Model::fromUrdf(c.file, root);
      ASSERT_EQ(rerooted.numFrames(), reference.numFrames());
      for (unsigned seed = 0; seed < 5; ++seed) {
        const Eigen::VectorXd q = Trajectory::random(reference, seed, 1.0).q(0.3 * seed);
        const std::vector<Placement<double>> pa = framePlacements(reference, q);
        const std::vector<Placement<double>> pb =
            framePlacements(rerooted, mapByName(reference, rerooted, q));
        double worst = 0.0;
        for (int f = 0; f < reference.numFrames(); ++f) {
          const int fb = rerooted.frameIndex(reference.frame(f).name);
          for (int g = 0; g < reference.numFrames(); ++g) {
            const int gb = rerooted.frameIndex(reference.frame(g).name);
            const Placement<double> ra = relativePlacement(pa[f], pa[g]);
            const Placement<double> rb = relativePlacement(pb[fb], pb[gb]);
            worst = std::max({worst, (ra.rotation - rb.rotation).norm(),
                              (ra.translation - rb.translation).norm()});
          }
        }
        EXPECT_LT(worst, 1e-12) << c.file << " rooted at " << root << ", seed " << seed;
      }
    }
  }
}

// Composite rotational inertia of the whole robot about its centre of mass, in the root axes.
Eigen::Matrix3d compositeInertia(const Model& model, const Data<double>& data) {
  Eigen::Matrix3d r = Eigen::Matrix3d::Zero();
  for (int b = 0; b < model.numBodies(); ++b) {
    const Inertia& in = model.body(b).inertia;
    const Placement<double>& m = data.body_placements[b];
    const Eigen::Vector3d d = m.rotation * in.com + m.translation - data.com;
    r += m.rotation * in.rotational * m.rotation.transpose() +
         in.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  return r;
}

// The centre of mass and the composite inertia relative to any link are properties of the robot
// too: they check that the inertias of reversed bodies (and of rotated inertial frames) are
// re-expressed consistently.
TEST(Kinematics, CenterOfMassRelativeToALinkDoesNotDependOnTheRoot) {
  for (const auto& [file, link] :
       std::vector<std::pair<std::string, std::string>>{{modelPath("hrp2_like.urdf"), "BODY"},
                                                        {dataPath("branchy.urdf"), "shin"},
                                                        {modelPath("arm7.urdf"), "arm_link3"}}) {
    const Model reference = Model::fromUrdf(file);
    for (const Frame& root : reference.frames()) {
      const Model rerooted = Model::fromUrdf(file, root.name);
      const Eigen::VectorXd q = Trajectory::random(reference, 7, 1.0).q(0.1);
      const Eigen::VectorXd qb = mapByName(reference, rerooted, q);
      Data<double> da(reference), db(rerooted);
      centerOfMass(reference, da, q);
      centerOfMass(rerooted, db, qb);
      const Placement<double> fa = framePlacement(reference, da, reference.frameIndex(link));
      const Placement<double> fb = framePlacement(rerooted, db, rerooted.frameIndex(link));
      const Eigen::Vector3d ca = fa.rotation.transpose() * (da.com - fa.translation);
      const Eigen::Vector3d cb = fb.rotation.transpose() * (db.com - fb.translation);
      EXPECT_LT((ca - cb).norm(), 1e-12) << file << " rooted at " << root.name;
      const Eigen::Matrix3d ia =
          fa.rotation.transpose() * compositeInertia(reference, da) * fa.rotation;
      const Eigen::Matrix3d ib =
          fb.rotation.transpose() * compositeInertia(rerooted, db) * fb.rotation;
      EXPECT_LT((ia - ib).norm(), 1e-12) << file << " rooted at " << root.name;
    }
  }
}

TEST(Kinematics, Hrp2StandsOnItsSoles) {
  const Model model = Model::fromUrdf(modelPath("hrp2_like.urdf"), "r_sole");
  Data<double> data(model);
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nq());
  centerOfMass(model, data, q);
  updateFramePlacements(model, data);
  const Placement<double>& l_sole = data.frame_placements[model.frameIndex("l_sole")];
  EXPECT_NEAR((l_sole.translation - Eigen::Vector3d(0, 0.12, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((l_sole.rotation - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-15);
  EXPECT_NEAR(data.frame_placements[model.frameIndex("head_top")].translation.z(), 1.54, 0.01);
  EXPECT_NEAR(data.frame_placements[model.frameIndex("BODY")].translation.z(), 0.705, 1e-12);
  EXPECT_GT(data.com.z(), 0.6);
  EXPECT_LT(data.com.z(), 1.0);
}

// Frame velocities and accelerations against finite differences of frame placements, for every
// frame of models with forward and reversed, revolute and prismatic joints.
TEST(Kinematics, FrameVelocityAndAccelerationMatchFiniteDifferences) {
  for (const auto& [file, root] :
       std::vector<std::pair<std::string, std::string>>{{modelPath("hrp2_like.urdf"), "r_sole"},
                                                        {dataPath("branchy.urdf"), "foot"},
                                                        {dataPath("branchy.urdf"), ""},
                                                        {dataPath("sparse_chain.urdf"), ""},
                                                        {dataPath("sparse_chain.urdf"), "l7"},
                                                        {modelPath("arm7.urdf"), ""}}) {
    const Model model = Model::fromUrdf(file, root);
    const Trajectory traj = Trajectory::random(model, 3);
    const double t = 0.37;
    const double h = 1e-4;
    Data<double> data(model);
    forwardKinematics(model, data, traj.q(t), traj.v(t), traj.a(t));
    for (int f = 0; f < model.numFrames(); ++f) {
      const auto translation = [&](double s) -> Eigen::Vector3d {
        return framePlacements(model, traj.q(s))[f].translation;
      };
      const auto rotation = [&](double s) -> Eigen::Matrix3d {
        return framePlacements(model, traj.q(s))[f].rotation;
      };
      const auto velocity = [&](double s) -> Eigen::Matrix<double, 6, 1> {
        Data<double> d(model);
        forwardKinematics(model, d, traj.q(s), traj.v(s));
        const Motion<double> m = frameVelocity(model, d, f);
        Eigen::Matrix<double, 6, 1> r;
        r << m.angular, m.linear;
        return r;
      };
      const Motion<double> vel = frameVelocity(model, data, f);
      const Motion<double> acc = frameAcceleration(model, data, f);
      const Eigen::Vector3d lin_fd = test::firstDerivative(translation, t, h);
      const Eigen::Matrix3d rot_fd = test::firstDerivative(rotation, t, h);
      const Eigen::Vector3d ang_fd = angularFromRotationRate(rotation(t), rot_fd);
      EXPECT_LT((vel.linear - lin_fd).norm(), 1e-9) << file << " " << model.frame(f).name;
      EXPECT_LT((vel.angular - ang_fd).norm(), 1e-9) << file << " " << model.frame(f).name;
      const Eigen::Matrix<double, 6, 1> acc_fd = test::firstDerivative(velocity, t, h);
      EXPECT_LT((acc.angular - acc_fd.head<3>()).norm(), 1e-8) << model.frame(f).name;
      EXPECT_LT((acc.linear - acc_fd.tail<3>()).norm(), 1e-8) << model.frame(f).name;
    }
  }
}

TEST(Kinematics, CenterOfMassDerivativesMatchFiniteDifferences) {
  const Model model = Model::fromUrdf(modelPath("hrp2_like.urdf"), "r_sole");
  const Trajectory traj = Trajectory::random(model, 11);
  const auto com = [&](double s) -> Eigen::Vector3d {
    Data<double> d(model);
    return centerOfMass(model, d, traj.q(s));
  };
  for (double t : {0.0, 0.5, 1.3}) {
    Data<double> data(model);
    centerOfMass(model, data, traj.q(t), traj.v(t), traj.a(t));
    EXPECT_LT((data.com_velocity - test::firstDerivative(com, t, 1e-4)).norm(), 1e-10);
    EXPECT_LT((data.com_acceleration - test::secondDerivative(com, t, 1e-3)).norm(), 1e-7);
  }
}

// Placements from the sines and cosines an rneaDerivative already computed are the placements.
TEST(Kinematics, ForwardKinematicsWithGivenSinCos) {
  const Model model = Model::fromUrdf(dataPath("branchy.urdf"), "foot");  // has prismatic joints
  const Trajectory traj = Trajectory::random(model, 4);
  Data<Dual<double>> dual(model);
  rneaDerivative(model, dual, traj.q(0.2), traj.v(0.2), traj.a(0.2), traj.jerk(0.2));
  Eigen::VectorXd s(model.nq()), c(model.nq());
  for (int j = 0; j < model.nq(); ++j) {
    s(j) = dual.workspace.sin_q[j].value;  // entries of prismatic joints are ignored
    c(j) = dual.workspace.cos_q[j].value;
  }
  Data<double> given(model), computed(model);
  forwardKinematicsWithSinCos(model, given, traj.q(0.2), s, c);
  forwardKinematics(model, computed, traj.q(0.2));
  for (int b = 0; b < model.numBodies(); ++b) {
    EXPECT_EQ(given.body_placements[b].rotation, computed.body_placements[b].rotation);
    EXPECT_EQ(given.body_placements[b].translation, computed.body_placements[b].translation);
  }
  EXPECT_THROW(forwardKinematicsWithSinCos(model, given, traj.q(0.2), s.head(2), c),
               std::invalid_argument);
}

TEST(Kinematics, WrongSizesAreRejected) {
  const Model model = Model::fromUrdf(modelPath("arm7.urdf"));
  Data<double> data(model);
  const Eigen::VectorXd ok = Eigen::VectorXd::Zero(7);
  const Eigen::VectorXd bad = Eigen::VectorXd::Zero(6);
  EXPECT_THROW(forwardKinematics(model, data, bad), std::invalid_argument);
  EXPECT_THROW(forwardKinematics(model, data, ok, bad), std::invalid_argument);
  EXPECT_THROW(forwardKinematics(model, data, ok, ok, bad), std::invalid_argument);
  EXPECT_THROW(framePlacement(model, data, model.numFrames()), std::invalid_argument);
  EXPECT_THROW(frameVelocity(model, data, -1), std::invalid_argument);
  const Model other = Model::fromUrdf(modelPath("planar_2link.urdf"));
  EXPECT_THROW(forwardKinematics(other, data, Eigen::VectorXd::Zero(2)), std::invalid_argument);
}

}  // namespace
}  // namespace sipline
