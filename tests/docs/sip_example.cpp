// docs/api.md, section sipline::sip (copied verbatim between the markers).
// SIPLINE_DOCS_MODELS is the repository's models/ directory (tests/docs/CMakeLists.txt).
// [example-begin sip]
#include <gtest/gtest.h>

#include <sipline/sip.hpp>

TEST(DocsExamples, Sip) {
  using namespace sipline::sip;

  // A problem file as text; relative paths are resolved against the third argument.
  const std::string yaml = R"(
robot: {urdf: planar_2link.urdf, root: base}
spline: {order: 5, control_points: 8}
duration: {min: 0.6, max: 3.0, initial: 1.5}
boundary:
  start_posture: {joint1: -1.2, joint2: 0.0}
  end_posture: {joint1: 0.3, joint2: 0.6}
constraints:
  joint_limits: {acceleration: 20.0}
  torque_limits: {limits: {joint1: 20.0, joint2: 3.78}}
solver: {max_outer_iterations: 20, constraint_tolerance: 1.0e-4, time_limit: 60}
)";
  const Problem problem(parseProblem(yaml, "<example>", SIPLINE_DOCS_MODELS));
  EXPECT_EQ(problem.numIntervals(), 4);  // one per knot span

  // One evaluation at the initial guess, three ways: Taylor models (order 10, rigorous),
  // a 100-instant grid, and the natural interval extension.
  const Eigen::VectorXd x0 = problem.initialGuess();
  for (const EvaluationMethod method :
       {EvaluationMethod::taylor, EvaluationMethod::grid, EvaluationMethod::interval}) {
    EvaluateOptions options;
    options.method = method;
    const Evaluation ev = evaluate(problem, x0, options);
    ASSERT_EQ(ev.worst_margin.size(), problem.rows().size());  // one per continuous row
  }

  // Plan: augmented Lagrangian on Ceres, then certification with rigorous Taylor models.
  PlanOptions options = problem.spec().plan;
  options.alm.progress = AlmOptions::Progress::quiet;
  const PlanResult result = plan(problem, options);
  ASSERT_EQ(result.x.size(), problem.numParameters());
  EXPECT_GE(problem.duration(result.x), 0.6);
  // Every continuous row on every interval, and every limit, has a verdict.
  for (const CertificateEntry& e : result.certificate.entries) {
    if (e.status == Status::proven) {
      EXPECT_GE(e.enclosure.lower(), e.lo);
      EXPECT_LE(e.enclosure.upper(), e.hi);
    }
  }
  EXPECT_EQ(result.certificate.proven + result.certificate.violated + result.certificate.undecided,
            static_cast<int>(result.certificate.entries.size()));
  if (result.status == PlanStatus::converged_certified) {
    EXPECT_TRUE(result.certificate.allProven());
  }
}
// [example-end]
