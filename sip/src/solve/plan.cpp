// Planning driver (see plan.hpp).
#include "sipline/sip/plan.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <thread>

#include "evaluate/remainders.hpp"
#include "sipline/sip/evaluate.hpp"
#include "solve/alm.hpp"
#include "solve/analytic_blocks.hpp"
#include "solve/blocks.hpp"
#include "util/parallel.hpp"

namespace sipline::sip {

const char* toString(PlanStatus s) {
  switch (s) {
    case PlanStatus::converged_certified:
      return "converged_certified";
    case PlanStatus::converged_not_certified:
      return "converged_not_certified";
    case PlanStatus::certified_not_converged:
      return "certified_not_converged";
    case PlanStatus::infeasible:
      return "infeasible";
    case PlanStatus::iteration_limit:
      return "iteration_limit";
    default:
      return "time_limit";
  }
}

double objectiveReference(const Problem& problem) {
  const double t0 = problem.initialDuration();
  const Eigen::VectorXd effort = problem.model().effortLimits();
  double sum = 0.0;
  for (int j : problem.objectiveJoints()) {
    const double e = effort[j];
    if (!(e > 0.0) || !std::isfinite(e)) continue;
    // torque_change_squared: a torque swinging through its limit once over T0, (e / T0)^2 T0;
    // torque_squared: a torque at its limit all along, e^2 T0.
    sum += problem.objective().type == ObjectiveType::torque_squared ? e * e * t0 : e * e / t0;
  }
  return sum > 0.0 && std::isfinite(sum) ? sum : 1.0;
}

namespace {

// The residual blocks of the problem on `alm`, sharing `tightening`.
void addBlocks(const Problem& problem, const PlanOptions& options,
               const std::shared_ptr<detail::Tightening>& tightening, detail::AlmProblem* alm) {
  if (options.method == EvaluationMethod::grid) {
    for (auto& b : detail::makeGridResiduals(problem, options.grid_points, tightening)) alm->add(b);
  } else {
    detail::ResidualOptions ro;
    ro.taylor_order = options.taylor_order;
    ro.jacobian = options.jacobian;
    if (options.jacobian == JacobianMode::analytic) {
      for (int i = 0; i < problem.numIntervals(); ++i) {
        const std::string why = detail::analyticJacobianSupport(problem, i);
        if (!why.empty()) {
          throw std::invalid_argument("jacobian analytic (solver.jacobian or --jacobian): " + why +
                                      "; use auto (analytic where possible) or jet");
        }
      }
    }
    for (int i = 0; i < problem.numIntervals(); ++i) {
      alm->add(detail::makeIntervalResidual(problem, i, ro, tightening));
    }
  }
  for (auto& b : detail::makeInstantResiduals(problem)) alm->add(b);
  for (auto& b : detail::makeDerivativeLimitResiduals(problem, options.safety)) alm->add(b);
}

// uncertain, plan: corners (docs/method.md, section 9): the rows that depend on the parameters
// again at every corner of their box, as feasibility rows (no objective), each corner with its
// own remainder enclosures. The corner problems must outlive the solve (the blocks refer to them).
struct CornerRows {
  std::vector<std::unique_ptr<Problem>> problems;
  std::vector<std::shared_ptr<detail::Tightening>> tightening;
};

CornerRows addCornerBlocks(const Problem& problem, const PlanOptions& options,
                           detail::AlmProblem* alm) {
  CornerRows corners;
  if (problem.uncertainParameters().empty() || !options.corners) return corners;
  for (int c = 0; c < problem.numCorners(); ++c) {
    auto p = std::make_unique<Problem>(problem.atCorner(c, true));
    if (p->rows().empty()) continue;
    auto t = std::make_shared<detail::Tightening>();
    t->safety = options.safety;
    t->objective_scale = 0.0;
    if (options.method == EvaluationMethod::grid) {
      for (auto& b : detail::makeGridResiduals(*p, options.grid_points, t)) alm->add(b);
    } else {
      detail::ResidualOptions ro;
      ro.taylor_order = options.taylor_order;
      ro.jacobian = options.jacobian;
      for (int i = 0; i < p->numIntervals(); ++i)
        alm->add(detail::makeIntervalResidual(*p, i, ro, t));
    }
    corners.problems.push_back(std::move(p));
    corners.tightening.push_back(std::move(t));
  }
  return corners;
}

PlanStatus statusOf(AlmStatus s) {
  switch (s) {
    case AlmStatus::converged:
      return PlanStatus::converged_not_certified;
    case AlmStatus::infeasible:
      return PlanStatus::infeasible;
    case AlmStatus::iteration_limit:
      return PlanStatus::iteration_limit;
    default:
      return PlanStatus::time_limit;
  }
}

}  // namespace

PlanResult plan(const Problem& problem, const PlanOptions& options, const Eigen::VectorXd* x0,
                const std::function<void(const AlmIteration&)>& on_iteration) {
  const auto start = std::chrono::steady_clock::now();
  const Eigen::VectorXd xi = x0 != nullptr ? *x0 : problem.initialGuess();
  checkTaylorOrder(options.taylor_order, "plan: Taylor order");
  detail::AlmProblem alm(problem.blockSizes());
  alm.setBounds(problem.lowerBounds(), problem.upperBounds());
  auto tightening = std::make_shared<detail::Tightening>();
  tightening->safety = options.safety;
  // The objective is normalised a priori by a reference magnitude (objectiveReference), so that
  // it is a weak, smooth term beside the scaled constraints: it regularises the Gauss-Newton
  // steps in the directions the constraints leave free (without it, Ceres stalls: those
  // directions get almost no damping), and does not outweigh feasibility.
  tightening->objective_scale = 1.0 / objectiveReference(problem);
  addBlocks(problem, options, tightening, &alm);
  const CornerRows corners = addCornerBlocks(problem, options, &alm);

  AlmOptions ao = options.alm;
  ao.threads = detail::resolveThreads(ao.threads);
  const bool tighten = options.method == EvaluationMethod::taylor && options.tighten_by_remainder;
  const auto before = [&](const Eigen::VectorXd& x) {
    if (tighten) {
      tightening->remainder = detail::rowRemainders(problem, x, options.taylor_order, ao.threads);
      for (std::size_t c = 0; c < corners.problems.size(); ++c) {
        corners.tightening[c]->remainder =
            detail::rowRemainders(*corners.problems[c], x, options.taylor_order, ao.threads);
      }
    }
  };
  PlanResult r;
  r.alm = alm.solve(xi, ao, on_iteration, before);
  r.x = r.alm.x;
  r.objective = objectiveValue(problem, r.x, options.taylor_order);
  for (const auto& w : r.alm.worst) {
    r.worst.push_back(
        detail::describeRow(*alm.residualBlocks()[static_cast<std::size_t>(w.block)], w.row) +
        " (scaled violation " + std::to_string(w.value) + ")");
  }
  r.status = statusOf(r.alm.status);
  if (options.certify) {
    CertifyOptions co = options.certification;
    if (co.threads <= 0) co.threads = ao.threads;
    r.certificate = certify(problem, r.x, co);
    if (r.certificate.allProven()) {
      if (r.status == PlanStatus::converged_not_certified)
        r.status = PlanStatus::converged_certified;
      if (r.status == PlanStatus::iteration_limit || r.status == PlanStatus::time_limit) {
        r.status = PlanStatus::certified_not_converged;
      }
    }
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace sipline::sip
