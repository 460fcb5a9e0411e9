// Planning: the problem solved by the augmented-Lagrangian method on Ceres (docs/method.md), then
// certified (certify.hpp). Options: planOptions (options.hpp). Outcomes are a status, not
// exceptions.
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
  certified_not_converged,  // stopped by an iteration or time limit, but every constraint proven:
                            // a safe motion, possibly not optimal
  infeasible,               // the penalty reached its cap with the violation not shrinking
  iteration_limit,          // outer iterations exhausted before feasibility
  time_limit,
};
const char* toString(PlanStatus s);

struct PlanResult {
  PlanStatus status = PlanStatus::iteration_limit;
  Eigen::VectorXd x;
  AlmResult alm;
  Certificate certificate;
  double objective = 0.0;          // integral of the objective integrand at x
  std::vector<std::string> worst;  // the binding / worst constraints (optimiser rows)
  double seconds = 0.0;
};

// The objective's reference magnitude, by which the optimiser divides it (the objective's weight
// is not in it: it scales the objective against the constraints): over the initial duration T0,
// sum_j (e_j / T0)^2 T0 for torque_change_squared (each torque swinging through its effort limit
// e_j once), sum_j e_j^2 T0 for torque_squared; joints without a finite positive limit are left
// out, and 1 when nothing is left.
double objectiveReference(const Problem& problem);

PlanResult plan(const Problem& problem, const PlanOptions& options,
                const Eigen::VectorXd* x0 = nullptr,
                const std::function<void(const AlmIteration&)>& on_iteration = {});

}  // namespace sipline::sip
