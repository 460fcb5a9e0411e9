// ns per multivariate Taylor-model operation (TaylorModelN<N, D>, rigorous remainders) for
// D = 2, 3, 4 variables and orders N = 5, 10 (Google Benchmark). Operands: smooth functions of all
// variables on a box of width 0.2 per axis.
#include <benchmark/benchmark.h>

#include <sipline/taylor/taylor_model_n.hpp>

namespace {

using sipline::BoxDomain;
using sipline::Interval;
using sipline::TaylorModelN;

template <int N, int D>
struct OperandsN {
  TaylorModelN<N, D> a, b;
  OperandsN() {
    std::array<Interval, D> axes{};
    for (int i = 0; i < D; ++i) axes[i] = Interval(0.3 + 0.1 * i, 0.5 + 0.1 * i);
    const BoxDomain<D> box(axes);
    TaylorModelN<N, D> s(0.0), p(1.0);
    for (int i = 0; i < D; ++i) {
      const auto x = TaylorModelN<N, D>::variable(i, box);
      s += x;
      p *= 0.5 + 0.25 * x;
    }
    a = 0.5 + s * (0.25 - 0.125 * s);
    b = 1.5 - p * (0.5 + 0.3 * s);
  }
};

template <int N, int D>
void bmMulN(benchmark::State& state) {
  OperandsN<N, D> o;
  for (auto _ : state) {
    benchmark::DoNotOptimize(o.a);
    auto r = o.a * o.b;
    benchmark::DoNotOptimize(r);
  }
}

template <int N, int D>
void bmSinN(benchmark::State& state) {
  OperandsN<N, D> o;
  for (auto _ : state) {
    benchmark::DoNotOptimize(o.a);
    auto r = sin(o.a);
    benchmark::DoNotOptimize(r);
  }
}

template <int N, int D>
void bmExpN(benchmark::State& state) {
  OperandsN<N, D> o;
  for (auto _ : state) {
    benchmark::DoNotOptimize(o.a);
    auto r = exp(o.a);
    benchmark::DoNotOptimize(r);
  }
}

#define SIPLINE_BENCH_N(N, D)       \
  BENCHMARK_TEMPLATE(bmMulN, N, D); \
  BENCHMARK_TEMPLATE(bmSinN, N, D); \
  BENCHMARK_TEMPLATE(bmExpN, N, D)
SIPLINE_BENCH_N(5, 2);
SIPLINE_BENCH_N(10, 2);
SIPLINE_BENCH_N(5, 3);
SIPLINE_BENCH_N(10, 3);
SIPLINE_BENCH_N(5, 4);
SIPLINE_BENCH_N(10, 4);

}  // namespace

BENCHMARK_MAIN();
