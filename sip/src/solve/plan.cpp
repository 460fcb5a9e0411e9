// Planning driver (see plan.hpp).
#include "sipline/sip/plan.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <stdexcept>
#include <thread>

#include "evaluate/remainders.hpp"
#include "sipline/sip/evaluate.hpp"
#include "solve/alm.hpp"
#include "solve/analytic_blocks.hpp"
#include "solve/blocks.hpp"
#include "util/bad_enumerator.hpp"
#include "util/number_text.hpp"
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
    case PlanStatus::time_limit:
      return "time_limit";
    case PlanStatus::not_converged:
      return "not_converged";
  }
  detail::badEnumerator("toString(PlanStatus)");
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
    for (auto& b : detail::concatenateRuns(
             problem, detail::makeGridResiduals(problem, options.grid_points, tightening,
                                                options.jacobian))) {
      alm->add(b);
    }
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
  for (auto& b : detail::makeInstantResiduals(problem, options.alm.constraint_tolerance))
    alm->add(b);
  for (auto& b : detail::makeDerivativeLimitResiduals(problem, options.safety)) alm->add(b);
  for (auto& b : detail::makeTrackResiduals(problem)) alm->add(b);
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
      for (auto& b : detail::concatenateRuns(
               *p, detail::makeGridResiduals(*p, options.grid_points, t, options.jacobian))) {
        alm->add(b);
      }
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
    case AlmStatus::stopped:
      return PlanStatus::not_converged;
    case AlmStatus::time_limit:
      return PlanStatus::time_limit;
  }
  detail::badEnumerator("statusOf(AlmStatus)");
}

}  // namespace

namespace {

// One solve of the optimiser on `rows` (the problem, or its refinement: the same decision vector
// on more intervals) from xi, certified on `problem` (its own intervals).
PlanResult solveOnce(const Problem& problem, const Problem& rows, const PlanOptions& options,
                     const Eigen::VectorXd& xi, double time_limit,
                     const std::function<void(const AlmIteration&)>& on_iteration) {
  detail::AlmProblem alm(rows.blockSizes());
  alm.setBounds(rows.lowerBounds(), rows.upperBounds());
  auto tightening = std::make_shared<detail::Tightening>();
  tightening->safety = options.safety;
  // The objective is normalised a priori by a reference magnitude (objectiveReference), so that
  // it is a weak, smooth term beside the scaled constraints: it regularises the Gauss-Newton
  // steps in the directions the constraints leave free (without it, Ceres stalls: those
  // directions get almost no damping), and does not outweigh feasibility.
  tightening->objective_scale = 1.0 / objectiveReference(rows);
  addBlocks(rows, options, tightening, &alm);
  const CornerRows corners = addCornerBlocks(rows, options, &alm);

  AlmOptions ao = options.alm;
  ao.threads = detail::resolveThreads(ao.threads);
  ao.time_limit = time_limit;
  const bool tighten = options.method == EvaluationMethod::taylor && options.tighten_by_remainder;
  const auto before = [&](const Eigen::VectorXd& x) {
    if (tighten) {
      tightening->remainder = detail::rowRemainders(rows, x, options.taylor_order, ao.threads);
      for (std::size_t c = 0; c < corners.problems.size(); ++c) {
        corners.tightening[c]->remainder =
            detail::rowRemainders(*corners.problems[c], x, options.taylor_order, ao.threads);
      }
    }
  };
  CertifyOptions co = options.certification;
  if (co.threads <= 0) co.threads = ao.threads;
  // A certified fallback: an outer iteration that meets the optimiser's rows (its violation
  // within the tolerance) but not its optimality test is certified at once (a few ms to tens of
  // ms), if its objective is below the fallback's; a proven one is kept. Should the solve's end
  // point not be certified, the fallback is the result (certified_not_converged: a safe motion,
  // possibly not optimal). With one in hand, a solve whose violation has grown to ten
  // times its least since (the divergence of plan()'s statuses) stops there: what it would reach
  // is not the motion the rows were closest to.
  struct Fallback {
    bool have = false;
    Eigen::VectorXd x;
    Certificate certificate;
    double objective = std::numeric_limits<double>::infinity();
  } fallback;
  double least = std::numeric_limits<double>::infinity();
  const auto stop_after = [&](const AlmIteration& it, const Eigen::VectorXd& x) {
    least = std::min(least, it.max_violation);
    if (!options.certify) return false;
    if (it.max_violation <= ao.constraint_tolerance && it.objective < fallback.objective) {
      Certificate c = certify(problem, x, co);
      if (c.allProven()) {
        fallback.have = true;
        fallback.x = x;
        fallback.certificate = std::move(c);
        fallback.objective = it.objective;
      }
    }
    return fallback.have && it.max_violation > 10.0 * std::max(least, ao.constraint_tolerance);
  };
  PlanResult r;
  r.alm = alm.solve(xi, ao, on_iteration, before, stop_after);
  r.x = r.alm.x;
  r.objective = objectiveValue(problem, r.x, options.taylor_order);
  // Every objective is an integral of squares: a negative or non-finite value is the truncated
  // Taylor integral far outside its expansions' range (a diverged motion), not the objective.
  if (!(r.objective >= 0.0) || !std::isfinite(r.objective)) {
    r.objective = std::numeric_limits<double>::quiet_NaN();
  }
  for (const auto& w : r.alm.worst) {
    r.worst.push_back(
        detail::describeRow(*alm.residualBlocks()[static_cast<std::size_t>(w.block)], w.row) +
        " (scaled violation " + detail::numberText(w.value) + ")");
  }
  r.status = statusOf(r.alm.status);
  r.subdivisions = rows.spec().evaluation.subdivisions;
  if (options.certify) {
    r.certificate = certify(problem, r.x, co);
    if (r.certificate.allProven()) {
      // A certified motion, converged or not (stopped at an iteration or time limit, or at the
      // penalty cap: a certified motion is no conflict).
      r.status = r.status == PlanStatus::converged_not_certified
                     ? PlanStatus::converged_certified
                     : PlanStatus::certified_not_converged;
    } else if (fallback.have) {
      // The solve's end point is not certified, an earlier iterate is: that motion.
      r.x = fallback.x;
      r.certificate = std::move(fallback.certificate);
      r.status = PlanStatus::certified_not_converged;
      r.objective = objectiveValue(problem, r.x, options.taylor_order);
      if (!(r.objective >= 0.0) || !std::isfinite(r.objective)) {
        r.objective = std::numeric_limits<double>::quiet_NaN();
      }
    }
  }
  return r;
}

// Whether a result is a certified motion (the plan's goal), then converged, then the least
// violation of the optimiser's rows.
bool better(const PlanResult& a, const PlanResult& b) {
  const auto rank = [](const PlanResult& r) {
    switch (r.status) {
      case PlanStatus::converged_certified:
        return 0;
      case PlanStatus::certified_not_converged:
        return 1;
      case PlanStatus::converged_not_certified:
        return 2;
      case PlanStatus::infeasible:
      case PlanStatus::not_converged:
      case PlanStatus::iteration_limit:
      case PlanStatus::time_limit:
        return 3;
    }
    detail::badEnumerator("better(PlanStatus)");
  };
  if (rank(a) != rank(b)) return rank(a) < rank(b);
  return a.alm.max_violation < b.alm.max_violation;
}

std::string scaled(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

// What to do about a result, for the user (PlanResult::hint).
std::string hintFor(const PlanResult& r, const PlanOptions& options, bool diverged) {
  const std::string used = std::to_string(r.subdivisions) + " interval" +
                           (r.subdivisions == 1 ? "" : "s") + " per knot span";
  switch (r.status) {
    case PlanStatus::converged_certified:
      return "";
    case PlanStatus::certified_not_converged:
      if (r.x.size() == r.alm.x.size() && r.x != r.alm.x) {
        return "the motion is certified (every constraint proven): an earlier iterate of the "
               "solve, "
               "at which the optimiser's rows were met (the solve's end point is not certified); "
               "it may not be optimal";
      }
      if (r.alm.status != AlmStatus::iteration_limit && r.alm.status != AlmStatus::time_limit) {
        return "the motion is certified (every constraint proven) but the optimiser stopped "
               "without converging (its violation no longer falling at the penalty cap): it may "
               "not be optimal";
      }
      return "the motion is certified (every constraint proven) but the optimiser stopped at its "
             "iteration or time limit: it may not be optimal (solver.max_outer_iterations, "
             "solver.time_limit)";
    case PlanStatus::converged_not_certified:
      return "the optimiser's rows are met but the certificate does not prove every constraint: "
             "undecided entries need a deeper bisection (certification.max_depth), violated ones "
             "a wider margin (a smaller limit, or more intervals: evaluation.subdivisions)";
    case PlanStatus::infeasible:
      return "at the penalty cap the motion's own sampled values still miss the rows by " +
             scaled(r.sampled_violation) +
             " (scaled): the constraints conflict near this motion; relax the worst rows listed, "
             "or start from another motion (--start)";
    case PlanStatus::not_converged:
      if (diverged) {
        return "the solve diverged (its violation grew to " + scaled(r.alm.max_violation) +
               ", scaled, ten times its least): no evidence of a conflict; the enclosures may be "
               "loose on " +
               used +
               (2 * r.subdivisions > options.max_subdivisions
                    ? "; allow more (evaluation.max_subdivisions)"
                    : "") +
               ", or start from another motion (a grid plan: plan --method grid, then --start), "
               "or narrow the duration (duration.min) if T ran to a bound";
      }
      return "the penalty reached its cap with the rows' enclosures missed by " +
             scaled(r.alm.max_violation) + " but the motion's sampled values by only " +
             scaled(r.sampled_violation) + " (scaled): the enclosures are loose on " + used +
             (2 * r.subdivisions > options.max_subdivisions
                  ? "; allow more (evaluation.max_subdivisions)"
                  : "") +
             ", or start from a grid plan of the problem (plan --method grid, then --start)";
    case PlanStatus::iteration_limit:
      return "the optimiser stopped at solver.max_outer_iterations before its rows were met; the "
             "worst rows are listed";
    case PlanStatus::time_limit:
      return "the optimiser stopped at solver.time_limit before its rows were met";
  }
  return "";
}

// Whether every entry the certificate does not prove is a point entry (an instant row, a limit on
// the control points, the duration: interval -1), exact up to rounding: shorter intervals do not
// change those, so refinement cannot help.
bool onlyPointEntriesUnproven(const Certificate& c) {
  bool any = false;
  for (const CertificateEntry& e : c.entries) {
    if (e.status == Status::proven) continue;
    if (e.interval >= 0) return false;
    any = true;
  }
  return any;
}

}  // namespace

double sampledViolation(const Problem& problem, const Eigen::VectorXd& x, int points) {
  detail::AlmProblem alm(problem.blockSizes());
  auto none = std::make_shared<detail::Tightening>();
  none->objective_scale = 0.0;
  for (auto& b : detail::makeGridResiduals(problem, points, none)) alm.add(b);
  for (auto& b : detail::makeInstantResiduals(problem, 0.0)) alm.add(b);
  for (auto& b : detail::makeDerivativeLimitResiduals(problem, 0.0)) alm.add(b);
  const std::vector<Eigen::VectorXd> values = alm.evaluate(x);
  double worst = 0.0;
  for (std::size_t b = 0; b < values.size(); ++b) {
    const auto& block = *alm.residualBlocks()[b];
    for (int r = 0; r < block.numRows(); ++r) {
      const double v = values[b][r];
      switch (block.kind(r)) {
        case detail::RowKind::inequality:
          worst = std::max(worst, v);
          break;
        case detail::RowKind::equality:
          worst = std::max(worst, std::fabs(v));
          break;
        case detail::RowKind::objective:
          break;
      }
      if (std::isnan(v)) return std::numeric_limits<double>::infinity();
    }
  }
  return worst;
}

namespace {

bool certified(PlanStatus s) {
  return s == PlanStatus::converged_certified || s == PlanStatus::certified_not_converged;
}

// One plan's solves (plan()): each solve with its honest status and record, the best result so
// far, the refined problem and the time spent.
class Planner {
 public:
  Planner(const Problem& problem, const PlanOptions& options,
          const std::function<void(const AlmIteration&)>& on_iteration,
          const std::function<void(const PlanRefinement&)>& on_refinement)
      : problem_(problem),
        options_(options),
        on_iteration_(on_iteration),
        on_refinement_(on_refinement),
        start_(std::chrono::steady_clock::now()),
        // The evidence of a conflict: the motion's sampled values miss a row by more than its
        // whole limit (a scaled violation of 1: a torque at twice its limit), or 1000
        // tolerances if more.
        evidence_(std::max(1.0, 1e3 * options.alm.constraint_tolerance)) {}

  // The solves from xi: refinement while it may help, then the continuation once (plan.hpp).
  PlanResult run(const Eigen::VectorXd& xi);

 private:
  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  bool outOfTime() const { return elapsed() >= options_.alm.time_limit; }

  // The motion's own values are checked on a grid of 4 instants per optimiser interval (at least
  // 100): the evidence of what is loose (the enclosures) and what is not (the motion).
  double sampled(const Eigen::VectorXd& x, int subdivisions) const {
    return sampledViolation(problem_, x, std::max(100, 4 * problem_.numSpans() * subdivisions + 1));
  }

  // The optimiser's rows on `subdivisions` intervals per knot span: the problem, or its
  // refinement (the same decision vector on more intervals).
  const Problem& rowsOn(int subdivisions) {
    if (subdivisions == problem_.spec().evaluation.subdivisions) return problem_;
    if (refined_ == nullptr || refined_->spec().evaluation.subdivisions != subdivisions) {
      ProblemSpec spec = problem_.spec();
      spec.evaluation.subdivisions = subdivisions;
      refined_ = std::make_unique<Problem>(std::move(spec));
    }
    return *refined_;
  }

  bool attempt(const Problem& rows, const PlanOptions& o, const Eigen::VectorXd& from, bool warm,
               PlanResult* out);
  bool continueFromGrid(const Eigen::VectorXd& xi, Eigen::VectorXd* from);
  void report(int subdivisions, EvaluationMethod method, bool warm) const;

  const Problem& problem_;
  const PlanOptions& options_;
  const std::function<void(const AlmIteration&)>& on_iteration_;
  const std::function<void(const PlanRefinement&)>& on_refinement_;
  const std::chrono::steady_clock::time_point start_;
  const double evidence_;
  std::unique_ptr<Problem> refined_;
  PlanResult best_;
  bool best_diverged_ = false;
  std::vector<PlanRefinement> refinements_;
  int total_outer_ = 0, total_inner_ = 0;
};

// One solve and its bookkeeping: the honest status (evidence or not), the solve's record, the
// best result so far. Returns whether the motion's sampled values show a conflict.
bool Planner::attempt(const Problem& rows, const PlanOptions& o, const Eigen::VectorXd& from,
                      bool warm, PlanResult* out) {
  PlanResult r = solveOnce(problem_, rows, o, from,
                           std::max(1.0, options_.alm.time_limit - elapsed()), on_iteration_);
  total_outer_ += r.alm.outer_iterations;
  total_inner_ += r.alm.total_inner_iterations;
  const int s = rows.spec().evaluation.subdivisions;
  PlanRefinement step;
  step.subdivisions = s;
  step.method = o.method;
  step.warm_start = warm;
  step.max_violation = r.alm.max_violation;
  step.outer_iterations = r.alm.outer_iterations;
  step.sampled_violation = sampled(r.x, s);
  r.sampled_violation = step.sampled_violation;
  // Honest statuses: the ALM stops at its penalty cap with the violation not shrinking. That
  // is called infeasible only with evidence from the motion itself: its sampled values (no
  // enclosure) still miss a row by more than `evidence`. Otherwise the enclosures may be what
  // is loose: not_converged, with a hint.
  // A diverged solve (its violation at the end ten times its least one) gives no evidence:
  // the motion it ends at is not the one the constraints were closest to.
  double least = std::numeric_limits<double>::infinity();
  for (const AlmIteration& h : r.alm.history) least = std::min(least, h.max_violation);
  const bool diverged =
      r.alm.max_violation > 10.0 * std::max(least, options_.alm.constraint_tolerance);
  const bool conflict = r.sampled_violation > evidence_ && !diverged;
  if (r.status == PlanStatus::infeasible && !conflict) r.status = PlanStatus::not_converged;
  step.status = r.status;
  refinements_.push_back(step);
  const bool first = refinements_.size() == 1;
  if (first || better(r, best_)) {
    best_ = r;
    best_diverged_ = diverged;
  }
  *out = std::move(r);
  return conflict;
}

// Continuation, once: the grid method's solve from the plan's start (its rows are the motion's
// values at instants, no enclosure: it reaches the point rows a Taylor solve stalled short of),
// certified like any plan. Returns whether the Taylor rows are to be solved again from the grid's
// motion (*from): not when the grid's motion shows a conflict or is certified, nor out of time.
bool Planner::continueFromGrid(const Eigen::VectorXd& xi, Eigen::VectorXd* from) {
  PlanOptions grid = options_;
  grid.method = EvaluationMethod::grid;
  PlanResult g;
  if (attempt(problem_, grid, xi, false, &g) || certified(g.status) || outOfTime()) return false;
  *from = g.x;
  return true;
}

// Announces the next solve: its intervals per knot span and method (grid: the continuation).
void Planner::report(int subdivisions, EvaluationMethod method, bool warm) const {
  if (!on_refinement_) return;
  PlanRefinement next = refinements_.back();
  next.subdivisions = subdivisions;
  next.method = method;
  next.warm_start = warm;
  on_refinement_(next);
}

PlanResult Planner::run(const Eigen::VectorXd& xi) {
  Eigen::VectorXd from = xi;
  bool warm = false;
  for (int s = problem_.spec().evaluation.subdivisions;;) {
    PlanResult r;
    const bool conflict = attempt(rowsOn(s), options_, from, warm, &r);
    const PlanStatus got = r.status;
    if (certified(got) || options_.method != EvaluationMethod::taylor ||
        got == PlanStatus::time_limit || conflict || outOfTime()) {
      break;
    }
    // Refine when no certified motion came out, the optimiser's rows are Taylor enclosures, the
    // budget allows it, the motion's own values give no evidence of a conflict (they miss no
    // row by more than `evidence`), and some interval entry is not proven: then the enclosures
    // may be what is loose, and shorter intervals tighten them (their remainders shrink like
    // h^(N+1), the Bernstein bounds like h^2). A motion whose values miss a row by a whole limit
    // is not helped by tighter enclosures, nor one whose unproven entries are all point rows.
    const bool point_only = options_.certify && onlyPointEntriesUnproven(r.certificate);
    if (!point_only && 2 * s <= options_.max_subdivisions) {
      report(2 * s, EvaluationMethod::taylor, warm);
      s *= 2;
      continue;
    }
    if (warm) break;
    report(s, EvaluationMethod::grid, false);
    if (!continueFromGrid(xi, &from)) break;
    warm = true;
  }
  best_.refinements = std::move(refinements_);
  best_.alm.outer_iterations = total_outer_;
  best_.alm.total_inner_iterations = total_inner_;
  best_.hint = hintFor(best_, options_, best_diverged_);
  best_.seconds = elapsed();
  return std::move(best_);
}

}  // namespace

PlanResult plan(const Problem& problem, const PlanOptions& options, const Eigen::VectorXd* x0,
                const std::function<void(const AlmIteration&)>& on_iteration,
                const std::function<void(const PlanRefinement&)>& on_refinement) {
  Planner planner(problem, options, on_iteration, on_refinement);
  const Eigen::VectorXd xi = x0 != nullptr ? *x0 : problem.initialGuess();
  if (std::string error; !options.IsValid(&error)) throw std::invalid_argument(error);
  return planner.run(xi);
}

}  // namespace sipline::sip
