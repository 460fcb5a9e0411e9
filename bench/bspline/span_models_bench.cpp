// Span polynomial extraction: q, q', q'' of 30 joints on all 10 spans of a quintic spline
// (K = 5, 14 control points) as TaylorModel<N, M>, for N = 5, 10 and modes none / rigorous.
#include <benchmark/benchmark.h>

#include <random>

#include <sipline/bspline.hpp>

namespace {

sipline::BSpline paperSpline(int joints) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Eigen::MatrixXd p(joints, 14);
  for (int j = 0; j < joints; ++j)
    for (int i = 0; i < 14; ++i) p(j, i) = unit(rng);
  return sipline::BSpline(5, p);
}

// Everything: basis models per span (once, shared by the joints) and the 30 x 3 combinations.
template <int N, sipline::RemainderMode M>
void extractAll(benchmark::State& state) {
  const sipline::BSpline s = paperSpline(30);
  std::vector<sipline::SpanModels<N, M>> out(static_cast<std::size_t>(s.numSpans()));
  for (auto _ : state) {
    for (int j = 0; j < s.numSpans(); ++j) {
      const sipline::SpanBasis<N, M> basis(s, j, 2.0);
      basis.evaluate(s.controlPoints(), &out[static_cast<std::size_t>(j)]);
    }
    benchmark::DoNotOptimize(out);
  }
  state.counters["models"] = 30 * 3 * 10;
}

// The basis models only (10 spans).
template <int N, sipline::RemainderMode M>
void basisOnly(benchmark::State& state) {
  const sipline::BSpline s = paperSpline(30);
  for (auto _ : state) {
    for (int j = 0; j < s.numSpans(); ++j) {
      sipline::SpanBasis<N, M> basis(s, j, 2.0);
      benchmark::DoNotOptimize(basis);
    }
  }
}

// The per-joint combinations only (30 joints x 3 quantities x 10 spans, bases precomputed).
template <int N, sipline::RemainderMode M>
void combineOnly(benchmark::State& state) {
  const sipline::BSpline s = paperSpline(30);
  std::vector<sipline::SpanBasis<N, M>> bases;
  for (int j = 0; j < s.numSpans(); ++j) bases.emplace_back(s, j, 2.0);
  sipline::SpanModels<N, M> out;
  for (auto _ : state) {
    for (const auto& b : bases) {
      b.evaluate(s.controlPoints(), &out);
      benchmark::DoNotOptimize(out);
    }
  }
}

using sipline::RemainderMode;

}  // namespace

BENCHMARK(extractAll<5, RemainderMode::none>)->Unit(benchmark::kMicrosecond);
BENCHMARK(extractAll<5, RemainderMode::rigorous>)->Unit(benchmark::kMicrosecond);
BENCHMARK(extractAll<10, RemainderMode::none>)->Unit(benchmark::kMicrosecond);
BENCHMARK(extractAll<10, RemainderMode::rigorous>)->Unit(benchmark::kMicrosecond);
BENCHMARK(basisOnly<5, RemainderMode::rigorous>)->Unit(benchmark::kMicrosecond);
BENCHMARK(basisOnly<10, RemainderMode::rigorous>)->Unit(benchmark::kMicrosecond);
BENCHMARK(combineOnly<5, RemainderMode::rigorous>)->Unit(benchmark::kMicrosecond);
BENCHMARK(combineOnly<10, RemainderMode::rigorous>)->Unit(benchmark::kMicrosecond);
