// ns per Taylor-model operation, for orders 5 and 10 in each remainder mode (Google Benchmark).
// Operands are realistic: models of sin(t)-like and exp(t)-like functions on a time interval.
#include <benchmark/benchmark.h>

#include <sipline/taylor.hpp>

namespace {

using sipline::Interval;
using sipline::RemainderMode;
using sipline::TaylorModel;

template <int N, RemainderMode M>
struct Operands {
  TaylorModel<N, M> a, b;
  Operands() {
    const auto t = TaylorModel<N, M>::identity(Interval(0.3, 0.4));
    a = 0.5 + t * (0.25 - 0.125 * t);
    b = 1.5 - t * (0.5 + 0.3 * t * t);
  }
};

template <int N, RemainderMode M>
void bmMul(benchmark::State& state) {
  Operands<N, M> o;
  for (auto _ : state) {
    benchmark::DoNotOptimize(o.a);
    benchmark::DoNotOptimize(o.b);
    auto r = o.a * o.b;
    benchmark::DoNotOptimize(r);
  }
}

template <int N, RemainderMode M>
void bmAdd(benchmark::State& state) {
  Operands<N, M> o;
  for (auto _ : state) {
    benchmark::DoNotOptimize(o.a);
    auto r = o.a + o.b;
    benchmark::DoNotOptimize(r);
  }
}

template <int N, RemainderMode M>
void bmSin(benchmark::State& state) {
  Operands<N, M> o;
  for (auto _ : state) {
    benchmark::DoNotOptimize(o.a);
    auto r = sin(o.a);
    benchmark::DoNotOptimize(r);
  }
}

template <int N, RemainderMode M>
void bmSinCos(benchmark::State& state) {
  Operands<N, M> o;
  for (auto _ : state) {
    benchmark::DoNotOptimize(o.a);
    TaylorModel<N, M> s, c;
    sincos(o.a, &s, &c);
    benchmark::DoNotOptimize(s);
    benchmark::DoNotOptimize(c);
  }
}

template <int N, RemainderMode M>
void bmExp(benchmark::State& state) {
  Operands<N, M> o;
  for (auto _ : state) {
    benchmark::DoNotOptimize(o.a);
    auto r = exp(o.a);
    benchmark::DoNotOptimize(r);
  }
}

template <int N, RemainderMode M>
void bmInv(benchmark::State& state) {
  Operands<N, M> o;
  for (auto _ : state) {
    benchmark::DoNotOptimize(o.b);
    auto r = inv(o.b);
    benchmark::DoNotOptimize(r);
  }
}

void bmIntervalMul(benchmark::State& state) {
  Interval a(0.5, 0.7), b(-0.2, 1.3);
  for (auto _ : state) {
    benchmark::DoNotOptimize(a);
    auto r = a * b;
    benchmark::DoNotOptimize(r);
  }
}

void bmIntervalSin(benchmark::State& state) {
  Interval a(0.5, 0.7);
  for (auto _ : state) {
    benchmark::DoNotOptimize(a);
    auto r = sin(a);
    benchmark::DoNotOptimize(r);
  }
}

// ns per Interval elementary function in each backend (elementary.hpp): a narrow argument, as the
// Taylor models' series coefficients and Lagrange terms use them.
enum class Fn { sin, cos, exp, log, sqrt, atan, atan2, pow };

template <Fn F>
void bmElementary(benchmark::State& state) {
  const auto backend = static_cast<sipline::ElementaryBackend>(state.range(0));
  sipline::ScopedElementaryBackend guard(backend);
  state.SetLabel(sipline::elementaryBackendName());
  Interval a(0.5, 0.5000001), b(1.2, 1.2000001);
  for (auto _ : state) {
    benchmark::DoNotOptimize(a);
    benchmark::DoNotOptimize(b);
    Interval r;
    if constexpr (F == Fn::sin) r = sin(a);
    if constexpr (F == Fn::cos) r = cos(a);
    if constexpr (F == Fn::exp) r = exp(a);
    if constexpr (F == Fn::log) r = log(b);
    if constexpr (F == Fn::sqrt) r = sqrt(b);
    if constexpr (F == Fn::atan) r = atan(a);
    if constexpr (F == Fn::atan2) r = atan2(a, b);
    if constexpr (F == Fn::pow) r = pow(b, a);
    benchmark::DoNotOptimize(r);
  }
}

// A whole order-10 rigorous sin model in each backend (sin and cos of c0 and of the Lagrange
// range: four backend calls plus the series).
void bmSinModelBackend(benchmark::State& state) {
  sipline::ScopedElementaryBackend guard(static_cast<sipline::ElementaryBackend>(state.range(0)));
  state.SetLabel(sipline::elementaryBackendName());
  Operands<10, RemainderMode::rigorous> o;
  for (auto _ : state) {
    benchmark::DoNotOptimize(o.a);
    auto r = sin(o.a);
    benchmark::DoNotOptimize(r);
  }
}

}  // namespace

#define SIPLINE_BENCH_BACKENDS(fn)                                                                \
  BENCHMARK(fn)->Arg(static_cast<int>(sipline::ElementaryBackend::libm_4ulp))->Name(#fn "/libm"); \
  BENCHMARK(fn)->Arg(static_cast<int>(sipline::ElementaryBackend::mpfr))->Name(#fn "/mpfr");
SIPLINE_BENCH_BACKENDS(bmElementary<Fn::sin>)
SIPLINE_BENCH_BACKENDS(bmElementary<Fn::cos>)
SIPLINE_BENCH_BACKENDS(bmElementary<Fn::exp>)
SIPLINE_BENCH_BACKENDS(bmElementary<Fn::log>)
SIPLINE_BENCH_BACKENDS(bmElementary<Fn::sqrt>)
SIPLINE_BENCH_BACKENDS(bmElementary<Fn::atan>)
SIPLINE_BENCH_BACKENDS(bmElementary<Fn::atan2>)
SIPLINE_BENCH_BACKENDS(bmElementary<Fn::pow>)
SIPLINE_BENCH_BACKENDS(bmSinModelBackend)

#define SIPLINE_BENCH_MODES(fn, n)                                             \
  BENCHMARK(fn<n, RemainderMode::none>)->Name(#fn "/order" #n "/none");        \
  BENCHMARK(fn<n, RemainderMode::truncation>)->Name(#fn "/order" #n "/trunc"); \
  BENCHMARK(fn<n, RemainderMode::rigorous>)->Name(#fn "/order" #n "/rigorous");
#define SIPLINE_BENCH_ORDERS(fn) SIPLINE_BENCH_MODES(fn, 5) SIPLINE_BENCH_MODES(fn, 10)

SIPLINE_BENCH_ORDERS(bmAdd)
SIPLINE_BENCH_ORDERS(bmMul)
SIPLINE_BENCH_ORDERS(bmSin)
SIPLINE_BENCH_ORDERS(bmSinCos)
SIPLINE_BENCH_ORDERS(bmExp)
SIPLINE_BENCH_ORDERS(bmInv)
BENCHMARK(bmIntervalMul);
BENCHMARK(bmIntervalSin);

BENCHMARK_MAIN();
