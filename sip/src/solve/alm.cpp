// Augmented-Lagrangian outer loop with Ceres inner solves (see alm.hpp).
#include "solve/alm.hpp"

#include <ceres/ceres.h>

#include <Eigen/QR>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <vector>

#include "solve/dense_kernels.hpp"
#include "util/bad_enumerator.hpp"

namespace sipline::sip {

const char* toString(AlmStatus s) {
  switch (s) {
    case AlmStatus::converged:
      return "converged";
    case AlmStatus::infeasible:
      return "infeasible";
    case AlmStatus::iteration_limit:
      return "iteration_limit";
    case AlmStatus::stopped:
      return "stopped";
    case AlmStatus::time_limit:
      return "time_limit";
  }
  detail::badEnumerator("toString(AlmStatus)");
}

const char* toString(LineSearch s) {
  switch (s) {
    case LineSearch::bisection:
      return "bisection";
    case LineSearch::cubic:
      return "cubic";
    case LineSearch::quadratic:
      return "quadratic";
  }
  detail::badEnumerator("toString(LineSearch)");
}

const char* toString(LinearSolver s) {
  switch (s) {
    case LinearSolver::sparse_normal_cholesky:
      return "sparse_normal_cholesky";
    case LinearSolver::sparse_normal_cholesky_eigen:
      return "sparse_normal_cholesky_eigen";
    case LinearSolver::dense_normal_cholesky:
      return "dense_normal_cholesky";
    case LinearSolver::dense_qr:
      return "dense_qr";
    case LinearSolver::cgnr:
      return "cgnr";
  }
  detail::badEnumerator("toString(LinearSolver)");
}

namespace detail {

bool ResidualBlock::evaluatePicked(const std::vector<const double*>& params,
                                   const std::vector<int>& sizes, double* values,
                                   const RowPicker& pick, int extra, std::vector<int>* rows,
                                   Eigen::MatrixXd* jac, bool /*values_known*/) const {
  const auto m = static_cast<std::size_t>(numRows());
  thread_local std::vector<double> full;  // row-major per block, as evaluate writes them
  std::size_t local = 0;
  for (int s : sizes) local += static_cast<std::size_t>(s);
  full.resize(m * local);
  std::vector<double*> out;
  for (std::size_t b = 0, off = 0; b < sizes.size();
       off += m * static_cast<std::size_t>(sizes[b]), ++b) {
    out.push_back(full.data() + off);
  }
  if (!evaluate(params, values, &out)) return false;
  pick(values, rows);
  jac->resize(static_cast<Eigen::Index>(rows->size()), static_cast<Eigen::Index>(local) + extra);
  for (std::size_t k = 0; k < rows->size(); ++k) {
    const auto r = static_cast<std::size_t>((*rows)[k]);
    for (std::size_t b = 0, col = 0; b < sizes.size();
         col += static_cast<std::size_t>(sizes[b]), ++b) {
      const double* src = out[b] + r * static_cast<std::size_t>(sizes[b]);
      for (int c = 0; c < sizes[b]; ++c) {
        (*jac)(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(col) + c) = src[c];
      }
    }
  }
  return true;
}

AlmProblem::AlmProblem(std::vector<int> block_sizes) : sizes_(std::move(block_sizes)) {
  for (int s : sizes_) {
    if (s <= 0) throw std::invalid_argument("AlmProblem: parameter block sizes must be positive");
    offsets_.push_back(n_);
    n_ += s;
  }
  lower_ = Eigen::VectorXd::Constant(n_, -std::numeric_limits<double>::infinity());
  upper_ = Eigen::VectorXd::Constant(n_, std::numeric_limits<double>::infinity());
}

void AlmProblem::setBounds(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper) {
  if (lower.size() != n_ || upper.size() != n_) {
    throw std::invalid_argument("AlmProblem::setBounds: expected " + std::to_string(n_) +
                                " bounds");
  }
  for (int i = 0; i < n_; ++i) {
    if (!(lower[i] <= upper[i])) {
      throw std::invalid_argument("AlmProblem::setBounds: lower > upper at entry " +
                                  std::to_string(i));
    }
  }
  lower_ = lower;
  upper_ = upper;
}

void AlmProblem::add(std::shared_ptr<const ResidualBlock> block) {
  for (int b : block->blocks()) {
    if (b < 0 || b >= numBlocks())
      throw std::invalid_argument("AlmProblem::add: unknown parameter block");
  }
  blocks_.push_back(std::move(block));
}

// Multipliers and penalty of the current outer iteration, shared by the Ceres cost functions of
// one solve.
struct AlmState {
  double rho = 10.0;
  std::vector<Eigen::VectorXd> multipliers;  // per residual block, per row
  // Counts the outer iterations' starts: the blocks' constants (Tightening) may change there, so
  // values cached before are not reused after.
  long epoch = 0;
  // Counts Ceres' evaluation points (solve()'s evaluation callback): a compressed block's bands
  // share one factor per point.
  long generation = 0;
};

namespace {

// One residual block as Ceres costs: the block's rows with the augmented-Lagrangian transform
// (alm.hpp), r_i = scale_i (v_i + shift_i), J_i = scale_i dv_i/dx (scale 0 for an inactive
// inequality row: its residual and Jacobian row are exactly zero at this point).
//
// Compressed (AlmOptions::compress_blocks, when the block has m > n + 1 rows for its n local
// variables): Ceres gets the n + 1 rows of an upper-triangular F with F^T F = A^T A for
// A = [J_a r_a], the rows a that are not identically zero (F is A's QR factor up to signs; see
// triangularFactor), residuals F's last column and Jacobian its first n columns. Then
// |r~|^2 = |r|^2, J~^T r~ = J^T r and J~^T J~ = J^T J: the cost, the gradient and the
// Gauss-Newton matrix are the block's own, and so is every trust-region model Ceres builds from
// them (m(d) = 1/2 |r + J d|^2 = 1/2 |r~ + J~ d|^2). No row is dropped from the problem: a trial
// point's cost is the norm of all its rows (then the residual vector is (|r|, 0, ..., 0)), and
// the factor is rebuilt wherever Ceres asks for a Jacobian. The normal equations Ceres forms are
// (n + 1) x n per block instead of m x n.
//
// F's rows come to Ceres in bands, one cost per parameter block b of the block (blocks() order):
// the rows from b's first local column to the next block's (the last band, the duration's, also
// has the norm row n). F is upper triangular, so band b depends only on blocks b, b + 1, ...:
// Ceres' normal equations skip the cells below the diagonal (about half of a block's products).
// The bands share one factor per evaluation point (CompressedFactor).

// A compressed block's factor, shared by its bands. The first band Ceres evaluates with
// Jacobians at an evaluation point (AlmState::generation, counted by solve()'s evaluation
// callback, which also puts the point into x: the bands read every block's values from there)
// computes it; each band copies its rows.
struct CompressedFactor {
  std::mutex mutex;
  long generation = -1;  // of f
  bool ok = false;       // the block could be evaluated at f's point
  Eigen::MatrixXd f;     // (n + 1) x (n + 1), upper triangular
  // The last values-only evaluation's point and the block's values there (Ceres asks for the
  // Jacobian at an accepted trial point right after its values).
  std::vector<double> point, values;
  long epoch = -1;
};

class AlmCost final : public ceres::CostFunction {
 public:
  // The whole block, its rows as they are (factor null), or band `band` of its compressed
  // factor; `x` holds every block's values at the point being evaluated (x_blocks: the block's
  // blocks() there).
  AlmCost(const ResidualBlock* block, int index, const AlmState* state, const AlmProblem& problem,
          std::shared_ptr<CompressedFactor> factor, int band, std::vector<const double*> x_blocks)
      : block_(block),
        index_(index),
        state_(state),
        factor_(std::move(factor)),
        band_(band),
        x_blocks_(std::move(x_blocks)) {
    const auto& used = block->blocks();
    for (std::size_t b = 0; b < used.size(); ++b) {
      if (factor_ == nullptr || static_cast<int>(b) >= band) {
        mutable_parameter_block_sizes()->push_back(problem.blockSize(used[b]));
      }
      if (static_cast<int>(b) == band) first_ = local_;
      local_ += problem.blockSize(used[b]);
      sizes_.push_back(problem.blockSize(used[b]));
    }
    if (factor_ == nullptr) {
      set_num_residuals(block->numRows());
    } else {
      const bool last = band == static_cast<int>(used.size()) - 1;
      end_ = last ? local_ + 1 : first_ + problem.blockSize(used[static_cast<std::size_t>(band)]);
      set_num_residuals(end_ - first_);
    }
  }

  // Whether a block with these many local variables is compressed (AlmOptions::compress_blocks).
  static bool compresses(const ResidualBlock& block, int local) {
    return block.numRows() > local + 1;
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    return factor_ != nullptr ? evaluateBand(parameters, residuals, jacobians)
                              : evaluateRows(parameters, residuals, jacobians);
  }

 private:
  // Row r's value v into its augmented-Lagrangian residual (in place); returns the factor of its
  // Jacobian row (0: an inactive inequality, identically zero here).
  double transform(int r, double* v) const {
    const double rho = state_->rho, sr = std::sqrt(rho);
    const Eigen::VectorXd& lam = state_->multipliers[static_cast<std::size_t>(index_)];
    switch (block_->kind(r)) {
      case RowKind::objective:
        return 1.0;
      case RowKind::equality:
        *v = sr * (*v + lam[r] / rho);
        return sr;
      case RowKind::inequality: {
        const double shifted = *v + lam[r] / rho;
        if (shifted > 0.0) {
          *v = sr * shifted;
          return sr;
        }
        *v = 0.0;
        return 0.0;
      }
    }
    badEnumerator("AlmCost::transform(RowKind)");
  }

  // The transformed rows into residuals / jacobians (row-major per parameter block, Ceres'
  // layout).
  bool evaluateRows(double const* const* parameters, double* residuals, double** jacobians) const {
    const int rows = block_->numRows();
    const auto& used = block_->blocks();
    std::vector<const double*> params(parameters, parameters + used.size());
    std::vector<double*> jac;
    if (jacobians != nullptr) jac.assign(jacobians, jacobians + used.size());
    if (!block_->evaluate(params, residuals, jacobians ? &jac : nullptr)) return false;
    for (int r = 0; r < rows; ++r) {
      const double scale = transform(r, &residuals[r]);
      if (jacobians == nullptr || scale == 1.0) continue;
      for (std::size_t i = 0; i < used.size(); ++i) {
        if (jacobians[i] == nullptr) continue;
        const int bs = sizes_[i];
        double* row = jacobians[i] + static_cast<std::ptrdiff_t>(r) * bs;
        for (int c = 0; c < bs; ++c) row[c] *= scale;
      }
    }
    return true;
  }

  // Band band_: a trial point's cost (no Jacobians) is the first band's, |r|; with Jacobians,
  // the band's rows of the shared factor at this point.
  bool evaluateBand(double const* const* parameters, double* residuals, double** jacobians) const {
    const int rows_out = end_ - first_;
    std::fill(residuals, residuals + rows_out, 0.0);
    if (jacobians == nullptr) {
      if (band_ != 0) return true;
      const int rows = block_->numRows();
      thread_local std::vector<double> values;
      values.resize(static_cast<std::size_t>(rows));
      const std::vector<const double*> params(parameters, parameters + sizes_.size());
      if (!block_->evaluate(params, values.data(), nullptr)) return false;
      {
        const std::lock_guard<std::mutex> lock(factor_->mutex);
        factor_->values.assign(values.begin(), values.end());
        factor_->point.clear();
        for (std::size_t i = 0; i < sizes_.size(); ++i) {
          factor_->point.insert(factor_->point.end(), parameters[i], parameters[i] + sizes_[i]);
        }
        factor_->epoch = state_->epoch;
      }
      for (int r = 0; r < rows; ++r) transform(r, &values[static_cast<std::size_t>(r)]);
      residuals[0] = Eigen::Map<const Eigen::VectorXd>(values.data(), rows).stableNorm();
      return true;
    }
    const std::lock_guard<std::mutex> lock(factor_->mutex);
    if (factor_->generation != state_->generation) {
      factor_->ok = computeFactor(x_blocks_.data(), &factor_->f);
      factor_->generation = state_->generation;
    }
    if (!factor_->ok) return false;
    const Eigen::MatrixXd& f = factor_->f;
    for (int i = first_; i < end_; ++i) residuals[i - first_] = f(i, local_);
    for (std::size_t k = 0; k + static_cast<std::size_t>(band_) < sizes_.size(); ++k) {
      if (jacobians[k] == nullptr) continue;
      const std::size_t b = k + static_cast<std::size_t>(band_);
      const int bs = sizes_[b];
      int col0 = 0;
      for (std::size_t j = 0; j < b; ++j) col0 += sizes_[j];
      for (int i = first_; i < end_; ++i) {
        double* row = jacobians[k] + static_cast<std::ptrdiff_t>(i - first_) * bs;
        for (int c = 0; c < bs; ++c) row[c] = f(i, col0 + c);
      }
    }
    return true;
  }

  // The block's factor F ((n + 1) x (n + 1), upper triangular, rows past its rank zero) at the
  // point `params` (every block): the block computes only the rows that are not identically
  // zero, straight into [J_a r_a]. False when the block cannot be evaluated there.
  bool computeFactor(const double* const* params_in, Eigen::MatrixXd* out) const {
    const int rows = block_->numRows();
    const int n = local_;
    thread_local std::vector<double> values, scales;
    thread_local std::vector<int> picked;
    thread_local Eigen::MatrixXd a, f;
    values.resize(static_cast<std::size_t>(rows));
    const std::vector<const double*> params(params_in, params_in + sizes_.size());
    const auto pick = [&](double* v, std::vector<int>* chosen) {
      chosen->clear();
      scales.clear();
      for (int r = 0; r < rows; ++r) {
        const double scale = transform(r, &v[r]);
        if (scale == 0.0) continue;
        chosen->push_back(r);
        scales.push_back(scale);
      }
    };
    const bool known = cachedAt(params_in);
    if (known) std::copy(factor_->values.begin(), factor_->values.end(), values.begin());
    if (!block_->evaluatePicked(params, sizes_, values.data(), pick, 1, &picked, &a, known)) {
      return false;
    }
    const auto m = static_cast<Eigen::Index>(picked.size());
    a.leftCols(n).array().colwise() *= Eigen::Map<const Eigen::ArrayXd>(scales.data(), m);
    for (Eigen::Index k = 0; k < m; ++k) a(k, n) = values[static_cast<std::size_t>(picked[k])];
    out->setZero(n + 1, n + 1);
    if (m == 0) {  // every row inactive (zero): r~ = (|r|, 0..)
      (*out)(0, n) = Eigen::Map<const Eigen::VectorXd>(values.data(), rows).stableNorm();
      return true;
    }
    triangularFactor(a, &f);
    out->topRows(f.rows()) = f;
    return true;
  }

  // F (min(m, n + 1) x (n + 1), upper triangular) with F^T F = A^T A for A = [J r] (m x (n + 1)),
  // by the Cholesky factor of the Gram matrix: G = A^T A (4x fewer flops than a QR of A, the
  // normal equations Ceres would form from A itself), F = [L^T y; 0 rho] with L L^T = J^T J,
  // L y = J^T r, rho^2 = |r|^2 - |y|^2, so that F's last column has the norm of r exactly.
  // Columns of J that are zero stay out of the factor. When the Gram matrix is not positive
  // definite to rounding (rank-deficient J) or |y| exceeds |r|: Householder QR of A's rows
  // that are not zero.
  static void triangularFactor(Eigen::Ref<Eigen::MatrixXd> a, Eigen::MatrixXd* f) {
    const Eigen::Index m = a.rows(), n = a.cols() - 1;
    thread_local Eigen::MatrixXd g, gk, rows;
    thread_local Eigen::VectorXd y;
    thread_local std::vector<Eigen::Index> keep, nonzero;
    g.resize(n + 1, n + 1);  // its lower triangle: all that is read below
    kernels::gramLower(a.data(), a.outerStride(), static_cast<int>(m), static_cast<int>(n + 1),
                       g.data(), g.outerStride());
    keep.clear();
    for (Eigen::Index i = 0; i < n; ++i) {
      if (g(i, i) > 0.0) keep.push_back(i);
    }
    const auto k = static_cast<Eigen::Index>(keep.size());
    if (k == 0) {  // J = 0: only the norm of r
      f->setZero(std::min(m, n + 1), n + 1);
      (*f)(0, n) = std::sqrt(g(n, n));
      return;
    }
    gk.resize(k, k);
    y.resize(k);
    for (Eigen::Index j = 0; j < k; ++j) {
      for (Eigen::Index i = j; i < k; ++i) gk(i, j) = g(keep[i], keep[j]);
      y[j] = g(n, keep[j]);
    }
    if (kernels::choleskyLower(gk.data(), gk.outerStride(), static_cast<int>(k))) {
      gk.triangularView<Eigen::Lower>().solveInPlace(y);
      const double rho2 = g(n, n) - y.squaredNorm();
      if (rho2 >= -1e-10 * g(n, n)) {
        f->setZero(std::min(m, n + 1), n + 1);
        for (Eigen::Index i = 0; i < k && i < f->rows(); ++i) {
          for (Eigen::Index j = i; j < k; ++j) (*f)(i, keep[j]) = gk(j, i);
          (*f)(i, n) = y[i];
        }
        if (k < f->rows()) (*f)(k, n) = std::sqrt(std::max(0.0, rho2));
        return;
      }
    }
    // The QR of A's rows that are not zero (a contact's rows outside its phase and the like: the
    // others add nothing to A^T A).
    nonzero.clear();
    for (Eigen::Index row = 0; row < m; ++row) {
      if ((a.row(row).array() != 0.0).any()) nonzero.push_back(row);
    }
    const auto mz = static_cast<Eigen::Index>(nonzero.size());
    rows.resize(mz, n + 1);
    for (Eigen::Index row = 0; row < mz; ++row) {
      rows.row(row) = a.row(nonzero[static_cast<std::size_t>(row)]);
    }
    Eigen::HouseholderQR<Eigen::Ref<Eigen::MatrixXd>> qr(rows);
    f->setZero(std::min(m, n + 1), n + 1);
    f->topRows(std::min(mz, n + 1)) =
        qr.matrixQR().topRows(std::min(mz, n + 1)).triangularView<Eigen::Upper>();
  }

  // Whether the factor's cache holds the block's values at this point (the same parameters, bit
  // for bit, and the same outer iteration).
  bool cachedAt(double const* const* parameters) const {
    const CompressedFactor& c = *factor_;
    if (c.epoch != state_->epoch || c.values.empty()) return false;
    std::size_t at = 0;
    for (std::size_t i = 0; i < sizes_.size(); ++i) {
      const auto bs = static_cast<std::size_t>(sizes_[i]);
      if (at + bs > c.point.size() ||
          std::memcmp(parameters[i], c.point.data() + at, bs * sizeof(double)) != 0) {
        return false;
      }
      at += bs;
    }
    return at == c.point.size();
  }

  const ResidualBlock* block_;
  int index_;
  const AlmState* state_;
  std::shared_ptr<CompressedFactor> factor_;  // null: the rows as they are
  int band_ = -1;
  std::vector<const double*> x_blocks_;
  std::vector<int> sizes_;   // every block's size (blocks() order)
  int local_ = 0;            // their sum
  int first_ = 0, end_ = 0;  // the band's rows of the factor
};

struct Measures {
  double objective = 0.0, violation = 0.0;
  int block = -1, row = -1;  // where the violation is largest
};

Measures measure(const std::vector<std::shared_ptr<const ResidualBlock>>& blocks,
                 const std::vector<Eigen::VectorXd>& values) {
  Measures m;
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    for (int r = 0; r < blocks[b]->numRows(); ++r) {
      const double v = values[b][r];
      const RowKind kind = blocks[b]->kind(r);
      if (kind == RowKind::objective) {
        m.objective += 0.5 * v * v;
        continue;
      }
      const double violation = kind == RowKind::equality ? std::fabs(v) : v;
      if (violation > m.violation) {
        m.violation = violation;
        m.block = static_cast<int>(b);
        m.row = r;
      }
    }
  }
  return m;
}

}  // namespace

std::vector<Eigen::VectorXd> AlmProblem::evaluate(const Eigen::VectorXd& x) const {
  if (x.size() != n_) throw std::invalid_argument("AlmProblem::evaluate: wrong size of x");
  std::vector<Eigen::VectorXd> out;
  for (const auto& block : blocks_) {
    std::vector<const double*> params;
    for (int b : block->blocks()) params.push_back(x.data() + offsets_[b]);
    Eigen::VectorXd v(block->numRows());
    if (!block->evaluate(params, v.data(), nullptr))
      v.setConstant(std::numeric_limits<double>::infinity());
    out.push_back(v);
  }
  return out;
}

namespace {

ceres::Solver::Options innerSolverOptions(const AlmOptions& options) {
  ceres::Solver::Options so;
  switch (options.linear_solver) {
    case LinearSolver::sparse_normal_cholesky:
      so.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
      so.sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
      break;
    case LinearSolver::sparse_normal_cholesky_eigen:
      so.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
      so.sparse_linear_algebra_library_type = ceres::EIGEN_SPARSE;
      break;
    case LinearSolver::dense_normal_cholesky:
      so.linear_solver_type = ceres::DENSE_NORMAL_CHOLESKY;
      break;
    case LinearSolver::dense_qr:
      so.linear_solver_type = ceres::DENSE_QR;
      break;
    case LinearSolver::cgnr:
      so.linear_solver_type = ceres::CGNR;
      break;
  }
  if (so.linear_solver_type == ceres::SPARSE_NORMAL_CHOLESKY &&
      !ceres::IsSparseLinearAlgebraLibraryTypeAvailable(so.sparse_linear_algebra_library_type)) {
    so.linear_solver_type = ceres::DENSE_QR;
  }
  so.num_threads = std::max(1, options.threads);
  so.max_num_iterations = options.max_inner_iterations;
  so.logging_type = ceres::SILENT;
  so.minimizer_progress_to_stdout = false;
  so.function_tolerance = 1e-7;
  so.parameter_tolerance = 1e-12;
  so.gradient_tolerance = 1e-12;
  // No Jacobi scaling: every joint value is in the same units (rad), and a minimum-norm step in
  // those units favours the joints with leverage (hips over ankles) instead of equalising them.
  so.jacobi_scaling = false;
  // With bounds, Ceres' trust-region minimizer follows each step by a projected Armijo line
  // search (LineSearch in solver.hpp). Bisection and quadratic need only the cost at a trial
  // step, cubic its gradient too: every block's Jacobian.
  switch (options.line_search) {
    case LineSearch::bisection:
      so.line_search_interpolation_type = ceres::BISECTION;
      break;
    case LineSearch::cubic:
      so.line_search_interpolation_type = ceres::CUBIC;
      break;
    case LineSearch::quadratic:
      so.line_search_interpolation_type = ceres::QUADRATIC;
      break;
  }
  return so;
}

// Whether the inner solve met its tolerance, i.e. its end point tells whether rho is too small:
// Ceres converged, the augmented Lagrangian stagnated (fell by at most 1 % over the last three
// iterations, or all of them if fewer), or it fell tenfold over the solve (a relative tolerance).
// An inner solve stopped at max_inner_iterations while still descending does not: a violation
// that did not shrink there says how far the solve got, not that rho is too small.
bool innerSolveMetTolerance(const ceres::Solver::Summary& summary) {
  if (summary.termination_type == ceres::CONVERGENCE) return true;
  if (summary.final_cost <= 0.1 * summary.initial_cost) return true;
  const auto& its = summary.iterations;  // iteration 0 is the start point
  if (its.size() < 2) return true;
  const std::size_t back = std::min<std::size_t>(3, its.size() - 1);
  return its[its.size() - 1 - back].cost - its.back().cost <= 1e-2 * its.back().cost;
}

// lambda_i <- max(0, lambda_i + rho g_i) for inequalities, mu_j <- mu_j + rho h_j for equalities.
void updateMultipliers(const std::vector<std::shared_ptr<const ResidualBlock>>& blocks,
                       const std::vector<Eigen::VectorXd>& values, AlmState* state) {
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    for (int r = 0; r < blocks[b]->numRows(); ++r) {
      const double v = values[b][r];
      double& l = state->multipliers[b][r];
      switch (blocks[b]->kind(r)) {
        case RowKind::inequality:
          l = std::max(0.0, l + state->rho * v);
          break;
        case RowKind::equality:
          l += state->rho * v;
          break;
        case RowKind::objective:
          break;
      }
    }
  }
}

// The 20 worst violated rows at `values` (largest first).
std::vector<AlmResult::Violation> worstRows(
    const std::vector<std::shared_ptr<const ResidualBlock>>& blocks,
    const std::vector<Eigen::VectorXd>& values, double tolerance) {
  std::vector<AlmResult::Violation> worst;
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    for (int r = 0; r < blocks[b]->numRows(); ++r) {
      const RowKind k = blocks[b]->kind(r);
      if (k == RowKind::objective) continue;
      const double v = k == RowKind::equality ? std::fabs(values[b][r]) : values[b][r];
      if (v > tolerance) worst.push_back({static_cast<int>(b), r, v});
    }
  }
  std::sort(worst.begin(), worst.end(),
            [](const auto& a, const auto& b) { return a.value > b.value; });
  if (worst.size() > 20) worst.resize(20);
  return worst;
}

}  // namespace

void AlmProblem::addToCeres(ceres::Problem* cp, Eigen::VectorXd* x, AlmState* state,
                            bool compress) const {
  for (int b = 0; b < numBlocks(); ++b) cp->AddParameterBlock(x->data() + offsets_[b], sizes_[b]);
  // The uncompressed blocks and the compressed blocks' first bands in block order, then their
  // second bands, and so on: Ceres' threads take the blocks in this order, and a band waits
  // for its block's factor, which the first band evaluated computes (so that the factors are
  // computed in parallel and the other bands, copies, rarely wait).
  struct Band {
    const ResidualBlock* block;
    int index;
    std::vector<double*> ptrs;
    std::shared_ptr<CompressedFactor> factor;
  };
  std::vector<Band> bands;
  for (std::size_t i = 0; i < blocks_.size(); ++i) {
    const ResidualBlock* block = blocks_[i].get();
    std::vector<double*> ptrs;
    int local = 0;
    for (int b : block->blocks()) {
      ptrs.push_back(x->data() + offsets_[b]);
      local += sizes_[b];
    }
    const auto index = static_cast<int>(i);
    if (!compress || !AlmCost::compresses(*block, local)) {
      cp->AddResidualBlock(new AlmCost(block, index, state, *this, nullptr, -1, {}), nullptr, ptrs);
      continue;
    }
    bands.push_back({block, index, std::move(ptrs), std::make_shared<CompressedFactor>()});
  }
  for (std::size_t band = 0;; ++band) {
    bool any = false;
    for (const Band& b : bands) {
      if (band >= b.ptrs.size()) continue;
      any = true;
      const std::vector<const double*> x_blocks(b.ptrs.begin(), b.ptrs.end());
      cp->AddResidualBlock(
          new AlmCost(b.block, b.index, state, *this, b.factor, static_cast<int>(band), x_blocks),
          nullptr,
          std::vector<double*>(b.ptrs.begin() + static_cast<std::ptrdiff_t>(band), b.ptrs.end()));
    }
    if (!any) break;
  }
  for (int b = 0; b < numBlocks(); ++b) {
    double* p = x->data() + offsets_[b];
    // A coordinate whose bounds meet (duration.min = duration.max) is held constant: Ceres
    // takes no step in a box of width 0 (its solve then ends at once, 0 iterations).
    std::vector<int> fixed;
    for (int k = 0; k < sizes_[b]; ++k) {
      const int i = offsets_[b] + k;
      if (lower_[i] == upper_[i]) {
        fixed.push_back(k);
        continue;
      }
      if (std::isfinite(lower_[i])) cp->SetParameterLowerBound(p, k, lower_[i]);
      if (std::isfinite(upper_[i])) cp->SetParameterUpperBound(p, k, upper_[i]);
    }
    if (fixed.size() == static_cast<std::size_t>(sizes_[b])) {
      cp->SetParameterBlockConstant(p);
    } else if (!fixed.empty()) {
      cp->SetManifold(p, new ceres::SubsetManifold(sizes_[b], fixed));
    }
  }
}

namespace {

// The penalty update after an outer iteration's multiplier update (AlmOptions::safeguard_penalty)
// and the stop at the penalty cap: the violations the outer iterations are compared with.
class PenaltySchedule {
 public:
  explicit PenaltySchedule(const AlmOptions& options) : options_(options) {}

  // After an outer iteration with violation `violation` whose inner solve ended as `summary`:
  // grows *rho when the violation did not fall enough; returns true when the solve stops there
  // (the penalty at its cap and the violation no longer shrinking: infeasible, or stalled).
  bool update(double violation, const ceres::Solver::Summary& summary, double* rho) {
    // Safeguarded (AlmOptions::safeguard_penalty): the violation's failure to shrink counts only
    // where the inner solve met its tolerance, or near feasibility (within 10 tolerances), and
    // for at most kMaxDeferrals outer iterations in a row; a deferred iteration keeps the
    // violation it is compared with, unless it improved on it.
    constexpr int kMaxDeferrals = 3;
    const bool judged = !options_.safeguard_penalty || deferred_ >= kMaxDeferrals ||
                        violation <= 10.0 * options_.constraint_tolerance ||
                        innerSolveMetTolerance(summary);
    bool stop = false;
    if (violation <= options_.constraint_tolerance) {
      // The rows are met: what is left is optimality, which the multipliers' update reaches
      // and a higher rho does not (it only stiffens the inner problem).
      deferred_ = 0;
    } else if (violation > 0.25 * last_violation_) {
      if (judged) {
        stop = *rho >= options_.max_penalty && stagnantAtCap(violation);
        if (!stop) {
          *rho = std::min(options_.max_penalty, *rho * options_.penalty_growth);
          deferred_ = 0;
        }
      } else {
        ++deferred_;
      }
    } else {
      deferred_ = 0;
    }
    if (!stop && (judged || violation < last_violation_)) last_violation_ = violation;
    return stop;
  }

 private:
  // A judged iteration at the penalty cap whose violation did not shrink enough: a violation
  // above 1000 tolerances stops at once; a smaller one after kMaxStagnant judged iterations at
  // the cap in which it did not fall by 1 % (more would repeat the same inner solve: the cost
  // stays constant to many digits while time runs).
  bool stagnantAtCap(double violation) {
    constexpr int kMaxStagnant = 3;
    stagnant_ = violation < 0.99 * least_at_cap_ ? 0 : stagnant_ + 1;
    least_at_cap_ = std::min(least_at_cap_, violation);
    return violation > 1e3 * options_.constraint_tolerance || stagnant_ >= kMaxStagnant;
  }

  const AlmOptions& options_;
  double last_violation_ = std::numeric_limits<double>::infinity();
  int deferred_ = 0;  // outer iterations in a row whose penalty increase was deferred
  // At the penalty cap: the least violation there, and the judged iterations since it last fell
  // by 1 % (a stagnant iterate: the inner solves no longer move it).
  double least_at_cap_ = std::numeric_limits<double>::infinity();
  int stagnant_ = 0;
};

// The record of outer iteration `outer`: its inner solve's summary, the measures at its end point.
AlmIteration iterationRecord(int outer, const ceres::Solver::Summary& summary, const Measures& m,
                             double rho, double elapsed,
                             const std::vector<std::shared_ptr<const ResidualBlock>>& blocks) {
  AlmIteration it;
  it.outer = outer;
  it.inner_iterations = static_cast<int>(summary.iterations.size());
  it.objective = m.objective;
  it.max_violation = m.violation;
  it.penalty = rho;
  it.elapsed = elapsed;
  it.evaluation_seconds =
      summary.residual_evaluation_time_in_seconds + summary.jacobian_evaluation_time_in_seconds;
  it.linear_solver_seconds = summary.linear_solver_time_in_seconds;
  if (m.block >= 0) it.worst = blocks[static_cast<std::size_t>(m.block)]->label(m.row);
  return it;
}

}  // namespace

AlmResult AlmProblem::solve(
    const Eigen::VectorXd& x0, const AlmOptions& options,
    const std::function<void(const AlmIteration&)>& on_iteration,
    const std::function<void(const Eigen::VectorXd&)>& before_outer,
    const std::function<bool(const AlmIteration&, const Eigen::VectorXd&)>& stop_after) const {
  if (x0.size() != n_) throw std::invalid_argument("AlmProblem::solve: wrong size of x0");
  const auto start = std::chrono::steady_clock::now();
  const auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  AlmResult result;
  result.x = x0.cwiseMax(lower_).cwiseMin(upper_);
  AlmState state;
  state.rho = options.initial_penalty;
  for (const auto& b : blocks_) state.multipliers.push_back(Eigen::VectorXd::Zero(b->numRows()));
  // Counts Ceres' evaluation points for the compressed blocks' bands; with a callback, Ceres also
  // copies each point into result.x before evaluating there (the bands read it).
  struct Points final : ceres::EvaluationCallback {
    AlmState* state = nullptr;
    void PrepareForEvaluation(bool, bool) override { ++state->generation; }
  } points;
  points.state = &state;
  ceres::Problem::Options popts;
  popts.cost_function_ownership = ceres::TAKE_OWNERSHIP;
  popts.evaluation_callback = &points;
  ceres::Problem cp(popts);
  addToCeres(&cp, &result.x, &state, options.compress_blocks);
  ceres::Solver::Options so = innerSolverOptions(options);

  double last_objective = std::numeric_limits<double>::infinity();
  PenaltySchedule penalty(options);
  for (int outer = 1; outer <= options.max_outer_iterations; ++outer) {
    if (before_outer) before_outer(result.x);
    ++state.epoch;
    so.max_solver_time_in_seconds = std::max(1.0, options.time_limit - elapsed());
    ceres::Solver::Summary summary;
    const Eigen::VectorXd start_x = result.x;
    ceres::Solve(so, &cp, &summary);
    // The evaluation callback has Ceres copy every point it evaluates into result.x; Ceres puts
    // its solution there only when it is usable (else: back to where the solve started).
    if (!summary.IsSolutionUsable()) result.x = start_x;
    const auto values = evaluate(result.x);
    const Measures m = measure(blocks_, values);
    const AlmIteration it = iterationRecord(outer, summary, m, state.rho, elapsed(), blocks_);
    result.history.push_back(it);
    result.total_inner_iterations += it.inner_iterations;
    result.outer_iterations = outer;
    result.objective = m.objective;
    result.max_violation = m.violation;
    if (on_iteration) on_iteration(it);
    const bool stationary = summary.termination_type == ceres::CONVERGENCE ||
                            std::fabs(m.objective - last_objective) <=
                                options.optimality_tolerance * std::fabs(m.objective);
    last_objective = m.objective;
    if (m.violation <= options.constraint_tolerance && stationary) {
      result.status = AlmStatus::converged;
      break;
    }
    if (elapsed() >= options.time_limit) {
      result.status = AlmStatus::time_limit;
      break;
    }
    if (stop_after && stop_after(it, result.x)) {
      result.status = AlmStatus::stopped;
      break;
    }
    updateMultipliers(blocks_, values, &state);
    if (penalty.update(m.violation, summary, &state.rho)) {
      result.status = AlmStatus::infeasible;
      break;
    }
  }
  result.seconds = elapsed();
  result.worst = worstRows(blocks_, evaluate(result.x), options.constraint_tolerance);
  return result;
}

}  // namespace detail

}  // namespace sipline::sip
