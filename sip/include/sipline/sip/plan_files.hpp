// What a plan's files hold, for the tools (the command line, the Python package): the output
// folder (what `sipline plan --out DIR` writes) written by one function, the motion sampled at
// any instants, and a certificate read back whole from its text (Python's pickling).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sipline/sip/certify.hpp"
#include "sipline/sip/evaluate.hpp"
#include "sipline/sip/plan.hpp"
#include "sipline/sip/problem.hpp"

namespace sipline::sip {

// Writes the files of a plan's output folder: solution.json, certificate.json (when
// options.certify), trajectory.csv (`samples` instants), models.json, and collisions.json (when
// the problem has clearance rows), each to `path_of(name)` (the command line stages them in
// temporary files renamed once all are written). Returns the names of the files of an earlier
// plan that this one does not write and that must go (view.html of another plan, a certificate
// after --no-certify, collisions.json of a problem without clearance rows). Errors: those of the
// writers (std::runtime_error naming the path, std::invalid_argument on bad `samples`).
std::vector<std::string> writePlanFolder(
    const Problem& problem, const PlanResult& result, const PlanOptions& options, int samples,
    const std::function<std::string(const std::string&)>& path_of);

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
