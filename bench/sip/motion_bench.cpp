// The cost of certifying a motion planned elsewhere (issue 32's target: a 30-DoF, 100-knot
// cubic-Hermite kick motion certified in <= 50 ms): the kick of examples/kick.yaml as knots (q, q'
// of a smooth feasible motion at K instants), joined by cubic Hermite pieces, converted
// (fitMotion: the B-spline and its representation-error bound) and certified (every row of the
// kick on every piece). Prints the medians over the repetitions, per thread count: wall time and
// the process's CPU time (user + system, the cost on an idle core with one thread).
//
// Usage: sip_motion_bench [PROBLEM.yaml] [--knots K] [--repeat R] [--solution SOLUTION.json]
//   PROBLEM defaults to examples/kick.yaml, K to 100, R to 21. The motion: SOLUTION's (a planned
//   kick) when given, else the start posture plus one smooth bump of the kicking leg, the left
//   arm and the head that peaks at T / 2 (the certify tests' feasible kick), T = 1.6 s.
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <string>
#include <vector>

#include <sipline/sip.hpp>

using namespace sipline;
using namespace sipline::sip;

namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// User + system CPU time of the process [s]: on a loaded machine closer to an idle core's wall
// time than the wall clock (one thread).
double cpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Columns 3 .. m - 4 of the start posture, each joint moved by amplitude sin(pi (c - 2)/(m - 5)).
Eigen::VectorXd bumpKick(const Problem& p) {
  Eigen::MatrixXd cp = p.controlPoints(p.initialGuess());
  const int m = p.numControlPoints();
  const std::pair<const char*, double> amp[] = {{"LLEG_JOINT2", -0.2},
                                                {"LLEG_JOINT3", 0.4},
                                                {"LLEG_JOINT4", -0.2},
                                                {"LARM_JOINT0", -0.3},
                                                {"HEAD_JOINT0", 0.2}};
  for (const auto& [name, a] : amp) {
    const int j = p.model().jointIndex(name);
    for (int c = 3; c <= m - 4; ++c) cp(j, c) += a * std::sin(std::numbers::pi * (c - 2) / (m - 5));
  }
  return p.decisionVector(cp, 1.6);
}

}  // namespace

int main(int argc, char** argv) {
  std::string problem_path = "examples/kick.yaml", solution;
  int knots = 100, repeat = 21;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--knots") && i + 1 < argc) {
      knots = std::atoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--repeat") && i + 1 < argc) {
      repeat = std::atoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--solution") && i + 1 < argc) {
      solution = argv[++i];
    } else {
      problem_path = argv[i];
    }
  }
  try {
    const Problem problem = Problem::load(problem_path);
    Eigen::VectorXd x;
    if (solution.empty()) {
      x = bumpKick(problem);
    } else {
      const SolutionFile s = readSolution(solution);
      x = decisionVectorOf(problem, s, solution);
    }
    const BSpline spline = problem.spline(x);
    const double T = problem.duration(x);
    MotionKnots k;
    k.source = "<bench>";
    k.joints = problem.model().jointNames();
    const int n = problem.numJoints();
    k.q.resize(n, knots);
    k.v.resize(n, knots);
    for (int i = 0; i < knots; ++i) {
      const double t = i == knots - 1 ? T : T * i / (knots - 1);
      k.t.push_back(t);
      k.q.col(i) = spline.evaluateAtTime(t, T, 0);
      k.v.col(i) = spline.evaluateAtTime(t, T, 1);
    }
    k.q.col(0) = problem.startPosture();
    const MotionPieces pieces = interpolate(k, Interpolation::cubic_hermite);
    std::printf("%s: %d joints, %d knots (cubic Hermite), T = %.3f s, %zu rows\n",
                problem_path.c_str(), n, knots, T, problem.rows().size());
    std::vector<double> fit_times;
    std::optional<MotionFit> fit;
    for (int r = 0; r < repeat; ++r) {
      const double t0 = now();
      fit.emplace(fitMotion(problem, pieces));
      fit_times.push_back(now() - t0);
    }
    std::printf("fitMotion (B-spline + representation-error bound): median %.2f ms over %d\n",
                1e3 * median(fit_times), repeat);
    for (const auto& [threads, fast] : {std::pair{1, false}, {2, false}, {1, true}}) {
      CertifyOptions options = fit->problem.spec().certify;
      options.threads = threads;
      if (fast) options.elementary = ElementaryBackend::libm_4ulp;
      std::vector<double> times, cpu;
      Certificate c;
      for (int r = 0; r < repeat; ++r) {
        const double t0 = now(), c0 = cpuSeconds();
        c = certify(fit->problem, fit->x, options);
        times.push_back(now() - t0);
        cpu.push_back(cpuSeconds() - c0);
      }
      std::printf("certify, %d thread(s): median %.2f ms wall, %.2f ms CPU over %d (%s)\n", threads,
                  1e3 * median(times), 1e3 * median(cpu), repeat, certificateSummary(c).c_str());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sip_motion_bench: %s\n", e.what());
    return 4;
  }
  return 0;
}
