// Planning driver (see plan.hpp).
#include "sipline/sip/plan.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include "sipline/sip/evaluate.hpp"
#include "sipline/sip/residuals.hpp"

namespace sipline::sip {

const char* toString(PlanStatus s) {
  switch (s) {
    case PlanStatus::converged_certified: return "converged_certified";
    case PlanStatus::converged_not_certified: return "converged_not_certified";
    case PlanStatus::certified_not_converged: return "certified_not_converged";
    case PlanStatus::infeasible: return "infeasible";
    case PlanStatus::iteration_limit: return "iteration_limit";
    default: return "time_limit";
  }
}

PlanOptions planOptions(const ProblemSpec& spec) {
  PlanOptions o;
  o.method = spec.evaluation.method == EvaluationMethod::grid ? EvaluationMethod::grid : EvaluationMethod::taylor;
  o.order = spec.evaluation.order;
  o.remainder = spec.solver.tighten_by_remainder ? spec.evaluation.remainder : Remainder::none;
  o.grid_points = spec.evaluation.grid_points;
  o.alm.max_outer_iterations = spec.solver.max_outer_iterations;
  o.alm.max_inner_iterations = spec.solver.max_inner_iterations;
  o.alm.constraint_tolerance = spec.solver.constraint_tolerance;
  o.alm.initial_penalty = spec.solver.initial_penalty;
  o.alm.penalty_growth = spec.solver.penalty_growth;
  o.alm.max_penalty = spec.solver.max_penalty;
  o.alm.time_limit = spec.solver.time_limit;
  o.alm.threads = spec.evaluation.threads;
  return o;
}

double objectiveReference(const Problem& problem) {
  const auto& spec = problem.spec();
  const double t0 = spec.duration.initial;
  const Eigen::VectorXd effort = problem.model().effortLimits();
  double sum = 0.0;
  for (int j : problem.objectiveJoints()) {
    const double e = effort[j];
    if (!(e > 0.0) || !std::isfinite(e)) continue;
    // torque_change_squared: a torque swinging through its limit once over T0, (e / T0)^2 T0;
    // torque_squared: a torque at its limit all along, e^2 T0.
    sum += spec.objective.type == ObjectiveType::torque_squared ? e * e * t0 : e * e / t0;
  }
  return sum > 0.0 && std::isfinite(sum) ? sum : 1.0;
}

PlanResult plan(const Problem& problem, const PlanOptions& options, const Eigen::VectorXd* x0,
                const std::function<void(const AlmIteration&)>& on_iteration) {
  const auto start = std::chrono::steady_clock::now();
  const Eigen::VectorXd xi = x0 != nullptr ? *x0 : problem.initialGuess();
  AlmProblem alm(problem.blockSizes());
  alm.setBounds(problem.lowerBounds(), problem.upperBounds());

  auto tightening = std::make_shared<Tightening>();
  tightening->safety = options.safety;
  ResidualOptions ro;
  ro.order = options.order;
  if (options.method == EvaluationMethod::grid) {
    for (auto& b : makeGridResiduals(problem, options.grid_points, tightening)) alm.add(b);
  } else {
    for (int i = 0; i < problem.numIntervals(); ++i) alm.add(makeIntervalResidual(problem, i, ro, tightening));
  }
  for (auto& b : makeInstantResiduals(problem)) alm.add(b);
  for (auto& b : makeDerivativeLimitResiduals(problem, options.safety)) alm.add(b);

  AlmOptions ao = options.alm;
  if (ao.threads <= 0) ao.threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const bool tighten = options.method == EvaluationMethod::taylor && options.remainder == Remainder::rigorous;
  const auto before = [&](const Eigen::VectorXd& x) {
    if (tighten) tightening->remainder = rowRemainders(problem, x, options.order, ao.threads);
  };
  // The objective is normalised a priori by a reference magnitude (objectiveReference), so that
  // it is a weak, smooth term beside the scaled constraints: it regularises the Gauss-Newton
  // steps in the directions the constraints leave free (without it, Ceres stalls: those
  // directions get almost no damping), and does not outweigh feasibility.
  PlanResult r;
  tightening->objective_scale = 1.0 / objectiveReference(problem);
  r.alm = alm.solve(xi, ao, on_iteration, before);
  r.x = r.alm.x;
  r.objective = objectiveValue(problem, r.x, options.order == 5 ? 5 : 10);
  for (const auto& w : r.alm.worst) {
    r.worst.push_back(describeRow(*alm.residualBlocks()[static_cast<std::size_t>(w.block)], w.row) +
                      " (scaled violation " + std::to_string(w.value) + ")");
  }
  switch (r.alm.status) {
    case AlmStatus::converged: r.status = PlanStatus::converged_not_certified; break;
    case AlmStatus::infeasible: r.status = PlanStatus::infeasible; break;
    case AlmStatus::iteration_limit: r.status = PlanStatus::iteration_limit; break;
    case AlmStatus::time_limit: r.status = PlanStatus::time_limit; break;
  }
  if (options.certify) {
    r.certificate = certify(problem, r.x, problem.spec().certification, ao.threads);
    if (r.status == PlanStatus::converged_not_certified && r.certificate.allProven()) {
      r.status = PlanStatus::converged_certified;
    } else if ((r.status == PlanStatus::iteration_limit || r.status == PlanStatus::time_limit) &&
               r.certificate.allProven()) {
      r.status = PlanStatus::certified_not_converged;
    }
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace sipline::sip
