// Mimic joints, massless links, a floating root and the model summary (issue: real URDFs load).
// Mimic joints are checked against the same robot written without <mimic> (the coupling then
// substituted by hand) and against power balance.

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "sipline/dynamics.hpp"
#include "test_util.hpp"

namespace sipline {
namespace {

using test::dataPath;

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The gripper's couplings, by hand from the URDF: right_slide = -left_slide,
// distal = 0.5 proximal + 0.1, tip = 2 distal - 0.05 = proximal + 0.15.
struct Coupling {
  const char* joint;
  const char* source;
  double multiplier, offset;
};
const Coupling kCouplings[] = {{"right_slide", "left_slide", -1.0, 0.0},
                               {"distal_joint", "proximal_joint", 0.5, 0.1},
                               {"tip_joint", "proximal_joint", 1.0, 0.15}};

TEST(Mimic, CouplingsAreResolved) {
  const Model model = Model::fromUrdf(dataPath("gripper_mimic.urdf"));
  EXPECT_EQ(model.nq(), 3);
  EXPECT_EQ(model.numTreeJoints(), 6);
  EXPECT_TRUE(model.hasMimicJoints());
  EXPECT_EQ(model.jointNames(),
            (std::vector<std::string>{"wrist", "left_slide", "proximal_joint"}));
  for (const Coupling& c : kCouplings) {
    const Joint& j = model.treeJoints()[model.treeJointIndex(c.joint)];
    EXPECT_TRUE(j.mimic) << c.joint;
    EXPECT_EQ(j.coordinate, model.jointIndex(c.source)) << c.joint;
    EXPECT_NEAR(j.multiplier, c.multiplier, 1e-15) << c.joint;
    EXPECT_NEAR(j.offset, c.offset, 1e-15) << c.joint;
  }
  EXPECT_EQ(model.treeJoints()[model.treeJointIndex("tip_joint")].mimicked, "distal_joint");
  EXPECT_EQ(model.effortLimits().size(), 3);
}

// The robot with its <mimic> tags removed: every joint independent.
Model expandedGripper(const std::string& root) {
  const std::string xml =
      std::regex_replace(readFile(dataPath("gripper_mimic.urdf")), std::regex("<mimic[^>]*/>"), "");
  return Model::fromUrdf(xml, root);
}

// Values of the independent coordinates spread onto every joint of the expanded model by the
// couplings (written by hand above); `offsets` for positions.
Eigen::VectorXd substitute(const Model& mimic, const Model& expanded, const Eigen::VectorXd& x,
                           bool offsets) {
  Eigen::VectorXd full(expanded.nq());
  for (int k = 0; k < mimic.nq(); ++k) full(expanded.jointIndex(mimic.joint(k).name)) = x(k);
  for (const Coupling& c : kCouplings) {
    full(expanded.jointIndex(c.joint)) =
        c.multiplier * x(mimic.jointIndex(c.source)) + (offsets ? c.offset : 0.0);
  }
  return full;
}

TEST(Mimic, MatchesTheRobotWithTheCouplingSubstitutedByHand) {
  for (const char* root : {"", "tip", "right_pad", "palm"}) {
    const Model model = Model::fromUrdf(dataPath("gripper_mimic.urdf"), root);
    const Model expanded = expandedGripper(root);
    ASSERT_EQ(expanded.nq(), 6);
    Data<double> data(model), edata(expanded);
    const test::Trajectory traj = test::Trajectory::random(model, 5u);
    for (double t : {0.0, 0.7}) {
      const Eigen::VectorXd q = traj.q(t), v = traj.v(t), a = traj.a(t);
      const Eigen::VectorXd fq = substitute(model, expanded, q, true);
      const Eigen::VectorXd fv = substitute(model, expanded, v, false);
      const Eigen::VectorXd fa = substitute(model, expanded, a, false);
      rnea(model, data, q, v, a);
      rnea(expanded, edata, fq, fv, fa);
      // Every tree joint's own torque is the expanded robot's torque of that joint.
      for (int j = 0; j < model.numTreeJoints(); ++j) {
        const std::string& name = model.treeJoints()[j].name;
        EXPECT_NEAR(data.tree_tau(j), edata.tau(expanded.jointIndex(name)), 1e-12)
            << root << " " << name;
      }
      // Generalized forces by virtual work, coefficients by hand.
      Eigen::VectorXd expected(model.nq());
      for (int k = 0; k < model.nq(); ++k) {
        expected(k) = edata.tau(expanded.jointIndex(model.joint(k).name));
      }
      for (const Coupling& c : kCouplings) {
        expected(model.jointIndex(c.source)) +=
            c.multiplier * edata.tau(expanded.jointIndex(c.joint));
      }
      for (int k = 0; k < model.nq(); ++k) {
        EXPECT_NEAR(data.tau(k), expected(k), 1e-12) << root << " " << model.joint(k).name;
      }
      for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(data.root_wrench.linear(k), edata.root_wrench.linear(k), 1e-12);
        EXPECT_NEAR(data.root_wrench.angular(k), edata.root_wrench.angular(k), 1e-12);
      }
      // Kinematics: every frame at the same place.
      forwardKinematics(model, data, q, v, a);
      forwardKinematics(expanded, edata, fq, fv, fa);
      for (int f = 0; f < model.numFrames(); ++f) {
        const int ef = expanded.frameIndex(model.frame(f).name);
        const Placement<double> m = framePlacement(model, data, f);
        const Placement<double> e = framePlacement(expanded, edata, ef);
        EXPECT_LT((m.translation - e.translation).norm(), 1e-14) << model.frame(f).name;
        EXPECT_LT((m.rotation - e.rotation).norm(), 1e-14) << model.frame(f).name;
        const Motion<double> mv = frameVelocity(model, data, f);
        const Motion<double> ev = frameVelocity(expanded, edata, ef);
        EXPECT_LT((mv.linear - ev.linear).norm(), 1e-13) << model.frame(f).name;
        EXPECT_LT((mv.angular - ev.angular).norm(), 1e-13) << model.frame(f).name;
      }
    }
  }
}

// Total energy (kinetic + potential) from the model's own kinematics.
double energy(const Model& model, Data<double>& data, const Eigen::VectorXd& q,
              const Eigen::VectorXd& v) {
  forwardKinematics(model, data, q, v);
  double e = 0.0;
  for (int b = 0; b < model.numBodies(); ++b) {
    const Inertia& in = model.body(b).inertia;
    const Motion<double>& bv = data.body_velocities[static_cast<std::size_t>(b)];
    const Placement<double>& m = data.body_placements[static_cast<std::size_t>(b)];
    const Eigen::Vector3d vc = bv.linear + bv.angular.cross(in.com);
    e += 0.5 * in.mass * vc.squaredNorm() + 0.5 * bv.angular.dot(in.rotational * bv.angular);
    e -= in.mass * model.gravity().dot(m.rotation * in.com + m.translation);
  }
  return e;
}

// With the root fixed, the power of the generalized forces is the rate of change of the energy:
// tau . q' = dE/dt along a trajectory of the independent coordinates.
TEST(Mimic, PowerBalance) {
  for (const char* root : {"", "tip"}) {
    const Model model = Model::fromUrdf(dataPath("gripper_mimic.urdf"), root);
    Data<double> data(model);
    const test::Trajectory traj = test::Trajectory::random(model, 9u);
    for (double t : {0.2, 1.1}) {
      rnea(model, data, traj.q(t), traj.v(t), traj.a(t));
      const double power = data.tau.dot(traj.v(t));
      const double de = test::firstDerivative(
          [&](double s) { return energy(model, data, traj.q(s), traj.v(s)); }, t, 1e-3);
      EXPECT_NEAR(power, de, 1e-7 * (1.0 + std::abs(power))) << root << " t " << t;
    }
  }
}

// rneaDerivative (Dual scalars) on a model with mimic joints: its tangents are the time
// derivatives of the generalized and the tree torques.
TEST(Mimic, DualDerivativeMatchesFiniteDifferences) {
  const Model model = Model::fromUrdf(dataPath("gripper_mimic.urdf"), "tip");
  Data<Dual<double>> dual(model);
  Data<double> data(model);
  const test::Trajectory traj = test::Trajectory::random(model, 3u);
  const double t = 0.4;
  const TorqueDerivative<double> d =
      rneaDerivative(model, dual, traj.q(t), traj.v(t), traj.a(t), traj.jerk(t));
  ASSERT_EQ(d.tree_tau.size(), 6);
  const auto tau = [&](double s) {
    rnea(model, data, traj.q(s), traj.v(s), traj.a(s));
    return Eigen::VectorXd(data.tau);
  };
  const auto tree_tau = [&](double s) {
    rnea(model, data, traj.q(s), traj.v(s), traj.a(s));
    return Eigen::VectorXd(data.tree_tau);
  };
  EXPECT_LT((d.tau - tau(t)).norm(), 1e-12);
  EXPECT_LT((d.tree_tau - tree_tau(t)).norm(), 1e-12);
  EXPECT_LT((d.tau_dot - test::firstDerivative(tau, t, 1e-3)).norm(), 1e-7);
  EXPECT_LT((d.tree_tau_dot - test::firstDerivative(tree_tau, t, 1e-3)).norm(), 1e-7);
}

// ---- massless links, floating root, no sole frames, summary ----

TEST(RealUrdf, FloatingRootIsTheFreeBase) {
  const Model model = Model::fromUrdf(dataPath("floating_biped.urdf"));
  EXPECT_EQ(model.rootLink(), "pelvis");
  EXPECT_EQ(model.floatingJoint(), "root_free");
  EXPECT_EQ(model.worldLink(), "world");
  EXPECT_FALSE(model.hasFrame("world"));
  EXPECT_EQ(model.nq(), 7);
  EXPECT_NEAR(model.totalMass(), 8 + 0.2 + 2 * (3 + 2 + 0.8), 1e-12);
  // Re-rooting is still the caller's choice: on an ankle (no sole frames in this URDF).
  const Model at_ankle = Model::fromUrdf(dataPath("floating_biped.urdf"), "l_ankle");
  EXPECT_EQ(at_ankle.rootLink(), "l_ankle");
  EXPECT_NEAR(at_ankle.totalMass(), model.totalMass(), 1e-12);
  Data<double> data(at_ankle);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(at_ankle.nv());
  rnea(at_ankle, data, zero, zero, zero);
  EXPECT_NEAR(data.root_wrench.linear.z(), 9.81 * at_ankle.totalMass(), 1e-9);
  // The world link is not a link of the robot.
  try {
    Model::fromUrdf(dataPath("floating_biped.urdf"), "world");
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("floating joint 'root_free'"), std::string::npos)
        << e.what();
  }
}

TEST(RealUrdf, MasslessAndSemiDefiniteInertialsLoad) {
  const Model model = Model::fromUrdf(dataPath("floating_biped.urdf"));
  // camera (mass 0, zero inertia) and imu (mass 0, a small rotational inertia) are merged into
  // the pelvis: the mass is the pelvis's, the imu's rotational inertia is kept.
  const Body& pelvis = model.body(0);
  EXPECT_EQ(pelvis.links, (std::vector<std::string>{"pelvis", "camera", "imu"}));
  EXPECT_DOUBLE_EQ(pelvis.inertia.mass, 8.0);
  EXPECT_NEAR(pelvis.inertia.rotational(0, 0), 0.1 + 1e-6, 1e-15);
  // The antenna's inertia is only semi-definite (izz = 0, about the URDF z, which the joint
  // frame, along x, turns into the body's x).
  const Body& antenna = model.body(model.joint(model.jointIndex("antenna_joint")).body);
  EXPECT_EQ(antenna.inertia.rotational.diagonal().minCoeff(), 0.0);
  EXPECT_DOUBLE_EQ(antenna.inertia.rotational.diagonal().maxCoeff(), 0.001);
  // A massless body with rotational inertia still resists angular acceleration.
  const std::string xml =
      "<robot name=\"t\"><link name=\"a\"/><link name=\"wheel\"><inertial><mass value=\"0\"/>"
      "<inertia ixx=\"0\" ixy=\"0\" ixz=\"0\" iyy=\"0\" iyz=\"0\" izz=\"0.5\"/></inertial></link>"
      "<joint name=\"spin\" type=\"continuous\"><parent link=\"a\"/><child link=\"wheel\"/>"
      "<axis xyz=\"0 0 1\"/></joint></robot>";
  const Model wheel = Model::fromUrdf(xml);
  Data<double> data(wheel);
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(1, 0.3), v = Eigen::VectorXd::Zero(1);
  const Eigen::VectorXd a = Eigen::VectorXd::Constant(1, 2.0);
  rnea(wheel, data, q, v, a);
  EXPECT_DOUBLE_EQ(data.tau(0), 0.5 * 2.0);  // I a
}

TEST(RealUrdf, MeshesAreNeverRead) {
  // A visual and a collision mesh behind package:// paths that exist nowhere.
  const std::string xml =
      "<robot name=\"t\"><link name=\"a\"><visual><geometry><mesh "
      "filename=\"package://nowhere/meshes/a.dae\"/></geometry></visual><collision><geometry>"
      "<mesh filename=\"package://nowhere/meshes/a.stl\" scale=\"1 1 1\"/></geometry>"
      "</collision></link></robot>";
  const Model model = Model::fromUrdf(xml);
  EXPECT_EQ(model.numFrames(), 1);
}

TEST(RealUrdf, SummaryListsJointsBodiesCouplings) {
  const Model model = Model::fromUrdf(dataPath("gripper_mimic.urdf"));
  const ModelSummary s = model.summary();
  EXPECT_EQ(s.nq, 3);
  ASSERT_EQ(s.joints.size(), 6u);
  EXPECT_NEAR(s.total_mass, 2 + 0.8 + 0.1 + 0.12 + 0.05 + 0.04 + 0.02, 1e-12);
  std::map<std::string, ModelSummary::JointRow> rows;
  for (const auto& r : s.joints) rows[r.name] = r;
  EXPECT_EQ(rows["left_slide"].type, "prismatic");
  EXPECT_EQ(rows["tip_joint"].type, "continuous");
  EXPECT_EQ(rows["tip_joint"].driven_by, "proximal_joint");
  EXPECT_EQ(rows["tip_joint"].mimicked, "distal_joint");
  EXPECT_NEAR(rows["tip_joint"].offset, 0.15, 1e-15);
  EXPECT_DOUBLE_EQ(rows["wrist"].limits.effort, 20.0);
  EXPECT_EQ(rows["right_slide"].parent_link, "palm");
  EXPECT_EQ(rows["right_slide"].child_link, "right_pad");
  const std::string text = s.text();
  for (const char* part : {"gripper_mimic", "3 coordinates", "6 moving joints", "mimic tip_joint",
                           "q(proximal_joint)", "mimics distal_joint", "total mass 3.13 kg"}) {
    EXPECT_NE(text.find(part), std::string::npos) << part << " in\n" << text;
  }
  const ModelSummary b = Model::fromUrdf(dataPath("floating_biped.urdf")).summary();
  EXPECT_EQ(b.floating_joint, "root_free");
  EXPECT_EQ(b.fixed_joints, (std::vector<std::string>{"camera_mount", "imu_mount"}));
  EXPECT_NE(b.text().find("floating joint 'root_free'"), std::string::npos);
}

}  // namespace
}  // namespace sipline
