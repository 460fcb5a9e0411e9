// The options of the three algorithms — plan, evaluate, certify — derived in one place.
//
// planOptions, evaluateOptions and certifyOptions read the problem file's `evaluation`, `solver`
// and `certification` sections and apply the command line's overrides (OptionOverrides), each
// checked against the same range as its YAML key (OptionRange below), so a value is valid or
// invalid the same way wherever it comes from. The algorithms read only their options.
//
// Two orders that are never the same word: the *spline order* K of the B-splines (problem key
// `spline.order`, Problem::splineOrder()) and the *Taylor order* N of the Taylor models (keys
// `evaluation.order`, `certification.order`, the fields `taylor_order` below). The Taylor orders
// a build can run are those it instantiates: the CMake cache variable SIPLINE_SIP_ORDERS
// (default "5;10", any subset of 2..12); builtTaylorOrders() lists them.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sipline/sip/problem_spec.hpp"
#include "sipline/sip/solver.hpp"
#include "sipline/sip/taylor_orders.hpp"
#include "sipline/taylor/elementary.hpp"
#include "sipline/taylor/fwd.hpp"

namespace sipline::sip {

// The allowed range of an integer option (inclusive); the comments say why the upper end is there
// (documented in docs/problem-format.md).
struct OptionRange {
  int min, max;
};
namespace ranges {
inline constexpr OptionRange kTaylorOrder{2, 12};
inline constexpr OptionRange kSubdivisions{1, 64};
// Grid instants: the evaluation keeps every row's value at every instant (8 bytes each).
inline constexpr OptionRange kGridPoints{2, 20000};
// Interval method: 2^depth time boxes per interval, each a full dynamics pass.
inline constexpr OptionRange kIntervalDepth{0, 16};
// Certification: bisection of an undecided box, at most 2^depth boxes per interval.
inline constexpr OptionRange kCertifyDepth{0, 20};
inline constexpr OptionRange kThreads{0, 256};  // 0: all cores
// Samples of trajectory.csv (about 10 KB each on the 30-DoF kick).
inline constexpr OptionRange kSamples{2, 20001};
}  // namespace ranges

// `value` if it lies in `range`, else std::invalid_argument "<where>: expected an integer in
// [min, max], got value".
int checkRange(int value, OptionRange range, const std::string& where);

// The Taylor orders this build instantiates (ascending).
const std::vector<int>& builtTaylorOrders();
// `order` if this build instantiates it; else std::invalid_argument naming `where`, the built
// set and the CMake option that chooses it.
int checkTaylorOrder(int order, const std::string& where);

// Names of the enums as in problem files and on the command line; parse errors name `where`.
const char* toString(RemainderMode m);
RemainderMode parseRemainderMode(const std::string& s, const std::string& where);
EvaluationMethod parseEvaluationMethod(const std::string& s, const std::string& where);
const char* toString(JacobianMode m);  // auto, analytic, jet
JacobianMode parseJacobianMode(const std::string& s, const std::string& where);

struct EvaluateOptions {
  EvaluationMethod method = EvaluationMethod::taylor;
  int taylor_order = kDefaultTaylorOrder;
  RemainderMode remainder = RemainderMode::rigorous;  // none, truncation or rigorous
  int grid_points = 100;
  int interval_depth = 4;
  int bernstein_depth = 0;
  int threads = 1;  // 0: all cores
};

struct CertifyOptions {
  int taylor_order = kDefaultTaylorOrder;  // rigorous Taylor models of this order
  int max_depth = 6;                       // bisection depth of an undecided interval
  int threads = 0;                         // 0: all cores
  // Who computes sin, cos, exp, ... bounds: MPFR (correctly rounded, directed rounding: rests on
  // no unproven error bound) by default; libm_4ulp (libm widened by 4 ulps) with --fast-libm.
  ElementaryBackend elementary = ElementaryBackend::mpfr;
};

struct PlanOptions {
  EvaluationMethod method = EvaluationMethod::taylor;  // taylor or grid
  // Degree of the optimiser's row polynomials, and the order of the rigorous models whose
  // remainders tighten the rows.
  int taylor_order = kDefaultTaylorOrder;
  // Constrain each Bernstein coefficient plus the row's rigorous remainder (refreshed every outer
  // iteration) instead of the coefficient alone (taylor method only).
  bool tighten_by_remainder = true;
  int grid_points = 100;
  double safety = 2e-3;  // fraction of each limit kept free for certification
  // How the interval blocks are differentiated (taylor method; the grid blocks use Jets).
  JacobianMode jacobian = JacobianMode::automatic;
  // With uncertain parameters (docs/method.md, section 9): the rows that depend on them at every
  // corner of their box (true: the plan is robust), or at the nominal model only. The
  // certificate is the box's either way.
  bool corners = true;
  // Refinement (plan.hpp): when a solve ends without a certified motion and the motion's sampled
  // values give no evidence of a conflict, the optimiser's rows are built again on
  // twice as many intervals per knot span (the certificate keeps the problem's intervals and
  // bisects them itself), up to this many; 1 or less: no refinement.
  int max_subdivisions = 4;
  AlmOptions alm;
  bool certify = true;
  CertifyOptions certification;  // the certificate at the end of the plan
};

// What the command line may override; every value is range-checked (`where` of the error: the
// flag's name).
struct OptionOverrides {
  std::optional<EvaluationMethod> method;
  std::optional<int> taylor_order;  // --order
  std::optional<RemainderMode> remainder;
  std::optional<bool> tighten_by_remainder;
  std::optional<JacobianMode> jacobian;  // --jacobian
  std::optional<int> grid_points, interval_depth, max_depth, threads;
  std::optional<bool> certify;
  std::optional<bool> corners;    // --uncertain corners | nominal
  std::optional<bool> fast_libm;  // the certificate's elementary functions from libm + 4 ulps
};

PlanOptions planOptions(const ProblemSpec& spec, const OptionOverrides& overrides = {});
EvaluateOptions evaluateOptions(const ProblemSpec& spec, const OptionOverrides& overrides = {});
CertifyOptions certifyOptions(const ProblemSpec& spec, const OptionOverrides& overrides = {});

}  // namespace sipline::sip
