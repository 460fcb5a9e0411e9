// The Jacobian of rnea's outputs (tau and the root wrench) w.r.t. (q, v, a): the analytic
// derivatives (rnea_derivatives.hpp) against forward-mode ceres::Jet<double, 32> runs of rnea,
// ceil(3 nv / 32) of them, the optimiser's chunking (sip/src/rows/jet.hpp). On the 30-DoF
// hrp2_like model rooted at the right sole (3 Jet runs) and on the 7-DoF arm7 (1 Jet run).
//   dynamics_bench --benchmark_filter=RneaJacobian --benchmark_repetitions=5

#include <benchmark/benchmark.h>
#include <ceres/jet.h>

#include <algorithm>
#include <string>

#include "sipline/dynamics.hpp"
#include "sipline/dynamics/rnea_derivatives.hpp"

namespace {

using sipline::Data;
using sipline::DerivativeData;
using sipline::Model;
using sipline::VectorX;

constexpr int kChunk = 32;
using Jet = ceres::Jet<double, kChunk>;

const Model& benchModel(int which) {
  static const Model hrp2 =
      Model::fromUrdf(std::string(SIPLINE_MODELS_DIR) + "/hrp2_like.urdf", "r_sole");
  static const Model arm7 = Model::fromUrdf(std::string(SIPLINE_MODELS_DIR) + "/arm7.urdf");
  return which == 0 ? hrp2 : arm7;
}

// A state away from singular configurations: q_j = 0.1 + 0.03 j, v_j = 0.5 - 0.02 j, ...
struct State {
  Eigen::VectorXd q, v, a;
};
State benchState(const Model& model) {
  const int n = model.nv();
  State s{Eigen::VectorXd(n), Eigen::VectorXd(n), Eigen::VectorXd(n)};
  for (int j = 0; j < n; ++j) {
    s.q(j) = 0.1 + 0.03 * j;
    s.v(j) = 0.5 - 0.02 * j;
    s.a(j) = -0.3 + 0.04 * j;
  }
  return s;
}

void BM_RneaJacobianAnalytic(benchmark::State& st) {
  const Model& model = benchModel(static_cast<int>(st.range(0)));
  const State s = benchState(model);
  DerivativeData<double> dd(model);
  for (auto _ : st) {
    sipline::rneaDerivatives(model, dd, s.q, s.v, s.a);
    benchmark::DoNotOptimize(dd.dtau_dq.data());
    benchmark::DoNotOptimize(dd.dwrench_dq.data());
    benchmark::ClobberMemory();
  }
  st.SetLabel(st.range(0) == 0 ? "hrp2_like (30 DoF)" : "arm7 (7 DoF)");
}
BENCHMARK(BM_RneaJacobianAnalytic)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
// The same on Dual<double> inputs (q, q'), (q', q''), (q'', q'''): the derivatives and their
// time derivatives, what the optimiser's torque-change rows need at each node.
void BM_RneaJacobianAnalyticDual(benchmark::State& st) {
  using D = sipline::Dual<double>;
  const Model& model = benchModel(static_cast<int>(st.range(0)));
  const State s = benchState(model);
  const int n = model.nv();
  VectorX<D> q(n), v(n), a(n);
  for (int j = 0; j < n; ++j) {
    q(j) = D(s.q(j), s.v(j));
    v(j) = D(s.v(j), s.a(j));
    a(j) = D(s.a(j), 0.1);
  }
  DerivativeData<D> dd(model);
  for (auto _ : st) {
    sipline::rneaDerivatives(model, dd, q, v, a);
    benchmark::DoNotOptimize(dd.dtau_dq.data());
    benchmark::DoNotOptimize(dd.dwrench_dq.data());
    benchmark::ClobberMemory();
  }
  st.SetLabel(st.range(0) == 0 ? "hrp2_like (30 DoF)" : "arm7 (7 DoF)");
}
BENCHMARK(BM_RneaJacobianAnalyticDual)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_RneaJacobianJet32(benchmark::State& st) {
  const Model& model = benchModel(static_cast<int>(st.range(0)));
  const State s = benchState(model);
  const int n = model.nv();
  Data<Jet> data(model);
  VectorX<Jet> q(n), v(n), a(n);
  Eigen::MatrixXd jac(n + 6, 3 * n);  // rows tau, root force, root moment; columns q, v, a
  for (auto _ : st) {
    for (int begin = 0; begin < 3 * n; begin += kChunk) {
      for (int j = 0; j < n; ++j) {
        q(j) = Jet(s.q(j));
        v(j) = Jet(s.v(j));
        a(j) = Jet(s.a(j));
      }
      for (int d = begin; d < std::min(begin + kChunk, 3 * n); ++d) {
        VectorX<Jet>& x = d < n ? q : d < 2 * n ? v : a;
        x(d % n).v(d - begin) = 1.0;
      }
      sipline::rnea(model, data, q, v, a);
      for (int d = begin; d < std::min(begin + kChunk, 3 * n); ++d) {
        for (int i = 0; i < n; ++i) jac(i, d) = data.tau(i).v(d - begin);
        for (int i = 0; i < 3; ++i) {
          jac(n + i, d) = data.root_wrench.linear(i).v(d - begin);
          jac(n + 3 + i, d) = data.root_wrench.angular(i).v(d - begin);
        }
      }
    }
    benchmark::DoNotOptimize(jac.data());
    benchmark::ClobberMemory();
  }
  st.SetLabel(st.range(0) == 0 ? "hrp2_like (30 DoF)" : "arm7 (7 DoF)");
}
BENCHMARK(BM_RneaJacobianJet32)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace
