#include "sipline/sip/testing.hpp"

#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include "certify/offset_box.hpp"
#include "rows/expressions.hpp"
#include "rows/jet.hpp"
#include "rows/span_inputs.hpp"
#include "rows/workspace.hpp"
#include "sipline/sip/options.hpp"
#include "solve/blocks.hpp"
#include "util/parallel.hpp"

namespace sipline::sip::testing {

static_assert(std::is_same_v<Jet, detail::Jet>, "testing::Jet is the optimiser's Jet");

Block::Block(std::shared_ptr<const detail::ResidualBlock> block) : block_(std::move(block)) {}

int Block::numRows() const { return block_->numRows(); }

const std::vector<int>& Block::blocks() const { return block_->blocks(); }

BlockRow Block::kind(int row) const {
  switch (block_->kind(row)) {
    case detail::RowKind::inequality:
      return BlockRow::inequality;
    case detail::RowKind::equality:
      return BlockRow::equality;
    case detail::RowKind::objective:
      return BlockRow::objective;
  }
  throw std::logic_error("Block::kind: a row kind out of its enum");
}

std::string Block::label(int row) const { return detail::describeRow(*block_, row); }

bool Block::evaluate(const std::vector<const double*>& params, double* values,
                     const std::vector<double*>* jacobians) const {
  return block_->evaluate(params, values, jacobians);
}

namespace {

std::shared_ptr<const detail::ResidualBlock> intervalResidual(const Problem& problem, int interval,
                                                              int taylor_order,
                                                              JacobianMode jacobian) {
  if (interval < 0 || interval >= problem.numIntervals()) {
    throw std::invalid_argument("IntervalBlock: interval " + std::to_string(interval) +
                                " outside [0, " + std::to_string(problem.numIntervals()) + ")");
  }
  detail::ResidualOptions o;
  o.taylor_order = checkTaylorOrder(taylor_order, "IntervalBlock: Taylor order");
  o.jacobian = jacobian;
  return detail::makeIntervalResidual(problem, interval, o, nullptr);
}

}  // namespace

IntervalBlock::IntervalBlock(const Problem& problem, int interval, int taylor_order,
                             JacobianMode jacobian)
    : Block(intervalResidual(problem, interval, taylor_order, jacobian)) {}

std::vector<Block> gridBlocks(const Problem& problem, int points, double objective_scale) {
  auto tightening = std::make_shared<detail::Tightening>();
  tightening->objective_scale = objective_scale;
  std::vector<Block> out;
  for (auto& b : detail::makeGridResiduals(problem, points, tightening)) out.push_back(Block(b));
  return out;
}

std::vector<Block> instantBlocks(const Problem& problem, double constraint_tolerance) {
  std::vector<Block> out;
  for (auto& b : detail::makeInstantResiduals(problem, constraint_tolerance))
    out.push_back(Block(b));
  return out;
}

std::vector<Block> derivativeLimitBlocks(const Problem& problem, double safety) {
  std::vector<Block> out;
  for (auto& b : detail::makeDerivativeLimitResiduals(problem, safety)) out.push_back(Block(b));
  return out;
}

void parallelFor(int count, int threads, const std::function<void(int)>& f) {
  detail::parallelFor(count, threads, f);
}

template <class S>
std::vector<S> rowValues(const Problem& problem, const VectorX<S>& q, const VectorX<S>& v,
                         const VectorX<S>& a, const VectorX<S>& jerk,
                         const ContactState<S>& contacts) {
  detail::ContactInputs<S> in;
  in.active = contacts.active;
  in.value = contacts.value;
  in.rate = contacts.rate;
  detail::Expressions<S> ex;
  detail::computeExpressions(problem, q, v, a, jerk, in,
                             detail::threadWorkspace<S>(problem.model()), &ex);
  return std::move(ex.rows);
}

template std::vector<double> rowValues(const Problem&, const VectorX<double>&,
                                       const VectorX<double>&, const VectorX<double>&,
                                       const VectorX<double>&, const ContactState<double>&);
template std::vector<Jet> rowValues(const Problem&, const VectorX<Jet>&, const VectorX<Jet>&,
                                    const VectorX<Jet>&, const VectorX<Jet>&,
                                    const ContactState<Jet>&);

Interval intervalTime(const Problem& problem, int interval, double duration) {
  return detail::intervalTime(problem, interval, duration);
}

std::array<VectorX<TaylorModel10>, 4> jointInputs(const Problem& problem, const BSpline& spline,
                                                  double duration, int interval,
                                                  const Interval& time) {
  return detail::spanInputs<10, RemainderMode::rigorous>(problem, spline, duration, interval, time);
}

const std::array<std::array<int, 3>, 10>& offsetNodes() { return detail::kNodes; }

TaylorModelN<10, 4> liftOffsetQuadratic(const std::array<const TaylorModel10*, 10>& q,
                                        const BoxDomain<4>& box) {
  return detail::liftQuadratic<10>(q, box);
}

Interval offsetQuadraticBound(const TaylorModelN<10, 4>& lifted) {
  return detail::quadraticBernsteinBound(lifted);
}

}  // namespace sipline::sip::testing
