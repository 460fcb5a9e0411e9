// What benchmarks and tests outside the library need of the optimiser's internals, behind a small
// surface: the residual block of one evaluation interval, as plan() hands it to its solver. Not
// part of the user API (docs/api.md, "Testing"): its names may change from one version to the
// next. Nothing here is included by <sipline/sip.hpp>.
#pragma once

#include <memory>
#include <vector>

#include "sipline/sip/problem_spec.hpp"  // JacobianMode

namespace sipline::sip {
class Problem;
namespace detail {
class ResidualBlock;
}  // namespace detail
}  // namespace sipline::sip

namespace sipline::sip::testing {

// The optimiser's block of interval `interval` of `problem` (its Bernstein rows and objective
// residuals, no tightening by remainders): Taylor models of `taylor_order` (a built order, else
// std::invalid_argument), Jacobians by `jacobian` (the analytic dynamics derivatives, Jets, or
// analytic where every row has them). The problem must outlive it.
class IntervalBlock {
 public:
  IntervalBlock(const Problem& problem, int interval, int taylor_order, JacobianMode jacobian);
  ~IntervalBlock();
  IntervalBlock(IntervalBlock&&) noexcept;
  IntervalBlock& operator=(IntervalBlock&&) noexcept;

  int numRows() const;
  // The parameter blocks it reads (indices of Problem::blockSizes()), in the order of `params`.
  const std::vector<int>& blocks() const;
  // values[numRows()] and, when `jacobians` is not null, (*jacobians)[b] the row-major
  // numRows() x blockSize(blocks()[b]) Jacobian. False when the point cannot be evaluated.
  bool evaluate(const std::vector<const double*>& params, double* values,
                const std::vector<double*>* jacobians) const;

 private:
  std::shared_ptr<const detail::ResidualBlock> block_;
};

}  // namespace sipline::sip::testing
