// The optimiser's options and progress reports (public): what `plan` is told and what it says
// after each outer iteration. The solver itself (an augmented-Lagrangian method around Ceres
// trust-region solves, docs/method.md) is private to the sip layer.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace sipline::sip {

// The linear solver of the Ceres inner solves (the Gauss-Newton step). The normal equations are
// banded: each interval block touches the K control-point columns of its span and T. Measured on
// the kick in docs/reproduction.md ("Linear solvers"); the default is the fastest there.
// The projected line search that follows each trust-region step inside the bounds (Ceres'
// Armijo search): how it picks the next trial step length after a rejected one.
//  - bisection: halves it; each trial costs one evaluation of the residuals (the default);
//  - cubic: Ceres' default, a cubic fit that needs the gradient, i.e. every block's Jacobian, at
//    each trial (2.5-6x the CPU time of bisection on the examples, docs/reproduction.md);
//  - quadratic: a quadratic fit to the trial costs.
// Each is a different path to a (local) solution; the certificate does not depend on it.
enum class LineSearch { bisection, cubic, quadratic };
const char* toString(LineSearch s);

enum class LinearSolver {
  sparse_normal_cholesky,        // SuiteSparse CHOLMOD on J^T J
  sparse_normal_cholesky_eigen,  // Eigen's sparse Cholesky on J^T J
  dense_normal_cholesky,         // dense J^T J, Cholesky (Eigen)
  dense_qr,                      // dense QR of J (Eigen)
  cgnr,                          // conjugate gradients on the normal equations (Jacobi)
};
const char* toString(LinearSolver s);

// The problem file's `solver` section (keys of the same names; docs/problem-format.md) and the
// solver's own settings; PlanOptions::IsValid checks their ranges.
struct AlmOptions {
  int max_outer_iterations = 30;
  int max_inner_iterations = 50;
  // Scaled violation accepted at convergence: 1e-3 is 0.1 % of a limit, inside the 0.2 % safety
  // margin the optimiser keeps for the certificate (PlanOptions::safety).
  double constraint_tolerance = 1e-3;
  // Converged: max violation <= constraint_tolerance, and the inner solve converged (Ceres'
  // tolerances) or the objective changed by at most this fraction since the last outer iteration.
  double optimality_tolerance = 1e-3;
  double initial_penalty = 10.0;
  double penalty_growth = 10.0;
  // Safeguarded penalty update (docs/method.md section 5): rho grows only when the violation did
  // not shrink by 4x AND the inner solve met its tolerance (Ceres converged, the augmented
  // Lagrangian stagnated or fell tenfold over the solve), or the violation is within 10
  // tolerances; an inner solve stopped at max_inner_iterations while still descending keeps rho
  // (at most 3 outer iterations in a row). Off: rho grows whenever the violation did not shrink
  // by 4x (the classical rule).
  bool safeguard_penalty = true;
  double max_penalty = 1e6;
  double time_limit = 600.0;  // s, wall clock for the whole solve
  int threads = 0;            // key evaluation.threads; 0: all cores
  // Falls back to dense_qr when the build's Ceres lacks the sparse library asked for.
  LinearSolver linear_solver = LinearSolver::sparse_normal_cholesky;
  // Hand Ceres each residual block with more rows than variables (+1) as the triangular factor
  // R of [J r] over its rows that are not identically zero (QR), n + 1 rows instead of m: the
  // same cost, gradient and Gauss-Newton matrix (R^T R = J^T J), so the same trust-region steps,
  // for a fraction of the linear solver's work. Off: the rows as they are (the reference).
  bool compress_blocks = true;
  LineSearch line_search = LineSearch::bisection;
  enum class Progress { text, quiet, json } progress = Progress::text;
};

// stopped: the caller's stop_after asked it (plan: a certified earlier iterate in hand and the
// violation grown tenfold past its least since).
enum class AlmStatus { converged, infeasible, iteration_limit, time_limit, stopped };
const char* toString(AlmStatus s);

struct AlmIteration {
  int outer = 0;
  int inner_iterations = 0;
  double objective = 0.0;      // 1/2 |r|^2
  double max_violation = 0.0;  // max(max_i g_i, max_j |h_j|)
  double penalty = 0.0;
  double elapsed = 0.0;  // s
  std::string worst;     // label of the row with the largest violation ("" if none)
  // Where the inner solve's time went (Ceres' summary): residuals and Jacobians, linear solves.
  double evaluation_seconds = 0.0, linear_solver_seconds = 0.0;
};

struct AlmResult {
  AlmStatus status = AlmStatus::iteration_limit;
  Eigen::VectorXd x;
  double objective = 0.0;
  double max_violation = 0.0;
  int outer_iterations = 0;
  int total_inner_iterations = 0;
  double seconds = 0.0;
  std::vector<AlmIteration> history;
  // Rows of the worst violations at the end: (block index, row, value).
  struct Violation {
    int block, row;
    double value;
  };
  std::vector<Violation> worst;
};

}  // namespace sipline::sip
