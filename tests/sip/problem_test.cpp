// sip::Problem (sip/problem.hpp): the decision-vector layout, the rows, the hash, and the errors
// of names resolved against the URDF (each naming the problem file, line and key).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "test_support.hpp"

namespace sipline::sip {
namespace {

using test::dataProblem;
using test::dataSpec;
using ::testing::HasSubstr;
using ::testing::Not;

// robot.root may name a robot.frames entry (a sole frame on an ankle link): the model is the one
// rooted at the link, every frame placed relative to the root frame; torques and the ground
// wrench at the sole agree with the ankle-rooted model's (the sole is not rotated: the same
// gravity). A frame on a rotated frame (l_toe on l_sole) composes both placements.
TEST(Problem, RootMayNameADeclaredFrame) {
  const ProblemSpec ankle = dataSpec("ankle_biped_step.yaml");  // root: r_ankle
  for (const std::string root : {"r_sole", "l_toe"}) {
    ProblemSpec spec = ankle;
    spec.robot.root_link = root;
    if (root == "l_toe") spec.constraints.contact.enabled = false;  // r_sole is off the root
    const Problem a(ankle), b(spec);
    EXPECT_EQ(b.model().rootLink(), root);
    ASSERT_EQ(a.numJoints(), b.numJoints());
    const Eigen::VectorXd q = a.startPosture();
    const Eigen::VectorXd v = Eigen::VectorXd::LinSpaced(q.size(), -0.7, 0.9);
    const Eigen::VectorXd acc = Eigen::VectorXd::LinSpaced(q.size(), 1.3, -0.4);
    Data<double> da(a.model()), db(b.model());
    forwardKinematics(a.model(), da, q, v);
    forwardKinematics(b.model(), db, q, v);
    updateFramePlacements(a.model(), da);
    updateFramePlacements(b.model(), db);
    const auto in = [](const Problem& p, const Data<double>& d, const std::string& f) {
      return d.frame_placements[static_cast<std::size_t>(p.model().frameIndex(f))];
    };
    const Placement<double> root_in_a = in(a, da, root);
    for (const std::string f : {"r_sole", "l_sole", "l_toe", "pelvis", "l_ankle"}) {
      const Placement<double> expected = relativePlacement(root_in_a, in(a, da, f));
      const Placement<double> got = in(b, db, f);
      EXPECT_LE((got.translation - expected.translation).cwiseAbs().maxCoeff(), 1e-14) << f;
      EXPECT_LE((got.rotation - expected.rotation).cwiseAbs().maxCoeff(), 1e-14) << f;
    }
    if (root == "r_sole") {
      const Eigen::VectorXd ta = rnea(a.model(), da, q, v, acc);
      const Eigen::VectorXd tb = rnea(b.model(), db, q, v, acc);
      EXPECT_LE((ta - tb).cwiseAbs().maxCoeff(), 1e-10 * (1.0 + ta.cwiseAbs().maxCoeff()));
    }
  }
  // Names that cannot be a URDF link, and a frame on an unknown parent, are refused naming them.
  ProblemSpec bad = ankle;
  bad.robot.frames.push_back(
      {"x\"y", "r_ankle", Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), {}, {}});
  bad.robot.root_link = "x\"y";
  try {
    (void)Problem(bad);
    ADD_FAILURE() << "a root frame named x\"y was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("its name 'x\"y' must be letters, digits"));
  }
}

TEST(Problem, KickLayoutFollowsTheRestConditions) {
  const Problem p = dataProblem("kick_continuous.yaml");
  const int n = 30, m = 14;
  ASSERT_EQ(p.numJoints(), n);
  ASSERT_EQ(p.numControlPoints(), m);
  EXPECT_EQ(p.numSpans(), 10);
  // Start and end fixed (start posture), interior columns 3..10 one block each, then T.
  EXPECT_EQ(p.numBlocks(), 9);
  EXPECT_EQ(p.numParameters(), 8 * n + 1);
  EXPECT_EQ(p.durationBlock(), 8);
  EXPECT_EQ(p.blockSizes().back(), 1);
  for (int c = 0; c < m; ++c)
    EXPECT_EQ(p.columnBlock(c), (c < 3 || c > 10) ? -1 : c - 3) << "column " << c;
  for (int b = 0; b < p.numBlocks(); ++b) EXPECT_EQ(p.blockOffset(b), b * n);
  // Span i uses columns i..i+4: its free blocks, sorted, T last.
  EXPECT_EQ(p.intervalBlocks(0), (std::vector<int>{0, 1, 8}));
  EXPECT_EQ(p.intervalBlocks(4), (std::vector<int>{1, 2, 3, 4, 5, 8}));
  EXPECT_EQ(p.intervalBlocks(9), (std::vector<int>{6, 7, 8}));
  // Intervals tile [0, 1] without gaps.
  double u = 0.0;
  for (int i = 0; i < p.numIntervals(); ++i) {
    const auto [ua, ub] = p.intervalParameter(i);
    EXPECT_EQ(ua, u);
    EXPECT_LT(ua, ub);
    u = ub;
  }
  EXPECT_EQ(u, 1.0);
  // The initial guess stands still in the start posture for duration.initial.
  const Eigen::VectorXd x0 = p.initialGuess();
  EXPECT_DOUBLE_EQ(p.duration(x0), 1.6);
  const Eigen::MatrixXd cp = p.controlPoints(x0);
  for (int c = 0; c < m; ++c) EXPECT_EQ(cp.col(c), p.startPosture()) << "column " << c;
  EXPECT_DOUBLE_EQ(p.startPosture()[p.model().jointIndex("RLEG_JOINT3")], 0.8);
  // Round trip X -> control points -> X.
  const Eigen::VectorXd x = test::wobbleMotion(p, 0.1, 1.2, 5u);
  EXPECT_EQ(p.decisionVector(p.controlPoints(x), p.duration(x)), x);
  // Bounds: URDF position limits on every control-point entry, T in its bounds.
  const Eigen::VectorXd lo = p.lowerBounds(), hi = p.upperBounds();
  EXPECT_EQ(lo[p.numParameters() - 1], 0.8);
  EXPECT_EQ(hi[p.numParameters() - 1], 3.0);
  for (int b = 0; b < p.durationBlock(); ++b) {
    EXPECT_EQ(lo.segment(p.blockOffset(b), n), p.model().lowerPositionLimits());
    EXPECT_EQ(hi.segment(p.blockOffset(b), n), p.model().upperPositionLimits());
  }
}

TEST(Problem, KickPaperHasThePapersParameterisation) {
  // examples/kick_paper.yaml: the kick with free start and end postures, rest conditions only:
  // columns 0-2 tied (one block), 3-10 one block each, 11-13 tied, then T: 30 x 10 + 1 = 301
  // variables (the paper's), and the same rows as examples/kick.yaml.
  const Problem p = Problem::load(test::examplePath("kick_paper.yaml"));
  const Problem kick = Problem::load(test::examplePath("kick.yaml"));
  EXPECT_EQ(p.numParameters(), 301);
  EXPECT_EQ(kick.numParameters(), 241);
  EXPECT_EQ(p.numBlocks(), 11);
  for (int c = 0; c < 14; ++c) {
    EXPECT_EQ(p.columnBlock(c), c < 3 ? 0 : (c > 10 ? 9 : c - 2)) << "column " << c;
  }
  ASSERT_EQ(p.rows().size(), kick.rows().size());
  for (std::size_t r = 0; r < p.rows().size(); ++r)
    EXPECT_EQ(p.rows()[r].name, kick.rows()[r].name);
  // Both ends start from kick.yaml's posture.
  EXPECT_EQ(p.controlPoints(p.initialGuess()), kick.controlPoints(kick.initialGuess()));
}

TEST(Problem, KickFastIsTheFreePostureKickWithTheHarderImpactAndTheLegsApart) {
  // examples/kick_fast.yaml: kick_paper.yaml's 301 variables, kick_selfcollide.yaml's rows
  // (kick.yaml's and the legs' clearance rows), the kicking sole at or above the ground, a
  // 0.5-2 s duration, and at mid-duration 1 m/s forward at the point x = 0, z = 0.02 m.
  const Problem p = Problem::load(test::examplePath("kick_fast.yaml"));
  const Problem selfcollide = Problem::load(test::examplePath("kick_selfcollide.yaml"));
  EXPECT_EQ(p.numParameters(), 301);
  EXPECT_EQ(p.minDuration(), 0.5);
  EXPECT_EQ(p.maxDuration(), 2.0);
  ASSERT_EQ(p.rows().size(), selfcollide.rows().size());
  for (std::size_t r = 0; r < p.rows().size(); ++r)
    EXPECT_EQ(p.rows()[r].name, selfcollide.rows()[r].name);
  const int z = test::rowIndex(p, "frame_box[l_sole].z");
  ASSERT_GE(z, 0);
  EXPECT_EQ(p.rows()[z].lo, 0.0);
  ASSERT_EQ(p.instantRows().size(), 3u);
  const auto& v = p.instantRows()[0];
  EXPECT_EQ(v.type, InstantType::velocity);
  EXPECT_EQ(v.component, 0);
  EXPECT_EQ(v.at, 0.5);
  EXPECT_EQ(v.target, 1.0);
  EXPECT_EQ(v.tolerance, 1e-3);
  for (int k = 1; k < 3; ++k) {
    const auto& q = p.instantRows()[k];
    EXPECT_EQ(q.type, InstantType::position);
    EXPECT_EQ(q.at, 0.5);
    EXPECT_EQ(q.tolerance, 0.005);
    EXPECT_EQ(q.target, q.component == 0 ? 0.0 : 0.02) << q.name;
    EXPECT_NE(q.component, 1) << "y is free";
  }
}

TEST(Problem, KickRows) {
  const Problem p = dataProblem("kick_continuous.yaml");
  // 30 torques, 2 torque changes, 3 joint powers, 6 contact rows and 12 of its sole's wrench
  // cone (torsion), 3 + 9 held-pose rows, 3 frame-box rows.
  EXPECT_EQ(p.rows().size(), 30u + 2 + 3 + 6 + 12 + 12 + 3);
  const int power = test::rowIndex(p, "joint_power[RLEG_JOINT3]");
  ASSERT_GE(power, 0);
  EXPECT_EQ(p.rows()[power].type, RowType::joint_power);
  EXPECT_EQ(p.rows()[power].hi, 800.0);
  EXPECT_EQ(p.rows()[power].lo, -800.0);
  const int r = test::rowIndex(p, "torque_change[RLEG_JOINT4]");
  ASSERT_GE(r, 0);
  EXPECT_EQ(p.rows()[r].hi, 600.0);
  EXPECT_EQ(p.rows()[r].lo, -600.0);
  const int tau = test::rowIndex(p, "torque[LLEG_JOINT3]");
  ASSERT_GE(tau, 0);
  EXPECT_GT(p.rows()[tau].hi, 0.0);
  EXPECT_DOUBLE_EQ(p.rows()[tau].scale, 1.0 / p.rows()[tau].hi);
  const int nf = test::rowIndex(p, "normal_force");
  ASSERT_GE(nf, 0);
  EXPECT_EQ(p.rows()[nf].lo, 50.0);
  const int hx = test::rowIndex(p, "hold_position[r_hand].x");
  ASSERT_GE(hx, 0);
  EXPECT_EQ(p.rows()[hx].hi, 0.005);
  EXPECT_TRUE(p.needsTorqueDerivative());
  EXPECT_EQ(p.objectiveJoints().size(), 30u);
  EXPECT_TRUE(p.instantRows().empty());
  EXPECT_FALSE(p.rowFrames().empty());
}

TEST(Problem, FixedEndPostureAndFreeEndBlock) {
  const Problem swing = dataProblem("planar_swing.yaml");
  EXPECT_EQ(swing.numBlocks(), 3);  // columns 3 and 4, then T
  EXPECT_EQ(swing.endPosture(), Eigen::Vector2d(0.3, 0.6));
  const Eigen::MatrixXd cp = swing.controlPoints(swing.initialGuess());
  for (int c = 0; c < 3; ++c) EXPECT_EQ(cp.col(c), swing.startPosture());
  for (int c = 5; c < 8; ++c) EXPECT_EQ(cp.col(c), swing.endPosture());
  // A fixed column cannot be changed through the decision vector.
  Eigen::MatrixXd moved = cp;
  moved(0, 7) += 0.1;
  EXPECT_THROW(swing.decisionVector(moved, 1.0), std::invalid_argument);
  moved = cp;
  moved(1, 0) += 0.1;
  EXPECT_THROW(swing.decisionVector(moved, 1.0), std::invalid_argument);
  EXPECT_THROW(swing.decisionVector(cp.leftCols(7), 1.0), std::invalid_argument);

  const Problem reach = dataProblem("planar_reach.yaml");
  EXPECT_EQ(reach.numBlocks(), 4);  // columns 3, 4, the end block (5-7), then T
  for (int c = 5; c < 8; ++c) EXPECT_EQ(reach.columnBlock(c), 2);
  EXPECT_EQ(reach.intervalBlocks(3), (std::vector<int>{0, 1, 2, 3}));
  ASSERT_EQ(reach.instantRows().size(), 2u);
  EXPECT_EQ(reach.instantRows()[0].name, "position[tip].x");
  EXPECT_EQ(reach.instantRows()[1].name, "position[tip].z");
  EXPECT_DOUBLE_EQ(reach.instantRows()[0].at, 1.0);

  ProblemSpec free_start = dataSpec("planar_reach.yaml");
  free_start.boundary.fix_start_posture = false;
  free_start.boundary.end_at_start_posture = true;
  const Problem tied(free_start);
  EXPECT_EQ(tied.numBlocks(), 4);  // start block (also the end's), columns 3, 4, T
  for (int c : {0, 1, 2, 5, 6, 7}) EXPECT_EQ(tied.columnBlock(c), 0) << "column " << c;
}

TEST(Problem, SubdivisionsSplitSpans) {
  ProblemSpec spec = dataSpec("planar_swing.yaml");
  spec.evaluation.subdivisions = 3;
  const Problem p(spec);
  EXPECT_EQ(p.numIntervals(), 12);
  for (int i = 0; i < 12; ++i) {
    EXPECT_EQ(p.intervalSpan(i), i / 3);
    EXPECT_EQ(p.intervalBlocks(i), p.intervalBlocks(3 * (i / 3)));
  }
  EXPECT_EQ(p.intervalParameter(2).second, p.intervalParameter(3).first);
  EXPECT_EQ(p.intervalParameter(11).second, 1.0);
}

TEST(Problem, HashCoversTextAndUrdf) {
  // Same problem text, different URDF content: different hash (a solution must not certify
  // against a changed robot). Same text and URDF: same hash.
  const std::string dir = ::testing::TempDir() + "sip_problem_hash";
  std::filesystem::create_directories(dir + "/a");
  std::filesystem::create_directories(dir + "/b");
  std::ifstream in(std::string(SIPLINE_SIP_TEST_MODELS) + "/planar_2link.urdf");
  std::stringstream urdf;
  urdf << in.rdbuf();
  std::string heavier = urdf.str();
  const auto at = heavier.find("<mass value=\"2.0\"/>");
  ASSERT_NE(at, std::string::npos);
  heavier.replace(at, 19, "<mass value=\"2.5\"/>");
  std::ofstream(dir + "/a/robot.urdf") << urdf.str();
  std::ofstream(dir + "/b/robot.urdf") << heavier;
  const std::string text =
      "robot: {urdf: robot.urdf, root: base}\nboundary: {start_posture: {joint1: 0.5}}\n";
  const Problem a(parseProblem(text, "p.yaml", dir + "/a"));
  const Problem a2(parseProblem(text, "q.yaml", dir + "/a"));
  const Problem b(parseProblem(text, "p.yaml", dir + "/b"));
  const Problem c(parseProblem(text + "# a comment\n", "p.yaml", dir + "/a"));
  EXPECT_FALSE(a.hash().empty());
  EXPECT_EQ(a.hash(), a2.hash());
  EXPECT_NE(a.hash(), b.hash());
  EXPECT_NE(a.hash(), c.hash());
}

// The error message of resolving `yaml` (planar arm unless the text names another robot).
std::string problemError(const std::string& yaml) {
  try {
    Problem(parseProblem(yaml, "bad.yaml", SIPLINE_SIP_TEST_MODELS));
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

const char* kPlanar = "robot:\n  urdf: planar_2link.urdf\n  root: base\n";

TEST(Problem, UnknownNamesNameTheFileLineAndKey) {
  {
    const std::string e = problemError(std::string(kPlanar) +
                                       "boundary:\n  start_posture: {joint1: 0.1, elbow: 0.2}\n");
    EXPECT_THAT(e, HasSubstr("bad.yaml:5:"));
    EXPECT_THAT(e, HasSubstr("boundary.start_posture.elbow"));
    EXPECT_THAT(e, HasSubstr("unknown joint 'elbow'"));
  }
  {
    const std::string e =
        problemError(std::string(kPlanar) + "boundary:\n  end_posture: {wrist: 0.2}\n");
    EXPECT_THAT(e, HasSubstr("boundary.end_posture.wrist"));
    EXPECT_THAT(e, HasSubstr("unknown joint 'wrist'"));
  }
  {
    const std::string e =
        problemError(std::string(kPlanar) + "constraints:\n  hold_pose:\n    - frame: hand\n");
    EXPECT_THAT(e, HasSubstr("bad.yaml:6:"));
    EXPECT_THAT(e, HasSubstr("hold_pose[0].frame"));
    EXPECT_THAT(e, HasSubstr("unknown frame 'hand'"));
  }
  {
    const std::string e = problemError(
        std::string(kPlanar) + "constraints:\n  frame_box: [{frame: toe, max: [1, 1, 1]}]\n");
    EXPECT_THAT(e, HasSubstr("frame_box[0].frame"));
    EXPECT_THAT(e, HasSubstr("'toe'"));
  }
  {
    const std::string e =
        problemError(std::string(kPlanar) +
                     "constraints:\n  at_instants: [{frame: nose, velocity: [0, 0, 0]}]\n");
    EXPECT_THAT(e, HasSubstr("at_instants[0].frame"));
    EXPECT_THAT(e, HasSubstr("'nose'"));
  }
  {
    const std::string e =
        problemError(std::string(kPlanar) + "constraints:\n  torque_limits: {limits: {knee: 3}}\n");
    EXPECT_THAT(e, HasSubstr("constraints.torque_limits.limits.knee"));
    EXPECT_THAT(e, HasSubstr("bad.yaml:5:"));
  }
  {
    const std::string e = problemError(
        std::string(kPlanar) + "constraints:\n  torque_change: {joints: [joint1, hip], max: 5}\n");
    EXPECT_THAT(e, HasSubstr("constraints.torque_change"));
    EXPECT_THAT(e, HasSubstr("unknown joint 'hip'"));
  }
  {
    const std::string e = problemError(
        std::string(kPlanar) + "constraints:\n  power_limits: {joints: [joint1, hip], max: 5}\n");
    EXPECT_THAT(e, HasSubstr("constraints.power_limits"));
    EXPECT_THAT(e, HasSubstr("unknown joint 'hip'"));
  }
  {
    const std::string e =
        problemError(std::string(kPlanar) + "constraints:\n  power_limits: {max: -5}\n");
    EXPECT_THAT(e, HasSubstr("constraints.power_limits.max"));
  }
  {
    const std::string e = problemError(std::string(kPlanar) + "objective: {joints: [shoulder]}\n");
    EXPECT_THAT(e, HasSubstr("objective.joints"));
    EXPECT_THAT(e, HasSubstr("unknown joint 'shoulder'"));
  }
  {
    const std::string e =
        problemError(std::string(kPlanar) + "constraints:\n  contact: {frame: tip}\n");
    EXPECT_THAT(e, HasSubstr("constraints.contact.frame"));
    EXPECT_THAT(e, HasSubstr("must be on the root"));
  }
}

TEST(Problem, RobotErrorsNameTheRobotKey) {
  {
    const std::string e = problemError("robot:\n  urdf: planar_2link.urdf\n  root: shoulder\n");
    EXPECT_THAT(e, HasSubstr("bad.yaml:3:"));
    EXPECT_THAT(e, HasSubstr("robot.root"));
    EXPECT_THAT(e, HasSubstr("shoulder"));
  }
  {
    // A missing file is the fault of robot.urdf (line 2), not of the root link (line 3).
    const std::string e = problemError("robot:\n  urdf: no_such_robot.urdf\n  root: base\n");
    EXPECT_THAT(e, HasSubstr("bad.yaml:2:"));
    EXPECT_THAT(e, HasSubstr("robot.urdf"));
    EXPECT_THAT(e, Not(HasSubstr("robot.root")));
    EXPECT_THAT(e, HasSubstr("no_such_robot.urdf"));
  }
  {
    // An unsupported joint type: the file's fault, whatever the root.
    const std::string dir = ::testing::TempDir() + "sip_problem_planar_urdf";
    std::filesystem::create_directories(dir);
    std::ofstream(dir + "/planar.urdf")
        << "<robot name=\"r\">\n  <link name=\"base\"/>\n  <link name=\"arm\"/>\n"
           "  <joint name=\"slide\" type=\"planar\">\n    <parent link=\"base\"/>\n"
           "    <child link=\"arm\"/>\n  </joint>\n</robot>\n";
    try {
      Problem(parseProblem("robot:\n  root: base\n  urdf: planar.urdf\n", "bad.yaml", dir));
      ADD_FAILURE() << "a planar joint was accepted";
    } catch (const std::invalid_argument& ex) {
      const std::string m = ex.what();
      EXPECT_THAT(m, HasSubstr("bad.yaml:3:"));
      EXPECT_THAT(m, HasSubstr("robot.urdf"));
      EXPECT_THAT(m, HasSubstr("planar joints are not supported"));
    }
  }
  {
    const std::string dir = ::testing::TempDir() + "sip_problem_bad_urdf";
    std::filesystem::create_directories(dir);
    std::ofstream(dir + "/broken.urdf") << "<robot name=\"r\">\n  <link name=\"base\">\n</robot>\n";
    try {
      Problem(parseProblem("robot: {urdf: broken.urdf, root: base}\n", "bad.yaml", dir));
      ADD_FAILURE() << "a malformed URDF was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_THAT(std::string(e.what()), HasSubstr("bad.yaml:1:"));
      EXPECT_THAT(std::string(e.what()), HasSubstr("broken.urdf"));
    }
  }
}

// planar_2link.urdf with `from` replaced by `to`, written to the test's folder as NAME.urdf;
// returns the folder.
std::string editedPlanarUrdf(const std::string& name, const std::string& from,
                             const std::string& to) {
  std::ifstream in(std::string(SIPLINE_SIP_TEST_MODELS) + "/planar_2link.urdf");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  const std::string dir = ::testing::TempDir() + "sip_problem_overflow";
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/" + name + ".urdf") << text;
  return dir;
}

std::string errorIn(const std::string& dir, const std::string& yaml) {
  try {
    Problem(parseProblem(yaml, "bad.yaml", dir));
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

// URDF numbers whose products overflow the dynamics (a 1e200 kg link, an origin of 1e300 m) and
// postures of 1e100 rad on a continuous joint made the Taylor models NaN on every interval, an
// error that named nothing ("TaylorModel: NaN operand"). They are refused at load: the URDF's at
// robot.urdf naming the link or joint and its field, a posture at its own key, each with its range.
TEST(Problem, OverflowingUrdfValuesAndPosturesAreRefusedAtLoad) {
  struct Case {
    const char* name;
    const char* from;
    const char* to;
    std::vector<std::string> parts;
  };
  const Case cases[] = {
      {"mass",
       "<mass value=\"2.0\"/>",
       "<mass value=\"1e200\"/>",
       {"link 'link1'", "'mass'", "1e+200", "[0, 1e+06] kg"}},
      {"inertia",
       "iyy=\"0.06\"",
       "iyy=\"1e300\"",
       {"link 'link1'", "'iyy'", "1e+300", "1e+12 kg m^2"}},
      {"com",
       "<origin xyz=\"0.3 0 0\" rpy=\"0 0 0\"/>",
       "<origin xyz=\"1e300 0 0\" rpy=\"0 0 0\"/>",
       {"link 'link1'", "<inertial> <origin> xyz (1e+300, 0, 0)", "1e+06 m"}},
      {"origin",
       "<origin xyz=\"0.6 0 0\" rpy=\"0 0 0\"/>",
       "<origin xyz=\"1e300 0 0\" rpy=\"0 0 0\"/>",
       {"joint 'joint2'", "<origin> xyz (1e+300, 0, 0)", "1e+06 m"}},
      {"limit",
       "lower=\"-3.14159\" upper=\"3.14159\" effort=\"100\"",
       "lower=\"-1e300\" upper=\"1e300\" effort=\"100\"",
       {"joint 'joint1'", "<limit> lower -1e+300 and upper 1e+300", "[-1e+06, 1e+06]"}},
      {"mimic",
       "<child link=\"link2\"/>",
       "<child link=\"link2\"/><mimic joint=\"joint1\" multiplier=\"1e300\"/>",
       {"joint 'joint2'", "mimic multiplier 1e+300", "at most 1e+06"}},
  };
  for (const Case& c : cases) {
    const std::string dir = editedPlanarUrdf(c.name, c.from, c.to);
    const std::string e =
        errorIn(dir, "robot:\n  urdf: " + std::string(c.name) + ".urdf\n  root: base\n");
    EXPECT_THAT(e, HasSubstr("bad.yaml:2:")) << c.name;
    EXPECT_THAT(e, HasSubstr("robot.urdf")) << c.name;
    for (const std::string& part : c.parts) EXPECT_THAT(e, HasSubstr(part)) << c.name;
    EXPECT_THAT(e, Not(HasSubstr("NaN"))) << c.name;
  }
  // At the bounds: accepted.
  const std::string ok =
      editedPlanarUrdf("heavy", "<mass value=\"2.0\"/>", "<mass value=\"1e6\"/>");
  EXPECT_EQ(errorIn(ok, "robot:\n  urdf: heavy.urdf\n  root: base\n"), "(no error)");
  // Postures on a continuous joint (no limits to hold them): start, end and guess.
  const std::string dir =
      editedPlanarUrdf("continuous", "<joint name=\"joint1\" type=\"revolute\">",
                       "<joint name=\"joint1\" type=\"continuous\">");
  const std::string robot = "robot:\n  urdf: continuous.urdf\n  root: base\n";
  const std::pair<std::string, std::string> postures[] = {
      {"boundary: {start_posture: {joint1: 1e100}}\n",
       "bad.yaml:4:36: key 'boundary.start_posture.joint1'"},
      {"boundary: {end_posture: {joint1: -1e100}}\n",
       "bad.yaml:4:34: key 'boundary.end_posture.joint1'"},
      {"initial_guess: {postures: [{at: 0.5, posture: {joint1: inf}}]}\n",
       "key 'initial_guess.postures[0].posture.joint1'"},
  };
  for (const auto& [yaml, place] : postures) {
    const std::string e = errorIn(dir, robot + yaml);
    EXPECT_THAT(e, HasSubstr(place));
    EXPECT_THAT(e, HasSubstr("a joint position is at most 1e+06 in magnitude (rad or m"));
  }
  EXPECT_EQ(errorIn(dir, robot + "boundary: {start_posture: {joint1: 1e6}}\n"), "(no error)");
}

TEST(Problem, PosturesOutsideTheLimitsAndInconsistentBoundaries) {
  EXPECT_THAT(problemError(std::string(kPlanar) + "boundary: {start_posture: {joint1: 4.0}}\n"),
              HasSubstr("outside its limits"));
  EXPECT_THAT(problemError(std::string(kPlanar) + "boundary: {end_posture: {joint2: -4.0}}\n"),
              HasSubstr("end posture of joint 'joint2'"));
  EXPECT_THAT(problemError(std::string(kPlanar) +
                           "boundary: {fix_start_posture: false, end_posture: {joint2: 1.0}}\n"),
              HasSubstr("boundary.end_posture"));
  EXPECT_THAT(problemError(std::string(kPlanar) + "spline: {order: 5, control_points: 5}\n"),
              HasSubstr("too few control points"));
}

}  // namespace
}  // namespace sipline::sip

namespace sipline::sip {
namespace {

// robot.frames: soles declared on a URDF that has only ankle links, used by the rows.
TEST(Problem, DeclaredFramesAreOnTheModelBeforeRowsResolveNames) {
  const Problem p = dataProblem("ankle_biped_step.yaml");
  const Model& model = p.model();
  ASSERT_TRUE(model.hasFrame("r_sole"));
  ASSERT_TRUE(model.hasFrame("l_toe"));
  EXPECT_EQ(model.frame(model.frameIndex("r_sole")).body, 0);  // on the root (support) link
  EXPECT_EQ(model.frame(model.frameIndex("l_toe")).parent, "l_sole");
  EXPECT_EQ(model.frame(model.frameIndex("l_toe")).body,
            model.frame(model.frameIndex("l_ankle")).body);
  EXPECT_GE(test::rowIndex(p, "zmp_y_max"), 0);
  EXPECT_GE(test::rowIndex(p, "frame_box[l_toe].z"), 0);
  ASSERT_EQ(p.instantRows().size(), 1u);
  EXPECT_EQ(p.instantRows()[0].frame, model.frameIndex("l_sole"));
  // The sole placement of the contact rows is the declared one: r_ankle is the root frame.
  const Placement<double> sole =
      placementFromXyzRpy(Eigen::Vector3d(0.03, 0.0, -0.08), Eigen::Vector3d::Zero());
  EXPECT_EQ(p.solePlacement().translation, sole.translation);
  EXPECT_EQ(p.solePlacement().rotation, sole.rotation);
}

TEST(Problem, DeclaredFrameErrorsNameTheFileLineAndKey) {
  const std::string head =
      "robot:\n  urdf: planar_2link.urdf\n  root: base\n  frames:\n    - {name: hand, parent: "
      "tip, xyz: [0.1, 0, 0]}\n";
  {
    const std::string e = problemError(head + "    - {name: palm, parent: wrist}\n");
    EXPECT_THAT(e, HasSubstr("bad.yaml:6:"));
    EXPECT_THAT(e, HasSubstr("robot.frames[1].parent"));
    EXPECT_THAT(e, HasSubstr("unknown parent 'wrist' of frame 'palm'"));
  }
  {
    const std::string e = problemError(head + "    - {name: tip, parent: hand}\n");
    EXPECT_THAT(e, HasSubstr("bad.yaml:6:"));
    EXPECT_THAT(e, HasSubstr("robot.frames[1].name"));
    EXPECT_THAT(e, HasSubstr("taken by a link"));
  }
  {
    const std::string e = problemError(head + "    - {name: hand, parent: base}\n");
    EXPECT_THAT(e, HasSubstr("robot.frames[1].name"));
    EXPECT_THAT(e, HasSubstr("taken by a frame added on 'tip'"));
  }
  // A frame used by a row but declared nowhere is still an unknown frame.
  EXPECT_THAT(problemError(head + "constraints:\n  frame_box: [{frame: finger, max: [1, 1, 1]}]\n"),
              HasSubstr("unknown frame 'finger'"));
  // Declared frames can be used by every row, on a frame declared on a frame.
  const Problem p(parseProblem(head + "    - {name: nail, parent: hand, rpy: [0, 0, 1.5]}\n"
                                      "constraints:\n  frame_box: [{frame: nail, max: [1, 1, 1]}]\n"
                                      "  hold_pose: [{frame: hand}]\n",
                               "ok.yaml", SIPLINE_SIP_TEST_MODELS));
  EXPECT_GE(test::rowIndex(p, "frame_box[nail].x"), 0);
  EXPECT_GE(test::rowIndex(p, "hold_position[hand].x"), 0);
}

}  // namespace
}  // namespace sipline::sip
