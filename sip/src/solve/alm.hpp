// Augmented-Lagrangian (PHR) solver around Ceres trust-region solves (private to sip; the
// options and reports users see are in sipline/sip/solver.hpp).
//
// The problem:   min_x  1/2 |r(x)|^2   s.t.  g_i(x) <= 0,  h_j(x) = 0,  lo <= x <= hi
// with r the objective's least-squares residuals. Each outer iteration k solves with Ceres
//   min_x  1/2 |r(x)|^2 + 1/2 sum_i rho (max(0, g_i + lambda_i / rho))^2
//                       + 1/2 sum_j rho (h_j + mu_j / rho)^2,      lo <= x <= hi (native bounds)
// i.e. residuals sqrt(rho) max(0, g + lambda/rho) and sqrt(rho) (h + mu/rho), then updates
//   lambda_i <- max(0, lambda_i + rho g_i),   mu_j <- mu_j + rho h_j,
// and multiplies rho by `penalty_growth` as AlmOptions::safeguard_penalty says. The decision
// vector is split into parameter blocks so that a residual block (one per time interval) touches
// only the blocks it depends on: Ceres then exploits the sparsity.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sipline/sip/solver.hpp"

namespace ceres {
class Problem;
}

namespace sipline::sip::detail {

enum class RowKind { inequality, equality, objective };

struct AlmState;  // multipliers and penalty (alm.cpp)

// A group of rows evaluated together, with their Jacobians w.r.t. the parameter blocks it uses.
class ResidualBlock {
 public:
  virtual ~ResidualBlock() = default;
  virtual int numRows() const = 0;
  virtual const std::vector<int>& blocks() const = 0;  // indices of the parameter blocks used
  virtual RowKind kind(int row) const = 0;
  // What the row is, for reports (e.g. "torque[RLEG_JOINT3] <= hi (Bernstein 4) on interval 2").
  virtual std::string label(int row) const { return "row " + std::to_string(row); }
  // values[numRows()]; jacobians[b] (row-major numRows() x blockSize(blocks()[b])) or null when
  // not requested. Returns false when the point cannot be evaluated (the step is rejected).
  virtual bool evaluate(const std::vector<const double*>& params, double* values,
                        const std::vector<double*>* jacobians) const = 0;

  // The values of every row, then pick(values, rows) chooses rows (ascending; it may rewrite the
  // values), then the Jacobian of the chosen rows: `jac` is resized to rows->size() x (local +
  // extra), local = the sum of `sizes` (the used blocks' sizes, blocks() order), columns in
  // blocks() order; the `extra` last columns are the caller's. With values_known, `values`
  // already holds the block's values at params (from a values-only evaluate at the same point),
  // which a block may use instead of computing them again. The default evaluates every Jacobian
  // row (and the values) and copies the chosen rows; a block that computes some rows for less
  // (the analytic interval block) overrides it. Returns false as evaluate does.
  using RowPicker = std::function<void(double* values, std::vector<int>* rows)>;
  virtual bool evaluatePicked(const std::vector<const double*>& params,
                              const std::vector<int>& sizes, double* values, const RowPicker& pick,
                              int extra, std::vector<int>* rows, Eigen::MatrixXd* jac,
                              bool values_known = false) const;
};

class AlmProblem {
 public:
  // Parameter blocks partition x: sizes, with bounds per entry.
  explicit AlmProblem(std::vector<int> block_sizes);
  int numParameters() const { return n_; }
  int numBlocks() const { return static_cast<int>(sizes_.size()); }
  int blockSize(int b) const { return sizes_[b]; }
  int blockOffset(int b) const { return offsets_[b]; }
  void setBounds(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper);
  void add(std::shared_ptr<const ResidualBlock> block);
  const std::vector<std::shared_ptr<const ResidualBlock>>& residualBlocks() const {
    return blocks_;
  }

  // Values of every block at x (for reporting); rows in block order.
  std::vector<Eigen::VectorXd> evaluate(const Eigen::VectorXd& x) const;

  // before_outer(x) runs before each outer iteration's inner solve (e.g. to refresh constants
  // that the residual blocks hold, such as remainder bounds); on_iteration after it; then, when
  // the iteration neither converged nor ran out of time, stop_after(iteration, x) (x: its end
  // point): true stops the solve there, status stopped.
  AlmResult solve(const Eigen::VectorXd& x0, const AlmOptions& options,
                  const std::function<void(const AlmIteration&)>& on_iteration = {},
                  const std::function<void(const Eigen::VectorXd&)>& before_outer = {},
                  const std::function<bool(const AlmIteration&, const Eigen::VectorXd&)>&
                      stop_after = {}) const;

 private:
  // Adds x's parameter blocks (with bounds) and one cost per residual block to `cp` (compressed:
  // AlmOptions::compress_blocks).
  void addToCeres(ceres::Problem* cp, Eigen::VectorXd* x, AlmState* state, bool compress) const;

  int n_ = 0;
  std::vector<int> sizes_, offsets_;
  Eigen::VectorXd lower_, upper_;
  std::vector<std::shared_ptr<const ResidualBlock>> blocks_;
};

}  // namespace sipline::sip::detail
