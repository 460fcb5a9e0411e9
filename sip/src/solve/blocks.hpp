// The optimiser's residual blocks (private to sip; the formulation is in alm.hpp):
//  - one per evaluation interval (interval_block.cpp): every continuous row's Bernstein
//    coefficients b_i give the inequalities
//        scale (b_i + sup R - hi) <= 0   and   scale (lo - inf R - b_i) <= 0,
//    R the row's rigorous remainder on the interval (held constant during an inner solve, see
//    Tightening). The row's polynomial is its degree-N interpolant at the N + 1 Chebyshev nodes
//    of the interval: the row values at the nodes (plain Jets through the same templated
//    dynamics) times fixed matrices give its power, Bernstein and objective coefficients. The
//    objective's least-squares residuals: for each objective joint with integrand factor
//    e(s) = sum_k c_k s^k on the interval, |r|^2 / 2 = w * int e(t)^2 dt exactly,
//    r = sqrt(2 w T hw) L^T c with G = L L^T the Gram matrix of 1, s, .., s^N on [-1, 1] and
//    hw the interval's half-width in u;
//  - one per group of instant rows (instant_block.cpp): scaled ranges |e(alpha T) - target| <=
//    tolerance less twice the solver's constraint tolerance, two inequalities per row;
//  - the grid method's blocks (grid_block.cpp): every continuous row at one instant;
//  - one per column window of the derivative splines (derivative_limit_block.cpp): velocity
//    |Q_ji| / T <= vmax_j and acceleration |A_ji| / T^2 <= amax_j on the derivative control
//    points (convex hull), with analytic Jacobians.
// Jacobians: forward mode with ceres::Jet (chunks of kJetChunk directions per pass,
// block_common.hpp), or for the interval blocks the analytic dynamics derivatives
// (analytic_blocks.hpp; ResidualOptions::jacobian); no finite differences. The certificate is
// always the rigorous Taylor model's, never these polynomials.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "sipline/sip/problem.hpp"
#include "sipline/sip/taylor_orders.hpp"
#include "sipline/taylor.hpp"
#include "solve/alm.hpp"

namespace sipline::sip::detail {

// Shared by the blocks of one solve and refreshed by plan() before each outer iteration: the
// remainder enclosures per interval and row (including the Bernstein conversion error), the
// relative safety margin on the limits, and the objective's scale (1 / objectiveReference()).
struct Tightening {
  std::vector<std::vector<Interval>> remainder;  // [interval][row]; empty: none
  double safety = 0.0;                           // fraction of |limit| kept free
  double objective_scale = 1.0;                  // multiplies the objective (0: feasibility only)
};

struct ResidualOptions {
  int taylor_order =
      kDefaultTaylorOrder;  // degree of the rows' interpolants (one of the built Taylor orders)
  // Jets (the reference), analytic (analytic_blocks.hpp), or analytic where supported.
  JacobianMode jacobian = JacobianMode::jet;
};

// `tightening` may be null: no remainder, no safety margin, objective scale 1. The block's
// Jacobian comes from Jets or from the analytic derivatives as `options.jacobian` says
// (analytic: std::invalid_argument when the interval has a row without one).
std::shared_ptr<ResidualBlock> makeIntervalResidual(const Problem& problem, int interval,
                                                    const ResidualOptions& options,
                                                    std::shared_ptr<const Tightening> tightening);
// constraint_tolerance: the solver's (scaled) AlmOptions::constraint_tolerance, kept inside each
// row's certified tolerance.
std::vector<std::shared_ptr<ResidualBlock>> makeInstantResiduals(const Problem& problem,
                                                                 double constraint_tolerance);
// The classical method: every continuous row at M instants t_k = k T / (M - 1) (scaled
// inequalities), objective by the trapezoid rule on the same instants. Jacobians from Jets, or
// analytic (analytic_blocks.hpp; automatic: at the instants where analyticGridSupport allows it)
// as `jacobian` says: the same rows and values either way.
std::vector<std::shared_ptr<ResidualBlock>> makeGridResiduals(
    const Problem& problem, int points, std::shared_ptr<const Tightening> tightening,
    JacobianMode jacobian = JacobianMode::jet);
// Each run of consecutive blocks on the same parameter blocks (a grid's instants in one knot
// span) as one block, their rows in order (labels and kinds theirs): the same rows, values and
// Jacobians, which the optimiser then compresses as one (AlmOptions::compress_blocks: the Gram
// matrix of the run's active rows instead of every row of every instant in Ceres' products).
std::vector<std::shared_ptr<ResidualBlock>> concatenateRuns(
    const Problem& problem, std::vector<std::shared_ptr<ResidualBlock>> blocks);
// The limits are shrunk by the fraction `safety` (so a point within the optimiser's tolerance
// still certifies).
std::vector<std::shared_ptr<ResidualBlock>> makeDerivativeLimitResiduals(const Problem& problem,
                                                                         double safety = 0.0);

// objective.track (problem.hpp, TrackTerm): one block per row of the Gram factor U, on the
// columns of its band; none without objective.track.
std::vector<std::shared_ptr<ResidualBlock>> makeTrackResiduals(const Problem& problem);

// Row labels of a block made above (for reporting the worst constraints).
std::string describeRow(const ResidualBlock& block, int row);

}  // namespace sipline::sip::detail
