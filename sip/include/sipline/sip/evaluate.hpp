// One evaluation of every constraint of a problem at a decision vector, three ways:
//   taylor    per interval, the dynamics on TaylorModel<N, M> inputs (exact span polynomials
//             of q, q', q'', q'''), each row bounded by its Bernstein coefficients (+ remainder);
//             with remainder `rigorous` the enclosures are proofs, with `truncation` they ignore
//             rounding, with `none` they are the polynomial only (the paper's fast mode);
//   grid      classical sampling at M instants in double (no guarantee between samples);
//   interval  natural interval extension: the dynamics in Interval arithmetic on 2^depth time
//             boxes per interval (inputs enclosed rigorously), the older guaranteed method.
// Intervals are independent: they run on `threads` threads with results identical to serial.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "sipline/sip/options.hpp"
#include "sipline/sip/problem.hpp"
#include "sipline/sip/taylor_orders.hpp"
#include "sipline/taylor.hpp"

namespace sipline::sip {

struct Evaluation {
  // [interval][row]: enclosure of the row's expression over the interval (grid: hull of the
  // samples that fall in it; an interval without samples gets the whole line, which the worst
  // margins leave out: the grid method knows nothing there).
  std::vector<std::vector<Interval>> enclosures;
  // Per row: min over intervals of min(hi - upper, lower - lo) (row units; < 0 violated).
  std::vector<double> worst_margin;
  // Per instant row: value e(alpha T) (double) and |e - target| - tolerance.
  std::vector<double> instant_values, instant_margin;
  double objective = 0.0;  // integral of the objective integrand (polynomial part)
  double seconds = 0.0;    // wall time of the evaluation proper
  // What could not be evaluated, one line each, naming the interval (taylor, interval: the
  // dynamics met NaN there, an overflowing motion) or the row and instant (grid: a sample that is
  // not finite). Those enclosures are the whole line, their margins -inf, the objective NaN.
  std::vector<std::string> notes;
};

Evaluation evaluate(const Problem& problem, const Eigen::VectorXd& x,
                    const EvaluateOptions& options);

// One row's Taylor model on every interval (for figures): time box, normalisation, coefficients
// in s, remainder and Bernstein enclosure; plus the row's sampled extrema (dense double samples).
// An interval where the dynamics meet NaN (an overflowing motion) is std::invalid_argument naming
// the row and the interval.
struct RowModel {
  double t0 = 0.0, t1 = 0.0, center = 0.0, half_width = 0.0;
  std::vector<double> coefficients;
  Interval remainder, enclosure;
  double sampled_min = 0.0, sampled_max = 0.0;
};
std::vector<RowModel> rowModels(const Problem& problem, const Eigen::VectorXd& x, int row,
                                int taylor_order, RemainderMode remainder,
                                int samples_per_interval = 200);

// The data of the paper's Figs. 1 and 2 for one row: its models for every built Taylor order,
// remainder none and rigorous. `row_name` empty: the torque row with the smallest relative
// margin (the first row when there is no torque row). A problem without continuous rows gives
// row = -1 and no models; an unknown name is std::invalid_argument.
struct FigureModels {
  int row = -1;
  struct Set {
    int taylor_order = kDefaultTaylorOrder;
    RemainderMode remainder = RemainderMode::rigorous;
    std::vector<RowModel> intervals;
  };
  std::vector<Set> sets;
};
FigureModels figureModels(const Problem& problem, const Eigen::VectorXd& x,
                          const std::string& row_name);

// The motion sampled in double at `samples` evenly spaced instants (at least 2): the columns of
// trajectory.csv — t, q:J, qd:J, qdd:J, tau:J per joint J, then tau:M per mimic joint M (its own
// torque), the ground wrench at the sole frame in sole axes (Fx, Fy, Fz, Mx, My, Mz), the ZMP
// (zmp_x, zmp_y; 0 when Fz = 0), every frame's origin in the root frame (x:F, y:F, z:F) and every
// held-pose row's error (err:ROW).
struct MotionSamples {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> values;  // [sample][column]
};
MotionSamples sampleMotion(const Problem& problem, const Eigen::VectorXd& x, int samples);

// The objective integral at x in double (order-N polynomial part), for reporting.
double objectiveValue(const Problem& problem, const Eigen::VectorXd& x, int taylor_order);

}  // namespace sipline::sip
