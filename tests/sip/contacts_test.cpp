// The top-level `contacts` section (docs/problem-format.md, docs/method.md section 7): what the
// reader takes, every error naming the file, line and key, every key documented, and the checks
// against the robot and the knots (unknown frame, frame on the root body, window ends on knots,
// windows long enough for a smooth touch-down and lift-off).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "sipline/sip/problem.hpp"
#include "sipline/sip/problem_spec.hpp"

namespace sipline::sip {
namespace {

using ::testing::HasSubstr;

const char* kHrp2 = "robot: {urdf: hrp2_like.urdf, root: r_sole}\n";

std::string specError(const std::string& yaml) {
  try {
    parseProblem(yaml, "c.yaml", SIPLINE_SIP_TEST_MODELS);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

std::string problemError(const std::string& yaml) {
  try {
    Problem(parseProblem(yaml, "c.yaml", SIPLINE_SIP_TEST_MODELS));
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

const char* kSole = "planar: {polygon: [[-0.1, -0.05], [0.1, -0.05], [0.1, 0.05], [-0.1, 0.05]]}";

TEST(Contacts, ReadsPlanarAndPointContacts) {
  const std::string yaml = std::string(kHrp2) + R"(contacts:
  - frame: l_sole
    window: [0, 1]
    target: window_start
    planar:
      polygon: [[-0.1, 0.05], [0.1, 0.05], [0.1, -0.05], [-0.1, -0.05]]
      mu: 0.6
    min_normal_force: 20
    position_tolerance: 0.002
  - frame: l_hand
    window: [0.5, 1]
    target: {position: [0.3, 0.2, 0.8]}
    point: {mu: 0.4}
    orientation_tolerance: 0.05
)";
  const ProblemSpec p = parseProblem(yaml, "c.yaml", SIPLINE_SIP_TEST_MODELS);
  ASSERT_EQ(p.contacts.size(), 2u);
  const ExtraContactSpec& sole = p.contacts[0];
  EXPECT_EQ(sole.frame, "l_sole");
  EXPECT_EQ(sole.type, ContactType::planar);
  EXPECT_EQ(sole.start, 0.0);
  EXPECT_EQ(sole.end, 1.0);
  EXPECT_FALSE(sole.target_position);
  EXPECT_DOUBLE_EQ(sole.friction, 0.6);
  EXPECT_DOUBLE_EQ(sole.min_normal_force, 20.0);
  EXPECT_DOUBLE_EQ(sole.position_tolerance, 0.002);
  EXPECT_DOUBLE_EQ(sole.orientation_tolerance, 1e-2);
  // Given clockwise, stored counter-clockwise: every turn to the left.
  ASSERT_EQ(sole.polygon.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    const Eigen::Vector2d a = sole.polygon[i], b = sole.polygon[(i + 1) % 4],
                          c = sole.polygon[(i + 2) % 4];
    EXPECT_GT((b - a).x() * (c - b).y() - (b - a).y() * (c - b).x(), 0.0) << i;
  }
  EXPECT_EQ(sole.where.line, 3);
  const ExtraContactSpec& hand = p.contacts[1];
  EXPECT_EQ(hand.type, ContactType::point);
  EXPECT_DOUBLE_EQ(hand.friction, 0.4);
  EXPECT_DOUBLE_EQ(hand.start, 0.5);
  ASSERT_TRUE(hand.target_position);
  EXPECT_EQ(*hand.target_position, Eigen::Vector3d(0.3, 0.2, 0.8));
  EXPECT_FALSE(hand.target_rpy);
  EXPECT_TRUE(hand.polygon.empty());
  EXPECT_DOUBLE_EQ(hand.orientation_tolerance, 0.05);
  // Without the section: no contact.
  EXPECT_TRUE(parseProblem(kHrp2, "c.yaml", ".").contacts.empty());
}

// Each bad entry (after `contacts:\n  - `) with the place and the words its error must have.
TEST(Contacts, BadEntriesNameTheFileLineAndKey) {
  const std::string base = std::string(kHrp2) + "contacts:\n";
  const std::string ok_target = "target: {position: [0, 0.2, 0], rpy: [0, 0, 0]}";
  const struct {
    std::string entry, where, words;
  } cases[] = {
      {"{frame: l_sole, window: [0.5, 0.5], target: window_start, " + std::string(kSole) + "}",
       "contacts[0].window", "empty window"},
      {"{frame: l_sole, window: [0.7, 0.2], " + ok_target + ", " + kSole + "}",
       "contacts[0].window", "start < end"},
      {"{frame: l_sole, window: [-0.1, 0.5], " + ok_target + ", " + kSole + "}",
       "contacts[0].window", "[0, 1]"},
      {"{frame: l_sole, window: [0, 1.5], " + ok_target + ", " + kSole + "}", "contacts[0].window",
       "[0, 1]"},
      {"{frame: l_sole, window: [0.5], " + ok_target + ", " + kSole + "}", "contacts[0].window",
       "[start, end]"},
      {"{frame: l_sole, " + ok_target + ", " + kSole + "}", "contacts[0].window",
       "missing required key"},
      {"{window: [0, 1], " + ok_target + ", " + kSole + "}", "contacts[0].frame",
       "missing required key"},
      {"{frame: l_sole, window: [0, 1], " + ok_target + "}", "contacts[0]",
       "exactly one of 'planar' or 'point'"},
      {"{frame: l_sole, window: [0, 1], " + ok_target + ", " + kSole + ", point: {}}",
       "contacts[0]", "exactly one of 'planar' or 'point'"},
      {"{frame: l_sole, window: [0, 1], " + ok_target + ", point: {mu: 0}}", "contacts[0].point.mu",
       "mu must be > 0"},
      {"{frame: l_sole, window: [0, 1], " + ok_target + ", point: {mu: -0.5}}",
       "contacts[0].point.mu", "mu must be > 0"},
      {"{frame: l_sole, window: [0, 1], " + ok_target + ", point: {mu: .nan}}",
       "contacts[0].point.mu", "NaN"},
      {"{frame: l_sole, window: [0, 1], " + ok_target + ", planar: {polygon: [[0, 0], [1, 0]]}}",
       "contacts[0].planar.polygon", "at least 3 vertices"},
      {"{frame: l_sole, window: [0, 1], " + ok_target +
           ", planar: {polygon: [[0, 0], [1, 0], [0.2, 0.2], [0, 1]]}}",
       "contacts[0].planar.polygon", "convex"},
      {"{frame: l_sole, window: [0, 1], " + ok_target +
           ", planar: {polygon: [[0, 0], [1, 0], [2, 0]]}}",
       "contacts[0].planar.polygon", "convex"},
      {"{frame: l_sole, window: [0, 1], " + ok_target + ", planar: {mu: 0.5}}",
       "contacts[0].planar.polygon", "missing required key"},
      {"{frame: l_sole, window: [0, 1], " + std::string(kSole) + "}", "contacts[0].target",
       "missing required key"},
      {"{frame: l_sole, window: [0.5, 1], target: window_start, " + std::string(kSole) + "}",
       "contacts[0].target", "window starting at 0"},
      {"{frame: l_sole, window: [0, 1], target: here, " + std::string(kSole) + "}",
       "contacts[0].target", "window_start"},
      {"{frame: l_sole, window: [0, 1], target: {position: [0, 0, 0]}, " + std::string(kSole) + "}",
       "contacts[0].target.rpy", "orientation"},
      {"{frame: l_hand, window: [0, 1], target: {position: [0, 0, 0], rpy: [0, 0, 0]}, point: {}}",
       "contacts[0].target.rpy", "position only"},
      {"{frame: l_sole, window: [0, 1], target: {position: [0, inf, 0], rpy: [0, 0, 0]}, " +
           std::string(kSole) + "}",
       "contacts[0].target", "finite"},
      {"{frame: l_sole, window: [0, 1], " + ok_target + ", " + kSole + ", min_normal_force: -1}",
       "contacts[0].min_normal_force", "outside"},
      {"{frame: l_sole, window: [0, 1], " + ok_target + ", " + kSole + ", wrench: 1}",
       "contacts[0].wrench", "unknown key"},
  };
  for (const auto& c : cases) {
    const std::string e = specError(base + "  - " + c.entry + "\n");
    EXPECT_THAT(e, HasSubstr("c.yaml:3:")) << c.entry;
    EXPECT_THAT(e, HasSubstr("key '" + c.where + "'")) << c.entry << "\n" << e;
    EXPECT_THAT(e, HasSubstr(c.words)) << c.entry << "\n" << e;
  }
  EXPECT_THAT(specError(base + "  frame: l_sole\n"), HasSubstr("expected a list"));
}

TEST(Contacts, WindowsOfOneFrameMustNotOverlap) {
  const std::string base = std::string(kHrp2) + "contacts:\n";
  const std::string target = "target: {position: [0, 0.2, 0], rpy: [0, 0, 0]}, ";
  const std::string first = "  - {frame: l_sole, window: [0, 0.3], " + target + kSole + "}\n";
  const std::string e =
      specError(base + first + "  - {frame: l_sole, window: [0.2, 1], " + target + kSole + "}\n");
  EXPECT_THAT(e, HasSubstr("c.yaml:4:"));
  EXPECT_THAT(e, HasSubstr("contacts[1].window"));
  EXPECT_THAT(e, HasSubstr("overlaps the window [0.000000, 0.300000] of frame 'l_sole' (line 3)"));
  // Touching windows and overlapping windows of different frames are fine.
  EXPECT_EQ(
      specError(base + first + "  - {frame: l_sole, window: [0.3, 1], " + target + kSole + "}\n"),
      "(no error)");
  EXPECT_EQ(
      specError(base + first + "  - {frame: r_hand, window: [0, 1], " + target + kSole + "}\n"),
      "(no error)");
}

// The keys the reader accepts where `yaml` puts the unknown key `zzz`, from its error message.
std::vector<std::string> acceptedKeys(const std::string& yaml) {
  const std::string e = specError(yaml);
  const std::string tag = "expected one of: ";
  const auto at = e.find(tag);
  if (at == std::string::npos) return {"<no list in: " + e + ">"};
  std::string list = e.substr(at + tag.size());
  list = list.substr(0, list.find(')'));
  std::vector<std::string> keys;
  std::stringstream ss(list);
  for (std::string k; std::getline(ss, k, ',');) keys.push_back(k.substr(k.find_first_not_of(' ')));
  return keys;
}

TEST(Contacts, EveryKeyIsDocumented) {
  std::ifstream in(SIPLINE_SIP_TEST_DOCS "/problem-format.md");
  ASSERT_TRUE(in);
  std::stringstream doc;
  doc << in.rdbuf();
  const std::string text = doc.str();
  EXPECT_THAT(text, HasSubstr("### `contacts`"));
  const std::string m = std::string(kHrp2) + "contacts:\n  - ";
  for (const std::string& yaml :
       {m + "{zzz: 1}\n", m + "{frame: f, window: [0, 1], planar: {zzz: 1}}\n",
        m + "{frame: f, window: [0, 1], point: {zzz: 1}}\n",
        m + "{frame: f, window: [0, 1], point: {}, target: {zzz: 1}}\n"}) {
    const auto keys = acceptedKeys(yaml);
    EXPECT_GE(keys.size(), 1u) << yaml;
    for (const auto& k : keys) EXPECT_THAT(text, HasSubstr("| `" + k + "` |")) << k;
  }
}

// Checked against the robot and the knots (14 control points of order 5: knots at tenths).
TEST(Contacts, FramesAndWindowsAreCheckedAgainstTheRobotAndTheKnots) {
  const std::string base = std::string(kHrp2) + "contacts:\n";
  const std::string target = "target: {position: [0, 0.2, 0], rpy: [0, 0, 0]}, ";
  {
    const std::string e =
        problemError(base + "  - {frame: l_foot_sole, window: [0, 1], " + target + kSole + "}\n");
    EXPECT_THAT(e, HasSubstr("c.yaml:3:"));
    EXPECT_THAT(e, HasSubstr("contacts[0].frame"));
    EXPECT_THAT(e, HasSubstr("unknown frame 'l_foot_sole'"));
  }
  {
    const std::string e =
        problemError(base + "  - {frame: RLEG_LINK5, window: [0, 1], " + target + kSole + "}\n");
    EXPECT_THAT(e, HasSubstr("contacts[0].frame"));
    EXPECT_THAT(e, HasSubstr("on the root body"));
  }
  {
    const std::string e =
        problemError(base + "  - {frame: l_sole, window: [0, 0.25], " + target + kSole + "}\n");
    EXPECT_THAT(e, HasSubstr("c.yaml:3:"));
    EXPECT_THAT(e, HasSubstr("contacts[0].window"));
    EXPECT_THAT(e, HasSubstr("end 0.25 is not on a knot"));
  }
  {
    // Inside (0, 1): at least 5 spans, so that some basis function lies in the window.
    const std::string e =
        problemError(base + "  - {frame: l_sole, window: [0.3, 0.7], " + target + kSole + "}\n");
    EXPECT_THAT(e, HasSubstr("contacts[0].window"));
    EXPECT_THAT(e, HasSubstr("at least 5 knot spans"));
  }
  for (const char* window : {"[0, 0.1]", "[0.9, 1]", "[0.3, 0.8]", "[0.30000000000001, 0.8]"}) {
    // Valid: a window touching 0 or 1 needs one span. The planner does not take extra contacts
    // yet, and says so.
    const std::string e = problemError(base + "  - {frame: l_sole, window: " + window + ", " +
                                       target + kSole + "}\n");
    EXPECT_THAT(e, HasSubstr("contacts[0]")) << window;
    EXPECT_THAT(e, HasSubstr("not available yet")) << window << "\n" << e;
  }
}

}  // namespace
}  // namespace sipline::sip
