// Files that `sipline` writes and reads (formats in docs/certificate-format.md):
//   solution.json     everything needed to re-create and re-certify the motion
//   certificate.json  per constraint and interval: enclosure, bounds, margin, status
//   trajectory.csv    the motion sampled densely: q, q', q'', tau, ground wrench, ZMP, held-pose
//   error
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "sipline/sip/certify.hpp"
#include "sipline/sip/evaluate.hpp"
#include "sipline/sip/plan.hpp"
#include "sipline/sip/problem.hpp"
#include "sipline/sip/taylor_orders.hpp"

namespace sipline::sip {

struct SolutionFile {
  std::string problem_path;  // absolute path of the problem file
  std::string problem_hash;
  Eigen::MatrixXd control_points;  // joints x control points
  double duration = 0.0;
  // With extra contacts: Problem::contactControlPoints (rows named by contact_rows, e.g.
  // "l_sole.Fz", "l_sole.envelope"); empty without.
  Eigen::MatrixXd contact_control_points;
  std::vector<std::string> contact_rows;
  std::string status;
  double objective = 0.0;
  int taylor_order = kDefaultTaylorOrder;  // options.order: the optimiser's Taylor order
  bool tighten_by_remainder = true;        // options.tighten_by_remainder
  std::string method;
  // A motion of another planner (certify --motion, motion.hpp): its B-spline's order and knots
  // (the problem is motionProblem of the problem file with this layout). 0 and empty: a plan's.
  int spline_order = 0;
  std::vector<double> knots;
};

void writeSolution(const std::string& path, const Problem& problem, const PlanResult& result,
                   const PlanOptions& options);
// The text of solution.json (what writeSolution writes).
std::string solutionText(const Problem& problem, const PlanResult& result,
                         const PlanOptions& options);
// Reads and validates a solution file (std::invalid_argument naming the file and field).
SolutionFile readSolution(const std::string& path);
// The problem of a solution file (`override_problem` when not empty: a moved problem file; a
// motion's solution: motionProblem of it with the solution's spline layout), loaded and checked to
// be the same problem (hash of the problem text and URDF); errors name `solution_path`.
Problem loadProblemOf(const SolutionFile& solution, const std::string& solution_path,
                      const std::string& override_problem = "");

// The decision vector X of a solution file's motion for `problem` (Problem::decisionVector),
// its contact rows checked to be the problem's, by name and in order (a permuted
// 'contact_rows' would give each wrench row another's control points); std::invalid_argument
// prefixed with `where` (the file, or the flag and the file).
Eigen::VectorXd decisionVectorOf(const Problem& problem, const SolutionFile& solution,
                                 const std::string& where);

// A certificate file as recorded (std::invalid_argument naming the file, the entry and the field).
// Nothing in it is trusted: `sipline certify --check` re-derives the certificate with its
// recorded settings and compares (certificateDisagreements).
struct CertificateFileEntry {
  std::string constraint, kind, unit, status;
  int interval = -1;
  double t0 = 0.0, t1 = 0.0;
  // As recorded ("inf", "-inf", "nan" read back; not checked to be an interval).
  double enclosure_lo = 0.0, enclosure_hi = 0.0;
  double lo = 0.0, hi = 0.0, margin = 0.0;
  int depth = 0;
  // CertificateEntry::one_sided: "lower" when only the enclosure's lower end is claimed over the
  // box, else empty.
  std::string one_sided;
  // A violated entry's witness: a sample outside the bounds (instant [s], value).
  bool has_witness = false;
  double witness_t = 0.0, witness_value = 0.0;
};
struct CertificateFile {
  std::string problem_hash, motion_digest;
  bool all_proven = false;
  int proven = 0, violated = 0, undecided = 0;
  double seconds = 0.0;  // the certification's wall time
  // The settings it was made with: re-certifying with them gives the same entries.
  int taylor_order = 10, max_depth = 6;
  std::string elementary_functions = "mpfr";
  // Certificate::point: the parameter values of a point certificate (certify --at); empty: the
  // certificate of the whole box.
  std::string point;
  std::vector<UncertainParameter> parameters;  // the box it records (name, range)
  int corners = 1;
  std::vector<CertificateFileEntry> entries;
};
CertificateFile readCertificate(const std::string& path);

// Where a recorded certificate (read from `path`) differs from `derived`, the certificate
// re-derived for the same motion with the recorded settings: one line per difference (at most
// `max_lines`, then a count of the rest), each naming the entry index and constraint. Empty:
// every entry, the box and the summary agree.
std::vector<std::string> certificateDisagreements(const std::string& path,
                                                  const CertificateFile& recorded,
                                                  const Certificate& derived, int max_lines = 10);

// Text naming what a certificate proves: "the whole uncertain box (NAME in [lo, hi], ...)", "the
// problem's model (no uncertain parameters)" or "point certificate at NAME=VALUE, ... (that model
// only, not the uncertain box)".
std::string certificateScope(const Certificate& certificate);

void writeCertificate(const std::string& path, const Problem& problem,
                      const Certificate& certificate);
// The text of certificate.json (what writeCertificate writes) for the problem of this hash.
std::string certificateText(const std::string& problem_hash, const Certificate& certificate);
std::string certificateSummary(const Certificate& certificate);

// models.json: one row's per-interval Taylor models for every built Taylor order, remainder none
// and rigorous, with the sampled extrema (the data of the paper's Figs. 1 and 2; figureModels in
// evaluate.hpp chooses the row: `row` is a row name; empty: the tightest torque row).
void writeModels(const std::string& path, const Problem& problem, const FigureModels& models);
void writeModels(const std::string& path, const Problem& problem, const Eigen::VectorXd& x,
                 const std::string& row);

// collisions.json: the geometry of the problem's collision rows (the covering spheres in their
// links' frames, the obstacles in the root frame, the pairs and their rows), for the figures.
void writeCollisions(const std::string& path, const Problem& problem);

// The motion's samples (sampleMotion, evaluate.hpp) as a CSV file, 17 significant digits.
void writeTrajectory(const std::string& path, const MotionSamples& samples);
void writeTrajectory(const std::string& path, const Problem& problem, const Eigen::VectorXd& x,
                     int samples);

// A number as the library's messages write it: the shortest text that reads back as the same
// double ("0.1", "10", "1e+300"; "inf", "-inf", "nan"). The one formatter of every layer
// (common/sipline/common/number_text.hpp, internal), for the tools' own messages.
std::string numberText(double v);
// v with `digits` significant digits (printf's %.*g), the same "inf", "-inf", "nan".
std::string numberText(double v, int digits);

}  // namespace sipline::sip
