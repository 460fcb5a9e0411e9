// One evaluation of every constraint of a problem at a decision vector, three ways:
//   taylor    per interval, the dynamics on TaylorModel<N, M> inputs (exact span polynomials
//             of q, q', q'', q'''), each row bounded by its Bernstein coefficients (+ remainder);
//             with remainder `rigorous` the enclosures are proofs, with `none` the polynomial only
//             (the paper's fast mode);
//   grid      classical sampling at M instants in double (no guarantee between samples);
//   interval  natural interval extension: the dynamics in Interval arithmetic on 2^depth time
//             boxes per interval (inputs enclosed rigorously), the older guaranteed method.
// Intervals are independent: they run on `threads` threads with results identical to serial.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "sipline/sip/problem.hpp"
#include "sipline/taylor.hpp"

namespace sipline::sip {

struct EvaluateOptions {
  EvaluationMethod method = EvaluationMethod::taylor;
  int order = 10;  // 5 or 10
  Remainder remainder = Remainder::rigorous;
  int grid_points = 100;
  int interval_depth = 4;
  int bernstein_depth = 0;
  int threads = 1;  // 0: all cores
};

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
};

Evaluation evaluate(const Problem& problem, const Eigen::VectorXd& x, const EvaluateOptions& options);

// Remainder enclosures of every row on every interval, for the optimiser's tightening: the
// rigorous order-N model's remainder plus its Bernstein conversion error ([interval][row]).
std::vector<std::vector<Interval>> rowRemainders(const Problem& problem, const Eigen::VectorXd& x,
                                                 int order, int threads);

// One row's Taylor model on every interval (for figures): time box, normalisation, coefficients
// in s, remainder and Bernstein enclosure; plus the row's sampled extrema (dense double samples).
struct RowModel {
  double t0 = 0.0, t1 = 0.0, center = 0.0, half_width = 0.0;
  std::vector<double> coefficients;
  Interval remainder, enclosure;
  double sampled_min = 0.0, sampled_max = 0.0;
};
std::vector<RowModel> rowModels(const Problem& problem, const Eigen::VectorXd& x, int row, int order,
                                Remainder remainder, int samples_per_interval = 200);

// The objective integral at x in double (order-N polynomial part), for reporting.
double objectiveValue(const Problem& problem, const Eigen::VectorXd& x, int order);

// Runs f(i) for i in [0, count) on `threads` threads (0: hardware concurrency).
void parallelFor(int count, int threads, const std::function<void(int)>& f);

// Joint trajectories at time t in double: q, q', q'', q''' (numJoints each).
void jointState(const Problem& problem, const BSpline& spline, double duration, double t,
                VectorX<double>* q, VectorX<double>* v, VectorX<double>* a, VectorX<double>* jerk);

}  // namespace sipline::sip
