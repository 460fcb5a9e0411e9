// Shared helpers of the sip tests: the test problems under tests/sip/data, hand-made motions,
// and dense double samples of every constraint row (the reference the enclosures must contain).
#pragma once

#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <sipline/sip.hpp>

// The sip layer's private parts that the tests check directly (sip/src is on the test's include
// path): the row expressions, the residual blocks, the parallel loop.
#include "evaluate/remainders.hpp"
#include "rows/expressions.hpp"
#include "rows/span_inputs.hpp"
#include "solve/blocks.hpp"
#include "util/parallel.hpp"

#ifndef SIPLINE_SIP_TEST_DATA
#error "SIPLINE_SIP_TEST_DATA (tests/sip/data) must be defined by the build"
#endif
#ifndef SIPLINE_SIP_TEST_EXAMPLES
#error "SIPLINE_SIP_TEST_EXAMPLES (examples/) must be defined by the build"
#endif

namespace sipline::sip {
using namespace sipline::sip::detail;  // NOLINT(google-build-using-namespace): tests of internals
}  // namespace sipline::sip

namespace sipline::sip::test {

// Sizes only (never assertions) shrink under the sanitizers, which run the suite ~20x slower.
#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kSanitized = true;
#else
inline constexpr bool kSanitized = false;
#endif
#else
inline constexpr bool kSanitized = false;
#endif

// Dense reference instants of the containment tests (the issue asks for 10^4).
inline constexpr int kDenseSamples = kSanitized ? 2000 : 10000;

// The problem file's certification options of `p`, on `threads` threads.
inline CertifyOptions certifyOn(const Problem& p, int threads) {
  CertifyOptions o = p.spec().certify;
  o.threads = threads;
  return o;
}

inline std::string dataPath(const std::string& name) {
  return std::string(SIPLINE_SIP_TEST_DATA) + "/" + name;
}
inline std::string examplePath(const std::string& name) {
  return std::string(SIPLINE_SIP_TEST_EXAMPLES) + "/" + name;
}

// The spec of a data file, to be edited before it is resolved into a Problem.
inline ProblemSpec dataSpec(const std::string& name) { return loadProblem(dataPath(name)); }
inline Problem dataProblem(const std::string& name) { return Problem::load(dataPath(name)); }

// Weight of free interior column c in a bump motion: sin(pi (c - 2) / (m - 5)) for the columns
// 3 .. m - 4 of a problem at rest at both ends (columns 0-2 and m-3..m-1 stay at the start
// posture). With uniform knots the bump is symmetric about T / 2 and peaks there.
inline double bumpWeight(int c, int m) {
  if (c < 3 || c > m - 4) return 0.0;
  return std::sin(std::numbers::pi * (c - 2) / (m - 5));
}

// X of the start posture plus `amplitude[joint] * bumpWeight(c)` on every interior column, for
// duration T: a smooth motion away from the start posture and back, at rest at both ends.
inline Eigen::VectorXd bumpMotion(const Problem& p, const std::map<std::string, double>& amplitude,
                                  double duration) {
  Eigen::MatrixXd cp = p.controlPoints(p.initialGuess());
  const int m = p.numControlPoints();
  for (const auto& [name, a] : amplitude) {
    const int j = p.model().jointIndex(name);
    for (int c = 0; c < m; ++c) cp(j, c) += a * bumpWeight(c, m);
  }
  return p.decisionVector(cp, duration);
}

// A less regular motion: every free column gets a deterministic pseudo-random offset of at most
// `amplitude` per joint (interior columns only, rest kept).
inline Eigen::VectorXd wobbleMotion(const Problem& p, double amplitude, double duration,
                                    unsigned seed) {
  Eigen::MatrixXd cp = p.controlPoints(p.initialGuess());
  const int m = p.numControlPoints();
  unsigned s = seed;
  const auto next = [&] {  // LCG in [-1, 1]
    s = s * 1664525u + 1013904223u;
    return 2.0 * (static_cast<double>(s >> 8) / static_cast<double>(1u << 24)) - 1.0;
  };
  for (int c = 3; c <= m - 4; ++c) {
    for (int j = 0; j < p.numJoints(); ++j) cp(j, c) += amplitude * next();
  }
  return p.decisionVector(cp, duration);
}

// Every continuous row at t, in double (the classical evaluation at one instant; the extra
// contacts in their phase on evaluation interval `interval`, or at t / T when it is -1).
struct Sampler {
  explicit Sampler(const Problem& problem, const Eigen::VectorXd& x)
      : p(problem),
        spline(problem.spline(x)),
        contact_spline(contactSplineOf(problem, x)),
        duration(problem.duration(x)),
        ws(problem.model()) {}
  const Expressions<double>& at(double t, int interval = -1) {
    const auto in = jointStateAt(spline, duration, t);
    computeExpressions(p, in[0], in[1], in[2], in[3],
                       contactStateAt(p, get(contact_spline), duration, t, interval), ws, &ex);
    return ex;
  }
  const Problem& p;
  BSpline spline;
  std::optional<BSpline> contact_spline;
  double duration;
  Workspace<double> ws;
  Expressions<double> ex;
};

// Panels of simpsonObjective (even), on kSimpsonPanels + 1 instants.
inline constexpr int kSimpsonPanels = 2 * (kDenseSamples / 2);
// The objective integral at x by composite Simpson on dense double samples of its integrand
// (an independent quadrature of what the taylor method integrates exactly), times its weight.
inline double simpsonObjective(const Problem& p, const Eigen::VectorXd& x) {
  Sampler s(p, x);
  const int n = kSimpsonPanels;
  double sum = 0.0;
  for (int k = 0; k <= n; ++k) {
    const auto& ex = s.at(s.duration * k / n);
    double f = 0.0;
    for (double e : ex.objective) f += e * e;
    sum += (k == 0 || k == n ? 1.0 : (k % 2 == 1 ? 4.0 : 2.0)) * f;
  }
  return sum * s.duration / n / 3.0 * p.objective().weight;
}

// The hand-made feasible kick motion of the evaluate and certify tests: the kicking (left) leg
// folds by 0.2 rad at the hip and ankle, 0.4 at the knee (the foot rises, stays flat), the left
// arm swings forward and the head turns, all as one bump that peaks at T / 2; the support leg,
// chest and right arm stay still, so the right hand's pose is held exactly.
inline Eigen::VectorXd feasibleKick(const Problem& p) {
  return bumpMotion(p,
                    {{"LLEG_JOINT2", -0.2},
                     {"LLEG_JOINT3", 0.4},
                     {"LLEG_JOINT4", -0.2},
                     {"LARM_JOINT0", -0.3},
                     {"HEAD_JOINT0", 0.2}},
                    1.6);
}

// The evaluation intervals whose closed time box [ua T, ub T] contains t (one, or two at a
// boundary).
inline std::vector<int> intervalsAt(const Problem& p, double t, double duration) {
  std::vector<int> out;
  for (int i = 0; i < p.numIntervals(); ++i) {
    const auto [ua, ub] = p.intervalParameter(i);
    if (ua * duration <= t && t <= ub * duration) out.push_back(i);
  }
  return out;
}

// Per row: min and max of the dense samples over the whole motion.
struct SampledRange {
  std::vector<double> min, max;
  std::vector<double> argmax_t, argmin_t;
};
inline SampledRange sampleRows(const Problem& p, const Eigen::VectorXd& x, int samples) {
  Sampler s(p, x);
  const std::size_t nr = p.rows().size();
  SampledRange r{std::vector<double>(nr, HUGE_VAL), std::vector<double>(nr, -HUGE_VAL),
                 std::vector<double>(nr, 0.0), std::vector<double>(nr, 0.0)};
  for (int k = 0; k < samples; ++k) {
    const double t = s.duration * k / (samples - 1);
    const auto& ex = s.at(t);
    for (std::size_t i = 0; i < nr; ++i) {
      if (ex.rows[i] > r.max[i]) {
        r.max[i] = ex.rows[i];
        r.argmax_t[i] = t;
      }
      if (ex.rows[i] < r.min[i]) {
        r.min[i] = ex.rows[i];
        r.argmin_t[i] = t;
      }
    }
  }
  return r;
}

inline int rowIndex(const Problem& p, const std::string& name) {
  for (std::size_t r = 0; r < p.rows().size(); ++r) {
    if (p.rows()[r].name == name) return static_cast<int>(r);
  }
  return -1;
}

}  // namespace sipline::sip::test
