// Timing of the dynamics algorithms on the 30-DoF hrp2_like model rooted at the right sole:
// rnea (and rneaDerivative, forwardKinematics) in double, ceres::Jet and, when the taylor layer
// is built, TaylorModel<5>/<10> on one time interval in each remainder mode. The issue's
// targets: rnea <= 3 us in double, <= 150 us with TaylorModel<10, rigorous>.
//   dynamics_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>
#include <ceres/jet.h>

#include <cmath>
#include <string>

#include "sipline/dynamics.hpp"
#if SIPLINE_BENCH_TAYLOR
#include "sipline/taylor.hpp"
#endif

namespace {

using sipline::Data;
using sipline::Model;
using sipline::VectorX;

const Model& hrp2() {
  static const Model model =
      Model::fromUrdf(std::string(SIPLINE_MODELS_DIR) + "/hrp2_like.urdf", "r_sole");
  return model;
}

// A smooth state: q = q0 + A sin(w t + p) and its derivatives, at time t, for any Scalar built
// from a time Scalar `t` (a double, a Jet, or the identity Taylor model of a time interval).
template <class S>
struct State {
  VectorX<S> q, v, a, jerk;
};

template <class S>
State<S> state(const Model& model, const S& t) {
  using std::cos;
  using std::sin;
  const int n = model.nv();
  State<S> s{VectorX<S>(n), VectorX<S>(n), VectorX<S>(n), VectorX<S>(n)};
  for (int j = 0; j < n; ++j) {
    const double amp = 0.2 + 0.01 * j, w = 2.0 + 0.05 * j, phase = 0.3 * j;
    const S arg = w * t + phase;
    const S sn = sin(arg), cs = cos(arg);
    s.q(j) = 0.1 + amp * sn;
    s.v(j) = (amp * w) * cs;
    s.a(j) = (-amp * w * w) * sn;
    s.jerk(j) = (-amp * w * w * w) * cs;
  }
  return s;
}

template <class S>
void benchRnea(benchmark::State& st, const S& t) {
  const Model& model = hrp2();
  Data<S> data(model);
  const State<S> s = state(model, t);
  for (auto _ : st) {
    sipline::rnea(model, data, s.q, s.v, s.a);
    benchmark::DoNotOptimize(data.tau.data());
    benchmark::ClobberMemory();
  }
}

template <class S>
void benchRneaDerivative(benchmark::State& st, const S& t) {
  const Model& model = hrp2();
  Data<sipline::Dual<S>> data(model);
  const State<S> s = state(model, t);
  for (auto _ : st) {
    auto r = sipline::rneaDerivative(model, data, s.q, s.v, s.a, s.jerk);
    benchmark::DoNotOptimize(r.tau_dot.data());
  }
}

template <class S>
void benchForwardKinematics(benchmark::State& st, const S& t) {
  const Model& model = hrp2();
  Data<S> data(model);
  const State<S> s = state(model, t);
  for (auto _ : st) {
    sipline::forwardKinematics(model, data, s.q);
    benchmark::DoNotOptimize(data.body_placements.data());
    benchmark::ClobberMemory();
  }
}

void BM_RneaDouble(benchmark::State& st) { benchRnea<double>(st, 0.55); }
BENCHMARK(BM_RneaDouble);
void BM_RneaDerivativeDouble(benchmark::State& st) { benchRneaDerivative<double>(st, 0.55); }
BENCHMARK(BM_RneaDerivativeDouble);
void BM_ForwardKinematicsDouble(benchmark::State& st) { benchForwardKinematics<double>(st, 0.55); }
BENCHMARK(BM_ForwardKinematicsDouble);

template <int K>
void BM_RneaJet(benchmark::State& st) {
  benchRnea<ceres::Jet<double, K>>(st, ceres::Jet<double, K>(0.55, 0));
}
BENCHMARK_TEMPLATE(BM_RneaJet, 1);
BENCHMARK_TEMPLATE(BM_RneaJet, 8);

#if SIPLINE_BENCH_TAYLOR
using sipline::Interval;
using sipline::RemainderMode;
using sipline::TaylorModel;

// One knot span of a 1 s motion with 10 spans.
const Interval kSpan(0.5, 0.6);

template <int N, RemainderMode M>
void BM_RneaTaylor(benchmark::State& st) {
  benchRnea<TaylorModel<N, M>>(st, TaylorModel<N, M>::identity(kSpan));
}
BENCHMARK_TEMPLATE(BM_RneaTaylor, 5, RemainderMode::none)->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(BM_RneaTaylor, 5, RemainderMode::truncation)->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(BM_RneaTaylor, 5, RemainderMode::rigorous)->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(BM_RneaTaylor, 10, RemainderMode::none)->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(BM_RneaTaylor, 10, RemainderMode::truncation)->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(BM_RneaTaylor, 10, RemainderMode::rigorous)->Unit(benchmark::kMicrosecond);

template <int N, RemainderMode M>
void BM_RneaDerivativeTaylor(benchmark::State& st) {
  benchRneaDerivative<TaylorModel<N, M>>(st, TaylorModel<N, M>::identity(kSpan));
}
BENCHMARK_TEMPLATE(BM_RneaDerivativeTaylor, 10, RemainderMode::rigorous)
    ->Unit(benchmark::kMicrosecond);

template <int N, RemainderMode M>
void BM_ForwardKinematicsTaylor(benchmark::State& st) {
  benchForwardKinematics<TaylorModel<N, M>>(st, TaylorModel<N, M>::identity(kSpan));
}
BENCHMARK_TEMPLATE(BM_ForwardKinematicsTaylor, 10, RemainderMode::rigorous)
    ->Unit(benchmark::kMicrosecond);

// Reference costs of the Scalar operations the algorithm is made of.
template <int N, RemainderMode M>
void BM_TaylorOps(benchmark::State& st) {
  const State<TaylorModel<N, M>> s = state(hrp2(), TaylorModel<N, M>::identity(kSpan));
  const int op = static_cast<int>(st.range(0));
  TaylorModel<N, M> r;
  for (auto _ : st) {
    switch (op) {
      case 0:
        r = s.q(0) * s.q(1);
        break;
      case 1:
        r = 0.37 * s.q(0);
        break;
      case 2:
        r = s.q(0) + s.q(1);
        break;
      default: {
        TaylorModel<N, M> c;
        sincos(s.q(0), &r, &c);
        benchmark::DoNotOptimize(c);
      }
    }
    benchmark::DoNotOptimize(r);
  }
  static const char* names[] = {"tm*tm", "double*tm", "tm+tm", "sincos"};
  st.SetLabel(names[op]);
}
BENCHMARK_TEMPLATE(BM_TaylorOps, 10, RemainderMode::rigorous)->DenseRange(0, 3);
#endif

}  // namespace

BENCHMARK_MAIN();
