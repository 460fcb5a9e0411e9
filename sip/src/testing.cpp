#include "sipline/sip/testing.hpp"

#include <stdexcept>
#include <string>

#include "sipline/sip/options.hpp"
#include "solve/blocks.hpp"

namespace sipline::sip::testing {

IntervalBlock::IntervalBlock(const Problem& problem, int interval, int taylor_order,
                             JacobianMode jacobian) {
  if (interval < 0 || interval >= problem.numIntervals()) {
    throw std::invalid_argument("IntervalBlock: interval " + std::to_string(interval) +
                                " outside [0, " + std::to_string(problem.numIntervals()) + ")");
  }
  detail::ResidualOptions o;
  o.taylor_order = checkTaylorOrder(taylor_order, "IntervalBlock: Taylor order");
  o.jacobian = jacobian;
  block_ = detail::makeIntervalResidual(problem, interval, o, nullptr);
}

IntervalBlock::~IntervalBlock() = default;
IntervalBlock::IntervalBlock(IntervalBlock&&) noexcept = default;
IntervalBlock& IntervalBlock::operator=(IntervalBlock&&) noexcept = default;

int IntervalBlock::numRows() const { return block_->numRows(); }

const std::vector<int>& IntervalBlock::blocks() const { return block_->blocks(); }

bool IntervalBlock::evaluate(const std::vector<const double*>& params, double* values,
                             const std::vector<double*>* jacobians) const {
  return block_->evaluate(params, values, jacobians);
}

}  // namespace sipline::sip::testing
