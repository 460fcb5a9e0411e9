// The top-level `contacts` section (docs/problem-format.md, docs/method.md section 7): what the
// reader takes, every error naming the file, line and key, every key documented, and the checks
// against the robot and the knots (unknown frame, frame on the root body, window ends on knots,
// windows long enough for a smooth touch-down and lift-off).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <random>
#include <set>
#include <sstream>

#include "rows/ground_wrench.hpp"
#include "sipline/sip/certify.hpp"
#include "sipline/sip/io.hpp"
#include "sipline/sip/problem.hpp"
#include "sipline/sip/problem_spec.hpp"
#include "test_support.hpp"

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
       "mu must be in (0, 10], got 0"},
      {"{frame: l_sole, window: [0, 1], " + ok_target + ", point: {mu: -0.5}}",
       "contacts[0].point.mu", "mu must be in (0, 10], got -0.5"},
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
      {"{frame: l_hand, window: [0, 1], target: {position: [0, 0, 0]}, point: {friction_model: "
       "wedge}}",
       "contacts[0].point.friction_model",
       "unknown value 'wedge' (expected one of: cone, pyramid)"},
      {"{frame: l_hand, window: [0, 1], target: {position: [0, 0, 0]}, point: {pyramid_sides: 6}}",
       "contacts[0].point.pyramid_sides", "needs friction_model: pyramid"},
      {"{frame: l_hand, window: [0, 1], target: {position: [0, 0, 0]}, point: {friction_model: "
       "pyramid, pyramid_sides: 2}}",
       "contacts[0].point.pyramid_sides", "outside [3, 64]"},
      {"{frame: l_sole, window: [0, 1], " + ok_target +
           ", planar: {friction_model: pyramid, pyramid_sides: 65, polygon: [[0, 0], [1, 0], "
           "[0, 1]]}}",
       "contacts[0].planar.pyramid_sides", "outside [3, 64]"},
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
  EXPECT_THAT(e, HasSubstr("overlaps the window [0, 0.3] of frame 'l_sole' (line 3)"));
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
  const std::vector<std::pair<const char*, std::array<double, 2>>> valid = {
      {"[0, 0.1]", {0.0, 0.1}},
      {"[0.9, 1]", {0.9, 1.0}},
      {"[0.3, 0.8]", {0.3, 0.8}},
      {"[0.30000000000001, 0.8]", {0.3, 0.8}}};
  for (const auto& [window, knots] : valid) {
    // Valid: a window touching 0 or 1 needs one span; an end within 1e-9 of a knot becomes it.
    const std::string yaml =
        base + "  - {frame: l_sole, window: " + window + ", " + target + kSole + "}\n";
    EXPECT_EQ(problemError(yaml), "(no error)") << window;
    const Problem p(parseProblem(yaml, "c.yaml", SIPLINE_SIP_TEST_MODELS));
    ASSERT_EQ(p.contacts().size(), 1U);
    const auto [ua, ub] = p.intervalParameter(p.contacts()[0].first_interval);
    EXPECT_EQ(p.contacts()[0].start, ua) << window;
    EXPECT_NEAR(p.contacts()[0].start, knots[0], 1e-15) << window;
    EXPECT_NEAR(p.contacts()[0].end, knots[1], 1e-15) << window;
    EXPECT_EQ(p.contacts()[0].end, p.intervalParameter(p.contacts()[0].last_interval).second)
        << window;
  }
}

// ---- initial_guess: postures the initial guess passes by ----

TEST(InitialGuess, BadPosturesNameTheFileLineAndKey) {
  const std::string base = std::string(kHrp2) + "initial_guess:\n  postures:\n";
  const struct {
    std::string entries, where, words;
    bool spec;  // the reader's error (else the Problem's, against the robot)
  } cases[] = {
      {"    - {at: 0, posture: {RLEG_JOINT3: 1}}\n", "initial_guess.postures[0].at", "(0, 1]",
       true},
      {"    - {at: 1.5, posture: {RLEG_JOINT3: 1}}\n", "initial_guess.postures[0].at", "1]", true},
      {"    - {at: 0.6, posture: {RLEG_JOINT3: 1}}\n    - {at: 0.4, posture: {RLEG_JOINT3: 1}}\n",
       "initial_guess.postures[1].at", "increasing", true},
      {"    - {posture: {RLEG_JOINT3: 1}}\n", "initial_guess.postures[0].at", "missing", true},
      {"    - {at: 0.5}\n", "initial_guess.postures[0].posture", "missing", true},
      {"    - {at: 0.5, posture: {RLEG_JOINT3: .nan}}\n", "initial_guess.postures[0].posture",
       "NaN", true},
      {"    - {at: 0.5, posture: {RLEG_JOINT3: 1}, hold: true}\n", "initial_guess.postures[0].hold",
       "unknown key", true},
      {"    - {at: 0.5, posture: {RLEG_JOINT9: 1}}\n",
       "initial_guess.postures[0].posture.RLEG_JOINT9", "unknown joint", false},
      {"    - {at: 0.5, posture: {RLEG_JOINT3: 3.5}}\n", "initial_guess.postures[0].posture",
       "outside its limits", false},
      {"    - {at: 1, posture: {RLEG_JOINT3: 1}}\n", "initial_guess.postures[0].posture",
       "needs a free end posture", false},
  };
  for (const auto& c : cases) {
    const std::string yaml = base + c.entries;
    const std::string e = c.spec ? specError(yaml) : problemError(yaml);
    EXPECT_THAT(e, HasSubstr("c.yaml:")) << c.entries;
    EXPECT_THAT(e, HasSubstr("key '" + c.where)) << c.entries << "\n" << e;
    EXPECT_THAT(e, HasSubstr(c.words)) << c.entries << "\n" << e;
    if (!c.spec) {
      EXPECT_EQ(specError(yaml), "(no error)") << c.entries;
    }
  }
  EXPECT_THAT(specError(std::string(kHrp2) + "initial_guess: {postures: {at: 0.5}}\n"),
              HasSubstr("expected a list"));
}

// The guess starts at the start posture, passes near each posture at its instant (the control
// point there), ends at the end posture (or at a posture at 1 when the end is free), and moves
// monotonically in every joint between consecutive postures (a smoothstep per stretch).
TEST(InitialGuess, PassesByThePosturesInOrder) {
  const std::string yaml = std::string(kHrp2) + R"(spline: {order: 5, control_points: 21}
boundary:
  start_posture: {RLEG_JOINT3: 0.6}
  end_at_start_posture: false
initial_guess:
  postures:
    - {at: 0.5, posture: {RLEG_JOINT3: 1.4, LLEG_JOINT3: 0.8}}
    - {at: 1, posture: {RLEG_JOINT3: 1.0}}
)";
  const Problem p(parseProblem(yaml, "c.yaml", SIPLINE_SIP_TEST_MODELS));
  const Eigen::MatrixXd cp = p.controlPoints(p.initialGuess());
  const int r = p.model().jointIndex("RLEG_JOINT3"), l = p.model().jointIndex("LLEG_JOINT3");
  ASSERT_EQ(cp.cols(), 21);
  EXPECT_DOUBLE_EQ(cp(r, 0), 0.6);
  EXPECT_DOUBLE_EQ(cp(r, 10), 1.4);  // u = 10 / 20 = 0.5
  EXPECT_DOUBLE_EQ(cp(l, 10), 0.8);
  EXPECT_DOUBLE_EQ(cp(r, 20), 1.0);  // the free end takes the posture at 1
  EXPECT_DOUBLE_EQ(cp(l, 20), 0.0);  // not named: the start posture's value
  for (int c = 1; c <= 10; ++c) EXPECT_GE(cp(r, c), cp(r, c - 1)) << c;
  for (int c = 11; c <= 20; ++c) EXPECT_LE(cp(r, c), cp(r, c - 1)) << c;
  EXPECT_GT(cp(r, 5), 0.6);
  EXPECT_LT(cp(r, 5), 1.4);
  // Without postures the guess is the start-to-end blend of before.
  const Problem q(
      parseProblem(std::string(kHrp2) + "boundary: {start_posture: {RLEG_JOINT3: 0.6}}\n", "c.yaml",
                   SIPLINE_SIP_TEST_MODELS));
  const Eigen::MatrixXd cq = q.controlPoints(q.initialGuess());
  for (Eigen::Index c = 0; c < cq.cols(); ++c) EXPECT_DOUBLE_EQ(cq(r, c), 0.6) << c;
}

// ---- the wrenches' decision variables (docs/method.md, section 7) ----

// Double support on hrp2_like (rooted at the right sole, the left sole held where it starts) and
// the left hand on a point from u = 0.5 on: 14 control points of order 5, knots at tenths.
const std::string kTwoContacts = std::string(kHrp2) + R"(constraints:
  contact: {frame: r_sole}
contacts:
  - frame: l_sole
    window: [0, 1]
    target: window_start
    planar: {polygon: [[-0.1, -0.05], [0.1, -0.05], [0.1, 0.05], [-0.1, 0.05]]}
  - frame: l_hand
    window: [0.5, 1]
    target: {position: [0.3, 0.2, 0.8]}
    point: {mu: 0.4}
)";

Problem contactProblem(const std::string& yaml = kTwoContacts) {
  return Problem(parseProblem(yaml, "c.yaml", SIPLINE_SIP_TEST_MODELS));
}

TEST(ContactWrenches, OneBlockPerWrenchPointBetweenTheColumnsAndTheDuration) {
  const Problem p = contactProblem();
  Problem plain(parseProblem(std::string(kHrp2) + "constraints:\n  contact: {frame: r_sole}\n",
                             "c.yaml", SIPLINE_SIP_TEST_MODELS));
  ASSERT_EQ(p.contacts().size(), 2u);
  const ExtraContact& sole = p.contacts()[0];
  const ExtraContact& hand = p.contacts()[1];
  // [0, 1]: every basis function meets it and lies in it; [0.5, 1]: the supports of functions
  // 5..13 meet (0.5, 1) ((u_i, u_{i+5}) with u_i = (i - 4) / 10), 9..13 lie in it.
  EXPECT_EQ(sole.wrench_points.size(), 14u);
  EXPECT_EQ(sole.envelope_points.size(), 14u);
  EXPECT_EQ(hand.wrench_points, (std::vector<int>{5, 6, 7, 8, 9, 10, 11, 12, 13}));
  EXPECT_EQ(hand.envelope_points, (std::vector<int>{9, 10, 11, 12, 13}));
  EXPECT_EQ(p.numColumnBlocks(), plain.numColumnBlocks());
  EXPECT_EQ(p.numBlocks(), plain.numBlocks() + 14 + 9);
  EXPECT_EQ(p.numParameters(), plain.numParameters() + 14 * 6 + 9 * 3);
  EXPECT_EQ(p.blockSizes().back(), 1);
  EXPECT_EQ(p.durationBlock(), p.numBlocks() - 1);
  for (std::size_t w = 0; w < sole.wrench_blocks.size(); ++w) {
    EXPECT_EQ(sole.wrench_blocks[w], p.numColumnBlocks() + static_cast<int>(w));
    EXPECT_EQ(p.blockSizes()[static_cast<std::size_t>(sole.wrench_blocks[w])], 6);
  }
  for (int b : hand.wrench_blocks) EXPECT_EQ(p.blockSizes()[static_cast<std::size_t>(b)], 3);
  EXPECT_EQ(sole.row, 0);
  EXPECT_EQ(sole.envelopeRow(), 6);
  EXPECT_EQ(hand.row, 7);
  EXPECT_EQ(p.numContactRows(), 11);
  EXPECT_EQ(p.contactRowNames()[2], "l_sole.Fz");
  EXPECT_EQ(p.contactRowNames()[10], "l_hand.envelope");
  // An interval depends on the wrench points of its span among the contacts in phase there.
  EXPECT_EQ(hand.first_interval, 5);
  EXPECT_EQ(hand.last_interval, 9);
  for (int i = 0; i < p.numIntervals(); ++i) {
    const auto& used = p.intervalBlocks(i);
    EXPECT_EQ(used.back(), p.durationBlock());
    int sole_blocks = 0, hand_blocks = 0;
    for (int b : used) {
      sole_blocks += std::count(sole.wrench_blocks.begin(), sole.wrench_blocks.end(), b);
      hand_blocks += std::count(hand.wrench_blocks.begin(), hand.wrench_blocks.end(), b);
    }
    EXPECT_EQ(sole_blocks, 5) << i;  // K = 5 basis functions on a span
    EXPECT_EQ(hand_blocks, i >= 5 ? 5 : 0) << i;
    EXPECT_TRUE(std::is_sorted(used.begin(), used.end()));
  }
}

TEST(ContactWrenches, BoundsAndTheStaticSplitAsInitialGuess) {
  const Problem p = contactProblem();
  const Eigen::VectorXd x = p.initialGuess(), lo = p.lowerBounds(), hi = p.upperBounds();
  const double mg = p.model().totalMass() * 9.81, unit = p.wrenchUnit();
  // A power of two within a factor sqrt(2) of M g.
  EXPECT_EQ(std::exp2(std::round(std::log2(unit))), unit);
  EXPECT_LE(std::fabs(std::log2(unit / mg)), 0.5);
  const Eigen::MatrixXd w = p.contactControlPoints(x);
  ASSERT_EQ(w.rows(), 11);
  ASSERT_EQ(w.cols(), 14);
  for (const ExtraContact& c : p.contacts()) {
    for (std::size_t k = 0; k < c.wrench_points.size(); ++k) {
      const int b = c.wrench_blocks[k], off = p.blockOffset(b);
      for (int e = 0; e < c.components; ++e) {
        // The normal force cannot pull; the rest is free.
        EXPECT_EQ(lo[off + e], e == 2 ? 0.0 : -std::numeric_limits<double>::infinity());
        EXPECT_EQ(hi[off + e], std::numeric_limits<double>::infinity());
        // One contact besides the root's at the start: half the weight each.
        EXPECT_NEAR(w(c.row + e, c.wrench_points[k]), e == 2 ? 0.5 * mg : 0.0, 1e-12 * mg);
      }
    }
    for (int i = 0; i < 14; ++i) {
      const bool in = std::find(c.envelope_points.begin(), c.envelope_points.end(), i) !=
                      c.envelope_points.end();
      EXPECT_EQ(w(c.envelopeRow(), i), in ? 1.0 : 0.0);
    }
  }
  // Outside its wrench points a contact's wrench is 0.
  for (int i = 0; i < 5; ++i) EXPECT_EQ(w(7 + 2, i), 0.0);
  // The envelope: 0 before the window and at its interior start, 1 on the core.
  const BSpline s = p.contactSpline(x);
  EXPECT_EQ(s.evaluate(0.3, 0)[10], 0.0);
  EXPECT_NEAR(s.evaluate(0.5, 0)[10], 0.0, 1e-15);
  EXPECT_GT(s.evaluate(0.55, 0)[10], 0.0);
  EXPECT_NEAR(s.evaluate(0.95, 0)[10], 1.0, 1e-12);
  EXPECT_NEAR(s.evaluate(0.3, 0)[6], 1.0, 1e-12);  // l_sole: 1 all along
}

TEST(ContactWrenches, DecisionVectorRoundTripAndItsChecks) {
  const Problem p = contactProblem();
  Eigen::VectorXd x = p.initialGuess();
  for (int k = p.blockOffset(p.numColumnBlocks()); k + 1 < x.size(); ++k) x[k] += 0.01 * k;
  const Eigen::MatrixXd cp = p.controlPoints(x), w = p.contactControlPoints(x);
  EXPECT_EQ(p.decisionVector(cp, p.duration(x), w), x);
  const auto error = [&](const Eigen::MatrixXd& m) -> std::string {
    try {
      (void)p.decisionVector(cp, p.duration(x), m);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "(no error)";
  };
  EXPECT_THAT(error(Eigen::MatrixXd()), HasSubstr("expected 11 x 14, got 0 x 0"));
  Eigen::MatrixXd bad = w;
  bad(7 + 2, 0) = 1.0;  // the hand's wrench before its wrench points
  EXPECT_THAT(error(bad), HasSubstr("contact control point (9, 0)"));
  bad = w;
  bad(10, 9) = 0.5;  // an envelope is fixed
  EXPECT_THAT(error(bad), HasSubstr("contact control point (10, 9)"));
}

TEST(ContactWrenches, SolutionFilesCarryTheWrenchesAndTheDigestCoversThem) {
  const Problem p = contactProblem();
  PlanResult r;
  r.x = p.initialGuess();
  r.x[p.blockOffset(p.contacts()[1].wrench_blocks[3]) + 1] = 0.125;
  const std::string path = ::testing::TempDir() + "/contacts_solution.json";
  writeSolution(path, p, r, PlanOptions{});
  const SolutionFile s = readSolution(path);
  EXPECT_EQ(s.contact_rows, p.contactRowNames());
  EXPECT_EQ(s.contact_control_points, p.contactControlPoints(r.x));
  EXPECT_EQ(p.decisionVector(s.control_points, s.duration, s.contact_control_points), r.x);
  const std::string digest = motionDigest(p, r.x);
  EXPECT_EQ(motionDigest(s.problem_hash, s.control_points, s.duration, s.contact_control_points),
            digest);
  // Another wrench, same joints and duration: another motion.
  Eigen::VectorXd y = r.x;
  y[p.blockOffset(p.contacts()[0].wrench_blocks[7]) + 4] += 1e-3;
  EXPECT_NE(motionDigest(p, y), digest);
  // Without contacts the digest is unchanged by the new argument.
  EXPECT_EQ(motionDigest("h", s.control_points, s.duration),
            motionDigest("h", s.control_points, s.duration, Eigen::MatrixXd()));
  // A malformed wrench entry names the file and field.
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  std::string t = text.str();
  const auto at = t.find("\"contact_control_points\"");
  ASSERT_NE(at, std::string::npos);
  const auto open = t.find('[', t.find('[', at) + 1);
  t.insert(open + 1, "\"x\", ");
  const std::string bad_path = ::testing::TempDir() + "/contacts_bad_solution.json";
  std::ofstream(bad_path) << t;
  try {
    (void)readSolution(bad_path);
    ADD_FAILURE() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr(bad_path));
    EXPECT_THAT(e.what(), HasSubstr("contact_control_points"));
  }
}

// ---- the wrenches in the dynamics and the contact rows ----

// kTwoContacts with torque-change rows (d tau / dt takes the wrenches' rates).
std::string withTorqueChange(const std::string& yaml) {
  std::string s = yaml;
  s.replace(s.find("  contact: {frame: r_sole}\n"),
            std::string("  contact: {frame: r_sole}\n").size(),
            "  contact: {frame: r_sole}\n  torque_change: {max: 1.0e4}\n");
  return s;
}

// X: the initial guess with every free joint entry and every wrench entry moved by a
// deterministic pseudo-random amount (joints +-amp rad, wrenches +-0.1 M g, normal forces kept
// >= 0.2 M g), T = 1.5 s.
Eigen::VectorXd shakenX(const Problem& p, double amp, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd x = p.initialGuess();
  for (int b = 0; b < p.numColumnBlocks(); ++b) {
    for (int j = 0; j < p.numJoints(); ++j) x[p.blockOffset(b) + j] += amp * u(rng);
  }
  for (const ExtraContact& c : p.contacts()) {
    for (int b : c.wrench_blocks) {
      for (int e = 0; e < c.components; ++e) {
        x[p.blockOffset(b) + e] = e == 2 ? 0.35 + 0.15 * u(rng) : (e < 3 ? 0.1 : 0.01) * u(rng);
      }
    }
  }
  x[x.size() - 1] = 1.5;
  return x;
}

// Every basis function's value at u in long double (Cox-de Boor), the reference of the wrench
// splines.
std::vector<long double> basisLong(const Eigen::VectorXd& knots, int k, int m, long double u) {
  std::vector<long double> t(static_cast<std::size_t>(knots.size()));
  for (Eigen::Index i = 0; i < knots.size(); ++i) t[static_cast<std::size_t>(i)] = knots[i];
  const int nk = static_cast<int>(t.size());
  std::vector<long double> n(static_cast<std::size_t>(nk - 1), 0.0L);
  int span = -1;
  for (int i = 0; i + 1 < nk; ++i) {
    if (t[i] < t[i + 1] && u >= t[i] && (u < t[i + 1] || (u == t[i + 1] && t[i + 1] == t.back())))
      span = i;
  }
  if (span >= 0) n[static_cast<std::size_t>(span)] = 1.0L;
  for (int d = 2; d <= k; ++d) {
    for (int i = 0; i + d < nk; ++i) {
      long double v = 0.0L;
      if (t[i + d - 1] > t[i]) v += (u - t[i]) / (t[i + d - 1] - t[i]) * n[i];
      if (t[i + d] > t[i + 1]) v += (t[i + d] - u) / (t[i + d] - t[i + 1]) * n[i + 1];
      n[static_cast<std::size_t>(i)] = v;
    }
  }
  n.resize(static_cast<std::size_t>(m));
  return n;
}

// The wrench rows' values at u in long double, from the contact control points.
long double wrenchRowLong(const Problem& p, const Row& row, const Eigen::MatrixXd& w,
                          long double u) {
  const ExtraContact& c = p.contacts()[static_cast<std::size_t>(row.contact)];
  const auto n = basisLong(p.knots(), p.splineOrder(), p.numControlPoints(), u);
  std::array<long double, 6> hat{};
  for (int e = 0; e < c.components; ++e) {
    for (int i = 0; i < p.numControlPoints(); ++i) hat[e] += n[i] * w(c.row + e, i);
  }
  switch (row.type) {
    case RowType::contact_friction:
      return static_cast<long double>(row.mu * row.mu) * hat[2] * hat[2] - hat[0] * hat[0] -
             hat[1] * hat[1];
    case RowType::contact_normal_force:
      return hat[2];
    case RowType::contact_friction_pyramid:
      return row.coef[0] * hat[0] + row.coef[1] * hat[1] + row.coef[2] * hat[2];
    case RowType::contact_torsion: {
      long double e = 0.0L;
      for (std::size_t k = 0; k < 6; ++k) e += row.wrench_coef[k] * hat[k];
      return e;
    }
    default:  // contact_cop
      return row.coef[0] * hat[3] + row.coef[1] * hat[4] + row.coef[2] * hat[2];
  }
}

// Containment: every contact row's rigorous Taylor-model enclosure (orders 5 and 10) holds the
// row's dense samples on every interval of its window (wrench rows in long double from the
// control points, the held pose in double through the dynamics); outside the window the row is
// not evaluated (the whole line) and the certificate has no entry for it there.
TEST(ContactRows, TaylorEnclosuresContainDenseSamplesInTheirPhaseOnly) {
  // The sole with its wrench cone's torsion rows and a CoP margin (contacts[].planar.torsion,
  // cop_margin).
  std::string yaml = kTwoContacts;
  yaml.replace(yaml.find("planar: {"), 9, "planar: {torsion: true, cop_margin: 0.01, ");
  const Problem p = contactProblem(yaml);
  const Eigen::VectorXd x = shakenX(p, 0.05, 7);
  const Eigen::MatrixXd w = p.contactControlPoints(x);
  const double duration = p.duration(x);
  test::Sampler sampler(p, x);
  int checked_types = 0;
  for (int order : builtTaylorOrders()) {
    EvaluateOptions o;
    o.taylor_order = order;
    o.remainder = RemainderMode::rigorous;
    const Evaluation ev = evaluate(p, x, o);
    std::set<RowType> types;
    const int per_interval = test::kDenseSamples / p.numIntervals();
    for (std::size_t r = 0; r < p.rows().size(); ++r) {
      const Row& row = p.rows()[r];
      if (row.contact < 0) continue;
      types.insert(row.type);
      const ExtraContact& c = p.contacts()[static_cast<std::size_t>(row.contact)];
      for (int i = 0; i < p.numIntervals(); ++i) {
        const Interval& enc = ev.enclosures[static_cast<std::size_t>(i)][r];
        if (!c.activeOn(i)) {
          EXPECT_EQ(enc, Interval::whole()) << row.name << " on " << i;
          continue;
        }
        ASSERT_TRUE(std::isfinite(enc.lower()) && std::isfinite(enc.upper())) << row.name;
        const auto [ua, ub] = p.intervalParameter(i);
        for (int k = 0; k <= per_interval; ++k) {
          const long double u = ua + (static_cast<long double>(ub) - ua) * k / per_interval;
          long double v;
          if (row.type == RowType::contact_position || row.type == RowType::contact_rotation) {
            v = sampler.at(static_cast<double>(u) * duration, i).rows[r];
          } else {
            v = wrenchRowLong(p, row, w, u);
          }
          ASSERT_TRUE(v >= enc.lower() && v <= enc.upper())
              << row.name << " order " << order << " interval " << i << " u " << (double)u << ": "
              << (double)v << " outside [" << enc.lower() << ", " << enc.upper() << "]";
        }
      }
    }
    checked_types = static_cast<int>(types.size());
  }
  EXPECT_EQ(checked_types, 6);  // position, rotation, friction, normal force, CoP, torsion
  // The certificate: a contact's rows on its window's intervals only.
  CertifyOptions co;
  co.taylor_order = builtTaylorOrders().front();
  co.max_depth = 1;
  const Certificate cert = certify(p, x, co);
  const auto count = [&](const std::string& name) {
    return std::count_if(cert.entries.begin(), cert.entries.end(),
                         [&](const CertificateEntry& e) { return e.constraint == name; });
  };
  EXPECT_EQ(count("contact_friction[l_sole]"), 10);
  EXPECT_EQ(count("contact_friction[l_hand]"), 5);
  EXPECT_EQ(count("contact_position[l_hand].z"), 5);
  for (const auto& e : cert.entries) {
    if (e.constraint.find("[l_hand]") != std::string::npos) {
      EXPECT_GE(e.interval, 5);
    }
  }
}

// ---- the sole's wrench cone (torsion: true) and the CoP margin (cop_margin) ----

// The twelve faces of torsionFaces, in long double, on a sole off its frame's origin: every
// wrench of four corner forces in the pyramid |f_x|, |f_y| <= mu f_z / sqrt(2) meets them (random
// corner forces), and they are tight: the pure twist of the corners' largest tangential forces,
// m (X + Y) F_z about the centre, meets them; 1e-6 more fails one (docs/method.md section 2).
TEST(Torsion, FacesAreTheWrenchConeOfTheSolesCornerForces) {
  const std::array<double, 4> rect{-0.08, 0.12, -0.06, 0.05};
  const double mu = 0.7, m = mu / std::sqrt(2.0), mi = m * (1.0 - 1e-9);
  const auto faces = detail::torsionFaces(rect, mu);
  const std::array<std::array<long double, 2>, 4> corner{
      {{rect[0], rect[2]}, {rect[1], rect[2]}, {rect[1], rect[3]}, {rect[0], rect[3]}}};
  const auto least = [&](const std::array<long double, 6>& w) {
    long double worst = 1e300L;
    for (const auto& c : faces) {
      long double e = 0.0L;
      for (std::size_t k = 0; k < 6; ++k) e += c[k] * w[k];
      worst = std::min(worst, e);
    }
    return worst;
  };
  std::mt19937 rng(33u);
  std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.0, 1.0);
  for (int s = 0; s < 2000; ++s) {
    std::array<long double, 6> w{};
    for (const auto& c : corner) {
      const long double fz = pos(rng), fx = mi * fz * u(rng), fy = mi * fz * u(rng);
      w[0] += fx, w[1] += fy, w[2] += fz;
      w[3] += c[1] * fz, w[4] -= c[0] * fz, w[5] += c[0] * fy - c[1] * fx;
    }
    ASSERT_GE(least(w), -1e-15L * w[2]) << "sample " << s;
  }
  const long double cx = 0.02L, cy = -0.005L, twist = m * (0.1L + 0.055L);
  for (const long double sign : {1.0L, -1.0L}) {
    // F = (0, 0, 1) at the centre c: M = c x F = (c_y, -c_x, 0), plus the twist about the normal.
    EXPECT_GE(least({0.0L, 0.0L, 1.0L, cy, -cx, sign * twist * (1.0L - 1e-6L)}), 0.0L);
    EXPECT_LT(least({0.0L, 0.0L, 1.0L, cy, -cx, sign * twist * (1.0L + 1e-6L)}), 0.0L);
  }
}

TEST(Torsion, RowsAndMarginsOfTheRootAndThePlanarContacts) {
  std::string yaml = kTwoContacts;
  yaml.replace(yaml.find("contact: {frame: r_sole}"), 24,
               "contact: {frame: r_sole, torsion: true, cop_margin: 0.02}");
  yaml.replace(yaml.find("planar: {"), 9, "planar: {torsion: true, cop_margin: 0.01, ");
  const Problem p = contactProblem(yaml);
  const Problem plain = contactProblem();
  int root = 0, sole = 0;
  for (const Row& r : p.rows()) {
    root += r.type == RowType::torsion;
    sole += r.type == RowType::contact_torsion;
    if (r.type == RowType::torsion) {
      EXPECT_EQ(r.name.rfind("torsion.", 0), 0u) << r.name;
    }
    if (r.type == RowType::contact_torsion) {
      EXPECT_EQ(r.name.rfind("contact_torsion[l_sole].", 0), 0u) << r.name;
    }
  }
  EXPECT_EQ(root, 12);
  EXPECT_EQ(sole, 12);
  // The root's ZMP bounds move in by the margin (the sole itself stays: the spec's ranges).
  EXPECT_DOUBLE_EQ(p.rows()[test::rowIndex(p, "zmp_x_min")].zmp_bound, -0.1 + 0.02);
  EXPECT_DOUBLE_EQ(p.rows()[test::rowIndex(p, "zmp_y_max")].zmp_bound, 0.05 - 0.02);
  EXPECT_DOUBLE_EQ(p.spec().constraints.contact.zmp_x_min, -0.1);
  // Each CoP edge's F_z coefficient moves by the margin (unit edge directions).
  for (int e = 0; e < 4; ++e) {
    const std::string name = "contact_cop[l_sole]." + std::to_string(e);
    EXPECT_NEAR(p.rows()[test::rowIndex(p, name)].coef[2],
                plain.rows()[test::rowIndex(plain, name)].coef[2] - 0.01, 1e-15);
  }
}

TEST(Torsion, BadMarginsAndPolygonsNameTheFileLineAndKey) {
  const std::string root = std::string(kHrp2) + "constraints:\n  contact: {frame: r_sole, ";
  const struct {
    std::string text, where, words;
  } cases[] = {
      {root + "cop_margin: 0.05}\n", "constraints.contact.cop_margin",
       "less than half the ZMP range's narrower side (0.05 m), got 0.05"},
      {root + "cop_margin: -0.001}\n", "constraints.contact.cop_margin", "outside"},
      {root + "cop_margin: .nan}\n", "constraints.contact.cop_margin", "NaN"},
      {root + "torsion: maybe}\n", "constraints.contact.torsion", "torsion"},
      {std::string(kHrp2) +
           "contacts:\n  - {frame: l_sole, window: [0, 1], target: window_start, planar: "
           "{cop_margin: 0.05, polygon: [[-0.1, -0.05], [0.1, -0.05], [0.1, 0.05], [-0.1, "
           "0.05]]}}\n",
       "contacts[0].planar.cop_margin", "nearest edge (0.05 m), got 0.05"},
      {std::string(kHrp2) +
           "contacts:\n  - {frame: l_sole, window: [0, 1], target: window_start, planar: "
           "{torsion: true, polygon: [[0, 0], [0.1, 0], [0, 0.1]]}}\n",
       "contacts[0].planar.torsion", "rectangular polygon"},
      {std::string(kHrp2) +
           "contacts:\n  - {frame: l_sole, window: [0, 1], target: window_start, planar: "
           "{torsion: true, polygon: [[0, 0], [0.1, 0.02], [0.1, 0.1], [0, 0.1]]}}\n",
       "contacts[0].planar.torsion", "sides along the frame's x and y axes"},
      {std::string(kHrp2) +
           "contacts:\n  - {frame: l_hand, window: [0, 1], target: {position: [0, 0, 0]}, "
           "point: {torsion: true}}\n",
       "contacts[0].point.torsion", "unknown key"},
  };
  for (const auto& c : cases) {
    const std::string e = specError(c.text);
    EXPECT_THAT(e, HasSubstr("c.yaml:")) << c.text;
    EXPECT_THAT(e, HasSubstr("key '" + c.where + "'")) << c.text << "\n" << e;
    EXPECT_THAT(e, HasSubstr(c.words)) << c.text << "\n" << e;
  }
}

// ---- the linear friction pyramid (friction_model: pyramid, docs/method.md section 2) ----

// kTwoContacts with the pyramid for the root (5 faces), the sole (the default 4) and the hand (7).
std::string withPyramids(std::string s) {
  s.replace(s.find("contact: {frame: r_sole}"), 24,
            "contact: {frame: r_sole, friction: 0.6, friction_model: pyramid, pyramid_sides: 5}");
  s.replace(s.find("planar: {"), 9, "planar: {mu: 0.8, friction_model: pyramid, ");
  s.replace(s.find("point: {mu: 0.4}"), 16,
            "point: {mu: 0.4, friction_model: pyramid, pyramid_sides: 7}");
  return s;
}

// The faces replace the cone's row, one row per face; each face is a unit normal in the
// tangential plane at distance mu cos(pi / n) (1 - 1e-12) F_z from the axis; in long double the
// pyramid lies inside the cone (every wrench that passes all faces passes the cone; a pyramid's
// corner, the farthest it admits, lies on the cone) and holds the inscribed circle of its faces.
TEST(FrictionPyramid, FacesReplaceTheConeAndLieInsideIt) {
  const Problem p = contactProblem(withPyramids(kTwoContacts));
  std::map<std::string, std::vector<const Row*>> faces;  // by contact: root "", or the frame
  for (const Row& r : p.rows()) {
    EXPECT_NE(r.type, RowType::friction) << r.name;
    EXPECT_NE(r.type, RowType::contact_friction) << r.name;
    if (r.type == RowType::friction_pyramid) faces[""].push_back(&r);
    if (r.type == RowType::contact_friction_pyramid) {
      faces[r.name.substr(r.name.find('[') + 1, r.name.find(']') - r.name.find('[') - 1)].push_back(
          &r);
    }
  }
  ASSERT_EQ(faces.size(), 3u);
  const std::map<std::string, std::pair<int, double>> expect = {
      {"", {5, 0.6}}, {"l_sole", {4, 0.8}}, {"l_hand", {7, 0.4}}};
  EXPECT_EQ(faces[""][0]->name, "friction_pyramid.0");
  EXPECT_EQ(faces["l_hand"][6]->name, "contact_friction_pyramid[l_hand].6");
  std::mt19937 rng(3u);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const auto& [name, rows] : faces) {
    const auto [n, mu] = expect.at(name);
    ASSERT_EQ(static_cast<int>(rows.size()), n) << name;
    const long double pi = std::numbers::pi_v<long double>;
    const long double inner = mu * std::cos(pi / n);
    for (int k = 0; k < n; ++k) {
      const Row& r = *rows[static_cast<std::size_t>(k)];
      EXPECT_EQ(r.component, k);
      EXPECT_NEAR(std::hypot(r.coef[0], r.coef[1]), 1.0, 1e-15) << r.name;
      EXPECT_NEAR(std::atan2(-r.coef[1], -r.coef[0]),
                  std::remainder(2.0 * std::numbers::pi * k / n, 2.0 * std::numbers::pi), 1e-14);
      EXPECT_LT(r.coef[2], static_cast<double>(inner));
      EXPECT_NEAR(r.coef[2], static_cast<double>(inner), 1e-11 * mu);
    }
    const auto passes = [&](long double fx, long double fy, long double fz) {
      for (const Row* r : rows) {
        if (r->coef[0] * fx + r->coef[1] * fy + r->coef[2] * fz < 0.0L) return false;
      }
      return true;
    };
    int admitted = 0;
    for (int s = 0; s < 20000; ++s) {
      const long double fz = 0.5L + 0.5L * u(rng);
      const long double fx = 1.2L * mu * fz * u(rng), fy = 1.2L * mu * fz * u(rng);
      if (!passes(fx, fy, fz)) continue;
      ++admitted;
      ASSERT_GE(mu * mu * fz * fz - fx * fx - fy * fy, 0.0L)
          << name << " " << (double)fx << ", " << (double)fy << ", " << (double)fz;
    }
    EXPECT_GT(admitted, 2000) << name;
    for (int k = 0; k < n; ++k) {
      // A corner (between faces k and k + 1) on the cone, scaled in by 1e-9: admitted; scaled
      // out by 1e-9: refused. The inscribed circle, shrunk by 1e-9: admitted all round.
      const long double a = 2.0L * pi * (k + 0.5L) / n;
      const long double rc = mu, rin = inner;
      EXPECT_TRUE(passes((1 - 1e-9L) * rc * std::cos(a), (1 - 1e-9L) * rc * std::sin(a), 1.0L));
      EXPECT_FALSE(passes((1 + 1e-9L) * rc * std::cos(a), (1 + 1e-9L) * rc * std::sin(a), 1.0L));
      for (int j = 0; j < 16; ++j) {
        const long double b = 2.0L * pi * j / 16;
        EXPECT_TRUE(passes((1 - 1e-9L) * rin * std::cos(b), (1 - 1e-9L) * rin * std::sin(b), 1.0L));
      }
    }
  }
  // The root's keys are checked as an extra contact's.
  const std::string root = std::string(kHrp2) + "constraints:\n  contact: {frame: r_sole, ";
  EXPECT_THAT(specError(root + "pyramid_sides: 4}\n"),
              HasSubstr("key 'constraints.contact.pyramid_sides': pyramid_sides needs "
                        "friction_model: pyramid"));
  EXPECT_THAT(specError(root + "friction_model: cones}\n"),
              HasSubstr("key 'constraints.contact.friction_model': unknown value 'cones'"));
  // The cone again by default, and a friction range takes its least mu on the pyramid's faces.
  const Problem cone = contactProblem();
  EXPECT_EQ(std::count_if(cone.rows().begin(), cone.rows().end(),
                          [](const Row& r) { return r.type == RowType::contact_friction; }),
            2);
  const Problem ranged = contactProblem(withPyramids(kTwoContacts) +
                                        "uncertain:\n  friction:\n    - {contact: l_hand, mu: "
                                        "[0.3, 0.5]}\n    - {contact: r_sole, mu: [0.5, 0.7]}\n");
  for (const Row& r : ranged.rows()) {
    if (r.type == RowType::contact_friction_pyramid &&
        r.name.find("[l_hand]") != std::string::npos) {
      EXPECT_NEAR(r.coef[2], 0.3 * std::cos(std::numbers::pi / 7), 1e-12) << r.name;
    }
    if (r.type == RowType::friction_pyramid) {
      EXPECT_NEAR(r.coef[2], 0.5 * std::cos(std::numbers::pi / 5), 1e-12) << r.name;
    }
  }
}

// Containment: the faces' rigorous Taylor-model enclosures (orders 5 and 10) hold their dense
// samples on every interval of their phase: an extra contact's faces in long double from the
// control points, the root's on the ground wrench of the double dynamics (as the cone's rows).
TEST(FrictionPyramid, TaylorEnclosuresContainDenseSamples) {
  const Problem p = contactProblem(withPyramids(kTwoContacts));
  const Eigen::VectorXd x = shakenX(p, 0.05, 11);
  const Eigen::MatrixXd w = p.contactControlPoints(x);
  const double duration = p.duration(x);
  test::Sampler sampler(p, x);
  int checked = 0;
  for (int order : builtTaylorOrders()) {
    EvaluateOptions o;
    o.taylor_order = order;
    o.remainder = RemainderMode::rigorous;
    const Evaluation ev = evaluate(p, x, o);
    const int per_interval = test::kDenseSamples / p.numIntervals();
    for (std::size_t r = 0; r < p.rows().size(); ++r) {
      const Row& row = p.rows()[r];
      if (row.type != RowType::friction_pyramid && row.type != RowType::contact_friction_pyramid)
        continue;
      for (int i = 0; i < p.numIntervals(); ++i) {
        const Interval& enc = ev.enclosures[static_cast<std::size_t>(i)][r];
        if (row.contact >= 0 && !p.contacts()[static_cast<std::size_t>(row.contact)].activeOn(i)) {
          EXPECT_EQ(enc, Interval::whole()) << row.name << " on " << i;
          continue;
        }
        ASSERT_TRUE(std::isfinite(enc.lower()) && std::isfinite(enc.upper())) << row.name;
        const auto [ua, ub] = p.intervalParameter(i);
        for (int k = 0; k <= per_interval; ++k) {
          const long double uu = ua + (static_cast<long double>(ub) - ua) * k / per_interval;
          const long double v = row.contact >= 0
                                    ? wrenchRowLong(p, row, w, uu)
                                    : sampler.at(static_cast<double>(uu) * duration, i).rows[r];
          ASSERT_TRUE(v >= enc.lower() && v <= enc.upper())
              << row.name << " order " << order << " interval " << i << " u " << (double)uu << ": "
              << (double)v << " outside [" << enc.lower() << ", " << enc.upper() << "]";
          ++checked;
        }
      }
    }
  }
  EXPECT_GT(checked, 12 * test::kDenseSamples * static_cast<int>(builtTaylorOrders().size()));
  // The certificate: every face an entry per interval of its phase (root all along, the hand on
  // its 5 intervals).
  CertifyOptions co;
  co.taylor_order = builtTaylorOrders().front();
  co.max_depth = 1;
  const Certificate cert = certify(p, x, co);
  const auto count = [&](const std::string& kind) {
    return std::count_if(cert.entries.begin(), cert.entries.end(),
                         [&](const CertificateEntry& e) { return e.kind == kind; });
  };
  EXPECT_EQ(count("friction_pyramid"), 5 * 10);
  EXPECT_EQ(count("contact_friction_pyramid"), 4 * 10 + 7 * 5);
  EXPECT_EQ(count("friction") + count("contact_friction"), 0);
}

// The root's wrench is what remains: with the wrenches acting, the root rows read the ground
// wrench of the motion without them minus every contact's wrench s w^ carried to the sole frame
// (forward kinematics in double at the instant), to 1e-9 of M g.
TEST(ContactDynamics, TheRootWrenchIsWhatTheContactsLeave) {
  const Problem p = contactProblem();
  const Problem alone(
      parseProblem(std::string(kHrp2) + "constraints:\n  contact: {frame: r_sole}\n", "c.yaml",
                   SIPLINE_SIP_TEST_MODELS));
  const Eigen::VectorXd x = shakenX(p, 0.05, 11);
  const Eigen::VectorXd xa = alone.decisionVector(p.controlPoints(x), p.duration(x));
  test::Sampler with(p, x), without(alone, xa);
  const BSpline joints = p.spline(x), wrenches = p.contactSpline(x);
  const double mg = p.model().totalMass() * 9.81, duration = p.duration(x);
  const Placement<double>& sole = p.solePlacement();
  const int fz = test::rowIndex(p, "normal_force"), zx = test::rowIndex(p, "zmp_x_min"),
            zy = test::rowIndex(p, "zmp_y_min"), fr = test::rowIndex(p, "friction");
  ASSERT_GE(fz, 0);
  Data<double> data(p.model());
  for (double t : {0.0, 0.2, 0.61, 0.75, 1.1, 1.5}) {
    const double u = t / duration;
    forwardKinematics(p.model(), data, joints.evaluateAtTime(t, duration, 0));
    updateFramePlacements(p.model(), data);
    const Eigen::VectorXd cw = wrenches.evaluateAtTime(t, duration, 0);
    Eigen::Vector3d f = Eigen::Vector3d::Zero(), n = Eigen::Vector3d::Zero();
    for (const ExtraContact& c : p.contacts()) {
      if (!c.activeAt(u)) continue;
      const Placement<double>& pl = data.frame_placements[static_cast<std::size_t>(c.frame)];
      const double s = cw[c.envelopeRow()];
      Eigen::Vector3d fc(cw[c.row], cw[c.row + 1], cw[c.row + 2]), nc = Eigen::Vector3d::Zero();
      if (c.components == 6) nc = Eigen::Vector3d(cw[c.row + 3], cw[c.row + 4], cw[c.row + 5]);
      const Eigen::Vector3d fr0 = pl.rotation * (s * fc);
      f += fr0;
      n += pl.rotation * (s * nc) + pl.translation.cross(fr0);
    }
    // ... carried to the sole frame's axes, about its origin.
    const Eigen::Vector3d F = sole.rotation.transpose() * f;
    const Eigen::Vector3d M = sole.rotation.transpose() * (n - sole.translation.cross(f));
    const auto& a = without.at(t).rows;
    const auto& b = with.at(t).rows;
    const double fz0 = a[fz], my0 = -(a[zx] + p.rows()[zx].zmp_bound * a[fz]);
    const double mx0 = a[zy] + p.rows()[zy].zmp_bound * a[fz];
    EXPECT_NEAR(b[fz], fz0 - F.z(), 1e-9 * mg) << t;
    EXPECT_NEAR(-(b[zx] + p.rows()[zx].zmp_bound * b[fz]), my0 - M.y(), 1e-9 * mg) << t;
    EXPECT_NEAR(b[zy] + p.rows()[zy].zmp_bound * b[fz], mx0 - M.x(), 1e-9 * mg) << t;
    (void)fr;
  }
  // Static double support at the start posture with the initial split: the root carries what
  // the left sole does not, M g / 2 (both soles flat on the ground).
  const Eigen::VectorXd x0 = p.initialGuess();
  test::Sampler still(p, x0);
  EXPECT_NEAR(still.at(0.7).rows[fz], 0.5 * mg, 1e-9 * mg);
}

// d tau / dt with the wrenches acting includes their rates (s' w^ + s w^'): the torque-change
// rows match central differences of the torque rows in time, across the hand's touch-down.
TEST(ContactDynamics, TorqueChangeIncludesTheWrenchRates) {
  const Problem p = contactProblem(withTorqueChange(kTwoContacts));
  ASSERT_TRUE(p.needsTorqueDerivative());
  const Eigen::VectorXd x = shakenX(p, 0.05, 3);
  test::Sampler s(p, x);
  const double duration = p.duration(x), h = 1e-5;
  int compared = 0;
  for (std::size_t r = 0; r < p.rows().size(); ++r) {
    const Row& row = p.rows()[r];
    if (row.type != RowType::torque_change) continue;
    const int tau_row = test::rowIndex(p, "torque[" + p.model().joints()[row.joint].name + "]");
    ASSERT_GE(tau_row, 0);
    // Off the knots (tenths): the two spans' polynomials meet there only to rounding, and a central
    // difference straddling a knot divides that by 2 h.
    for (double u : {0.33, 0.47, 0.57, 0.66, 0.87}) {  // the hand's window starts at 0.5
      const double t = u * duration;
      const double fd = (s.at(t + h).rows[tau_row] - s.at(t - h).rows[tau_row]) / (2 * h);
      const double v = s.at(t).rows[r];
      EXPECT_NEAR(v, fd, 1e-5 * std::max(1.0, std::fabs(v)) + 1e-4) << row.name << " u " << u;
      ++compared;
    }
  }
  EXPECT_GT(compared, 20);
}

// A certificate case with a witness: a hand pushing sideways beyond its cone is found violated
// on the hand's window, with a double sample outside the bounds; the left sole's rows of the
// still posture with the static split are proven.
TEST(ContactRows, CertificateProvesTheStillSoleAndFindsTheSlippingHand) {
  const Problem p = contactProblem();
  Eigen::VectorXd x = p.initialGuess();
  for (int b : p.contacts()[1].wrench_blocks) x[p.blockOffset(b) + 0] = 0.5;  // Fx about Fz
  CertifyOptions co;
  co.taylor_order = builtTaylorOrders().front();
  const Certificate cert = certify(p, x, co);
  int sole = 0, slipping = 0;
  for (const auto& e : cert.entries) {
    if (e.constraint.find("[l_sole]") != std::string::npos) {
      EXPECT_EQ(e.status, Status::proven) << e.constraint << " on " << e.interval;
      ++sole;
    }
    if (e.constraint == "contact_friction[l_hand]") {
      ++slipping;
      EXPECT_EQ(e.status, Status::violated) << e.interval;
      EXPECT_GE(e.witness_time, e.t0);
      EXPECT_LE(e.witness_time, e.t1);
      EXPECT_LT(e.witness_value, 0.0);
    }
  }
  EXPECT_EQ(sole, 10 * (3 + 9 + 1 + 1 + 4));  // position, rotation, friction, normal, 4 edges
  EXPECT_EQ(slipping, 5);
}

// ---- the contact-wrench objective term ----

// objective.contact_wrench_weight: w_W / ((M g)^2 T0) * integral of |f|^2 + |n|^2 / l^2 over every
// contact's wrench s w^ (here without a root contact, so the extra contacts' only), against
// composite Simpson in long double on the wrench splines (Cox-de Boor) at 2001 instants; the
// optimiser's interval blocks integrate the same term (their objective residuals' squares).
TEST(ContactObjective, TheWrenchTermIsTheDocumentedIntegral) {
  std::string yaml = kTwoContacts;
  yaml.replace(yaml.find("constraints:\n  contact: {frame: r_sole}\n"),
               std::string("constraints:\n  contact: {frame: r_sole}\n").size(),
               "objective: {type: none, weight: 2.0, contact_wrench_weight: 3.0}\n"
               "duration: {min: 1.0, max: 3.0, initial: 1.25}\n");
  const Problem p = contactProblem(yaml);
  ASSERT_EQ(p.numObjectiveFactors(), 6 + 3);
  const Eigen::VectorXd x = shakenX(p, 0.05, 5);
  const Eigen::MatrixXd w = p.contactControlPoints(x);
  const double mg = p.model().totalMass() * 9.81, duration = p.duration(x);
  const long double l2 = 0.1L * 0.1L + 0.05L * 0.05L;  // largest vertex distance, squared
  const int n = 2000;
  long double sum = 0.0L;
  for (int k = 0; k <= n; ++k) {
    const long double u = static_cast<long double>(k) / n;
    const auto b = basisLong(p.knots(), p.splineOrder(), p.numControlPoints(), u);
    long double f = 0.0L;
    for (const ExtraContact& c : p.contacts()) {
      if (!c.activeAt(static_cast<double>(u))) continue;
      long double s = 0.0L;
      for (int i = 0; i < p.numControlPoints(); ++i) s += b[i] * w(c.envelopeRow(), i);
      for (int e = 0; e < c.components; ++e) {
        long double hat = 0.0L;
        for (int i = 0; i < p.numControlPoints(); ++i) hat += b[i] * w(c.row + e, i);
        f += (s * hat) * (s * hat) / (e < 3 ? 1.0L : l2);
      }
    }
    sum += (k == 0 || k == n ? 1 : (k % 2 == 1 ? 4 : 2)) * f;
  }
  const long double integral = sum * duration / n / 3.0L;
  const double expected = static_cast<double>(3.0L / (mg * mg * 1.25L) * integral);
  EvaluateOptions o;
  o.taylor_order = builtTaylorOrders().back();
  o.remainder = RemainderMode::none;
  // evaluate integrates the polynomial part of the order-N square (documented): s w^ is of
  // degree 2 (K - 1) per span, its square beyond order 10, so close, not exact.
  const double got = evaluate(p, x, o).objective;
  EXPECT_GT(expected, 0.0);
  EXPECT_NEAR(got, expected, 1e-2 * expected);
  // The same polynomial in every remainder mode, so the same objective. The hand's window [0.5, 1]
  // leaves its wrench factors the constant 0 before 0.5, whose square's rigorous remainder is not
  // exactly 0: they once reached TaylorModel::integral without a time domain (issue 30).
  for (const RemainderMode mode : {RemainderMode::truncation, RemainderMode::rigorous}) {
    o.remainder = mode;
    double in_mode = 0.0;
    ASSERT_NO_THROW(in_mode = evaluate(p, x, o).objective);
    EXPECT_EQ(in_mode, got);
  }
  o.remainder = RemainderMode::none;
  // The optimiser's objective residuals: |r|^2 / 2 summed over the intervals is the same
  // integral (objective scale 1), exactly: the interpolant of s w^ is s w^ itself.
  double residual = 0.0;
  for (int i = 0; i < p.numIntervals(); ++i) {
    detail::ResidualOptions ro;
    ro.taylor_order = builtTaylorOrders().back();
    const auto block = detail::makeIntervalResidual(p, i, ro, nullptr);
    std::vector<const double*> params;
    for (int b : block->blocks()) params.push_back(x.data() + p.blockOffset(b));
    std::vector<double> v(static_cast<std::size_t>(block->numRows()));
    ASSERT_TRUE(block->evaluate(params, v.data(), nullptr));
    for (int r = 0; r < block->numRows(); ++r) {
      if (block->kind(r) == detail::RowKind::objective) residual += 0.5 * v[r] * v[r];
    }
  }
  EXPECT_NEAR(residual, expected, 1e-6 * expected);
}

TEST(ContactObjective, TheRootsWrenchCountsAndBadSettingsAreRefused) {
  std::string yaml = kTwoContacts + "objective: {contact_wrench_weight: 1.0}\n";
  const Problem p = contactProblem(yaml);
  // The root's 6 components (l = the farthest corner of its ZMP rectangle), then the contacts'.
  ASSERT_EQ(p.objectiveWrenchFactors().size(), 6u + 6u + 3u);
  const auto& f = p.objectiveWrenchFactors();
  const double mg = p.model().totalMass() * 9.81;
  const double gain = std::sqrt(1.0 / (mg * mg * p.spec().duration.initial));
  EXPECT_EQ(f[0].contact, -1);
  EXPECT_NEAR(f[0].gain, gain, 1e-15 * gain);
  EXPECT_NEAR(f[3].gain, gain / std::hypot(0.1, 0.05), 1e-12 * gain);
  EXPECT_EQ(f[6].contact, 0);
  EXPECT_NEAR(f[9].gain, gain / std::hypot(0.1, 0.05), 1e-12 * gain);
  EXPECT_EQ(f[12].contact, 1);
  EXPECT_EQ(p.numObjectiveFactors(), static_cast<int>(p.objectiveJoints().size()) + 15);
  const auto error = [](const std::string& text) {
    try {
      contactProblem(text);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_THAT(error(std::string(kHrp2) + "objective: {contact_wrench_weight: 1.0}\n"),
              HasSubstr("objective.contact_wrench_weight"));
  EXPECT_THAT(error(std::string(kHrp2) + "objective: {contact_wrench_weight: 1.0}\n"),
              HasSubstr("needs extra contacts"));
  EXPECT_THAT(error(kTwoContacts + "objective: {weight: 0, contact_wrench_weight: 1.0}\n"),
              HasSubstr("objective.weight > 0"));
  EXPECT_THAT(error(kTwoContacts + "objective: {contact_wrench_weight: -1}\n"),
              HasSubstr("objective.contact_wrench_weight"));
  EXPECT_EQ(error(kTwoContacts + "objective: {contact_wrench_weight: 0}\n"), "(no error)");
}

}  // namespace
}  // namespace sipline::sip
