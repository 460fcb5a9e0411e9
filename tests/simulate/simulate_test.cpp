// `sipline simulate` (simulate.hpp): the scenes of the examples compile in MuJoCo; a planned
// motion replayed in MuJoCo with sipline's feedforward torques follows the plan (an independent
// engine integrating the planned torques); its files; bad input named, exit 4 from the CLI.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "sipline/simulate.hpp"
#include "sipline/sip.hpp"

namespace fs = std::filesystem;
using namespace sipline;

namespace {

std::string example(const std::string& name) {
  return std::string(SIPLINE_EXAMPLES_DIR) + "/" + name;
}

// A fresh folder under the test's temporary directory.
fs::path freshDir(const std::string& name) {
  // One per process: ctest runs the tests of this file in parallel processes.
  const fs::path d = fs::temp_directory_path() /
                     ("sipline_simulate_test_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// The planar arm's swing (tests/sip/data/planar_swing.yaml), planned and certified once, written
// as `sipline plan` writes its folder.
const fs::path& swingPlan() {
  static const fs::path dir = [] {
    const fs::path d = freshDir("swing");
    const sip::Problem problem = sip::Problem::load(SIPLINE_SIP_DATA "/planar_swing.yaml");
    sip::PlanOptions o = problem.spec().plan;
    o.alm.progress = sip::AlmOptions::Progress::quiet;
    o.alm.threads = 2;
    const sip::PlanResult r = sip::plan(problem, o);
    sip::writeSolution((d / "solution.json").string(), problem, r, o);
    sip::writeCertificate((d / "certificate.json").string(), problem, r.certificate);
    return d;
  }();
  return dir;
}

// This process's folders and files, removed when its tests end.
class RemoveTemporaries : public ::testing::Environment {
 public:
  void TearDown() override {
    const std::string mine = "sipline_simulate_test_";
    const std::string pid = std::to_string(::getpid());
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(fs::temp_directory_path(), ec)) {
      const std::string n = e.path().filename().string();
      if (n.rfind(mine, 0) == 0 && n.find(pid) != std::string::npos) fs::remove_all(e.path(), ec);
    }
  }
};
[[maybe_unused]] ::testing::Environment* const kRemoveTemporaries =
    ::testing::AddGlobalTestEnvironment(new RemoveTemporaries);

int run(const std::string& args, std::string* err = nullptr) {
  const std::string out =
      (fs::temp_directory_path() / ("sipline_simulate_test_stderr_" + std::to_string(::getpid())))
          .string();
  const int status =
      std::system((std::string(SIPLINE_CLI) + " " + args + " >/dev/null 2>" + out).c_str());
  if (err) {
    std::ifstream f(out);
    std::stringstream s;
    s << f.rdbuf();
    *err = s.str();
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(SimulateScene, EveryExampleCompilesInMujoco) {
  for (const char* name : {"kick.yaml", "squat.yaml", "step.yaml", "lean_reach.yaml",
                           "reach_around.yaml", "kick_selfcollide.yaml"}) {
    const sip::Problem problem = sip::Problem::load(example(name));
    sim::SceneGeoms geoms;
    sim::MjcfOptions o;
    o.kp = Eigen::VectorXd::Constant(problem.numJoints(), 100.0);
    o.kd = Eigen::VectorXd::Constant(problem.numJoints(), 1.0);
    const std::string text = sim::problemMjcf(problem, o, &geoms);
    const sim::MujocoModel mj = sim::MujocoModel::compile(text, name);
    EXPECT_EQ(mj.model()->nu, problem.numJoints()) << name;
    if (sim::hasFreeBase(problem)) {
      EXPECT_EQ(mj.model()->nv, problem.numJoints() + 6) << name;  // the free joint
      EXPECT_FALSE(geoms.floor.empty()) << name;
      for (const auto& c : geoms.contacts) EXPECT_GE(mj.id(mjOBJ_GEOM, c.geom), 0) << c.geom;
    } else {
      EXPECT_EQ(mj.model()->nv, problem.numJoints()) << name;
    }
  }
  // The obstacles of reach_around are world geoms.
  const sip::Problem around = sip::Problem::load(example("reach_around.yaml"));
  const std::string text = sim::problemMjcf(around, {});
  for (const auto& o : around.spec().collisions.obstacles)
    EXPECT_NE(text.find("obstacle:" + o.name), std::string::npos) << o.name;
}

// The contact settings reach MuJoCo: condim 3 (sliding friction only) by default, condim 4 with
// the torsional friction given; impratio and the no-slip iterations in <option>.
// A problem on a free base (robot.free_base): its six coordinates are MuJoCo's free joint on the
// base link's body, with no actuator; every other joint has one; the soles stand on the floor.
TEST(SimulateScene, AFreeBasesCoordinatesAreTheFreeJointWithoutActuators) {
  const sip::Problem problem = sip::Problem::load(SIPLINE_SIP_DATA "/free_base_squat.yaml");
  ASSERT_TRUE(problem.freeBase());
  sim::SceneGeoms geoms;
  sim::MjcfOptions o;
  o.kp = Eigen::VectorXd::Constant(problem.numJoints(), 100.0);
  o.kd = Eigen::VectorXd::Constant(problem.numJoints(), 1.0);
  const std::string text = sim::problemMjcf(problem, o, &geoms);
  const sim::MujocoModel mj = sim::MujocoModel::compile(text, "free_base_squat.yaml");
  const mjModel* m = mj.model();
  EXPECT_EQ(m->nv, problem.numJoints());      // 6 free-joint dofs + the robot's joints
  EXPECT_EQ(m->nu, problem.numJoints() - 6);  // no actuator on the base
  const int root = mj.id(mjOBJ_JOINT, "root");
  EXPECT_EQ(m->jnt_type[root], mjJNT_FREE);
  EXPECT_EQ(m->jnt_bodyid[root], mj.id(mjOBJ_BODY, "BODY"));
  EXPECT_EQ(mj_name2id(m, mjOBJ_ACTUATOR, "base_x"), -1);
  EXPECT_EQ(mj_name2id(m, mjOBJ_BODY, "base_x_link"), -1);  // the six links are the free joint
  EXPECT_FALSE(geoms.floor.empty());
  ASSERT_EQ(geoms.contacts.size(), 2u);
  for (const auto& c : geoms.contacts) EXPECT_GE(mj.id(mjOBJ_GEOM, c.geom), 0) << c.geom;
}

TEST(SimulateScene, TheContactSettingsReachMujoco) {
  const sip::Problem problem = sip::Problem::load(example("step.yaml"));
  sim::SceneGeoms geoms;
  const sim::MujocoModel plain =
      sim::MujocoModel::compile(sim::problemMjcf(problem, {}, &geoms), "step");
  const int g = plain.id(mjOBJ_GEOM, geoms.contacts[0].geom);
  EXPECT_EQ(plain.model()->geom_condim[g], 3);
  EXPECT_EQ(plain.model()->opt.impratio, 1.0);
  EXPECT_EQ(plain.model()->opt.noslip_iterations, 0);
  EXPECT_EQ(plain.model()->geom_solref[2 * g], 0.005);    // time constant [s]
  EXPECT_EQ(plain.model()->geom_solref[2 * g + 1], 1.0);  // damping ratio: critical
  sim::MjcfOptions o;
  o.contact_dampratio = 2.0;
  o.torsional_friction = 0.03;
  o.impratio = 10.0;
  o.noslip_iterations = 5;
  const sim::MujocoModel set = sim::MujocoModel::compile(sim::problemMjcf(problem, o), "step");
  for (const auto& c : geoms.contacts) {
    const int k = set.id(mjOBJ_GEOM, c.geom);
    EXPECT_EQ(set.model()->geom_condim[k], 4) << c.geom;
    EXPECT_EQ(set.model()->geom_friction[3 * k + 1], 0.03) << c.geom;
    EXPECT_EQ(set.model()->geom_solref[2 * k + 1], 2.0) << c.geom;
  }
  EXPECT_EQ(set.model()->geom_condim[set.id(mjOBJ_GEOM, geoms.floor)], 4);
  EXPECT_EQ(set.model()->opt.impratio, 10.0);
  EXPECT_EQ(set.model()->opt.noslip_iterations, 5);
  o.impratio = 0.5;
  EXPECT_THROW(sim::problemMjcf(problem, o), std::invalid_argument);
}

// The moment about the normal a rigid rectangular sole can take by friction: mu fz times the
// largest mean distance of a pressure distribution averaging to the CoP from its points.
TEST(Simulate, TorsionBoundOfARigidSole) {
  const std::array<double, 4> square{-0.1, 0.1, -0.1, 0.1};
  EXPECT_NEAR(sim::torsionBound(square, 0.5, 100.0, 0.0, 0.0), 0.5 * 100.0 * 0.1 * std::sqrt(2.0),
              1e-12);
  EXPECT_NEAR(sim::torsionBound(square, 0.5, 100.0, 0.1, 0.1), 0.0, 1e-12);  // all on a corner
  // On an edge's midpoint: half the load on each of its corners, 0.1 m away.
  EXPECT_NEAR(sim::torsionBound(square, 0.5, 100.0, 0.1, 0.0), 0.5 * 100.0 * 0.1, 1e-12);
  // A rectangle off its frame's origin: the bound moves with it.
  const std::array<double, 4> sole{-0.08, 0.12, -0.06, 0.06};
  EXPECT_NEAR(sim::torsionBound(sole, 0.7, 500.0, 0.02, 0.0), 0.7 * 500.0 * std::hypot(0.1, 0.06),
              1e-12);
  EXPECT_TRUE(std::isnan(sim::torsionBound(sole, 0.7, 500.0, 0.13, 0.0)));  // CoP outside
}

TEST(SimulateScene, TheKickStandsOnItsSoleOnTheGround) {
  const sip::Problem problem = sip::Problem::load(example("kick.yaml"));
  sim::SceneGeoms geoms;
  const sim::MujocoModel mj =
      sim::MujocoModel::compile(sim::problemMjcf(problem, {}, &geoms), "kick");
  ASSERT_EQ(geoms.contacts.size(), 1u);
  EXPECT_EQ(geoms.contacts[0].name, "r_sole");
  // At the start posture the sole box's bottom face is on the floor: its lowest point at z = 0.
  mjData* d = mj.data();
  mj_forward(mj.model(), d);
  const int g = mj.id(mjOBJ_GEOM, geoms.contacts[0].geom);
  const double* size = mj.model()->geom_size + 3 * g;
  const double* xmat = d->geom_xmat + 9 * g;
  const double zc = d->geom_xpos[3 * g + 2];
  const double lowest =
      zc - std::abs(xmat[6]) * size[0] - std::abs(xmat[7]) * size[1] - std::abs(xmat[8]) * size[2];
  EXPECT_NEAR(lowest, 0.0, 1e-12);
}

TEST(Simulate, TheFixedBaseSwingFollowsItsPlanFromItsFeedforwardTorques) {
  sim::SimulateOptions o;
  o.dir = swingPlan().string();
  o.kp = 0.0;  // the planned torques alone: MuJoCo integrates sipline's inverse dynamics
  o.kd = 0.0;
  o.settle = 0.0;
  o.duration = 1.0;  // the swing is unstable open loop: its first second
  int calls = 0, last = -1;
  const sim::SimulateResult r = sim::simulate(o, [&](int step, int steps) {
    ++calls;
    last = step;
    EXPECT_GT(steps, 0);
  });
  EXPECT_FALSE(r.free_base);
  EXPECT_GT(calls, 1);
  EXPECT_EQ(last, r.steps);
  EXPECT_LE(r.timestep, 1e-3);
  EXPECT_NEAR(r.duration, 1.0, r.timestep);
  // Open loop: only the integrator's error (1 ms steps; measured 1.2e-4 rad).
  EXPECT_LT(r.max_tracking_error, 1e-3) << r.verdict;
  // With the PD, over the whole swing.
  o.kp = 2000.0, o.kd = 100.0;
  o.duration = std::numeric_limits<double>::quiet_NaN();
  o.out = (swingPlan() / "sim_pd").string();
  const sim::SimulateResult pd = sim::simulate(o);
  EXPECT_NEAR(pd.duration, pd.plan_duration, 1e-12);
  EXPECT_LT(pd.max_tracking_error, 1e-3) << pd.verdict;
  // The files.
  std::ifstream csv(pd.csv);
  std::string head;
  std::getline(csv, head);
  EXPECT_EQ(head.rfind("t,q:joint1,q:joint2,v:joint1", 0), 0u) << head;
  int lines = 0;
  for (std::string line; std::getline(csv, line);) ++lines;
  EXPECT_EQ(lines, pd.steps + 1);
  const nlohmann::json m = nlohmann::json::parse(std::ifstream(pd.metrics));
  EXPECT_EQ(m["steps"], pd.steps);
  EXPECT_DOUBLE_EQ(m["tracking"]["max"].get<double>(), pd.max_tracking_error);
  EXPECT_EQ(m["fell"], false);
  EXPECT_EQ(m["gains"]["joint1"]["kp"], 2000.0);
}

TEST(Simulate, PartOfThePlanAndTheMjcf) {
  sim::SimulateOptions o;
  o.dir = swingPlan().string();
  o.out = (swingPlan() / "sim_part").string();
  o.duration = 0.25;
  const sim::SimulateResult r = sim::simulate(o);
  EXPECT_NEAR(r.duration, 0.25, r.timestep);
  const std::string path = sim::writeMjcf(o);
  EXPECT_EQ(fs::path(path).filename(), "scene.xml");
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  const sim::MujocoModel scene = sim::MujocoModel::compile(s.str(), path);
  // The replay's contact settings by default: MuJoCo's no-slip post-solver on (10 passes).
  EXPECT_EQ(scene.model()->opt.noslip_iterations, 10);
  o.noslip_iterations = 0;
  std::ifstream g(sim::writeMjcf(o));
  std::stringstream t;
  t << g.rdbuf();
  EXPECT_EQ(sim::MujocoModel::compile(t.str(), path).model()->opt.noslip_iterations, 0);
}

TEST(Simulate, BadInputIsNamed) {
  auto message = [](const sim::SimulateOptions& o) {
    try {
      sim::simulate(o);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  sim::SimulateOptions o;
  o.dir = freshDir("empty").string();
  EXPECT_NE(message(o).find("no plan here"), std::string::npos) << message(o);
  o.dir = swingPlan().string();
  o.kp = std::numeric_limits<double>::infinity();
  EXPECT_NE(message(o).find("--kp"), std::string::npos) << message(o);
  o.kp = 100.0;
  o.kd = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(message(o).find("--kd"), std::string::npos) << message(o);
  o.kd = -1.0;
  EXPECT_NE(message(o).find("--kd"), std::string::npos) << message(o);
  o.kd = 1.0;
  o.duration = 100.0;
  EXPECT_NE(message(o).find("--duration: 100 s is beyond the plan"), std::string::npos)
      << message(o);
  o.duration = std::numeric_limits<double>::quiet_NaN();
  o.contact_timeconst = 1e-3;  // below two steps
  EXPECT_NE(message(o).find("--contact-timeconst"), std::string::npos) << message(o);
  o.contact_timeconst = 0.005;
  o.contact_dampratio = 0.0;
  EXPECT_NE(message(o).find("--contact-dampratio"), std::string::npos) << message(o);
  o.contact_dampratio = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(message(o).find("--contact-dampratio"), std::string::npos) << message(o);
  o.contact_dampratio = 1.0;
  o.impratio = 0.5;  // MuJoCo's friction impedance ratio is >= 1
  EXPECT_NE(message(o).find("--impratio"), std::string::npos) << message(o);
  o.impratio = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(message(o).find("--impratio"), std::string::npos) << message(o);
  o.impratio = 1.0;
  o.noslip_iterations = -1;
  EXPECT_NE(message(o).find("--noslip-iterations"), std::string::npos) << message(o);
  o.noslip_iterations = 0;
  o.torsional_friction = -0.01;
  EXPECT_NE(message(o).find("--torsional-friction"), std::string::npos) << message(o);
  o.torsional_friction = std::numeric_limits<double>::infinity();
  EXPECT_NE(message(o).find("--torsional-friction"), std::string::npos) << message(o);
}

// A plan whose robot MuJoCo does not compile (a massless link on a moving joint, which sipline's
// dynamics take): simulate names the link, and so does the CLI (exit 4).
TEST(Simulate, ARobotMujocoDoesNotCompileIsNamedByItsLink) {
  const fs::path d = freshDir("ghost");
  std::ifstream in(std::string(SIPLINE_MODELS_DIR) + "/planar_2link.urdf");
  std::stringstream text;
  text << in.rdbuf();
  std::string urdf = text.str();
  const std::size_t end = urdf.rfind("</robot>");
  ASSERT_NE(end, std::string::npos);
  urdf.insert(end, R"(  <link name="ghost_link"/>
  <joint name="ghost" type="revolute"><parent link="link2"/><child link="ghost_link"/>
    <origin xyz="0.1 0 0"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="10" velocity="1"/></joint>
)");
  std::ofstream(d / "ghost.urdf") << urdf;
  std::ifstream yin(std::string(SIPLINE_SIP_DATA) + "/planar_swing.yaml");
  std::stringstream ytext;
  ytext << yin.rdbuf();
  std::string yaml = ytext.str();
  const std::string from = "../../../models/planar_2link.urdf";
  const std::size_t at = yaml.find(from);
  ASSERT_NE(at, std::string::npos);
  yaml.replace(at, from.size(), (d / "ghost.urdf").string());
  std::ofstream(d / "ghost.yaml") << yaml;
  const sip::Problem problem = sip::Problem::load((d / "ghost.yaml").string());
  sip::PlanOptions po = problem.spec().plan;
  po.alm.progress = sip::AlmOptions::Progress::quiet;
  po.alm.threads = 2;
  po.certify = false;
  const sip::PlanResult r = sip::plan(problem, po);
  sip::writeSolution((d / "solution.json").string(), problem, r, po);
  sim::SimulateOptions o;
  o.dir = d.string();
  try {
    sim::simulate(o);
    FAIL() << "simulated";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("ghost_link"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("does not compile in MuJoCo"), std::string::npos)
        << e.what();
  }
  std::string err;
  EXPECT_EQ(run("simulate " + d.string() + " --progress quiet", &err), 4);
  EXPECT_NE(err.find("ghost_link"), std::string::npos) << err;
}

TEST(SimulateCli, BadInputExitsWith4AndAPlacedMessage) {
  std::string err;
  EXPECT_EQ(run("simulate " + freshDir("cli_empty").string(), &err), 4);
  EXPECT_NE(err.find("no plan here"), std::string::npos) << err;
  EXPECT_EQ(run("simulate " + swingPlan().string() + " --kp nan", &err), 4);
  EXPECT_NE(err.find("--kp"), std::string::npos) << err;
  EXPECT_EQ(run("simulate " + swingPlan().string() + " --duration 1e9", &err), 4);
  EXPECT_NE(err.find("--duration"), std::string::npos) << err;
  EXPECT_EQ(run("simulate " + swingPlan().string() + " --kd -1", &err), 4);
  EXPECT_NE(err.find("--kd: expected a finite gain >= 0"), std::string::npos) << err;
  EXPECT_EQ(run("simulate " + swingPlan().string() + " --impratio inf", &err), 4);
  EXPECT_NE(err.find("--impratio"), std::string::npos) << err;
  EXPECT_EQ(run("simulate " + swingPlan().string() + " --progress quiet --out " +
                (swingPlan() / "sim_cli").string()),
            0);
  EXPECT_TRUE(fs::exists(swingPlan() / "sim_cli" / "metrics.json"));
}

#ifdef SIPLINE_HAS_VIEWER
TEST(SimulateCli, TheViewOverlaysTheSimulatedRobot) {
  const fs::path dir = freshDir("view");
  fs::copy(swingPlan() / "solution.json", dir / "solution.json");
  fs::copy(swingPlan() / "certificate.json", dir / "certificate.json");
  std::string err;
  ASSERT_EQ(run("simulate " + dir.string() + " --progress quiet", &err), 0) << err;
  ASSERT_EQ(run("view " + dir.string(), &err), 0) << err;
  std::ifstream f(dir / "view.html");
  std::stringstream s;
  s << f.rdbuf();
  const std::string page = s.str();
  EXPECT_NE(page.find("\"simulation\""), std::string::npos);
  EXPECT_NE(page.find("orange: the robot as MuJoCo moved it"), std::string::npos);
  // A sim.csv of another robot is refused, naming the file and the missing joint column.
  std::ofstream(dir / "sim" / "sim.csv") << "t,q:elbow\n0,0\n0.001,0\n";
  EXPECT_EQ(run("view " + dir.string(), &err), 4);
  EXPECT_NE(err.find("sim.csv: line 1: no column 'q:joint1'"), std::string::npos) << err;
  // One without the base's placement (an older simulate's) too: run it again.
  std::ofstream(dir / "sim" / "sim.csv") << "t,q:joint1,q:joint2\n0,0,0\n0.001,0,0\n";
  EXPECT_EQ(run("view " + dir.string(), &err), 4);
  EXPECT_NE(err.find("no base placement"), std::string::npos) << err;
}
#endif

}  // namespace
