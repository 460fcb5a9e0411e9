// The optimiser's residual blocks (see alm.hpp for the formulation):
//  - one per evaluation interval: every continuous row's Bernstein coefficients b_i (from the
//    order-N Series of the row's expression) give the inequalities
//        scale (b_i + sup R - hi) <= 0   and   scale (lo - inf R - b_i) <= 0,
//    R the row's rigorous remainder on the interval (held constant during an inner solve, see
//    Tightening), and the objective's least-squares residuals: for each objective joint with
//    integrand factor e(s) = sum_k c_k s^k on the interval, |r|^2 / 2 = w * int e(t)^2 dt exactly,
//    r = sqrt(2 w T hw) L^T c with G = L L^T the Gram matrix of 1, s, .., s^N on [-1, 1] and
//    hw the interval's half-width in u;
//  - one per group of instant rows: scaled equalities (e(alpha T) - target) / tolerance = 0;
//  - one per column window of the derivative splines: velocity |Q_ji| / T <= vmax_j and
//    acceleration |A_ji| / T^2 <= amax_j on the derivative control points (convex hull).
// Jacobians: forward mode with ceres::Jet coefficients through the same templated dynamics
// (chunks of kJetChunk directions per pass); no finite differences.
#pragma once

#include <memory>
#include <vector>

#include "sipline/sip/alm.hpp"
#include "sipline/sip/problem.hpp"
#include "sipline/taylor.hpp"

namespace sipline::sip {

inline constexpr int kJetChunk = 32;

// Remainder enclosures per interval and row (including the Bernstein conversion error), plus a
// relative safety margin on the limits; refreshed by the solver before each outer iteration.
// Also carries the objective's scale (plan() sets 1 / objectiveReference()), shared by the
// blocks of one solve.
struct Tightening {
  std::vector<std::vector<Interval>> remainder;  // [interval][row]; empty: none
  double safety = 0.0;                           // fraction of |limit| kept free
  double objective_scale = 1.0;                  // multiplies the objective (0: feasibility only)
};

struct ResidualOptions {
  int order = 10;               // 5 or 10
  double objective_scale = 1.0;  // multiplies the objective (normalisation)
};

std::shared_ptr<ResidualBlock> makeIntervalResidual(const Problem& problem, int interval,
                                                    const ResidualOptions& options,
                                                    std::shared_ptr<const Tightening> tightening);
std::vector<std::shared_ptr<ResidualBlock>> makeInstantResiduals(const Problem& problem);
// The classical method: every continuous row at M instants t_k = k T / (M - 1) (scaled
// inequalities), objective by the trapezoid rule on the same instants.
std::vector<std::shared_ptr<ResidualBlock>> makeGridResiduals(const Problem& problem, int points,
                                                              std::shared_ptr<const Tightening> state);
// The limits are shrunk by the fraction `safety` (so a point within the optimiser's tolerance
// still certifies).
std::vector<std::shared_ptr<ResidualBlock>> makeDerivativeLimitResiduals(const Problem& problem, double safety = 0.0);

// Row labels of a block made above (for reporting the worst constraints).
std::string describeRow(const ResidualBlock& block, int row);

}  // namespace sipline::sip
