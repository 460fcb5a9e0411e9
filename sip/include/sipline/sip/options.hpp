// The options of the three operations — plan, evaluate, certify — one object each
// (PlanOptions, EvaluateOptions, CertifyOptions), its defaults written once (below) and one
// validation, IsValid (as Ceres' Solver::Options::IsValid).
//
// Who fills them:
//  - the problem file: parseProblem reads the sections `evaluation`, `solver`, `certification`
//    and the key `uncertain.plan` into ProblemSpec::plan, ::evaluate and ::certify (a key left
//    out keeps the default written here) and records in ProblemSpec::option_sources where each
//    value was read;
//  - the command line (sipline's flags) and Python (keyword arguments, PlanOptions' properties)
//    set fields of a copy of those, recording the flag or the argument;
//  - a C++ user sets fields of a copy (or of a default-constructed object).
// Each filler then calls IsValid with its OptionSources, and the library's plan, evaluate and
// certify call IsValid once more (without sources: a field set in C++ after the file's check),
// so a wrong value gets the same message wherever it was set, naming its place: the file's
// "kick.yaml:12:5: key 'evaluation.order'", the flag "--order", Python's "certify: order", or,
// with no source recorded, the field itself, "PlanOptions::taylor_order".
//
// Two orders that are never the same word: the *spline order* K of the B-splines (problem key
// `spline.order`, Problem::splineOrder()) and the *Taylor order* N of the Taylor models (keys
// `evaluation.order`, `certification.order`, the fields `taylor_order` below). The Taylor orders
// a build can run are those it instantiates: the CMake cache variable SIPLINE_SIP_ORDERS
// (default "5;10", any subset of 2..12); builtTaylorOrders() lists them, and the default
// kDefaultTaylorOrder is one of them.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "sipline/sip/solver.hpp"
#include "sipline/sip/taylor_orders.hpp"
#include "sipline/taylor/elementary.hpp"
#include "sipline/taylor/fwd.hpp"

namespace sipline::sip {

enum class EvaluationMethod { taylor, grid, interval };
// How the optimiser differentiates its interval residual blocks (key `solver.jacobian`):
// automatic: analytically (rneaDerivatives and frame Jacobians, docs/method.md section 5) where
// every row of the block has an analytic Jacobian, else with Jets, block by block; analytic:
// analytically everywhere (an error when a row has none); jet: forward-mode Jets everywhere.
enum class JacobianMode { automatic, analytic, jet };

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
// Bernstein range bounds: de Casteljau subdivision depth of the evaluation's bounds.
inline constexpr OptionRange kBernsteinDepth{0, 24};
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
const char* toString(EvaluationMethod m);  // taylor, grid, interval
const char* toString(RemainderMode m);
RemainderMode parseRemainderMode(const std::string& s, const std::string& where);
EvaluationMethod parseEvaluationMethod(const std::string& s, const std::string& where);
const char* toString(JacobianMode m);  // auto, analytic, jet
JacobianMode parseJacobianMode(const std::string& s, const std::string& where);

// Where option values came from, for the messages of IsValid: a field's qualified name
// ("PlanOptions::taylor_order", "PlanOptions::alm.threads", "CertifyOptions::max_depth") -> the
// place that set it ("kick.yaml:12:5: key 'evaluation.order'", "--order"). A field without an
// entry was set in code: the message names the field.
class OptionSources {
 public:
  void set(const std::string& field, const std::string& where) { where_[field] = where; }
  // The place recorded for `field`, else `field` itself.
  std::string of(const std::string& field) const {
    const auto it = where_.find(field);
    return it == where_.end() ? field : it->second;
  }

 private:
  std::map<std::string, std::string> where_;
};

struct EvaluateOptions {
  EvaluationMethod method = EvaluationMethod::taylor;
  int taylor_order = kDefaultTaylorOrder;             // a built order
  RemainderMode remainder = RemainderMode::rigorous;  // none, truncation or rigorous
  int grid_points = 100;                              // instants of the grid method
  int interval_depth = 4;                             // bisection depth of the interval method
  int bernstein_depth = 0;  // de Casteljau subdivisions of the Bernstein bounds
  int threads = 0;          // 0: all cores

  // True when every field is in its range; else false, and *error says which field (its place
  // in `sources`, else "EvaluateOptions::field") and why.
  bool IsValid(std::string* error, const OptionSources& sources = {}) const;
};

struct CertifyOptions {
  int taylor_order = kDefaultTaylorOrder;  // rigorous Taylor models of this (built) order
  int max_depth = 6;                       // bisection depth of an undecided interval
  int threads = 0;                         // 0: all cores
  // Who computes sin, cos, exp, ... bounds: MPFR (correctly rounded, directed rounding: rests on
  // no unproven error bound) by default; libm_4ulp (libm widened by 4 ulps) with --fast-libm.
  ElementaryBackend elementary = ElementaryBackend::mpfr;

  bool IsValid(std::string* error, const OptionSources& sources = {}) const;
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
  double safety = 2e-3;  // fraction of each limit kept free for certification, in [0, 1)
  // How the interval blocks are differentiated (taylor method; the grid blocks use Jets).
  JacobianMode jacobian = JacobianMode::automatic;
  // With uncertain parameters (docs/method.md, section 9): the rows that depend on them at every
  // corner of their box (true: the plan is robust), or at the nominal model only. The
  // certificate is the box's either way.
  bool corners = true;
  // Refinement (plan.hpp): when a solve ends without a certified motion and the motion's sampled
  // values give no evidence of a conflict, the optimiser's rows are built again on
  // twice as many intervals per knot span (the certificate keeps the problem's intervals and
  // bisects them itself), up to this many (in [1, 64]); 1: no refinement. A problem file
  // without `evaluation.max_subdivisions` gives this default or its `subdivisions` if more.
  int max_subdivisions = 4;
  AlmOptions alm;  // the solver section (solver.hpp; threads: evaluation.threads)
  bool certify = true;
  CertifyOptions certification;  // the certificate at the end of the plan

  bool IsValid(std::string* error, const OptionSources& sources = {}) const;
};

}  // namespace sipline::sip
