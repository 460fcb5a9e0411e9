// Bernstein conversion + range bound per order and subdivision depth, against the Horner-like
// TaylorModel::bound(). Target: order 10 at depth 0 in at most 100 ns.
#include <benchmark/benchmark.h>

#include <random>

#include <sipline/bspline.hpp>

namespace {

template <int N>
sipline::TaylorModel<N> randomModel(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  typename sipline::TaylorModel<N>::Coefficients c;
  for (auto& v : c) v = unit(rng);
  return sipline::TaylorModel<N>(c, sipline::Interval(-1e-12, 1e-12),
                                 sipline::TimeDomain(sipline::Interval(0.0, 0.1)));
}

template <int N>
void bernsteinBoundBench(benchmark::State& state) {
  const int depth = static_cast<int>(state.range(0));
  auto tm = randomModel<N>(7);
  for (auto _ : state) {
    benchmark::DoNotOptimize(tm);
    sipline::BernsteinRange r = sipline::bernsteinRange(tm, depth);
    benchmark::DoNotOptimize(r);
  }
}

template <int N>
void bernsteinCoefficientsBench(benchmark::State& state) {
  auto tm = randomModel<N>(8);
  for (auto _ : state) {
    benchmark::DoNotOptimize(tm);
    auto c = sipline::bernsteinCoefficients(tm);
    benchmark::DoNotOptimize(c);
  }
}

template <int N>
void hornerBoundBench(benchmark::State& state) {
  auto tm = randomModel<N>(9);
  for (auto _ : state) {
    benchmark::DoNotOptimize(tm);
    sipline::Interval b = tm.bound();
    benchmark::DoNotOptimize(b);
  }
}

}  // namespace

BENCHMARK(bernsteinBoundBench<5>)->Arg(0)->Arg(2)->Arg(4)->Arg(8);
BENCHMARK(bernsteinBoundBench<10>)->Arg(0)->Arg(2)->Arg(4)->Arg(8);
BENCHMARK(bernsteinCoefficientsBench<5>);
BENCHMARK(bernsteinCoefficientsBench<10>);
BENCHMARK(hornerBoundBench<5>);
BENCHMARK(hornerBoundBench<10>);
