// Model building from URDF: structure, joint order, limits, merged inertias, re-rooting
// bookkeeping, and clear errors on bad input.

#include "sipline/dynamics/model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "sipline/dynamics.hpp"
#include "test_util.hpp"

namespace sipline {
namespace {

using test::dataPath;
using test::modelPath;

// Expects `f` to throw std::invalid_argument whose message contains every one of `parts`.
template <class F>
void expectInvalid(F&& f, const std::vector<std::string>& parts) {
  try {
    f();
    ADD_FAILURE() << "no exception thrown";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    for (const std::string& p : parts) {
      EXPECT_NE(what.find(p), std::string::npos) << "message '" << what << "' lacks '" << p << "'";
    }
  }
}

std::string robot(const std::string& body) { return "<robot name=\"t\">" + body + "</robot>"; }

const char* kLink =
    "<link name=\"%s\"><inertial><mass value=\"1\"/>"
    "<inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/>"
    "</inertial></link>";

std::string link(const std::string& name) {
  std::string s = kLink;
  return s.replace(s.find("%s"), 2, name);
}

std::string revolute(const std::string& name, const std::string& parent, const std::string& child,
                     const std::string& extra = "") {
  return "<joint name=\"" + name + "\" type=\"revolute\"><parent link=\"" + parent +
         "\"/><child link=\"" + child +
         "\"/><axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>" +
         extra + "</joint>";
}

TEST(Model, Hrp2Sizes) {
  const Model model = Model::fromUrdf(modelPath("hrp2_like.urdf"), "r_sole");
  EXPECT_EQ(model.nq(), 30);
  EXPECT_EQ(model.nv(), 30);
  EXPECT_EQ(model.numBodies(), 31);
  EXPECT_EQ(model.numFrames(), 36);  // every link
  EXPECT_NEAR(model.totalMass(), 58.0, 1e-12);
  EXPECT_EQ(model.name(), "hrp2_like");
  EXPECT_EQ(model.rootLink(), "r_sole");
  EXPECT_EQ(model.body(0).name, "r_sole");
  // The sole and the foot are one body, the root.
  EXPECT_EQ(model.frame(model.frameIndex("RLEG_LINK5")).body, 0);
  EXPECT_EQ(model.frame(model.frameIndex("r_sole")).body, 0);
  for (const char* frame : {"l_sole", "r_hand", "l_hand", "head_top", "BODY"}) {
    EXPECT_TRUE(model.hasFrame(frame)) << frame;
  }
}

TEST(Model, Hrp2JointOrderRootedAtRightSole) {
  const Model model = Model::fromUrdf(modelPath("hrp2_like.urdf"), "r_sole");
  std::vector<std::string> expected;
  for (int i = 5; i >= 0; --i) expected.push_back("RLEG_JOINT" + std::to_string(i));
  for (const char* group : {"CHEST_JOINT", "HEAD_JOINT"}) {
    for (int i = 0; i < 2; ++i) expected.push_back(group + std::to_string(i));
  }
  for (const char* group : {"LARM_JOINT", "RARM_JOINT"}) {
    for (int i = 0; i < 7; ++i) expected.push_back(group + std::to_string(i));
  }
  for (int i = 0; i < 6; ++i) expected.push_back("LLEG_JOINT" + std::to_string(i));
  EXPECT_EQ(model.jointNames(), expected);
  for (int j = 0; j < model.nq(); ++j) {
    const Joint& joint = model.joint(j);
    EXPECT_EQ(joint.reversed, joint.name.rfind("RLEG", 0) == 0) << joint.name;
    EXPECT_EQ(joint.body, j + 1);
    EXPECT_LT(joint.parent_body, joint.body);
    EXPECT_EQ(model.jointIndex(joint.name), j);
  }
}

TEST(Model, Hrp2JointOrderAtUrdfRoot) {
  const Model model = Model::fromUrdf(modelPath("hrp2_like.urdf"));
  EXPECT_EQ(model.rootLink(), "BODY");
  const std::vector<std::string> names = model.jointNames();
  ASSERT_EQ(names.size(), 30u);
  EXPECT_EQ(names.front(), "CHEST_JOINT0");
  EXPECT_EQ(names[4], "LARM_JOINT0");
  EXPECT_EQ(names[18], "LLEG_JOINT0");
  EXPECT_EQ(names.back(), "RLEG_JOINT5");
  for (const Joint& j : model.joints()) EXPECT_FALSE(j.reversed) << j.name;
}

TEST(Model, JointAxesAreZAfterNormalisation) {
  // The z axis of each joint frame, expressed in the URDF child link's frame, is the URDF axis
  // normalised — negated for a reversed joint — for a model with oblique, non-unit axes.
  const std::vector<std::pair<std::string, std::string>> child_of = {
      {"base_to_leg", "leg"}, {"knee", "shin"},        {"ankle", "foot"},
      {"shoulder", "arm"},    {"wheel_spin", "wheel"}, {"slide", "slider"}};
  const std::vector<std::pair<std::string, Eigen::Vector3d>> urdf_axis = {
      {"base_to_leg", Eigen::Vector3d(0, 1, 0)},
      {"knee", Eigen::Vector3d(0.1, 0, -1).normalized()},
      {"ankle", Eigen::Vector3d(1, 1, 0).normalized()},
      {"shoulder", Eigen::Vector3d(0, 0, -1)},
      {"wheel_spin", Eigen::Vector3d(1, 0, 0)},
      {"slide", Eigen::Vector3d(0.3, 0.4, 0.5).normalized()}};
  for (const char* root : {"base", "foot", "tool"}) {
    const Model model = Model::fromUrdf(dataPath("branchy.urdf"), root);
    for (std::size_t k = 0; k < child_of.size(); ++k) {
      const Joint& j = model.joint(model.jointIndex(child_of[k].first));
      const Frame& child = model.frame(model.frameIndex(child_of[k].second));
      Eigen::Vector3d z_in_child;
      if (j.reversed) {
        // The URDF child is on the parent side: joint frame and child link in the same body.
        EXPECT_EQ(child.body, j.parent_body);
        z_in_child = child.placement.rotation.transpose() * j.placement.rotation.col(2);
        z_in_child = -z_in_child;
      } else {
        EXPECT_EQ(child.body, j.body);
        z_in_child = child.placement.rotation.transpose().col(2);
      }
      EXPECT_NEAR((z_in_child - urdf_axis[k].second).norm(), 0.0, 1e-14) << root << " " << j.name;
      EXPECT_NEAR((j.urdf_axis - urdf_axis[k].second).norm(), 0.0, 1e-15);
    }
  }
  const Model at_foot = Model::fromUrdf(dataPath("branchy.urdf"), "foot");
  EXPECT_TRUE(at_foot.joint(at_foot.jointIndex("knee")).reversed);
  EXPECT_FALSE(at_foot.joint(at_foot.jointIndex("slide")).reversed);
}

TEST(Model, LimitsFromUrdf) {
  const Model model = Model::fromUrdf(modelPath("hrp2_like.urdf"), "r_sole");
  const int knee = model.jointIndex("RLEG_JOINT3");
  EXPECT_NEAR(model.lowerPositionLimits()(knee), -2.0 * M_PI / 180.0, 1e-6);
  EXPECT_NEAR(model.upperPositionLimits()(knee), 150.0 * M_PI / 180.0, 1e-6);
  EXPECT_DOUBLE_EQ(model.effortLimits()(knee), 330.0);
  EXPECT_DOUBLE_EQ(model.velocityLimits()(knee), 4.0);
  EXPECT_EQ(model.joint(knee).type, JointType::revolute);

  const Model branchy = Model::fromUrdf(dataPath("branchy.urdf"));
  const Joint& wheel = branchy.joint(branchy.jointIndex("wheel_spin"));
  EXPECT_TRUE(wheel.continuous);
  EXPECT_EQ(wheel.limits.lower, -std::numeric_limits<double>::infinity());
  EXPECT_EQ(wheel.limits.upper, std::numeric_limits<double>::infinity());
  EXPECT_EQ(wheel.limits.effort, std::numeric_limits<double>::infinity());
  const Joint& slide = branchy.joint(branchy.jointIndex("slide"));
  EXPECT_EQ(slide.type, JointType::prismatic);
  EXPECT_DOUBLE_EQ(slide.limits.lower, -0.1);
  EXPECT_DOUBLE_EQ(slide.limits.upper, 0.1);
  EXPECT_DOUBLE_EQ(slide.limits.velocity, 0.3);
  EXPECT_DOUBLE_EQ(slide.limits.effort, 20.0);
}

TEST(Model, FixedJointsAreMergedIntoTheirParentBody) {
  const Model model = Model::fromUrdf(dataPath("branchy.urdf"));
  EXPECT_EQ(model.nq(), 6);
  EXPECT_EQ(model.numFrames(), 10);
  EXPECT_NEAR(model.totalMass(), 6.35, 1e-12);
  const int shin = model.joint(model.jointIndex("knee")).body;
  EXPECT_EQ(model.frame(model.frameIndex("sensor")).body, shin);
  EXPECT_NEAR(model.body(shin).inertia.mass, 0.9 + 0.3, 1e-15);
  EXPECT_EQ(model.body(shin).links, (std::vector<std::string>{"shin", "sensor"}));
  EXPECT_THROW(model.jointIndex("sensor_mount"), std::invalid_argument);
}

// Two welded links with a rotated fixed joint: mass, centre of mass and inertia computed by hand
// (parallel-axis theorem), in the frame of whichever link is the root.
TEST(Model, MergedInertiaMatchesHandComputation) {
  const std::string xml = robot(
      "<link name=\"a\"><inertial><mass value=\"1\"/>"
      "<inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"2\" iyz=\"0\" izz=\"3\"/></inertial></link>"
      "<link name=\"b\"><inertial><origin xyz=\"0 0.5 0\" rpy=\"0 0 0\"/><mass value=\"2\"/>"
      "<inertia ixx=\"0.1\" ixy=\"0\" ixz=\"0\" iyy=\"0.2\" iyz=\"0\" izz=\"0.3\"/></inertial>"
      "</link><joint name=\"weld\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/>"
      "<origin xyz=\"1 0 0\" rpy=\"0 0 1.5707963267948966\"/></joint>");
  // In a's frame: b's centre of mass is (1,0,0) + Rz(90)(0,0.5,0) = (0.5,0,0); the total is at
  // (1/3,0,0); b's inertia in a's axes is diag(0.2, 0.1, 0.3).
  const Model at_a = Model::fromUrdf(xml, "a");
  ASSERT_EQ(at_a.numBodies(), 1);
  const Inertia& ia = at_a.body(0).inertia;
  EXPECT_NEAR(ia.mass, 3.0, 1e-15);
  EXPECT_NEAR((ia.com - Eigen::Vector3d(1.0 / 3.0, 0, 0)).norm(), 0.0, 1e-15);
  const Eigen::Matrix3d expected_a =
      Eigen::Vector3d(1.2, 2.1 + 1.0 / 6.0, 3.3 + 1.0 / 6.0).asDiagonal();
  EXPECT_NEAR((ia.rotational - expected_a).norm(), 0.0, 1e-14);
  // In b's frame: the centre of mass is at Rz(-90)((1/3,0,0) - (1,0,0)) = (0, 2/3, 0) and the
  // x and y inertias swap.
  const Model at_b = Model::fromUrdf(xml, "b");
  const Inertia& ib = at_b.body(0).inertia;
  EXPECT_NEAR((ib.com - Eigen::Vector3d(0, 2.0 / 3.0, 0)).norm(), 0.0, 1e-15);
  const Eigen::Matrix3d expected_b =
      Eigen::Vector3d(2.1 + 1.0 / 6.0, 1.2, 3.3 + 1.0 / 6.0).asDiagonal();
  EXPECT_NEAR((ib.rotational - expected_b).norm(), 0.0, 1e-14);
}

TEST(Model, XmlStringAndFileGiveTheSameModel) {
  std::ifstream file(modelPath("arm7.urdf"));
  const std::string xml((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  const Model a = Model::fromUrdf(xml, "flange");
  const Model b = Model::fromUrdf(modelPath("arm7.urdf"), "flange");
  EXPECT_EQ(a.source(), "<URDF string>");
  EXPECT_EQ(b.source(), modelPath("arm7.urdf"));
  ASSERT_EQ(a.nq(), 7);
  EXPECT_EQ(a.jointNames(), b.jointNames());
  for (int j = 0; j < a.nq(); ++j) {
    EXPECT_EQ(a.joint(j).placement.rotation, b.joint(j).placement.rotation);
    EXPECT_EQ(a.joint(j).placement.translation, b.joint(j).placement.translation);
  }
}

TEST(Model, GravityIsSettable) {
  Model model = Model::fromUrdf(modelPath("planar_2link.urdf"));
  EXPECT_EQ(model.gravity(), Eigen::Vector3d(0, 0, -9.81));
  model.setGravity(Eigen::Vector3d(0, 0, -1.62));
  EXPECT_EQ(model.gravity(), Eigen::Vector3d(0, 0, -1.62));
}

// ---- bad input ----

TEST(ModelErrors, MissingFile) {
  expectInvalid([] { Model::fromUrdf("/nonexistent/robot.urdf"); },
                {"/nonexistent/robot.urdf", "cannot open"});
}

TEST(ModelErrors, MalformedXmlString) {
  expectInvalid([] { Model::fromUrdf("<robot name=\"x\"><link name=\"a\">"); },
                {"<URDF string>", "could not parse"});
}

TEST(ModelErrors, MalformedXmlFile) {
  expectInvalid([] { Model::fromUrdf(dataPath("malformed.urdf")); },
                {dataPath("malformed.urdf"), "could not parse", "line 6"});
}

TEST(ModelErrors, UnknownRootLink) {
  expectInvalid([] { Model::fromUrdf(modelPath("hrp2_like.urdf"), "r_foot"); },
                {"hrp2_like.urdf", "unknown root link 'r_foot'", "r_sole"});
}

TEST(ModelErrors, NegativeOrNaNMass) {
  for (const char* mass : {"-1.5", "-2"}) {
    const std::string xml = robot(
        link("a") + "<link name=\"b\"><inertial><mass value=\"" + std::string(mass) +
        "\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial>"
        "</link>" +
        revolute("j", "a", "b"));
    expectInvalid([&] { Model::fromUrdf(xml); }, {"link 'b'", "'mass'", mass});
  }
}

// Numbers whose products overflow the dynamics (torques, their rates and squares past 1e308: a
// 1e200 kg link made the Taylor models NaN) are refused, naming the link or joint, the field and
// its range; the bounds themselves are accepted.
TEST(ModelErrors, NumbersBeyondTheirRanges) {
  const auto body = [&](const std::string& mass, const std::string& xyz, const std::string& ixx) {
    return "<link name=\"b\"><inertial><origin xyz=\"" + xyz + "\"/><mass value=\"" + mass +
           "\"/><inertia ixx=\"" + ixx +
           "\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial></link>";
  };
  const auto joint = [](const std::string& xyz, const std::string& lower,
                        const std::string& extra) {
    return "<joint name=\"j\" type=\"prismatic\"><parent link=\"a\"/><child link=\"b\"/>"
           "<origin xyz=\"" +
           xyz + "\"/><axis xyz=\"0 0 1\"/><limit lower=\"" + lower +
           "\" upper=\"1\" effort=\"1\" velocity=\"1\"/>" + extra + "</joint>";
  };
  const auto xml = [&](const std::string& b, const std::string& j) {
    return robot(link("a") + b + j);
  };
  const std::string ok_body = body("1", "0 0 0", "1"), ok_joint = joint("0 0 0", "-1", "");
  expectInvalid([&] { Model::fromUrdf(xml(body("1e200", "0 0 0", "1"), ok_joint)); },
                {"link 'b'", "'mass'", "1e+200", "in [0, 1e+06] kg"});
  expectInvalid([&] { Model::fromUrdf(xml(body("1", "0 0 0", "1e300"), ok_joint)); },
                {"link 'b'", "'ixx'", "1e+300", "at most 1e+12 kg m^2"});
  expectInvalid([&] { Model::fromUrdf(xml(body("1", "0 -1e300 0", "1"), ok_joint)); },
                {"link 'b'", "<inertial> <origin> xyz (0, -1e+300, 0)", "at most 1e+06 m"});
  expectInvalid([&] { Model::fromUrdf(xml(ok_body, joint("1e300 0 0", "-1", ""))); },
                {"joint 'j'", "<origin> xyz (1e+300, 0, 0)", "at most 1e+06 m"});
  expectInvalid([&] { Model::fromUrdf(xml(ok_body, joint("0 0 0", "-1e300", ""))); },
                {"joint 'j'", "<limit> lower -1e+300 and upper 1", "within [-1e+06, 1e+06]"});
  // Mimic coefficients, each and composed along a chain (1e4 x 1e4 = 1e8).
  const std::string chain =
      robot(link("a") + link("b") + link("c") + revolute("j1", "a", "b") +
            revolute("j2", "b", "c", "<mimic joint=\"j1\" offset=\"1e300\"/>"));
  expectInvalid([&] { Model::fromUrdf(chain); }, {"joint 'j2'", "offset 1e+300", "at most 1e+06"});
  const std::string composed =
      robot(link("a") + link("b") + link("c") + link("d") + revolute("j1", "a", "b") +
            revolute("j2", "b", "c", "<mimic joint=\"j1\" multiplier=\"1e4\"/>") +
            revolute("j3", "c", "d", "<mimic joint=\"j2\" multiplier=\"1e4\"/>"));
  expectInvalid([&] { Model::fromUrdf(composed); },
                {"joint 'j3'", "chain to joint 'j1'", "multiplier 1e+08"});
  // The bounds themselves.
  const Model heavy =
      Model::fromUrdf(xml(body("1e6", "0 0 1e6", "1e12"), joint("-1e6 0 0", "-1e6", "")));
  EXPECT_EQ(heavy.totalMass(), 1e6 + 1.0);
}

TEST(ModelErrors, InertiaNotPositiveSemiDefinite) {
  const std::string xml = robot(
      link("a") +
      "<link name=\"bad_link\"><inertial><mass value=\"1\"/>"
      "<inertia ixx=\"1\" ixy=\"2\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial></link>" +
      revolute("j", "a", "bad_link"));
  expectInvalid([&] { Model::fromUrdf(xml); },
                {"link 'bad_link'", "not positive semi-definite", "smallest eigenvalue -0.99999"});
  const std::string negative = robot(link("a") +
                                     "<link name=\"neg\"><inertial><mass value=\"1\"/>"
                                     "<inertia ixx=\"-0.1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" "
                                     "iyz=\"0\" izz=\"1\"/></inertial></link>" +
                                     revolute("j", "a", "neg"));
  expectInvalid([&] { Model::fromUrdf(negative); }, {"link 'neg'", "not positive semi-definite"});
}

TEST(ModelErrors, UnsupportedJoints) {
  // A floating joint is the free base only from a massless root link without other joints.
  const std::string floating = robot(link("a") + link("b") +
                                     "<joint name=\"free\" type=\"floating\"><parent link=\"a\"/>"
                                     "<child link=\"b\"/></joint>");
  expectInvalid([&] { Model::fromUrdf(floating); }, {"joint 'free'", "floating", "'a'"});
  const std::string planar = robot(link("a") + link("b") +
                                   "<joint name=\"flat\" type=\"planar\"><parent link=\"a\"/>"
                                   "<child link=\"b\"/><axis xyz=\"0 0 1\"/></joint>");
  expectInvalid([&] { Model::fromUrdf(planar); }, {"joint 'flat'", "planar"});
}

TEST(ModelErrors, BadMimic) {
  const std::string unknown = robot(link("a") + link("b") + link("c") + revolute("j1", "a", "b") +
                                    revolute("j2", "b", "c", "<mimic joint=\"nope\"/>"));
  expectInvalid([&] { Model::fromUrdf(unknown); }, {"joint 'j2'", "nope", "names no joint"});
  const std::string cycle =
      robot(link("a") + link("b") + link("c") + revolute("j1", "a", "b", "<mimic joint=\"j2\"/>") +
            revolute("j2", "b", "c", "<mimic joint=\"j1\"/>"));
  expectInvalid([&] { Model::fromUrdf(cycle); }, {"<mimic> chain", "cycle of mimic joints"});
  const std::string of_fixed =
      robot(link("a") + link("b") + link("c") +
            "<joint name=\"weld\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint>" +
            revolute("j2", "b", "c", "<mimic joint=\"weld\"/>"));
  expectInvalid([&] { Model::fromUrdf(of_fixed); }, {"joint 'j2'", "'weld'", "not revolute"});
}

TEST(ModelErrors, ZeroAxisAndInvertedLimits) {
  const std::string zero_axis =
      robot(link("a") + link("b") +
            "<joint name=\"j\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/>"
            "<axis xyz=\"0 0 0\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>"
            "</joint>");
  expectInvalid([&] { Model::fromUrdf(zero_axis); }, {"joint 'j'", "axis"});
  const std::string inverted =
      robot(link("a") + link("b") +
            "<joint name=\"k\" type=\"prismatic\"><parent link=\"a\"/><child link=\"b\"/>"
            "<axis xyz=\"0 0 1\"/><limit lower=\"1\" upper=\"-1\" effort=\"1\" velocity=\"1\"/>"
            "</joint>");
  expectInvalid([&] { Model::fromUrdf(inverted); }, {"joint 'k'", "lower limit"});
}

TEST(ModelErrors, UnknownNames) {
  const Model model = Model::fromUrdf(modelPath("planar_2link.urdf"));
  expectInvalid([&] { model.jointIndex("elbow"); }, {"elbow", "planar_2link.urdf"});
  expectInvalid([&] { model.frameIndex("hand"); }, {"hand", "planar_2link.urdf"});
  const Model gripper = Model::fromUrdf(dataPath("gripper_mimic.urdf"));
  expectInvalid([&] { gripper.jointIndex("tip_joint"); },
                {"tip_joint", "mimic of 'proximal_joint'", "treeJointIndex"});
  expectInvalid([&] { gripper.treeJointIndex("nope"); }, {"nope", "gripper_mimic.urdf"});
}

// A body's inertia replaced (a payload, a mass scale): the total mass follows; bad inertias and
// indices are refused naming the body and the URDF.
TEST(Model, SetBodyInertia) {
  Model model = Model::fromUrdf(modelPath("hrp2_like.urdf"), "r_sole");
  const double total = model.totalMass();
  Inertia in = model.body(3).inertia;
  const double before = in.mass;
  in.mass += 1.25;
  model.setBodyInertia(3, in);
  EXPECT_DOUBLE_EQ(model.body(3).inertia.mass, before + 1.25);
  EXPECT_NEAR(model.totalMass(), total + 1.25, 1e-12);
  Inertia bad = in;
  bad.mass = -1.0;
  expectInvalid([&] { model.setBodyInertia(3, bad); },
                {model.body(3).name, "hrp2_like.urdf", "mass"});
  bad = in;
  bad.com.x() = std::numeric_limits<double>::quiet_NaN();
  expectInvalid([&] { model.setBodyInertia(3, bad); }, {"centre of mass"});
  expectInvalid([&] { model.setBodyInertia(model.numBodies(), in); }, {"no such body"});
  EXPECT_NEAR(model.totalMass(), total + 1.25, 1e-12);  // unchanged by the refusals
}

}  // namespace
}  // namespace sipline
