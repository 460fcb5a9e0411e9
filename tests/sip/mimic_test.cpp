// Mimic joints in problems (tests/dynamics/data/gripper_mimic.urdf: right_slide = -left_slide,
// distal = 0.5 proximal + 0.1, tip = proximal + 0.15): the mimic joint's own torque is a
// continuous row (RowType::mimic_torque) whose enclosures hold dense samples of the torque
// computed on the robot without <mimic> tags (the coupling substituted by hand); its position
// and velocity limits become limits of the coordinate it follows (convex hull through the
// affine coupling, a < 0 swaps the bounds, a = 0 is a constant joint); the certificate lists
// every mimic row; a plan against a binding mimic effort limit converges and certifies.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>

#include "test_support.hpp"

namespace sipline::sip {
namespace {

using test::dataProblem;
using ::testing::HasSubstr;

const std::string kGripper =
    std::string(SIPLINE_SIP_TEST_DATA) + "/../../dynamics/data/gripper_mimic.urdf";

std::string gripperXml() {
  std::ifstream in(kGripper);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The gripper's couplings, by hand from the URDF.
struct Coupling {
  const char* joint;
  const char* source;
  double multiplier, offset;
};
const Coupling kCouplings[] = {{"right_slide", "left_slide", -1.0, 0.0},
                               {"distal_joint", "proximal_joint", 0.5, 0.1},
                               {"tip_joint", "proximal_joint", 1.0, 0.15}};

// The robot without its <mimic> tags, and the coordinates spread onto all its joints.
struct Expanded {
  Model model =
      Model::fromUrdf(std::regex_replace(gripperXml(), std::regex("<mimic[^>]*/>"), ""), "base");
  Eigen::VectorXd spread(const Model& mimic, const Eigen::VectorXd& x, bool offsets) const {
    Eigen::VectorXd full(model.nq());
    for (int k = 0; k < mimic.nq(); ++k) full(model.jointIndex(mimic.joint(k).name)) = x(k);
    for (const Coupling& c : kCouplings) {
      full(model.jointIndex(c.joint)) =
          c.multiplier * x(mimic.jointIndex(c.source)) + (offsets ? c.offset : 0.0);
    }
    return full;
  }
};

TEST(Mimic, TorqueRowsHoldTheTrueTreeTorque) {
  const Problem p = dataProblem("gripper_close.yaml");
  const int right = test::rowIndex(p, "torque[right_slide]");
  const int distal = test::rowIndex(p, "torque[distal_joint]");
  ASSERT_GE(right, 0);
  ASSERT_GE(distal, 0);
  EXPECT_EQ(p.rows()[static_cast<std::size_t>(right)].type, RowType::mimic_torque);
  EXPECT_EQ(p.rows()[static_cast<std::size_t>(right)].hi, 0.36);  // limits: override
  EXPECT_EQ(p.rows()[static_cast<std::size_t>(distal)].hi, 2.0);  // the URDF effort
  EXPECT_EQ(test::rowIndex(p, "torque[tip_joint]"), -1);          // continuous, no effort
  EXPECT_GE(test::rowIndex(p, "torque[left_slide]"), 0);          // generalized force
  const Expanded ex;
  Data<double> data(ex.model);
  const Eigen::VectorXd x = test::wobbleMotion(p, 0.3, 0.9, 3u);
  const BSpline spline = p.spline(x);
  const double duration = p.duration(x);
  for (int order : {5, 10}) {
    EvaluateOptions o;
    o.taylor_order = order;
    const Evaluation ev = evaluate(p, x, o);
    int checks = 0;
    for (int k = 0; k < test::kDenseSamples; ++k) {
      const double t = duration * k / (test::kDenseSamples - 1);
      const auto in = detail::jointStateAt(spline, duration, t);
      rnea(ex.model, data, ex.spread(p.model(), in[0], true), ex.spread(p.model(), in[1], false),
           ex.spread(p.model(), in[2], false));
      for (const auto& [row, joint] : {std::pair{right, "right_slide"}, {distal, "distal_joint"}}) {
        const double truth = data.tau(ex.model.jointIndex(joint));
        for (int i : test::intervalsAt(p, t, duration)) {
          const Interval& e =
              ev.enclosures[static_cast<std::size_t>(i)][static_cast<std::size_t>(row)];
          ++checks;
          ASSERT_TRUE(e.lower() <= truth && truth <= e.upper())
              << joint << " at t = " << t << ": " << truth << " outside [" << e.lower() << ", "
              << e.upper() << "] (order " << order << ")";
        }
      }
    }
    EXPECT_GE(checks, 2 * test::kDenseSamples);
  }
  // The interval method too (the row is generic over the scalar).
  EvaluateOptions o;
  o.method = EvaluationMethod::interval;
  o.interval_depth = 2;
  const Evaluation ev = evaluate(p, x, o);
  test::Sampler s(p, x);
  for (int k = 0; k <= 200; ++k) {
    const double t = duration * k / 200;
    const double v = s.at(t).rows[static_cast<std::size_t>(right)];
    for (int i : test::intervalsAt(p, t, duration)) {
      const Interval& e =
          ev.enclosures[static_cast<std::size_t>(i)][static_cast<std::size_t>(right)];
      EXPECT_TRUE(e.lower() <= v && v <= e.upper()) << t;
    }
  }
}

// The gripper with the mimic joints' limits narrowed (and the tip's multiplier set) by hand.
std::string narrowed(double tip_multiplier = 1.0) {
  std::string xml = gripperXml();
  xml = std::regex_replace(
      xml, std::regex(R"(<limit lower="-0.04" upper="0" effort="30" velocity="0.2"/>)"),
      R"(<limit lower="-0.03" upper="-0.01" effort="30" velocity="0.1"/>)");
  xml = std::regex_replace(xml,
                           std::regex(R"(<limit lower="-1" upper="1.5" effort="2" velocity="2"/>)"),
                           R"(<limit lower="-0.5" upper="0.4" effort="2" velocity="0.5"/>)");
  xml = std::regex_replace(
      xml, std::regex(R"(<mimic joint="distal_joint" multiplier="2" offset="-0.05"/>)"),
      "<mimic joint=\"proximal_joint\" multiplier=\"" + std::to_string(tip_multiplier) +
          "\" offset=\"0.3\"/>");
  xml = std::regex_replace(xml, std::regex(R"(<joint name="tip_joint" type="continuous">)"),
                           R"(<joint name="tip_joint" type="revolute">)");
  xml = std::regex_replace(
      xml, std::regex(R"(<origin xyz="0.03 0 0" rpy="0 0 0.1"/><axis xyz="0 1 0"/>)"),
      R"(<origin xyz="0.03 0 0" rpy="0 0 0.1"/><axis xyz="0 1 0"/><limit lower="-0.9" upper="1.2" effort="1" velocity="3"/>)");
  return xml;
}

Problem gripperProblem(const std::string& xml, const std::string& extra = "",
                       const std::string& posture = "{left_slide: 0.02}") {
  // A YAML block scalar holds the XML (the urdf key accepts the text itself).
  std::string indented;
  std::stringstream ss(xml);
  for (std::string line; std::getline(ss, line);) indented += "    " + line + "\n";
  return Problem(parseProblem("robot:\n  root: base\n  urdf: |\n" + indented +
                                  "boundary: {start_posture: " + posture + "}\n" + extra,
                              "g.yaml", "."));
}

TEST(Mimic, LimitsMapThroughTheCouplingOntoTheCoordinate) {
  const Problem p = gripperProblem(narrowed());
  const Model& m = p.model();
  const int left = m.jointIndex("left_slide"), prox = m.jointIndex("proximal_joint");
  // right = -left in [-0.03, -0.01] -> left in [0.01, 0.03] (a < 0: the bounds swap);
  // distal = 0.5 prox + 0.1 in [-0.5, 0.4] -> prox in [-1.2, 0.6]; tip = prox + 0.3 in
  // [-0.9, 1.2] -> prox in [-1.2, 0.9]; prox's own range [-1, 1.5]: [-1, 0.6].
  const auto& lo = p.positionLowerLimits();
  const auto& hi = p.positionUpperLimits();
  EXPECT_NEAR(lo[left], 0.01, 1e-17);
  EXPECT_NEAR(hi[left], 0.03, 1e-17);
  EXPECT_EQ(lo[prox], -1.0);
  EXPECT_NEAR(hi[prox], 0.6, 1e-15);
  EXPECT_EQ(lo[m.jointIndex("wrist")], -3.0);
  // Rounded inwards: every bound keeps the mimic within its limits exactly (long double).
  const auto inside = [](long double a, long double b, long double q, double l, double h) {
    const long double v = a * q + b;
    return v >= l && v <= h;
  };
  EXPECT_TRUE(inside(-1.0L, 0.0L, lo[left], -0.03, -0.01));
  EXPECT_TRUE(inside(-1.0L, 0.0L, hi[left], -0.03, -0.01));
  EXPECT_TRUE(inside(0.5L, 0.1L, hi[prox], -0.5, 0.4));
  // The decision vector's bounds are those ranges (every free column).
  const Eigen::VectorXd xl = p.lowerBounds(), xu = p.upperBounds();
  for (int b = 0; b < p.durationBlock(); ++b) {
    EXPECT_EQ(xl[p.blockOffset(b) + left], lo[left]);
    EXPECT_EQ(xu[p.blockOffset(b) + prox], hi[prox]);
  }
  // Velocity: |v_right| = |v_left| <= 0.1 (own 0.2); |v_distal| = 0.5 |v_prox| <= 0.5 -> 1.0,
  // tip: 3 -> prox's own 2 and distal's 1.0.
  EXPECT_NEAR(p.velocityLimits()[left], 0.1, 1e-16);  // rounded down
  EXPECT_LE(p.velocityLimits()[left], 0.1);
  EXPECT_NEAR(p.velocityLimits()[prox], 1.0, 1e-15);
  ASSERT_EQ(p.mimicLimits().size(), 3u);
  // Tree order (depth-first from the root): distal_joint, tip_joint, right_slide.
  EXPECT_EQ(p.mimicLimits()[2].name, "right_slide");
  EXPECT_EQ(p.mimicLimits()[2].multiplier, -1.0);
  EXPECT_EQ(p.mimicLimits()[2].coordinate, left);
  EXPECT_EQ(p.mimicLimits()[0].name, "distal_joint");
  EXPECT_EQ(p.mimicLimits()[0].offset, 0.1);
  // The mimic effort limit can be overridden by name; a mimic joint's torque row is its own.
  const Problem q =
      gripperProblem(narrowed(), "constraints: {torque_limits: {limits: {tip_joint: 0.2}}}\n");
  const int tip = test::rowIndex(q, "torque[tip_joint]");
  ASSERT_GE(tip, 0);
  EXPECT_EQ(q.rows()[static_cast<std::size_t>(tip)].hi, 0.2);
  EXPECT_EQ(q.rows()[static_cast<std::size_t>(tip)].joint, q.model().treeJointIndex("tip_joint"));
}

std::string gripperError(const std::string& xml, const std::string& extra = "",
                         const std::string& posture = "{left_slide: 0.02}") {
  try {
    gripperProblem(xml, extra, posture);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Mimic, ConstantAndUnsatisfiableMimicsAreErrorsNamingTheJoints) {
  // a = 0: tip = 0.3, within [-0.9, 1.2]: a constant joint, no bound on the coordinate.
  const Problem p = gripperProblem(narrowed(0.0));
  EXPECT_NEAR(p.positionUpperLimits()[p.model().jointIndex("proximal_joint")], 0.6, 1e-15);
  std::string xml = narrowed(0.0);
  xml = std::regex_replace(xml, std::regex(R"(offset="0.3")"), R"(offset="1.3")");
  EXPECT_THAT(gripperError(xml), HasSubstr("mimic joint 'tip_joint' is held at 1.3"));
  EXPECT_THAT(gripperError(xml), HasSubstr("key 'robot.urdf'"));  // the URDF's limits, not the root
  // tip = prox + 0.3 in [-0.9, 1.2] and distal forcing prox <= 0.6: make tip need prox >= 0.7.
  xml = std::regex_replace(narrowed(), std::regex(R"(lower="-0.9" upper="1.2")"),
                           R"(lower="1.0" upper="1.2")");
  EXPECT_THAT(gripperError(xml),
              HasSubstr("no position of joint 'proximal_joint' keeps its mimic joint 'tip_joint'"));
  // The start posture puts a mimic outside its limits.
  const std::string e = gripperError(narrowed(), "", "{left_slide: 0.035}");
  EXPECT_THAT(e, HasSubstr("key 'boundary.start_posture'"));
  EXPECT_THAT(e, HasSubstr("start posture of joint 'left_slide' (0.035) puts its mimic joint "
                           "'right_slide' at -0.035, outside its limits [-0.03, -0.01]"));
}

TEST(Mimic, NamingAMimicJointWhereACoordinateIsExpectedSaysWhichOneToName) {
  const std::string e = gripperError(narrowed(), "", "{right_slide: -0.02}");
  EXPECT_THAT(e, HasSubstr("key 'boundary.start_posture.right_slide'"));
  EXPECT_THAT(e, HasSubstr("joint 'right_slide' is a mimic of 'left_slide'"));
  EXPECT_THAT(
      gripperError(narrowed(), "constraints: {torque_change: {joints: [tip_joint], max: 5}}\n"),
      HasSubstr("joint 'tip_joint' is a mimic of 'proximal_joint'"));
}

TEST(Mimic, CertificateListsTheMimicRows) {
  const Problem p = dataProblem("gripper_close.yaml");
  const Eigen::VectorXd x = p.initialGuess();
  const Certificate c = certify(p, x, test::certifyOn(p, 2));
  int torque = 0, position = 0, velocity = 0;
  for (const auto& e : c.entries) {
    if (e.constraint == "torque[right_slide]") {
      ++torque;
      EXPECT_EQ(e.kind, "mimic_torque");
      EXPECT_EQ(e.hi, 0.36);
    }
    if (e.constraint == "position[right_slide]") {
      ++position;
      EXPECT_EQ(e.kind, "position_limit");
      EXPECT_EQ(e.lo, -0.04);
      EXPECT_EQ(e.hi, 0.0);
      // The start posture left_slide 0.035 -> right_slide -0.035.
      EXPECT_LE(e.enclosure.lower(), -0.035);
      EXPECT_EQ(e.status, Status::proven);
    }
    if (e.constraint == "velocity[right_slide]") {
      ++velocity;
      EXPECT_EQ(e.hi, 0.2);
    }
  }
  EXPECT_EQ(torque, p.numIntervals());
  EXPECT_EQ(position, 1);
  EXPECT_EQ(velocity, 1);
  EXPECT_NE(std::find_if(
                c.entries.begin(), c.entries.end(),
                [](const CertificateEntry& e) { return e.constraint == "position[distal_joint]"; }),
            c.entries.end());
}

// right_slide = -left_slide with right_slide's upper limit 0: left_slide standing still at 0 puts
// the follower exactly on its limit for the whole motion, which the certificate proves (the
// hull's image -0 is exact, not moved outward to the smallest subnormal past 0, where it was
// undecided); left_slide's free control points at -1e-3 put it past the limit, which is violated
// with a witness.
TEST(Mimic, AFollowerOnItsLimitIsProvenAndOnePastItViolated) {
  const Problem p = gripperProblem(gripperXml(), "", "{left_slide: 0.0}");
  const auto entry = [&](const Eigen::VectorXd& x) {
    const Certificate c = certify(p, x, test::certifyOn(p, 1));
    for (const auto& e : c.entries)
      if (e.constraint == "position[right_slide]") return e;
    ADD_FAILURE() << "no position[right_slide] entry";
    return CertificateEntry{};
  };
  const Eigen::VectorXd still = p.initialGuess();
  const CertificateEntry on = entry(still);
  EXPECT_EQ(on.hi, 0.0);
  EXPECT_EQ(on.status, Status::proven) << toString(on.enclosure);
  EXPECT_LE(on.enclosure.upper(), 0.0);
  EXPECT_GE(on.margin, 0.0);
  Eigen::VectorXd past = still;
  const int left = p.model().jointIndex("left_slide");
  for (int b = 0; b < p.numColumnBlocks(); ++b) past[p.blockOffset(b) + left] = -1e-3;
  const CertificateEntry off = entry(past);
  EXPECT_EQ(off.status, Status::violated) << toString(off.enclosure);
  EXPECT_GT(off.witness_value, 0.0);
  EXPECT_LE(off.witness_value, 1e-3 + 1e-15);
}

TEST(Mimic, PlanAgainstABindingMimicEffortLimitConvergesAndCertifies) {
  // Gravity alone pushes 0.348 N along the right pad's slide when the wrist passes 0; the limit
  // is 0.36 N and the duration at most 0.85 s: the plan has to shape the motion against it.
  const Problem p = dataProblem("gripper_close.yaml");
  PlanOptions o = p.spec().plan;
  o.alm.progress = AlmOptions::Progress::quiet;
  o.alm.threads = 2;
  const PlanResult r = plan(p, o, nullptr, [](const AlmIteration&) {});
  ASSERT_EQ(r.status, PlanStatus::converged_certified)
      << toString(r.status) << "; certificate " << certificateSummary(r.certificate);
  // Independently: the pad's force on the robot without <mimic> tags at dense samples.
  const Expanded ex;
  Data<double> data(ex.model);
  const BSpline spline = p.spline(r.x);
  const double duration = p.duration(r.x);
  double peak = 0.0;
  for (int k = 0; k < test::kDenseSamples; ++k) {
    const auto in =
        detail::jointStateAt(spline, duration, duration * k / (test::kDenseSamples - 1));
    rnea(ex.model, data, ex.spread(p.model(), in[0], true), ex.spread(p.model(), in[1], false),
         ex.spread(p.model(), in[2], false));
    peak = std::max(peak, std::fabs(data.tau(ex.model.jointIndex("right_slide"))));
  }
  EXPECT_LE(peak, 0.36);
  EXPECT_GE(peak, 0.97 * 0.36) << "the mimic effort limit does not bind";
  // Without the mimic row the same duration bound is not enough: the initial guess exceeds it.
  const Evaluation ev = evaluate(p, p.initialGuess(), EvaluateOptions{});
  EXPECT_LT(ev.worst_margin[static_cast<std::size_t>(test::rowIndex(p, "torque[right_slide]"))],
            0.0);
}

}  // namespace
}  // namespace sipline::sip
