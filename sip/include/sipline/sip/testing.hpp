// What benchmarks and tests outside the library need of the optimiser's and the certifier's
// internals, behind a small surface: the optimiser's residual blocks (an evaluation interval's,
// as plan() hands it to its solver, and the grid method's), the row expressions at one instant
// on double or the optimiser's Jet, the joint trajectories of an interval as Taylor models, and
// the offset box's lifted models. Not part of the user API (docs/api.md, "Testing"): its names
// may change from one version to the next. Nothing here is included by <sipline/sip.hpp>.
#pragma once

#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <ceres/jet.h>

#include "sipline/bspline.hpp"
#include "sipline/dynamics.hpp"
#include "sipline/sip/problem_spec.hpp"  // JacobianMode
#include "sipline/taylor.hpp"

namespace sipline::sip {
class Problem;
namespace detail {
class ResidualBlock;
}  // namespace detail
}  // namespace sipline::sip

namespace sipline::sip::testing {

// What a block's row is to the solver.
enum class BlockRow { inequality, equality, objective };

// One of the optimiser's residual blocks. The problem must outlive it.
class Block {
 public:
  int numRows() const;
  // The parameter blocks it reads (indices of Problem::blockSizes()), in the order of `params`.
  const std::vector<int>& blocks() const;
  BlockRow kind(int row) const;
  // The row's label in reports (e.g. "torque[RLEG_JOINT3] <= hi at t = 0.5 s").
  std::string label(int row) const;
  // values[numRows()] and, when `jacobians` is not null, (*jacobians)[b] the row-major
  // numRows() x blockSize(blocks()[b]) Jacobian. False when the point cannot be evaluated.
  bool evaluate(const std::vector<const double*>& params, double* values,
                const std::vector<double*>* jacobians) const;

 protected:
  explicit Block(std::shared_ptr<const detail::ResidualBlock> block);

 private:
  friend std::vector<Block> gridBlocks(const Problem&, int, double);
  friend std::vector<Block> instantBlocks(const Problem&, double);
  friend std::vector<Block> derivativeLimitBlocks(const Problem&, double);
  std::shared_ptr<const detail::ResidualBlock> block_;
};

// The optimiser's block of interval `interval` of `problem` (its Bernstein rows and objective
// residuals, no tightening by remainders): Taylor models of `taylor_order` (a built order, else
// std::invalid_argument), Jacobians by `jacobian` (the analytic dynamics derivatives, Jets, or
// analytic where every row has them).
class IntervalBlock : public Block {
 public:
  IntervalBlock(const Problem& problem, int interval, int taylor_order, JacobianMode jacobian);
};

// The grid method's blocks (every continuous row at `points` instants t_k = k T / (points - 1),
// scaled inequalities; the objective by the trapezoid rule on the same instants, times
// `objective_scale`; Jets), the instant rows' blocks (kept `constraint_tolerance` inside their
// tolerance) and the derivative limits' blocks (the limits shrunk by the fraction `safety`).
std::vector<Block> gridBlocks(const Problem& problem, int points, double objective_scale);
std::vector<Block> instantBlocks(const Problem& problem, double constraint_tolerance);
std::vector<Block> derivativeLimitBlocks(const Problem& problem, double safety);

// Runs f(i) for i in [0, count) on `threads` threads (0: hardware concurrency), as the optimiser
// evaluates its blocks; the first exception thrown is rethrown after every thread has joined.
void parallelFor(int count, int threads, const std::function<void(int)>& f);

// The optimiser's scalar: forward-mode derivatives in chunks of kJetChunk directions.
inline constexpr int kJetChunk = 32;
using Jet = ceres::Jet<double, kJetChunk>;

// The extra contacts at an instant (docs/method.md, section 7): which are in their phase (per
// Problem::contacts()), and per row of Problem::contactControlPoints() the value and the rate of
// the contact spline (the envelope rows s, the free wrench entries w^: w = s w^). Empty without
// extra contacts.
template <class S>
struct ContactState {
  std::vector<char> active;
  VectorX<S> value, rate;
};

// Every continuous row of `problem` (Problem::rows(), in that order) at one instant from the
// joints' q, q', q'', q''' and the contacts' state: the expressions the optimiser and the
// certificate evaluate. S is double or Jet.
template <class S>
std::vector<S> rowValues(const Problem& problem, const VectorX<S>& q, const VectorX<S>& v,
                         const VectorX<S>& a, const VectorX<S>& jerk,
                         const ContactState<S>& contacts);
extern template std::vector<double> rowValues(const Problem&, const VectorX<double>&,
                                              const VectorX<double>&, const VectorX<double>&,
                                              const VectorX<double>&, const ContactState<double>&);
extern template std::vector<Jet> rowValues(const Problem&, const VectorX<Jet>&, const VectorX<Jet>&,
                                           const VectorX<Jet>&, const VectorX<Jet>&,
                                           const ContactState<Jet>&);

// The certificate's Taylor models (order 10, rigorous), and its quantities on an interval.
using TaylorModel10 = TaylorModel<10, RemainderMode::rigorous>;
// The time box [ua T, ub T] of evaluation interval `interval` at duration T.
Interval intervalTime(const Problem& problem, int interval, double duration);
// q, q', q'', q''' of `spline` on `time` (within evaluation interval `interval`) as Taylor models
// of order 10 (the span's exact polynomials, every rounding in the remainder).
std::array<VectorX<TaylorModel10>, 4> jointInputs(const Problem& problem, const BSpline& spline,
                                                  double duration, int interval,
                                                  const Interval& time);

// The offset box (docs/method.md, section 9): the ten interpolation offsets in normalised
// coordinates s in {-1, 0, 1}^3 (the centre, each axis' ends, the faces' corners s_i = s_j = 1);
// a quantity's models at those offsets, `q` in that order, lifted exactly into a model in (t, s)
// on `box` (time, then s in [-1, 1]^3); and the rigorous range of such a lifted model from its
// tensor Bernstein coefficients of degrees (10, 2, 2, 2) (the certificate's bound, before it is
// met with the model's own bound).
const std::array<std::array<int, 3>, 10>& offsetNodes();
TaylorModelN<10, 4> liftOffsetQuadratic(const std::array<const TaylorModel10*, 10>& q,
                                        const BoxDomain<4>& box);
Interval offsetQuadraticBound(const TaylorModelN<10, 4>& lifted);

}  // namespace sipline::sip::testing
