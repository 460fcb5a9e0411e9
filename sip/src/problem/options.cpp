// Options derived in one place (see options.hpp).
#include "sipline/sip/options.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "sipline/sip/taylor_orders.hpp"

namespace sipline::sip {

namespace {

template <int... Ns>
std::vector<int> ordersOf(std::integer_sequence<int, Ns...> /*unused*/) {
  return {Ns...};
}

std::string joined(const std::vector<int>& v) {
  std::string s;
  for (int x : v) s += (s.empty() ? "" : ", ") + std::to_string(x);
  return s;
}

}  // namespace

int checkRange(int value, OptionRange range, const std::string& where) {
  if (value < range.min || value > range.max) {
    throw std::invalid_argument(where + ": expected an integer in [" + std::to_string(range.min) +
                                ", " + std::to_string(range.max) + "], got " +
                                std::to_string(value));
  }
  return value;
}

const std::vector<int>& builtTaylorOrders() {
  static const std::vector<int> orders = ordersOf(BuiltTaylorOrders{});
  return orders;
}

int checkTaylorOrder(int order, const std::string& where) {
  checkRange(order, ranges::kTaylorOrder, where);
  for (int o : builtTaylorOrders()) {
    if (o == order) return order;
  }
  throw std::invalid_argument(where + ": Taylor order " + std::to_string(order) +
                              " is not built; this build has " + joined(builtTaylorOrders()) +
                              " (CMake option SIPLINE_SIP_ORDERS, any subset of 2..12)");
}

const char* toString(RemainderMode m) {
  switch (m) {
    case RemainderMode::none:
      return "none";
    case RemainderMode::truncation:
      return "truncation";
    default:
      return "rigorous";
  }
}

RemainderMode parseRemainderMode(const std::string& s, const std::string& where) {
  if (s == "none") return RemainderMode::none;
  if (s == "truncation") return RemainderMode::truncation;
  if (s == "rigorous") return RemainderMode::rigorous;
  throw std::invalid_argument(where + ": expected none, truncation or rigorous, got '" + s + "'");
}

EvaluationMethod parseEvaluationMethod(const std::string& s, const std::string& where) {
  if (s == "taylor") return EvaluationMethod::taylor;
  if (s == "grid") return EvaluationMethod::grid;
  if (s == "interval") return EvaluationMethod::interval;
  throw std::invalid_argument(where + ": expected taylor, grid or interval, got '" + s + "'");
}

const char* toString(JacobianMode m) {
  switch (m) {
    case JacobianMode::automatic:
      return "auto";
    case JacobianMode::analytic:
      return "analytic";
    default:
      return "jet";
  }
}

JacobianMode parseJacobianMode(const std::string& s, const std::string& where) {
  if (s == "auto") return JacobianMode::automatic;
  if (s == "analytic") return JacobianMode::analytic;
  if (s == "jet") return JacobianMode::jet;
  throw std::invalid_argument(where + ": expected auto, analytic or jet, got '" + s + "'");
}

CertifyOptions certifyOptions(const ProblemSpec& spec, const OptionOverrides& o) {
  CertifyOptions c;
  c.taylor_order = checkTaylorOrder(o.taylor_order.value_or(spec.certification.taylor_order),
                                    o.taylor_order ? "--order" : "certification.order");
  c.max_depth = checkRange(o.max_depth.value_or(spec.certification.max_depth),
                           ranges::kCertifyDepth, "--max-depth");
  c.threads =
      checkRange(o.threads.value_or(spec.evaluation.threads), ranges::kThreads, "--threads");
  c.elementary =
      o.fast_libm.value_or(false) ? ElementaryBackend::libm_4ulp : ElementaryBackend::mpfr;
  return c;
}

EvaluateOptions evaluateOptions(const ProblemSpec& spec, const OptionOverrides& o) {
  EvaluateOptions e;
  e.method = o.method.value_or(spec.evaluation.method);
  e.taylor_order = checkTaylorOrder(o.taylor_order.value_or(spec.evaluation.taylor_order),
                                    o.taylor_order ? "--order" : "evaluation.order");
  e.remainder = o.remainder.value_or(spec.evaluation.remainder);
  e.grid_points = checkRange(o.grid_points.value_or(spec.evaluation.grid_points),
                             ranges::kGridPoints, "--grid-points");
  e.interval_depth = checkRange(o.interval_depth.value_or(spec.evaluation.interval_depth),
                                ranges::kIntervalDepth, "--depth");
  e.threads =
      checkRange(o.threads.value_or(spec.evaluation.threads), ranges::kThreads, "--threads");
  return e;
}

PlanOptions planOptions(const ProblemSpec& spec, const OptionOverrides& o) {
  PlanOptions p;
  p.method = o.method.value_or(spec.evaluation.method == EvaluationMethod::grid
                                   ? EvaluationMethod::grid
                                   : EvaluationMethod::taylor);
  if (p.method == EvaluationMethod::interval) {
    throw std::invalid_argument("--method: plan supports taylor or grid, got interval");
  }
  p.taylor_order = checkTaylorOrder(o.taylor_order.value_or(spec.evaluation.taylor_order),
                                    o.taylor_order ? "--order" : "evaluation.order");
  p.tighten_by_remainder = o.tighten_by_remainder.value_or(spec.solver.tighten_by_remainder);
  p.jacobian = o.jacobian.value_or(spec.solver.jacobian);
  p.corners = o.corners.value_or(spec.uncertain.plan_corners);
  p.grid_points = checkRange(o.grid_points.value_or(spec.evaluation.grid_points),
                             ranges::kGridPoints, "--grid-points");
  p.max_subdivisions = spec.evaluation.max_subdivisions > 0
                           ? spec.evaluation.max_subdivisions
                           : std::max(4, spec.evaluation.subdivisions);
  p.alm.max_outer_iterations = spec.solver.max_outer_iterations;
  p.alm.max_inner_iterations = spec.solver.max_inner_iterations;
  p.alm.constraint_tolerance = spec.solver.constraint_tolerance;
  p.alm.initial_penalty = spec.solver.initial_penalty;
  p.alm.penalty_growth = spec.solver.penalty_growth;
  p.alm.max_penalty = spec.solver.max_penalty;
  p.alm.time_limit = spec.solver.time_limit;
  p.alm.line_search = spec.solver.line_search;
  p.alm.threads =
      checkRange(o.threads.value_or(spec.evaluation.threads), ranges::kThreads, "--threads");
  p.certify = o.certify.value_or(true);
  p.certification = certifyOptions(spec, o);
  // The certificate at the end of a plan always uses the problem's certification order.
  p.certification.taylor_order = spec.certification.taylor_order;
  return p;
}

}  // namespace sipline::sip
