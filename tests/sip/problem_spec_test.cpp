// Problem files: every error names the file, line and key; defaults and values are read right.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sipline/sip/options.hpp>
#include <sipline/sip/problem_spec.hpp>

#include <algorithm>
#include <fstream>
#include <sstream>

namespace {

using sipline::sip::builtTaylorOrders;
using sipline::sip::CertifyOptions;
using sipline::sip::checkTaylorOrder;
using sipline::sip::EvaluateOptions;
using sipline::sip::kDefaultTaylorOrder;
using sipline::sip::parseProblem;
using sipline::sip::PlanOptions;
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;

const char* kMinimal = R"(robot:
  urdf: robot.urdf
  root: base
)";

std::string errorOf(const std::string& yaml) {
  try {
    parseProblem(yaml, "p.yaml", "/tmp");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(ProblemSpec, MinimalFileGetsDefaults) {
  const auto p = parseProblem(kMinimal, "p.yaml", "/data");
  EXPECT_EQ(p.robot.urdf, "/data/robot.urdf");
  EXPECT_EQ(p.robot.root_link, "base");
  EXPECT_EQ(p.spline.order, 5);
  EXPECT_EQ(p.spline.control_points, 14);
  // The default order is a built one (10 in the default build; with -DSIPLINE_SIP_ORDERS=5 a
  // problem without `order:` runs at 5 instead of being refused).
  EXPECT_EQ(p.evaluate.taylor_order, kDefaultTaylorOrder);
  EXPECT_EQ(p.certify.taylor_order, kDefaultTaylorOrder);
  EXPECT_EQ(p.plan.certification.taylor_order, kDefaultTaylorOrder);
  EXPECT_NO_THROW(checkTaylorOrder(kDefaultTaylorOrder, "default"));
  EXPECT_EQ(PlanOptions{}.taylor_order, kDefaultTaylorOrder);
  EXPECT_EQ(p.plan.taylor_order, kDefaultTaylorOrder);
  const std::vector<int>& built = builtTaylorOrders();
  if (std::find(built.begin(), built.end(), 10) != built.end()) {
    EXPECT_EQ(kDefaultTaylorOrder, 10);
  }
  EXPECT_EQ(p.evaluate.remainder, sipline::RemainderMode::rigorous);
  EXPECT_TRUE(p.boundary.rest_at_start);
  EXPECT_FALSE(p.constraints.contact.enabled);
  EXPECT_EQ(p.plan.jacobian, sipline::sip::JacobianMode::automatic);
  EXPECT_EQ(p.plan.alm.line_search, sipline::sip::LineSearch::bisection);
  EXPECT_EQ(p.text, kMinimal);
}

TEST(ProblemSpec, ReadsEverySection) {
  const std::string yaml = std::string(kMinimal) + R"(spline: {order: 4, control_points: 9}
duration: {min: 1, max: 2, initial: 1.5}
boundary:
  start_posture: {j1: 0.25}
  fix_start_posture: false
constraints:
  joint_limits: {acceleration: 12}
  torque_limits: {scale: 0.5, limits: {j1: 30}}
  torque_change: {joints: [j1], max: 100}
  contact: {frame: sole, friction: 0.5, zmp_x: [-0.1, 0.2]}
  hold_pose: [{frame: hand, position_tolerance: 0.01}]
  frame_box: [{frame: foot, min: [-1, -1, 0], max: [1, 1, 1]}]
  at_instants: [{frame: foot, at: 0.5, velocity: [0.5, free, null]}]
objective: {type: torque_squared, weight: 2}
evaluation: {method: grid, order: 5, remainder: none, grid_points: 20}
solver: {max_outer_iterations: 3, jacobian: jet, line_search: cubic}
certification: {max_depth: 2}
)";
  const auto p = parseProblem(yaml, "p.yaml", ".");
  EXPECT_EQ(p.spline.order, 4);
  EXPECT_DOUBLE_EQ(p.duration.initial, 1.5);
  EXPECT_DOUBLE_EQ(p.boundary.start_posture.at("j1"), 0.25);
  EXPECT_FALSE(p.boundary.fix_start_posture);
  EXPECT_DOUBLE_EQ(p.constraints.joint_limits.acceleration, 12.0);
  EXPECT_DOUBLE_EQ(p.constraints.torque_limits.override_limits.at("j1"), 30.0);
  EXPECT_EQ(p.constraints.torque_change.joints.size(), 1u);
  EXPECT_DOUBLE_EQ(p.constraints.contact.zmp_x_max, 0.2);
  ASSERT_EQ(p.constraints.at_instants.size(), 1u);
  const auto& v = *p.constraints.at_instants[0].velocity;
  EXPECT_DOUBLE_EQ(v[0], 0.5);
  EXPECT_TRUE(std::isnan(v[1]));
  EXPECT_TRUE(std::isnan(v[2]));
  EXPECT_EQ(p.objective.type, sipline::sip::ObjectiveType::torque_squared);
  EXPECT_EQ(p.evaluate.method, sipline::sip::EvaluationMethod::grid);
  EXPECT_EQ(p.plan.method, sipline::sip::EvaluationMethod::grid);
  EXPECT_EQ(p.plan.grid_points, 20);
  EXPECT_EQ(p.plan.alm.max_outer_iterations, 3);
  EXPECT_EQ(p.plan.jacobian, sipline::sip::JacobianMode::jet);
  EXPECT_EQ(p.plan.alm.line_search, sipline::sip::LineSearch::cubic);
  EXPECT_EQ(p.certify.max_depth, 2);
  EXPECT_EQ(p.plan.certification.max_depth, 2);
}

TEST(ProblemSpec, UnknownTopLevelKeyNamesKeyAndLine) {
  const std::string e = errorOf(std::string(kMinimal) + "frobnicate: 3\n");
  EXPECT_THAT(e, HasSubstr("p.yaml:4:1"));
  EXPECT_THAT(e, HasSubstr("'frobnicate'"));
  EXPECT_THAT(e, HasSubstr("unknown key"));
}

TEST(ProblemSpec, UnknownNestedKey) {
  const std::string e = errorOf(std::string(kMinimal) +
                                "constraints:\n  contact:\n    frame: s\n    frictoin: 0.3\n");
  EXPECT_THAT(e, HasSubstr("constraints.contact.frictoin"));
  EXPECT_THAT(e, HasSubstr(":7:"));
}

TEST(ProblemSpec, MissingRequiredKey) {
  EXPECT_THAT(errorOf("robot:\n  urdf: a.urdf\n"), HasSubstr("robot.root"));
  EXPECT_THAT(errorOf("spline: {order: 5}\n"), HasSubstr("'robot'"));
}

TEST(ProblemSpec, WrongTypes) {
  EXPECT_THAT(errorOf(std::string(kMinimal) + "spline: {order: five}\n"),
              HasSubstr("expected an integer"));
  EXPECT_THAT(errorOf(std::string(kMinimal) + "duration: {min: [1]}\n"),
              HasSubstr("expected a number"));
  EXPECT_THAT(errorOf(std::string(kMinimal) + "boundary: {rest_at_start: maybe}\n"),
              HasSubstr("expected true or false"));
  EXPECT_THAT(errorOf(std::string(kMinimal) + "constraints: {hold_pose: {frame: x}}\n"),
              HasSubstr("expected a list"));
}

TEST(ProblemSpec, ACommaOutsideAFlowCollectionIsRefusedNamingItsPlace) {
  // yaml-cpp 0.7's LoadAll never returns on these (found by the problem fuzzer): each must be a
  // clear error at the ','.
  const std::vector<std::pair<std::string, std::string>> cases = {
      {", a", "p.yaml:1:1"},
      {",", "p.yaml:1:1"},
      {"- a\n, b", "p.yaml:2:1"},
      {"# c\n  , a", "p.yaml:2:3"},
      {"---\n, a", "p.yaml:2:1"},
      {"a: 1\n---\n, b", "p.yaml:3:1"},
      {"a: 1\n...\n, b", "p.yaml:3:1"},
      {"--- , a", "p.yaml:1:5"},
      {std::string(kMinimal) + "---\n, b", "p.yaml:5:1"},
  };
  for (const auto& [yaml, place] : cases) {
    SCOPED_TRACE(yaml);
    EXPECT_THAT(errorOf(yaml), AllOf(HasSubstr(place), HasSubstr("outside a flow collection")));
  }
  // yaml-cpp refuses these itself; the place is kept.
  EXPECT_THAT(errorOf(std::string(kMinimal) + ", a\n"),
              AllOf(HasSubstr("p.yaml:4:1"), HasSubstr("malformed YAML")));
  EXPECT_THAT(errorOf("a:\n  , b"), AllOf(HasSubstr("p.yaml:2:3"), HasSubstr("malformed YAML")));
  // A ',' inside a flow collection or a block scalar is no error of the reader.
  EXPECT_THAT(errorOf(std::string(kMinimal) + "spline: {order: 5\n  , control_points: 9}\n"),
              Not(HasSubstr("flow collection")));
  EXPECT_THAT(errorOf(std::string(kMinimal) + "notes: |\n  , a\n"),
              AllOf(HasSubstr("notes"), Not(HasSubstr("flow collection"))));
}

TEST(ProblemSpec, DuplicateKeysSectionsAndDocumentsNameBothLines) {
  // yaml-cpp keeps both entries of a repeated key and reads the first: an error instead.
  EXPECT_THAT(errorOf(std::string(kMinimal) + "evaluation:\n  order: 5\n  order: 12\n"),
              AllOf(HasSubstr("p.yaml:6"), HasSubstr("evaluation.order"),
                    HasSubstr("duplicate key"), HasSubstr("first at line 5, again at line 6")));
  EXPECT_THAT(errorOf(std::string(kMinimal) + "solver: {}\nsolver: {time_limit: 3}\n"),
              AllOf(HasSubstr("key 'solver'"), HasSubstr("first at line 4, again at line 5")));
  EXPECT_THAT(errorOf(std::string(kMinimal) + "---\nrobot: {urdf: a.urdf, root: b}\n"),
              AllOf(HasSubstr("p.yaml:5"), HasSubstr("second YAML document")));
  EXPECT_THAT(errorOf(std::string(kMinimal) + "? [a, b]\n: 3\n"), HasSubstr("complex key"));
  // Deep nesting: a clear message with the place, no stack overflow.
  EXPECT_THAT(errorOf(std::string(kMinimal) + "spline: " + std::string(20000, '[') +
                      std::string(20000, ']') + "\n"),
              AllOf(HasSubstr("p.yaml:4:"), HasSubstr("nesting deeper")));
}

TEST(ProblemSpec, ADirectoryIsNotAProblemFile) {
  try {
    sipline::sip::loadProblem("/tmp");
    FAIL() << "a directory was read as a problem";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("/tmp: is a directory"));
  }
}

TEST(ProblemSpec, TruncationRemainderIsReachable) {
  const auto p =
      parseProblem(std::string(kMinimal) + "evaluation: {remainder: truncation}\n", "p.yaml", ".");
  EXPECT_EQ(p.evaluate.remainder, sipline::RemainderMode::truncation);
  EXPECT_THAT(errorOf(std::string(kMinimal) + "evaluation: {remainder: sloppy}\n"),
              AllOf(HasSubstr("none"), HasSubstr("truncation"), HasSubstr("rigorous")));
}

TEST(ProblemSpec, NaNAndOutOfRangeValues) {
  EXPECT_THAT(errorOf(std::string(kMinimal) + "duration: {min: .nan}\n"), HasSubstr("NaN"));
  EXPECT_THAT(errorOf(std::string(kMinimal) + "duration: {min: -1}\n"), HasSubstr("outside"));
  EXPECT_THAT(errorOf(std::string(kMinimal) + "duration: {min: 3, max: 2}\n"),
              HasSubstr("min <= max"));
  EXPECT_THAT(errorOf(std::string(kMinimal) + "spline: {order: 5, control_points: 3}\n"),
              HasSubstr("at least"));
  // A Taylor order must be in 2..12 and one the build instantiates (SIPLINE_SIP_ORDERS).
  EXPECT_THAT(errorOf(std::string(kMinimal) + "evaluation: {order: 7}\n"),
              AllOf(HasSubstr("evaluation.order"), HasSubstr("not built"), HasSubstr("5, 10"),
                    HasSubstr("SIPLINE_SIP_ORDERS")));
  EXPECT_THAT(errorOf(std::string(kMinimal) + "certification: {order: 13}\n"),
              AllOf(HasSubstr("p.yaml:4:"), HasSubstr("key 'certification.order'"),
                    HasSubstr("expected an integer in [2, 12], got 13")));
  EXPECT_THAT(errorOf(std::string(kMinimal) + "evaluation: {grid_points: 2000000000}\n"),
              HasSubstr("expected an integer in [2, 20000], got 2000000000"));
  EXPECT_THAT(
      errorOf(std::string(kMinimal) + "constraints: {contact: {frame: s, zmp_x: [0.1, -0.1]}}\n"),
      HasSubstr("min < max"));
}

// The optimiser's refinement budget (evaluation.max_subdivisions): 4 by default, or the floor
// `subdivisions` when that is more; a budget below the floor is refused naming the key and line.
TEST(ProblemSpec, TheRefinementBudgetDefaultsToFourAndStartsAtTheFloor) {
  const auto options = [](const std::string& extra) {
    return parseProblem(std::string(kMinimal) + extra, "p.yaml", "/tmp").plan;
  };
  EXPECT_EQ(options("").max_subdivisions, 4);
  EXPECT_EQ(options("evaluation: {subdivisions: 8}\n").max_subdivisions, 8);
  EXPECT_EQ(options("evaluation: {subdivisions: 2, max_subdivisions: 16}\n").max_subdivisions, 16);
  EXPECT_EQ(options("evaluation: {max_subdivisions: 1}\n").max_subdivisions, 1);
  EXPECT_THAT(
      errorOf(std::string(kMinimal) + "evaluation: {subdivisions: 4, max_subdivisions: 2}\n"),
      AllOf(HasSubstr("p.yaml:4"), HasSubstr("evaluation.max_subdivisions"),
            HasSubstr("below evaluation.subdivisions (4)")));
  EXPECT_THAT(errorOf(std::string(kMinimal) + "evaluation: {max_subdivisions: 0}\n"),
              AllOf(HasSubstr("evaluation.max_subdivisions"),
                    HasSubstr("expected an integer in [1, 64], got 0")));
}

// One validation of the options (IsValid, options.hpp), its messages naming where each value
// came from: a key of the file with its line and column; a field set in C++ after reading names
// the field itself.
TEST(ProblemSpec, OptionErrorsNameTheFileKeyLineAndColumn) {
  EXPECT_EQ(errorOf(std::string(kMinimal) + "evaluation: {threads: 300}\n"),
            "p.yaml:4:23: key 'evaluation.threads': expected an integer in [0, 256], got 300");
  EXPECT_EQ(errorOf(std::string(kMinimal) + "certification:\n  max_depth: 30\n"),
            "p.yaml:5:14: key 'certification.max_depth': expected an integer in [0, 20], got 30");
  EXPECT_EQ(errorOf(std::string(kMinimal) + "solver: {constraint_tolerance: 2}\n"),
            "p.yaml:4:32: key 'solver.constraint_tolerance': expected a number in [1e-14, 1], "
            "got 2");
  EXPECT_EQ(errorOf(std::string(kMinimal) + "evaluation: {interval_depth: 17}\n"),
            "p.yaml:4:30: key 'evaluation.interval_depth': expected an integer in [0, 16], got 17");
  // Read from the file, every copy of a value is valid; set wrong in C++, the field is named.
  sipline::sip::ProblemSpec p =
      parseProblem(std::string(kMinimal) + "evaluation: {threads: 3}\n", "p.yaml", ".");
  EXPECT_EQ(p.plan.alm.threads, 3);
  EXPECT_EQ(p.plan.certification.threads, 3);
  EXPECT_EQ(p.evaluate.threads, 3);
  EXPECT_EQ(p.certify.threads, 3);
  std::string error;
  EXPECT_TRUE(p.plan.IsValid(&error, p.option_sources)) << error;
  p.plan.taylor_order = 7;
  EXPECT_FALSE(p.plan.IsValid(&error));
  EXPECT_THAT(error, AllOf(HasSubstr("PlanOptions::taylor_order: Taylor order 7 is not built"),
                           HasSubstr("SIPLINE_SIP_ORDERS")));
  p.evaluate.threads = 300;
  EXPECT_FALSE(p.evaluate.IsValid(&error, p.option_sources));
  EXPECT_EQ(error,
            "p.yaml:4:23: key 'evaluation.threads': expected an integer in [0, 256], got 300");
  EXPECT_FALSE(CertifyOptions{.threads = -1}.IsValid(&error));
  EXPECT_EQ(error, "CertifyOptions::threads: expected an integer in [0, 256], got -1");
  EXPECT_TRUE(PlanOptions{}.IsValid(&error) && EvaluateOptions{}.IsValid(&error) &&
              CertifyOptions{}.IsValid(&error))
      << error;
}

// evaluation.method interval evaluates; the optimiser then plans with taylor.
TEST(ProblemSpec, TheIntervalMethodEvaluatesAndThePlanUsesTaylor) {
  const auto p =
      parseProblem(std::string(kMinimal) + "evaluation: {method: interval}\n", "p.yaml", ".");
  EXPECT_EQ(p.evaluate.method, sipline::sip::EvaluationMethod::interval);
  EXPECT_EQ(p.plan.method, sipline::sip::EvaluationMethod::taylor);
}

TEST(ProblemSpec, BadEnumValueListsChoices) {
  const std::string e = errorOf(std::string(kMinimal) + "evaluation: {method: magic}\n");
  EXPECT_THAT(e, HasSubstr("'magic'"));
  EXPECT_THAT(e, HasSubstr("taylor, grid, interval"));
  const std::string j = errorOf(std::string(kMinimal) + "solver: {jacobian: numeric}\n");
  EXPECT_THAT(j, HasSubstr("solver.jacobian"));
  EXPECT_THAT(j, HasSubstr("'numeric'"));
  EXPECT_THAT(j, HasSubstr("auto, analytic, jet"));
  const std::string l = errorOf(std::string(kMinimal) + "solver: {line_search: wolfe}\n");
  EXPECT_THAT(l, HasSubstr("solver.line_search"));
  EXPECT_THAT(l, HasSubstr("'wolfe'"));
  EXPECT_THAT(l, HasSubstr("bisection, cubic, quadratic"));
}

TEST(ProblemSpec, DecreasingKnots) {
  const std::string e =
      errorOf(std::string(kMinimal) +
              "spline: {order: 2, control_points: 3, knots: [0, 0, 0.6, 0.4, 1]}\n");
  EXPECT_THAT(e, HasSubstr("non-decreasing"));
}

TEST(ProblemSpec, MalformedYaml) {
  const std::string e = errorOf("robot: [unclosed\n");
  EXPECT_THAT(e, HasSubstr("malformed YAML"));
  EXPECT_THAT(e, HasSubstr("p.yaml:"));
}

TEST(ProblemSpec, MissingFile) {
  try {
    sipline::sip::loadProblem("/nonexistent/problem.yaml");
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("/nonexistent/problem.yaml"));
  }
}

TEST(ProblemSpec, InstantNeedsPositionOrVelocity) {
  EXPECT_THAT(
      errorOf(std::string(kMinimal) + "constraints: {at_instants: [{frame: f, at: 0.5}]}\n"),
      HasSubstr("'position' or 'velocity'"));
}

TEST(ProblemSpec, ReadsTheEndPosture) {
  const auto p = parseProblem(
      std::string(kMinimal) + "boundary:\n  end_posture: {j1: 0.5, j2: -0.25}\n", "p.yaml", ".");
  ASSERT_EQ(p.boundary.end_posture.size(), 2u);
  EXPECT_DOUBLE_EQ(p.boundary.end_posture.at("j2"), -0.25);
  EXPECT_THAT(errorOf(std::string(kMinimal) + "boundary: {end_posture: [1, 2]}\n"),
              HasSubstr("boundary.end_posture"));
  EXPECT_THAT(errorOf(std::string(kMinimal) + "boundary: {end_posture: {j1: high}}\n"),
              HasSubstr("boundary.end_posture.j1"));
}

// The keys the reader accepts where `yaml` puts the unknown key `zzz`, from its error message
// "unknown key (expected one of: a, b, c)".
std::vector<std::string> acceptedKeys(const std::string& yaml) {
  const std::string e = errorOf(yaml);
  const std::string tag = "expected one of: ";
  const auto at = e.find(tag);
  if (at == std::string::npos || e.find("'") == std::string::npos)
    return {"<no list in: " + e + ">"};
  std::string list = e.substr(at + tag.size());
  list = list.substr(0, list.find(')'));
  std::vector<std::string> keys;
  std::stringstream ss(list);
  for (std::string k; std::getline(ss, k, ',');) keys.push_back(k.substr(k.find_first_not_of(' ')));
  return keys;
}

TEST(ProblemSpec, ReadsRobotFrames) {
  const auto p = parseProblem(std::string(kMinimal) +
                                  "  frames:\n"
                                  "    - {name: r_sole, parent: r_ankle, xyz: [0.03, 0, -0.08]}\n"
                                  "    - name: l_sole\n"
                                  "      parent: l_ankle\n"
                                  "      rpy: [0.1, -0.2, 0.3]\n",
                              "p.yaml", "/tmp");
  ASSERT_EQ(p.robot.frames.size(), 2u);
  EXPECT_EQ(p.robot.frames[0].name, "r_sole");
  EXPECT_EQ(p.robot.frames[0].parent, "r_ankle");
  EXPECT_EQ(p.robot.frames[0].xyz, Eigen::Vector3d(0.03, 0.0, -0.08));
  EXPECT_EQ(p.robot.frames[0].rpy, Eigen::Vector3d::Zero());
  EXPECT_EQ(p.robot.frames[1].xyz, Eigen::Vector3d::Zero());
  EXPECT_EQ(p.robot.frames[1].rpy, Eigen::Vector3d(0.1, -0.2, 0.3));
  EXPECT_EQ(p.robot.frames[1].where.line, 6);
  EXPECT_EQ(p.robot.frames[1].where.key, "robot.frames[1].name");
  EXPECT_EQ(p.robot.frames[1].where_parent.line, 7);
  EXPECT_TRUE(parseProblem(kMinimal, "p.yaml", "/tmp").robot.frames.empty());
}

TEST(ProblemSpec, BadRobotFramesNameTheKeyAndLine) {
  const std::string m = std::string(kMinimal) + "  frames:\n";
  EXPECT_THAT(errorOf(m + "    - {name: s, parent: a, xyz: [0, 1]}\n"),
              HasSubstr("p.yaml:5:33: key 'robot.frames[0].xyz': expected a list of 3 numbers"));
  EXPECT_THAT(errorOf(m + "    - {name: s, parent: a, rpy: [0, .nan, 0]}\n"),
              HasSubstr("key 'robot.frames[0].rpy[1]': NaN is not allowed"));
  EXPECT_THAT(errorOf(m + "    - {name: s, parent: a, xyz: [0, inf, 0]}\n"),
              HasSubstr("key 'robot.frames[0].xyz': expected finite numbers"));
  EXPECT_THAT(errorOf(m + "    - {name: s, xyz: [0, 0, 0]}\n"),
              HasSubstr("p.yaml:5:7: key 'robot.frames[0].parent': missing required key"));
  EXPECT_THAT(errorOf(m + "    - {parent: a}\n"), HasSubstr("'robot.frames[0].name': missing"));
  EXPECT_THAT(errorOf(m + "    - {name: \"\", parent: a}\n"),
              HasSubstr("'robot.frames[0].name': a frame needs a name"));
  EXPECT_THAT(errorOf(m + "    - {name: s, parent: a, pos: [0, 0, 0]}\n"),
              HasSubstr("'robot.frames[0].pos': unknown key (expected one of: name, parent, rpy, "
                        "xyz)"));
  EXPECT_THAT(errorOf(std::string(kMinimal) + "  frames: {name: s}\n"),
              HasSubstr("'robot.frames': expected a list"));
}

TEST(ProblemSpec, EveryKeyIsDocumented) {
  // docs/problem-format.md has a table row "| `key` |" for every key the reader accepts, and a
  // heading for every section.
  std::ifstream in(SIPLINE_SIP_TEST_DOCS "/problem-format.md");
  ASSERT_TRUE(in) << SIPLINE_SIP_TEST_DOCS "/problem-format.md";
  std::stringstream doc;
  doc << in.rdbuf();
  const std::string text = doc.str();
  const std::string m = kMinimal;
  const std::vector<std::pair<std::string, std::string>> sections = {
      {"robot", "robot: {urdf: a.urdf, root: b, zzz: 1}\n"},
      {"robot.frames", "robot: {urdf: a.urdf, root: b, frames: [{zzz: 1}]}\n"},
      {"spline", m + "spline: {zzz: 1}\n"},
      {"duration", m + "duration: {zzz: 1}\n"},
      {"boundary", m + "boundary: {zzz: 1}\n"},
      {"constraints.joint_limits", m + "constraints: {joint_limits: {zzz: 1}}\n"},
      {"constraints.torque_limits", m + "constraints: {torque_limits: {zzz: 1}}\n"},
      {"constraints.torque_change", m + "constraints: {torque_change: {zzz: 1}}\n"},
      {"constraints.power_limits", m + "constraints: {power_limits: {zzz: 1}}\n"},
      {"constraints.contact", m + "constraints: {contact: {zzz: 1}}\n"},
      {"constraints.hold_pose", m + "constraints: {hold_pose: [{zzz: 1}]}\n"},
      {"constraints.frame_box", m + "constraints: {frame_box: [{zzz: 1}]}\n"},
      {"constraints.at_instants", m + "constraints: {at_instants: [{zzz: 1}]}\n"},
      {"objective", m + "objective: {zzz: 1}\n"},
      {"objective.track", m + "objective: {track: {zzz: 1}}\n"},
      {"evaluation", m + "evaluation: {zzz: 1}\n"},
      {"solver", m + "solver: {zzz: 1}\n"},
      {"certification", m + "certification: {zzz: 1}\n"},
      {"collisions", m + "collisions: {zzz: 1}\n"},
      {"collisions.geometry", m + "collisions: {geometry: [{zzz: 1}]}\n"},
      {"collisions.geometry.spheres",
       m + "collisions: {geometry: [{link: a, spheres: [{zzz: 1}]}]}\n"},
      {"collisions.geometry.capsules",
       m + "collisions: {geometry: [{link: a, capsules: [{zzz: 1}]}]}\n"},
      {"collisions.obstacles.plane",
       m + "collisions: {obstacles: [{name: o, type: plane, zzz: 1}]}\n"},
      {"collisions.obstacles.sphere",
       m + "collisions: {obstacles: [{name: o, type: sphere, zzz: 1}]}\n"},
      {"collisions.obstacles.capsule",
       m + "collisions: {obstacles: [{name: o, type: capsule, zzz: 1}]}\n"},
      {"collisions.pairs", m + "collisions: {pairs: [{zzz: 1}]}\n"},
      {"collisions.self", m + "collisions: {self: {zzz: 1}}\n"},
      {"uncertain", m + "uncertain: {zzz: 1}\n"},
      {"uncertain.payload", m + "uncertain: {payload: [{zzz: 1}]}\n"},
      {"uncertain.mass_scale", m + "uncertain: {mass_scale: [{zzz: 1}]}\n"},
      {"uncertain.friction", m + "uncertain: {friction: [{zzz: 1}]}\n"},
      {"initial_guess", m + "initial_guess: {zzz: 1}\n"},
      {"initial_guess.postures", m + "initial_guess: {postures: [{zzz: 1}]}\n"},
  };
  for (const auto& top : acceptedKeys(m + "zzz: 1\n")) {
    EXPECT_THAT(text, HasSubstr("### `" + top + "`")) << "section '" << top << "' not documented";
  }
  for (const auto& top : acceptedKeys(m + "constraints: {zzz: 1}\n")) {
    EXPECT_THAT(text, HasSubstr("#### `constraints." + top + "`"))
        << "section 'constraints." << top << "' not documented";
  }
  for (const auto& [section, yaml] : sections) {
    const auto keys = acceptedKeys(yaml);
    EXPECT_FALSE(keys.empty()) << section;
    for (const auto& k : keys)
      EXPECT_THAT(text, HasSubstr("| `" + k + "` |"))
          << "key '" << section << "." << k << "' not documented";
  }
}

}  // namespace

namespace {

// Duplicates are refused at the key of the second, naming the first's line (issue 31): two
// ranges of one contact's mu, two payloads on one frame, two mass scales of one link, and a
// self-collision exception of a link with itself.
TEST(ProblemSpec, RejectsDuplicateParametersAndPairs) {
  const std::string m = kMinimal;
  EXPECT_THAT(errorOf(m + "uncertain:\n  friction:\n    - {contact: sole, mu: [0.5, 0.7]}\n"
                          "    - {contact: sole, mu: [0.2, 0.9]}\n"),
              AllOf(HasSubstr("p.yaml:7:"), HasSubstr("uncertain.friction[1].contact"),
                    HasSubstr("a second friction range of contact 'sole' (the first at line 6)")));
  EXPECT_THAT(errorOf(m + "uncertain:\n  payload:\n    - {frame: hand, mass: [0.1, 1]}\n"
                          "    - {frame: hand, mass: [0.2, 0.3]}\n"),
              AllOf(HasSubstr("p.yaml:7:"), HasSubstr("uncertain.payload[1].frame"),
                    HasSubstr("a second payload on frame 'hand' (the first at line 6)")));
  EXPECT_THAT(errorOf(m + "uncertain:\n  mass_scale:\n    - {link: arm, scale: [0.9, 1.1]}\n"
                          "    - {link: arm, scale: [0.8, 1.2]}\n"),
              AllOf(HasSubstr("p.yaml:7:"), HasSubstr("uncertain.mass_scale[1].link"),
                    HasSubstr("a second mass scale of link 'arm'")));
  EXPECT_THAT(errorOf(m + "collisions:\n  self:\n    all: true\n    except: [[a, b], [c, c]]\n"),
              AllOf(HasSubstr("p.yaml:7:"), HasSubstr("collisions.self.except[1]"),
                    HasSubstr("a pair of one link with itself ('c')")));
  // Distinct entries are fine.
  EXPECT_EQ(errorOf(m + "uncertain:\n  friction:\n    - {contact: sole, mu: [0.5, 0.7]}\n"
                        "    - {contact: hand, mu: [0.2, 0.9]}\n"),
            "");
}

// Numbers in messages are the shortest text that reads back (no "%f" padding, no 300 digits).
TEST(ProblemSpec, MessagesPrintShortestNumbers) {
  const std::string m = kMinimal;
  EXPECT_THAT(errorOf(m + "duration: {min: 1e300}\n"),
              AllOf(HasSubstr("1e+300"), Not(HasSubstr("000000"))));
  EXPECT_EQ(errorOf(m + "constraints:\n  contact: {frame: sole, friction: 0}\n"), "");
  EXPECT_THAT(errorOf(m + "constraints:\n  contact: {frame: sole, friction: 11}\n"),
              HasSubstr("value 11 outside [0, 10]"));
}

}  // namespace

namespace {

// Lists that size the problem are bounded, refused before any entry is read (issue 31: a
// million obstacles grew the problem to 7.5 GB).
TEST(ProblemSpec, RefusesListsBeyondTheirLimits) {
  std::string obstacles = std::string(kMinimal) + "collisions:\n  obstacles:\n";
  for (int i = 0; i < 1001; ++i) obstacles += "    - {}\n";
  EXPECT_THAT(errorOf(obstacles), AllOf(HasSubstr("p.yaml:6:"), HasSubstr("collisions.obstacles"),
                                        HasSubstr("at most 1000 entries, got 1001")));
  std::string frames = R"(robot:
  urdf: robot.urdf
  root: base
  frames:
)";
  for (int i = 0; i < 1001; ++i) frames += "    - {}\n";
  EXPECT_THAT(errorOf(frames),
              AllOf(HasSubstr("robot.frames"), HasSubstr("at most 1000 entries, got 1001")));
}

}  // namespace
