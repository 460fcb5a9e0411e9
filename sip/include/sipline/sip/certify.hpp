// Certification: every constraint proven on every interval with rigorous arithmetic.
//
// Continuous rows: on each evaluation interval the dynamics run on TaylorModel<N, rigorous>
// inputs (the exact span polynomials, rounding in the remainder); a row is
//   proven    when its Bernstein enclosure (+ remainder) lies within [lo, hi],
//   violated  when a sampled value (double, at the box's ends, midpoint and quarter points)
//             lies outside [lo, hi] — the witness time and value are reported,
//   undecided otherwise, after bisecting the time box up to `max_depth` times (each half gets
//             its own exact span polynomials).
// The margin of a proven row is min(hi - upper, lower - lo) over its boxes (row units).
// Joint position / velocity / acceleration limits: proven by the convex hull of the (derivative)
// spline's control points (interval arithmetic), else on the curve itself: each span's exact
// polynomial bounded rigorously with Bernstein subdivision; a double sample outside the limit is
// a witness (violated); undecided only with neither. A witness always wins over undecided. Instant
// rows: the value at t = alpha T in interval arithmetic within the tolerance.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sipline/sip/options.hpp"
#include "sipline/sip/problem.hpp"
#include "sipline/sip/taylor_orders.hpp"
#include "sipline/taylor.hpp"

namespace sipline::sip {

enum class Status { proven, violated, undecided };
const char* toString(Status s);

struct CertificateEntry {
  std::string constraint;  // row name
  std::string kind;        // row type ("torque", "velocity_limit", "instant", ...)
  // The SI unit of the enclosure, bounds and margin ("N m", "N^2", "rad/s", "1": dimensionless):
  // a row's is its family's (rowTraits), a joint limit's rad or m by the joint's type.
  std::string unit;
  int interval = -1;          // evaluation interval (-1: not interval-based)
  double t0 = 0.0, t1 = 0.0;  // time box [s]
  Interval enclosure;         // rigorous enclosure of the expression (hull over boxes)
  double lo = 0.0, hi = 0.0;  // bounds
  double margin = 0.0;        // certified margin (proven), else the worst margin seen
  Status status = Status::undecided;
  double witness_time = 0.0, witness_value = 0.0;  // violated: a sample outside the bounds
  // Violated clearance entries: at witness_time (the deepest of the interval's samples), the
  // true gap between the pair's surfaces [m], negative when they overlap (clearanceGap, not the
  // bound g), and the pair's minimum clearance [m]: the pair is clearance - gap inside it.
  // NaN for every other entry.
  double witness_gap = std::numeric_limits<double>::quiet_NaN();
  double witness_clearance = std::numeric_limits<double>::quiet_NaN();
  int depth = 0;     // bisection depth used
  std::string note;  // undecided because the motion cannot be evaluated there: why
  // With uncertain parameters, a row that depends on them: the corner of its least margin, or of
  // its witness (Problem::cornerName). Empty otherwise.
  std::string corner;
  // "lower" when only the enclosure's lower end is claimed over the uncertain box: a friction
  // cone (UncertainPolicy::cone_corners) certified at the box's corners, whose upper end is the
  // corners' hull, not a bound over the box (docs/method.md, section 9). Empty: both ends are.
  std::string one_sided;
};

struct Certificate {
  std::vector<CertificateEntry> entries;
  // The motion it proves: motionDigest of the problem hash, the control points and T.
  std::string problem_hash, motion_digest;
  // The elementary functions the proof rests on: "mpfr" or "libm+4ulp" (elementary.hpp).
  std::string elementary_functions = "mpfr";
  // The parameter box it proves (Problem::uncertainParameters; empty: the nominal model only)
  // and the number of its corners certified (docs/method.md, section 9).
  std::vector<UncertainParameter> parameters;
  int corners = 1;
  // A point certificate (certify --at): the parameter values it was made at, "NAME=VALUE, ..."
  // (every parameter, shortest round-trip numbers); it proves that model only, never the box.
  // Empty: the certificate of the whole box (or of a problem without uncertain parameters).
  std::string point;
  int proven = 0, violated = 0, undecided = 0;
  int taylor_order = kDefaultTaylorOrder, max_depth = 6;
  double seconds = 0.0;
  bool allProven() const { return violated == 0 && undecided == 0; }
  // 0 all proven, 1 any violated, 2 else undecided.
  int exitCode() const { return violated > 0 ? 1 : (undecided > 0 ? 2 : 0); }
};

// A digest of one motion (SHA-256, 64 hex digits): the problem hash, every control point and T,
// as stored (their IEEE-754 bytes), and with extra contacts every contact control point
// (Problem::contactControlPoints: the wrenches are part of the motion a certificate proves; without
// contacts the digest is what it always was). A certificate records the digest of the motion it
// proves; a solution file records the digest of its own; `sipline certify --check` compares the
// two.
std::string motionDigest(const std::string& problem_hash, const Eigen::MatrixXd& control_points,
                         double duration, const Eigen::MatrixXd& contact_control_points = {});
// The digest of X of `problem`.
std::string motionDigest(const Problem& problem, const Eigen::VectorXd& x);

// Certifies the motion x of `problem` (options: a problem file's are ProblemSpec::certify).
// With uncertain parameters, every row that depends on them is certified at every corner of
// their box, and proven only when proven at each (docs/method.md, section 9: the rows are affine
// in the inertial parameters, and each row's set of satisfying parameters is convex, so the
// corners prove the box); `nominal_only` certifies the nominal model alone.
Certificate certify(const Problem& problem, const Eigen::VectorXd& x, const CertifyOptions& options,
                    bool nominal_only = false);

}  // namespace sipline::sip
