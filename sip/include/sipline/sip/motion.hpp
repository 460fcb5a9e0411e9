// Motions planned elsewhere (docs/motion-files.md): one public reader for knot files (CSV with
// the column names of trajectory.csv) and piecewise polynomials (JSON, as scipy's PPoly, Drake's
// PiecewisePolynomial and CasADi expose them), the declared interpolation of the knots, and the
// conversion of the motion into the B-spline the certificate proves.
//
// What a motion certificate proves. Every interpolation kind is a piecewise polynomial of degree
// d with continuity C^c at its breakpoints, so it is exactly a clamped B-spline of order d + 1
// whose interior knots (the breakpoints over the duration) have multiplicity d - c. sipline
// builds that B-spline (control points by blossoming each piece, rounded to double) and
// certifies it: the certificate, its motion digest and solution.json are of that B-spline. The
// declared interpolant (the exact real polynomial pieces of the file's numbers) differs from it
// by rounding only; MotionFit::deviation is a rigorous upper bound of that difference in q, q'
// and q'' over every piece (interval arithmetic and Bernstein bounds), and is reported with the
// certificate. The natural and clamped cubics' second derivatives at the knots come from a
// floating-point tridiagonal solve: their pieces are the cubics through the knots with those
// second derivatives (interpolating the knots exactly).
#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sipline/sip/certify.hpp"
#include "sipline/sip/problem.hpp"
#include "sipline/taylor.hpp"

namespace sipline::sip {

// How the knots of a knot file are joined (--interpolation KIND):
//   cubic_hermite        q, q' at each knot: cubic pieces, C^1 (Hermite-Simpson collocation)
//   quintic              q, q', q'' at each knot: quintic pieces, C^2
//   natural_cubic        q: the C^2 cubic spline through the knots with q'' = 0 at both ends
//   clamped_cubic        q: the C^2 cubic spline through the knots with q' given at both ends
//                        (the file's qd at the first and last knot, else 0)
//   euler_semi_implicit  q, q' at each knot (fixed- or variable-step integrators, DDP): the
//                        acceleration constant on each step, a_k = (v_{k+1} - v_k) / h_k, q
//                        integrated exactly from q_0 (quadratic pieces, C^1); its knot values
//                        differ from the file's by the integrator's own error (knot_drift)
//   piecewise_polynomial a JSON file's pieces as given (its declared continuity)
enum class Interpolation {
  cubic_hermite,
  quintic,
  natural_cubic,
  clamped_cubic,
  euler_semi_implicit,
  piecewise_polynomial
};
// "cubic-hermite", "quintic", "natural-cubic", "clamped-cubic", "euler-semi-implicit",
// "piecewise-polynomial".
const char* toString(Interpolation kind);
// The kind named `text`; std::invalid_argument naming `where` and the kinds otherwise.
Interpolation parseInterpolation(const std::string& text, const std::string& where);

// Time-stamped knots, as read from a CSV file or given from Python: knot k at time t[k] [s] has
// q(joint, k) (rad or m) and, when given, v (q') and a (q''). lines[k]: the file line of knot k
// (0: not from a file). Joint names are the model's coordinates.
struct MotionKnots {
  std::string source;  // the file, or what gave the knots (messages name it)
  std::vector<double> t;
  std::vector<std::string> joints;
  Eigen::MatrixXd q, v, a;  // joints x knots; v and a 0 x 0 when not given
  // The extra contacts' wrenches (columns "w:ROW", ROW one of Problem::contactRowNames() but the
  // envelopes, e.g. "l_sole@0.7.Fz"; N or N m in the contact frame's axes, as trajectory.csv
  // writes them): wrench rows x knots, 0 x 0 when the file has none. Linear between knots.
  std::vector<std::string> wrenches;
  Eigen::MatrixXd w;
  std::vector<int> lines;
  std::string digest;  // SHA-256 of the file's bytes (empty: not from a file)
};

// Reads a knot file (CSV): a header row naming the columns, then one row per knot. Columns:
// `t` (s, strictly increasing), `q:NAME` for every joint, optional `qd:NAME`, `qdd:NAME`; the
// other columns trajectory.csv writes (tau:, Fx .. zmp_y, w:, x:, y:, z:, err:, cx:, cy:, cz:,
// g:, gap:) are ignored, so that a (subsampled) trajectory.csv is itself a motion file. Errors
// (std::invalid_argument naming FILE:LINE and the column): an unknown column, a repeated column,
// a field that is not a finite number, a row of the wrong length, knots not increasing, qd or
// qdd columns given for some joints only.
// step > 0 (--step H: a fixed-step integrator's or DDP's nodes, H apart): knot k is at k H, and
// the `t` column is optional (a file of states alone, as crocoddyl's xs); when given, each of
// its times must be k H (to 1e-9 relative: the file line and both times named otherwise).
MotionKnots readMotionKnots(const std::string& path, double step = 0.0);

// A motion as polynomial pieces on breakpoints 0 = t_0 < ... < t_P = T: joint j on piece i is
// p(t) = sum_k c_k (t - t_i)^k, c = coefficients[j][i] (degree + 1 intervals, ascending powers;
// each encloses the exact real coefficient of the declared interpolant), C^continuity at the
// interior breakpoints.
struct MotionPieces {
  std::string source;
  Interpolation interpolation = Interpolation::cubic_hermite;
  std::vector<double> breakpoints;
  std::vector<std::string> joints;
  int degree = 3, continuity = 1;
  std::vector<std::vector<std::vector<Interval>>> coefficients;
  // The extra contacts' wrench rows (MotionKnots::wrenches) and their pieces, [row][piece] as
  // `coefficients` (linear: C^0 at the breakpoints).
  std::vector<std::string> wrenches;
  std::vector<std::vector<std::vector<Interval>>> wrench_coefficients;
  std::vector<int> lines;  // file line of each breakpoint (0: unknown)
  std::string digest;      // of the file (empty: not from a file)
  // euler_semi_implicit: the largest |q_file(t_k) - q(t_k)| over the knots (rad or m, an upper
  // bound) and its joint and time; 0 for the other kinds (they interpolate the knots).
  double knot_drift = 0.0;
  std::string knot_drift_joint;
  double knot_drift_time = 0.0;
};

// The pieces of `knots` joined by `kind` (not piecewise_polynomial). Errors name the source and
// the line: fewer knots than the kind needs (2), a column the kind needs missing (qd for
// cubic_hermite and euler_semi_implicit, qd and qdd for quintic).
MotionPieces interpolate(const MotionKnots& knots, Interpolation kind);

// Reads a piecewise polynomial (JSON, format "sipline-ppoly/1"):
//   {"format": "sipline-ppoly/1", "breakpoints": [t_0, ..., t_P],
//    "coefficient_order": "descending" (scipy PPoly.c: highest power first) | "ascending",
//    "continuity": c (optional, default 0; checked at every breakpoint),
//    "joints": {"NAME": [[c of piece 0], ..., [c of piece P-1]], ...}}
// coefficients in the local power basis (t - t_i) of each piece, as many per piece for every
// joint. Errors name the file and the key ("joints.joint1[3][2]").
MotionPieces readPiecewisePolynomial(const std::string& path);

// A motion file: JSON (a '.json' name or text starting with '{') read as a piecewise polynomial
// (`interpolation` empty or "piecewise-polynomial"), else a knot file joined by `interpolation`
// (required). `where` names the flag in messages ("--interpolation"). step > 0: the knots' fixed
// step (readMotionKnots); a JSON file has no knots (std::invalid_argument).
MotionPieces readMotion(const std::string& path, const std::string& interpolation,
                        const std::string& where = "--interpolation", double step = 0.0);

// The problem `spec` with the spline of a motion: order K, m control points, the knots (u = t/T,
// clamped on [0, 1]) given, and every boundary tie relaxed (no rest, start and end postures
// free) so that every control-point column is free: a motion from elsewhere need not satisfy
// the planner's parameterisation. The start posture stays the spec's (the held poses and
// contacts refer to it; fitMotion checks that the motion starts there). The problem text gets
// one comment line naming the layout, so its hash binds the layout too.
Problem motionProblem(const ProblemSpec& spec, int order, const std::vector<double>& knots);

// A motion converted for one problem.
struct MotionFit {
  Problem problem;    // motionProblem of the problem's spec with the motion's layout
  Eigen::VectorXd x;  // the decision vector of the B-spline built (control points and T)
  // Rigorous upper bounds of |declared interpolant - certified B-spline| over every piece, for
  // q, q', q'' (rad, rad/s, rad/s^2 or m ...), and where each is largest ("JOINT on [t0, t1] s").
  std::array<double, 3> deviation{0.0, 0.0, 0.0};
  std::array<std::string, 3> deviation_at;
  // With extra contacts: the same bound for the wrenches (N or N m) over their windows' pieces.
  double wrench_deviation = 0.0;
  std::string wrench_deviation_at;
  // Where q'' jumps (continuity < 2): each interior breakpoint [s] and the largest jump
  // |q''(t+) - q''(t-)| over the joints there (midpoint values) and its joint.
  struct Jump {
    double t = 0.0, size = 0.0;
    std::string joint;
  };
  std::vector<Jump> acceleration_jumps;
  MotionPieces pieces;
};

// Checks `motion` against `problem` and builds the B-spline: every joint of the model given
// (none unknown), t_0 = 0, the duration t_P within the problem's duration bounds, the start at
// the problem's start posture (when fixed; within 1e-6 rad or m per joint),
// and, for a problem with extra contacts, a wrench for each of their rows (the message names the
// missing w: columns) and none other, each window's ends at breakpoints of the motion. With extra
// contacts the B-spline is C^0 at every breakpoint (the wrenches' pieces are linear), its wrench
// spline the motion's wrenches on each window (motionProblem: the envelope 1 on the whole window,
// so that the wrench certified is the file's, not one vanishing at the window's ends).
// std::invalid_argument naming the motion's source, line and joint.
MotionFit fitMotion(const Problem& problem, const MotionPieces& motion);

// ---- repair: the problem's own B-spline near a motion (plan --from-motion) ----

// The decision vector of `problem` (its order, knots and boundary ties) whose joint B-spline is
// the least-squares fit of the motion's q at `samples` instants of [0, T], T the motion's
// duration (the motion checked as fitMotion checks it: every joint, t_0 = 0, T within the
// duration bounds, the start posture), the extra contacts' wrenches as in the problem's initial
// guess, clipped into the problem's bounds. A starting point for the planner, not a certificate.
Eigen::VectorXd fitProblemToMotion(const Problem& problem, const MotionPieces& motion,
                                   int samples = 400);

// The largest |q_x(u T_x) - q_motion(u T)| over `samples` fractions u of the durations (rad or
// m), its joint and the motion's time there: how far a plan (x of `problem`) is from the motion.
struct MotionDeviation {
  double max = 0.0;
  std::string joint;
  double t = 0.0;
};
MotionDeviation motionDeviation(const Problem& problem, const Eigen::VectorXd& x,
                                const MotionPieces& motion, int samples = 1000);

// ---- objective.track (problem.hpp, TrackTerm) ----

// The track term at x: w * integral over [0, T_ref] of sum_j (q_j(t T / T_ref) - q_ref_j(t))^2 dt
// (rad^2 s times w; its floor included: what no motion of the problem's spline can fit). 0
// without objective.track.
double trackValue(const Problem& problem, const Eigen::VectorXd& x);
// The track block of solution.json (JSON text of one object; "null" without objective.track):
// the motion file, its SHA-256, interpolation, weight, the term's value and floor, and the
// largest joint deviation of x from the motion (motionDeviation).
std::string trackSummaryJson(const Problem& problem, const Eigen::VectorXd& x);

// The motion block of solution.json and certificate.json (JSON text of one object): the file,
// its SHA-256, the interpolation, the B-spline's continuity, the representation error and the
// acceleration jumps.
std::string motionSummaryJson(const MotionFit& fit);
// solution.json of a motion (sipline-solution/1 with "status": "motion", the spline's order and
// knots under "spline" and the motion block): `sipline certify`, `view`, `plot` and
// `certify --check` read it like a plan's.
std::string motionSolutionText(const MotionFit& fit, int taylor_order);
// certificate.json of a motion: certificateText with the motion block.
std::string motionCertificateText(const MotionFit& fit, const Certificate& certificate);

}  // namespace sipline::sip
