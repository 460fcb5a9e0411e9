// The paper's Table I, side by side: one evaluation of all constraints of a problem (default
// examples/kick.yaml: 30 DoF, 10 intervals), values only, for Taylor-model orders 5 / 10 x
// remainder none / rigorous, the 100-instant grid, the interval method; and the Jacobian of the
// optimiser's constraint values w.r.t. X (Jets through the templated dynamics).
// Usage: sip_table1 [PROBLEM.yaml] [repeats] [threads]   (medians over `repeats` runs)
// The cost of collision rows: run it on examples/kick.yaml and examples/kick_selfcollide.yaml
// (the same kick with 37 self-collision rows).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <sipline/sip.hpp>

#include "block_timing.hpp"

using namespace sipline;
using namespace sipline::sip;
using sipline::sip::bench::median;
using sipline::sip::bench::timeBlockJacobians;

namespace {

// A small motion near the initial guess: interior columns perturbed (deterministic).
Eigen::VectorXd motion(const Problem& p) {
  Eigen::VectorXd x = p.initialGuess();
  std::mt19937 g(7);
  std::uniform_real_distribution<double> d(-0.05, 0.05);
  for (int b = 0; b < p.durationBlock(); ++b) {
    for (int k = 0; k < p.blockSizes()[b]; ++k) x[p.blockOffset(b) + k] += d(g);
  }
  return x.cwiseMax(p.lowerBounds()).cwiseMin(p.upperBounds());
}

double timeEvaluate(const Problem& p, const Eigen::VectorXd& x, EvaluateOptions o, int repeats) {
  std::vector<double> t;
  evaluate(p, x, o);  // warm-up (workspaces, caches)
  for (int r = 0; r < repeats; ++r) t.push_back(evaluate(p, x, o).seconds);
  return median(t);
}

// analytic: the block of analytic_blocks.hpp (what plan uses by default) instead of the Jet one.
double timeJacobian(const Problem& p, const Eigen::VectorXd& x, int order, int repeats,
                    bool analytic = false) {
  std::vector<testing::IntervalBlock> blocks;
  for (int i = 0; i < p.numIntervals(); ++i)
    blocks.emplace_back(p, i, order, analytic ? JacobianMode::analytic : JacobianMode::jet);
  return timeBlockJacobians(p, x, blocks, repeats);
}

// The four Taylor configurations (order 5 / 10 x remainder none / rigorous) beside the paper's
// times, then the grid's.
void printTaylorRows(const Problem& p, const Eigen::VectorXd& x, double grid, int repeats,
                     int threads) {
  const double paper[2][2] = {{310, 530}, {560, 980}};
  for (int oi = 0; oi < 2; ++oi) {
    for (int ri = 0; ri < 2; ++ri) {
      EvaluateOptions o;
      o.taylor_order = oi == 0 ? 5 : 10;
      o.remainder = ri == 0 ? RemainderMode::none : RemainderMode::rigorous;
      o.threads = threads;
      const double t = timeEvaluate(p, x, o, repeats);
      char name[64];
      std::snprintf(name, sizeof name, "taylor order %d, remainder %s", o.taylor_order,
                    ri == 0 ? "none" : "rigorous");
      std::printf("%-34s %12.0f %12.3f %11.1fx\n", name, paper[oi][ri], 1e3 * t, t / grid);
    }
  }
  std::printf("%-34s %12s %12.3f %11.1fx\n", "grid, 100 instants (no guarantee)", "-", 1e3 * grid,
              1.0);
}

// The interval method at increasing bisection depth, until it proves as many (row, interval)
// pairs within their bounds as the order-10 rigorous Taylor models do.
void printIntervalRows(const Problem& p, const Eigen::VectorXd& x, double grid, int repeats,
                       int threads) {
  const auto proven = [&](const Evaluation& ev) {
    int count = 0;
    for (const auto& enc : ev.enclosures) {
      for (std::size_t r = 0; r < enc.size(); ++r) {
        if (enc[r].lower() >= p.rows()[r].lo && enc[r].upper() <= p.rows()[r].hi) ++count;
      }
    }
    return count;
  };
  EvaluateOptions tr;
  tr.threads = threads;
  const int pairs = p.numIntervals() * static_cast<int>(p.rows().size());
  const int taylor_proven = proven(evaluate(p, x, tr));
  std::printf("%-34s %12s %12s %12s   proves %d of %d (row, interval) pairs\n",
              "taylor order 10, rigorous", "", "", "", taylor_proven, pairs);
  for (int depth = 0; depth <= 10; depth += 2) {
    EvaluateOptions o;
    o.method = EvaluationMethod::interval;
    o.interval_depth = depth;
    o.threads = threads;
    const double t = timeEvaluate(p, x, o, std::max(1, repeats / 2));
    const int n = proven(evaluate(p, x, o));
    char name[64];
    std::snprintf(name, sizeof name, "interval, bisection depth %d", depth);
    std::printf("%-34s %12s %12.3f %11.1fx   proves %d of %d\n", name, "-", 1e3 * t, t / grid, n,
                pairs);
    if (n >= taylor_proven) break;
  }
}

// The optimiser's Jacobian per order: Jets, then the analytic block where the problem has one.
void printJacobianRows(const Problem& p, const Eigen::VectorXd& x, double grid, int repeats) {
  for (int order : {5, 10}) {
    const double t = timeJacobian(p, x, order, std::max(1, repeats / 2));
    char name[64];
    std::snprintf(name, sizeof name, "Jacobian dvalues/dX, order %d", order);
    std::printf("%-34s %12s %12.3f %11.1fx\n", name, "-", 1e3 * t, t / grid);
    std::snprintf(name, sizeof name, "  analytic, order %d", order);
    try {
      const double ta = timeJacobian(p, x, order, std::max(1, repeats / 2), true);
      std::printf("%-34s %12s %12.3f %11.1fx   %.1fx faster\n", name, "-", 1e3 * ta, ta / grid,
                  t / ta);
    } catch (const std::invalid_argument& e) {  // no analytic Jacobian (an extra contact in phase)
      std::printf("%-34s %12s %12s %12s   none: %s\n", name, "-", "-", "-", e.what());
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : "examples/kick.yaml";
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 7;
  const int threads = argc > 3 ? std::atoi(argv[3]) : 1;
  const Problem p = Problem::load(path);
  const Eigen::VectorXd x = motion(p);
  std::printf(
      "Table I — one evaluation of all constraints: %s, %d joints, %d intervals, %zu continuous "
      "rows, %d threads, median of %d\n",
      path.c_str(), p.numJoints(), p.numIntervals(), p.rows().size(), threads, repeats);
  EvaluateOptions g;
  g.method = EvaluationMethod::grid;
  g.grid_points = 100;
  g.threads = threads;
  const double grid = timeEvaluate(p, x, g, repeats);
  std::printf("%-34s %12s %12s %12s\n", "configuration", "paper [ms]", "sipline [ms]",
              "vs grid100");
  printTaylorRows(p, x, grid, repeats, threads);
  printIntervalRows(p, x, grid, repeats, threads);
  printJacobianRows(p, x, grid, repeats);
  return 0;
}
