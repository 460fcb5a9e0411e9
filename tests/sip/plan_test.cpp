// Planning (sip/plan.hpp) on small problems that converge in seconds:
//  - the planar arm swings between two postures under a binding torque limit: converged and
//    certified, and the motion checked independently (postures, rest, torques at dense samples);
//  - the planar arm reaches a tip position given as a frame instant constraint;
//  - the humanoid lifts its free foot while holding the hand still (a short, easy kick);
//  - torque limits far too low end with a non-converged status naming the torque rows, quickly;
//  - a grid-method plan gets the rigorous certificate's verdict;
//  - a biped whose soles are declared in the problem file (robot.frames) swings its free foot.
// A problem the planner does not solve yet is skipped with its status printed, not weakened.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "test_support.hpp"

namespace sipline::sip {
namespace {

using test::dataProblem;
using ::testing::AllOf;
using ::testing::HasSubstr;

PlanResult quietPlan(const Problem& p, PlanOptions o,
                     std::vector<AlmIteration>* history = nullptr) {
  o.alm.progress = AlmOptions::Progress::quiet;
  o.alm.threads = 2;
  return plan(p, o, nullptr, [&](const AlmIteration& it) {
    if (history != nullptr) history->push_back(it);
  });
}

std::string describe(const PlanResult& r) {
  std::string s = std::string(toString(r.status)) + " after " +
                  std::to_string(r.alm.outer_iterations) + " outer / " +
                  std::to_string(r.alm.total_inner_iterations) +
                  " inner iterations, max violation " + std::to_string(r.alm.max_violation) +
                  "; certificate " + certificateSummary(r.certificate);
  for (const auto& w : r.worst) s += "\n  worst: " + w;
  return s;
}

// The optimiser reached its tolerance (certified or not); other outcomes skip a test that
// needs a converged plan.
bool converged(const PlanResult& r) {
  return r.status == PlanStatus::converged_certified ||
         r.status == PlanStatus::converged_not_certified;
}

// Dense double samples of the motion: max |tau_j| / limit_j over all torque rows.
double maxTorqueRatio(const Problem& p, const Eigen::VectorXd& x) {
  const auto range = test::sampleRows(p, x, test::kDenseSamples / 5);
  double worst = 0.0;
  for (std::size_t r = 0; r < p.rows().size(); ++r) {
    if (p.rows()[r].type != RowType::torque) continue;
    worst = std::max(worst,
                     std::max(std::fabs(range.min[r]), std::fabs(range.max[r])) / p.rows()[r].hi);
  }
  return worst;
}

TEST(Plan, PlanarSwingBetweenTwoPosturesConvergesAndCertifies) {
  const Problem p = dataProblem("planar_swing.yaml");
  const PlanOptions o = p.spec().plan;
  EXPECT_EQ(o.taylor_order, 10);
  EXPECT_TRUE(o.tighten_by_remainder);
  std::vector<AlmIteration> history;
  const PlanResult r = quietPlan(p, o, &history);
  ASSERT_TRUE(converged(r)) << "the planner does not converge on planar_swing.yaml: "
                            << describe(r);
  ASSERT_EQ(r.status, PlanStatus::converged_certified) << describe(r);
  EXPECT_TRUE(r.certificate.allProven());
  EXPECT_TRUE(r.worst.empty()) << describe(r);
  // Progress reports: one per outer iteration, in order, with growing elapsed time.
  ASSERT_EQ(static_cast<int>(history.size()), r.alm.outer_iterations);
  EXPECT_EQ(r.alm.history.size(), history.size());
  for (std::size_t k = 1; k < history.size(); ++k)
    EXPECT_GE(history[k].elapsed, history[k - 1].elapsed);
  // From rest, far from the target posture, some row is violated and the report names it (a
  // label of the optimiser's rows); the time split is filled in.
  EXPECT_GT(history.front().max_violation, 0.0);
  for (const auto& it : history) {
    if (it.max_violation > 0.0) {
      EXPECT_FALSE(it.worst.empty()) << "outer " << it.outer;
    }
    EXPECT_GE(it.evaluation_seconds, 0.0);
    EXPECT_GE(it.linear_solver_seconds, 0.0);
  }
  EXPECT_LE(history.back().max_violation, p.spec().plan.alm.constraint_tolerance);

  // Independent checks of the motion: the two postures, at rest at both ends, T in bounds,
  // torques within their limits at dense samples, and the certificate reproduced from scratch.
  const BSpline spline = p.spline(r.x);
  const double T = p.duration(r.x);
  EXPECT_GE(T, p.spec().duration.min);
  EXPECT_LE(T, p.spec().duration.max);
  EXPECT_TRUE(spline.evaluateAtTime(0.0, T, 0).isApprox(p.startPosture(), 1e-12));
  EXPECT_TRUE(spline.evaluateAtTime(T, T, 0).isApprox(Eigen::Vector2d(0.3, 0.6), 1e-12));
  for (double t : {0.0, T}) {
    EXPECT_LT(spline.evaluateAtTime(t, T, 1).norm(), 1e-9) << "velocity at t = " << t;
    EXPECT_LT(spline.evaluateAtTime(t, T, 2).norm(), 1e-9) << "acceleration at t = " << t;
  }
  EXPECT_LE(maxTorqueRatio(p, r.x), 1.0);
  // The joint-2 limit binds: the motion uses most of it (else the test would not test it).
  const auto range = test::sampleRows(p, r.x, 2001);
  const int r2 = test::rowIndex(p, "torque[joint2]");
  EXPECT_GT(range.max[r2], 0.95 * p.rows()[r2].hi);
  const Certificate again = certify(p, r.x, test::certifyOn(p, 1));
  EXPECT_TRUE(again.allProven());
  EXPECT_EQ(again.entries.size(), r.certificate.entries.size());
  EXPECT_DOUBLE_EQ(r.objective, objectiveValue(p, r.x, o.taylor_order));
  EXPECT_GT(r.objective, 0.0);
}

TEST(Plan, PlanarReachOfATipPositionConvergesAndCertifies) {
  // The end posture is a decision block; the tip position at t = T (an instant row) fixes it.
  const Problem p = dataProblem("planar_reach.yaml");
  const PlanResult r = quietPlan(p, p.spec().plan);
  ASSERT_TRUE(converged(r)) << "the planner does not converge on planar_reach.yaml: "
                            << describe(r);
  ASSERT_EQ(r.status, PlanStatus::converged_certified) << describe(r);
  // The tip at T, by forward kinematics of the planned end posture.
  const double T = p.duration(r.x);
  const Eigen::VectorXd q = p.spline(r.x).evaluateAtTime(T, T, 0);
  Data<double> data(p.model());
  forwardKinematics(p.model(), data, q);
  const Eigen::Vector3d tip =
      framePlacement(p.model(), data, p.model().frameIndex("tip")).translation;
  EXPECT_NEAR(tip.x(), 0.884, 1e-3);
  EXPECT_NEAR(tip.z(), 0.569, 1e-3);
  EXPECT_LE(maxTorqueRatio(p, r.x), 1.0);
}

// at_instants.tolerance is |value - target| <= tolerance in the optimiser too: a second target
// for the tip's x at T, 0.8 tolerance from the first, is satisfiable only as a range (as two
// equalities it was infeasible, and the penalty grew to its cap). The plan converges and
// certifies, and the penalty stays where the problem without it leaves it.
TEST(Plan, InstantTargetsWithinTheirToleranceAreRangesNotEqualities) {
  ProblemSpec spec = test::dataSpec("planar_reach.yaml");
  ASSERT_EQ(spec.constraints.at_instants.size(), 1u);
  const std::vector<AlmIteration> alone = [&] {
    std::vector<AlmIteration> h;
    quietPlan(Problem(spec), spec.plan, &h);
    return h;
  }();
  InstantSpec second = spec.constraints.at_instants[0];
  const double nan = std::numeric_limits<double>::quiet_NaN();
  second.position = Eigen::Vector3d(0.884 + 0.8 * second.tolerance, nan, nan);
  spec.constraints.at_instants.push_back(second);
  const Problem p(spec);
  ASSERT_EQ(p.instantRows().size(), 3u);
  std::vector<AlmIteration> history;
  const PlanResult r = quietPlan(p, spec.plan, &history);
  ASSERT_EQ(r.status, PlanStatus::converged_certified) << describe(r);
  ASSERT_FALSE(history.empty());
  ASSERT_FALSE(alone.empty());
  EXPECT_LE(history.back().penalty, 10.0 * alone.back().penalty);
  const double T = p.duration(r.x);
  Data<double> data(p.model());
  forwardKinematics(p.model(), data, p.spline(r.x).evaluateAtTime(T, T, 0));
  const double x = framePlacement(p.model(), data, p.model().frameIndex("tip")).translation.x();
  EXPECT_LE(std::fabs(x - 0.884), 1e-3);
  EXPECT_LE(std::fabs(x - (0.884 + 0.8e-3)), 1e-3);
}

TEST(Plan, BipedWithDeclaredSolesConvergesAndCertifies) {
  // A URDF with ankle links only; the soles (and a toe on the left sole) come from robot.frames.
  // The left sole's velocity at T / 2 and the toe's height at dense samples are checked on the
  // robot with those frames written into the URDF (fixed links), not through addFrame.
  const Problem p = dataProblem("ankle_biped_step.yaml");
  const PlanResult r = quietPlan(p, p.spec().plan);
  ASSERT_TRUE(converged(r)) << "the planner does not converge on ankle_biped_step.yaml: "
                            << describe(r);
  ASSERT_EQ(r.status, PlanStatus::converged_certified) << describe(r);
  std::ifstream in(std::string(SIPLINE_SIP_TEST_DATA) + "/../../dynamics/data/ankle_biped.urdf");
  std::stringstream xml;
  xml << in.rdbuf();
  std::string urdf = xml.str();
  urdf.replace(
      urdf.find("</robot>"), 8,
      "<link name=\"l_sole\"/><joint name=\"ls\" type=\"fixed\"><parent link=\"l_ankle\"/>"
      "<child link=\"l_sole\"/><origin xyz=\"0.03 0 -0.08\" rpy=\"-0.03 -0.05 0\"/></joint>"
      "<link name=\"l_toe\"/><joint name=\"lt\" type=\"fixed\"><parent link=\"l_sole\"/>"
      "<child link=\"l_toe\"/><origin xyz=\"0.08 0 0\"/></joint></robot>");
  const Model ref = Model::fromUrdf(urdf, "r_ankle");
  Data<double> data(ref);
  const BSpline spline = p.spline(r.x);
  const double T = p.duration(r.x);
  forwardKinematics(ref, data, Eigen::VectorXd(spline.evaluateAtTime(0.5 * T, T, 0)),
                    Eigen::VectorXd(spline.evaluateAtTime(0.5 * T, T, 1)));
  EXPECT_NEAR(frameVelocity(ref, data, ref.frameIndex("l_sole")).linear.x(), 0.3, 1e-3);
  const int samples = test::kDenseSamples / 20;
  for (int k = 0; k < samples; ++k) {
    const double t = T * k / (samples - 1);
    forwardKinematics(ref, data, Eigen::VectorXd(spline.evaluateAtTime(t, T, 0)));
    EXPECT_GE(framePlacement(ref, data, ref.frameIndex("l_toe")).translation.z(), -0.078)
        << "t = " << t;
  }
  EXPECT_LE(maxTorqueRatio(p, r.x), 1.0);
}

TEST(Plan, HumanoidFootLiftConvergesAndCertifies) {
  // A short, easy humanoid problem: 30 joints, every constraint kind, the free foot 3 cm up at
  // T / 2. Checked independently: the foot's height at T / 2 and the right hand's pose (held)
  // and the free foot above the ground at dense samples.
  const Problem p = dataProblem("humanoid_lift.yaml");
  const PlanResult r = quietPlan(p, p.spec().plan);
  ASSERT_TRUE(converged(r)) << "the planner does not converge on humanoid_lift.yaml: "
                            << describe(r);
  ASSERT_EQ(r.status, PlanStatus::converged_certified) << describe(r);
  const BSpline spline = p.spline(r.x);
  const double T = p.duration(r.x);
  const Model& model = p.model();
  Data<double> data(model);
  const int foot = model.frameIndex("l_sole"), hand = model.frameIndex("r_hand");
  forwardKinematics(model, data, Eigen::VectorXd(spline.evaluateAtTime(0.0, T, 0)));
  updateFramePlacements(model, data);
  const Placement<double> hand0 = data.frame_placements[static_cast<std::size_t>(hand)];
  forwardKinematics(model, data, Eigen::VectorXd(spline.evaluateAtTime(0.5 * T, T, 0)));
  EXPECT_NEAR(framePlacement(model, data, foot).translation.z(), 0.03, 2e-3);
  const int samples = test::kDenseSamples / 20;
  for (int k = 0; k < samples; ++k) {
    const double t = T * k / (samples - 1);
    forwardKinematics(model, data, Eigen::VectorXd(spline.evaluateAtTime(t, T, 0)));
    updateFramePlacements(model, data);
    const auto& h = data.frame_placements[static_cast<std::size_t>(hand)];
    EXPECT_LE((h.translation - hand0.translation).cwiseAbs().maxCoeff(), 0.005) << "t = " << t;
    EXPECT_LE((h.rotation - hand0.rotation).cwiseAbs().maxCoeff(), 0.02) << "t = " << t;
    EXPECT_GE(data.frame_placements[static_cast<std::size_t>(foot)].translation.z(), -0.002)
        << "t = " << t;
  }
  EXPECT_LE(maxTorqueRatio(p, r.x), 1.0);
}

// sampledViolation (plan.hpp) measures the motion's own values against the rows, without an
// enclosure: nothing is missed at a certified motion, while the planar arm held horizontal
// under a 1 N m torque limit (it needs 18.4 N m) misses its torque row by 17 limits. A certified
// first solve is not refined and needs no hint.
TEST(Plan, SampledViolationMeasuresTheMotionNotItsEnclosures) {
  const Problem p = dataProblem("planar_swing.yaml");
  const PlanResult r = quietPlan(p, p.spec().plan);
  ASSERT_EQ(r.status, PlanStatus::converged_certified) << describe(r);
  EXPECT_EQ(sampledViolation(p, r.x, 400), 0.0);
  EXPECT_EQ(r.sampled_violation, 0.0);
  ASSERT_EQ(r.refinements.size(), 1u);
  EXPECT_EQ(r.refinements[0].subdivisions, 1);
  EXPECT_EQ(r.refinements[0].status, PlanStatus::converged_certified);
  EXPECT_EQ(r.subdivisions, 1);
  EXPECT_TRUE(r.hint.empty()) << r.hint;
  EXPECT_GE(r.objective, 0.0);

  const Problem q = dataProblem("planar_infeasible.yaml");
  const double v = sampledViolation(q, q.initialGuess(), 100);
  EXPECT_GT(v, 15.0);
  EXPECT_LT(v, 20.0);
}

TEST(Plan, InfeasibleTorqueLimitsEndWithAStatusNamingTheTorqueRows) {
  // 1 N m against the 18.4 N m that the fixed horizontal start posture needs: no motion is
  // feasible. The planner must say so as a status (not an exception), name the torque rows
  // among the worst constraints, and stop after its few outer iterations.
  const Problem p = dataProblem("planar_infeasible.yaml");
  std::vector<AlmIteration> history;
  const PlanResult r = quietPlan(p, p.spec().plan, &history);
  EXPECT_TRUE(r.status == PlanStatus::infeasible || r.status == PlanStatus::iteration_limit)
      << describe(r);
  // The evidence of `infeasible`: the motion's own values miss the rows (no enclosure is loose),
  // so the plan is not refined, and the hint says what conflicts.
  EXPECT_GT(r.sampled_violation, std::max(1.0, 1e3 * p.spec().plan.alm.constraint_tolerance))
      << describe(r);
  ASSERT_EQ(r.refinements.size(), 1u) << describe(r);
  EXPECT_FALSE(r.hint.empty());
  EXPECT_LE(r.alm.outer_iterations, p.spec().plan.alm.max_outer_iterations) << describe(r);
  EXPECT_GT(r.alm.max_violation, 10.0) << describe(r);
  ASSERT_FALSE(r.worst.empty());
  EXPECT_THAT(r.worst.front(), HasSubstr("torque[joint1]"));
  // The certificate agrees: the torque at the fixed start is violated.
  EXPECT_FALSE(r.certificate.allProven());
  EXPECT_GT(r.certificate.violated, 0);
  bool torque_violated = false;
  for (const auto& e : r.certificate.entries) {
    torque_violated =
        torque_violated || (e.constraint == "torque[joint1]" && e.status == Status::violated);
  }
  EXPECT_TRUE(torque_violated);
}

TEST(Plan, GridMethodPlanGetsTheRigorousVerdict) {
  // The classical method at 10 instants plans the swing; the status reflects the rigorous
  // certificate of the result (certified only if every constraint is proven), whatever the grid
  // believed.
  const Problem p = dataProblem("planar_swing.yaml");
  PlanOptions o = p.spec().plan;
  o.method = EvaluationMethod::grid;
  o.grid_points = 10;
  const PlanResult r = quietPlan(p, o);
  ASSERT_TRUE(converged(r)) << "the grid-method planner does not converge on planar_swing.yaml: "
                            << describe(r);
  const Certificate c = certify(p, r.x, test::certifyOn(p, 1));
  EXPECT_EQ(r.certificate.allProven(), c.allProven());
  EXPECT_EQ(r.status == PlanStatus::converged_certified, c.allProven()) << describe(r);
  // The grid is satisfied at its own instants.
  EvaluateOptions g;
  g.method = EvaluationMethod::grid;
  g.grid_points = 10;
  const Evaluation ev = evaluate(p, r.x, g);
  for (std::size_t k = 0; k < p.rows().size(); ++k) {
    EXPECT_GE(ev.worst_margin[k] * p.rows()[k].scale, -1e-3) << p.rows()[k].name;
  }
}

TEST(Plan, AnalyticAndJetJacobiansPlanTheSameCertifiedMotion) {
  // The 30-joint humanoid lift (torque, torque change, contact, held pose, frame box, instant
  // rows): the optimiser differentiated analytically and with Jets reaches the same certified
  // motion. The Jacobians agree to rounding (analytic_jacobian_test.cpp); where an inner solve
  // stops (Ceres' relative function tolerance) is sensitive to rounding, so the inner iterations
  // may differ by a few (164 and 151 measured), never the outcome.
  const Problem p = dataProblem("humanoid_lift.yaml");
  PlanOptions o = p.spec().plan;
  EXPECT_EQ(o.jacobian, JacobianMode::automatic);
  o.jacobian = JacobianMode::jet;
  const PlanResult jet = quietPlan(p, o);
  o.jacobian = JacobianMode::analytic;
  const PlanResult analytic = quietPlan(p, o);
  ASSERT_EQ(jet.status, PlanStatus::converged_certified) << describe(jet);
  ASSERT_EQ(analytic.status, PlanStatus::converged_certified) << describe(analytic);
  EXPECT_EQ(analytic.alm.outer_iterations, jet.alm.outer_iterations);
  EXPECT_LE(std::abs(analytic.alm.total_inner_iterations - jet.alm.total_inner_iterations),
            std::max(3, jet.alm.total_inner_iterations / 10))
      << describe(jet) << "\n"
      << describe(analytic);
  EXPECT_NEAR(analytic.objective, jet.objective, 1e-6 * std::abs(jet.objective));
  EXPECT_EQ(analytic.certificate.entries.size(), jet.certificate.entries.size());
  EXPECT_LE((analytic.x - jet.x).cwiseAbs().maxCoeff(), 1e-4);
}

TEST(Plan, AnalyticAndJetJacobiansPlanTheSameCertifiedMotionWithClearanceRows) {
  // examples/reach_around.yaml (the arm round a pole: capsule max rows, binding) planned with
  // analytic and with Jet Jacobians: the same certified motion (206 inner iterations both ways,
  // cost equal to 4e-11 measured).
  const Problem p = Problem::load(test::examplePath("reach_around.yaml"));
  PlanOptions o = p.spec().plan;
  // The path measured with the cubic line search; with bisection the two paths part after a few
  // hundred steps (rounding decides some trial steps) and the Jet one stops short of converging.
  o.alm.line_search = LineSearch::cubic;
  o.jacobian = JacobianMode::jet;
  const PlanResult jet = quietPlan(p, o);
  o.jacobian = JacobianMode::analytic;
  const PlanResult analytic = quietPlan(p, o);
  ASSERT_EQ(jet.status, PlanStatus::converged_certified) << describe(jet);
  EXPECT_EQ(analytic.status, jet.status) << describe(jet) << "\n" << describe(analytic);
  EXPECT_EQ(analytic.certificate.allProven(), jet.certificate.allProven());
  EXPECT_EQ(analytic.alm.outer_iterations, jet.alm.outer_iterations);
  EXPECT_LE(std::abs(analytic.alm.total_inner_iterations - jet.alm.total_inner_iterations),
            std::max(3, jet.alm.total_inner_iterations / 10));
  EXPECT_NEAR(analytic.objective, jet.objective, 1e-6 * std::abs(jet.objective));
  EXPECT_EQ(analytic.certificate.entries.size(), jet.certificate.entries.size());
  EXPECT_LE((analytic.x - jet.x).cwiseAbs().maxCoeff(), 1e-4);
}

TEST(Plan, AnalyticAndJetJacobiansTakeTheSameStepsWithExtraContacts) {
  // A hand contact over the whole motion, held where the hand starts (its wrench points decision
  // variables, external wrenches in the dynamics): two outer iterations of 10 inner ones with
  // analytic and with Jet Jacobians reach the same iterate (the Jacobians agree to rounding).
  // Under the sanitizers one outer iteration of 4 (the same code paths; the Jet solve alone took
  // 230 s there, the largest share of the sanitizer run).
  const std::string iterations = test::kSanitized
                                     ? "{max_outer_iterations: 1, max_inner_iterations: 4}"
                                     : "{max_outer_iterations: 2, max_inner_iterations: 10}";
  ProblemSpec spec = parseProblem(R"(robot: {urdf: hrp2_like.urdf, root: r_sole}
constraints:
  contact: {frame: r_sole}
  torque_change: {max: 500}
contacts:
  - frame: l_hand
    window: [0, 1]
    target: window_start
    point: {mu: 0.4}
solver: )" + iterations + "\n",
                                  "c.yaml", SIPLINE_SIP_TEST_MODELS);
  const Problem p(spec);
  PlanOptions o = p.spec().plan;
  o.certify = false;
  o.jacobian = JacobianMode::jet;
  const PlanResult jet = quietPlan(p, o);
  o.jacobian = JacobianMode::analytic;
  const PlanResult analytic = quietPlan(p, o);
  EXPECT_EQ(analytic.status, jet.status) << describe(jet) << "\n" << describe(analytic);
  EXPECT_EQ(analytic.alm.outer_iterations, jet.alm.outer_iterations);
  EXPECT_EQ(analytic.alm.total_inner_iterations, jet.alm.total_inner_iterations);
  EXPECT_NEAR(analytic.objective, jet.objective, 1e-6 * std::abs(jet.objective));
  // 20 trust-region steps amplify the paths' rounding differences (1.6e-6 with the blocks
  // compressed to their QR factors, below 1e-6 without).
  EXPECT_LE((analytic.x - jet.x).cwiseAbs().maxCoeff(), 1e-5);
  EXPECT_GT((jet.x - p.initialGuess()).cwiseAbs().maxCoeff(), 1e-3);  // it moved
}

TEST(Plan, OptionsComeFromTheProblemFile) {
  const ProblemSpec spec = test::dataSpec("planar_infeasible.yaml");
  const PlanOptions& o = spec.plan;
  EXPECT_EQ(o.method, EvaluationMethod::taylor);
  EXPECT_EQ(o.taylor_order, 5);
  EXPECT_TRUE(o.tighten_by_remainder);
  EXPECT_EQ(o.alm.max_outer_iterations, 12);
  EXPECT_EQ(o.alm.max_inner_iterations, 20);
  EXPECT_DOUBLE_EQ(o.alm.time_limit, 600.0);
  EXPECT_EQ(o.jacobian, JacobianMode::automatic);
  EXPECT_THAT([] { parseJacobianMode("fd", "--jacobian"); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("--jacobian")));
}

// plan's one validation (PlanOptions::IsValid) refuses a field set wrong in C++, naming it.
TEST(Plan, RefusesOptionsSetWrongInCodeNamingTheField) {
  const Problem p(test::dataSpec("planar_infeasible.yaml"));
  PlanOptions o = p.spec().plan;
  o.taylor_order = 7;
  EXPECT_THAT([&] { quietPlan(p, o); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  AllOf(HasSubstr("PlanOptions::taylor_order: Taylor order 7 is not built"),
                        HasSubstr("SIPLINE_SIP_ORDERS"))));
  o = p.spec().plan;
  o.alm.threads = -1;
  EXPECT_THAT([&] { plan(p, o); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  HasSubstr("PlanOptions::alm.threads: expected an integer in [0, 256], got -1")));
  o = p.spec().plan;
  o.certification.max_depth = 21;
  EXPECT_THAT([&] { quietPlan(p, o); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr(
                  "PlanOptions::certification.max_depth: expected an integer in [0, 20], got 21")));
  EXPECT_THAT([&] { certify(p, p.initialGuess(), CertifyOptions{.max_depth = 21}); },
              ::testing::ThrowsMessage<std::invalid_argument>(
                  HasSubstr("CertifyOptions::max_depth: expected an integer in [0, 20], got 21")));
  EXPECT_THAT([&] { evaluate(p, p.initialGuess(), EvaluateOptions{.grid_points = 1}); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr(
                  "EvaluateOptions::grid_points: expected an integer in [2, 20000], got 1")));
}

}  // namespace
TEST(Plan, ObjectiveReferenceIsTheTorqueSwingThroughTheEffortLimits) {
  // planar_swing.yaml: torque_change_squared over both joints, T0 = 1.5 s, URDF efforts 100 and
  // 50 N m: (100^2 + 50^2) / 1.5 = 8333.3 (N m)^2 / s.
  EXPECT_NEAR(objectiveReference(dataProblem("planar_swing.yaml")), 12500.0 / 1.5, 1e-9);
}

}  // namespace sipline::sip
