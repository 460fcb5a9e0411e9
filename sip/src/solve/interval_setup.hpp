// What the two interval residual blocks share (private to sip; blocks.hpp): the node table, the
// fixed interval maps and the row layout of one evaluation interval, built once per block. The
// Jet block (interval_block.cpp) and the block with analytic Jacobians
// (analytic_interval_block.cpp) differ only in how they differentiate the node values.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sipline/sip/problem.hpp"
#include "solve/alm.hpp"
#include "solve/blocks.hpp"

namespace sipline::sip::detail {

// One inequality of an interval block: Bernstein coefficient `index` of continuous row `row`,
// side +1 (b + sup R <= hi) or -1 (lo <= b + inf R).
struct IntervalEntry {
  int row, index, side;
};

// The limits of a row as the optimiser sees them on one interval: [lo, hi] moved inward by the
// safety fraction of max(|limit|, 1 / scale), and the row's remainder [rl, rh] (0 without one).
struct TightenedLimits {
  double lo, hi, rl, rh;
};

struct IntervalSetup {
  // Degree `degree` (the Taylor order N): N + 1 Chebyshev nodes s_k = cos((2k+1) pi / (2N+2)).
  IntervalSetup(const Problem& p, int interval, int degree);

  int interval = 0;
  int degree = 0;
  int first = 0;        // first control-point column of the interval's span
  double half_u = 0.5;  // half-width of the interval in u
  // basis[d](node, i): d-th u-derivative of basis function first + i at the node.
  std::array<Eigen::MatrixXd, 4> basis;
  Eigen::MatrixXd bern;           // (N+1) x (N+1): node values -> Bernstein coefficients
  Eigen::MatrixXd objective_map;  // (N+1) x (N+1): node values -> L^T c
  // Per continuous row and Bernstein coefficient, hi side then lo side (finite ones).
  std::vector<IntervalEntry> entries;
  int num_objective = 0;  // objective factors (Problem::numObjectiveFactors) x (N + 1)

  int numRows() const { return static_cast<int>(entries.size()) + num_objective; }
  RowKind kind(int row) const {
    return row < static_cast<int>(entries.size()) ? RowKind::inequality : RowKind::objective;
  }
  // "torque[RLEG_JOINT3] <= hi (Bernstein 4) on interval 2", "objective on interval 2".
  std::string label(const Problem& p, int row) const;
  TightenedLimits limits(const Problem& p, int row, const Tightening* tight) const;
  // sqrt(2 w scale h_u): the objective residuals are this times sqrt(T) L^T c.
  double objectiveFactor(const Problem& p, const Tightening* tight) const;
};

}  // namespace sipline::sip::detail
