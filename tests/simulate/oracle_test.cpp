// An independent dynamics oracle: MuJoCo's inverse dynamics (mj_inverse) on the MJCF written
// from sipline's Model against sipline's rnea, for every robot of models/ (fixed base, the URDF's
// root and a re-rooted tree), at random states; and the compiler's refusals naming the link.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "sipline/dynamics.hpp"
#include "sipline/simulate.hpp"

namespace fs = std::filesystem;
using namespace sipline;

namespace {

std::vector<std::string> modelFiles() {
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(SIPLINE_MODELS_DIR))
    if (e.path().extension() == ".urdf") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

// max |tau_mujoco - tau_rnea| / max |tau_rnea| over `states` random states (q inside the
// limits, v and a in [-2, 2]); every passive force must be zero (armature, damping zero).
// A mimic joint is a MuJoCo joint of its own (held by an equality constraint, disabled here):
// it gets q_m = c q_k + d, v_m = c v_k, a_m = c a_k, and sipline's generalized force of
// coordinate k is MuJoCo's tau_k + sum_m c_m tau_m (virtual work); each tree joint's own torque
// (Data::tree_tau) is compared as well.
double worstRelativeError(const Model& model, int states, unsigned seed) {
  sim::MjcfOptions options;
  options.sticks = false;
  const sim::MujocoModel mj =
      sim::MujocoModel::compile(sim::modelMjcf(model, options), model.source());
  mjModel* m = mj.model();
  mjData* d = mj.data();
  m->opt.disableflags |= mjDSBL_CONSTRAINT;  // no limit, contact or equality force
  EXPECT_EQ(m->nv, model.numTreeJoints());
  std::vector<int> qadr, dadr;  // per tree joint
  for (const Joint& j : model.treeJoints()) {
    const int id = mj.id(mjOBJ_JOINT, j.name);
    qadr.push_back(m->jnt_qposadr[id]);
    dadr.push_back(m->jnt_dofadr[id]);
  }
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0), sym(-2.0, 2.0);
  Data<double> data(model);
  double worst = 0.0;
  for (int s = 0; s < states; ++s) {
    Eigen::VectorXd q(model.nq()), v(model.nv()), a(model.nv());
    for (int j = 0; j < model.nq(); ++j) {
      const JointLimits& l = model.joint(j).limits;
      const bool bounded = std::isfinite(l.lower) && std::isfinite(l.upper);
      q[j] = bounded ? l.lower + (l.upper - l.lower) * unit(rng) : sym(rng);
      v[j] = sym(rng);
      a[j] = sym(rng);
    }
    for (int t = 0; t < model.numTreeJoints(); ++t) {
      const Joint& jt = model.treeJoints()[static_cast<std::size_t>(t)];
      const auto i = static_cast<std::size_t>(t);
      d->qpos[qadr[i]] = jt.multiplier * q[jt.coordinate] + jt.offset;
      d->qvel[dadr[i]] = jt.multiplier * v[jt.coordinate];
      d->qacc[dadr[i]] = jt.multiplier * a[jt.coordinate];
    }
    mj_inverse(m, d);
    const Eigen::VectorXd tau = rnea(model, data, q, v, a);
    Eigen::VectorXd generalized = Eigen::VectorXd::Zero(model.nv());
    double diff = 0.0;
    for (int t = 0; t < model.numTreeJoints(); ++t) {
      const Joint& jt = model.treeJoints()[static_cast<std::size_t>(t)];
      const double mj_tau = d->qfrc_inverse[dadr[static_cast<std::size_t>(t)]];
      generalized[jt.coordinate] += jt.multiplier * mj_tau;
      if (model.hasMimicJoints()) diff = std::max(diff, std::abs(mj_tau - data.tree_tau[t]));
      EXPECT_EQ(d->qfrc_passive[dadr[static_cast<std::size_t>(t)]], 0.0) << jt.name;
    }
    for (int j = 0; j < model.nv(); ++j) diff = std::max(diff, std::abs(generalized[j] - tau[j]));
    worst = std::max(worst, diff / std::max(tau.cwiseAbs().maxCoeff(), 1e-300));
  }
  return worst;
}

TEST(MujocoOracle, InverseDynamicsMatchesRneaOnEveryModel) {
  const std::vector<std::string> files = modelFiles();
  ASSERT_GE(files.size(), 4u);  // arm7, g1_like (mimic joints), hrp2_like, planar_2link
  for (const std::string& file : files) {
    const Model model = Model::fromUrdf(file);
    const double err = worstRelativeError(model, 200, 7);
    EXPECT_LE(err, 1e-9) << file;
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", err);
    RecordProperty(fs::path(file).stem().string(), text);
  }
}

TEST(MujocoOracle, InverseDynamicsMatchesRneaOnAReRootedTree) {
  // hrp2_like rooted at the right sole, as the kick plans it: the leg's joints reversed.
  const Model model =
      Model::fromUrdf(std::string(SIPLINE_MODELS_DIR) + "/hrp2_like.urdf", "r_sole");
  EXPECT_LE(worstRelativeError(model, 200, 11), 1e-9);
}

TEST(MujocoOracle, GravityIsTheModels) {
  Model model = Model::fromUrdf(std::string(SIPLINE_MODELS_DIR) + "/planar_2link.urdf");
  model.setGravity(Eigen::Vector3d(1.5, -2.0, -3.0));
  EXPECT_LE(worstRelativeError(model, 50, 3), 1e-9);
}

TEST(MujocoOracle, AMasslessMovingLinkIsRefusedByName) {
  const std::string urdf = R"(<robot name="bad">
  <link name="base"><inertial><mass value="1"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="ghost_link"/>
  <joint name="j" type="revolute"><parent link="base"/><child link="ghost_link"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="10" velocity="1"/></joint>
</robot>)";
  const Model model = Model::fromUrdf(urdf);
  try {
    sim::MujocoModel::compile(sim::modelMjcf(model), "the robot");
    FAIL() << "compiled";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("ghost_link"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("does not compile in MuJoCo"), std::string::npos);
  }
}

TEST(MujocoOracle, NonFiniteOrNegativeGainsAreRefused) {
  const Model model = Model::fromUrdf(std::string(SIPLINE_MODELS_DIR) + "/planar_2link.urdf");
  sim::MjcfOptions o;
  o.kp = Eigen::VectorXd::Constant(model.nv(), 100.0);
  o.kd = Eigen::VectorXd::Constant(model.nv(), 1.0);
  o.kd[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(sim::modelMjcf(model, o), std::invalid_argument);
  o.kd[1] = -1.0;
  EXPECT_THROW(sim::modelMjcf(model, o), std::invalid_argument);
  o.kd[1] = 1.0;
  EXPECT_NO_THROW(sim::MujocoModel::compile(sim::modelMjcf(model, o), "planar_2link"));
}

}  // namespace
