// The URDF graph must be a tree: every other graph is refused with the link or joint named, and
// long chains load without recursion (a 100,000-link chain in Release).

#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "sipline/dynamics.hpp"
#include "test_util.hpp"

namespace sipline {
namespace {

using test::dataPath;

// The message of the std::invalid_argument that fromUrdf(path, root) throws ("" if none).
std::string loadError(const std::string& path, const std::string& root = "") {
  try {
    Model::fromUrdf(path, root);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

void expectParts(const std::string& what, const std::vector<std::string>& parts) {
  ASSERT_FALSE(what.empty()) << "no exception thrown";
  for (const std::string& p : parts) {
    EXPECT_NE(what.find(p), std::string::npos) << "message '" << what << "' lacks '" << p << "'";
  }
}

TEST(Tree, LinkWithTwoParentsIsRefused) {
  for (const char* root : {"", "hand", "left"}) {
    expectParts(
        loadError(dataPath("two_parents.urdf"), root),
        {"two_parents.urdf", "link 'hand'", "two parent joints", "'left_wrist'", "'right_wrist'"});
  }
}

TEST(Tree, SelfLoopJointIsRefused) {
  for (const char* root : {"", "arm", "tool"}) {
    expectParts(loadError(dataPath("self_loop.urdf"), root),
                {"self_loop.urdf", "joint 'spin'", "same link 'arm'", "self-loop"});
  }
}

TEST(Tree, CycleBesideTheTreeIsRefused) {
  // Whatever the root, the cycle is named with its joints and links (found before urdfdom links
  // the tree: it would leak a cycle in a file it then refuses).
  expectParts(loadError(dataPath("cycle.urdf")), {"cycle.urdf", "closes a cycle", "'ring_a'",
                                                  "'ring_b'", "'ring_c'", "'ab'", "'bc'", "'ca'"});
  // From a link of the ring, the walk comes back to it: the closing joint is named.
  for (const char* root : {"ring_a", "ring_b", "ring_c"}) {
    const std::string what = loadError(dataPath("cycle.urdf"), root);
    expectParts(what, {"cycle.urdf", "closes a cycle", "reached twice"});
    const bool names_joint = what.find("joint 'ab'") != std::string::npos ||
                             what.find("joint 'bc'") != std::string::npos ||
                             what.find("joint 'ca'") != std::string::npos;
    EXPECT_TRUE(names_joint) << what;
  }
}

TEST(Tree, TwoLinkCycleIsRefused) {
  for (const char* root : {"", "island", "base"}) {
    expectParts(loadError(dataPath("disconnected.urdf"), root),
                {"disconnected.urdf", "closes a cycle", "'island'", "'islet'", "'lost_mount'",
                 "'lost_back'"});
  }
}

// A cycle of joints in a file urdfdom refuses for another reason (here a joint without a child
// link, checked after the cycle is linked): refused cleanly, and (in the sanitizer build) nothing
// leaks. Found by the URDF fuzzer (tests/fuzz/regressions/urdf).
TEST(Tree, CycleInAFileUrdfdomRefusesIsRefusedWithoutALeak) {
  const std::string inertial =
      "<inertial><mass value=\"1\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" "
      "iyz=\"0\" izz=\"1\"/></inertial>";
  const std::string revolute =
      "type=\"revolute\"><axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" "
      "velocity=\"1\"/>";
  const std::string urdf = "<robot name=\"r\"><link name=\"base\">" + inertial +
                           "</link><link name=\"arm\">" + inertial + "</link><link name=\"a\">" +
                           inertial + "</link><link name=\"b\">" + inertial +
                           "</link><joint name=\"shoulder\" " + revolute +
                           "<parent link=\"base\"/></joint><joint name=\"ab\" " + revolute +
                           "<parent link=\"a\"/><child link=\"b\"/></joint><joint name=\"ba\" " +
                           revolute + "<parent link=\"b\"/><child link=\"a\"/></joint></robot>";
  expectParts(loadError(urdf), {"<URDF string>", "closes a cycle", "'ab'", "'ba'", "'a'", "'b'"});
  // The same file without the cycle: urdfdom's own refusal of the childless joint.
  std::string acyclic = urdf;
  acyclic.replace(acyclic.find("<child link=\"a\"/>"), 17, "");
  EXPECT_THROW(Model::fromUrdf(acyclic), std::invalid_argument);
}

TEST(Tree, LinkWithoutJointsIsRefused) {
  // urdfdom itself refuses two root links; either way the message names the stray link.
  expectParts(loadError(dataPath("two_roots.urdf")), {"two_roots.urdf", "spare"});
  expectParts(loadError(dataPath("two_roots.urdf"), "arm"), {"two_roots.urdf", "spare"});
}

TEST(Tree, JointToUnknownLinkIsRefused) {
  const std::string xml =
      "<robot name=\"t\"><link name=\"a\"/><joint name=\"j\" type=\"fixed\"><parent link=\"a\"/>"
      "<child link=\"ghost\"/></joint></robot>";
  std::string what;
  try {
    Model::fromUrdf(xml);
  } catch (const std::invalid_argument& e) {
    what = e.what();
  }
  expectParts(what, {"<URDF string>", "ghost"});
}

std::string numbered(const char* prefix, int i) {
  std::string s(prefix);
  s += std::to_string(i);
  return s;
}

// A straight chain of n + 1 links l0..ln along x (spacing d, mass m at each link origin) with
// joints j1..jn about y, written to a temporary file.
std::string writeChain(int n, double d, double m) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() /
      ("sipline_chain_" + std::to_string(n) + "_" + std::to_string(::getpid()) + ".urdf");
  std::ofstream out(path);
  out << "<robot name=\"chain\">\n";
  const std::string inertial = "<inertial><mass value=\"" + std::to_string(m) +
                               "\"/><inertia ixx=\"1e-9\" ixy=\"0\" ixz=\"0\" iyy=\"1e-9\" "
                               "iyz=\"0\" izz=\"1e-9\"/></inertial>";
  for (int i = 0; i <= n; ++i) out << "<link name=\"l" << i << "\">" << inertial << "</link>\n";
  char origin[64];
  std::snprintf(origin, sizeof origin, "%.17g 0 0", d);
  for (int i = 1; i <= n; ++i) {
    out << "<joint name=\"j" << i << "\" type=\"revolute\"><parent link=\"l" << i - 1
        << "\"/><child link=\"l" << i << "\"/><origin xyz=\"" << origin
        << "\"/><axis xyz=\"0 1 0\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" "
           "velocity=\"1\"/></joint>\n";
  }
  out << "</robot>\n";
  return path.string();
}

#if defined(__SANITIZE_ADDRESS__)
constexpr int kLongChain = 20000;  // the sanitizers make urdfdom's parse several times slower
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr int kLongChain = 20000;
#else
constexpr int kLongChain = 100000;
#endif
#else
constexpr int kLongChain = 100000;
#endif

// The chain rooted at l0, static torques against the closed form
// tau_k = -m g d (n - k)(n - k + 1) / 2 (joint k holds links k..n, at (i - k) d).
void checkForwardChain(int n) {
  const double d = 1e-3, m = 1e-3, g = 9.81;
  const std::string path = writeChain(n, d, m);
  const Model model = Model::fromUrdf(path);
  std::filesystem::remove(path);
  ASSERT_EQ(model.nq(), n);
  ASSERT_EQ(model.numFrames(), n + 1);
  Data<double> data(model);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  rnea(model, data, zero, zero, zero);
  for (int k : {1, 2, n / 3, n / 2, n - 1, n}) {
    const int j = model.jointIndex(numbered("j", k));
    const long double r = static_cast<long double>(n - k);
    const long double expected = -static_cast<long double>(m) * g * d * r * (r + 1) / 2;
    EXPECT_NEAR(data.tau(j), static_cast<double>(expected),
                1e-9 * std::abs(static_cast<double>(expected)) + 1e-15)
        << k;
  }
  EXPECT_NEAR(data.root_wrench.linear.z(), (n + 1) * m * g, 1e-9 * (n + 1) * m * g);
}

// The chain rooted at its far end ln: every joint reversed (the path from the URDF root is the
// whole chain), q keeps its URDF meaning and tau its power. Links 0..k-1, at
// x_i - x_k = -(k - i) d, hang from the URDF parent side of joint k, which receives -tau:
// -tau + sum m g (x_i - x_k) = 0, so tau_k = -m g d k (k + 1) / 2.
void checkReversedChain(int n) {
  const double d = 1e-3, m = 1e-3, g = 9.81;
  const std::string path = writeChain(n, d, m);
  const Model model = Model::fromUrdf(path, numbered("l", n));
  std::filesystem::remove(path);
  ASSERT_EQ(model.nq(), n);
  EXPECT_TRUE(model.joint(0).reversed);
  EXPECT_TRUE(model.joint(n - 1).reversed);
  Data<double> data(model);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  rnea(model, data, zero, zero, zero);
  for (int k : {1, 2, n / 2, n}) {
    const int j = model.jointIndex(numbered("j", k));
    const long double r = static_cast<long double>(k);
    const long double expected = -static_cast<long double>(m) * g * d * r * (r + 1) / 2;
    EXPECT_NEAR(data.tau(j), static_cast<double>(expected),
                1e-9 * std::abs(static_cast<double>(expected)) + 1e-15)
        << k;
  }
  EXPECT_NEAR(data.root_wrench.linear.z(), (n + 1) * m * g, 1e-9 * (n + 1) * m * g);
}

// The longest chain re-rooted at its far end (the deepest walk and the longest reversed path);
// the common URDF-rooted case on a shorter one (each load of 100,000 links is mostly urdfdom's
// XML parse).
TEST(Tree, LongChainLoadsAndRuns) {
  checkReversedChain(kLongChain);
  checkForwardChain(kLongChain / 10);
}

}  // namespace
}  // namespace sipline
