// Whole plans, one run each (issue 14's figures, docs/reproduction.md "Planning time"): a
// problem planned and certified with each Jacobian path, each Ceres linear solver, and the
// scaling study (the kick with more control points, other models, 1 vs 2 threads). Each row:
// status, iterations, cost, wall and process CPU time, where the optimiser's time went (Ceres'
// residual + Jacobian evaluation, linear solves, the rest: remainders, multiplier updates) and
// one inner iteration's cost; the Jacobian of all interval rows w.r.t. X at the plan's start
// point (median of 5) and one evaluation of all rows (order 10 rigorous, median of 5).
//
// Usage: sip_plan_bench STUDY [PROBLEM.yaml ...]
//   STUDY: jacobians (kick order 10 rigorous and order 5 none, analytic vs Jets),
//          solvers (the kick with each linear solver),
//          compress (the given problems, order 10 rigorous and order 5 none: each block handed to
//          Ceres as it is or compressed to its triangular factor, AlmOptions::compress_blocks,
//          and the line search's cubic or bisection steps, AlmOptions::line_search),
//          scaling (the given problems, default the kick, with 14, 24 and 44 control points,
//          1 and 2 threads), or one (the given problems as they are, 2 threads).
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include <sipline/sip.hpp>

#include "block_timing.hpp"

using namespace sipline;
using namespace sipline::sip;
using sipline::sip::bench::cpuSeconds;
using sipline::sip::bench::median;
using sipline::sip::bench::timeBlockJacobians;

namespace {

double peakRssMb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;
}

// The Jacobian of every interval block w.r.t. X at x (median of `repeats`), one thread.
double timeJacobian(const Problem& p, const Eigen::VectorXd& x, int order, JacobianMode mode,
                    int repeats = 5, int threads = 1) {
  std::vector<testing::IntervalBlock> blocks;
  for (int i = 0; i < p.numIntervals(); ++i) blocks.emplace_back(p, i, order, mode);
  return timeBlockJacobians(p, x, blocks, repeats, threads);
}

double timeEvaluate(const Problem& p, const Eigen::VectorXd& x, int order, int threads) {
  EvaluateOptions o;
  o.taylor_order = order;
  o.threads = threads;
  std::vector<double> t;
  evaluate(p, x, o);
  for (int r = 0; r < 5; ++r) t.push_back(evaluate(p, x, o).seconds);
  return median(t);
}

void header() {
  std::printf(
      "| problem | configuration | status | outer / inner | cost | wall [s] | CPU [s] | "
      "eval [s] | linear [s] | rest [s] | per inner it. [ms] | cert. [s] | Jacobian of all "
      "rows [ms] | evaluation [ms] | peak RSS [MB] |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  std::fflush(stdout);
}

void row(const std::string& name, const std::string& config, const Problem& p, PlanOptions o) {
  o.alm.progress = AlmOptions::Progress::quiet;
  const double jac = timeJacobian(p, p.initialGuess(), o.taylor_order, o.jacobian);
  const double ev = timeEvaluate(p, p.initialGuess(), 10, o.alm.threads);
  const double cpu0 = cpuSeconds();
  const PlanResult r = plan(p, o);
  const double cpu = cpuSeconds() - cpu0;
  double eval = 0.0, linear = 0.0;
  for (const AlmIteration& it : r.alm.history) {
    eval += it.evaluation_seconds;
    linear += it.linear_solver_seconds;
  }
  const double rest = r.alm.seconds - eval - linear;
  const int inner = std::max(1, r.alm.total_inner_iterations);
  std::printf(
      "| %s | %s | %s | %d / %d | %.4f | %.2f | %.2f | %.2f | %.2f | %.2f | %.1f | %.3f | %.2f | "
      "%.3f | %.0f |\n",
      name.c_str(), config.c_str(), toString(r.status), r.alm.outer_iterations,
      r.alm.total_inner_iterations, r.objective, r.seconds, cpu, eval, linear, rest,
      1e3 * (eval + linear) / inner, r.certificate.seconds, 1e3 * jac, 1e3 * ev, peakRssMb());
  std::fflush(stdout);
}

std::string base(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// The study "jacobians": order 10 rigorous and order 5 none, analytic vs Jets.
void jacobiansStudy(const std::string& path, const Problem& p, const PlanOptions& o) {
  for (int order : {10, 5}) {
    PlanOptions oo = o;
    oo.taylor_order = order;
    oo.tighten_by_remainder = order == 10;
    for (JacobianMode m : {JacobianMode::automatic, JacobianMode::jet}) {
      oo.jacobian = m;
      row(base(path),
          "order " + std::to_string(order) + (order == 10 ? " rigorous" : " none") + ", Jacobian " +
              toString(m),
          p, oo);
    }
  }
}

// The study "solvers": each Ceres linear solver.
void solversStudy(const std::string& path, const Problem& p, const PlanOptions& o) {
  for (LinearSolver s :
       {LinearSolver::sparse_normal_cholesky, LinearSolver::sparse_normal_cholesky_eigen,
        LinearSolver::dense_normal_cholesky, LinearSolver::dense_qr, LinearSolver::cgnr}) {
    PlanOptions oo = o;
    oo.alm.linear_solver = s;
    row(base(path), toString(s), p, oo);
  }
}

// The study "compress": blocks as they are or compressed, the line search's cubic or bisection
// steps, at order 10 rigorous and order 5 none.
void compressStudy(const std::string& path, const Problem& p, const PlanOptions& o) {
  struct Config {
    bool compress;
    LineSearch line_search;
    const char* name;
  };
  for (int order : {10, 5}) {
    for (const Config& c : {Config{false, LineSearch::cubic, "blocks as they are, cubic"},
                            Config{true, LineSearch::cubic, "blocks compressed, cubic"},
                            Config{true, LineSearch::bisection, "blocks compressed, bisection"}}) {
      PlanOptions oo = o;
      oo.taylor_order = order;
      oo.tighten_by_remainder = order == 10;
      oo.alm.compress_blocks = c.compress;
      oo.alm.line_search = c.line_search;
      row(base(path),
          "order " + std::to_string(order) + (order == 10 ? " rigorous, " : " none, ") + c.name, p,
          oo);
    }
  }
}

// The study "scaling": 14, 24 and 44 control points, 1 and 2 threads.
void scalingStudy(const std::string& path, const ProblemSpec& spec) {
  for (int cps : {14, 24, 44}) {
    ProblemSpec s = spec;
    s.spline.control_points = cps;
    s.spline.knots.clear();
    const Problem q(s);
    for (int threads : {1, 2}) {
      PlanOptions oo = s.plan;
      oo.alm.threads = threads;
      oo.certification.threads = threads;
      row(base(path),
          std::to_string(cps) + " control points, " + std::to_string(q.numIntervals()) +
              " intervals, " + std::to_string(threads) + " thread" + (threads > 1 ? "s" : ""),
          q, oo);
    }
  }
}

// The study "jacobian": one Jacobian of all interval rows, analytic and Jets.
void jacobianStudy(const std::string& path, const Problem& p) {
  for (int order : {10, 5}) {
    for (JacobianMode m : {JacobianMode::automatic, JacobianMode::jet}) {
      for (int threads : {1, 2}) {
        std::printf(
            "| %s | Jacobian of all rows, order %d, %s, %d thread%s, median of 21 | %.2f ms "
            "|\n",
            base(path).c_str(), order, toString(m), threads, threads > 1 ? "s" : "",
            1e3 * timeJacobian(p, p.initialGuess(), order, m, 21, threads));
      }
    }
  }
}

// One problem's rows of `study`; false for an unknown study.
bool runStudy(const std::string& study, const std::string& path) {
  const ProblemSpec spec = loadProblem(path);
  const Problem p(spec);
  PlanOptions o = spec.plan;
  o.alm.threads = 2;
  if (study == "jacobians") {
    jacobiansStudy(path, p, o);
  } else if (study == "solvers") {
    solversStudy(path, p, o);
  } else if (study == "compress") {
    compressStudy(path, p, o);
  } else if (study == "scaling") {
    scalingStudy(path, spec);
  } else if (study == "jacobian") {
    jacobianStudy(path, p);
  } else if (study == "one") {
    row(base(path), "as in the file, 2 threads", p, o);
  } else {
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr,
                 "usage: sip_plan_bench jacobians|jacobian|solvers|compress|scaling|one "
                 "[PROBLEM.yaml ...]\n");
    return 2;
  }
  const std::string study = argv[1];
  std::vector<std::string> paths(argv + 2, argv + argc);
  if (paths.empty()) paths.push_back("examples/kick.yaml");
  std::printf("%s: one run each; evaluation: all rows, order 10 rigorous; Jacobian: one thread\n",
              study.c_str());
  if (study == "jacobian") {
    std::printf("| problem | configuration | time |\n|---|---|---|\n");
  } else {
    header();
  }
  for (const std::string& path : paths) {
    if (!runStudy(study, path)) {
      std::fprintf(stderr, "unknown study '%s'\n", study.c_str());
      return 2;
    }
  }
  return 0;
}
