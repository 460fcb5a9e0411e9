// A free base's six coordinates as MuJoCo's free joint (mjcf.hpp, freeJointState and
// baseCoordinates): against sipline's kinematics, finite differences of the pose, the round trip,
// and MuJoCo's own kinematics of the whole robot from that state.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <string>

#include "sipline/dynamics.hpp"
#include "sipline/simulate.hpp"

using namespace sipline;
using sim::BaseCoordinates;
using sim::FreeJointState;

namespace {

Model freeBaseModel() {
  return Model::fromUrdf(std::string(SIPLINE_MODELS_DIR) + "/hrp2_like.urdf", "BODY",
                         Model::Base::free);
}

// Random base coordinates (the pitch inside its +-1.5 rad limits, the yaw past +-pi) and rates.
void randomBase(std::mt19937& rng, BaseCoordinates* q, BaseCoordinates* v) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  *q << u(rng), u(rng), 0.6 + 0.2 * u(rng), 4.0 * u(rng), 1.4 * u(rng), 1.4 * u(rng);
  for (int i = 0; i < 6; ++i) (*v)[i] = 2.0 * u(rng);
}

Eigen::Matrix3d rotationOf(const FreeJointState& s) {
  return Eigen::Quaterniond(s.qpos[3], s.qpos[4], s.qpos[5], s.qpos[6]).toRotationMatrix();
}

Eigen::Vector3d originOf(const FreeJointState& s) {
  return Eigen::Vector3d(s.qpos[0], s.qpos[1], s.qpos[2]);
}

}  // namespace

TEST(FreeJoint, TheStateIsTheBaseBodysPlacementAndVelocityOfSiplinesKinematics) {
  const Model model = freeBaseModel();
  const int base = sim::baseBody(model);
  ASSERT_GT(base, 0);
  EXPECT_EQ(model.body(base).name, "BODY");
  std::mt19937 rng(7);
  Data<double> data(model);
  for (int trial = 0; trial < 50; ++trial) {
    BaseCoordinates q, v;
    randomBase(rng, &q, &v);
    Eigen::VectorXd qf = Eigen::VectorXd::Zero(model.nq()), vf = Eigen::VectorXd::Zero(model.nv());
    qf.head<6>() = q, vf.head<6>() = v;
    forwardKinematics(model, data, qf, vf);
    const Placement<double>& x = data.body_placements[static_cast<std::size_t>(base)];
    const Motion<double>& m = data.body_velocities[static_cast<std::size_t>(base)];
    const FreeJointState s = sim::freeJointState(model, q, v);
    EXPECT_NEAR(Eigen::Vector4d(s.qpos[3], s.qpos[4], s.qpos[5], s.qpos[6]).norm(), 1.0, 1e-14);
    EXPECT_LT((originOf(s) - x.translation).norm(), 1e-12) << trial;
    EXPECT_LT((rotationOf(s) - x.rotation).norm(), 1e-12) << trial;
    // MuJoCo's free joint: the origin's velocity in the world, the angular velocity in the body.
    const Eigen::Vector3d linear(s.qvel[0], s.qvel[1], s.qvel[2]);
    const Eigen::Vector3d angular(s.qvel[3], s.qvel[4], s.qvel[5]);
    EXPECT_LT((linear - x.rotation * m.linear).norm(), 1e-12) << trial;
    EXPECT_LT((angular - m.angular).norm(), 1e-12) << trial;
  }
}

TEST(FreeJoint, TheVelocityIsTheFiniteDifferenceOfThePose) {
  const Model model = freeBaseModel();
  std::mt19937 rng(11);
  const double h = 1e-6;
  for (int trial = 0; trial < 50; ++trial) {
    BaseCoordinates q, v;
    randomBase(rng, &q, &v);
    const FreeJointState s = sim::freeJointState(model, q, v);
    const BaseCoordinates zero = BaseCoordinates::Zero();
    const FreeJointState plus = sim::freeJointState(model, q + h * v, zero);
    const FreeJointState minus = sim::freeJointState(model, q - h * v, zero);
    const Eigen::Vector3d linear = (originOf(plus) - originOf(minus)) / (2.0 * h);
    // The rotation from minus to plus in the body's axes: exp(2 h [w]) to first order.
    const Eigen::AngleAxisd turn(rotationOf(minus).transpose() * rotationOf(plus));
    const Eigen::Vector3d angular = turn.angle() * turn.axis() / (2.0 * h);
    EXPECT_LT((linear - Eigen::Vector3d(s.qvel[0], s.qvel[1], s.qvel[2])).norm(), 1e-6) << trial;
    EXPECT_LT((angular - Eigen::Vector3d(s.qvel[3], s.qvel[4], s.qvel[5])).norm(), 1e-6) << trial;
  }
}

TEST(FreeJoint, TheCoordinatesComeBackFromTheState) {
  const Model model = freeBaseModel();
  std::mt19937 rng(13);
  for (int trial = 0; trial < 50; ++trial) {
    BaseCoordinates q, v, q2, v2;
    randomBase(rng, &q, &v);
    const FreeJointState s = sim::freeJointState(model, q, v);
    sim::baseCoordinates(model, s, q[3], &q2, &v2);
    EXPECT_LT((q2 - q).norm(), 1e-12) << trial;
    EXPECT_LT((v2 - v).norm(), 1e-11) << trial;
    // The yaw is continuous: the one nearest the reference, a turn away.
    sim::baseCoordinates(model, s, q[3] + 2.0 * M_PI + 0.5, &q2, &v2);
    EXPECT_NEAR(q2[3], q[3] + 2.0 * M_PI, 1e-12) << trial;
  }
  const Model fixed = Model::fromUrdf(std::string(SIPLINE_MODELS_DIR) + "/hrp2_like.urdf");
  EXPECT_THROW(sim::freeJointState(fixed, BaseCoordinates::Zero(), BaseCoordinates::Zero()),
               std::invalid_argument);
}

// The whole robot in MuJoCo from that state (its free joint, its hinges at sipline's q, v):
// every body where sipline's kinematics has it, moving as it does (mj_objectVelocity).
TEST(FreeJoint, MujocoPlacesAndMovesTheRobotAsSiplineFromTheState) {
  const Model model = freeBaseModel();
  const std::string mjcf = sim::modelMjcf(model);
  const sim::MujocoModel mj = sim::MujocoModel::compile(mjcf, "hrp2_like on a free base");
  mjModel* m = mj.model();
  mjData* d = mj.data();
  EXPECT_EQ(m->nu, 0);  // no gains: no actuators (and none on the base in any case)
  ASSERT_EQ(m->nq, 7 + model.nq() - 6 + (model.numTreeJoints() - model.nq()));
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Data<double> data(model);
  for (int trial = 0; trial < 20; ++trial) {
    BaseCoordinates bq, bv;
    randomBase(rng, &bq, &bv);
    Eigen::VectorXd q(model.nq()), v(model.nv());
    for (int j = 0; j < model.nq(); ++j) q[j] = 0.5 * u(rng), v[j] = u(rng);
    q.head<6>() = bq, v.head<6>() = bv;
    const FreeJointState s = sim::freeJointState(model, bq, bv);
    const int root = mj.id(mjOBJ_JOINT, "root");
    for (int i = 0; i < 7; ++i) d->qpos[m->jnt_qposadr[root] + i] = s.qpos[i];
    for (int i = 0; i < 6; ++i) d->qvel[m->jnt_dofadr[root] + i] = s.qvel[i];
    for (int j = 6; j < model.nq(); ++j) {
      const int id = mj.id(mjOBJ_JOINT, model.joint(j).name);
      d->qpos[m->jnt_qposadr[id]] = q[j];
      d->qvel[m->jnt_dofadr[id]] = v[j];
    }
    for (const Joint& t : model.treeJoints()) {  // mimic joints on their coupling
      if (!t.mimic) continue;
      const int id = mj.id(mjOBJ_JOINT, t.name);
      d->qpos[m->jnt_qposadr[id]] = t.multiplier * q[t.coordinate] + t.offset;
      d->qvel[m->jnt_dofadr[id]] = t.multiplier * v[t.coordinate];
    }
    mj_forward(m, d);
    forwardKinematics(model, data, q, v);
    for (int b = sim::baseBody(model); b < model.numBodies(); ++b) {
      const int id = mj.id(mjOBJ_BODY, model.body(b).name);
      const Placement<double>& x = data.body_placements[static_cast<std::size_t>(b)];
      const Eigen::Vector3d pos(d->xpos[3 * id], d->xpos[3 * id + 1], d->xpos[3 * id + 2]);
      Eigen::Matrix3d rot;
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) rot(r, c) = d->xmat[9 * id + 3 * r + c];
      EXPECT_LT((pos - x.translation).norm(), 1e-9) << model.body(b).name;
      EXPECT_LT((rot - x.rotation).norm(), 1e-9) << model.body(b).name;
      mjtNum vel[6];  // angular, linear at the body frame's origin (XBODY, not the CoM), world axes
      mj_objectVelocity(m, d, mjOBJ_XBODY, id, vel, 0);
      const Motion<double>& mv = data.body_velocities[static_cast<std::size_t>(b)];
      EXPECT_LT((Eigen::Vector3d(vel[0], vel[1], vel[2]) - x.rotation * mv.angular).norm(), 1e-9)
          << model.body(b).name;
      EXPECT_LT((Eigen::Vector3d(vel[3], vel[4], vel[5]) - x.rotation * mv.linear).norm(), 1e-9)
          << model.body(b).name;
    }
  }
}
