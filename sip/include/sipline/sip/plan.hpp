// Planning: the problem solved by the augmented-Lagrangian method on Ceres (docs/method.md), then
// certified (certify.hpp). Options: PlanOptions (options.hpp; a problem file's are
// ProblemSpec::plan). Outcomes are a status, not exceptions.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sipline/sip/certify.hpp"
#include "sipline/sip/options.hpp"
#include "sipline/sip/problem.hpp"
#include "sipline/sip/solver.hpp"

namespace sipline::sip {

enum class PlanStatus {
  converged_certified,      // feasible for the optimiser and every constraint proven
  converged_not_certified,  // feasible for the optimiser, some constraint violated/undecided
  certified_not_converged,  // stopped by an iteration or time limit, but every constraint proven,
                            // or the solve's end point not certified but an earlier iterate that
                            // met the optimiser's rows is (returned): a safe motion, possibly
                            // not optimal
  // The penalty reached its cap with the violation not shrinking, and the motion's own sampled
  // values (no enclosure) still miss a row by more than its whole limit (a scaled violation of
  // 1, or 1000 tolerances if more) and the solve did not diverge (its final violation at most
  // ten times its least): local evidence that the constraints conflict, not a proof.
  infeasible,
  iteration_limit,  // outer iterations exhausted before feasibility
  time_limit,
  // The penalty reached its cap with the violation not shrinking, but without that evidence:
  // the motion's sampled values miss the rows by less (the enclosures may be what is loose).
  not_converged,
};
const char* toString(PlanStatus s);

// One solve of a plan at one refinement: the optimiser's intervals per knot span, its outcome,
// the largest scaled violation of its rows (enclosures) and of the motion's sampled values.
struct PlanRefinement {
  int subdivisions = 1;
  // The solve's rows (taylor; grid: the continuation's solve) and whether it started from the
  // previous grid solve's motion instead of the plan's start.
  EvaluationMethod method = EvaluationMethod::taylor;
  bool warm_start = false;
  PlanStatus status = PlanStatus::iteration_limit;
  double max_violation = 0.0, sampled_violation = 0.0;
  int outer_iterations = 0;
};

struct PlanResult {
  PlanStatus status = PlanStatus::iteration_limit;
  Eigen::VectorXd x;
  AlmResult alm;
  Certificate certificate;
  double objective = 0.0;          // integral of the objective integrand at x
  std::vector<std::string> worst;  // the binding / worst constraints (optimiser rows)
  // The optimiser's intervals per knot span of the solve returned (evaluation.subdivisions, or
  // more after refinement), every solve made (the first at evaluation.subdivisions), and the
  // largest scaled violation of the rows by the returned motion's sampled values.
  int subdivisions = 1;
  std::vector<PlanRefinement> refinements;
  double sampled_violation = 0.0;
  // What to do about the outcome, in a sentence ("" when converged_certified).
  std::string hint;
  double seconds = 0.0;  // the whole plan: every solve and certificate
};

// The objective's reference magnitude, by which the optimiser divides it (the objective's weight
// is not in it: it scales the objective against the constraints): over the initial duration T0,
// sum_j (e_j / T0)^2 T0 for torque_change_squared (each torque swinging through its effort limit
// e_j once), sum_j e_j^2 T0 for torque_squared; joints without a finite positive limit are left
// out, and 1 when nothing is left.
double objectiveReference(const Problem& problem);

// The largest scaled violation of the problem's rows by the motion x's own values at `points`
// instants t_k = k T / (points - 1) (the grid rows, without safety margin or remainder), its
// instant rows and its derivative limits: 0 when every sample meets every row.
double sampledViolation(const Problem& problem, const Eigen::VectorXd& x, int points);

// Plans from x0 (default: problem.initialGuess()). Refinement: when a solve ends without a
// certified motion (not at the time limit), the optimiser's rows are Taylor enclosures, and the
// motion's sampled values give no evidence of a conflict (as for `infeasible` above), the
// problem is solved again from x0 with the optimiser's rows on twice as many intervals per knot
// span, up to PlanOptions::max_subdivisions; the certificate always keeps the problem's own
// intervals (and bisects them). The best solve is returned (certified, then converged, then the
// least violation); on_refinement is told before each new solve. `alm` is the returned solve's,
// but for its outer and inner iteration counts: those of every solve.
PlanResult plan(const Problem& problem, const PlanOptions& options,
                const Eigen::VectorXd* x0 = nullptr,
                const std::function<void(const AlmIteration&)>& on_iteration = {},
                const std::function<void(const PlanRefinement&)>& on_refinement = {});

}  // namespace sipline::sip
