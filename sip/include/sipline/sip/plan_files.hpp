// What a plan's files hold, for the tools (the command line, the Python package): the output
// folder (what `sipline plan --out DIR` writes) written by one function, the contacts' facts the
// figures draw, the motion sampled at any instants, and a certificate read back whole from its
// text (Python's pickling).
#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sipline/sip/certify.hpp"
#include "sipline/sip/evaluate.hpp"
#include "sipline/sip/motion.hpp"
#include "sipline/sip/plan.hpp"
#include "sipline/sip/problem.hpp"

namespace sipline::sip {

// Writes the files of a plan's output folder: solution.json, certificate.json (when
// options.certify), trajectory.csv (`samples` instants), models.json, collisions.json (when
// the problem has clearance rows) and figures.json (writeFigureFacts), each to `path_of(name)` (the
// command line stages them in temporary files renamed once all are written). Returns the names of
// the files of an earlier plan that this one does not write and that must go (view.html of another
// plan, a certificate after --no-certify, collisions.json without clearance rows, models.json of a
// motion whose dynamics overflow). Errors: those of the writers (std::runtime_error naming the
// path, std::invalid_argument on bad `samples`).
std::vector<std::string> writePlanFolder(
    const Problem& problem, const PlanResult& result, const PlanOptions& options, int samples,
    const std::function<std::string(const std::string&)>& path_of);
// The folder of a motion planned elsewhere (`sipline certify PROBLEM --motion FILE --out DIR`):
// the same files of fit.problem and fit.x, solution.json and certificate.json those of the motion
// (motionSolutionText, motionCertificateText: the motion block with its representation error).
std::vector<std::string> writePlanFolder(
    const MotionFit& fit, const Certificate& certificate, int samples,
    const std::function<std::string(const std::string&)>& path_of);

// What the figures and the page draw of the resolved problem that solution.json, certificate.json
// and trajectory.csv do not hold (figures.json, docs/certificate-format.md): each contact — the
// root's (contact:) and every extra one (contacts:) — with the numbers its rows use.
struct ContactFacts {
  std::string
      name;  // as in its rows and trajectory columns (Problem::contactName; the root's frame)
  std::string frame;              // the contact frame
  bool root = false;              // the root's contact (the ground wrench at the sole frame)
  bool planar = true;             // planar (a CoP polygon) or point
  double start = 0.0, end = 1.0;  // window in u = t / T (the knots the rows use)
  std::string friction_model;     // "cone" or "pyramid"
  double mu = 0.0;                // the friction coefficient its rows prove (Row::mu)
  std::vector<std::array<double, 3>> faces;  // pyramid: each face's Row::coef, in face order
  double min_normal_force = 0.0;             // N: its normal-force row's lower bound
  std::vector<Eigen::Vector2d> polygon;      // planar: the CoP polygon in the contact frame [m]
  // The polygon (a point contact: its origin) at the contact's held pose, in the root contact's
  // sole frame [m] (x, y): where the ZMP panel draws it.
  std::vector<Eigen::Vector2d> in_sole_frame;
};
std::vector<ContactFacts> contactFacts(const Problem& problem);

// The support polygon over time: between consecutive window ends, the contacts in place and the
// convex hull of their polygons in the sole frame (ContactFacts::in_sole_frame), counter-clockwise.
// Empty without a root contact.
struct SupportPhase {
  double start = 0.0, end = 1.0;      // in u = t / T
  std::vector<std::string> contacts;  // ContactFacts::name of those in place
  std::vector<Eigen::Vector2d> hull;  // [m], sole frame
};
std::vector<SupportPhase> supportPhases(const Problem& problem);

// Writes figures.json: the spline (order, knots), the URDF and the root, every joint's type,
// every continuous row's name, kind and unit, contactFacts and supportPhases. Errors:
// std::runtime_error naming the path.
void writeFigureFacts(const std::string& path, const Problem& problem);

// sampleMotion's columns (evaluate.hpp: those of trajectory.csv) at the instants `times` [s],
// each in [0, T] (std::invalid_argument naming the instant otherwise).
MotionSamples sampleMotionAt(const Problem& problem, const Eigen::VectorXd& x,
                             const std::vector<double>& times);

// What a page or a plot draws of a motion at the instants `times` [s] (each in [0, T], else
// std::invalid_argument naming it): the joints' q, q', q'', every frame's placement in the root
// frame, every continuous row's value (problem.rows() order, row units; NaN where the row is not
// evaluated: an extra contact's rows outside its phase) and the ZMP of the ground wrench at the
// sole frame (0 where Fz = 0), the same values as sampleMotionAt's and the certificate's rows;
// and every instant row's expression (a frame's position or velocity component) at every sample.
struct RowSamples {
  std::vector<double> times;
  std::vector<Eigen::VectorXd> q, v, a;                // [sample]
  std::vector<std::vector<Placement<double>>> frames;  // [sample][frame]
  std::vector<std::vector<double>> rows;               // [row][sample]
  std::vector<std::vector<double>> instants;           // [instant row][sample]
  std::vector<double> zmp_x, zmp_y;                    // [sample]
};
RowSamples sampleRowsAt(const Problem& problem, const Eigen::VectorXd& x,
                        const std::vector<double>& times);

// The Certificate that certificate.json's `text` was written from: certificateText(hash, c) of
// the result is `text` again, character for character (checked; `problem_hash` receives the
// file's). std::invalid_argument prefixed with `where` on a malformed text or one that does not
// round-trip (written by another version).
Certificate certificateFromText(const std::string& text, const std::string& where,
                                std::string* problem_hash);

// The PlanStatus named `name` (toString's inverse); std::invalid_argument naming `where`.
PlanStatus parsePlanStatus(const std::string& name, const std::string& where);

}  // namespace sipline::sip
